# S7 (the headline's tether-actuated closure at three steps, and with a ring at every side knot) and S9
# (Envisat, perimeter closure) (docs/models/scenarios.md). S8 and S10, with both closure models: closures.yaml.
#   netsim sweep configs/sweeps/s7_s9.yaml --out runs/sweeps/s7_s9 --workers 2
#   netsim sweep-plot runs/sweeps/s7_s9              # -> plots/s7_s9.md and .png
name: s7_s9
description: "S7 tether-actuated closure (steps, rings) and S9 Envisat"
axes:
  - zip:
      - {path: label.run, values: ["S7 (shipped: 2e-3 s)", S7 at 1e-3 s, S7 at 5e-4 s, S7 many rings at 1e-3 s, S9 Envisat]}
      - {path: base, values: [../zenit.yaml, ../zenit.yaml, ../zenit.yaml, ../zenit.yaml, ../envisat.yaml]}
      - {path: variants, values: [[], [step_1e-3], [step_5e-4], [many_rings, step_1e-3], []]}
metrics: [captured_com_in_hull, closure_time_s, enclosed_duration_s, escape_s, first_contact_s, capture_outcome,
          captured_quality_index, enclosed_duration_s_com_in_hull, max_cord_tension_N, max_tether_tension_N, max_tension_N, max_reel_in_speed_m_s,
          threads_through_target_max, thread_penetration_max_m, min_chaser_target_clearance_m,
          chaser_attitude_excursion_deg, momentum_drift_rel, energy_balance_rel_error, wall_time_s]
table:
  title: "S7 and S9: closing mechanisms on Zenit-2 and Envisat"
  columns:
    - {label: run, value: label.run}
    - {label: "captured (index ≥ 0.8)", value: captured_quality_index, format: yesno}
    - {label: "captured (CoM in hull)", value: captured_com_in_hull, format: yesno}
    - {label: "enclosed, CoM [s]", value: enclosed_duration_s_com_in_hull, format: "{:.1f}"}
    - {label: "closure [s]", value: closure_time_s, format: "{:.2f}"}
    - {label: "enclosed, index [s]", value: enclosed_duration_s, format: "{:.1f}"}
    - {label: "escape [s]", value: escape_s, format: "{:.2f}"}
    - {label: "first contact [s]", value: first_contact_s, format: "{:.2f}"}
    - {label: outcome, value: capture_outcome}
    - {label: "max cord T [N]", value: max_cord_tension_N, format: "{:.1f}"}
    - {label: "max tether T [N]", value: max_tether_tension_N, format: "{:.1f}"}
    - {label: "max thread T [N]", value: max_tension_N, format: "{:.1f}"}
    - {label: "max reel-in [m/s]", value: max_reel_in_speed_m_s, format: "{:.2f}"}
    - {label: threads through target, value: threads_through_target_max}
    - {label: "deepest thread cut [m]", value: thread_penetration_max_m, format: "{:.2f}"}
    - {label: "min chaser clearance [m]", value: min_chaser_target_clearance_m, format: "{:.2f}"}
    - {label: "chaser attitude [deg]", value: chaser_attitude_excursion_deg, format: "{:.1f}"}
    - {label: momentum drift, value: momentum_drift_rel, format: "{:.0e}"}
    - {label: "wall [s]", value: wall_time_s, format: "{:.0f}"}
    - {label: status, value: status}
