# S8 — Zenit-2 rotating 5 deg/s about its long axis, standard closing mechanisms (docs/models/scenarios.md S8;
# docs/models/closing.md#cords-and-rings). The main tether is free during deployment and locked at 15 s; the closing winches in
# the corner masses reel in from 15 s.
#   netsim run configs/zenit_standard_closure.yaml                   (perimeter-interlaced, axis across the shot)
#   netsim run configs/zenit_standard_closure.yaml -V corner_only
#   netsim run configs/zenit_standard_closure.yaml -V safety_1       (spin axis along the shot, 300 s)
#   netsim run configs/zenit_standard_closure.yaml -V safety_2       (axis across the shot, 60 s)
name: zenit_standard_closure
description: "S8: 22 m tethered net, perimeter-interlaced corner-winch closure at 15 s, Zenit-2 spinning 5 deg/s"
net:
  nodes_per_side: 23           # L_net 22 m / l0 1 m + 1 -> 533 nodes, 1016 threads
  mesh_length: 1.0             # l0 [m]
  thread_radius: 0.5e-3        # r_net [m]
  corner_thread_length: 1.4142 # l_CT0 [m]
  corner_thread_radius: 0.7e-3 # r_CT [m]
  corner_mass: 0.5             # m_CM [kg]
  knot_length: 0.0
  density: 1390.0              # rho_net [kg/m^3]
  young_modulus: 70.0e+9       # E_net [Pa]
  axial_damping_ratio: 0.106   # xi_a [-]
  damping_frequency: null      # computed (docs/models/net.md#thread-tension)
  corner_mass_density: 2700.0
ejection:
  stowing_ratio: 0.05          # alpha_net: stowed in a 1.1 m square (22 m x 0.05)
  corner_speed: 2.5            # v_e [m/s]
  shooting_angle_deg: 36.87    # theta [deg] (see configs/deploy_5m.yaml on the v_x0 = 1 parenthetical)
  net_speed: 0.0               # corner masses only
chaser:
  side: 1.5                    # L_ch [m]
  mass: 1600.0                 # m_ch [kg]
  standoff: 0.1                # d_ch [m], net stowed this far below the chaser's bottom face
  velocity: [0.0, 0.0, 0.0]
winch:
  spool: static                # the source's: a non-rotating store; the line picks the cable up (rho_l v^2). -V drum_spool: wound on the turning drum
  control: D2                  # free, then locked at t_w
  switch_time: 15.0            # [s] (S8)
  brake_force: 0.0             # [N] free spooling without friction
  radius: 0.05                 # r_w [m]
  height: 0.02                 # h_w [m]
  mass: 0.1                    # m_w [kg]
tether:
  enabled: true
  radius: 2.0e-3               # r_t [m]
  density: 1390.0              # rho_t [kg/m^3]
  young_modulus: 70.0e+9       # E_t [Pa]
  # netsim's choices (the source gives only xi_b): segment damping ratio, segment length, drum capacity
  axial_damping_ratio: 0.5
  bending: true                # EI = E pi r^4 / 4 (solid rod; docs/models/bending.md#augmented-model gives the braid limits)
  segment_length: 1.0          # [m]; stiffness is EA/L for any segment count (tests/test_tether.py)
  max_length: 80.0             # [m] on the drum: D5 pays out 4 m/s for 13 s
  attach_node: null            # the central knot (node 265)
target:
  kind: rigid
  asset: zenit2
  position: [0.0, 1.183, -15.0]          # as S7
  orientation_deg: [90.0, 0.0, 0.0]      # axis along world y
  angular_velocity_deg_s: [0.0, 5.0, 0.0]  # 5 deg/s about its long axis
  material: aluminium
contact:
  static_friction_al_al: 0.42
  static_friction_al_net: 0.19
  linear_reference_speed: 2.5
closing:
  kind: perimeter              # cords between corner masses through two attachment nodes per side
  rings: published
  activation: time
  activation_time: 15.0        # [s] (S8)
  # netsim's choices (the source modelled constant pulling forces and latching distance joints):
  reel_rate: 0.5               # [m/s] each corner winch
  tension_limit: 20.0          # [N] the corner winch's motor force limit (it slips above)
  cord_radius: 1.0e-3
  winch_mass: 0.1
  winch_radius: 0.02
sim:
  duration: 120.0              # t_f [s] (as S7)
  # the source's step. The winch drum has inertia and beads leave at the reel's speed, so releases
  # are not pick-up snaps (docs/scenarios/s03.md); compare with --set sim.timestep=2e-4.
  timestep: 1.0e-3
  thread_law: predictive
  integrator: euler
  # the cheapest converged solver for this 533-node net at 1 ms (docs/notes/solver_study.md, BENCHMARKS.md):
  # pgs at 1e-8 closes the work-energy balance to 1e-14; newton costs 1.3 ms a step here, pgs 0.8 ms
  solver: pgs
  solver_tolerance: 1.0e-8
  solver_iterations: 200
output:
  period: 0.02                 # [s]
variants:
  # the net that cannot cut through (the headline's model set, configs/zenit.yaml): the threads' collision skin on
  # the reachable hulls, its contacts found 1 m/s x h before they touch, the predictive law's 1 m/s reach, and a
  # step that carried threads taut without their rows taken again (up to twice, beyond 1 mJ)
  skin: {net.thread_contact: skin, contact.skin_reach_speed: 1.0, sim.thread_reach_speed: 1.0,
         sim.thread_retries: 2, sim.thread_retry_energy: 1.0e-3}
  drum_spool: {winch.spool: drum}  # netsim's alternative: the cable wound on the turning drum
  split_spool: {winch.spool: split}  # the cable split off the line at the port, keeping its speed
  # the source's closure: a constant pull between adjacent closing-path nodes from activation, latched
  # within 1 m (netsim/components/closing.py); the default (cords) reels cords through rings
  source_closure: {closing.model: source}
  corner_only: {closing.kind: corner}
  # the safety comparison (perimeter-interlaced, uncontrolled free-floating chaser)
  safety_1: {target.position: [0.0, 0.0, -21.183], target.orientation_deg: [0.0, 0.0, 0.0],
             target.angular_velocity_deg_s: [0.0, 0.0, 5.0], sim.duration: 300.0, tether.max_length: 150.0}
  safety_2: {sim.duration: 60.0}
