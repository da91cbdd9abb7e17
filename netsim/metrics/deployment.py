"""Deployment metrics of docs/models/metrics.md, computed from logged node states only (any run, any engine).

Shapes: T samples, N nodes. Node indices follow docs/models/net.md#topology (0-based here).
"""

from __future__ import annotations

import numpy as np

from netsim.metrics.energy import kinetic_energy, linear_momentum
from netsim.net.cable import net_proper_nodes
from netsim.net.topology import SquareNetTopology

EFFECTIVE_AREA_FRACTION = 0.8  # docs/models/metrics.md: effective period = time with A > 0.8 L^2


def shoelace_area(xy: np.ndarray) -> np.ndarray:
    """Area [m^2] of polygons [..., P, 2] (vertices in order)."""
    x, y = xy[..., 0], xy[..., 1]
    return 0.5 * np.abs(np.sum(x * np.roll(y, -1, axis=-1) - np.roll(x, -1, axis=-1) * y, axis=-1))


def mouth_area(pos: np.ndarray, topo: SquareNetTopology) -> np.ndarray:
    """A(t) [m^2]: shoelace area of the perimeter knots projected on x-y. pos [T, N, 3] -> [T]."""
    return shoelace_area(pos[..., topo.perimeter, :2])


def net_height(pos: np.ndarray, topo: SquareNetTopology) -> np.ndarray:
    """h(t) = |z_inner - mean z of the four net-proper corners| [m]."""
    z_inner = pos[..., topo.centre_nodes, 2].mean(axis=-1)
    return np.abs(z_inner - pos[..., topo.corner_net_nodes, 2].mean(axis=-1))


def mouth_diagonal(pos: np.ndarray, topo: SquareNetTopology) -> np.ndarray:
    """Mean of the two projected corner-to-corner diagonals of the net proper [m]."""
    c = pos[..., topo.corner_net_nodes, :2]
    d1 = np.linalg.norm(c[..., 3, :] - c[..., 0, :], axis=-1)
    d2 = np.linalg.norm(c[..., 2, :] - c[..., 1, :], axis=-1)
    return 0.5 * (d1 + d2)


def time_above(t: np.ndarray, y: np.ndarray, level: float) -> float:
    """Total time [s] with y(t) > level, y linear between samples."""
    total = 0.0
    for t0, t1, y0, y1 in zip(t[:-1], t[1:], y[:-1], y[1:]):
        a0, a1 = y0 > level, y1 > level
        if a0 and a1:
            total += t1 - t0
        elif a0 != a1:
            frac = (level - y0) / (y1 - y0)
            total += (t1 - t0) * ((1 - frac) if a1 else frac)
    return float(total)


def net_proper(topo: SquareNetTopology, n_nodes: int) -> np.ndarray:
    """The net proper's nodes (netsim.net.cable.net_proper_nodes): the knots, and a cable net's section points."""
    return net_proper_nodes(topo.n_nodes, topo.n_net_nodes, n_nodes)


def centroid_velocities(vel: np.ndarray, masses: np.ndarray, topo: SquareNetTopology):
    """(v_c, v_net) [T, 3]: velocities of the corner masses' and the net proper's centres of mass."""
    cm = topo.corner_mass_nodes
    net = net_proper(topo, masses.shape[0])
    vc = linear_momentum(masses[cm], vel[..., cm, :]) / masses[cm].sum()
    vn = linear_momentum(masses[net], vel[..., net, :]) / masses[net].sum()
    return vc, vn


def centroid_bounds(vel0: np.ndarray, masses: np.ndarray, topo: SquareNetTopology, axis: int = 2) -> dict:
    """Analytic bounds of docs/models/metrics.md on the centroid velocities along the deployment axis.

    Returns p0/M, the [lo, hi] intervals of v_c and v_net, eps0 and eps_max [J].
    """
    cm = topo.corner_mass_nodes
    net = net_proper(topo, masses.shape[0])
    Mc, Mn = masses[cm].sum(), masses[net].sum()
    M = Mc + Mn
    vc0, vn0 = (x[axis] for x in centroid_velocities(vel0, masses, topo))
    vc0_3, vn0_3 = centroid_velocities(vel0, masses, topo)
    E0 = float(kinetic_energy(masses, vel0))
    eps0 = E0 - 0.5 * Mc * vc0_3 @ vc0_3 - 0.5 * Mn * vn0_3 @ vn0_3
    p0 = Mc * vc0 + Mn * vn0
    S = np.sqrt((vc0 - vn0) ** 2 + 2 * M * eps0 / (Mc * Mn))
    eps_max = Mn * Mc / (2 * M) * (vc0 - vn0) ** 2 + eps0
    return {
        "p0_over_M_m_s": p0 / M,
        "v_corner_bounds_m_s": (p0 / M - Mn / M * S, p0 / M + Mn / M * S),
        "v_net_bounds_m_s": (p0 / M - Mc / M * S, p0 / M + Mc / M * S),
        "eps0_J": eps0,
        "eps_max_J": eps_max,
        "M_c_kg": Mc,
        "M_net_kg": Mn,
    }


def mirror_asymmetry(pos: np.ndarray, topo: SquareNetTopology) -> float:
    """Largest distance [m] between a node and the mirror image of its mirror partner, over both
    mirror planes (y-z: x -> -x; x-z: y -> -y) and all samples."""
    worst = 0.0
    pos = pos[..., : topo.n_nodes, :]  # the knots and bullets (a cable net's section points follow)
    for perm, flip in ((topo.mirror_x(), np.array([-1.0, 1, 1])), (topo.mirror_y(), np.array([1.0, -1, 1]))):
        worst = max(worst, float(np.linalg.norm(pos - pos[..., perm, :] * flip, axis=-1).max()))
    return worst


def deployment_metrics(
    t: np.ndarray, pos: np.ndarray, vel: np.ndarray, masses: np.ndarray, topo: SquareNetTopology, mesh_length: float
) -> dict:
    """The deployment geometry and the net's free-flight bounds of a run (JSON-able floats). The
    energy and momentum books are the whole system's (netsim.metrics.books)."""
    L = (topo.nodes_per_side - 1) * mesh_length
    area = mouth_area(pos, topo)
    imax = int(np.argmax(area))
    net = net_proper(topo, masses.shape[0])
    r_net = np.einsum("n,tnk->tk", masses[net], pos[:, net]) / masses[net].sum()
    out = {
        "mouth_area_max_ratio": float(area[imax] / L**2),
        "time_of_max_area_s": float(t[imax]),
        "distance_travelled_m": float(np.linalg.norm(r_net[imax] - r_net[0])),
        "effective_period_s": time_above(t, area, EFFECTIVE_AREA_FRACTION * L**2),
        "net_height_at_max_area_m": float(net_height(pos[imax], topo)),
        "mouth_diagonal_max_m": float(mouth_diagonal(pos, topo).max()),
        "sim_duration_s": float(t[-1] - t[0]),
        "net_side_m": L,
    }
    b = centroid_bounds(vel[0], masses, topo)
    vc, vn = centroid_velocities(vel, masses, topo)
    lo_c, hi_c = b["v_corner_bounds_m_s"]
    lo_n, hi_n = b["v_net_bounds_m_s"]
    out.update(
        {
            "p0_over_M_m_s": float(b["p0_over_M_m_s"]),
            "centroid_bound_violation_m_s": float(
                max(np.max(vc[:, 2] - hi_c), np.max(lo_c - vc[:, 2]), np.max(vn[:, 2] - hi_n), np.max(lo_n - vn[:, 2]))
            ),
        }
    )
    return out
