"""The towing assessment (netsim/metrics/tow.py) on a constructed log whose answers are known by design:
a rigid tow (chaser, net and target accelerating as one body under the burn, the line carrying the
towed share of the thrust), a known swing of the target off the burn direction, and a recoil after
cut-off that brings the target a known distance towards the chaser."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from netsim.laws.strength import breaking_load_N
from netsim.log.reader import RunLog
from netsim.metrics.tow import burn_window, tow_metrics

DT = 0.1
CUBE = [[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]  # the target: a 2 m cube
M_CHASER, M_TARGET, M_NODE, N_NODES = 1600.0, 8400.0, 1.0, 8
THRUST, T0, T1, T_END = 50.0, 10.0, 30.0, 50.0
SWING_DEG = 3.0  # the target sits this far off the burn direction, seen from the chaser
RECOIL_M_S = 0.05  # after cut-off the target closes on the chaser at this speed
CONFIG = {
    "sim": {"duration": T_END},
    "output": {"period": DT},
    "chaser": {
        "propulsion": {
            "enabled": True,
            "schedule": [
                {"start": 0.0, "mode": "station_keeping"},
                {"start": T0, "mode": "burn", "thrust": THRUST, "direction": [0.0, 0.0, 1.0], "ramp": 0.0},
                {"start": T1, "mode": "free"},
            ],
        }
    },
    "closing": {"cord_radius": 1e-3, "cord_tensile_strength": 3.4e9},
    "net": {"thread_radius": 0.5e-3, "corner_thread_radius": 0.7e-3, "tensile_strength": 3.4e9},
}


def _tow_log() -> tuple[RunLog, dict]:
    t = np.arange(int(round(T_END / DT)) + 1) * DT
    T = len(t)
    m_total = M_CHASER + M_TARGET + N_NODES * M_NODE
    a = THRUST / m_total
    burning = (t > T0 + 1e-9) & (t <= T1 + 1e-9)  # a sample holds the state after the step that ends at it
    # the chaser: at rest, then accelerating along +z, then coasting
    v_chaser = a * np.clip(t - T0, 0.0, T1 - T0)
    z_chaser = np.where(
        t < T0, 0.0, np.where(t < T1, 0.5 * a * (t - T0) ** 2, 0.5 * a * (T1 - T0) ** 2 + a * (T1 - T0) * (t - T1))
    )
    chaser = np.stack([np.zeros(T), np.zeros(T), z_chaser], axis=1)
    # the target: 12 m behind (-z), off the line by SWING_DEG; after cut-off it closes in at RECOIL_M_S
    L = 12.0
    offset = L * np.array([np.sin(np.radians(SWING_DEG)), 0.0, -np.cos(np.radians(SWING_DEG))])
    closing = RECOIL_M_S * np.clip(t - T1, 0.0, None)
    target = chaser + offset + closing[:, None] * np.array([0.0, 0.0, 1.0])
    v_target = v_chaser + np.where(t > T1, RECOIL_M_S, 0.0)
    line_tension = np.where(burning, THRUST * (M_TARGET + N_NODES * M_NODE) / m_total, 0.3)
    pos = np.tile(np.array([[x, y, z] for x in (-2, 2) for y in (-2, 2) for z in (-2, 2)], float), (T, 1, 1))
    pos = pos + target[:, None, :]
    impulse = THRUST * np.clip(t - T0, 0.0, T1 - T0)
    net = {
        "kind": "net",
        "n_nodes": N_NODES,
        "n_threads": 0,
        "mass_kg": [M_NODE] * N_NODES,
        "is_corner_mass": [False] * 4 + [True] * 4,
        "observables": [],
    }
    parts = {
        "net": net,
        "target": {"kind": "rigid", "fixed": False, "mass_kg": M_TARGET, "hull_vertices_m": [CUBE], "observables": []},
        "chaser": {"kind": "chaser", "chaser_mass_kg": M_CHASER, "observables": []},
        "cord_line": {"kind": "cord_line", "observables": []},
        "cord/closing_1": {"kind": "cord", "observables": []},
        "propulsion": {"kind": "propulsion", "observables": []},
    }
    quat = np.tile([1.0, 0, 0, 0], (T, 1))
    channels = {
        "net": {"t_s": t, "peak_tension_since_last_N": 0.5 * line_tension},
        "target": {
            "t_s": t,
            "pose": np.concatenate([target, quat], axis=1),
            "position_m": target,
            "velocity_m_s": np.stack([np.zeros(T), np.zeros(T), v_target], axis=1),
        },
        "chaser": {
            "t_s": t,
            "pose": np.concatenate([chaser, quat], axis=1),
            "velocity_m_s": np.stack([np.zeros(T), np.zeros(T), v_chaser], axis=1),
        },
        "cord_line": {"t_s": t, "winch_tension_N": line_tension, "max_tension_N": line_tension},
        "cord/closing_1": {"t_s": t, "peak_tension_N": line_tension},
        "propulsion": {"t_s": t, "impulse_Ns": impulse, "delta_v_m_s": impulse / M_CHASER},
    }
    log = RunLog(
        t=t,
        pos=pos,
        vel=np.zeros_like(pos),
        tension=np.zeros((T, 0)),
        parts=parts,
        channels=channels,
        config_yaml=yaml.safe_dump(CONFIG),
    )
    return log, {"m_total": m_total, "a": a, "L": L}


def test_the_tow_assessment_reads_a_rigid_tow_its_swing_and_its_recoil():
    log, k = _tow_log()
    m = tow_metrics(log, {"captured_com_in_hull": True})
    towed_share = THRUST * (M_TARGET + N_NODES * M_NODE) / k["m_total"]
    assert m["tow_burn_start_s"] == T0 and m["tow_cut_off_s"] == T1
    assert m["tow_line_tension_rigid_tow_N"] == pytest.approx(towed_share, rel=1e-12)
    assert m["tow_line_tension_rel_to_rigid_tow"] == pytest.approx(1.0, abs=1e-12), (
        f"a rigid tow's line carries {m['tow_line_tension_rel_to_rigid_tow']:.6f} of the towed share"
    )
    # delta-v: the burn's impulse over the whole mass, sampled at the samples bracketing the burn
    assert m["tow_delta_v_rigid_m_s"] == pytest.approx(THRUST * (T1 - T0) / k["m_total"], rel=1e-9)
    assert m["tow_target_delta_v_at_cut_off_m_s"] == pytest.approx(m["tow_delta_v_rigid_m_s"], rel=1e-9)
    # all at rest at the burn's start: co-moving is rigid
    assert m["tow_target_delta_v_comoving_m_s"] == pytest.approx(m["tow_delta_v_rigid_m_s"], rel=1e-12)
    assert m["tow_target_delta_v_end_m_s"] == pytest.approx(m["tow_delta_v_rigid_m_s"] + RECOIL_M_S, rel=1e-9)
    # the swing is the constructed offset; unchanged by the recoil's approach only to first order
    assert m["tow_swing_at_burn_start_deg"] == pytest.approx(SWING_DEG, abs=1e-9)
    assert m["tow_max_swing_burn_deg"] == pytest.approx(SWING_DEG, abs=1e-9)
    lateral, axial_end = (
        k["L"] * np.sin(np.radians(SWING_DEG)),
        k["L"] * np.cos(np.radians(SWING_DEG)) - RECOIL_M_S * (T_END - T1),
    )
    assert m["tow_max_swing_after_cut_off_deg"] == pytest.approx(np.degrees(np.arctan2(lateral, axial_end)), abs=1e-9)
    # the recoil: the closest approach is at the end, RECOIL_M_S (T_END - T1) nearer
    assert m["tow_min_distance_after_cut_off_m"] == pytest.approx(np.hypot(lateral, axial_end), rel=1e-12)
    assert m["tow_min_distance_after_cut_off_at_s"] == pytest.approx(T_END)
    # clearance: from the chaser's centre to the cube's nearest face (it stays in front of the +z face)
    assert m["tow_min_clearance_after_cut_off_m"] == pytest.approx(axial_end - 1.0, rel=1e-12)
    assert m["tow_min_clearance_burn_m"] == pytest.approx(k["L"] * np.cos(np.radians(SWING_DEG)) - 1.0, rel=1e-12)
    # strength: the cord's and the thinner (inner) thread's breaking loads over their peaks
    assert m["tow_line_breaking_load_N"] == pytest.approx(3.4e9 * np.pi * 1e-6, rel=1e-12)
    assert m["tow_line_strength_margin"] == pytest.approx(breaking_load_N(1e-3, 3.4e9) / towed_share, rel=1e-12)
    assert m["tow_thread_strength_margin"] == pytest.approx(
        breaking_load_N(0.5e-3, 3.4e9) / (0.5 * towed_share), rel=1e-12
    )
    assert m["tow_safe"], m  # clearance 8.9 m > 2.5 m, margins in the hundreds, the net holds


def test_a_tow_is_unsafe_when_the_chaser_comes_too_close_or_the_net_lets_go():
    log, _ = _tow_log()
    assert not tow_metrics(log, {"captured_com_in_hull": False})["tow_safe"], "the net let go: not safe"
    cfg = dict(CONFIG, capture={"tow_keep_out_distance": 10.0})  # more than the 8.9 m the recoil leaves
    log.config_yaml = yaml.safe_dump(cfg)
    assert not tow_metrics(log, {"captured_com_in_hull": True})["tow_safe"], "inside the keep-out: not safe"


def test_the_burn_window_is_the_first_burn_to_the_next_phase():
    assert burn_window(CONFIG, 100.0)[:2] == (T0, T1)
    one = {"chaser": {"propulsion": {"enabled": True, "schedule": [{"start": 5.0, "mode": "burn"}]}}}
    assert burn_window(one, 40.0)[:2] == (5.0, 40.0)  # a burn to the end of the run
    assert burn_window({"chaser": {"propulsion": {"enabled": False}}}, 40.0) is None


def test_a_target_drifting_in_gets_less_delta_v_by_its_lag_behind_the_centre_of_mass():
    """Co-moving at cut-off, the target has the system's centre-of-mass velocity: a target already moving
    along the burn at U (towards the chaser) when the burn starts gets J / m_total - U (1 - m_target / m_total)."""
    log, k = _tow_log()
    U = 0.016
    log.channels["target"]["velocity_m_s"] = log.channels["target"]["velocity_m_s"] + np.array([0.0, 0.0, U])
    m = tow_metrics(log, {"captured_com_in_hull": True})
    expected = THRUST * (T1 - T0) / k["m_total"] - U * (1.0 - M_TARGET / k["m_total"])
    assert m["tow_target_delta_v_comoving_m_s"] == pytest.approx(expected, rel=1e-9), (
        m["tow_target_delta_v_comoving_m_s"],
        expected,
    )


def test_a_run_that_stopped_early_gets_no_verdict():
    """A log that ends before the run's duration (a diverged run) is not judged safe or held."""
    log, _ = _tow_log()
    log.config_yaml = yaml.safe_dump(dict(CONFIG, sim={"duration": T_END + 10.0}))
    m = tow_metrics(log, {"captured_com_in_hull": True})
    assert m["tow_safe"] is None and m["tow_net_holds_at_end"] is None, m
