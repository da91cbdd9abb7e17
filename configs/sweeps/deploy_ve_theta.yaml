# S2: the 5 m net (0.5 m mesh, as S1c), a v_e x theta grid at the published corner-mass share,
# 6 s at 1 ms (docs/models/scenarios.md S2).   netsim sweep configs/sweeps/deploy_ve_theta.yaml --out runs/sweeps/ve_theta --workers 2
name: deploy_ve_theta
base: ../deploy_5m_fine.yaml
set: [sim.duration=6.0, sim.timestep=1.0e-3, output.period=0.02]
axes:
  - {path: ejection.corner_speed, values: [0.5, 1.0, 2.5, 5.0, 10.0]}
  - {path: ejection.shooting_angle_deg, range: {start: 10, stop: 70, num: 7}}
metrics: [mouth_area_max_ratio, effective_period_s, distance_travelled_m, time_of_max_area_s]
