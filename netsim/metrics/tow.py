"""Towing assessment (issue #20, S13): a run whose chaser flies a scheduled burn (``chaser.propulsion``
with a ``burn`` phase) while it holds a captured target on its line. Read from the log, so a kept log
can be re-measured.

The burn window is the first ``burn`` phase of the schedule, from its start to the next phase's (or the
end of the run); "after cut-off" is the rest of the run. Over each of the two windows:

- tensions: the line at the winch (the cords' sum, or the tether's), the largest cord or tether
  tension, the net's largest thread tension; each line's strength margin, its breaking load
  (netsim.laws.strength) over its peak tension;
- the rigid-tow check: with the chaser, the net and the target moving as one body, the line would carry
  F (m_target + m_net) / m_total; the mean line tension over the burn's last half against it (the
  ramp and the line's oscillation are over by then), F the thrust the pulses gave over that half (their
  impulse over its time: whole steps at the pair force quantise a small command);
- the swing: the angle between the target-to-chaser line and the burn direction (largest, and at the
  burn's start);
- the delta-v that reaches the target: its velocity change along the burn direction from the burn's
  start to cut-off and to the end, against the burn's impulse over the whole system's mass (``rigid``)
  and against the co-moving value, that plus the target's lag behind the system's centre of mass at the
  burn's start (what it gets if it moves with the chaser at cut-off);
- the separation: the smallest chaser-target centre-of-mass distance and the chaser's centre's
  clearance to the target's hulls (a lower bound, netsim.metrics.capture.TargetTrack.clearance).

``tow_safe`` (None for a run that stopped before its end): every line keeps at least ``capture.tow_strength_factor`` of margin, the chaser stays at
least ``capture.tow_keep_out_distance`` from the target's hulls after the burn starts, and the net still
holds the target at the end (the CoM criterion: the target's centre of mass inside the nodes' hull).
"""

from __future__ import annotations

import numpy as np
import yaml

from netsim.laws.strength import breaking_load_N
from netsim.log.reader import RunLog


def burn_window(cfg: dict, t_end: float) -> tuple[float, float, dict] | None:
    """(start [s], cut-off [s], phase) of the schedule's first burn, or None."""
    prop = (cfg.get("chaser") or {}).get("propulsion") or {}
    if not prop.get("enabled"):
        return None
    schedule = list(prop.get("schedule") or [])
    for i, phase in enumerate(schedule):
        if phase.get("mode") == "burn":
            stop = float(schedule[i + 1]["start"]) if i + 1 < len(schedule) else float(t_end)
            return float(phase.get("start", 0.0)), min(stop, float(t_end)), phase
    return None


def _peak(x: np.ndarray, mask: np.ndarray) -> float | None:
    return float(np.max(x[mask])) if mask.any() else None


def _argmin_at(x: np.ndarray, t: np.ndarray, mask: np.ndarray) -> tuple[float | None, float | None]:
    if not mask.any():
        return None, None
    k = np.flatnonzero(mask)[int(np.argmin(x[mask]))]
    return float(x[k]), float(t[k])


def tow_metrics(log: RunLog, capture: dict | None = None) -> dict:
    """The towing assessment of a run with a burn (empty if it has none, or no target on a line).
    ``capture``: the run's capture metrics, for the net's hold at the end."""
    from netsim.metrics.capture import TargetTrack, thresholds

    cfg = yaml.safe_load(log.config_yaml) if log.config_yaml else {}
    t = log.t
    window = burn_window(cfg or {}, float(t[-1]))
    line_key, line = log.reeled_line()
    target_part, chaser_part = log.part("target"), log.part("chaser")
    if window is None or target_part is None or line_key is None or chaser_part is None:
        return {}
    t0, t1, phase = window
    th = thresholds(log)
    n = min(len(t), len(line["winch_tension_N"]), len(log.channel("target")["t_s"]), len(log.channel("chaser")["t_s"]))
    t = t[:n]
    burn = (t >= t0) & (t <= t1)
    after = t > t1
    since = t >= t0
    direction = np.asarray(phase.get("direction", (0.0, 0.0, 1.0)), float)
    direction = direction / np.linalg.norm(direction)
    out: dict = {
        "tow_burn_start_s": t0,
        "tow_cut_off_s": t1,
        "tow_thrust_N": float(phase.get("thrust", 0.0)),
        "tow_ramp_s": float(phase.get("ramp", 0.0)),
    }

    # tensions and strength margins: the line at the winch, each cord or the tether, the net's threads
    winch_tension = np.asarray(line["winch_tension_N"][:n])
    line_peak = np.asarray(line["max_tension_N"][:n])
    cords = log.instances("cord")
    if cords:  # the line is the closing cords: each one's own peak since the last sample
        line_peak = np.max([np.asarray(log.channel(k)["peak_tension_N"][:n]) for k in cords], axis=0)
        closing = cfg.get("closing") or {}
        line_break = breaking_load_N(closing.get("cord_radius", 1e-3), closing.get("cord_tensile_strength", 3.4e9))
    else:
        tether = cfg.get("tether") or {}
        line_break = breaking_load_N(tether.get("radius", 2e-3), tether.get("tensile_strength", 3.4e9))
    net = cfg.get("net") or {}
    thread_radius = min(
        float(net.get("thread_radius", 1e-3)), float(net.get("corner_thread_radius") or net.get("thread_radius", 1e-3))
    )
    thread_break = breaking_load_N(thread_radius, net.get("tensile_strength", 3.4e9))
    thread_peak = np.asarray(log.scalars["peak_tension_since_last_N"][:n])
    for name, mask in (("burn", burn), ("after_cut_off", after)):
        out[f"tow_max_line_tension_{name}_N"] = _peak(winch_tension, mask)
        out[f"tow_max_cord_tension_{name}_N"] = _peak(line_peak, mask)
        out[f"tow_max_thread_tension_{name}_N"] = _peak(thread_peak, mask)
    line_max = _peak(line_peak, since)
    thread_max = _peak(thread_peak, since)
    out["tow_line_breaking_load_N"] = line_break
    out["tow_thread_breaking_load_N"] = thread_break
    out["tow_line_strength_margin"] = line_break / line_max if line_max else None
    out["tow_thread_strength_margin"] = thread_break / thread_max if thread_max else None

    # the rigid tow: the line pulls the net and the target at the whole system's acceleration
    m_target = float(target_part["mass_kg"])
    m_net = float(np.sum(log.masses))
    m_chaser = float(chaser_part["chaser_mass_kg"])
    m_total = m_target + m_net + m_chaser
    late = burn & (t >= t0 + 0.5 * (t1 - t0))
    prop = log.channel("propulsion")
    impulse = np.asarray(prop["impulse_Ns"][:n]) if "impulse_Ns" in prop else None
    if late.any() and out["tow_thrust_N"] > 0:
        # the thrust the pulses gave over that window (their quantisation: whole steps at the pair force),
        # else the commanded one
        thrust = out["tow_thrust_N"]
        k_late = np.flatnonzero(late)
        if impulse is not None and t[k_late[-1]] > t[k_late[0]]:
            thrust = float((impulse[k_late[-1]] - impulse[k_late[0]]) / (t[k_late[-1]] - t[k_late[0]]))
        out["tow_thrust_late_burn_N"] = thrust
        expected = thrust * (m_target + m_net) / m_total
        out["tow_line_tension_rigid_tow_N"] = expected
        out["tow_line_tension_mean_late_burn_N"] = float(np.mean(winch_tension[late]))
        out["tow_line_tension_rel_to_rigid_tow"] = float(np.mean(winch_tension[late]) / expected)

    # the swing: target-to-chaser line against the burn direction
    chaser = np.asarray(log.channel("chaser")["pose"])[:n, :3]
    target = np.asarray(log.channel("target")["position_m"])[:n]
    sep = chaser - target
    dist = np.linalg.norm(sep, axis=1)
    swing = np.degrees(np.arccos(np.clip(sep @ direction / np.maximum(dist, 1e-300), -1.0, 1.0)))
    k0 = int(np.argmax(since)) if since.any() else None
    out["tow_swing_at_burn_start_deg"] = float(swing[k0]) if k0 is not None else None
    out["tow_max_swing_burn_deg"] = _peak(swing, burn)
    out["tow_max_swing_after_cut_off_deg"] = _peak(swing, after)

    # the delta-v that reaches the target, against the burn's impulse over the whole system's mass
    v_target = np.asarray(log.channel("target")["velocity_m_s"])[:n] @ direction
    if k0 is not None and impulse is not None:
        k1 = int(np.flatnonzero(burn)[-1])
        out["tow_impulse_burn_Ns"] = float(impulse[k1] - impulse[k0])
        out["tow_delta_v_rigid_m_s"] = out["tow_impulse_burn_Ns"] / m_total
        out["tow_target_delta_v_at_cut_off_m_s"] = float(v_target[k1] - v_target[k0])
        out["tow_target_delta_v_end_m_s"] = float(v_target[-1] - v_target[k0])
        # co-moving at cut-off, the target moves with the system's centre of mass, which gained impulse / m_total:
        # its delta-v is that plus what it lagged the centre of mass by at the burn's start (a stage drifting in
        # towards the chaser arrives with less)
        v_chaser = np.asarray(log.channel("chaser")["velocity_m_s"])[:n] @ direction
        v_net = np.einsum("n,ni->i", log.masses, log.vel[k0]) @ direction
        v_cm0 = (m_target * v_target[k0] + m_chaser * v_chaser[k0] + v_net) / m_total
        out["tow_target_delta_v_comoving_m_s"] = out["tow_delta_v_rigid_m_s"] + float(v_cm0 - v_target[k0])
        out["tow_chaser_delta_v_m_s"] = float(prop["delta_v_m_s"][k1] - prop["delta_v_m_s"][k0])

    # the separation, through the burn and after cut-off (the recoil)
    track = TargetTrack(log)
    clearance = track.clearance(chaser)
    for name, mask in (("burn", burn), ("after_cut_off", after)):
        out[f"tow_min_distance_{name}_m"], out[f"tow_min_distance_{name}_at_s"] = _argmin_at(dist, t, mask)
        out[f"tow_min_clearance_{name}_m"], out[f"tow_min_clearance_{name}_at_s"] = _argmin_at(clearance, t, mask)

    # the verdict, only for a run that reached its end (a diverged one's short log holds nothing)
    duration = float((cfg.get("sim") or {}).get("duration", t[-1]))
    period = float((cfg.get("output") or {}).get("period", 0.0))
    if t[-1] < duration - period - 1e-9:
        out["tow_net_holds_at_end"] = out["tow_safe"] = None
        return out
    holds = bool((capture or {}).get("captured_com_in_hull"))
    clear = [c for c in (out["tow_min_clearance_burn_m"], out["tow_min_clearance_after_cut_off_m"]) if c is not None]
    margins = [m for m in (out["tow_line_strength_margin"], out["tow_thread_strength_margin"]) if m is not None]
    out["tow_net_holds_at_end"] = holds
    out["tow_safe"] = bool(
        holds
        and clear
        and min(clear) >= th["tow_keep_out_distance"]
        and all(m >= th["tow_strength_factor"] for m in margins)
    )
    return out
