# S10 — a small Bennu-like asteroid (docs/models/scenarios.md S10; scenes/asteroid_bennu_like/): a 40 m net on a
# 3 mm tether, free then locked at 22 s, corner-only closure at 22 s.
name: asteroid
description: "S10: 40 m net (2 m mesh, 4 kg corner masses) against a 25 m rock asteroid spinning 4e-4 rad/s, corner-only closure at 22 s, 60 s"
net:
  nodes_per_side: 21           # L_net 40 m / l0 2 m + 1 -> 445 nodes, 844 threads
  mesh_length: 2.0             # l0 [m]
  thread_radius: 1.0e-3        # r_net [m]
  corner_thread_length: 2.8284 # l_CT0 [m]
  corner_thread_radius: 1.0e-3 # r_CT [m]
  corner_mass: 4.0             # m_CM [kg] (net + corner masses ~23 kg)
  knot_length: 0.0
  density: 1390.0              # rho_net [kg/m^3]
  young_modulus: 70.0e+9       # E_net [Pa]
  axial_damping_ratio: 0.106   # xi_a [-]
  damping_frequency: null      # computed (docs/models/net.md#thread-tension)
  corner_mass_density: 2700.0
ejection:
  stowing_ratio: 0.05          # alpha_net
  corner_speed: 2.5            # v_e [m/s]
  shooting_angle_deg: 36.87    # theta [deg] (see configs/deploy_5m.yaml on the v_x0 = 1 parenthetical)
  net_speed: 0.0               # corner masses only
chaser:
  side: 2.0                    # L_ch [m]
  mass: 1600.0                 # m_ch [kg]
  standoff: 0.1                # d_ch [m], net stowed this far below the chaser's bottom face
  velocity: [0.0, 0.0, 0.0]
winch:
  spool: static                # the source's: a non-rotating store; the line picks the cable up (rho_l v^2). -V drum_spool: wound on the turning drum
  control: D2                  # free, then locked at 22 s
  switch_time: 22.0
  brake_force: 0.0             # [N] free spooling without friction
  radius: 0.1                  # r_w [m]
  height: 0.02                 # h_w [m]
  mass: 0.1                    # m_w [kg]
tether:
  enabled: true
  radius: 3.0e-3               # r_t [m]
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
  asset: asteroid_bennu_like
  # 25 m from the chaser: the chaser's centre is at z = 0.1 + 1.0 above the stowed net
  position: [0.0, 0.0, -23.9]
  orientation_deg: [0.0, 0.0, 0.0]
  angular_velocity_deg_s: [0.0, 0.0, 0.0229183]   # 4e-4 rad/s about its major inertia axis (z; I_y = I_z)
  material: rock               # E 50 GPa, nu 0.25, mu 0.2
contact:
  linear_reference_speed: 2.5
closing:
  kind: corner
  activation_time: 22.0
  reel_rate: 0.5
  tension_limit: 100.0         # netsim's choice: 4 kg corner masses
sim:
  duration: 60.0               # t_f [s] (S10)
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
