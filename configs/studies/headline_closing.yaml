# The headline's closing design (docs/guide/optimize.md): when the tether-actuated closure starts after the
# first contact, the reel-in law's gains and the lock tension, for capture under the corner-speed jitter,
# within the cords' strength and the chaser's safety.
#   netsim optimize configs/studies/headline_closing.yaml --out runs/studies/headline_closing --workers 2 --validate 20
#   netsim optimize-plot runs/studies/headline_closing  # -> plots/headline_closing.md and PNGs
name: headline_closing
description: "S7 (the headline): closing activation delay, reel-in gains and lock tension, for capture under the corner-speed jitter"
base: ../zenit.yaml
seed: 5
variables:
  - {path: closing.activation_delay, kind: float, low: 1.0, high: 15.0}   # after the first contact [s]
  - {path: winch.pd_kp, kind: float, low: -0.5, high: -0.02}              # -K_P [1/s] (the shipped -0.1)
  - {path: winch.pd_kd, kind: float, low: 0.0, high: 0.05}                # -K_D [-] (the shipped 0.01)
  - {path: winch.tension_limit, kind: log_float, low: 0.3, high: 10.0}    # the lock [N] (the shipped 1)
uncertainty:
  - {path: "ejection.perturbation.corner_speed_factors[0]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[1]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[2]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[3]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
objectives:
  # designs that capture equally often are told apart by how long they keep the stage enclosed
  - metric: captured_quality_index
    statistic: wilson_lower
    direction: maximize
    name: capture_probability_lower
    tie_break:
      - {metric: enclosed_duration_s_quality_index, statistic: mean, direction: maximize, name: mean_enclosed_s}
constraints:
  # a third of a 1 mm para-aramid cord's breaking load, 3.4e9 Pa x pi (1e-3 m)^2 / 3 (closing.cord_tensile_strength)
  - {metric: max_cord_tension_N, statistic: max, le: 3560.0, name: cord_tension}
  - {metric: min_chaser_target_clearance_m, statistic: min, ge: 2.5, name: chaser_clearance}
# The shipped closing captures in 20 of 20 draws (lower bound 0.84, the most 20 draws can show): a design can tie
# with it at best, so the search maps which closing designs still capture rather than climbing a slope, and the
# 20 fresh draws of --validate, not the search's, judge the best. Hence rungs of 4 and 10 draws and two hours of
# search (about 30 headline draws at ~8 min on each of 2 cores; the first trial runs every rung), then
# --validate 20: 40 draws, about 2.7 h (the base design's 20 can run first, on their own: --no-search --validate 20)
budget: {trials: 30, draws: [4, 10], wall_time_s: 7200}
sampler: tpe
