# S2: the 5 m net, a v_e x M_c/M grid (M_c/M from 0.27 to 0.95 sets the corner mass), theta 36.87 deg.
name: deploy_ve_mass
base: ../deploy_5m_fine.yaml
set: [sim.duration=6.0, sim.timestep=1.0e-3, output.period=0.02]
axes:
  - {path: ejection.corner_speed, values: [0.5, 1.0, 2.5, 5.0, 10.0]}
  - {path: derived.corner_mass_ratio, values: [0.27, 0.5, 0.7, 0.85, 0.95]}
metrics: [mouth_area_max_ratio, effective_period_s, distance_travelled_m, time_of_max_area_s]
