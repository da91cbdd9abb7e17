# S8, S9 and S10 (docs/models/scenarios.md) on the net that cannot cut through (-V skin: the headline's model set)
# beside the source's knots-only net (-V knots is each config's shipped net): both closure models on Zenit-2's
# perimeter and corner-only closures, Envisat's perimeter closure and the asteroid's corner closure.
#   netsim sweep configs/sweeps/capture_skin.yaml --out runs/sweeps/capture_skin --workers 2
#   netsim sweep-plot runs/sweeps/capture_skin       # -> plots/capture_skin.md and .png
name: capture_skin
description: "S8, S9, S10: the threads' skin beside the knots-only net"
axes:
  - zip:
      - {path: label.scenario, values: [S8 perimeter, S8 perimeter, S8 corner only, S8 corner only,
                                        S8 perimeter, S8 perimeter, S8 corner only, S8 corner only,
                                        S9 Envisat, S9 Envisat, S10 asteroid, S10 asteroid]}
      - {path: base, values: [../zenit_standard_closure.yaml, ../zenit_standard_closure.yaml,
                              ../zenit_standard_closure.yaml, ../zenit_standard_closure.yaml,
                              ../zenit_standard_closure.yaml, ../zenit_standard_closure.yaml,
                              ../zenit_standard_closure.yaml, ../zenit_standard_closure.yaml,
                              ../envisat.yaml, ../envisat.yaml, ../asteroid.yaml, ../asteroid.yaml]}
      - {path: label.closure, values: [cords, cords, cords, cords, source, source, source, source,
                                       cords, cords, cords, cords]}
      - {path: label.net, values: [knots, skin, knots, skin, knots, skin, knots, skin, knots, skin, knots, skin]}
      - path: variants
        values: [[], [skin], [corner_only], [corner_only, skin],
                 [source_closure], [source_closure, skin], [corner_only, source_closure],
                 [corner_only, source_closure, skin], [], [skin], [], [skin]]
metrics: [captured_quality_index, closure_time_s_quality_index, enclosed_duration_s_quality_index, escape_s_quality_index,
          capture_outcome_quality_index, captured_com_in_hull, enclosed_duration_s_com_in_hull, first_contact_s,
          max_capture_quality, final_net_target_distance_m, max_target_contacts, max_cord_tension_N,
          threads_through_target_max, thread_penetration_max_m, min_chaser_target_clearance_m, momentum_drift_rel,
          energy_balance_rel_error, mechanical_energy_max_rise_rel, wall_time_s]
table:
  title: "S8, S9, S10: the threads' skin beside the knots-only net (static spool)"
  columns:
    - {label: scenario, value: label.scenario}
    - {label: closure, value: label.closure}
    - {label: net, value: label.net}
    - {label: "captured (index ≥ 0.8)", value: captured_quality_index, format: yesno}
    - {label: "closure [s]", value: closure_time_s_quality_index, format: "{:.2f}"}
    - {label: "enclosed [s]", value: enclosed_duration_s_quality_index, format: "{:.1f}"}
    - {label: outcome, value: capture_outcome_quality_index}
    - {label: "captured (CoM in hull)", value: captured_com_in_hull, format: yesno}
    - {label: "enclosed, CoM [s]", value: enclosed_duration_s_com_in_hull, format: "{:.1f}"}
    - {label: max index, value: max_capture_quality, format: "{:.2f}"}
    - {label: threads through, value: threads_through_target_max}
    - {label: "deepest [mm]", value: thread_penetration_max_m, format: "{:.2e}"}
    - {label: "max cord T [N]", value: max_cord_tension_N, format: "{:.1f}"}
    - {label: "min chaser clearance [m]", value: min_chaser_target_clearance_m, format: "{:.2f}"}
    - {label: momentum drift, value: momentum_drift_rel, format: "{:.0e}"}
    - {label: "balance / E0", value: energy_balance_rel_error, format: "{:.0e}"}
    - {label: "rise / E0", value: mechanical_energy_max_rise_rel, format: "{:.0e}"}
    - {label: "wall [s]", value: wall_time_s, format: "{:.0f}"}
    - {label: status, value: status}
  figure: {kind: bars, group: label.scenario, series: [label.closure, label.net],
           values: [enclosed_duration_s_quality_index, enclosed_duration_s_com_in_hull]}
