# S4 Monte-Carlo on the reference engine: the same perturbations as capture_cylinder_mc.yaml
# (same seed and axes: its first samples), for two normal-force models without friction. A reference
# S4 run takes 7-15 min on this machine (scipy's stepper with numpy contact functions), so the sample is
# small: it shows whether the reference's spread is of the MuJoCo spread's size, not its shape.
#   netsim sweep configs/sweeps/capture_cylinder_mc_reference.yaml --out runs/sweeps/s4_mc_reference --workers 2
name: capture_cylinder_mc_reference
base: ../capture_cylinder.yaml
set: [engine=reference]
seed: 4
samples: 3
axes:
  - zip:
      - {path: label.contact_model, values: [hunt_crossley_frictionless, kelvin_voigt_frictionless]}
      - {path: contact.normal_model, values: [hunt_crossley, kelvin_voigt]}
      - {path: contact.friction, values: [none, none]}
  - {path: "ejection.perturbation.corner_speed_factors[0]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[1]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[2]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[3]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "target.centre[0]", distribution: {kind: uniform, low: -0.001, high: 0.001}}
  - {path: "target.centre[1]", distribution: {kind: uniform, low: -0.001, high: 0.001}}
metrics: [first_contact_s, closure_s, reopening_s, enclosed_duration_s, max_target_contacts, max_node_contacts,
          node_15_max_normal_force_N, node_9_max_normal_force_N, energy_balance_rel_error, wall_time_s]
