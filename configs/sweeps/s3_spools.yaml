# S3 (docs/models/scenarios.md S3): the 22 m net with chaser, tether and winch under the winch controls D1-D6,
# and the net without a tether, with each spool model (winch.spool: static, the source's; split, the cable split off the
# line at the port: -V split_spool; drum, netsim's turning drum: -V drum_spool), at the shipped 1e-3 s step and at 2e-4 s.
#   netsim sweep configs/sweeps/s3_spools.yaml --out runs/sweeps/s3_spools --workers 2
#   netsim sweep-plot runs/sweeps/s3_spools          # -> plots/s3_spools.md and .png
name: s3_spools
description: "S3: deployment of the tethered 22 m net under the winch controls, the three spool models, two steps"
base: ../deploy_tether_22m.yaml
axes:
  - {path: sim.timestep, values: [1.0e-3, 2.0e-4]}
  - zip:
      - {path: label.spool, values: [none, static, static, static, static, static, static, split, split, split, split,
                                     split, split, drum, drum, drum, drum, drum, drum]}
      - {path: label.control, values: [no tether, D1, D2, D3, D4, D5, D6, D1, D2, D3, D4, D5, D6, D1, D2, D3, D4, D5, D6]}
      - {path: tether.enabled, values: [false, true, true, true, true, true, true, true, true, true, true, true, true,
                                        true, true, true, true, true, true]}
      - {path: winch.control, values: [D1, D1, D2, D3, D4, D5, D6, D1, D2, D3, D4, D5, D6, D1, D2, D3, D4, D5, D6]}
      - path: variants
        values: [[], [], [], [], [], [], [], [split_spool], [split_spool], [split_spool], [split_spool], [split_spool],
                 [split_spool], [drum_spool], [drum_spool], [drum_spool], [drum_spool], [drum_spool], [drum_spool]]
metrics: [mouth_area_max_ratio, time_of_max_area_s, effective_period_s, distance_travelled_m, max_tether_tension_N,
          max_tether_tension_after_switch_N, tether_length_final_m, momentum_drift_rel, mechanical_energy_max_rise_rel,
          energy_balance_rel_error, pickup_loss_rel, release_energy_rel, motor_work_J, wall_time_s]
table:
  title: "S3: the tethered 22 m net, the three spool models"
  columns:
    - {label: "step [s]", value: sim.timestep, format: "{:.0e}"}
    - {label: spool, value: label.spool}
    - {label: control, value: label.control}
    - {label: A_max/L², value: mouth_area_max_ratio, format: "{:.3f}"}
    - {label: "at [s]", value: time_of_max_area_s, format: "{:.2f}"}
    - {label: "effective period [s]", value: effective_period_s, format: "{:.2f}"}
    - {label: "distance travelled [m]", value: distance_travelled_m, format: "{:.2f}"}
    - {label: "max tether T [N]", value: max_tether_tension_N, format: "{:.1f}"}
    - {label: "max T after t_w [N]", value: max_tether_tension_after_switch_N, format: "{:.1f}"}
    - {label: "paid out [m]", value: tether_length_final_m, format: "{:.1f}"}
    - {label: momentum drift, value: momentum_drift_rel, format: "{:.1e}"}
    - {label: energy rise / E0, value: mechanical_energy_max_rise_rel, format: "{:.1e}"}
    - {label: balance / E0, value: energy_balance_rel_error, format: "{:.1e}"}
    - {label: pick-up loss / E0, value: pickup_loss_rel, format: "{:.2f}"}
    - {label: "release transfer / E0", value: release_energy_rel, format: "{:.3f}"}
    - {label: "motor work [J]", value: motor_work_J, format: "{:.2f}"}
    - {label: "wall [s]", value: wall_time_s, format: "{:.0f}"}
    - {label: status, value: status}
  figure:
    kind: bars
    group: label.control
    series: [label.spool, sim.timestep]
    values: [mouth_area_max_ratio, distance_travelled_m, max_tether_tension_N]
