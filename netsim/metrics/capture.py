"""Capture assessment of a run with a target (docs/models/metrics.md "Capture"; docs/models/capture.md#capture-events), from its log.

Works for the fixed analytic cylinder (S4) and any rigid target (its pose over time is logged). Event
times are sample times (resolution: ``output.period``); None where the event does not happen.

- ``first_contact_s``: the first sample with a node pressing on the target.
- Envelopment (per sample), while the net is in contact with the target (it touched it within the last
  ``capture.contact_loss_time``: knots bounce, a wrapped net's contacts come and go from step to step),
  by ``capture.envelopment``: 'quality_index' (default), the capture-quality index is at least
  ``capture.envelopment_threshold`` (0.8, from the S5 study in docs/notes/validation.md); the index is the
  area-weighted share of the target's surface samples (its hulls' facets) inside the convex hull of all
  nodes *and* on the bag's side of the mouth (the plane through the perimeter knots, oriented towards
  the central knot), so a target beside the bag does not count; 'com_in_hull', the target's centre of
  mass inside the nodes' convex hull (fires at first contact when the corner masses lead the net by
  metres: every S5 case). Both verdicts are reported. ``envelopment_s``: its first sample;
  ``envelopment_intervals_s``; ``envelopment_duration_s``: the longest interval;
  ``sufficient_for_closure``: that interval lasts at least ``capture.closure_time_required``.
- ``slip_off_s``: after envelopment began, the start of the first window of at least
  ``capture.contact_loss_time`` with no contact and no envelopment (the net let go with its mouth open).
- ``fly_away``: after slip-off, the distance between the net's and the target's centres of mass grew by
  more than ``capture.fly_away_distance`` and is still growing over the last second.
- ``beyond_distal_s``: the intervals [start, end] with all four corner masses beyond the target's
  distal plane (``distal_plane`` says which): for a cylinder (S4) or a cylinder-like stage whose axis
  is along the shot, the plane through its far face, as the source defines it (an engine bell beyond
  the face does not count); otherwise the plane normal to the shot through the target's farthest
  point (its support plane), recomputed each sample for a tumbling body.
- Closure / re-opening, where the target is a cylinder (S4, or a rigid target with a bounding cylinder
  whose axis is within ``AXIS_ALIGNMENT_DEG`` of the ejection direction): ``closure_s`` the first sample
  with all four corner masses beyond the cylinder's distal face and within R/2 of its axis;
  ``reopening_s`` after closure, the first with all four farther than R from the axis.
- With a closing mechanism (or any run): the mouth is *closed* while the RMS distance of the
  perimeter knots from their centroid is below ``capture.closed_mouth_radius`` times the target's
  bounding radius (its farthest point from its centre of mass): the mouth is drawn in around the
  target, not just folded (a folded loop's area can vanish while it is wide open); the target is
  *enclosed* while it is enveloped and the mouth is closed. ``closure_time_s``: the first enclosed sample; ``enclosed_duration_s``: from then until
  the target stops being enclosed for ``contact_loss_time`` (or the end); ``captured``: enclosed from
  closure to the end of the run. Peak cord tensions, and the chaser's attitude excursion (largest
  rotation from its initial attitude) for safety.
- Contact counts (peak simultaneous node-target and node-node contacts, samples in contact), peak
  normal and friction forces on the chosen nodes (S4: node 15 on the top face, node 9 on the side),
  and with a tether the chaser's smallest clearance to the target's hulls (a lower bound from the hull
  planes, measured from the chaser's centre).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import yaml

from netsim.jit import njit
from netsim.laws.quaternion import quat_to_matrices
from netsim.log.reader import RunLog

REPORTED_NODES = (15, 9)  # thesis numbers (S4)
AXIS_ALIGNMENT_DEG = 10.0  # closure is defined for a cylinder whose axis is this close to the ejection direction
DEFAULT_THRESHOLDS = {
    "closure_time_required": 10.0,
    "contact_loss_time": 1.0,
    "fly_away_distance": 2.0,
    "closed_mouth_radius": 1.0,
    "envelopment": "quality_index",
    "envelopment_threshold": 0.8,
    "quality_period": 0.1,
    "tow_strength_factor": 3.0,
    "tow_keep_out_distance": 2.5,
}
CYLINDER_SURFACE_RINGS = 9  # a fixed cylinder's surface samples: rings of 64 points along its height, plus caps


def _first(t: np.ndarray, mask: np.ndarray):
    idx = np.flatnonzero(mask)
    return float(t[idx[0]]) if idx.size else None


def _intervals(t: np.ndarray, mask: np.ndarray) -> list[list[float]]:
    out, start, prev = [], None, None
    for ti, m in zip(t, mask):
        if m and start is None:
            start = float(ti)
        elif not m and start is not None:
            assert prev is not None, "set in the sample that set start"
            out.append([start, float(prev)])
            start = None
        prev = ti
    if start is not None:
        out.append([start, float(t[-1])])
    return out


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


def thresholds(log: RunLog) -> dict:
    """The run's capture and towing thresholds: the ``capture:`` section over the defaults."""
    cfg = yaml.safe_load(log.config_yaml) if log.config_yaml else {}
    return {**DEFAULT_THRESHOLDS, **((cfg or {}).get("capture") or {})}


def net_centre_of_mass(log: RunLog) -> np.ndarray:
    """[T, 3] the net's centre of mass (its nodes') [m]."""
    m = log.masses
    return np.einsum("n,tni->ti", m, log.pos) / m.sum()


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


def capture_metrics(log: RunLog, ejection_direction=(0.0, 0.0, -1.0)) -> dict:
    d = np.asarray(ejection_direction, float)
    d = d / np.linalg.norm(d)
    track = TargetTrack(log)
    contact = log.channel("target")
    T = min(track.n, len(log.t), len(contact["t_s"]))
    t = log.t[:T]
    c = {k: contact[k][:T] for k in ("target_contacts", "node_contacts", "normal_force_N", "friction_force_N")}
    pos = log.pos[:T]
    th = thresholds(log)
    corners = np.flatnonzero(np.asarray(log.topology["is_corner_mass"], bool))
    pc = pos[:, corners]  # [T, 4, 3]
    in_contact = c["target_contacts"] > 0
    # "in contact": touched within the last contact_loss_time (a running window over the samples)
    held = in_contact_window(t, in_contact, th["contact_loss_time"])

    # beyond the distal plane: a cylinder-like stage's far face where its axis is along the shot (the
    # source's "distal face"; an engine bell beyond it does not count), else the support plane
    distal = track.support_distance(d)[:T]
    distal_plane = "support plane"
    face = _cylinder_face_distance(track, t, d)
    if face is not None:
        distal = np.where(np.isfinite(face), face, distal)
        distal_plane = "cylinder face" if np.isfinite(face).all() else "cylinder face where aligned, else support plane"
    beyond = (pc @ d > distal[:, None]).all(axis=1)

    # envelopment, with the net in contact: the capture-quality index at or above the threshold (the
    # source's "the net goes around the whole debris"), or the target's centre of mass inside the nodes'
    # convex hull ('com_in_hull'); both are computed (one hull per sample), the config picks the verdict
    ratio = mouth_radius_ratio(log, track, T)
    closed = ratio < th["closed_mouth_radius"] if ratio is not None else None
    quality, com_inside = envelopment_series(log, track, pos, held, th["quality_period"], closed)
    dist = np.linalg.norm(net_centre_of_mass(log)[:T] - track.c[:T], axis=1)
    verdicts = {"com_in_hull": com_inside, "quality_index": held & (quality >= th["envelopment_threshold"] - 1e-12)}
    first_contact = _first(t, in_contact)
    out: dict = {}
    # the chosen criterion's verdicts unsuffixed; both criteria's, suffixed, so one run shows both
    for name, enveloped in verdicts.items():
        v = _classification(t, enveloped, in_contact, dist, th, first_contact)
        if closed is not None:
            v.update(_enclosure_verdict(t, enveloped & closed, th))
        out.update({f"{k}_{name}": x for k, x in v.items() if k in SUFFIXED})
        if name == th["envelopment"]:
            out.update(v)
    out.update(
        {
            "first_contact_s": first_contact,
            "envelopment_criterion": th["envelopment"],
            "max_capture_quality": float(quality.max(initial=0.0)),
            "capture_quality_at_first_contact": float(quality[int(np.argmax(in_contact))])
            if in_contact.any()
            else None,
            "beyond_distal_s": _intervals(t, beyond),
            "beyond_distal_total_s": float(sum(b - a for a, b in _intervals(t, beyond))),
            "distal_plane": distal_plane,
            "final_net_target_distance_m": float(dist[-1]) if T else None,
            "max_target_contacts": int(c["target_contacts"].max(initial=0)),
            "max_node_contacts": int(c["node_contacts"].max(initial=0)),
            "contact_samples": int(np.count_nonzero(in_contact)),
        }
    )
    out.update(_closure(track, pc, t, d))
    out.update(_closing_loads(log, ratio))
    if track.hull_planes is not None and log.topology.get("links"):
        out.update(thread_crossings(log, track, T))
    n = c["normal_force_N"].shape[1]
    for node in REPORTED_NODES:
        if node <= n:
            out[f"node_{node}_max_normal_force_N"] = float(c["normal_force_N"][:, node - 1].max(initial=0.0))
            out[f"node_{node}_max_friction_force_N"] = float(c["friction_force_N"][:, node - 1].max(initial=0.0))
    if log.part("chaser") is not None and track.hull_planes is not None:
        chaser = log.channel("chaser")["pose"][:T, :3]
        clearance = track.clearance(chaser)
        out["min_chaser_target_clearance_m"] = float(clearance.min())
        out["min_chaser_target_clearance_at_s"] = float(t[int(clearance.argmin())])
    return out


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


def mouth_radius(pos: np.ndarray, perimeter: np.ndarray) -> np.ndarray:
    """[T] the RMS distance of the perimeter knots from their centroid [m]."""
    p = pos[:, perimeter]
    return np.sqrt(np.mean(np.sum((p - p.mean(axis=1, keepdims=True)) ** 2, axis=2), axis=1))


#: the verdicts reported for both envelopment criteria (suffixed _com_in_hull and _quality_index)
SUFFIXED = (
    "envelopment_s",
    "envelopment_duration_s",
    "sufficient_for_closure",
    "slip_off_s",
    "fly_away",
    "capture_outcome",
    "closure_time_s",
    "enclosed_duration_s",
    "captured",
    "escape_s",
)


def _classification(
    t: np.ndarray, enveloped: np.ndarray, in_contact: np.ndarray, dist: np.ndarray, th: dict, first_contact
) -> dict:
    """docs/models/scenarios.md S5's classification of one envelopment verdict series: envelopment, its longest
    interval and whether it suffices for closure, slip-off, fly-away and the outcome."""
    env_iv = _intervals(t, enveloped)
    longest = max((b - a for a, b in env_iv), default=0.0)
    envelopment = _first(t, enveloped)
    # slip-off: after envelopment began, a window >= contact_loss_time without contact or envelopment
    slip_off = None
    if envelopment is not None:
        free = ~in_contact & ~enveloped & (t > envelopment)  # windows of no contact at all, net not around
        for a, b in _intervals(t, free):
            if b - a >= th["contact_loss_time"] - 1e-9:
                slip_off = a
                break
    fly_away = False
    if slip_off is not None:
        k0 = int(np.searchsorted(t, slip_off))
        k_last = int(np.searchsorted(t, t[-1] - 1.0))
        fly_away = bool(dist[-1] - dist[k0] > th["fly_away_distance"] and dist[-1] > dist[min(k_last, len(t) - 1)])
    sufficient = bool(longest >= th["closure_time_required"] - 1e-9)
    outcome = (
        "fly_away"
        if fly_away
        else "slip_off"
        if slip_off is not None
        else "enveloped_sufficient"
        if sufficient
        else "enveloped"
        if envelopment is not None
        else "contact"
        if first_contact is not None
        else "no_contact"
    )
    return {
        "envelopment_s": envelopment,
        "envelopment_duration_s": float(longest),
        "envelopment_intervals_s": env_iv,
        "sufficient_for_closure": sufficient,
        "slip_off": slip_off is not None,
        "slip_off_s": slip_off,
        "fly_away": fly_away,
        "capture_outcome": outcome,
    }


def in_contact_window(t: np.ndarray, in_contact: np.ndarray, loss_time: float) -> np.ndarray:
    """[T] "in contact": the net touched the target within the last ``loss_time`` seconds (a running
    window over the samples: knots bounce, a wrapped net's contacts come and go from step to step)."""
    last_touch = np.maximum.accumulate(np.where(in_contact, t, -np.inf))
    return t - last_touch < loss_time - 1e-9


def mouth_radius_ratio(log: RunLog, track: TargetTrack, T: int) -> np.ndarray | None:
    """[T] the perimeter knots' RMS radius over the target's bounding radius (its farthest point from
    its centre of mass); the mouth is closed below ``capture.closed_mouth_radius``. None for a net
    without a perimeter."""
    from netsim.net.topology import SquareNetTopology

    if not log.nodes_per_side:
        return None
    bounding_radius = float(np.linalg.norm(track.support, axis=1).max())
    return mouth_radius(log.pos[:T], SquareNetTopology(log.nodes_per_side).perimeter) / bounding_radius


def _enclosure_verdict(t: np.ndarray, enclosed: np.ndarray, th: dict) -> dict:
    """Closure (the first enclosed sample), how long the target stays enclosed, and whether it is
    captured (enclosed from closure to the end, gaps shorter than contact_loss_time forgiven)."""
    closure = _first(t, enclosed)
    duration, captured, escape = 0.0, False, None
    if closure is not None:
        after = (t >= closure) & ~enclosed
        for a, b in _intervals(t, after):
            if b - a >= th["contact_loss_time"] - 1e-9 or b >= t[-1]:
                escape = a
                break
        captured = escape is None
        duration = float((escape if escape is not None else t[-1]) - closure)
    return {"closure_time_s": closure, "enclosed_duration_s": duration, "captured": bool(captured), "escape_s": escape}


def _closing_loads(log: RunLog, ratio: np.ndarray | None) -> dict:
    """The mouth's smallest radius (``ratio``: mouth_radius_ratio), the cords' peak tensions and the
    chaser's attitude excursion."""
    out: dict = {}
    if ratio is not None:
        out["min_mouth_radius_ratio"] = float(ratio.min())
    cords = log.instances("cord")
    if cords:
        peaks = [float(np.max(log.channel(k)["peak_tension_N"], initial=0.0)) for k in cords]
        out["max_cord_tension_N"] = max(peaks)
        out["max_cord_tension_per_cord_N"] = peaks
    if log.part("chaser") is not None:
        q = log.channel("chaser")["pose"][:, 3:]
        q = q / np.linalg.norm(q, axis=1, keepdims=True)
        dot = np.clip(np.abs(q @ q[0]), 0.0, 1.0)
        out["chaser_attitude_excursion_deg"] = float(np.degrees(2 * np.arccos(dot)).max())
    return out


def _cylinder_axes(track: TargetTrack, T: int, d: np.ndarray):
    """(unit axis pointing along the shot [T, 3], centre [T, 3], aligned [T]) of the bounding cylinder."""
    cyl = track.cylinder
    assert cyl is not None, "the callers check for a cylinder"
    axis = np.einsum("tij,j->ti", track.R[:T], np.asarray(cyl["axis"], float))
    axis /= np.linalg.norm(axis, axis=1, keepdims=True)
    centre = np.einsum("tij,j->ti", track.R[:T], np.asarray(cyl["centre_m"], float)) + track.c[:T]
    along = axis @ d
    aligned = np.abs(along) >= np.cos(np.deg2rad(AXIS_ALIGNMENT_DEG))
    return axis * np.where(along < 0, -1.0, 1.0)[:, None], centre, aligned


def _cylinder_face_distance(track: TargetTrack, t: np.ndarray, d: np.ndarray):
    """[T] the offset along d of the cylinder's far face (its farthest rim point), NaN where the axis is
    not along the shot; None without a cylinder."""
    if track.cylinder is None:
        return None
    T = len(t)
    axis, centre, aligned = _cylinder_axes(track, T, d)
    cos = np.clip(axis @ d, -1.0, 1.0)
    far = (
        centre @ d
        + 0.5 * float(track.cylinder["length_m"]) * cos
        + float(track.cylinder["radius_m"]) * np.sqrt(1 - cos**2)
    )
    return np.where(aligned, far, np.nan)


def _closure(track: TargetTrack, pc: np.ndarray, t: np.ndarray, d: np.ndarray) -> dict:
    """Closure and re-opening about a cylinder-like target's axis (None where it does not apply)."""
    cyl = track.cylinder
    if cyl is None:
        return {"closure_s": None, "reopening_s": None, "closure_applicable": False}
    T = len(t)
    axis, centre, aligned = _cylinder_axes(track, T, d)
    rel = pc - centre[:, None, :]  # [T, 4, 3]
    h = np.einsum("tci,ti->tc", rel, axis)
    rho = np.linalg.norm(rel - h[..., None] * axis[:, None, :], axis=2)
    R = float(cyl["radius_m"])
    beyond_face = (h > 0.5 * float(cyl["length_m"])).all(axis=1)
    closed = aligned & beyond_face & (rho < 0.5 * R).all(axis=1)
    closure = _first(t, closed)
    reopening = None
    if closure is not None:
        reopening = _first(t, (t > closure) & aligned & (rho > R).all(axis=1))
    return {"closure_s": closure, "reopening_s": reopening, "closure_applicable": bool(aligned.all())}
