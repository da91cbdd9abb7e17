# Outcome probabilities of S8 (both closures) and S10 with each closure model, under the S4
# study's jitter: each corner mass's speed times a factor drawn normal(1, 0.001), independently per
# corner, 20 draws, the same draws in every group. A single run is a sample: a 1.4e-12 relative change in
# the net's damping frequency turns an S8 escape at 48.6 s into a capture.
#   netsim sweep configs/sweeps/closures_mc.yaml --out runs/sweeps/closures_mc --workers 2
#   netsim sweep-plot runs/sweeps/closures_mc        # -> plots/closures_mc.md and .png
# Cost: 120 runs of 1-3 min of wall time each on 2 cores; points run draw by draw across the groups,
# so a study stopped early (and resumed by the same command) keeps its groups paired.
name: closures_mc
description: "S8 perimeter and corner-only, and S10, both closure models: outcomes over 20 draws"
seed: 17
samples: 20
axes:
  - zip:
      - {path: label.scenario, values: [S8 perimeter, S8 perimeter, S8 corner only, S8 corner only, S10 asteroid, S10 asteroid]}
      - {path: base, values: [../zenit_standard_closure.yaml, ../zenit_standard_closure.yaml, ../zenit_standard_closure.yaml,
                              ../zenit_standard_closure.yaml, ../asteroid.yaml, ../asteroid.yaml]}
      - {path: label.closure, values: [cords, source, cords, source, cords, source]}
      - {path: variants, values: [[], [source_closure], [corner_only], [corner_only, source_closure], [], [source_closure]]}
  - {path: "ejection.perturbation.corner_speed_factors[0]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[1]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[2]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[3]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
metrics: [captured_com_in_hull, captured_quality_index, capture_outcome_quality_index, capture_outcome_com_in_hull,
          closure_time_s, enclosed_duration_s, escape_s,
          final_net_target_distance_m, max_target_contacts, momentum_drift_rel, wall_time_s]
table:
  title: "S8 and S10: capture over 20 draws of a 0.1 % corner-speed jitter, both closure models"
  probabilities:
    group_by: [label.scenario, label.closure]
    outcome: [captured_quality_index, captured_com_in_hull]
  figure: {kind: probabilities}
