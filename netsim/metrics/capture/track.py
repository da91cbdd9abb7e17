"""The target's track from the log: its pose at every sample and its body-frame shape (support points,
hull planes, bounding cylinder, area-weighted surface samples)."""

from __future__ import annotations

from typing import Any

import numpy as np

from netsim.laws.quaternion import quat_to_matrices
from netsim.log.reader import RunLog

CYLINDER_SURFACE_RINGS = 9  # a fixed cylinder's surface samples: rings of 64 points along its height, plus caps


class TargetTrack:
    """The target's pose at every sample: centre of mass c [T, 3] and rotation R [T, 3, 3] (body to
    world), with its body-frame shape (support points, hull planes, bounding cylinder)."""

    cylinder: dict[str, Any] | None  # the bounding cylinder: axis, centre_m, radius_m, length_m (body frame)
    hull_planes: list[np.ndarray] | None  # per hull [F, 4] facet planes (body frame); None for the analytic cylinder

    def __init__(self, log: RunLog):
        tg = log.part("target")
        assert tg is not None, "a target's track needs a log with a target"
        T = len(log.t)
        if tg["kind"] == "cylinder":
            self.c = np.tile(np.asarray(tg["centre_m"], float), (T, 1))
            self.R = np.tile(np.eye(3), (T, 1, 1))
            r, h = float(tg["radius_m"]), float(tg["height_m"])
            ang = np.linspace(0, 2 * np.pi, 64, endpoint=False)
            ring = np.stack([r * np.cos(ang), r * np.sin(ang), np.zeros_like(ang)], axis=1)
            self.support = np.concatenate([ring + [0, 0, 0.5 * h], ring - [0, 0, 0.5 * h]])
            self.cylinder = {"axis": [0.0, 0.0, 1.0], "centre_m": [0.0, 0.0, 0.0], "radius_m": r, "length_m": h}
            self.hull_planes = None
            rings = np.concatenate([ring + [0, 0, z] for z in np.linspace(-0.5 * h, 0.5 * h, CYLINDER_SURFACE_RINGS)])
            hulls = [rings]
        else:
            tr = log.channel("target")
            n = min(T, len(tr["t_s"]))
            self.c = tr["pose"][:n, :3]
            self.R = quat_to_matrices(tr["pose"][:n, 3:])
            self.support = np.concatenate([np.asarray(v, float) for v in tg["hull_vertices_m"]])
            self.cylinder = tg.get("cylinder")
            from scipy.spatial import ConvexHull

            self.hull_planes = [ConvexHull(np.asarray(v, float)).equations for v in tg["hull_vertices_m"]]
            hulls = [np.asarray(v, float) for v in tg["hull_vertices_m"]]
        self.n = len(self.c)
        self.surface_points, self.surface_weights = surface_samples(hulls)

    def world(self, k: int | np.integer, points: np.ndarray) -> np.ndarray:
        """[S, 3] body-frame points in the world at sample k [m]."""
        return points @ self.R[k].T + self.c[k]

    def support_distance(self, d: np.ndarray) -> np.ndarray:
        """[T] the largest d . x over the target's points (the distal plane's offset along d) [m]."""
        world = np.einsum("tij,vj->tvi", self.R, self.support) + self.c[:, None, :]
        return (world @ d).max(axis=1)

    def clearance(self, points: np.ndarray) -> np.ndarray:
        """[T] a lower bound of the distance from points [T, 3] to the target's hulls [m] (largest signed
        facet distance, minimised over the hulls; negative inside)."""
        if self.hull_planes is None:
            return np.full(len(points), np.nan)
        local = np.einsum("tji,tj->ti", self.R, points - self.c)  # R^T (p - c)
        best = np.full(len(points), np.inf)
        for eq in self.hull_planes:
            best = np.minimum(best, (local @ eq[:, :3].T + eq[:, 3]).max(axis=1))
        return best


def surface_samples(hulls: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """Area-weighted samples of a target's surface [S, 3] (body frame) and their weights [S] (summing
    to 1): the centroid of every facet triangle of each convex hull, weighted by its area, plus the
    hull's vertices sharing a tenth of its weight (so a thin part's edges count too)."""
    from scipy.spatial import ConvexHull, QhullError

    pts, wts = [], []
    for v in hulls:
        try:
            hull = ConvexHull(v)
        except (QhullError, ValueError):
            continue
        tri = v[hull.simplices]  # [F, 3, 3]
        area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
        total = float(area.sum())
        verts = v[hull.vertices]
        pts += [tri.mean(axis=1), verts]
        wts += [0.9 * area, np.full(len(verts), 0.1 * total / len(verts))]
    points, weights = np.concatenate(pts), np.concatenate(wts)
    return points, weights / weights.sum()
