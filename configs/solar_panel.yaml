# S9b — the solar-array-only case (docs/models/scenarios.md, S9): a fixed 4.9 x 7.2 x 0.12 m panel
# parallel to x-y; a 9 x 9 m net (Ns 5) starting flat and fully deployed above it, falling under gravity
# 9.81; corner-only closure at 1.5 s; the threads must wrap the panel edges.
#   netsim run configs/solar_panel.yaml                 # the lumped net: threads pass through the panel
#   netsim run configs/solar_panel.yaml -V cable_net    # the cable net with its collision skin
# Every value the scenario does not give is netsim's choice, said so below (S9's net, scaled to 9 m).
name: solar_panel
description: "S9b: a 9 m net dropped flat on a fixed 4.9 x 7.2 x 0.12 m solar array, corner-only closure at 1.5 s"
net:
  nodes_per_side: 5            # Ns (S9b) -> l0 = 9 m / 4 = 2.25 m, 29 nodes, 44 threads
  mesh_length: 2.25            # l0 [m]
  thread_radius: 0.5e-3        # r_net [m] (S9's)
  corner_thread_length: 3.182  # l_CT0 = sqrt(2) l0 [m] (docs/models/net.md#topology: usually)
  corner_thread_radius: 0.7e-3 # r_CT [m] (S9's)
  corner_mass: 0.5             # m_CM [kg] (S9's)
  knot_length: 0.0
  density: 1390.0              # rho_net [kg/m^3]
  young_modulus: 70.0e+9       # E_net [Pa]
  axial_damping_ratio: 0.106   # xi_a [-]
  damping_frequency: null      # computed (docs/models/net.md#thread-tension)
  corner_mass_density: 2700.0
ejection:
  stowing_ratio: 1.0           # "starting flat and fully deployed": every thread at its rest length
  corner_speed: 0.0            # dropped, not shot
  net_speed: 0.0
target:
  kind: rigid
  mesh: ../scenes/solar_panel/panel.stl   # the box itself (scenes/solar_panel/README.md)
  density: 2700.0              # aluminium; the panel is fixed, so its mass does not enter
  fixed: true
  position: [0.0, 0.0, -1.0]   # its top face 0.94 m below the net (netsim's choice): the net meets it at 4.3 m/s
  material: aluminium
contact:
  static_friction_al_al: 0.42
  static_friction_al_net: 0.19
  linear_reference_speed: 4.3  # the net's speed at the panel [m/s]
closing:
  kind: corner                 # corner-only closure (S9b)
  activation: time
  activation_time: 1.5         # [s] (S9b)
  reel_rate: 0.5               # [m/s] each corner winch (S8's)
  tension_limit: 20.0          # [N] (S8's)
sim:
  duration: 20.0               # [s] netsim's choice: the corners hang 5-7 m apart after the drop on cords of 13.5 m,
                               # so at 0.5 m/s the cords take up their slack by ~15 s
  timestep: 1.0e-3
  thread_law: predictive
  integrator: euler
  solver: pgs
  solver_tolerance: 1.0e-8
  solver_iterations: 200
  gravity: [0.0, 0.0, -9.81]
output:
  period: 0.01                 # [s]
variants:
  # the cable net (docs/models/cable_net.md#cable-model, netsim/net/cable.py): 4 sections per thread, the thread's mass along it, and the
  # threads' collision skin (contact.skin_law implicit); 5e-4 s (the sections' axial mode) with pgs 1e-10
  # with the predictive law's reach and turning term (their light, short sections' books: docs/notes/cable_net.md, "The
  # cable net's books"; at 1e-3 s its books break over jittered draws, configs/sweeps/s9_cable_mc.yaml: use -V cable_net_fast)
  cable_net: {net.model: cable, net.cable_sections: 4, net.thread_contact: skin, sim.timestep: 5.0e-4,
              sim.solver_tolerance: 1.0e-10, sim.thread_reach_speed: 1.0, sim.thread_turning_stretch: true}
  # the fast cable net: 2 sections per thread at 1 ms with a reach of 10 m/s (their light middle points are kicked
  # within a step; S9 at >= 0.25x real time, docs/notes/cable_net.md, "S9 at a quarter of real time")
  cable_net_fast: {net.model: cable, net.cable_sections: 2, net.thread_contact: skin, sim.timestep: 1.0e-3,
                   sim.solver_tolerance: 1.0e-10, sim.thread_reach_speed: 10.0, sim.thread_turning_stretch: true}
  resolved_skin: {net.thread_contact: skin, contact.skin_law: resolved}  # the skin at the knots' capped stiffness
  lumped_skin: {net.thread_contact: skin}   # the lumped net with the skin: contact along the threads, no mass there
