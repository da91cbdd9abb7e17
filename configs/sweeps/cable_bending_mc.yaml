# does the measured braid's bending change the cable net's deployment? One run said 0.684 L²
# against 0.623 without bending (S1c, 4 sections, 5e-4 s), but the same net moves by 0.035 between two
# steps. The S4 study's 0.1 % corner-speed jitter, 8 draws each, the same draws in both groups.
#   netsim sweep configs/sweeps/cable_bending_mc.yaml --out runs/sweeps/cable_bending_mc --workers 2
#   netsim sweep-plot runs/sweeps/cable_bending_mc --into docs/notes/cable_net.md
name: cable_bending_mc
description: "S1c cable net (4 sections) with and without the braid's bending: A_max over 8 jittered draws"
base: ../deploy_5m_fine.yaml
set: [net.model=cable, net.cable_sections=4, net.knot_length=0.005, sim.timestep=5e-4, sim.solver=pgs,
      sim.solver_tolerance=1e-10, output.period=0.01]
seed: 19
samples: 8
axes:
  - zip:
      - {path: label.bending, values: [none, measured braid (given)]}
      - {path: net.bending, values: [none, given]}
  - {path: "ejection.perturbation.corner_speed_factors[0]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[1]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[2]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[3]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
metrics: [mouth_area_max_ratio, time_of_max_area_s, distance_travelled_m, energy_balance_rel_error, wall_time_s]
table:
  title: "S1c cable net, with and without the braid's bending: A_max over 8 draws of a 0.1 % corner-speed jitter"
  columns:
    - {label: bending, value: label.bending}
    - {label: draw, value: sample}
    - {label: "A_max / L²", value: mouth_area_max_ratio, format: "{:.3f}"}
    - {label: "time of A_max [s]", value: time_of_max_area_s, format: "{:.2f}"}
    - {label: "balance / E0", value: energy_balance_rel_error, format: "{:.0e}"}
    - {label: "wall [s]", value: wall_time_s, format: "{:.0f}"}
