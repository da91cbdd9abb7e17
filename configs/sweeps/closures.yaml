# S8 and S10 (docs/models/scenarios.md) with both closure models: closing.model cords (netsim's reeled
# cords through rings, the default) and source (the source's constant pull between adjacent closing-path
# nodes, latched within 1 m: -V source_closure), and the source model's sensitivity to its unpublished
# pull over 0.3, 1 and 3 N. Every run uses the static spool (the source's).
#   netsim sweep configs/sweeps/closures.yaml --out runs/sweeps/closures --workers 2 --keep-logs
#   netsim sweep-plot runs/sweeps/closures           # -> plots/closures.md and .png
name: closures
description: "S8 and S10: both closure models, and the source closure's pull"
axes:
  - zip:
      - {path: label.scenario, values: [S8 perimeter, S8 perimeter, S8 perimeter, S8 perimeter,
                                        S8 corner only, S8 corner only, S8 corner only, S8 corner only,
                                        S8 safety 1 (300 s), S8 safety 1 (300 s), S8 safety 2 (60 s), S8 safety 2 (60 s),
                                        S10 asteroid, S10 asteroid, S10 asteroid, S10 asteroid]}
      - {path: base, values: [../zenit_standard_closure.yaml, ../zenit_standard_closure.yaml, ../zenit_standard_closure.yaml,
                              ../zenit_standard_closure.yaml, ../zenit_standard_closure.yaml, ../zenit_standard_closure.yaml,
                              ../zenit_standard_closure.yaml, ../zenit_standard_closure.yaml, ../zenit_standard_closure.yaml,
                              ../zenit_standard_closure.yaml, ../zenit_standard_closure.yaml, ../zenit_standard_closure.yaml,
                              ../asteroid.yaml, ../asteroid.yaml, ../asteroid.yaml, ../asteroid.yaml]}
      - {path: label.closure, values: [cords, source, source, source, cords, source, source, source,
                                       cords, source, cords, source, cords, source, source, source]}
      - {path: closing.source_force, values: [1.0, 0.3, 1.0, 3.0, 1.0, 0.3, 1.0, 3.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.3, 1.0, 3.0]}
      - path: variants
        values: [[], [source_closure], [source_closure], [source_closure],
                 [corner_only], [corner_only, source_closure], [corner_only, source_closure], [corner_only, source_closure],
                 [safety_1], [safety_1, source_closure], [safety_2], [safety_2, source_closure],
                 [], [source_closure], [source_closure], [source_closure]]
metrics: [captured_quality_index, closure_time_s_quality_index, enclosed_duration_s_quality_index, escape_s_quality_index,
          capture_outcome_quality_index, captured_com_in_hull, closure_time_s_com_in_hull,
          enclosed_duration_s_com_in_hull, capture_outcome_com_in_hull, first_contact_s, max_capture_quality,
          final_net_target_distance_m, max_target_contacts, max_cord_tension_N, max_tether_tension_N,
          closing_latched_pairs, closing_pull_work_J, threads_through_target_max, min_chaser_target_clearance_m,
          chaser_attitude_excursion_deg, momentum_drift_rel, energy_balance_rel_error, mechanical_energy_max_rise_rel,
          wall_time_s]
table:
  title: "S8 and S10: the closure models side by side (static spool)"
  columns:
    - {label: scenario, value: label.scenario}
    - {label: closure, value: label.closure}
    - {label: "pull [N]", value: closing.source_force, format: "{:.1f}"}
    - {label: "captured (index ≥ 0.8)", value: captured_quality_index, format: yesno}
    - {label: "closure [s]", value: closure_time_s_quality_index, format: "{:.2f}"}
    - {label: "enclosed [s]", value: enclosed_duration_s_quality_index, format: "{:.1f}"}
    - {label: "escape [s]", value: escape_s_quality_index, format: "{:.2f}"}
    - {label: outcome, value: capture_outcome_quality_index}
    - {label: "captured (CoM in hull)", value: captured_com_in_hull, format: yesno}
    - {label: "enclosed, CoM [s]", value: enclosed_duration_s_com_in_hull, format: "{:.1f}"}
    - {label: "first contact [s]", value: first_contact_s, format: "{:.2f}"}
    - {label: max index, value: max_capture_quality, format: "{:.2f}"}
    - {label: "net-target distance at the end [m]", value: final_net_target_distance_m, format: "{:.1f}"}
    - {label: max contacts, value: max_target_contacts}
    - {label: "max cord T [N]", value: max_cord_tension_N, format: "{:.1f}"}
    - {label: latched pairs, value: closing_latched_pairs}
    - {label: "max tether T [N]", value: max_tether_tension_N, format: "{:.1f}"}
    - {label: threads through target, value: threads_through_target_max}
    - {label: "min chaser clearance [m]", value: min_chaser_target_clearance_m, format: "{:.2f}"}
    - {label: momentum drift, value: momentum_drift_rel, format: "{:.0e}"}
    - {label: "balance / E0", value: energy_balance_rel_error, format: "{:.0e}"}
    - {label: "wall [s]", value: wall_time_s, format: "{:.0f}"}
    - {label: status, value: status}
  figure: {kind: bars, group: label.scenario, series: [label.closure, closing.source_force],
           values: [enclosed_duration_s_quality_index, enclosed_duration_s_com_in_hull, final_net_target_distance_m]}
