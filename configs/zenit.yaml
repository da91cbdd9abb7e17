# S7 — the headline mission: the tethered 22 m net captures a Zenit-2 stage 2 and the tether-actuated
# closing mechanism cinches it shut (docs/models/scenarios.md S7; docs/models/closing.md#cords-and-rings; scenes/zenit2/).
#   netsim run configs/zenit.yaml                      (the README quick start)
#   netsim run configs/zenit.yaml -V many_rings        (a ring at every side knot instead of the published 3)
#   netsim sweep configs/sweeps/s7_s9.yaml --out runs/sweeps/s7_s9   (S7 steps, S9; S8/S10: closures.yaml)
# Every value is the published input unless a comment says it is netsim's choice.
name: zenit
description: "S7: 22 m net, 1600 kg chaser, tether-actuated closure (4 cords through rings) on a Zenit-2 stage 2, 120 s"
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
  # netsim's choice, the most physical of its models: the threads' collision skin meets the stage's hulls, so a
  # thread cannot cut through the tube wall the way the source's knots-only net does; -V knots runs the source's
  thread_contact: skin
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
  control: C1                  # free; the closing activation switches it to the PD law below (closing:)
  # docs/models/closing.md#cords-and-rings: dL_t/dt = -(K_P d + K_D dd/dt), reeling in, d = the cords' length along the mouth;
  # K_P = 0.1 1/s, K_D = -0.01 in the source's reel-in convention (here pd_kp = -K_P, pd_kd = -K_D)
  pd_quantity: cord_perimeter
  pd_setpoint: 0.0
  pd_kp: -0.1
  pd_kd: 0.01
  tension_limit: 1.0           # lock the winch whenever a closing cord's tension exceeds 1 N
  tension_lock: relay          # the source's lock, read each step; -V take_up_lock: its sliding mode
  max_rate: 2.0                # [m/s] the reel rate stays under 2 m/s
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
  asset: zenit2
  # axis parallel to the x-y plane (body z -> world -y), the CoM at the source's (0.55, 1.733, -15) in
  # its frame (origin at the stowed net's first node): (0, 1.183, -15) here, the tube centred under the net
  position: [0.0, 1.183, -15.0]
  orientation_deg: [90.0, 0.0, 0.0]
  angular_velocity_deg_s: [0.0, 0.0, 0.0]
  material: aluminium
contact:
  static_friction_al_al: 0.42
  static_friction_al_net: 0.19
  linear_reference_speed: 2.5  # netsim's choice: the corner masses' ejection speed sizes the linear model
  # netsim's choice: a thread's contact with the stage is found up to 1 m/s x h (2 mm) before it touches, and
  # its row pushes only in a step that would carry it in (netsim/contact/speculative.py). Found only once sunk
  # in, the threads lying across the stage rattled on it at ~1 m/s, up to 2.5 mm deep, and fed the books
  # (docs/notes/cable_net.md, "Speculative skin contacts"); -V skin_late_contacts runs without it
  skin_reach_speed: 1.0
closing:
  kind: tether                 # 4 cords on the chaser's winch: port -> central knot -> net corner -> side rings -> next corner
  rings: published             # the source's 3 rings per cord (centre, corner, side middle); -V many_rings
  cord_radius: 1.0e-3          # netsim's choice (the source gives none): a 1 mm Technora-like cord
  cord_young_modulus: 70.0e+9
  slack: 1.0                   # rest length = the route in the flat deployed net
  tether_line: cords           # the cords are the line from the winch (the tether runs through the central ring)
  # the source reels in from 15 s; netsim ties the reel-in to the net instead of the clock: it starts 5 s
  # after the first net-stage contact (14.2 s), when the net has wrapped the stage (~19 s)
  activation: contact
  activation_delay: 5.0
# d_ch 0.1 m (the realistic stand-off): the source's 7.25 m was a limitation of its engine
sim:
  duration: 120.0              # t_f [s] (S7)
  # netsim's choice: 2 ms (the source's step was 1 ms). The capture does not depend on it: closure at
  # 19.54 / 19.44 / 19.46 s and enclosed to the end at 2e-3 / 1e-3 / 5e-4 s (docs/scenarios/s07.md), and 2 ms
  # keeps the 120 s run within the quick start's two minutes; -V step_1e-3, -V step_5e-4
  timestep: 2.0e-3
  thread_law: predictive
  # the predictive law's reach (netsim/laws/tendon_limit.py, "Reach"): a slack thread that a kick of up to 1 m/s
  # within the step would carry taut gets its row in the step, so a knot a contact or a cord kicks meets its threads'
  # springs in the same solve. It takes the books' rise from 3.7e-3 to 1.6e-4 E0 for 1.26x the run wall time
  # (93.6 -> 118.0 s, docs/notes/validation.md); -V no_reach runs without it (the tables of docs/notes/results.md ran so)
  thread_reach_speed: 1.0
  # a step that carried threads taut without their rows (the corner threads under the cords' kicks, at up to 5 m/s,
  # beyond the reach) and whose missed springs hold more than 1 mJ is taken again with those rows, up to twice
  # (netsim/laws/tendon_limit.py, "Retry"): on the skinned headline the rise falls from 3.7e-2 to 1.8e-3 E0
  # for 1.05x the wall time (docs/notes/validation.md)
  thread_retries: 2
  thread_retry_energy: 1.0e-3
  integrator: euler
  # pgs, the dual solve: its contact forces are exactly those that moved the bodies (no residual to book); newton
  # takes 1.21x less wall time here, and the work its unconverged residual does is booked (1.5e-4 E0 in 30 s); it
  # has not run the 20-draw Monte-Carlo (BENCHMARKS.md, "The headline's solver")
  solver: pgs
  solver_tolerance: 1.0e-8
  solver_iterations: 200
output:
  period: 0.04                 # [s]
variants:
  drum_spool: {winch.spool: drum}  # netsim's alternative: the cable wound on the turning drum
  split_spool: {winch.spool: split}  # the cable split off the line at the port, keeping its speed
  many_rings: {closing.rings: every_node}
  # pgs stopped at 1e-6 instead of 1e-8: half the iterations a step (23.8 against 47.6 on average) and 1.60x less run
  # wall time, side by side on one machine, with the same capture (enclosed 100.6 s, no thread through) and the books
  # still within the headline's bounds (rise 1.1e-4 against 3.3e-5 E0; 102 steps taken again against 13):
  # BENCHMARKS.md, "The headline's solver"
  solve_1e-6: {sim.solver_tolerance: 1.0e-6}
  # newton's sparse primal solve does not sweep the stage's dense block of contact rows: 2.5x cheaper a step in the
  # bag, dearer before it (BENCHMARKS.md, "The headline's solver")
  solve_newton: {sim.solver: newton, sim.solver_tolerance: 1.0e-10, sim.solver_iterations: 50}
  step_1e-3: {sim.timestep: 1.0e-3}
  step_5e-4: {sim.timestep: 5.0e-4}
  # the cable net (docs/models/cable_net.md#cable-model, docs/notes/cable_net.md): 4 sections per thread with the thread's mass along it, and the
  # threads' collision skin; 5e-4 s (the sections' axial mode), pgs 1e-10 (cg does not converge on the sections),
  # and the predictive law's turning term (the sections' books, docs/notes/cable_net.md; the reach is the headline's own)
  cable_net: {net.model: cable, net.cable_sections: 4, net.thread_contact: skin, sim.timestep: 5.0e-4,
              sim.solver_tolerance: 1.0e-10, sim.thread_turning_stretch: true}
  # the fast cable net: 2 sections per thread at 1 ms with a reach of 10 m/s (their light middle points are kicked
  # within a step; S9 at >= 0.25x real time, docs/notes/cable_net.md, "S9 at a quarter of real time")
  cable_net_fast: {net.model: cable, net.cable_sections: 2, net.thread_contact: skin, sim.timestep: 1.0e-3,
                   sim.solver_tolerance: 1.0e-10, sim.thread_reach_speed: 10.0, sim.thread_turning_stretch: true}
  # the source's lumped net: only the knots' spheres meet the stage, so its threads pass through the tube (a belt,
  # not a bag: docs/notes/validation.md); the tables that reproduce the source's run with it
  knots: {net.thread_contact: knots}
  skin: {net.thread_contact: skin}  # the default, by name: a sweep sets it beside -V knots
  # the skin's contacts found only once a thread has sunk in (cheaper: a third of the wall time, but the threads
  # across the stage rattle on it, up to 2.5 mm deep, and the books rise by 3.7e-2 E0)
  skin_late_contacts: {contact.skin_reach_speed: 0.0}
  # the stage decomposed as drawn (the tube wall in slabs cut along the body) instead of the solid the net can reach
  mesh_hulls: {target.decomposition.solid: mesh}
  # the hulls overlapped by up to 2 cm across the decomposition's cut faces (netsim/targets/seams.py): a knot or thread
  # pressed into a seam is pushed out of the surface instead of squeezed sideways between two hulls (the skinned
  # headline's chattering knot at the engine end, docs/notes/cable_net.md). It acts on the hulls of the mesh as drawn
  # (-V mesh_hulls -V seams): the reachable solid's hulls already overlap at their cuts and share no seam face
  seams: {target.seam_overlap: 0.02}
  # the predictive law without its reach (every table of docs/notes/results.md ran so)
  no_reach: {sim.thread_reach_speed: 0.0, sim.thread_retries: 0, sim.thread_retry_energy: 0.0}
  # a reach of 3 m/s: threads closing faster than the default 1 m/s within a step get their rows too
  reach: {sim.thread_reach_speed: 3.0}
  # instead of the reach, the step checked and taken again when it carried threads taut without their rows and
  # their springs hold more than 1 mJ (netsim/laws/tendon_limit.py, "Retry"): rise 2.0e-4 E0, 138 s, 6335 steps again
  retry: {sim.thread_reach_speed: 0.0, sim.thread_retries: 2, sim.thread_retry_energy: 1.0e-3}
  # the reach alone, without the retry
  no_retry: {sim.thread_retries: 0, sim.thread_retry_energy: 0.0}
  # the 1 N lock's sliding mode: reel per step no more than takes each cord to the limit, instead of the per-step
  # relay that jerks a cord to tens of N and back every few steps (docs/notes/validation.md, "the headline's energy")
  take_up_lock: {winch.tension_lock: take_up}
  # S12 (after the capture): resume the shipped run's end state, spin the stage up to 5 deg/s about its
  # long axis, take it into an 800 km orbit (radial +z: the chaser above the stage) with the chaser holding station
  # (thrusters, reaction wheels), 600 s more. The winch takes the towing law of s13_tow: the line tensioned to 5 N
  # for 30 s, then locked. A tension law left on reels the stage in whatever its set point (a constant pull on a
  # free stage accelerates it towards the chaser: 5 N reeled all 10 m in in 190 s), as the source's closing law
  # did (docs/notes/post_capture.md; --set takeover.winch=null runs it so):
  #   netsim run configs/zenit.yaml --out runs/zenit
  #   netsim run configs/zenit.yaml -V s12_detumble --from runs/zenit --out runs/s12
  s12_detumble: {sim.duration: 720.0, output.period: 0.2, orbit.enabled: true, orbit.altitude: 800.0e+3,
                 chaser.propulsion.enabled: true, takeover.target_angular_velocity_body_deg_s: [0.0, 0.0, 5.0],
                 takeover.winch: {mode: pd, pd_quantity: tether_tension, pd_setpoint: 5.0, pd_kp: 2.0e-2,
                                  tension_limit: 2.5, max_rate: 0.1, later: [{start: 150.0, mode: locked}]}}
  # S13: tow the captured stage. Resume the shipped run's end state at 120 s, in an 800 km orbit with
  # the chaser leading the stage along the retrograde direction (radial +x, normal +y: along-track is -z, so a
  # retrograde burn thrusts along +z, the line's direction). The winch takes a towing law: the PD on the line's
  # tension (the four cords' sum) to 5 N before the burn, reeling 0.02 m/s per N of error (the captured stage
  # drifts in at about 2 cm/s: a 5e-3 gain left the line slack at the burn's start, 0.02 holds it at 3.3 N), locked
  # while a cord carries more than 2.5 N; from the burn's start on the line is locked (netsim's choice: taut
  # before the burn, a fixed length under load and after it. A tension law left on reels in whenever the tow's
  # share is below its set point, and a tension held between two free bodies pulls them together: a 5 N tow
  # with the PD on through the burn, locked only at the cut-off, came within 0.79 m of the stage). Station keeping to 150 s, a retrograde burn from 150 s ramped
  # over 10 s and cut off at 210 s, then coasting to 300 s (the recoil). 100 N thrusters (netsim's choice, so
  # that the thrust sweep is not capped).
  #   netsim run configs/zenit.yaml -V s13_tow --from runs/zenit --out runs/s13
  #   netsim run configs/zenit.yaml -V skin -V seams -V s13_tow --from runs/zenit_skin_seams --out runs/s13_skin  (the bag)
  #   netsim sweep configs/sweeps/s13_tow.yaml --out runs/sweeps/s13_tow     (thrust, ramp, both captures)
  s13_tow: {sim.duration: 300.0, output.period: 0.1, orbit.enabled: true, orbit.altitude: 800.0e+3,
            orbit.radial_axis: [1.0, 0.0, 0.0], orbit.normal_axis: [0.0, 1.0, 0.0],
            chaser.propulsion.enabled: true, chaser.propulsion.max_thrust: 100.0,
            chaser.propulsion.schedule: [{start: 0.0, mode: station_keeping},
                                         {start: 150.0, mode: burn, thrust: 20.0, direction: [0.0, 0.0, 1.0], ramp: 10.0},
                                         {start: 210.0, mode: free}],
            takeover.winch: {mode: pd, pd_quantity: tether_tension, pd_setpoint: 5.0, pd_kp: 2.0e-2,
                             tension_limit: 2.5, max_rate: 0.1, later: [{start: 150.0, mode: locked}]}}
