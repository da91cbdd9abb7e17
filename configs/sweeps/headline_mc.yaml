# The headline as shipped (the threads' skin on the solid the net can reach, netsim/targets/reachable.py) over
# 20 draws of the S4 study's 0.1 % corner-speed jitter, beside nothing: the outcome is a frequency, and every
# draw's books (the mechanical energy's largest rise, the momentum) and divergence are in the table.
#   netsim sweep configs/sweeps/headline_mc.yaml --out runs/sweeps/headline_mc --workers 2
#   netsim sweep-plot runs/sweeps/headline_mc --into docs/notes/validation.md
name: headline_mc
description: "S7 headline as shipped (skin on reachable hulls): capture over 20 draws of the corner-speed jitter"
base: ../zenit.yaml
seed: 23
samples: 20
axes:
  - {path: label.threads, values: [skin]}
  # the shipped pgs, and newton (1.21x less wall time, its residual's work booked: BENCHMARKS.md, "The headline's
  # solver") on the same draws: whether the cheaper solve keeps the capture and the books (docs/notes/validation.md)
  - zip:
      - {path: label.solver, values: [pgs, newton]}
      - {path: variants, values: [[], [solve_newton]]}
  - {path: "ejection.perturbation.corner_speed_factors[0]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[1]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[2]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[3]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
metrics: [captured_quality_index, captured_com_in_hull, enclosed_duration_s, closure_time_s, threads_through_target_max,
          thread_penetration_max_m, mechanical_energy_max_rise_rel, momentum_drift_rel, energy_balance_rel_error,
          wall_time_s]
table:
  title: "S7 headline as shipped: capture over 20 draws of a 0.1 % corner-speed jitter"
  probabilities:
    group_by: [label.threads, label.solver]
    outcome: [captured_quality_index, captured_com_in_hull]
  figure: {kind: probabilities}
