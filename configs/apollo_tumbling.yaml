# S5 — a tumbling Apollo-like upper stage, no closing mechanism (docs/models/scenarios.md S5; target
# docs/models/targets.md#target-bodies, scenes/apollo_stage/). Every value is the published input unless a comment says it is
# netsim's choice.
#   scenario 1 (nominal):   netsim run configs/apollo_tumbling.yaml
#   scenario 2:             netsim run configs/apollo_tumbling.yaml -V scenario2
#   a perturbation:         netsim run configs/apollo_tumbling.yaml -V scenario2 -V x_offset_4m
#   the robustness table:   netsim sweep configs/sweeps/robustness.yaml --out runs/sweeps/robustness --workers 2
# Bending stiffness of the threads (the source's second case) is net.bending (docs/models/bending.md#augmented-model):
# configs/sweeps/s5_bending.yaml runs both cases side by side.
name: apollo_tumbling
description: "S5: 20 m net thrown at an Apollo-like stage 10 m away spinning 5 deg/s, 120 s, no closing"
net:
  nodes_per_side: 21           # L_net 20 m / l0 1 m + 1 -> 441 knots + 4 corner masses = 445 bodies, 844 threads
  mesh_length: 1.0             # l0 [m]
  thread_radius: 0.5e-3        # r_net [m]
  corner_thread_length: 1.4142 # l_CT0 [m]
  corner_thread_radius: 1.0e-3 # r_CT [m]
  corner_mass: 0.5             # m_CM [kg]
  density: 1390.0              # rho_net [kg/m^3] (Technora-like)
  young_modulus: 70.0e+9       # E_net [Pa]
  axial_damping_ratio: 0.106   # xi_a [-]
  corner_mass_density: 2700.0  # aluminium bullets [kg/m^3]
ejection:
  stowing_ratio: 0.25          # alpha_net
  corner_speed: 2.5            # v_e [m/s]
  shooting_angle_deg: 36.87    # theta [deg]
  net_speed: 0.0
target:
  kind: rigid
  asset: apollo_stage          # 11 m x 3.9 m, 11900 kg, published CoM and inertia; body z = its long axis
  # scenario 1: the longest axis parallel to the net plane, along y (body z -> world y), spinning about z
  position: [0.0, 0.0, -10.0]  # centre of mass 10 m from the stowed net's centre along the shot [m]
  orientation_deg: [-90.0, 0.0, 0.0]
  angular_velocity_deg_s: [0.0, 0.0, 5.0]
  velocity: [0.0, 0.0, 0.0]
  material: aluminium          # E_T 69 GPa, nu 0.33
contact:
  node_node: false             # netsim's choice: the source's S5 net has no self-contact
  static_friction_al_al: 0.45  # S5: Al-Al 0.45
  static_friction_al_net: 0.15 # S5: Al-net 0.15
  static_to_kinetic: 1.25      # kinetic = static / 1.25
  restitution_slope_al_al: 0.25
  restitution_slope_al_net: 0.05
  hertz_divisor: 10.0
  linear_reference_speed: 2.5  # netsim's choice: the corner masses' ejection speed sizes the linear model
capture:
  closure_time_required: 10.0  # [s]
sim:
  duration: 120.0              # t_f [s]
  # netsim's choice (the source: 1/60 s): the implicit thread and contact law is stable at this step;
  # the accuracy against 1e-3 s is in BENCHMARKS.md (S5)
  timestep: 2.0e-3
  thread_law: predictive
  solver: pgs
  solver_tolerance: 1.0e-8
  solver_iterations: 200
output:
  period: 0.04                 # [s]
variants:
  # the net that cannot cut through (the headline's model set, configs/zenit.yaml): the threads' collision skin on
  # the reachable hulls, its contacts found 1 m/s x h before they touch, the predictive law's 1 m/s reach, and a
  # step that carried threads taut without their rows taken again (up to twice, beyond 1 mJ)
  skin: {net.thread_contact: skin, contact.skin_reach_speed: 1.0, sim.thread_reach_speed: 1.0,
         sim.thread_retries: 2, sim.thread_retry_energy: 1.0e-3}
  # scenario 2: the longest axis perpendicular to the net plane (body z along world z), spinning about y
  scenario2: {target.orientation_deg: [0.0, 0.0, 0.0], target.angular_velocity_deg_s: [0.0, 5.0, 0.0]}
  partial_cm_failure: {ejection.perturbation.failed_corner: 1, ejection.perturbation.failed_corner_speed_factor: 0.5}
  total_cm_failure: {ejection.perturbation.failed_corner: 1, ejection.perturbation.failed_corner_speed_factor: 0.0}
  x_offset_2m: {target.position: [2.0, 0.0, -10.0]}
  x_offset_4m: {target.position: [4.0, 0.0, -10.0]}
  y_offset_2m: {target.position: [0.0, 2.0, -10.0]}
  y_offset_4m: {target.position: [0.0, 4.0, -10.0]}
  # rotations about x on top of a scenario's attitude: scenario 1's is -90 deg about x
  rotated_10deg: {target.orientation_deg: [-80.0, 0.0, 0.0]}
  rotated_20deg: {target.orientation_deg: [-70.0, 0.0, 0.0]}
  s2_rotated_10deg: {target.orientation_deg: [10.0, 0.0, 0.0]}
  s2_rotated_20deg: {target.orientation_deg: [20.0, 0.0, 0.0]}
  distance_error_2m: {target.position: [0.0, 0.0, -12.0]}   # netsim's choice of sign: the target 2 m farther
  y_offset_2m_partial: {target.position: [0.0, 2.0, -10.0], ejection.perturbation.failed_corner: 1,
                        ejection.perturbation.failed_corner_speed_factor: 0.5}
  y_offset_4m_partial: {target.position: [0.0, 4.0, -10.0], ejection.perturbation.failed_corner: 1,
                        ejection.perturbation.failed_corner_speed_factor: 0.5}
  x_offset_2m_partial: {target.position: [2.0, 0.0, -10.0], ejection.perturbation.failed_corner: 1,
                        ejection.perturbation.failed_corner_speed_factor: 0.5}
  x_offset_4m_partial: {target.position: [4.0, 0.0, -10.0], ejection.perturbation.failed_corner: 1,
                        ejection.perturbation.failed_corner_speed_factor: 0.5}
  offset_2m_rotated_20deg: {target.position: [0.0, 2.0, -10.0], target.orientation_deg: [-70.0, 0.0, 0.0]}
  s2_offset_2m_rotated_20deg: {target.position: [2.0, 0.0, -10.0], target.orientation_deg: [20.0, 0.0, 0.0]}
