"""Rigid targets from meshes (docs/models/targets.md#target-bodies): the shipped assets' mass properties and hulls, collision
from every side, the restitution of a node on a hull, the exact torque-free rotation of a tumbling
target, and the capture classification."""

from __future__ import annotations

import json
from pathlib import Path

import mujoco
import numpy as np
import pytest

from netsim.config import ConfigError
from netsim.config_io import load_config
from netsim.sim.engine import MujocoEngine
from netsim.sim.simulate import build
from netsim.targets.assets import SHIPPED, AssetError, load_asset, resolve_target
from netsim.targets.decompose import cache_key, coverage, decompose

ROOT = Path(__file__).resolve().parents[1]

#: docs/models/targets.md#target-bodies, copied here so the test does not trust the assets' own target.yaml
PUBLISHED = {
    "apollo_stage": (
        11900.0,
        (-0.604, -0.115, -0.339),
        [[63371.5, 108.328, 464.155], [108.328, 63384.9, -825.275], [464.155, -825.275, 16523.1]],
    ),
    "zenit2": (9000.0, (0.0, 0.0, -1.183), [[94880.0, 0, 0], [0, 94880.0, 0], [0, 0, 46295.5]]),
    "envisat": (
        8000.0,
        (-1.220, 3.509, -1.464),
        [[96977.9, 680.194, 205.104], [680.194, 14015.2, -7999.64], [205.104, -7999.64, 94688.4]],
    ),
    "asteroid_bennu_like": (5.45e7, (0.0, 0.0, 0.0), [[8.71e9, 0, 0], [0, 11.16e9, 0], [0, 0, 11.16e9]]),
}
MASS_PROPERTY_RTOL = 1e-6
#: the hulls' volume over the true mesh's: not below this (decimated hulls cut the chords of curved
#: surfaces: -1.5 % for the stage and the asteroid), and at most this much above (a hull bridges the
#: concavity behind a thin wall: Zenit's 3 cm walls and 2 cm nozzle, scenes/zenit2/README.md)
HULL_VOLUME_RATIO_MIN = 0.98
HULL_VOLUME_RATIO_MAX = {"apollo_stage": 1.1, "zenit2": 3.8, "envisat": 1.05, "asteroid_bennu_like": 1.05}
#: the fraction of the visual surface within the asset's stated coverage_tolerance_m of a hull
SURFACE_COVERED_MIN = 0.995
RESTITUTION_TOL = 0.01  # the 'resolved' contact law's restitution against the material's (pairs.py)
ANGULAR_MOMENTUM_RTOL = 1e-9


def _target_scene(overrides: list[str]):
    """A scene with the target and a small (2 x 2) net at rest: the net never reaches the target."""
    cfg = load_config(
        None,
        [
            "net.nodes_per_side=2",
            "ejection.corner_speed=0",
            "target.kind=rigid",
            "output.period=1e-3",
            "sim.timestep=1e-3",
            *overrides,
        ],
    )
    return build(cfg)


@pytest.mark.parametrize("name", SHIPPED)
def test_asset_mass_properties_are_the_published_ones(name):
    mass, com, inertia = PUBLISHED[name]
    net, scene = _target_scene([f"target.asset={name}", "target.position=[0,0,-100]"])
    m = scene.model
    b = m.body("target").id
    assert abs(m.body_mass[b] - mass) <= MASS_PROPERTY_RTOL * mass, f"{name}: mass {m.body_mass[b]} vs {mass}"
    # the body frame is the centre-of-mass frame: the mesh's CoM offset went into the geometry
    assert np.abs(m.body_ipos[b]).max() < 1e-12, f"{name}: body_ipos {m.body_ipos[b]}"
    asset = load_asset(name)
    assert np.allclose(asset.com, com, rtol=0, atol=1e-12), f"{name}: asset CoM {asset.com} vs published {com}"
    R = np.empty(9)
    mujoco.mju_quat2Mat(R, m.body_iquat[b])
    R = R.reshape(3, 3)
    I = R @ np.diag(m.body_inertia[b]) @ R.T
    err = np.abs(I - np.asarray(inertia)).max() / np.abs(np.asarray(inertia)).max()
    assert err <= MASS_PROPERTY_RTOL, f"{name}: compiled inertia off by {err:.2e} relative\n{I}"
    # the hulls and the visual mesh carry no mass
    assert np.all(m.geom_type[m.geom_bodyid == b] == mujoco.mjtGeom.mjGEOM_MESH)


@pytest.mark.parametrize("solid", ["reachable", pytest.param("mesh", marks=pytest.mark.slow)])
@pytest.mark.parametrize(
    "name", [n if n == "zenit2" else pytest.param(n, marks=pytest.mark.slow) for n in SHIPPED]
)  # the headline's target in the fast tier, every asset in the slow one
def test_shipped_hulls_are_current_and_cover_the_mesh(name, solid):
    """Both shipped decompositions are current; the reachable solid's hulls cover the surface a net can reach
    (the exterior: a filled cavity's walls are inside them), the mesh's hulls the whole surface."""
    import dataclasses

    from netsim.targets.decompose import exterior_probe, shipped_folder

    asset = load_asset(name)
    asset = dataclasses.replace(asset, decomposition={**asset.decomposition, "solid": solid})
    folder = shipped_folder(asset)
    manifest = json.loads((folder / "manifest.json").read_text())
    mesh = asset.load_mesh()
    source = asset.mesh_path.read_bytes()
    assert manifest["key"] == cache_key(source, dict(asset.decomposition)), (
        f"{name}: the shipped hulls are stale (run `netsim decompose {name} --solid {solid}`)"
    )
    hs = decompose(mesh, dict(asset.decomposition), shipped_folder=folder, source=source)
    assert hs.folder == folder, f"{name}: the shipped hulls were not used ({hs.folder})"
    # recomputed, not read from the manifest
    cov = coverage(mesh, hs.hulls, asset.coverage_tolerance, exterior_probe=exterior_probe(asset.decomposition))
    if solid == "mesh":  # the reachable solid's hulls fill cavities: their volume is not the mesh's
        assert HULL_VOLUME_RATIO_MIN <= cov["volume_ratio"] <= HULL_VOLUME_RATIO_MAX[name], (
            f"{name}: hull/mesh volume {cov['volume_ratio']:.3f} outside [{HULL_VOLUME_RATIO_MIN}, {HULL_VOLUME_RATIO_MAX[name]}]"
        )
    assert cov["surface_covered_fraction"] >= SURFACE_COVERED_MIN, (
        f"{name}: only {100 * cov['surface_covered_fraction']:.2f} % of the {cov['surface']} surface inside the hulls "
        f"(gap {cov['largest_gap_m']:.3f} m)"
    )
    if (
        solid == "mesh"
    ):  # CoACD's hulls are decimated; the reachable solid's are the mesh's own faces, as many as needed
        assert all(n <= asset.decomposition["max_ch_vertex"] for n in manifest["hull_vertices"]), manifest[
            "hull_vertices"
        ]


#: Zenit-2's reachable solid (issue #32): the closed body between the bulkheads is one hull, at most this many hulls
#: are longer than 3 m along the body (the mesh as drawn: 14), fewer hulls than the 43 of the mesh as drawn, and the
#: exterior surface within EXTERIOR_GAP_M of them on dense samples
ZENIT_LONG_HULLS_MAX = 1
ZENIT_MESH_HULLS = 43
EXTERIOR_GAP_M = 5e-3
#: the refit rounds the mesh's clipped points to 0.1 mm (netsim/targets/reachable.py, merging duplicates)
REFIT_ROUNDING_M = 1e-4


def test_zenit_reachable_hulls_are_one_body_with_short_rims():
    from netsim.targets.decompose import asset_hulls, exterior_probe

    asset = load_asset("zenit2")
    hulls = asset_hulls(asset).hulls
    along = [float(np.ptp(v[:, 2])) for v, _ in hulls]  # body z: the tube's axis
    long_ = [a for a in along if a > 3.0]
    assert len(long_) <= ZENIT_LONG_HULLS_MAX, f"{len(long_)} hulls longer than 3 m along the body: {long_}"
    assert len(hulls) < ZENIT_MESH_HULLS, f"{len(hulls)} hulls, not fewer than the mesh's {ZENIT_MESH_HULLS}"
    body = [v for v, _ in hulls if np.ptp(v[:, 2]) > 3.0][0]
    r = np.hypot(body[:, 0], body[:, 1])
    assert r.max() <= 1.95 + REFIT_ROUNDING_M and np.ptp(body[:, 2]) >= 8.0, (
        f"the body hull spans {np.ptp(body[:, 2]):.2f} m to radius {r.max():.3f} m (the tube: 8.1 m between bulkheads, 1.95 m)"
    )
    cov = coverage(asset.load_mesh(), hulls, EXTERIOR_GAP_M, exterior_probe=exterior_probe(asset.decomposition))
    assert cov["surface_covered_fraction"] >= SURFACE_COVERED_MIN, (
        f"{100 * cov['surface_covered_fraction']:.2f} % of the exterior within {EXTERIOR_GAP_M} m (gap {cov['largest_gap_m']:.4f} m)"
    )


def _ray_hits(vertices, faces, origins, direction):
    """(distance, face) of the first triangle each ray from ``origins`` along ``direction`` hits
    (inf, -1 for a miss), by Moller-Trumbore over all faces."""
    v0, v1, v2 = (vertices[faces[:, k]] for k in range(3))
    e1, e2 = v1 - v0, v2 - v0
    p = np.cross(direction, e2)
    det = np.einsum("fi,fi->f", e1, p)
    ok = np.abs(det) > 1e-12
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    dist, face = np.full(len(origins), np.inf), np.full(len(origins), -1)
    for k, o in enumerate(origins):
        s = o - v0
        u = np.einsum("fi,fi->f", s, p) * inv
        q = np.cross(s, e1)
        v = (q @ direction) * inv
        t = np.einsum("fi,fi->f", e2, q) * inv
        hit = ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 0)
        if hit.any():
            j = np.flatnonzero(hit)[np.argmin(t[hit])]
            dist[k], face[k] = t[j], j
    return dist, face


#: Zenit-2's reachable solid cuts its open rims (the forward cup, the aft skirt) into 45-degree arcs (CoACD at
#: slab_threshold 0.1, for fewer hulls than the 43 of the mesh as drawn): each arc's hull fills its chord, up to
#: 15 cm into the cup and the skirt, and 42 of the 142 drop points lie in those chords (issue #32, open)
RIM_CHORDS = pytest.mark.xfail(strict=True, reason="Zenit-2's rim arcs fill their chords (42 of 142 drops)")


_DROP_MARKS = {"zenit2": RIM_CHORDS}


@pytest.mark.parametrize("name", [pytest.param(n, marks=_DROP_MARKS[n]) if n in _DROP_MARKS else n for n in SHIPPED])
def test_sphere_dropped_on_every_face_collides(name):
    """From each of the six sides, rays on a 5 x 5 grid over the body's silhouette find the surface
    the net would meet first; a sphere of a knot's size (1 cm) is dropped head-on onto each of those
    faces at 2 m/s, along the face normal, from 5 cm off it. Every one touches a hull, turns back (it
    leaves the hull face it last touched: on Apollo's engine end 3 spheres meet a facet tilted 30 deg
    from the face they were dropped on, 15 mm in front of it, and glance off it), and never gets
    farther behind the face it was dropped on than the asset's stated coverage tolerance (how far
    inside the visual surface its hulls may lie) plus 1 cm of soft contact."""
    from netsim.scene import collision
    from netsim.targets.decompose import asset_hulls

    asset = load_asset(name)
    PASS_DEPTH = asset.coverage_tolerance + 0.01  # [m]
    mesh = asset.load_mesh()
    V, F = np.asarray(mesh.vertices), np.asarray(mesh.faces)
    normals = np.asarray(mesh.face_normals)
    lo, hi = V.min(axis=0), V.max(axis=0)
    radius, speed, gap = 0.01, 2.0, 0.05
    drops = []  # (start, direction)
    for axis in range(3):
        others = [a for a in range(3) if a != axis]
        for sign in (-1.0, 1.0):
            d = np.zeros(3)
            d[axis] = -sign
            for a in np.linspace(0.1, 0.9, 5):
                for b in np.linspace(0.1, 0.9, 5):
                    o = np.empty(3)
                    o[axis] = (hi if sign > 0 else lo)[axis] + sign * 0.5
                    o[others[0]] = lo[others[0]] + a * (hi - lo)[others[0]]
                    o[others[1]] = lo[others[1]] + b * (hi - lo)[others[1]]
                    t, f = _ray_hits(V, F, [o], d)
                    if f[0] >= 0:
                        n = normals[f[0]]
                        drops.append((o + t[0] * d + (gap + radius) * n, -n))
    assert len(drops) >= 30, f"{name}: only {len(drops)} rays hit the mesh"
    # a face inside a concavity the hulls fill (a nozzle's inside) is met at the hull, not at the face:
    # such drops start inside a hull and are left out (at most a few)
    from netsim.targets.decompose import hull_halfspaces

    hulls = asset_hulls(asset).hulls
    planes = [hull_halfspaces(v) for v, _ in hulls]
    filled = [any(np.all(eq[:, :3] @ o + eq[:, 3] < radius) for eq in planes) for o, _ in drops]
    assert sum(filled) <= 0.1 * len(drops), f"{name}: {sum(filled)} of {len(drops)} faces lie inside filled concavities"
    drops = [d for d, f in zip(drops, filled) if not f]
    spec = mujoco.MjSpec()
    spec.option.timestep = 1e-3
    spec.option.gravity = [0, 0, 0]
    for k, (v, f) in enumerate(hulls):
        spec.add_mesh(name=f"h{k}", uservert=v.ravel().tolist(), userface=f.ravel().tolist())
        spec.worldbody.add_geom(
            type=mujoco.mjtGeom.mjGEOM_MESH, meshname=f"h{k}", contype=collision.TARGET, conaffinity=collision.NET
        )
    for o, _d in drops:
        body = spec.worldbody.add_body(pos=o)
        body.add_freejoint()
        body.add_geom(
            type=mujoco.mjtGeom.mjGEOM_SPHERE,
            size=[radius, 0, 0],
            mass=0.01,
            contype=collision.NET,
            conaffinity=collision.TARGET,
            solref=[0.004, 1.0],
            friction=[0, 0, 0],
        )
    m = spec.compile()
    data = mujoco.MjData(m)
    start = np.array([o for o, _ in drops])
    direction = np.array([d for _, d in drops])
    data.qvel.reshape(-1, 6)[:, :3] = speed * direction
    travel = np.zeros(len(drops))
    touched = np.zeros(len(drops), bool)
    # the outward normal of the hull face each sphere last touched: a hull face need not be parallel to the
    # mesh face the sphere was dropped on (a facet across a curved end), and a sphere that glances off it keeps
    # its speed along that facet; it has turned back when it leaves the surface it touched
    hull_normal = -direction
    for _ in range(int(4 * gap / speed / m.opt.timestep)):
        mujoco.mj_step(m, data)
        for c in range(data.ncon):
            con = data.contact[c]
            k = m.geom_bodyid[con.geom].max() - 1
            touched[k] = True
            # frame[:3] points from geom[0] to geom[1]; the hulls are compiled before the spheres
            hull_normal[k] = con.frame[:3] if con.geom[0] < con.geom[1] else -con.frame[:3]
        pos = data.qpos.reshape(-1, 7)[:, :3]
        travel = np.maximum(travel, np.einsum("ki,ki->k", pos - start, direction))
    back = np.einsum("ki,ki->k", data.qvel.reshape(-1, 6)[:, :3], hull_normal) > 0
    depth = travel - gap  # how far the sphere's front got behind the face
    bad = np.flatnonzero(~touched | ~back | (depth > PASS_DEPTH))
    assert bad.size == 0, (
        f"{name}: {bad.size} of {len(drops)} spheres passed or missed, e.g. dropped from "
        f"{start[bad[0]].round(3)} along {direction[bad[0]].round(3)}: touched {touched[bad[0]]}, "
        f"turned back {back[bad[0]]}, {depth[bad[0]]:.3f} m behind the face"
    )


def _box_mesh(tmp_path, size=(3.0, 3.0, 1.0)) -> Path:
    import trimesh

    path = tmp_path / "box.stl"
    trimesh.creation.box(size).export(str(path))
    return path


@pytest.mark.parametrize("timestep", [1e-3, 2e-3])
def test_knot_rebounds_from_a_hull_face_with_the_material_restitution(tmp_path, timestep):
    """A knot dropped at v0 = v_ref on a box hull rebounds with e = 1 - alpha_c v0 (Al-net 0.05 s/m:
    0.9) to RESTITUTION_TOL under the 'resolved' law, and the normal force never pulls. Under the
    'implicit' law at these steps the impact ends within a step and its restitution is off by more
    than 0.3 (0.10 at 1 ms, 0.55 at 2 ms: netsim.contact.pairs.pair_solver_parameters)."""
    box = _box_mesh(tmp_path)
    v0 = 2.0
    results = {}
    for law in ("resolved", "implicit"):
        net, scene = _target_scene(
            [
                f"target.mesh={box}",
                "target.density=100",
                "target.fixed=true",
                "target.position=[0,0,-0.56]",
                f"sim.timestep={timestep}",
                f"output.period={timestep}",
                f"contact.mujoco_law={law}",
                f"contact.linear_reference_speed={v0}",
            ]
        )
        e = MujocoEngine(scene)
        m, d = e.model, e.data
        dof = m.body_dofadr[m.body("node_1").id]
        d.qvel[dof + 2] = -v0
        f6 = np.zeros(6)
        f_min = 0.0
        for _ in range(int(0.3 / timestep)):
            mujoco.mj_step(m, d)
            for c in range(d.ncon):
                mujoco.mj_contactForce(m, d, c, f6)
                f_min = min(f_min, f6[0])
        results[law] = d.qvel[dof + 2] / v0
        assert f_min >= 0.0, f"{law}: the normal force pulled ({f_min} N)"
    e_material = 1 - 0.05 * v0
    assert abs(results["resolved"] - e_material) <= RESTITUTION_TOL, (
        f"h = {timestep}: restitution {results['resolved']:.4f} vs the material's {e_material} (tol {RESTITUTION_TOL})"
    )
    assert abs(results["implicit"] - e_material) > 0.3, (
        f"implicit law at h = {timestep}: e = {results['implicit']:.3f}, documented as far from {e_material}"
    )


def test_tumbling_target_keeps_its_angular_momentum_and_energy():
    """A free Apollo-like stage tumbling about a general axis, no contact, 20 s at 1 ms: the world
    angular momentum and the rotational energy stay constant to ANGULAR_MOMENTUM_RTOL (MuJoCo's own
    Euler step drifts by ~1e-5 here: netsim.laws.rigid_body)."""
    net, scene = _target_scene(
        [
            "target.asset=apollo_stage",
            "target.position=[0,0,-1000]",
            "target.angular_velocity_deg_s=[3,-2,4]",
            "target.velocity=[0.1,0,0]",
        ]
    )
    e = MujocoEngine(scene)
    tgt = scene.parts.get("target")
    s0 = tgt.state()
    E0 = 0.5 * s0["angular_velocity_rad_s"] @ s0["angular_momentum_Nms"]
    e.advance(20000)
    s1 = tgt.state()
    E1 = 0.5 * s1["angular_velocity_rad_s"] @ s1["angular_momentum_Nms"]
    dL = np.linalg.norm(s1["angular_momentum_Nms"] - s0["angular_momentum_Nms"]) / np.linalg.norm(
        s0["angular_momentum_Nms"]
    )
    assert dL <= ANGULAR_MOMENTUM_RTOL, f"angular momentum drifted {dL:.2e} relative in 20 s"
    assert abs(E1 - E0) / E0 <= ANGULAR_MOMENTUM_RTOL, f"rotational energy drifted {(E1 - E0) / E0:.2e}"
    assert np.allclose(s1["position_m"], [2.0, 0.0, -1000.0], atol=1e-9), s1["position_m"]
    # and the body really turned: 20 s at |w| = 5.4 deg/s
    assert abs(s1["quat"] @ s0["quat"]) < 0.9


def test_user_mesh_with_a_density_gets_the_mesh_mass_properties(tmp_path):
    box = _box_mesh(tmp_path, (2.0, 1.0, 0.5))
    cfg = load_config(None, ["target.kind=rigid", f"target.mesh={box}", "target.density=2700"])
    a = resolve_target(cfg.target)
    m = 2700 * 2.0 * 1.0 * 0.5
    expect = m / 12 * np.diag([1.0**2 + 0.5**2, 2.0**2 + 0.5**2, 2.0**2 + 1.0**2])
    assert abs(a.mass - m) < 1e-9 * m and np.allclose(a.inertia, expect, rtol=1e-9, atol=1e-9), (a.mass, a.inertia)
    # explicit values win
    cfg = load_config(
        None,
        [
            "target.kind=rigid",
            f"target.mesh={box}",
            "target.mass=10",
            "target.inertia=[1,2,2.5,0,0,0]",
            "target.centre_of_mass=[0.1,0,0]",
        ],
    )
    a = resolve_target(cfg.target)
    assert a.mass == 10 and a.inertia[2, 2] == 2.5 and a.com[0] == 0.1


def test_target_input_errors_are_one_line(tmp_path):
    with pytest.raises(ConfigError, match="exactly one of target.asset or target.mesh"):
        load_config(None, ["target.kind=rigid"])
    with pytest.raises(ConfigError, match="target.mesh needs target.mass"):
        load_config(None, ["target.kind=rigid", "target.mesh=x.stl"])
    with pytest.raises(AssetError, match="target.asset: no asset 'nope'"):
        resolve_target(load_config(None, ["target.kind=rigid", "target.asset=nope"]).target)
    with pytest.raises(AssetError, match="target.mesh: no such file"):
        resolve_target(load_config(None, ["target.kind=rigid", "target.mesh=/no/such.stl", "target.density=1"]).target)
    with pytest.raises(AssetError, match="triangle inequality"):
        resolve_target(
            load_config(None, ["target.kind=rigid", "target.asset=zenit2", "target.inertia=[1,1,5,0,0,0]"]).target
        )
    import trimesh

    open_mesh = trimesh.creation.box((1, 1, 1))
    open_mesh.update_faces(np.arange(len(open_mesh.faces) - 2))
    open_mesh.export(str(tmp_path / "open.stl"))
    with pytest.raises(AssetError, match="not watertight"):
        resolve_target(
            load_config(None, ["target.kind=rigid", f"target.mesh={tmp_path / 'open.stl'}", "target.density=1"]).target
        )
    with pytest.raises(ConfigError, match="reference engine knows only the analytic cylinder"):
        from netsim.sim.simulate import make_engine

        make_engine(load_config(None, ["engine=reference", "target.kind=rigid", "target.asset=zenit2"]))


def test_decomposition_cache_hits_and_keys(tmp_path, monkeypatch):
    """A second decomposition of the same mesh and parameters is read from the cache: CoACD does not run, the
    stored hulls are not rewritten, and the hulls are the first run's; another seed is another key."""
    import netsim.targets.decompose as decompose_module

    monkeypatch.setenv("NETSIM_CACHE_DIR", str(tmp_path / "cache"))
    import trimesh

    mesh = trimesh.creation.box((1.0, 2.0, 3.0))
    params = {
        "threshold": 0.1,
        "max_convex_hull": -1,
        "preprocess_mode": "off",
        "resolution": 500,
        "decimate": True,
        "max_ch_vertex": 16,
        "seed": 0,
    }
    first = decompose(mesh, params)
    stored = {f.name: f.stat().st_mtime_ns for f in first.folder.iterdir()}

    def no_coacd(*args, **kwargs):
        raise AssertionError("a cache hit ran CoACD again")

    monkeypatch.setattr(decompose_module, "run_coacd", no_coacd)
    again = decompose(mesh, params)
    assert again.folder == first.folder and len(again.hulls) == len(first.hulls) > 0
    assert {f.name: f.stat().st_mtime_ns for f in again.folder.iterdir()} == stored, "a cache hit rewrote the cache"
    for (v1, f1), (v2, f2) in zip(first.hulls, again.hulls, strict=True):
        # the same triangles, corner by corner (STL stores float32: 1e-6 m on a 3 m box)
        assert np.allclose(np.asarray(v1)[f1], np.asarray(v2)[f2], rtol=0, atol=1e-6), (
            "the cached hulls are not the computed ones"
        )
    from netsim.targets.decompose import mesh_bytes

    assert cache_key(mesh_bytes(mesh), {**params, "seed": 1}) != first.manifest["key"]
    assert first.manifest["coverage"]["surface_covered_fraction"] >= SURFACE_COVERED_MIN


def test_shipped_capture_configs_and_every_variant_load():
    for path in ("configs/apollo_tumbling.yaml", "configs/zenit_tether_controls.yaml"):
        cfg = load_config(ROOT / path)
        assert cfg.target.kind == "rigid"
        for name in cfg.variants:
            v = load_config(
                ROOT / path,
                [],
                ["scenario2", name] if "scenario2" in cfg.variants and name.startswith("s2") else [name],
            )
            assert v.variant
    for control in ("C1", "C2", "C3", "C4", "C5", "C6"):
        phases = load_config(ROOT / "configs/zenit_tether_controls.yaml", [f"winch.control={control}"]).winch.phases()
        assert phases[0].mode == "free" and phases[-1].mode == "free", (control, phases)
    with pytest.raises(ConfigError, match="--variant nope: no such variant"):
        load_config(ROOT / "configs/apollo_tumbling.yaml", [], ["nope"])


MOMENTUM_RTOL = 1e-12
ENERGY_BALANCE_RTOL = 1e-5


def test_net_on_a_free_tumbling_box_closed_system_books_and_replay(tmp_path):
    """The S1 net thrown at a free 3 x 3 x 1 m box (user mesh, density 100) spinning at 5 deg/s: nodes
    plus target keep their momentum to MOMENTUM_RTOL and the work-energy balance (the target's
    kinetic energy included) closes to ENERGY_BALANCE_RTOL of the net's E0; the capture metrics and
    the replay (target mesh, hulls, contacts) come out of the log."""
    from netsim import simulate
    from netsim.log.reader import read_log
    from netsim.replay.rerun_replay import build_recording

    box = _box_mesh(tmp_path)
    cfg = load_config(
        None,
        [
            "target.kind=rigid",
            f"target.mesh={box}",
            "target.density=100",
            "target.position=[0,0,-2.5]",
            "target.angular_velocity_deg_s=[0,0,5]",
            "sim.duration=3",
            "sim.timestep=1e-3",
            "output.period=0.01",
            "output.progress=false",
        ],
    )
    out = simulate(cfg, tmp_path / "run", progress=False)
    m = out.metrics
    assert m["status"] == "completed", m["message"]
    assert m["momentum_drift_rel"] <= MOMENTUM_RTOL, f"momentum drift {m['momentum_drift_rel']:.2e}"
    assert m["energy_balance_rel_error"] <= ENERGY_BALANCE_RTOL, f"energy balance {m['energy_balance_rel_error']:.2e}"
    assert m["first_contact_s"] is not None and m["max_target_contacts"] > 0, m
    assert m["capture_outcome"] in ("enveloped", "enveloped_sufficient", "contact"), m["capture_outcome"]
    log = read_log(tmp_path / "run" / "run.mcap")
    pose = log.channel("target")["pose"]
    assert pose.shape == (len(log.t), 7)
    # the box turned about z at 5 deg/s until the net touched it
    k = int(np.searchsorted(log.t, 1.0))
    angle = 2 * np.degrees(np.arccos(np.clip(abs(pose[k, 3]), -1, 1)))
    assert abs(angle - 5.0 * log.t[k]) < 1e-6, angle
    rep = build_recording(tmp_path / "run" / "run.mcap", save=tmp_path / "run.rrd", spawn=False)
    assert any(layer.name == "target" for layer in rep.layers)
    assert (tmp_path / "run.rrd").stat().st_size > 0


#: the balance with a target tumbling about a non-principal axis (measured ~2e-10 of the net's E0):
#: before the rotation's books were made exact, it was 1.2e-3 here
TUMBLE_ENERGY_RTOL = 1e-8


def test_work_energy_books_of_a_target_tumbling_about_a_general_axis(tmp_path):
    """The box of the closed-system test tumbling fast about a general axis ((20, -10, 15) deg/s, so
    w x I w is large), hit by the S1 net: the work-energy balance closes to TUMBLE_ENERGY_RTOL. The
    exact torque-free rotation replaces MuJoCo's Euler update, so the engine's books must count the
    work of the constraint torques on the rotation that happened and no work of the gyroscopic bias
    (netsim.components.rigid_target._correct_books)."""
    from netsim import simulate

    box = _box_mesh(tmp_path)
    cfg = load_config(
        None,
        [
            "target.kind=rigid",
            f"target.mesh={box}",
            "target.density=100",
            "target.position=[0,0,-2.5]",
            "target.angular_velocity_deg_s=[20,-10,15]",
            "sim.duration=3",
            "sim.timestep=1e-3",
            "output.period=0.01",
            "output.progress=false",
        ],
    )
    m = simulate(cfg, tmp_path / "run", progress=False).metrics
    assert m["status"] == "completed" and m["max_target_contacts"] > 0, m
    assert m["energy_balance_rel_error"] <= TUMBLE_ENERGY_RTOL, (
        f"energy balance {m['energy_balance_rel_error']:.2e} of E0 (tol {TUMBLE_ENERGY_RTOL:.0e})"
    )
    assert m["momentum_drift_rel"] <= MOMENTUM_RTOL, f"momentum drift {m['momentum_drift_rel']:.2e}"


#: the bound of an explicit spring's energy through an impact, as a share of the impact energy, at the
#: 'resolved' law's omega h = 0.3 (netsim.contact.pairs): symplectic Euler's shadow term h omega^2 x v / 2
#: (at most omega h / 2), plus the contact found a step late, compressed by up to v0 h before its spring
#: acts ((omega h)^2)
CONTACT_OMEGA_H = 0.3
CONTACT_ENERGY_TOL = 0.5 * CONTACT_OMEGA_H + CONTACT_OMEGA_H**2


def test_contact_elastic_energy_closes_the_books_of_an_elastic_impact(tmp_path):
    """A knot thrown at a fixed box hull, restitution 1 (alpha_c = 0, so the contact row is a pure
    spring): kinetic energy plus every declared potential (the contact springs' k delta^2 / 2 among
    them) stays at its initial value to CONTACT_ENERGY_TOL through the impact, and the knot leaves
    with its speed. Without the contact's elastic energy the books lose the whole impact energy at the
    deepest compression."""
    from netsim.observe import Role

    box = _box_mesh(tmp_path)
    h, v0 = 1e-3, 2.0
    net, scene = _target_scene(
        [
            f"target.mesh={box}",
            "target.density=100",
            "target.fixed=true",
            "target.position=[0,0,-0.56]",
            f"sim.timestep={h}",
            "contact.mujoco_law=resolved",
            "contact.restitution_slope_al_net=0",
            f"contact.linear_reference_speed={v0}",
        ]
    )
    e = MujocoEngine(scene)
    m, d = e.model, e.data
    dof = m.body_dofadr[m.body("node_1").id]
    d.qvel[dof + 2] = -v0
    potentials = [o for p in e.publishers() for o in p.observables() if o.role == Role.POTENTIAL_ENERGY]
    contact = [o for o in potentials if o.name == "contact_elastic_energy_J"]
    assert len(contact) == 1, [o.name for o in potentials]

    def books():
        return e.system_kinetic_energy(), sum(float(o.read(e)) for o in potentials), float(contact[0].read(e))

    ke0, u0, _ = books()
    worst, deepest = 0.0, (0.0, 0.0)
    for _ in range(int(0.1 / h)):
        e.advance(1)
        ke, u, uc = books()
        worst = max(worst, abs(ke + u - ke0 - u0) / ke0)
        deepest = max(deepest, (uc, ke))
    assert deepest[0] > 0.5 * ke0, f"the contact spring stored only {deepest[0]:.3g} J of the {ke0:.3g} J impact"
    assert worst <= CONTACT_ENERGY_TOL, (
        f"KE + potentials moved by {worst:.3f} of the impact energy (tol {CONTACT_ENERGY_TOL})"
    )
    assert abs(d.qvel[dof + 2] - v0) <= RESTITUTION_TOL * v0, f"rebound speed {d.qvel[dof + 2]:.4f} m/s against {v0}"


def _box_walls(lid: bool):
    """A 1 m cube's five 3 cm walls as disjoint boxes (as Zenit-2's parts are), with a lid 2 cm below the
    top inside the walls leaving a 1 cm slot all round (``lid``), or open at the top."""
    import trimesh

    t, s = 0.03, 1.0
    parts = [trimesh.creation.box((s, s, t), trimesh.transformations.translation_matrix((0, 0, -s / 2 + t / 2)))]
    for axis, sign in ((0, 1), (0, -1), (1, 1), (1, -1)):
        ext = [s, s, s - t]
        ext[axis] = t
        c = [0.0, 0.0, t / 2]
        c[axis] = sign * (s / 2 - t / 2)
        parts.append(trimesh.creation.box(ext, trimesh.transformations.translation_matrix(c)))
    if lid:
        inner = s - 2 * t - 0.02
        parts.append(
            trimesh.creation.box(
                (inner, inner, t), trimesh.transformations.translation_matrix((0, 0, s / 2 - 0.02 - t / 2))
            )
        )
    return trimesh.util.concatenate(parts)


REACHABLE_PARAMS = {"probe_radius": 0.05, "voxel_size": 0.02, "refit_band": None, "convex_tolerance": None}


def test_reachable_solid_fills_a_sealed_cavity():
    """The solid a net can reach (netsim/targets/reachable.py): a box of five thin walls closed by a lid with a
    1 cm slot round it (narrower than the 5 cm probe) is one solid block, one hull whose faces are the walls'
    outer faces to the refit's rounding."""
    from netsim.targets.assets import COACD_DEFAULTS
    from netsim.targets.decompose import split_params
    from netsim.targets.reachable import reachable_hulls

    REFIT_TOL_M = REFIT_ROUNDING_M
    coacd, _ = split_params(dict(COACD_DEFAULTS))
    sealed, _ = reachable_hulls(_box_walls(lid=True), REACHABLE_PARAMS, coacd)
    assert len(sealed) == 1, f"the sealed box gave {len(sealed)} hulls, not one"
    v = sealed[0][0]
    assert np.allclose(v.min(axis=0), [-0.5, -0.5, -0.5], atol=REFIT_TOL_M) and np.allclose(
        v.max(axis=0), [0.5, 0.5, 0.5], atol=REFIT_TOL_M
    ), (v.min(axis=0), v.max(axis=0))


@pytest.mark.slow  # CoACD decomposes the open box's thin walls into ~34 hulls: about 2 minutes
def test_reachable_solid_keeps_an_open_cavity_reachable():
    """The same box open at the top keeps its inside reachable: no hull holds the point 20 cm inside it."""
    from netsim.targets.assets import COACD_DEFAULTS
    from netsim.targets.decompose import hull_halfspaces, split_params
    from netsim.targets.reachable import reachable_hulls

    coacd, _ = split_params(dict(COACD_DEFAULTS))
    opened, _ = reachable_hulls(_box_walls(lid=False), REACHABLE_PARAMS, coacd)
    inside = np.array([0.0, 0.0, 0.2])
    holding = [
        k
        for k, (v, _) in enumerate(opened)
        if np.all(hull_halfspaces(v)[:, :3] @ inside + hull_halfspaces(v)[:, 3] <= 0)
    ]
    assert not holding, f"hulls {holding} of {len(opened)} fill the open box's inside at {inside}"
