# S5 scenario 1 made to capture (docs/guide/optimize.md): the shipped design (2.5 m/s at 36.87 deg, 0.5 kg
# corners, no closing mechanism) envelops the tumbling Apollo-like stage for ~28 s and then flies away, in
# 20 of 20 jittered draws. Which shot, corners and corner-only closure capture it?
#   netsim optimize configs/studies/s5_capture.yaml --out runs/studies/s5_capture --workers 2 --validate 20
#   netsim optimize-plot runs/studies/s5_capture        # -> plots/s5_capture.md and PNGs
name: s5_capture
description: "S5 scenario 1: shot speed and angle, corner mass and a corner-only closure time, for capture under the corner-speed jitter and the stage's spin phase"
base: ../apollo_tumbling.yaml
# the net that cannot cut through (the headline's model set): the source's knots-only threads pass 0.2-0.3 m into
# this stage in every S5 case (docs/scenarios/s05.md), and a design that held the stage by cutting into it is not a
# design
variants: [skin]
seed: 11
variables:
  - {path: ejection.corner_speed, kind: float, low: 1.5, high: 5.0}         # v_e [m/s]
  - {path: ejection.shooting_angle_deg, kind: float, low: 20.0, high: 55.0}  # theta [deg]
  - {path: net.corner_mass, kind: log_float, low: 0.25, high: 2.0}          # m_CM [kg]
  - {path: closing.kind, kind: choice, values: [none, corner]}              # corner-only closure, or none
  - {path: closing.activation_time, kind: float, low: 5.0, high: 30.0}      # when the corners reel in [s]
uncertainty:
  # the Monte-Carlos' jitter: each corner mass's speed times normal(1, 0.001), independently
  - {path: "ejection.perturbation.corner_speed_factors[0]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[1]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[2]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  - {path: "ejection.perturbation.corner_speed_factors[3]", distribution: {kind: normal, mean: 1.0, std: 0.001}}
  # the stage's spin phase at t = 0: a turn about the world z spin axis is the second Euler angle here
  # (orientation [-90, phi, 0] = the nominal attitude turned by -phi about z)
  - {path: "target.orientation_deg[1]", distribution: {kind: uniform, low: 0.0, high: 360.0}}
objectives:
  # enveloped under the quality index from closure to the end of the 120 s run, in how many draws: the
  # 95 % Wilson lower bound, so a design seen to capture on few draws does not outrank one seen on many
  # designs that capture in no draw (most of them, early on) are told apart by how long they keep the stage
  # enclosed, then enveloped: without it the sampler searches a flat zero at random and every tie passes a rung
  - metric: captured_quality_index
    statistic: wilson_lower
    direction: maximize
    name: capture_probability_lower
    tie_break:
      - {metric: enclosed_duration_s_quality_index, statistic: mean, direction: maximize, name: mean_enclosed_s}
      - {metric: envelopment_duration_s_quality_index, statistic: mean, direction: maximize, name: mean_enveloped_s}
# two hours of search, then about 40 min for --validate 20 (the best design and the shipped one, 40 skinned draws on
# 2 workers): the whole study within the 3 h it is given on a 2-core machine
budget: {trials: 40, draws: [4, 10, 20], wall_time_s: 7200}
sampler: tpe
