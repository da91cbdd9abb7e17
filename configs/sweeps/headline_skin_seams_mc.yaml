# Issues #17 and #19: the headline with the threads' collision skin on hulls overlapped across their seams
# (-V skin -V seams), the skinned model netsim runs today (the implicit skin law, the headline's reach of 1 m/s),
# captured under the quality index in its one run (enclosed 100.6 s). The S4 study's 0.1 % corner-speed jitter,
# 10 draws (the same as headline_skin_mc.yaml's), both criteria, so the outcome is a frequency.
#   netsim sweep configs/sweeps/headline_skin_seams_mc.yaml --out runs/sweeps/headline_skin_seams_mc --workers 2
#   netsim sweep-plot runs/sweeps/headline_skin_seams_mc --into docs/notes/cable_net.md
name: headline_skin_seams_mc
description: "S7 headline with the threads' skin on overlapped hulls (-V skin -V seams): capture over 10 draws of the corner-speed jitter"
base: ../zenit.yaml
# the skinned headline as it runs today: the implicit skin law, the hulls overlapped across their seams, the reach
set: [net.thread_contact=skin, target.seam_overlap=0.02]
seed: 17
samples: 10
axes:
  - {path: label.threads, values: [skin on overlapped hulls]}
  - {path: "ejection.perturbation.corner_speed_factors[0]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[1]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[2]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[3]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
metrics: [captured_quality_index, captured_com_in_hull, enclosed_duration_s, enclosed_duration_s_com_in_hull,
          closure_time_s, threads_through_target_max, thread_penetration_max_m, max_target_contacts,
          mechanical_energy_max_rise_rel, wall_time_s]
table:
  title: "S7 headline with the threads' skin on overlapped hulls: capture over 10 draws of a 0.1 % corner-speed jitter"
  probabilities:
    group_by: [label.threads]
    outcome: [captured_quality_index, captured_com_in_hull]
  figure: {kind: probabilities}
