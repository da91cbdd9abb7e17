"""The capture assessment (netsim/metrics/capture/) on constructed logs whose answers are known by
design: envelopment and its duration, slip-off, fly-away, the distal-plane intervals of a rotating
target, closure about a cylinder's axis."""

from __future__ import annotations

import numpy as np

from netsim.log.reader import RunLog
from netsim.metrics.capture import capture_metrics

DT = 0.1
CUBE = [[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]


def _log(pos: np.ndarray, contacts: np.ndarray, pose: np.ndarray | None = None, cylinder=None) -> RunLog:
    T, N, _ = pos.shape
    t = np.arange(T) * DT
    if pose is None:
        pose = np.tile([0, 0, 0, 1.0, 0, 0, 0], (T, 1))
    net = {
        "kind": "net",
        "n_nodes": N,
        "n_threads": 0,
        "mass_kg": [1.0] * N,
        "is_corner_mass": [False] * (N - 4) + [True] * 4,
        "observables": [],
    }
    target = {"kind": "rigid", "fixed": False, "mass_kg": 1.0, "hull_vertices_m": [CUBE], "observables": []}
    if cylinder:
        target["cylinder"] = cylinder
    channels = {
        "net": {"t_s": t},
        "target": {
            "t_s": t,
            "pose": pose,
            "target_contacts": contacts.astype(float),
            "node_contacts": np.zeros(T),
            "normal_force_N": np.zeros((T, N)),
            "friction_force_N": np.zeros((T, N)),
        },
    }
    return RunLog(
        t=t,
        pos=pos,
        vel=np.zeros_like(pos),
        tension=np.zeros((T, 0)),
        parts={"net": net, "target": target},
        channels=channels,
    )


def _around(scale: float) -> np.ndarray:
    """Eight nodes on the corners of a cube of half-side ``scale`` about the origin (the last four
    are the 'corner masses', on the far side z = -scale)."""
    return np.array(
        [[x, y, scale] for x in (-scale, scale) for y in (-scale, scale)]
        + [[x, y, -scale] for x in (-scale, scale) for y in (-scale, scale)],
        float,
    )


def test_envelopment_then_slip_off_then_fly_away():
    # 0-2 s above the target, no contact; 2-14 s around it in contact; then it drifts away at 1 m/s
    T = 201
    t = np.arange(T) * DT
    pos = np.empty((T, 8, 3))
    contacts = np.zeros(T, int)
    for k, tk in enumerate(t):
        if tk < 2.0 - 1e-9:
            pos[k] = _around(0.5) + [0, 0, 5.0]
        elif tk < 14.0 - 1e-9:
            pos[k] = _around(2.0)
            contacts[k] = 5
        else:
            pos[k] = _around(2.0) + [(tk - 14.0 + DT) * 1.0 + 3.0, 0, 0]
    m = capture_metrics(_log(pos, contacts))
    assert abs(m["first_contact_s"] - 2.0) < 1e-9 and abs(m["envelopment_s"] - 2.0) < 1e-9, m
    assert abs(m["envelopment_duration_s"] - 11.9) < 1e-9, m["envelopment_duration_s"]  # 2.0 .. 13.9 (samples)
    assert m["sufficient_for_closure"] and m["slip_off"] and abs(m["slip_off_s"] - 14.0) < 1e-9, m
    assert m["fly_away"] and m["capture_outcome"] == "fly_away", m
    # the corner masses are beyond the target's far face (z < -1) only while around it (z = -2)
    assert m["beyond_distal_s"] == [[2.0, m["beyond_distal_s"][0][1]]] and abs(m["beyond_distal_s"][0][1] - 20.0) < 1e-9


def test_short_envelopment_that_stays_is_not_sufficient_and_not_slip_off():
    T = 81  # 8 s
    pos = np.tile(_around(2.0), (T, 1, 1))
    contacts = np.full(T, 3)
    m = capture_metrics(_log(pos, contacts))
    assert m["envelopment_duration_s"] < 10 and not m["sufficient_for_closure"]
    assert not m["slip_off"] and not m["fly_away"] and m["capture_outcome"] == "enveloped", m


def test_contact_from_one_side_is_not_envelopment():
    T = 50
    pos = np.tile(_around(0.5) + [0, 0, 1.6], (T, 1, 1))  # all nodes above the top face z = 1
    m = capture_metrics(_log(pos, np.full(T, 2)))
    assert m["envelopment_s"] is None and m["capture_outcome"] == "contact", m
    assert m["beyond_distal_s"] == []


def test_distal_plane_follows_a_rotating_target():
    """A 1 x 1 x 1 cube (half-side 1) turned 45 deg about x reaches z = -sqrt(2): corner masses at
    z = -1.2 are beyond its far face when upright, not when turned."""
    T = 20
    pos = np.tile(_around(1.2), (T, 1, 1))
    pose = np.tile([0, 0, 0, 1.0, 0, 0, 0], (T, 1))
    pose[10:, 3:] = [np.cos(np.pi / 8), np.sin(np.pi / 8), 0, 0]
    m = capture_metrics(_log(pos, np.zeros(T), pose))
    assert len(m["beyond_distal_s"]) == 1 and abs(m["beyond_distal_s"][0][1] - 0.9) < 1e-9, m["beyond_distal_s"]


def test_closure_about_an_axis_aligned_cylinder():
    """Corner masses pulled within R/2 of the axis beyond the distal face: closure; then thrown out
    beyond R: re-opening. A cylinder lying across the shot has no closure defined."""
    cyl = {"axis": [0, 0, 1], "centre_m": [0, 0, 0], "radius_m": 1.0, "length_m": 2.0}
    T = 30
    pos = np.tile(_around(2.0), (T, 1, 1))
    pos[10:20, 4:, :2] *= 0.1  # corners at 0.28 m from the axis, z = -2 (beyond the face at -1)
    pos[20:, 4:, :2] *= 1.0  # back out at 2.8 m
    m = capture_metrics(_log(pos, np.ones(T), cylinder=cyl))
    assert abs(m["closure_s"] - 1.0) < 1e-9 and abs(m["reopening_s"] - 2.0) < 1e-9 and m["closure_applicable"], m
    lying = np.tile([0, 0, 0, np.cos(np.pi / 4), np.sin(np.pi / 4), 0, 0], (T, 1))
    m = capture_metrics(_log(pos, np.ones(T), lying, cylinder=cyl))
    assert m["closure_s"] is None and not m["closure_applicable"]


def test_closed_mouth_and_capture():
    """A 3 x 3 net (8 perimeter knots) around the unit cube: enveloped and in contact throughout; its
    perimeter drawn in from 3 m to 0.5 m around the centroid at 2 s (closure: below the cube's bounding
    radius sqrt(3)), opened again at 4 s for good: closure at 2 s, enclosed 2 s, not captured; held
    closed to the end: captured."""
    T = 61
    t = np.arange(T) * DT
    ns = 3
    base = np.array([[x, y, 2.0] for y in (-1, 0, 1) for x in (-1, 0, 1)], float)  # knots, row by row
    corners = np.array([[-2, -2, -2], [2, -2, -2], [-2, 2, -2], [2, 2, -2]], float)

    def frames(close_until):
        pos = np.empty((T, 13, 3))
        for k, tk in enumerate(t):
            knots = base.copy()
            scale = 0.5 if 2.0 - 1e-9 <= tk < close_until else 3.0
            knots[:, :2] *= scale
            pos[k] = np.vstack([knots, corners])
        return pos

    for close_until, captured in ((4.0, False), (99.0, True)):
        log = _log(frames(close_until), np.full(T, 3))
        log.topology["nodes_per_side"] = ns
        log.topology["rest_length_m"] = [1.0]
        # the enclosure logic under the CoM criterion: this flat test net has no bag side (its central
        # knot lies in the perimeter's plane), so the quality index's mouth test is undefined here
        log.config_yaml = "capture: {envelopment: com_in_hull}\n"
        m = capture_metrics(log)
        assert abs(m["closure_time_s"] - 2.0) < 1e-9, m["closure_time_s"]
        assert m["captured"] is captured, m
        if not captured:
            assert abs(m["enclosed_duration_s"] - 2.0) < 1e-9 and abs(m["escape_s"] - 4.0) < 1e-9, m


def test_quality_index_is_held_between_its_period_and_restarts_with_contact():
    """capture.quality_period: the index is computed every period and held between, and afresh where
    a run of in-contact samples starts; at period 0 it is computed at every sample. A net around the
    unit cube (index 1) that jumps 10 m away mid-period reads 1 until the next computation."""
    from netsim.metrics.capture import TargetTrack, envelopment_series

    T = 12
    pos = np.array([_around(2.0)] * 6 + [_around(2.0) + [10.0, 0, 0]] * 6)
    log = _log(pos, np.ones(T, int))
    track = TargetTrack(log)
    at = np.ones(T, bool)
    every, _ = envelopment_series(log, track, pos, at, 0.0)
    held, _ = envelopment_series(log, track, pos, at, 0.4)  # every 4th sample at DT = 0.1 s
    assert np.allclose(every, [1.0] * 6 + [0.0] * 6), every
    # computed at 0, 0.4, 0.8 s (samples 0, 4, 8): sample 6 and 7 still hold sample 4's value
    assert np.allclose(held, [1.0] * 8 + [0.0] * 4), held
    at[7] = False  # a gap in contact: the index is computed again where contact resumes
    gap, _ = envelopment_series(log, track, pos, at, 0.4)
    assert np.allclose(gap, [1.0] * 7 + [0.0] * 5), gap


def test_a_closed_mouth_has_no_open_side():
    """Once the mouth is drawn in (RMS radius below closed_mouth_radius times the target's bounding
    radius) its rim is a bunch, not a plane: the index counts the hull alone. A vertical ring of 8
    perimeter knots (radius 0.3 m) above the unit cube, the central knot below it and four corner masses
    around: the cube is wholly inside the hull (index 1), while the ring's plane would cut it in half."""
    from netsim.metrics.capture import TargetTrack, envelopment_series, mouth_radius_ratio
    from netsim.net.topology import SquareNetTopology

    topo = SquareNetTopology(3)
    knots = np.zeros((9, 3))
    angles = np.linspace(0, 2 * np.pi, 8, endpoint=False)
    knots[topo.perimeter] = np.stack([0.3 * np.cos(angles), np.zeros(8), 3.0 + 0.3 * np.sin(angles)], axis=1)
    knots[topo.central_node] = [0.0, 0.0, -3.0]
    corners = np.array([[-3, -3, 0], [3, -3, 0], [-3, 3, 0], [3, 3, 0]], float)
    pos = np.array([np.vstack([knots, corners])] * 3)
    log = _log(pos, np.ones(3, int))
    log.topology["nodes_per_side"] = 3
    track = TargetTrack(log)
    ratio = mouth_radius_ratio(log, track, 3)
    assert np.all(ratio < 1.0), ratio  # the rim (0.3 m) is inside the cube's bounding radius (0.87 m)
    closed, _ = envelopment_series(log, track, pos, np.ones(3, bool), 0.0, mouth_closed=ratio < 1.0)
    planar, _ = envelopment_series(log, track, pos, np.ones(3, bool), 0.0, mouth_closed=None)
    assert np.allclose(closed, 1.0), closed
    assert np.allclose(planar, 0.5, atol=0.05), planar  # the side test, had the rim been an open mouth
