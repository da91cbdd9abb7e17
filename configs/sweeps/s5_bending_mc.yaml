# S5 scenario 2 with solid-rod threads flew away where the standard net never did in 20
# draws (docs/notes/validation.md, s5_nominal_mc: fly_away 0/20 under both criteria). The same 0.1 % corner-
# speed jitter, 10 draws, so the outcome is a frequency, not a sample.
#   netsim sweep configs/sweeps/s5_bending_mc.yaml --out runs/sweeps/s5_bending_mc --workers 2
#   netsim sweep-plot runs/sweeps/s5_bending_mc --into docs/notes/bending.md
name: s5_bending_mc
description: "S5 scenario 2 with solid-rod threads: capture outcome over 10 draws of the corner-speed jitter"
base: ../apollo_tumbling.yaml
variants: [scenario2]
set: [net.bending=solid_rod]
seed: 17
samples: 10
axes:
  - {path: label.braid, values: [solid rod]}
  - {path: "ejection.perturbation.corner_speed_factors[0]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[1]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[2]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[3]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
metrics: [first_contact_s, capture_outcome_com_in_hull, capture_outcome_quality_index, envelopment_duration_s,
          envelopment_duration_s_quality_index, max_target_contacts, wall_time_s]
table:
  title: "S5 scenario 2, solid-rod threads: capture outcome over 10 draws of a 0.1 % corner-speed jitter"
  probabilities:
    group_by: [label.braid]
    outcome: [capture_outcome_com_in_hull, capture_outcome_quality_index]
    order: [enveloped_sufficient, enveloped, slip_off, fly_away, contact, no_contact]
  figure: {kind: probabilities}
