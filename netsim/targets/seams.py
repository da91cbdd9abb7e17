"""Overlapping a convex decomposition's hulls across their seams (``target.seam_overlap``).

A convex decomposition (CoACD) cuts the mesh with planes and hulls each part, so neighbouring hulls
meet face to face on a cut plane (or leave a crack of a fraction of a millimetre). Where the net is
pressed into the surface at such a seam, each hull's shortest way out is sideways through the cut
face as soon as the node or thread is deeper than it is far from the seam: the two hulls push it
sideways in opposite directions, nothing pushes it out, and it is squeezed in the seam. On the skinned
headline (docs/notes/cable_net.md) a thread lay along the Zenit-2's x = 0 cut at the engine end, pressed by
hull 36 towards -x and hull 38 towards +x with 265 N each, its knot chattering at 5 m/s from step to
step.

:func:`overlap_seams` extrudes every hull across each of its faces that lies on a cut plane shared
with a neighbour (opposite normals, planes within ``GAP_TOLERANCE_M``, the two faces overlapping in
the plane) by up to ``distance``, into the neighbour: a cut-face vertex v is moved to v + t n with the
largest t <= distance at which it stays inside the union of the original hulls (within
``SURFACE_TOLERANCE_M``). So the outer surface does not move (by more than the tolerance), the hulls
overlap by up to 2 x distance at every seam, and a node or thread pressed less than that deep finds
its shortest way out through the outer surface.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import ConvexHull

from netsim.targets.convex import outward_hull

GAP_TOLERANCE_M = 2e-3  # two cut faces this far apart (a crack) still make one seam
ON_PLANE_M = 1e-5  # a vertex this close to a facet's plane lies on it
SURFACE_TOLERANCE_M = 5e-4  # how far outside the original hulls an extruded vertex may reach
_BISECTIONS = 20


def _planes(vertices: np.ndarray) -> np.ndarray:
    """[F, 4] the distinct outward facet planes (n, d) of a hull: inside where n.x + d <= 0."""
    eq = ConvexHull(vertices).equations
    _, keep = np.unique(np.round(eq, 7), axis=0, return_index=True)
    return eq[np.sort(keep)]


def _outside(points: np.ndarray, planes: list[np.ndarray]) -> np.ndarray:
    """[P] how far outside the union of the hulls each point is [m] (<= 0 inside one of them; the
    largest facet violation of the nearest hull, a lower bound of the distance that is exact near a face)."""
    return np.min(np.stack([np.max(points @ q[:, :3].T + q[:, 3], axis=1) for q in planes]), axis=0)


def _in_plane_box(points: np.ndarray, n: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(the points' bounding box in the plane of normal ``n`` [4], the plane's two axes a, b [3])."""
    a = np.cross(n, [1.0, 0.0, 0.0] if abs(n[0]) < 0.9 else [0.0, 1.0, 0.0])
    a /= np.linalg.norm(a)
    b = np.cross(n, a)
    pa, pb = points @ a, points @ b
    return np.array([pa.min(), pa.max(), pb.min(), pb.max()]), a, b


def seam_faces(
    hulls: list[np.ndarray], planes: list[np.ndarray] | None = None
) -> list[list[tuple[np.ndarray, np.ndarray]]]:
    """Per hull, its faces on a seam: (plane (n, d) [4], the hull's vertex indices on it). ``planes``: each
    hull's :func:`_planes`, when the caller has them already."""
    planes = planes if planes is not None else [_planes(v) for v in hulls]
    out: list[list[tuple[np.ndarray, np.ndarray]]] = [[] for _ in hulls]
    for k, v in enumerate(hulls):
        for e in planes[k]:
            on = np.flatnonzero(np.abs(v @ e[:3] + e[3]) < ON_PLANE_M)
            if on.size < 3:
                continue
            box, a, b = _in_plane_box(v[on], e[:3])
            for j, w in enumerate(hulls):
                if j == k:
                    continue
                q = planes[j]
                facing = (q[:, :3] @ e[:3] < -1.0 + 1e-8) & (np.abs(q[:, 3] + e[3]) < GAP_TOLERANCE_M)
                hit = False
                for f in q[facing]:
                    onb = w[np.abs(w @ f[:3] + f[3]) < ON_PLANE_M]
                    if len(onb) < 3:
                        continue
                    pa, pb = onb @ a, onb @ b
                    if box[0] < pa.max() and pa.min() < box[1] and box[2] < pb.max() and pb.min() < box[3]:
                        hit = True
                        break
                if hit:
                    out[k].append((e, on))
                    break
    return out


def overlap_seams(hulls: list[tuple[np.ndarray, np.ndarray]], distance: float) -> tuple[list, dict]:
    """The hulls (vertices [V, 3] m, faces [F, 3]) extruded across their seams by up to ``distance`` [m]
    (module docstring), and a report: seam faces, vertices moved, the mean extrusion [m] and how far the
    new hulls reach outside the old union [m]."""
    if distance <= 0:
        return hulls, {"seam_faces": 0}
    verts = [np.asarray(v, float) for v, _ in hulls]
    planes = [_planes(v) for v in verts]
    faces = seam_faces(verts, planes)
    new, moved, reach = [], 0, []
    for v, seams in zip(verts, faces):
        extra = []
        for e, on in seams:
            base, n = v[on], e[:3]
            lo, hi = np.zeros(len(on)), np.full(len(on), float(distance))
            ok = _outside(base + hi[:, None] * n, planes) <= SURFACE_TOLERANCE_M
            lo[ok] = hi[ok]
            for _ in range(_BISECTIONS):  # the largest t that stays within the union
                todo = ~ok
                if not todo.any():
                    break
                mid = 0.5 * (lo + hi)
                inside = _outside(base + mid[:, None] * n, planes) <= SURFACE_TOLERANCE_M
                lo = np.where(todo & inside, mid, lo)
                hi = np.where(todo & ~inside, mid, hi)
            extra.append(base + lo[:, None] * n)
            moved += int(np.count_nonzero(lo > 0))
            reach.extend(lo.tolist())
        new.append(outward_hull(np.vstack([v] + extra) if extra else v))
    out_reach = float(max((_outside(v, planes).max() for v, _ in new), default=0.0))
    report = {
        "seam_faces": int(sum(len(s) for s in faces)),
        "vertices_moved": moved,
        "mean_extrusion_m": float(np.mean(reach)) if reach else 0.0,
        "outside_original_m": max(out_reach, 0.0),
    }
    return new, report
