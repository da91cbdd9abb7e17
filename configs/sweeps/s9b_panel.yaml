# S9b (docs/models/scenarios.md): the 9 m net dropped flat on the fixed 4.9 x 7.2 x 0.12 m solar array, corner-only
# closure at 1.5 s, 20 s; the lumped net, the lumped net with the threads' skin at both skin contact laws,
# and the cable net: its section points at the threads' contact law (the default) and at the knots', and the
# fast cable net.
#   netsim sweep configs/sweeps/s9b_panel.yaml --out runs/sweeps/s9b_panel --workers 2
#   netsim sweep-plot runs/sweeps/s9b_panel          # -> plots/s9b_panel.md and .png
name: s9b_panel
description: "S9b: lumped net, skinned lumped net and cable net on the solar array"
axes:
  - zip:
      - {path: label.net, values: [lumped (knots collide), "lumped + skin (implicit)", "lumped + skin (resolved)",
                                   "cable, 4 sections + skin (implicit)",
                                   "cable, 4 sections + skin, section points at the knots' law",
                                   "cable, 2 sections, 1 ms, reach 10 m/s (-V cable_net_fast)"]}
      - {path: variants, values: [[], [lumped_skin], [resolved_skin], [cable_net], [cable_net], [cable_net_fast]]}
      # a cable net's section points with the threads' law (the default) or the knots'
      - {path: contact.section_point_law, values: [skin, skin, skin, skin, knots, skin]}
base: ../solar_panel.yaml
metrics: [captured_quality_index, captured_com_in_hull, closure_time_s, enclosed_duration_s, enclosed_duration_s_com_in_hull,
          capture_outcome, first_contact_s, max_target_contacts, threads_through_target_max,
          threads_through_target_fraction, thread_penetration_max_m, skin_contact_stiffness_N_per_m, max_tension_N,
          max_cord_tension_N, energy_balance_rel_error, mechanical_energy_max_rise_rel, wall_time_s]
table:
  title: "S9b: the solar array, lumped net against cable net"
  columns:
    - {label: net, value: label.net}
    - {label: "captured (index ≥ 0.8)", value: captured_quality_index, format: yesno}
    - {label: "captured (CoM in hull)", value: captured_com_in_hull, format: yesno}
    - {label: "closure [s]", value: closure_time_s, format: "{:.2f}"}
    - {label: "enclosed, index [s]", value: enclosed_duration_s, format: "{:.1f}"}
    - {label: outcome, value: capture_outcome}
    - {label: "max contacts", value: max_target_contacts}
    - {label: threads through panel, value: threads_through_target_max}
    - {label: "share of samples with one", value: threads_through_target_fraction, format: "{:.2f}"}
    - {label: "deepest thread cut [m]", value: thread_penetration_max_m, format: "{:.4f}"}
    - {label: "skin k [N/m]", value: skin_contact_stiffness_N_per_m, format: "{:.3g}"}
    - {label: "max thread T [N]", value: max_tension_N, format: "{:.1f}"}
    - {label: "max cord T [N]", value: max_cord_tension_N, format: "{:.1f}"}
    - {label: balance / E, value: energy_balance_rel_error, format: "{:.0e}"}
    - {label: "mechanical-energy rise / E", value: mechanical_energy_max_rise_rel, format: "{:.1e}"}
    - {label: "wall [s]", value: wall_time_s, format: "{:.0f}"}
    - {label: status, value: status}
