# the cable net's energy books (S1c, 4 sections, no bending). The predictive law's two step-level
# corrections, each on and off, at three steps: the reach (sim.thread_reach_speed, a section a kick within the
# step carries taut gets its row in the step) and the turning term (sim.thread_turning_stretch, a section's row
# built for the turning chord's second-order lengthening; netsim/laws/tendon_limit.py, "Turning").
#   netsim sweep configs/sweeps/cable_books.yaml --out runs/sweeps/cable_books --workers 2
#   netsim sweep-plot runs/sweeps/cable_books --into docs/notes/cable_net.md
name: cable_books
description: "S1c cable net (4 sections): the books' rise with the reach and the turning term, three steps"
base: ../deploy_5m_fine.yaml
set: [net.model=cable, net.cable_sections=4, net.knot_length=0.005, sim.solver=pgs, sim.solver_tolerance=1e-10,
      sim.solver_iterations=200, output.period=0.01]
axes:
  - {path: sim.timestep, values: [1.0e-3, 5.0e-4, 2.0e-4]}
  - {path: sim.thread_reach_speed, values: [0.0, 1.0]}
  - {path: sim.thread_turning_stretch, values: [false, true]}
metrics: [mouth_area_max_ratio, time_of_max_area_s, energy_balance_rel_error, mechanical_energy_max_rise_rel,
          momentum_drift_rel, wall_time_s]
table:
  title: "S1c cable net: the books' rise with the reach and the turning term"
  columns:
    - {label: "step [s]", value: sim.timestep, format: "{:.0e}"}
    - {label: "reach [m/s]", value: sim.thread_reach_speed, format: "{:g}"}
    - {label: turning term, value: sim.thread_turning_stretch, format: yesno}
    - {label: "A_max / L²", value: mouth_area_max_ratio, format: "{:.3f}"}
    - {label: "balance / E0", value: energy_balance_rel_error, format: "{:.0e}"}
    - {label: "mechanical-energy rise / E0", value: mechanical_energy_max_rise_rel, format: "{:.1e}"}
    - {label: momentum drift, value: momentum_drift_rel, format: "{:.0e}"}
    - {label: "wall [s]", value: wall_time_s, format: "{:.0f}"}
