# docs/models/bending.md#augmented-model: how much the threads' bending changes S1c's deployment, against the mesh
# length (0.25, 0.5, 1 m: Ns 21, 11, 6) and the braid model: the standard net (none), the two rope
# limits (solid rod; independent fibres at packing 0.2, 0.3, 0.4) and the measured Technora braid
# (given EI = 1.34e-6 N m^2). Every run keeps its log: tools/bending_study.py pairs each with the
# standard run of the same mesh and gives the position RMSE between the two.
#   netsim sweep configs/sweeps/bending_sensitivity.yaml --out runs/sweeps/bending_sensitivity --keep-logs
#   netsim sweep-plot runs/sweeps/bending_sensitivity
#   python tools/bending_study.py --sweep runs/sweeps/bending_sensitivity   # RMSE table and figure
# Step 5e-4 s: the stiffest rotor mode (solid rod, 0.25 m mesh, ~1000 rad/s) needs h omega < 2; the
# areas agree with 2.5e-4 s to 1e-3 (docs/notes/bending.md).
name: bending_sensitivity
description: "S1c: the threads' bending against the mesh length and the braid model"
base: ../deploy_5m_fine.yaml
set: [sim.timestep=5e-4]
axes:
  - zip:
      - {path: net.mesh_length, values: [0.25, 0.5, 1.0]}
      - {path: net.nodes_per_side, values: [21, 11, 6]}
      - {path: net.corner_thread_length, values: [0.35355, 0.70711, 1.41421]}
  - zip:
      - {path: label.braid, values: [none, solid rod, "fibres 0.2", "fibres 0.3", "fibres 0.4", measured]}
      - {path: net.bending, values: [none, solid_rod, independent_fibres, independent_fibres, independent_fibres, given]}
      - {path: net.packing, values: [0.3425, 0.3425, 0.2, 0.3, 0.4, 0.3425]}
metrics: [mouth_area_max_ratio, time_of_max_area_s, effective_period_s, distance_travelled_m, net_height_at_max_area_m,
          mouth_diagonal_max_m, energy_balance_rel_error, mechanical_energy_max_rise_rel, momentum_drift_rel, wall_time_s]
table:
  title: "S1c: deployment with bending threads, by mesh length and braid model"
  columns:
    - {label: "l0 [m]", value: net.mesh_length, format: "{:.2f}"}
    - {label: braid, value: label.braid}
    - {label: A_max/L², value: mouth_area_max_ratio, format: "{:.3f}"}
    - {label: "at [s]", value: time_of_max_area_s, format: "{:.2f}"}
    - {label: "effective period [s]", value: effective_period_s, format: "{:.2f}"}
    - {label: "height at A_max [m]", value: net_height_at_max_area_m, format: "{:.2f}"}
    - {label: "balance / E0", value: energy_balance_rel_error, format: "{:.1e}"}
    - {label: "energy rise / E0", value: mechanical_energy_max_rise_rel, format: "{:.1e}"}
    - {label: "wall [s]", value: wall_time_s, format: "{:.1f}"}
  figure:
    kind: bars
    group: label.braid
    series: [net.mesh_length]
    values: [mouth_area_max_ratio, time_of_max_area_s]
