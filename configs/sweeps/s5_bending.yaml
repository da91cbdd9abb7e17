# S5 (the tumbling Apollo-like stage, both scenarios) with and without the threads' bending,
# docs/models/bending.md#augmented-model: does the capture classification change? The standard net, the solid-rod limit and the
# measured Technora braid, classified by both envelopment criteria.
#   netsim sweep configs/sweeps/s5_bending.yaml --out runs/sweeps/s5_bending --workers 2
#   netsim sweep-plot runs/sweeps/s5_bending
name: s5_bending
description: "S5 both scenarios, with and without bending threads"
base: ../apollo_tumbling.yaml
axes:
  - zip:
      - {path: label.scenario, values: [1, 2]}
      - {path: variants, values: [[], [scenario2]]}
  - zip:
      - {path: label.braid, values: [none, solid rod, measured]}
      - {path: net.bending, values: [none, solid_rod, given]}
metrics: [first_contact_s, capture_outcome_com_in_hull, capture_outcome_quality_index, envelopment_duration_s,
          envelopment_duration_s_quality_index, max_capture_quality, max_target_contacts, energy_balance_rel_error,
          momentum_drift_rel, wall_time_s]
table:
  title: "S5 with bending threads: capture outcome by both envelopment criteria"
  columns:
    - {label: scenario, value: label.scenario}
    - {label: braid, value: label.braid}
    - {label: "first contact [s]", value: first_contact_s, format: "{:.2f}"}
    - {label: "outcome (index)", value: capture_outcome_quality_index, format: text}
    - {label: "enveloped (index) [s]", value: envelopment_duration_s_quality_index, format: "{:.1f}"}
    - {label: "outcome (CoM)", value: capture_outcome_com_in_hull, format: text}
    - {label: "enveloped (CoM) [s]", value: envelopment_duration_s, format: "{:.1f}"}
    - {label: "max quality", value: max_capture_quality, format: "{:.2f}"}
    - {label: "max contacts", value: max_target_contacts, format: "{:.0f}"}
    - {label: "balance / E0", value: energy_balance_rel_error, format: "{:.1e}"}
    - {label: "wall [s]", value: wall_time_s, format: "{:.0f}"}
