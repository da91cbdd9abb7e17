# S6 — Zenit-2 stage 2 capture with the tether controls C1-C6, non-rotating (docs/models/scenarios.md
# S6; docs/models/chaser_tether_winch.md#chaser controls, §11 target; scenes/zenit2/). System as S3 (configs/deploy_tether_22m.yaml).
#   netsim run configs/zenit_tether_controls.yaml --set winch.control=C3
#   netsim sweep configs/sweeps/s6_spools.yaml --out runs/sweeps/s6_spools          (C1-C6: first contact, beyond-distal windows, closure, re-opening,
#                                      peak tether tension)
name: zenit_tether_controls
description: "S6: 22 m tethered net against a non-rotating Zenit-2 stage 2, capture controls C1-C6, 60 s"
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
  control: C1                  # C1 free throughout; C2-C6 reel in or pay out in a window (docs/models/chaser_tether_winch.md#chaser)
  switch_time: 17.0            # t_w [s]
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
  asset: zenit2                # thick-walled open tube 10.2 m x 3.9 m with an aft bulkhead and the RD-120 bell
  # axis along the ejection direction, centred under the net 20 m from the net plane, engine end away
  # from the net: the CoM (body z = -1.183) at 21.183 m. The source's "top face 15.9 m away" does not fit
  # a 10.2 m tube centred at 20 m (it would be 14.9 m): scenes/zenit2/README.md.
  position: [0.0, 0.0, -21.183]
  orientation_deg: [0.0, 0.0, 0.0]
  angular_velocity_deg_s: [0.0, 0.0, 0.0]   # non-rotating (S6)
  material: aluminium
contact:
  node_node: false
  static_friction_al_al: 0.42  # docs/models/targets.md#target-bodies: Al-Al 0.42-0.45, Al-net 0.15-0.19 (S4's values)
  static_friction_al_net: 0.19
  linear_reference_speed: 2.5  # netsim's choice: the corner masses' ejection speed sizes the linear model
sim:
  duration: 60.0               # t_f [s] (S6)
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
  drum_spool: {winch.spool: drum}  # netsim's alternative: the cable wound on the turning drum
  split_spool: {winch.spool: split}  # the cable split off the line at the port, keeping its speed
