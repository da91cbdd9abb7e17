"""Hulls overlapped across their seams (netsim.targets.seams, target.seam_overlap)."""

from __future__ import annotations

import mujoco
import numpy as np
from scipy.spatial import ConvexHull

from netsim.targets.seams import SURFACE_TOLERANCE_M, overlap_seams

OVERLAP_M = 0.02


def _box(lo, hi):
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
    return corners, ConvexHull(corners).simplices


def _two_boxes():
    """A 2 x 1 x 1 m slab cut at x = 0 into two cubes, as a decomposition cuts a part."""
    return [_box([-1, -0.5, -1], [0, 0.5, 0]), _box([0, -0.5, -1], [1, 0.5, 0])]


def test_seam_overlap_extrudes_into_the_neighbour_and_keeps_the_surface():
    """Each cube grows across the cut by the overlap and no further; nothing grows across the outer faces."""
    new, report = overlap_seams(_two_boxes(), OVERLAP_M)
    assert report["seam_faces"] == 2, report
    (left, _), (right, _) = new
    assert abs(left[:, 0].max() - OVERLAP_M) < 1e-12 and abs(right[:, 0].min() + OVERLAP_M) < 1e-12
    for v in (left, right):  # the outer faces stay where they were
        assert v[:, 1].min() >= -0.5 - 1e-12 and v[:, 1].max() <= 0.5 + 1e-12
        assert v[:, 2].min() >= -1 - 1e-12 and v[:, 2].max() <= 1e-12
    assert report["outside_original_m"] <= SURFACE_TOLERANCE_M


def test_seam_overlap_stays_within_the_original_union():
    """A cube beside a smaller one (the cut face borders the neighbour over a quarter of it): the extrusion
    goes only where the neighbour is, so the union's surface does not move."""
    hulls = [_box([-1, -0.5, -1], [0, 0.5, 0]), _box([0, 0, -0.5], [0.5, 0.5, 0])]
    new, report = overlap_seams(hulls, OVERLAP_M)
    assert report["seam_faces"] == 2, report
    assert report["outside_original_m"] <= SURFACE_TOLERANCE_M, report


def _contact_normals(hulls, centre, radius):
    """The contact normals MuJoCo finds for a sphere at ``centre`` against fixed mesh hulls."""
    spec = mujoco.MjSpec()
    for k, (v, f) in enumerate(hulls):
        spec.add_mesh(name=f"h{k}", uservert=np.asarray(v).ravel().tolist(), userface=np.asarray(f).ravel().tolist())
        spec.worldbody.add_geom(type=mujoco.mjtGeom.mjGEOM_MESH, meshname=f"h{k}")
    ball = spec.worldbody.add_body(pos=list(centre))
    ball.add_freejoint()
    ball.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[radius, 0, 0], mass=0.01)
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    # contact frame's first row is the normal, pointing from the first geom to the second
    return [
        np.array(data.contact[k].frame[:3]) * (1 if data.contact[k].geom[1] == model.ngeom - 1 else -1)
        for k in range(data.ncon)
    ]


def test_a_knot_pressed_into_a_seam_is_pushed_out_not_sideways():
    """A 7 mm knot 2 mm off the seam, sunk 10 mm into the top face (a knot's contact law lets it sink ~13 mm
    at 2 m/s and 2 ms, netsim.contact.pairs): against the cut cubes each hull's shortest way out is sideways
    through the cut face (the right cube pushes it along -x, the left along +x, nothing pushes it up: the
    seam trap); against the overlapped ones every contact pushes it up (+z)."""
    r = 0.007
    centre = [0.002, 0.0, r - 0.010]
    plain = _contact_normals(_two_boxes(), centre, r)
    assert len(plain) == 2 and all(abs(n[0]) > 0.99 for n in plain) and plain[0][0] * plain[1][0] < 0, (
        f"the cut cubes' normals {plain}"
    )
    new, _ = overlap_seams(_two_boxes(), OVERLAP_M)
    overlapped = _contact_normals(new, centre, r)
    assert overlapped and all(n[2] > 0.99 for n in overlapped), f"the overlapped cubes' normals {overlapped}"
