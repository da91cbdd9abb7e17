"""Chaser verification: station keeping with real thrusters (netsim.components.propulsion)."""

from __future__ import annotations

import mujoco
import numpy as np

from netsim.config import ChaserConfig, PropulsionConfig
from netsim.verify.checks import CaseResult, Check


def station_keeping(
    disturbance_N: float = 0.5, duration_s: float = 600.0, settle_s: float = 200.0, timestep: float = 0.01
) -> CaseResult:
    """A free 1600 kg chaser holds station against a constant disturbance force along x: after it settles,
    its offset stays in the box the law allows, (d + F_db) / (m w^2) along the disturbance and F_db / (m w^2)
    across it (F_db = bit / period, the dead band of the smallest pulse: the minimum impulse bit, or one step at
    full thrust if that is more), and the thrusters' delta-v
    over the settled window equals the disturbance's impulse over the mass to 2 %."""
    from netsim.components.chaser import ChaserComponent
    from netsim.components.propulsion import PropulsionComponent
    from netsim.lifecycle import SceneParts

    prop_cfg = PropulsionConfig(enabled=True)
    chaser = ChaserComponent(ChaserConfig(propulsion=prop_cfg), centre=(0.0, 0.0, 0.0))
    prop = PropulsionComponent(prop_cfg, timestep)
    parts = SceneParts([chaser, prop])
    spec = mujoco.MjSpec()
    spec.option.timestep = timestep
    spec.option.gravity = [0.0, 0.0, 0.0]
    for c in parts:
        c.add_to_spec(spec, parts)
    model = spec.compile()
    data = mujoco.MjData(model)
    for c in parts:
        c.bind(model, data)
    m = chaser.mass
    w = prop_cfg.station_frequency
    smallest_pulse = max(prop_cfg.min_impulse_bit, prop_cfg.max_thrust * timestep)  # N s: pulses are whole steps
    dead_band = smallest_pulse / prop_cfg.control_period
    data.xfrc_applied[chaser.body, 0] = disturbance_N
    steps, settled = int(round(duration_s / timestep)), int(round(settle_s / timestep))
    offsets = []
    dv_at_settle = 0.0
    for k in range(steps):
        data.qfrc_applied[:] = 0.0
        prop.before_step(None)
        mujoco.mj_step(model, data)
        prop.after_step(None)
        if k + 1 == settled:
            dv_at_settle = prop.delta_v
        if k + 1 > settled:
            offsets.append(data.qpos[:3] - prop._hold_pos)
    offsets = np.abs(np.array(offsets))
    along_box = (disturbance_N + dead_band) / (m * w * w)
    across_box = dead_band / (m * w * w)
    expected_dv = disturbance_N * (duration_s - settle_s) / m
    return CaseResult(
        description=f"free {m:g} kg chaser holding station against {disturbance_N:g} N for {duration_s:g} s "
        f"(thrust {prop_cfg.max_thrust:g} N, bit {prop_cfg.min_impulse_bit:g} N s)",
        checks=[
            Check("offset_along_disturbance_m", float(offsets[:, 0].max()), None, abs_tol=along_box, unit="m"),
            Check("offset_across_m", float(offsets[:, 1:].max()), None, abs_tol=across_box, unit="m"),
            Check("settled_delta_v_m_s", prop.delta_v - dv_at_settle, expected_dv, rel_tol=0.02, unit="m/s"),
        ],
        extra={"propellant_kg": prop.propellant, "impulse_Ns": prop.impulse},
    )
