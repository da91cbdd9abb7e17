# S4 Monte-Carlo: the fixed-cylinder capture under millimetre-scale ejection errors, per
# MuJoCo contact model. A single S4 run is one sample of a chaotic process (README, S4); this gives the
# distribution of the first-contact, closure and re-opening times instead.
#   netsim sweep configs/sweeps/capture_cylinder_mc.yaml --out runs/sweeps/s4_mc --workers 2
# Perturbations (netsim's choice, after the issue's example): each corner mass's speed jittered by
# 0.1 % (normal, independent per corner) and the cylinder offset by up to 1 mm in x and y (uniform).
# Every contact model sees the same draws (common random numbers): differences between the models
# are paired, not confounded with the perturbations. The reference engine's counterpart, with the
# same first samples, is capture_cylinder_mc_reference.yaml.
name: capture_cylinder_mc
base: ../capture_cylinder.yaml
set: [engine=mujoco]
seed: 4
samples: 100
axes:
  - zip:
      - {path: label.contact_model, values: [implicit_coulomb, implicit_frictionless, resolved_coulomb, resolved_frictionless]}
      - {path: contact.mujoco_law, values: [implicit, implicit, resolved, resolved]}
      - {path: contact.friction, values: [bristle, none, bristle, none]}   # bristle -> MuJoCo's Coulomb cone
  - {path: "ejection.perturbation.corner_speed_factors[0]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[1]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[2]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[3]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "target.centre[0]", distribution: {kind: uniform, low: -0.001, high: 0.001}}
  - {path: "target.centre[1]", distribution: {kind: uniform, low: -0.001, high: 0.001}}
metrics: [first_contact_s, closure_s, reopening_s, enclosed_duration_s, max_target_contacts, max_node_contacts,
          node_15_max_normal_force_N, node_9_max_normal_force_N, energy_balance_rel_error, wall_time_s]
