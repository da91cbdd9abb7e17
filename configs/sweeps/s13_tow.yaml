# S13: towing the captured Zenit-2 stage. Every point resumes a capture's end state at 120 s with the
# s13_tow variant: an 800 km orbit, station keeping to 150 s while the winch tensions the line to 5 N, a
# retrograde burn from 150 s cut off at 210 s, coasting to 300 s. Two captured states: the shipped run's
# (runs/zenit: the threads' skin with speculative contacts, a bag) and the source's knots-only net's
# (runs/zenit_knots, -V knots: a belt, its threads through the stage). Swept: the thrust (ramped over 10 s) from 5
# to 500 N, and the ramp (none, 10 s, 30 s) at 20 N and at 100 N. Above 100 N the thrusters' pair force is raised
# with it (the chaser's own thrusters are 100 N in s13_tow).
#   netsim run configs/zenit.yaml --out runs/zenit                       (the captures, once)
#   netsim run configs/zenit.yaml -V knots --out runs/zenit_knots
#   netsim sweep configs/sweeps/s13_tow.yaml --out runs/sweeps/s13_tow --workers 2
#   netsim sweep-plot runs/sweeps/s13_tow --into docs/notes/post_capture.md
name: s13_tow
description: "S13: tow the captured stage, thrust and ramp"
base: ../zenit.yaml
variants: [s13_tow]
axes:
  - zip:  # the two captured states: the shipped net (the threads' skin), and the source's knots-only net
      - {path: label.capture, values: [skin, knots]}
      - {path: from, values: [runs/zenit, runs/zenit_knots]}
      - {path: variants, values: [[], [knots]]}
  - zip:
      - {path: "chaser.propulsion.schedule[1].thrust", values: [5.0, 10.0, 20.0, 100.0, 500.0, 20.0, 20.0, 100.0]}
      - {path: "chaser.propulsion.schedule[1].ramp", values: [10.0, 10.0, 10.0, 10.0, 10.0, 0.0, 30.0, 0.0]}
      - {path: chaser.propulsion.max_thrust, values: [100.0, 100.0, 100.0, 100.0, 500.0, 100.0, 100.0, 100.0]}
metrics: [tow_thrust_N, tow_thrust_late_burn_N, tow_ramp_s, tow_safe, tow_net_holds_at_end, tow_max_line_tension_burn_N,
          tow_max_line_tension_after_cut_off_N, tow_max_cord_tension_burn_N, tow_max_thread_tension_burn_N,
          tow_line_strength_margin, tow_thread_strength_margin, tow_line_tension_rigid_tow_N,
          tow_line_tension_rel_to_rigid_tow, tow_swing_at_burn_start_deg, tow_max_swing_burn_deg,
          tow_max_swing_after_cut_off_deg, tow_delta_v_rigid_m_s, tow_target_delta_v_at_cut_off_m_s,
          tow_target_delta_v_comoving_m_s, tow_target_delta_v_end_m_s, tow_min_distance_burn_m, tow_min_distance_after_cut_off_m,
          tow_min_clearance_burn_m, tow_min_clearance_after_cut_off_m, tow_min_clearance_after_cut_off_at_s,
          captured_com_in_hull, max_capture_quality, chaser_attitude_excursion_deg, energy_balance_rel_error,
          wall_time_s]
table:
  title: "S13: towing the captured Zenit-2 stage (burn 150-210 s, resumed at 120 s)"
  notes: "safe: every line keeps 3x its peak tension, the chaser's centre stays 2.5 m from the stage's hulls, the
    net holds the stage (CoM criterion) at the end. holds: that last. T: the line's tension at the winch (the
    four cords' sum); thrust given: the pulses' mean over the burn's second half (whole 2 ms steps at the pair force
    quantise a small command); rigid: the towed share of it, F (m_target + m_net) / m_total; late-burn T /
    rigid: the mean over the burn's second half over it. Margins: breaking load over peak tension. Swing:
    the target-to-chaser line's angle from the burn direction. dv: the target's along the burn to cut-off,
    and co-moving, what it would have moving with the chaser at cut-off. Clearance: from the chaser's centre
    to the stage's hulls (a lower bound; the chaser's half-diagonal is 1.3 m)."
  columns:
    - {label: capture, value: label.capture}
    - {label: "thrust [N]", value: tow_thrust_N, format: "{:.0f}"}
    - {label: "ramp [s]", value: tow_ramp_s, format: "{:.0f}"}
    - {label: "safe", value: tow_safe, format: yesno}
    - {label: "holds", value: tow_net_holds_at_end, format: yesno}
    - {label: "line T, burn [N]", value: tow_max_line_tension_burn_N, format: "{:.1f}"}
    - {label: "thrust given [N]", value: tow_thrust_late_burn_N, format: "{:.1f}"}
    - {label: "rigid tow [N]", value: tow_line_tension_rigid_tow_N, format: "{:.1f}"}
    - {label: "late-burn T / rigid", value: tow_line_tension_rel_to_rigid_tow, format: "{:.3f}"}
    - {label: "cord margin", value: tow_line_strength_margin, format: "{:.0f}"}
    - {label: "thread margin", value: tow_thread_strength_margin, format: "{:.0f}"}
    - {label: "max swing, burn [deg]", value: tow_max_swing_burn_deg, format: "{:.1f}"}
    - {label: "max swing, after [deg]", value: tow_max_swing_after_cut_off_deg, format: "{:.1f}"}
    - {label: "target dv at cut-off [m/s]", value: tow_target_delta_v_at_cut_off_m_s, format: "{:.4f}"}
    - {label: "co-moving dv [m/s]", value: tow_target_delta_v_comoving_m_s, format: "{:.4f}"}
    - {label: "min clearance, burn [m]", value: tow_min_clearance_burn_m, format: "{:.2f}"}
    - {label: "min clearance, after [m]", value: tow_min_clearance_after_cut_off_m, format: "{:.2f}"}
    - {label: status, value: status}
