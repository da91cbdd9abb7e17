"""The metrics of a logged run (metrics.json): deployment geometry, the system's books, the line and
winch, capture, towing. Everything is read from the log, so a kept log can be re-measured (``netsim metrics``,
``netsim sweep --remeasure``)."""

from __future__ import annotations

import numpy as np
import yaml

from netsim.log.reader import RunLog
from netsim.metrics.books import energy_books, mechanical_energy
from netsim.metrics.deployment import deployment_metrics
from netsim.net.topology import SquareNetTopology


def metrics_from_log(log: RunLog) -> dict:
    """Every metric of a logged run (needs at least two samples)."""
    if len(log.t) < 2:
        return {"samples": len(log.t)}
    cfg = yaml.safe_load(log.config_yaml) if log.config_yaml else {}
    gravity = (cfg.get("sim") or {}).get("gravity", [0.0, 0.0, 0.0])
    gravity_free = not any(gravity)
    if log.nodes_per_side is None:  # (SquareNetTopology(None) raised a TypeError)
        raise ValueError("metrics_from_log: the log's net has no square topology (no nodes_per_side)")
    topo = SquareNetTopology(log.nodes_per_side)
    mesh_length = log.mesh_length
    m = deployment_metrics(log.t, log.pos, log.vel, log.masses, topo, mesh_length)
    m.update(energy_books(log, gravity_free))
    m["samples"] = len(log.t)
    m["max_tension_N"] = float(np.max(log.scalars["peak_tension_since_last_N"]))
    if log.part("winch") is not None:
        m.update(line_metrics(log))
    target = log.part("target")
    if target is not None:
        from netsim.metrics.capture import capture_metrics

        m.update(capture_metrics(log))
        from netsim.metrics.tow import tow_metrics

        m.update(tow_metrics(log, m))  # only a run with a scheduled burn has them
        # the threads' skin's contact spring (net.thread_contact 'skin'): how deep a taut thread may sink
        m["skin_contact_stiffness_N_per_m"] = target.get("skin_stiffness_N_per_m")
        # a target takes momentum out of the net: the net's own free-flight bounds do not apply
        m["centroid_bound_violation_m_s"] = None
        tr = log.channel("target")
        if "angular_momentum_Nms" in tr and not target.get("fixed", True) and log.part("winch") is None:
            L = tr["angular_momentum_Nms"]
            m["target_angular_momentum_drift_rel"] = float(
                np.linalg.norm(L - L[0], axis=1).max() / max(np.linalg.norm(L[0]), 1e-300)
            )
    m["log_truncated"] = log.truncated
    return m


def _rise_at_events(energy: np.ndarray, released: np.ndarray, scale: float) -> float:
    """Largest rise of ``energy`` [T] over the sample intervals in which the released-bead count
    changed, relative to ``scale`` [J] (0 if no bead moved)."""
    changed = np.flatnonzero(np.diff(released) != 0)
    if changed.size == 0:
        return 0.0
    return float(max(0.0, float(np.max(energy[changed + 1] - energy[changed]))) / scale)


def line_metrics(log: RunLog) -> dict:
    """Metrics of the chaser's winch and the line it reels (the bead tether, or the closing cords
    standing in for it): tensions, pay-out, winch tracking, the pick-up's books."""
    w = log.channel("winch")
    line_key, line = log.reeled_line()
    ke = log.channel("net")["kinetic_energy_J"]  # E0: the net's initial kinetic energy (netsim.metrics.books)
    out: dict[str, float | None] = {
        "motor_work_J": float(w["motor_work_J"][-1]),
        "pickup_work_J": float(w["pickup_work_J"][-1]),
        "max_tether_tension_N": float(line["max_tension_N"].max()),
        "max_reel_in_speed_m_s": float(max(0.0, -float(np.min(w["speed_m_s"])))),
        "min_winch_tension_N": float(line["winch_tension_N"].min()),
        "tether_length_final_m": float(w["length_m"][-1]),
    }
    if line_key == "tether":
        # the static spool's pick-up (netsim.tether.spool): the line's work against rho_l v^2 (<= 0) and the
        # kinetic energy each released bead then carries are booked; together they are the pick-up loss
        release = line["release_energy_J"]
        out.update(
            {
                "release_energy_rel": float(release[-1] / ke[0]),
                "release_energy_gained_rel": float(line["release_energy_gained_J"][-1] / ke[0]),
                "pickup_loss_rel": float(-(w["pickup_work_J"][-1] + release[-1]) / ke[0]),
                # the largest gain of the books over a sample interval in which beads left or returned to the store
                "mechanical_energy_rise_at_releases_rel": _rise_at_events(
                    mechanical_energy(log), line["released_beads"], float(ke[0])
                ),
            }
        )
    closing = log.channel("closing")
    if "pull_work_J" in closing:  # the source closure's books (netsim.components.closing.SourceClosure)
        out["closing_pull_work_J"] = float(closing["pull_work_J"][-1])
        out["closing_latched_pairs"] = int(closing["latched_pairs"][-1])
    # what a control changes comes after its first switch (D1-D5 share the free-spooling phase before t_w)
    winch = log.part("winch")
    assert winch is not None, "line metrics are those of a log with a winch (the caller checks)"
    switch = winch.get("winch_first_switch_s")
    tension = line["max_tension_N"]
    late = log.t[: len(tension)] >= switch if switch is not None else np.zeros(len(tension), bool)
    out["max_tether_tension_after_switch_N"] = float(tension[late].max()) if late.any() else None
    # achieved pay-out rate while a constant rate is commanded, after a 0.5 s transient
    cmd = w["rate_cmd_m_s"]
    tt = log.t[: len(cmd)]
    steady = ~np.isnan(cmd) & (cmd != 0)
    if steady.sum() > 10:
        c0 = cmd[steady][0]
        window = steady & (cmd == c0) & (tt >= tt[steady][0] + 0.5)
        if window.sum() > 5:
            achieved = np.polyfit(tt[window], line["span_m"][window], 1)[0]
            out["winch_rate_commanded_m_s"] = float(c0)
            out["winch_rate_achieved_m_s"] = float(achieved)
            out["winch_rate_error_rel"] = float(abs(achieved - c0) / abs(c0))
    return out
