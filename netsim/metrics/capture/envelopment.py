"""Envelopment: the capture-quality index (the target's surface inside the nodes' convex hull and on the
bag's side of the mouth) and the target's centre of mass inside that hull, per sample."""

from __future__ import annotations

import numpy as np

from netsim.log.reader import RunLog
from netsim.metrics.capture.track import TargetTrack


def _hull_equations(points: np.ndarray) -> np.ndarray | None:
    """The facet planes [F, 4] (outward normal, offset) of the points' convex hull, None if it is flat."""
    from scipy.spatial import ConvexHull, QhullError

    try:
        return ConvexHull(points).equations
    except (QhullError, ValueError):  # a flat (stowed) net has no volume
        return None


def _inside(eq: np.ndarray | None, query: np.ndarray, margin: float = 0.0) -> np.ndarray:
    """[Q] whether each query point [Q, 3] lies inside the hull with planes ``eq`` (or within ``margin``
    [m] outside every plane)."""
    if eq is None:
        return np.zeros(len(query), bool)
    return np.all(query @ eq[:, :3].T + eq[:, 3] <= margin + 1e-9, axis=1)


def mouth_side(pos: np.ndarray, perimeter: np.ndarray, bottom: int, points: np.ndarray) -> np.ndarray:
    """[Q] whether each point lies on the bag's side of the mouth: the plane fitted (least squares)
    through the perimeter knots, oriented towards the net's central knot (the bag's bottom)."""
    rim = pos[perimeter]
    centre = rim.mean(axis=0)
    normal = np.linalg.svd(rim - centre, full_matrices=False)[2][-1]
    if normal @ (pos[bottom] - centre) < 0:
        normal = -normal
    return (points - centre) @ normal >= 0.0


def hull_margin(mesh_length: float) -> float:
    """How far outside the knots' convex hull a target surface sample still counts as inside [m]: the
    sagitta of one mesh cell bent to a radius of one mesh length, l0^2 / (8 l0) = l0 / 8. A lumped net
    wrapped tight has its knots on the surface, and the surface between them bulges out of their hull
    by l0^2 / (8 R) on a radius R (6.4 cm for S7's 1 m mesh on the 1.95 m stage): without the margin
    about half of a tightly wrapped surface counted as outside (S7's middle hulls: 0.5-0.7 inside).
    A net cannot conform to finer curvature than its mesh, so l0 / 8 bounds every wrap it can make."""
    return mesh_length / 8.0


def capture_quality(
    pos: np.ndarray,
    eq: np.ndarray | None,
    surface_world: np.ndarray,
    weights: np.ndarray,
    perimeter: np.ndarray | None,
    bottom: int | None,
    margin: float = 0.0,
) -> float:
    """The capture-quality index at one sample: the area-weighted share of the target's surface samples
    inside the nodes' convex hull (within ``margin`` [m] of it, netsim.metrics.capture.hull_margin) and
    on the bag's side of the mouth (docs/models/metrics.md's "capture quality index built from the target volume
    inside the net's convex hull") [-]."""
    inside = _inside(eq, surface_world, margin)
    if perimeter is not None and inside.any():
        assert bottom is not None, "the mouth's side needs the bag's bottom with the perimeter"
        inside &= mouth_side(pos, perimeter, bottom, surface_world)
    return float(weights[inside].sum())


def envelopment_series(
    log: RunLog,
    track: TargetTrack,
    pos: np.ndarray,
    at: np.ndarray,
    quality_period: float = 0.0,
    mouth_closed: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """([T] capture-quality index, [T] target CoM inside the nodes' hull) at the samples where ``at``
    [T] is true (0 and False elsewhere); one convex hull of the nodes per sample serves both. The
    index is computed every ``quality_period`` seconds (and at the start of every run of ``at``
    samples) and held between: 0 computes it at every sample. Where the mouth is closed (``mouth_closed``
    [T], from mouth_closed(); None: never) the bag has no open side, and the
    index is the share inside the hull alone: a cinched rim is a 3D bunch (S7 after closure: singular
    values 17, 15 and 11 m^2 of its spread), whose least-squares plane is arbitrary and cut the stage
    in half (0.5 of its surface "beyond the mouth" while 0.7 lay inside the hull)."""
    perimeter, bottom = None, None
    if log.nodes_per_side:
        from netsim.net.topology import SquareNetTopology

        topo = SquareNetTopology(log.nodes_per_side)
        perimeter, bottom = topo.perimeter, topo.central_node
    quality = np.zeros(len(at))
    com_inside = np.zeros(len(at), bool)
    t = log.t[: len(at)]
    due = -np.inf  # the next time the index is computed
    margin = hull_margin(log.mesh_length) if log.topology.get("rest_length_m") else 0.0
    for k in np.flatnonzero(at):
        eq = _hull_equations(pos[k])
        com_inside[k] = bool(_inside(eq, track.c[k][None])[0])
        if t[k] >= due - 1e-9 or k == 0 or not at[k - 1]:
            open_mouth = perimeter is not None and not (mouth_closed is not None and mouth_closed[k])
            quality[k] = capture_quality(
                pos[k],
                eq,
                track.world(k, track.surface_points),
                track.surface_weights,
                perimeter if open_mouth else None,
                bottom,
                margin,
            )
            due = t[k] + quality_period
        else:
            quality[k] = quality[k - 1]
    return quality, com_inside
