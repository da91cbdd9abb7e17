# S5 robustness study (docs/models/scenarios.md S5): the 20 m net thrown at the tumbling Apollo-like
# stage, both scenarios, nominal and every perturbation of the published list, with the source's knots-only
# net and with the net that cannot cut through (label.net: knots, skin), classified by
# netsim.metrics.capture: envelopment / envelopment >= 10 s / slip-off / fly-away. Each point is
# `netsim run configs/apollo_tumbling.yaml -V <variants>`; scenario 2 is the `scenario2` variant, and
# uses x-offsets for the combined cases and its own attitude for the rotations (as the source).
#   netsim sweep configs/sweeps/robustness.yaml --out runs/sweeps/robustness --workers 2
#   netsim sweep-plot runs/sweeps/robustness          # -> plots/robustness_table.md and .png
name: robustness
base: ../apollo_tumbling.yaml
axes:
  - zip:
      - {path: label.scenario, values: [1, 2, 1, 2, 1, 2, 1, 2, 1, 2, 1, 2, 1, 2, 1, 2, 1, 2, 1, 2, 1, 2, 1, 2, 1, 2]}
      - path: label.case
        values:
          - nominal
          - nominal
          - partial CM failure
          - partial CM failure
          - total CM failure
          - total CM failure
          - 2 m offset in x
          - 2 m offset in x
          - 4 m offset in x
          - 4 m offset in x
          - 2 m offset in y
          - 2 m offset in y
          - 4 m offset in y
          - 4 m offset in y
          - rotated 10 deg about x
          - rotated 10 deg about x
          - rotated 20 deg about x
          - rotated 20 deg about x
          - 2 m distance error
          - 2 m distance error
          - 2 m offset + partial failure
          - 2 m offset + partial failure
          - 4 m offset + partial failure
          - 4 m offset + partial failure
          - 2 m offset + 20 deg rotation
          - 2 m offset + 20 deg rotation
      - path: variants
        values:
          - []
          - [scenario2]
          - [partial_cm_failure]
          - [scenario2, partial_cm_failure]
          - [total_cm_failure]
          - [scenario2, total_cm_failure]
          - [x_offset_2m]
          - [scenario2, x_offset_2m]
          - [x_offset_4m]
          - [scenario2, x_offset_4m]
          - [y_offset_2m]
          - [scenario2, y_offset_2m]
          - [y_offset_4m]
          - [scenario2, y_offset_4m]
          - [rotated_10deg]
          - [scenario2, s2_rotated_10deg]
          - [rotated_20deg]
          - [scenario2, s2_rotated_20deg]
          - [distance_error_2m]
          - [scenario2, distance_error_2m]
          - [y_offset_2m_partial]
          - [scenario2, x_offset_2m_partial]
          - [y_offset_4m_partial]
          - [scenario2, x_offset_4m_partial]
          - [offset_2m_rotated_20deg]
          - [scenario2, s2_offset_2m_rotated_20deg]
  # the source's knots-only net beside the net that cannot cut through (the headline's model set, -V skin)
  - zip:
      - {path: label.net, values: [knots, skin]}
      - {path: net.thread_contact, values: [knots, skin]}
      - {path: contact.skin_reach_speed, values: [0.0, 1.0]}
      - {path: sim.thread_reach_speed, values: [0.0, 1.0]}
      - {path: sim.thread_retries, values: [0, 2]}
      - {path: sim.thread_retry_energy, values: [0.0, 1.0e-3]}
metrics: [first_contact_s, envelopment_s_com_in_hull, envelopment_duration_s_com_in_hull, slip_off_s_com_in_hull,
          capture_outcome_com_in_hull, envelopment_s_quality_index, envelopment_duration_s_quality_index,
          slip_off_s_quality_index, capture_outcome_quality_index, sufficient_for_closure, slip_off, fly_away,
          capture_outcome, max_capture_quality, capture_quality_at_first_contact, max_target_contacts,
          threads_through_target_max, thread_penetration_max_m, mechanical_energy_max_rise_rel, energy_balance_rel_error,
          momentum_drift_rel, wall_time_s]
table:
  title: "S5: robustness of the 20 m net against the tumbling Apollo-like stage, both nets, both envelopment criteria"
  columns:
    - {label: scenario, value: label.scenario}
    - {label: case, value: label.case}
    - {label: net, value: label.net}
    - {label: "first contact [s]", value: first_contact_s, format: "{:.2f}"}
    - {label: "CoM in hull: envelopment [s]", value: envelopment_s_com_in_hull, format: "{:.2f}"}
    - {label: "longest [s]", value: envelopment_duration_s_com_in_hull, format: "{:.1f}"}
    - {label: "slip-off [s]", value: slip_off_s_com_in_hull, format: "{:.2f}"}
    - {label: outcome, value: capture_outcome_com_in_hull}
    - {label: "quality index: envelopment [s]", value: envelopment_s_quality_index, format: "{:.2f}"}
    - {label: "longest [s]", value: envelopment_duration_s_quality_index, format: "{:.1f}"}
    - {label: "slip-off [s]", value: slip_off_s_quality_index, format: "{:.2f}"}
    - {label: outcome, value: capture_outcome_quality_index}
    - {label: index at first contact, value: capture_quality_at_first_contact, format: "{:.2f}"}
    - {label: max index, value: max_capture_quality, format: "{:.2f}"}
    - {label: max contacts, value: max_target_contacts}
    - {label: threads through, value: threads_through_target_max}
    - {label: "deepest [m]", value: thread_penetration_max_m, format: "{:.3f}"}
    - {label: "rise / E0", value: mechanical_energy_max_rise_rel, format: "{:.0e}"}
    - {label: momentum drift, value: momentum_drift_rel, format: "{:.0e}"}
    - {label: "wall [s]", value: wall_time_s, format: "{:.0f}"}
    - {label: status, value: status}
