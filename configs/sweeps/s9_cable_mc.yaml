# S9 (Envisat, 60 s) with the 4-section cable net at 1 ms (-V cable_net --set sim.timestep=1e-3, the
# variant's reach of 1 m/s and turning term), whose books closed to 1.2e-2 E0 on its one path: the same 4 draws of
# the 0.1 % corner-speed jitter as s9_cable_fast_mc.yaml (the same seed), so the two nets are read over the same draws.
#   netsim sweep configs/sweeps/s9_cable_mc.yaml --out runs/sweeps/s9_cable_mc --workers 2
#   netsim sweep-plot runs/sweeps/s9_cable_mc --into docs/notes/cable_net.md
name: s9_cable_mc
description: "S9 Envisat with the 4-section cable net at 1 ms: books and outcome over 4 draws of the corner-speed jitter"
base: ../envisat.yaml
variants: [cable_net]
set: [sim.timestep=1e-3]
seed: 19
samples: 4
axes:
  - {path: label.net, values: ["cable, 4 sections, 1 ms, reach 1 m/s"]}
  - {path: "ejection.perturbation.corner_speed_factors[0]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[1]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[2]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[3]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
metrics: [capture_outcome, captured_quality_index, captured_com_in_hull, enclosed_duration_s_com_in_hull, first_contact_s,
          max_target_contacts, threads_through_target_max, thread_penetration_max_m, momentum_drift_rel,
          energy_balance_rel_error, mechanical_energy_max_rise_rel, wall_time_s]
table:
  title: "S9 with the 4-section cable net at 1 ms (-V cable_net --set sim.timestep=1e-3): books and outcome over 4 draws of a 0.1 % corner-speed jitter"
  columns:
    - {label: draw, value: sample}
    - {label: outcome, value: capture_outcome}
    - {label: "captured (index ≥ 0.8)", value: captured_quality_index, format: yesno}
    - {label: "captured (CoM in hull)", value: captured_com_in_hull, format: yesno}
    - {label: "enclosed, CoM [s]", value: enclosed_duration_s_com_in_hull, format: "{:.1f}"}
    - {label: "first contact [s]", value: first_contact_s, format: "{:.2f}"}
    - {label: "max contacts", value: max_target_contacts}
    - {label: "threads through, most at once", value: threads_through_target_max}
    - {label: "deepest thread cut [m]", value: thread_penetration_max_m, format: "{:.4f}"}
    - {label: momentum drift, value: momentum_drift_rel, format: "{:.0e}"}
    - {label: balance / E0, value: energy_balance_rel_error, format: "{:.0e}"}
    - {label: "mechanical-energy rise / E0", value: mechanical_energy_max_rise_rel, format: "{:.1e}"}
    - {label: "wall [s]", value: wall_time_s, format: "{:.0f}"}
    - {label: status, value: status}
