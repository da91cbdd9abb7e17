# S4 (docs/models/scenarios.md S4): the S1 net thrown onto the fixed cylinder, every normal-force model with and
# without friction on the reference engine, and MuJoCo's linear contact with and without friction.
#   netsim sweep configs/sweeps/capture_contact_models.yaml --out runs/sweeps/s4_models --workers 2 --keep-logs
#   netsim sweep-plot runs/sweeps/s4_models          # -> plots/capture_contact_models.md and .png
# Cost: a reference-engine run with the cylinder takes 10-15 min on this machine (scipy's stepper with
# numpy contact functions; README, limits): the whole study is about 2.5 h on 2 cores.
name: capture_contact_models
description: "S4: capture of a fixed cylinder, every contact model"
base: ../capture_cylinder.yaml
axes:
  - zip:
      - {path: engine, values: [reference, reference, reference, reference, reference, reference,
                                reference, reference, reference, reference, reference, reference, mujoco, mujoco]}
      - {path: contact.normal_model, values: [kelvin_voigt, hunt_crossley, herbert_mcwhannell, lee_wang,
                                              lankarani_nikravesh, zhang_sharf, kelvin_voigt, hunt_crossley,
                                              herbert_mcwhannell, lee_wang, lankarani_nikravesh, zhang_sharf,
                                              kelvin_voigt, kelvin_voigt]}
      - {path: contact.friction, values: [bristle, bristle, bristle, bristle, bristle, bristle,
                                          none, none, none, none, none, none, bristle, none]}
metrics: [first_contact_s, closure_s, reopening_s, max_target_contacts, node_15_max_normal_force_N,
          node_15_max_friction_force_N, node_9_max_normal_force_N, node_9_max_friction_force_N,
          energy_balance_rel_error, wall_time_s]
table:
  title: "S4: the net on a fixed cylinder (R 1 m, H 2 m), every contact model"
  columns:
    - {label: engine, value: engine}
    - {label: normal model, value: contact.normal_model}
    - {label: "friction (bristle: MuJoCo's Coulomb cone)", value: contact.friction}
    - {label: "first contact [s]", value: first_contact_s, format: "{:.2f}"}
    - {label: "closure [s]", value: closure_s, format: "{:.2f}"}
    - {label: "re-opening [s]", value: reopening_s, format: "{:.2f}"}
    - {label: max contacts, value: max_target_contacts}
    - {label: "node 15 max F_n [N]", value: node_15_max_normal_force_N, format: "{:.1f}"}
    - {label: "node 15 max F_t [N]", value: node_15_max_friction_force_N, format: "{:.2f}"}
    - {label: "node 9 max F_n [N]", value: node_9_max_normal_force_N, format: "{:.1f}"}
    - {label: "node 9 max F_t [N]", value: node_9_max_friction_force_N, format: "{:.2f}"}
    - {label: "energy balance (rel)", value: energy_balance_rel_error, format: "{:.1e}"}
    - {label: "wall [s]", value: wall_time_s, format: "{:.0f}"}
    - {label: status, value: status}
  figure: {kind: bars, group: contact.normal_model, series: [engine, contact.friction],
           values: [first_contact_s, closure_s, reopening_s]}
