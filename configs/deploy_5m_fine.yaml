# S1c — cross-verification deployment, 0.5 m mesh (docs/models/scenarios.md, S1 variants).
# Every value below is the published input unless the comment says it is netsim's choice.
name: deploy_5m_fine
description: "S1c: cross-verification case, 5 m net with a 0.5 m mesh (125 nodes, 224 threads), 3 s"
net:
  nodes_per_side: 11           # L_net 5 m / l0 0.5 m + 1 -> 125 nodes, 224 threads
  mesh_length: 0.5             # l0 [m]
  thread_radius: 1.0e-3        # r_net [m]
  corner_thread_length: 0.7071 # l_CT0 [m]
  corner_thread_radius: 2.0e-3 # r_CT [m]
  corner_mass: 0.5             # m_CM [kg]
  knot_length: 0.0             # l_knot [m] (docs/models/scenarios.md: 0 unless stated)
  density: 1390.0              # rho_net [kg/m^3], Technora-like
  young_modulus: 70.0e+9       # E_net [Pa]
  axial_damping_ratio: 0.106   # xi_a [-]
  damping_frequency: null      # omega_n1: computed, lowest elastic mode of the taut net (docs/models/net.md#thread-tension; 399 rad/s)
  corner_mass_density: 2700.0  # aluminium bullets [kg/m^3] (sets the sphere radius only)
ejection:
  stowing_ratio: 0.25          # alpha_net [-]
  corner_speed: 2.5            # v_e [m/s]
  # theta [deg]. docs/models/net.md#stowed-state-and-ejection gives v_x0 = v_y0 = v_e sin(theta)/sqrt(2) = 1.061 m/s and v_z0 = v_e cos(theta)
  # = 2.000 m/s. docs/models/scenarios.md's "(v_x0 = v_y0 = 1, v_z0 = 2)" does not follow from 2.5 m/s and 36.87 deg
  # (it would need v_e = 2.449 m/s, theta = 35.26 deg); netsim follows the equations.
  shooting_angle_deg: 36.87
  net_speed: 0.0               # v_e,net [m/s]
sim:
  duration: 3.0                # t_f [s]
  # netsim's recommendation for accuracy (the S1c cross-verification, docs/verification.md): the predictive
  # thread law at 2e-5 s, position RMSE against the converged reference max 6.5 / mean 2.6 mm (17 s).
  # For studies, --set sim.timestep=1e-3 runs ~15x faster at max 15.8 / mean 5.4 mm.
  timestep: 2.0e-5
  thread_law: predictive
  integrator: euler
  solver: cg                   # at 2e-5 s cg needs ~7 warm-started iterations: the cheapest (docs/notes/solver_study.md)
  solver_tolerance: 1.0e-12
  solver_iterations: 200
  gravity: [0.0, 0.0, 0.0]     # space: no gravity
output:
  period: 0.01                 # [s]
