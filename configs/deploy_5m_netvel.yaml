# S1b — S1 with a net ejection velocity (docs/models/scenarios.md, S1 variants).
# Every value below is the published input unless the comment says it is netsim's choice.
name: deploy_5m_netvel
description: "S1b: S1 with the net proper ejected at 1 m/s (p0/M = -1.868 m/s)"
net:
  nodes_per_side: 6            # L_net 5 m / l0 1 m + 1 -> 40 nodes, 64 threads
  mesh_length: 1.0             # l0 [m]
  thread_radius: 1.0e-3        # r_net [m]
  corner_thread_length: 1.4142 # l_CT0 [m]
  corner_thread_radius: 2.0e-3 # r_CT [m]
  corner_mass: 0.5             # m_CM [kg]
  knot_length: 0.0             # l_knot [m] (docs/models/scenarios.md: 0 unless stated)
  density: 1390.0              # rho_net [kg/m^3], Technora-like
  young_modulus: 70.0e+9       # E_net [Pa]
  axial_damping_ratio: 0.106   # xi_a [-]
  damping_frequency: null      # omega_n1: computed, lowest elastic mode of the taut net (docs/models/net.md#thread-tension; 382 rad/s)
  corner_mass_density: 2700.0  # aluminium bullets [kg/m^3] (sets the sphere radius only)
ejection:
  stowing_ratio: 0.25          # alpha_net [-]
  corner_speed: 2.5            # v_e [m/s]
  # theta [deg]. docs/models/net.md#stowed-state-and-ejection gives v_x0 = v_y0 = v_e sin(theta)/sqrt(2) = 1.061 m/s and v_z0 = v_e cos(theta)
  # = 2.000 m/s. docs/models/scenarios.md's "(v_x0 = v_y0 = 1, v_z0 = 2)" does not follow from 2.5 m/s and 36.87 deg
  # (it would need v_e = 2.449 m/s, theta = 35.26 deg); netsim follows the equations.
  shooting_angle_deg: 36.87
  net_speed: 1.0               # v_e,net [m/s] (S1b)
sim:
  duration: 6.0                # t_f [s]
  # netsim's choice: the predictive thread law at 2e-4 s keeps the sampled mechanical energy from rising
  # (measured rise < 4e-7 E0; the plain implicit law gains 0.4 % E0 at 2e-4 s and 36 % at 1e-3 s on S1b:
  # docs/scenarios/s01.md).
  timestep: 2.0e-4
  thread_law: predictive
  integrator: euler
  solver: cg                   # the setting of the S1/S1b results (docs/scenarios/s01.md) (docs/notes/solver_study.md: newton is as
  solver_tolerance: 1.0e-12    # accurate and ~10 % cheaper at 2e-4 s)
  solver_iterations: 200
  gravity: [0.0, 0.0, 0.0]     # space: no gravity
output:
  period: 0.01                 # [s]
