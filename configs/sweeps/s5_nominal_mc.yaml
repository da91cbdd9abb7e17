# Outcome probabilities of S5 nominal: a capture outcome from one run is a sample (a
# 1.4e-12 change of the damping frequency flipped an S5 case). Both scenarios' nominal cases under the
# S4 study's jitter: each corner mass's speed times a factor drawn normal(1, 0.001), independently per
# corner, 20 draws. Both envelopment criteria are read from the same runs (capture_outcome_com_in_hull,
# capture_outcome_quality_index). Each draw runs with the source's knots-only net and with the net that cannot
# cut through (label.net: knots, skin; the headline's model set), so the two nets meet the same draws.
#   netsim sweep configs/sweeps/s5_nominal_mc.yaml --out runs/sweeps/s5_nominal_mc --workers 2 --keep-logs
#   netsim sweep-plot runs/sweeps/s5_nominal_mc      # -> plots/s5_nominal_mc.md and .png
name: s5_nominal_mc
description: "S5 nominal, both scenarios and both nets: capture outcome over 20 draws of the corner-speed jitter"
base: ../apollo_tumbling.yaml
seed: 17
samples: 20
axes:
  - zip:
      - {path: label.scenario, values: [1, 2]}
      - {path: variants, values: [[], [scenario2]]}
  # the source's knots-only net beside the net that cannot cut through (the headline's model set, -V skin)
  - zip:
      - {path: label.net, values: [knots, skin]}
      - {path: net.thread_contact, values: [knots, skin]}
      - {path: contact.skin_reach_speed, values: [0.0, 1.0]}
      - {path: sim.thread_reach_speed, values: [0.0, 1.0]}
      - {path: sim.thread_retries, values: [0, 2]}
      - {path: sim.thread_retry_energy, values: [0.0, 1.0e-3]}
  - {path: "ejection.perturbation.corner_speed_factors[0]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[1]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[2]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[3]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
metrics: [first_contact_s, capture_outcome_com_in_hull, capture_outcome_quality_index, envelopment_duration_s,
          envelopment_duration_s_quality_index, slip_off_s, slip_off_s_quality_index, max_capture_quality,
          max_target_contacts, threads_through_target_max, thread_penetration_max_m, mechanical_energy_max_rise_rel,
          energy_balance_rel_error, momentum_drift_rel, wall_time_s]
table:
  title: "S5 nominal: capture outcome over 20 draws of a 0.1 % corner-speed jitter, both nets, both envelopment criteria"
  probabilities:
    group_by: [label.scenario, label.net]
    outcome: [capture_outcome_com_in_hull, capture_outcome_quality_index]
    order: [enveloped_sufficient, enveloped, slip_off, fly_away, contact, no_contact]
  figure: {kind: probabilities}
