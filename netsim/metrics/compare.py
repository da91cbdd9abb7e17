"""Comparing two runs (docs/models/metrics.md "Comparing two runs"): RMSE of positions and velocities per node
and over time, at the output times the two logs have in common."""

from __future__ import annotations

import numpy as np

from netsim.metrics.deployment import mouth_area, net_height
from netsim.net.topology import SquareNetTopology

TIME_MATCH_S = 1e-9  # two samples are "common" when their times agree to this


def common_times(t_a: np.ndarray, t_b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Indices (ia, ib) of the samples whose times agree within TIME_MATCH_S."""
    ib = np.searchsorted(t_b, t_a)
    ib = np.clip(ib, 0, len(t_b) - 1)
    prev = np.clip(ib - 1, 0, len(t_b) - 1)
    use_prev = np.abs(t_b[prev] - t_a) < np.abs(t_b[ib] - t_a)
    ib = np.where(use_prev, prev, ib)
    ok = np.abs(t_b[ib] - t_a) <= TIME_MATCH_S
    return np.flatnonzero(ok), ib[ok]


def rmse_stats(a: np.ndarray, b: np.ndarray) -> dict[str, float]:
    """a, b: [T, N, 3] at common times. Per-node RMSE over time and per-time RMSE over nodes."""
    sq = np.sum((a - b) ** 2, axis=-1)  # [T, N]
    per_node = np.sqrt(sq.mean(axis=0))
    per_time = np.sqrt(sq.mean(axis=1))
    return {
        "max_over_nodes": float(per_node.max()),
        "mean_over_nodes": float(per_node.mean()),
        "worst_node": int(per_node.argmax()) + 1,
        "max_over_time": float(per_time.max()),
    }


def compare_runs(log_a, log_b) -> dict:
    """RMSE of positions [m] and velocities [m/s], mouth-area and height differences, for two RunLogs
    of the same net (same knots in the same order). Every node when both nets have the same nodes; the
    knots and bullets alone when one is a cable net and the other is not (or has other sections):
    docs/models/cable_net.md#cable-model's lumped-against-cable check ("same deployment": the knots sit where they do)."""
    if log_a.n_knots != log_b.n_knots:
        raise ValueError(f"the runs have different nets ({log_a.n_knots} vs {log_b.n_knots} knots and bullets)")
    ia, ib = common_times(log_a.t, log_b.t)
    if len(ia) < 2:
        raise ValueError("the runs have fewer than two output times in common")
    n = log_a.pos.shape[1] if log_a.pos.shape[1] == log_b.pos.shape[1] else log_a.n_knots
    pa, pb = log_a.pos[ia, :n], log_b.pos[ib, :n]
    va, vb = log_a.vel[ia, :n], log_b.vel[ib, :n]
    pos, vel = rmse_stats(pa, pb), rmse_stats(va, vb)
    out = {
        "common_samples": len(ia),
        "t_end_s": float(log_a.t[ia[-1]]),
        "compared_nodes": n,
        "max_rmse_pos_m": pos["max_over_nodes"],
        "mean_rmse_pos_m": pos["mean_over_nodes"],
        "worst_node_pos": pos["worst_node"],
        "max_rmse_pos_over_time_m": pos["max_over_time"],
        "max_rmse_vel_m_s": vel["max_over_nodes"],
        "mean_rmse_vel_m_s": vel["mean_over_nodes"],
        "max_rmse_vel_over_time_m_s": vel["max_over_time"],
    }
    if log_a.nodes_per_side:
        topo = SquareNetTopology(log_a.nodes_per_side)
        L = (topo.nodes_per_side - 1) * log_a.mesh_length
        aa, ab = mouth_area(pa, topo) / L**2, mouth_area(pb, topo) / L**2
        out.update(
            {
                "mouth_area_max_ratio_a": float(aa.max()),
                "mouth_area_max_ratio_b": float(ab.max()),
                "max_mouth_area_ratio_difference": float(np.abs(aa - ab).max()),
                "max_net_height_difference_m": float(np.abs(net_height(pa, topo) - net_height(pb, topo)).max()),
            }
        )
    return out
