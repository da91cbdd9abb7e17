# S9 with the 4-section cable net at 1 ms and the fast net's reach of 10 m/s (-V cable_net --set
# sim.timestep=1e-3 --set sim.thread_reach_speed=10): at the variant's 1 m/s its books rose by 0.05-20 E0 over the
# same 4 draws (s9_cable_mc.yaml, one draw diverged at the cinch). The same seed, the same draws.
#   netsim sweep configs/sweeps/s9_cable_reach_mc.yaml --out runs/sweeps/s9_cable_reach_mc --workers 2
#   netsim sweep-plot runs/sweeps/s9_cable_reach_mc --into docs/notes/cable_net.md
name: s9_cable_reach_mc
description: "S9 Envisat with the 4-section cable net at 1 ms and a 10 m/s reach: books and outcome over 4 draws of the corner-speed jitter"
base: ../envisat.yaml
variants: [cable_net]
set: [sim.timestep=1e-3, sim.thread_reach_speed=10.0]
seed: 19
samples: 4
axes:
  - {path: label.net, values: ["cable, 4 sections, 1 ms, reach 10 m/s"]}
  - {path: "ejection.perturbation.corner_speed_factors[0]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[1]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[2]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[3]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
metrics: [capture_outcome, captured_quality_index, captured_com_in_hull, enclosed_duration_s_com_in_hull, first_contact_s,
          max_target_contacts, threads_through_target_max, thread_penetration_max_m, momentum_drift_rel,
          energy_balance_rel_error, mechanical_energy_max_rise_rel, wall_time_s]
table:
  title: "S9 with the 4-section cable net at 1 ms, reach 10 m/s (-V cable_net --set sim.timestep=1e-3 --set sim.thread_reach_speed=10): books and outcome over 4 draws of a 0.1 % corner-speed jitter"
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
