# S4 — simplified capture of a fixed cylinder, the contact-model study (docs/models/scenarios.md, S4;
# physics in docs/models/contact.md#normal-force). Every value below is the published input unless the comment says it is
# netsim's choice. Run every normal-force model with and without friction:
#   netsim sweep configs/sweeps/capture_contact_models.yaml --out runs/sweeps/s4_models --workers 2
name: capture_cylinder
description: "S4: 5 m net (S1 with rho_net 1440, alpha_net 0.5) thrown onto a fixed R 1 m, H 2 m cylinder, 8 s"
engine: reference              # all six normal-force models and the bristle friction; --engine mujoco runs
                               # the linear model with Coulomb friction (MuJoCo's soft contact)
net:
  nodes_per_side: 6            # L_net 5 m / l0 1 m + 1 -> 40 nodes, 64 threads
  mesh_length: 1.0             # l0 [m]
  thread_radius: 1.0e-3        # r_net [m]
  corner_thread_length: 1.4142 # l_CT0 [m]
  corner_thread_radius: 2.0e-3 # r_CT [m]
  corner_mass: 0.5             # m_CM [kg]
  knot_length: 0.0             # l_knot [m]
  density: 1440.0              # rho_net [kg/m^3] (S4)
  young_modulus: 70.0e+9       # E_net [Pa]
  axial_damping_ratio: 0.106   # xi_a [-]
  corner_mass_density: 2700.0  # aluminium bullets [kg/m^3]
ejection:
  stowing_ratio: 0.5           # alpha_net [-] (S4)
  corner_speed: 2.5            # v_e [m/s]
  shooting_angle_deg: 36.87    # theta [deg]
  net_speed: 0.0               # v_e,net [m/s]
target:
  kind: cylinder
  radius: 1.0                  # R [m]
  height: 2.0                  # H [m]
  # the source's (2.5, 2.5, -2) in a frame at the first node of the flat net: 2 m below the net centre
  centre: [0.0, 0.0, -2.0]
  young_modulus: 69.0e+9       # E_Al [Pa]
  poisson_ratio: 0.33          # nu_Al [-]
contact:
  normal_model: hunt_crossley
  friction: bristle            # damped bristle (docs/models/contact.md#normal-force, preferred)
  node_node: true              # knot-knot and knot-bullet spheres (alpha_c net-net 0.05)
  hertz_divisor: 10.0          # the source's lumping correction
  net_poisson_ratio: 0.36
  corner_mass_young_modulus: 69.0e+9
  corner_mass_poisson_ratio: 0.33
  restitution_slope_al_al: 0.25   # alpha_c Al-Al [s/m]
  restitution_slope_al_net: 0.05  # alpha_c Al-net [s/m]
  restitution_slope_net_net: 0.05 # alpha_c net-net [s/m]
  static_friction_al_al: 0.42
  static_friction_al_net: 0.19
  static_to_kinetic: 1.25
  bristle_stiffness: 1.05e+8   # k_br [N/m]
  bristle_damping: 206.0       # c_br [N s/m]
  stick_velocity: 1.0e-3       # v_d [m/s]
  linear_reference_speed: 2.0  # netsim's choice: the net's axial speed v_z0 sizes the linear model
  # MuJoCo engine: k_c as a backward-Euler row, the published S4 comparison (docs/scenarios/s04.md); 'resolved' keeps
  # the restitution at large steps (netsim/contact/pairs.py)
  mujoco_law: implicit
sim:
  duration: 8.0                # t_f [s]
  # MuJoCo engine (--engine mujoco): netsim's choice, as S1
  timestep: 2.0e-4
  thread_law: predictive
  gravity: [0.0, 0.0, 0.0]
reference:
  method: DOP853
  rtol: 1.0e-8
  atol: 1.0e-11
output:
  period: 0.01                 # [s]
