"""The solid a net can reach: a target mesh with its enclosed cavities filled, its openings kept.

A convex decomposition of the mesh as drawn decomposes its *material*: a stage's 3 cm tube wall
comes out as long slabs cut along the body, with a seam between every two, and a sealed tank's
inside is left hollow behind a 2 cm slot. A net meets none of that: it meets the surface that the
outside can reach. This module builds that solid and decomposes it instead (``solid: reachable``,
the default; ``solid: mesh`` decomposes the mesh as drawn).

The reachable space, on a voxel grid of spacing h (``voxel_size``):

1. the *shell*: every voxel that a dense sampling of the mesh's surface touches;
2. the probe's free space F: the voxels farther than the probe radius r (``probe_radius``) from the
   shell, connected to the grid's border (a morphological erosion of the empty space, then a flood
   fill from outside);
3. the reachable space R: the voxels within r of F (the erosion undone: an opening);
4. the solid S = not R. A cavity with no opening wider than about 2 r (or h) is inside S; an opening
   the probe passes through (a rocket's open rim, a nozzle, the space between a skirt and its engine)
   is kept, and concave corners are rounded to the probe's radius.

The solid is cut across its long axis into slabs: consecutive sections whose joint hull reaches no
deeper than ``convex_tolerance`` into R are one part (a stage's closed body), and each connected piece
of the other slabs goes to CoACD, as the marching-cubes surface of its voxels. That surface lies up to
about a voxel off the true one (the shell thickens thin walls to a voxel), so each part is *refitted*
to the mesh: its hull is rebuilt from the mesh's faces clipped to the part grown by ``refit_band``
(default 2 h), plus the part's vertices that lie far from every mesh face (where the part fills a
cavity's mouth). The hulls' outer faces are then the mesh's faces (to the refit's 0.1 mm rounding);
where two parts meet they overlap by up to twice the band, so no seam is a slot.

A surface point is *exterior* if the probe can touch it from its outward side: the point one probe
radius plus two voxels out along the face's normal lies in F (both sides for a mesh without a
consistent outward winding). The coverage check (netsim.targets.decompose.coverage) runs on those
points: the exterior surface, not the volume.
"""

from __future__ import annotations

import numpy as np

#: the grid's voxel count when ``voxel_size`` is not given: its memory and the CoACD input's size grow with it
#: (Zenit-2's 3.9 x 3.9 x 11 m box: 2.9 cm voxels)
DEFAULT_VOXELS = 6.0e6
#: a watertight mesh whose volume is this close to its convex hull's is convex: its reachable solid is itself
CONVEX_VOLUME_RATIO = 0.999
#: surface samples per voxel face's area when the shell is rasterised (a hole in the shell smaller
#: than the probe's diameter lets no probe through, so a sparse sampling suffices)
SHELL_SAMPLES_PER_VOXEL_AREA = 4.0
#: a part's vertex farther than this many voxels plus the probe radius from every mesh face fills a
#: cavity's mouth, and is kept when the part is refitted
FILL_VERTEX_VOXELS = 2.0


def voxel_size_for(mesh, params: dict) -> float:
    """h [m]: ``params['voxel_size']``, or the spacing that fills the mesh's bounding box with DEFAULT_VOXELS."""
    h = params.get("voxel_size")
    if h:
        return float(h)
    return float(np.prod(mesh.extents) / DEFAULT_VOXELS) ** (1.0 / 3.0)


class ReachableGrid:
    """The voxel grid of the reachable space of ``mesh`` (module docstring, steps 1-4).

    origin [3] [m] the centre of voxel (0, 0, 0); h [m] the spacing; free: the probe's free space F;
    reachable: R; solid: S = not R; dist_to_free [voxels] the distance of every voxel centre to F."""

    def __init__(self, mesh, probe_radius: float, voxel_size: float):
        import trimesh
        from scipy import ndimage

        h = float(voxel_size)
        r = float(probe_radius)
        pad = r + 4.0 * h
        lo = mesh.bounds[0] - pad
        shape = np.ceil((mesh.bounds[1] + pad - lo) / h).astype(int) + 1
        self.origin, self.h, self.probe_radius, self.shape = lo, h, r, tuple(int(s) for s in shape)
        count = int(SHELL_SAMPLES_PER_VOXEL_AREA * mesh.area / h**2) + len(mesh.vertices)
        pts, _ = trimesh.sample.sample_surface(mesh, count, seed=11)
        pts = np.vstack([pts, mesh.vertices])
        shell = np.zeros(self.shape, bool)
        idx = self.index(pts)
        shell[idx[:, 0], idx[:, 1], idx[:, 2]] = True
        # distance of every empty voxel's centre to the nearest shell voxel's (voxels); the probe's centre
        # fits where that is beyond r
        to_shell = ndimage.distance_transform_edt(~shell)
        self.dist_to_shell = to_shell
        fits = to_shell * h > r + 0.5 * h
        labels, _ = ndimage.label(fits)
        border = np.unique(
            np.concatenate(
                [
                    labels[0].ravel(),
                    labels[-1].ravel(),
                    labels[:, 0].ravel(),
                    labels[:, -1].ravel(),
                    labels[:, :, 0].ravel(),
                    labels[:, :, -1].ravel(),
                ]
            )
        )
        border = border[border > 0]
        self.free = np.isin(labels, border)
        self.dist_to_free = ndimage.distance_transform_edt(~self.free)
        self.reachable = self.dist_to_free * h <= r + 0.5 * h
        self.solid = ~self.reachable

    def index(self, points: np.ndarray) -> np.ndarray:
        """[P, 3] the voxel holding each point (clipped to the grid)."""
        i = np.rint((np.asarray(points, float) - self.origin) / self.h).astype(int)
        return np.clip(i, 0, np.array(self.shape) - 1)

    def in_free(self, points: np.ndarray, within_voxels: float = 1.0) -> np.ndarray:
        """[P] whether each point lies within ``within_voxels`` of the probe's free space."""
        i = self.index(points)
        return self.dist_to_free[i[:, 0], i[:, 1], i[:, 2]] <= within_voxels

    def shell_distance(self, points: np.ndarray) -> np.ndarray:
        """[P] the distance of each point's voxel to the nearest shell voxel [m] (0 on the surface)."""
        i = self.index(points)
        return self.dist_to_shell[i[:, 0], i[:, 1], i[:, 2]] * self.h


def exterior_mask(mesh, points: np.ndarray, face_index: np.ndarray, grid: ReachableGrid) -> np.ndarray:
    """[P] whether each surface point (on face ``face_index``) can be touched by the probe from outside
    (module docstring)."""
    n = np.asarray(mesh.face_normals, float)[face_index]
    out = grid.probe_radius + 2.0 * grid.h
    oriented = bool(mesh.is_watertight and mesh.is_winding_consistent and mesh.volume > 0)
    ext = grid.in_free(points + out * n)
    if not oriented:
        ext |= grid.in_free(points - out * n)
    return ext


def _hull(points: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
    """netsim.targets.convex.outward_hull of ``points``, or None if they are flat."""
    from scipy.spatial import QhullError

    from netsim.targets.convex import outward_hull

    try:
        return outward_hull(points)
    except (QhullError, ValueError):
        return None


def clipped_mesh_points(mesh, planes: np.ndarray, band: float) -> np.ndarray:
    """[P, 3] the vertices of the mesh clipped to the convex region n.x + d <= band of ``planes`` [F, 4]
    (unit n): the mesh's own corners inside it and the exact points where its faces cross the region's
    boundary."""
    tri = np.asarray(mesh.triangles)
    inside = np.all((tri @ planes[:, :3].T + planes[:, 3]).min(axis=1) <= band, axis=1)  # not wholly outside a plane
    faces = np.flatnonzero(inside)
    if faces.size == 0:
        return np.zeros((0, 3))
    from trimesh.intersections import slice_faces_plane

    verts, tris = np.asarray(mesh.vertices, float), np.asarray(mesh.faces)[faces]
    for n, d in zip(planes[:, :3], planes[:, 3]):
        if (verts[np.unique(tris)] @ n + d).max() <= band:
            continue
        # slice_faces_plane keeps the side its normal points to
        verts, tris = slice_faces_plane(verts, tris, plane_normal=-n, plane_origin=n * (band - d))[:2]
        if len(tris) == 0:
            return np.zeros((0, 3))
    return verts[np.unique(tris)]


def refit_parts(mesh, parts: list, grid: ReachableGrid, band: float) -> list:
    """Each part of the solid rebuilt on the mesh (module docstring): the hull of the mesh clipped to the
    part grown by ``band`` [m], and the part's own vertices that lie far from every mesh face. A hull keeps
    every vertex that needs (its faces are the mesh's), however many."""
    from netsim.targets.convex import hull_halfspaces

    far = grid.probe_radius + FILL_VERTEX_VOXELS * grid.h
    out = []
    for v, _ in parts:
        v = np.asarray(v, float)
        part = _hull(v)
        if part is None:
            continue
        near = clipped_mesh_points(mesh, hull_halfspaces(part[0]), band)
        fill = v[grid.shell_distance(v) > far]
        pts = np.vstack([near, fill])
        # rounded to 0.1 mm: the points where neighbouring faces cross a plane coincide, and merge
        hull = _hull(np.unique(np.round(pts, 4), axis=0)) if len(pts) >= 4 else None
        # nothing of the mesh's with a volume near this part: keep the part as CoACD made it
        out.append(hull if hull is not None else part)
    return out


def _with_voxel_faces(centres: np.ndarray, h: float, axis: np.ndarray) -> np.ndarray:
    """Voxel centres [N, 3] and their faces across ``axis`` [2N, 3] [m]: a single layer of voxels then has a
    volume (its hull is not flat)."""
    return np.vstack([centres - 0.5 * h * axis, centres + 0.5 * h * axis])


def principal_axis(points: np.ndarray) -> np.ndarray:
    """The unit axis of least inertia of a cloud of points (the long axis of an elongated body)."""
    c = points - points.mean(axis=0)
    w, vec = np.linalg.eigh(c.T @ c)
    return vec[:, int(np.argmax(w))]


class _Intrusion:
    """How deep a convex hull reaches into the reachable space: the largest distance to S [m] of the
    reachable voxel centres inside it (its 'concavity' in the sense that matters to a net)."""

    def __init__(self, grid: ReachableGrid, tolerance: float):
        from scipy import ndimage

        depth = ndimage.distance_transform_edt(grid.reachable) * grid.h
        deep = np.argwhere(depth > tolerance)
        self.points = grid.origin + deep * grid.h

    def too_deep(self, hull_points: np.ndarray) -> bool:
        """Whether a reachable voxel deeper than the tolerance lies inside the hull of ``hull_points``."""
        from scipy.spatial import ConvexHull, QhullError

        try:
            eq = ConvexHull(hull_points).equations
        except (QhullError, ValueError):
            return False
        lo, hi = hull_points.min(axis=0), hull_points.max(axis=0)
        box = np.all((self.points >= lo) & (self.points <= hi), axis=1)
        cand = self.points[box]
        for k in range(0, len(cand), 200_000):
            if np.any((cand[k : k + 200_000] @ eq[:, :3].T + eq[:, 3]).max(axis=1) <= 0.0):
                return True
        return False


def slabs(
    grid: ReachableGrid, tolerance: float
) -> tuple[np.ndarray, list[tuple[int, int, bool]], np.ndarray, np.ndarray]:
    """The solid cut across its long axis into slabs: (the solid voxels' layer index [N], the slabs as
    (first layer, end layer, convex), the solid voxels' indices [N, 3], the axis [3]).

    A layer is convex when the hull of its section reaches into the reachable space by no more than
    ``tolerance``; consecutive convex layers are joined while the hull of the run still does (the closed
    body of a stage becomes one slab), and consecutive other layers make one slab for CoACD."""
    idx = np.argwhere(grid.solid)
    centres = grid.origin + idx * grid.h
    axis = principal_axis(centres)
    s = centres @ axis
    layer = np.floor((s - s.min()) / grid.h).astype(int)
    n = int(layer.max()) + 1
    order = np.argsort(layer, kind="stable")
    bounds = np.searchsorted(layer[order], np.arange(n + 1))
    intrusion = _Intrusion(grid, tolerance)

    def pts(a: int, b: int) -> np.ndarray:
        return _with_voxel_faces(centres[order[bounds[a] : bounds[b]]], grid.h, axis)

    def convex_run(a: int, b: int) -> bool:
        p = pts(a, b)
        return len(p) >= 4 and not intrusion.too_deep(_thin(p))

    single = [convex_run(i, i + 1) for i in range(n)]
    out: list[tuple[int, int, bool]] = []
    i = 0
    while i < n:
        if not single[i]:
            j = i + 1
            while j < n and not single[j]:
                j += 1
            out.append((i, j, False))
            i = j
            continue
        # the longest convex run from i: doubling, then bisection (the hull only grows with the run)
        j_ok, step = i + 1, 1
        while j_ok + step <= n and all(single[j_ok : j_ok + step]) and convex_run(i, j_ok + step):
            j_ok += step
            step *= 2
        lo, hi = j_ok, min(j_ok + step, n)
        while hi - lo > 1:
            mid = (lo + hi) // 2
            if all(single[lo:mid]) and convex_run(i, mid):
                lo = mid
            else:
                hi = mid
        out.append((i, lo, True))
        i = lo
    return layer, out, idx, axis


def _thin(points: np.ndarray) -> np.ndarray:
    """The vertices of the convex hull of ``points`` (the same hull from far fewer points)."""
    from scipy.spatial import ConvexHull, QhullError

    try:
        return points[ConvexHull(points).vertices]
    except (QhullError, ValueError):
        return points


def _slab_surface(grid: ReachableGrid, mask: np.ndarray):
    """The marching-cubes surface of the solid voxels in ``mask`` (a slab), closed at its cut faces."""
    import mcubes
    import trimesh
    from scipy import ndimage

    # one voxel thicker: a wall one voxel thick (a tube's wall where it runs along the grid) would vanish
    # under the smoothing, and the refit brings every hull back to the mesh anyway
    field = np.pad(ndimage.binary_dilation(mask).astype(float), 2)
    v, f = mcubes.marching_cubes(mcubes.smooth(field), 0.0)
    mesh = trimesh.Trimesh((v - 2.0) * grid.h + grid.origin, f[:, ::-1], process=True)
    if mesh.volume < 0:
        mesh.invert()
    return mesh


def reachable_hulls(mesh, params: dict, coacd_params: dict) -> tuple[list, dict]:
    """(hulls [(vertices [V, 3] m, faces [F, 3])], a report) of the solid of ``mesh`` that a net can reach
    (module docstring). ``params`` (netsim.targets.decompose.split_params): probe_radius [m], voxel_size [m]
    (None: derived), refit_band [m] (None: two voxels), convex_tolerance [m] (None: two voxels),
    slab_threshold (None: CoACD's threshold); ``coacd_params``: CoACD's, for the slabs that are not convex."""
    from scipy import ndimage

    from netsim.targets.convex import run_coacd

    if mesh.is_watertight and mesh.volume > 0 and mesh.volume >= CONVEX_VOLUME_RATIO * mesh.convex_hull.volume:
        # the mesh's own hull, every vertex kept (its faces are the mesh's, as a refitted part's are)
        hull = _hull(np.asarray(mesh.convex_hull.vertices, float))
        return [hull], {"convex": True, "probe_radius_m": float(params["probe_radius"])}
    h = voxel_size_for(mesh, params)
    grid = ReachableGrid(mesh, float(params["probe_radius"]), h)
    tol = float(params.get("convex_tolerance") or 2.0 * h)
    band = float(params.get("refit_band") or 2.0 * h)
    if params.get("slab_threshold"):
        coacd_params = {**coacd_params, "threshold": float(params["slab_threshold"])}
    layer, runs, solid_idx, axis = slabs(grid, tol)
    centres = grid.origin + solid_idx * h
    parts, slab_report = [], []
    for a, b, convex in runs:
        sel = (layer >= a) & (layer < b)
        if convex:
            parts.append((_thin(_with_voxel_faces(centres[sel], h, axis)), None))
            slab_report.append({"layers": [a, b], "convex": True, "parts": 1})
            continue
        mask = np.zeros(grid.shape, bool)
        ii = solid_idx[sel]
        mask[ii[:, 0], ii[:, 1], ii[:, 2]] = True
        # each connected piece of the slab on its own (a skirt and the engine inside it): CoACD's cuts
        # then follow each piece, not planes through both
        pieces, n_pieces = ndimage.label(mask)
        got = []
        for k in range(1, n_pieces + 1):
            piece = pieces == k
            if piece.sum() < 8:
                continue
            got.extend(run_coacd(_slab_surface(grid, piece), coacd_params))
        parts.extend(got)
        slab_report.append({"layers": [a, b], "convex": False, "pieces": int(n_pieces), "parts": len(got)})
    hulls = refit_parts(mesh, parts, grid, band)
    report = {
        "voxel_size_m": h,
        "probe_radius_m": float(params["probe_radius"]),
        "refit_band_m": band,
        "convex_tolerance_m": tol,
        "grid": list(grid.shape),
        "slabs": slab_report,
        "solid_volume_m3": float(grid.solid.sum() * h**3),
    }
    return hulls, report
