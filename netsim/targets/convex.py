"""Convex-hull primitives the decomposition, the reachable solid and the seam check share.

They import nothing of netsim's, so netsim.targets.decompose (which uses the reachable solid and the
seam check) and those modules (which use these) do not import one another in a cycle.
"""

from __future__ import annotations

import numpy as np


def hull_halfspaces(vertices: np.ndarray) -> np.ndarray:
    """[F, 4] outward facet planes (n, d) of the convex hull of ``vertices``: inside where n.x + d <= 0."""
    from scipy.spatial import ConvexHull

    return ConvexHull(vertices).equations


def outward_hull(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(vertices [V, 3], faces [F, 3]) of the convex hull of ``points``, each face wound along its facet's
    outward normal (raises scipy's QhullError for a flat or degenerate set)."""
    from scipy.spatial import ConvexHull

    hull = ConvexHull(points)
    keep = hull.vertices
    index = np.full(len(points), -1)
    index[keep] = np.arange(keep.size)
    tri = hull.simplices.copy()
    p = points[tri]
    flip = np.einsum("ij,ij->i", np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), hull.equations[:, :3]) < 0
    tri[flip] = tri[flip][:, ::-1]
    return points[keep], index[tri]


def run_coacd(mesh, params: dict) -> list:
    """CoACD's convex parts of ``mesh`` (a trimesh) for its keyword ``params``: [(vertices [V, 3] [m],
    faces [F, 3])]."""
    import coacd

    coacd.set_log_level("error")
    cm = coacd.Mesh(np.asarray(mesh.vertices, float), np.asarray(mesh.faces, np.int64))
    parts = coacd.run_coacd(cm, **params)
    return [(np.asarray(v, float), np.asarray(f, np.int64)) for v, f in parts]
