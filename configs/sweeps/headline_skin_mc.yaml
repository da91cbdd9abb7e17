# the headline with the threads' collision skin was captured under the quality index in its
# one run (enclosed 100.6 s; the lumped net 7.4 s). The S4 study's 0.1 % corner-speed jitter, 10 draws,
# both criteria, so the outcome is a frequency.
#   netsim sweep configs/sweeps/headline_skin_mc.yaml --out runs/sweeps/headline_skin_mc --workers 2
#   netsim sweep-plot runs/sweeps/headline_skin_mc --into docs/notes/cable_net.md
name: headline_skin_mc
description: "S7 headline with the threads' collision skin: capture over 10 draws of the corner-speed jitter"
base: ../zenit.yaml
# contact.skin_law resolved: the skin law this table ran with (implicit is the default, docs/notes/cable_net.md), hence
# no speculative skin contacts (they need the implicit law), and the predictive law without its retry, as it ran
set: [net.thread_contact=skin, contact.skin_law=resolved, contact.skin_reach_speed=0.0, sim.thread_retries=0,
      sim.thread_retry_energy=0.0]
seed: 17
samples: 10
axes:
  - {path: label.threads, values: [skin]}
  - {path: "ejection.perturbation.corner_speed_factors[0]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[1]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[2]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[3]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
metrics: [captured_quality_index, captured_com_in_hull, enclosed_duration_s, enclosed_duration_s_com_in_hull,
          closure_time_s, threads_through_target_max, thread_penetration_max_m, max_target_contacts, wall_time_s]
table:
  title: "S7 headline with the threads' collision skin: capture over 10 draws of a 0.1 % corner-speed jitter"
  probabilities:
    group_by: [label.threads]
    outcome: [captured_quality_index, captured_com_in_hull]
  figure: {kind: probabilities}
