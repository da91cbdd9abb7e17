# S6 (docs/models/scenarios.md S6): the tethered 22 m net against the non-rotating Zenit-2 stage under the capture
# controls C1-C6 (docs/models/chaser_tether_winch.md#chaser), with each spool model (static, the source's; split: -V split_spool; drum: -V drum_spool),
# at the shipped 1 ms step and again at 2e-4 s.
#   netsim sweep configs/sweeps/s6_spools.yaml --out runs/sweeps/s6_spools --workers 2
#   netsim sweep-plot runs/sweeps/s6_spools          # -> plots/s6_spools.md and .png
name: s6_spools
description: "S6: capture controls C1-C6 against the non-rotating Zenit-2, the three spool models"
base: ../zenit_tether_controls.yaml
axes:
  # every spool at the shipped 1 ms step, and again at 2e-4 s, which resolves the line's snap when a control reverses
  # the drum (S3's D2/D3: docs/scenarios/s03.md): the spools compared at one converged step
  - zip:
      - {path: sim.timestep, values: [1.0e-3, 1.0e-3, 1.0e-3, 1.0e-3, 1.0e-3, 1.0e-3, 1.0e-3, 1.0e-3, 1.0e-3, 1.0e-3, 1.0e-3, 1.0e-3,
                                     1.0e-3, 1.0e-3, 1.0e-3, 1.0e-3, 1.0e-3, 1.0e-3, 2.0e-4, 2.0e-4, 2.0e-4, 2.0e-4, 2.0e-4, 2.0e-4,
                                     2.0e-4, 2.0e-4, 2.0e-4, 2.0e-4, 2.0e-4, 2.0e-4, 2.0e-4, 2.0e-4, 2.0e-4, 2.0e-4, 2.0e-4, 2.0e-4]}
      - {path: label.spool, values: [static, static, static, static, static, static, split, split, split, split, split, split,
                                     drum, drum, drum, drum, drum, drum, split, split, split, split, split, split,
                                     drum, drum, drum, drum, drum, drum, static, static, static, static, static, static]}
      - {path: winch.control, values: [C1, C2, C3, C4, C5, C6, C1, C2, C3, C4, C5, C6,
                                     C1, C2, C3, C4, C5, C6, C1, C2, C3, C4, C5, C6,
                                     C1, C2, C3, C4, C5, C6, C1, C2, C3, C4, C5, C6]}
      - path: variants
        values: [[], [], [], [], [], [],
                 [split_spool], [split_spool], [split_spool], [split_spool], [split_spool], [split_spool],
                 [drum_spool], [drum_spool], [drum_spool], [drum_spool], [drum_spool], [drum_spool],
                 [split_spool], [split_spool], [split_spool], [split_spool], [split_spool], [split_spool],
                 [drum_spool], [drum_spool], [drum_spool], [drum_spool], [drum_spool], [drum_spool],
                 [], [], [], [], [], []]
metrics: [first_contact_s, beyond_distal_s, beyond_distal_total_s, closure_s, reopening_s, envelopment_s_com_in_hull,
          envelopment_s_quality_index, envelopment_duration_s_quality_index, capture_outcome_quality_index,
          capture_outcome_com_in_hull, max_tether_tension_N,
          min_chaser_target_clearance_m, momentum_drift_rel, energy_balance_rel_error, mechanical_energy_max_rise_rel,
          pickup_loss_rel, release_energy_rel, wall_time_s]
table:
  title: "S6: capture controls against the non-rotating Zenit-2, the three spool models"
  columns:
    - {label: "step [s]", value: sim.timestep, format: "{:.0e}"}
    - {label: spool, value: label.spool}
    - {label: control, value: winch.control}
    - {label: "first contact [s]", value: first_contact_s, format: "{:.2f}"}
    - {label: "corner masses beyond the distal plane [s]", value: beyond_distal_s, format: intervals}
    - {label: "total beyond [s]", value: beyond_distal_total_s, format: "{:.1f}"}
    - {label: "closure [s]", value: closure_s, format: "{:.2f}"}
    - {label: "re-opening [s]", value: reopening_s, format: "{:.2f}"}
    - {label: "envelopment, quality index [s]", value: envelopment_s_quality_index, format: "{:.2f}"}
    - {label: "longest [s]", value: envelopment_duration_s_quality_index, format: "{:.1f}"}
    - {label: outcome, value: capture_outcome_quality_index}
    - {label: "envelopment, CoM in hull [s]", value: envelopment_s_com_in_hull, format: "{:.2f}"}
    - {label: "outcome, CoM", value: capture_outcome_com_in_hull}
    - {label: "max tether T [N]", value: max_tether_tension_N, format: "{:.1f}"}
    - {label: "min chaser clearance [m]", value: min_chaser_target_clearance_m, format: "{:.2f}"}
    - {label: momentum drift, value: momentum_drift_rel, format: "{:.0e}"}
    - {label: "energy rise / E0", value: mechanical_energy_max_rise_rel, format: "{:.1e}"}
    - {label: "pick-up loss / E0", value: pickup_loss_rel, format: "{:.2f}"}
    - {label: "release transfer / E0", value: release_energy_rel, format: "{:.3f}"}
    - {label: "wall [s]", value: wall_time_s, format: "{:.0f}"}
    - {label: status, value: status}
  notes: "The quality-index columns use the envelopment threshold each run recorded (capture.envelopment_threshold in its config.yaml)."
  figure: {kind: bars, group: winch.control, series: [sim.timestep, label.spool],
           values: [beyond_distal_total_s, max_tether_tension_N, min_chaser_target_clearance_m]}
