"""Threads through the target: the net's threads that cross a hull of the target between two knots outside it."""

from __future__ import annotations

import numpy as np

from netsim.jit import njit
from netsim.log.reader import RunLog
from netsim.metrics.capture.track import TargetTrack

THREAD_CHECK_PERIOD_S = 0.25  # the thread-through-target check runs on samples this far apart


def thread_crossings(log: RunLog, track: TargetTrack, T: int) -> dict:
    """Threads that pass through the target between two knots outside it (the lumped net's threads do
    not collide, docs/models/contact.md#normal-force): per checked sample, the threads whose segment crosses a hull with both
    ends outside it (Cyrus-Beck clipping against the hull's planes), and how deep the deepest one
    cuts (the depth of its clipped part's midpoint below the hull's surface)."""
    links = np.ascontiguousarray(log.links, dtype=np.int64)
    t = log.t[:T]
    step = max(1, int(round(THREAD_CHECK_PERIOD_S / max(float(np.median(np.diff(t))) if T > 1 else 1.0, 1e-12))))
    assert track.hull_planes is not None, "a mesh target's hulls (the caller checks)"
    planes = np.ascontiguousarray(np.concatenate(track.hull_planes), dtype=float)  # [F, 4], hull after hull
    plane_start = np.concatenate([[0], np.cumsum([len(eq) for eq in track.hull_planes])]).astype(np.int64)
    target = log.part("target")
    assert target is not None, "a mesh target's record (its hulls)"
    centre_list, radius_list = [], []
    for v in target["hull_vertices_m"]:
        v = np.asarray(v, float)
        c = v.mean(axis=0)
        centre_list.append(c)
        radius_list.append(float(np.linalg.norm(v - c, axis=1).max()))
    centres, radii = np.asarray(centre_list), np.asarray(radius_list)
    reach = float(np.linalg.norm(track.support, axis=1).max())  # the whole target's bounding radius
    count_list, depth_max, worst_t = [], 0.0, None
    for k in range(0, T, step):
        local = np.ascontiguousarray((log.pos[k] - track.c[k]) @ track.R[k])  # R^T (p - c) for every node
        n, depth = _crossings(local, links, planes, plane_start, centres, radii, reach)
        count_list.append(n)
        if depth > depth_max:
            depth_max, worst_t = depth, float(t[k])
    counts = np.array(count_list)
    return {
        "threads_through_target_max": int(counts.max(initial=0)),
        "threads_through_target_fraction": float(np.mean(counts > 0)) if counts.size else 0.0,
        "thread_penetration_max_m": depth_max,
        "thread_penetration_max_at_s": worst_t,
    }


@njit(cache=True)
def _segment_point_distance(a, b, c) -> float:
    """Distance [m] from point c to the segment a-b (3-vectors)."""
    ab0, ab1, ab2 = b[0] - a[0], b[1] - a[1], b[2] - a[2]
    den = ab0 * ab0 + ab1 * ab1 + ab2 * ab2
    s = ((c[0] - a[0]) * ab0 + (c[1] - a[1]) * ab1 + (c[2] - a[2]) * ab2) / max(den, 1e-300)
    s = min(max(s, 0.0), 1.0)
    d0, d1, d2 = a[0] + s * ab0 - c[0], a[1] + s * ab1 - c[1], a[2] + s * ab2 - c[2]
    return (d0 * d0 + d1 * d1 + d2 * d2) ** 0.5


@njit(cache=True)
def _crossings(local, links, planes, plane_start, centres, radii, reach):
    """(threads crossing a hull with both ends outside it, the deepest crossing's depth [m]) at one
    sample; ``local`` [N, 3] the nodes in the target's frame, ``planes`` [F, 4] the hulls' outward
    planes n.x + d (hull h owns rows plane_start[h]:plane_start[h + 1])."""
    origin = np.zeros(3)
    count, depth_max = 0, 0.0
    for k in range(links.shape[0]):
        a, b = local[links[k, 0]], local[links[k, 1]]
        if _segment_point_distance(a, b, origin) > reach:  # nowhere near the target
            continue
        crossing = False
        for h in range(radii.shape[0]):
            if _segment_point_distance(a, b, centres[h]) > radii[h]:  # misses the hull's bounding sphere
                continue
            outside_a = outside_b = miss = False
            t_lo, t_hi = 0.0, 1.0
            for f in range(plane_start[h], plane_start[h + 1]):
                da = planes[f, 0] * a[0] + planes[f, 1] * a[1] + planes[f, 2] * a[2] + planes[f, 3]
                db = planes[f, 0] * b[0] + planes[f, 1] * b[1] + planes[f, 2] * b[2] + planes[f, 3]
                outside_a |= da > 0.0
                outside_b |= db > 0.0
                if da > 0.0 and db > 0.0:
                    miss = True
                    break
                if da > 0.0 and db <= 0.0:  # enters through this plane
                    t_lo = max(t_lo, da / (da - db))
                elif da <= 0.0 and db > 0.0:  # leaves through it
                    t_hi = min(t_hi, da / (da - db))
            if miss or not (outside_a and outside_b) or t_lo >= t_hi:
                continue
            crossing = True
            tm = 0.5 * (t_lo + t_hi)
            m0, m1, m2 = a[0] + tm * (b[0] - a[0]), a[1] + tm * (b[1] - a[1]), a[2] + tm * (b[2] - a[2])
            worst = -np.inf
            for f in range(plane_start[h], plane_start[h + 1]):
                worst = max(worst, planes[f, 0] * m0 + planes[f, 1] * m1 + planes[f, 2] * m2 + planes[f, 3])
            depth_max = max(depth_max, -worst)
        if crossing:
            count += 1
    return count, depth_max
