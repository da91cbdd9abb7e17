"""Usage:

    python tools/make_targets.py                  # writes scenes/{zenit2,apollo_stage,envisat,asteroid_bennu_like}/
    python tools/make_targets.py --only envisat   # one target
    python tools/make_targets.py --check          # also run CoACD once per target and print hull stats

Generates the four debris targets under scenes/: a watertight mesh, target.yaml and README.md each (and,
without --only, scenes/README.md); prints one line per target (faces, volume, watertightness, the visual
mesh's sha256) and with --check one line of CoACD hull statistics per target. The decomposition itself
(hulls/) is `netsim decompose`'s.

Deterministic: the only random numbers are the asteroid's surface noise, from
``numpy.random.default_rng(20261215)``; running it twice gives byte-identical files. Every mesh is
built from disjoint watertight parts (solids of revolution, boxes, an icosphere) that leave gaps of
1-2 cm where they meet, because boolean union needs manifold3d, which netsim does not depend on.
The script asserts watertightness, consistent winding, positive volume of every part and of the
whole, that no part's sample points lie inside or touch another part, and that the STL reloads the
same. Sources of the numbers: docs/models/targets.md and the sources each scene README lists
and docs/models/scenarios.md; every choice of netsim's own is said so in the target's README.
"""

from __future__ import annotations

import argparse
import hashlib
import io
import json
import math
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import trimesh
import yaml

ROOT = Path(__file__).resolve().parents[1]
SCENES = ROOT / "scenes"
SECTIONS = 48  # segments around every solid of revolution (chord sag 4 mm at r = 1.95 m)
ASTEROID_SEED = 20261215
MAX_FACES = 5200  # "below about 5000" (the asteroid's subdivision-4 icosphere has 5120)

DECOMP_DEFAULTS = dict(
    threshold=0.05,
    max_convex_hull=-1,
    preprocess_mode="auto",
    preprocess_resolution=50,
    resolution=2000,
    mcts_nodes=20,
    mcts_iterations=150,
    mcts_max_depth=3,
    max_ch_vertex=48,
    seed=0,
)


# ----------------------------------------------------------------------------------------------
# geometry helpers
# ----------------------------------------------------------------------------------------------


def revolve(profile, sections: int = SECTIONS) -> trimesh.Trimesh:
    """A solid of revolution about z from an (r, z) profile.

    ``profile`` is either open from the axis back to the axis (first and last r = 0), or a closed
    loop (first point repeated last, all r > 0, e.g. a tube wall). Counter-clockwise in the (r, z)
    plane gives outward normals; this is asserted.
    """
    p = np.asarray(profile, dtype=np.float64)
    m = trimesh.creation.revolve(p, sections=sections)
    assert m.is_watertight and m.is_winding_consistent and m.volume > 0, "bad solid of revolution"
    return m


def box(lo, hi) -> trimesh.Trimesh:
    m = trimesh.creation.box(bounds=np.array([lo, hi], dtype=np.float64))
    assert m.is_watertight and m.is_winding_consistent and m.volume > 0
    return m


def cylinder(r: float, z0: float, z1: float) -> trimesh.Trimesh:
    return revolve([(0.0, z0), (r, z0), (r, z1), (0.0, z1)])


def tube(r_in: float, r_out: float, z0: float, z1: float) -> trimesh.Trimesh:
    """An open thick-walled tube (annulus cross-section), as a closed (r, z) loop."""
    return revolve([(r_in, z0), (r_out, z0), (r_out, z1), (r_in, z1), (r_in, z0)])


@dataclass
class Nozzle:
    """A thin-walled bell nozzle shell, throat near the top, exit at the bottom (-z).

    Gas-side (inner) contour: a cosine blend from ``r_top`` at ``z_top`` to the throat ``r_throat``
    over ``l_conv``, then a quadratic Bezier bell to ``r_exit_in`` at ``z_exit`` whose exit angle is
    ``exit_deg`` and whose control point sits at 75 % of the bell length (which fixes the initial
    angle). The outer contour is the inner one pushed out radially by ``wall * sqrt(1 + r'^2)``, so
    the wall is ``wall`` thick along the normal and the outer radius stays a function of z (no
    self-intersection).
    """

    z_top: float
    r_top_in: float
    l_conv: float
    r_throat_in: float
    z_exit: float
    r_exit_out: float
    wall: float = 0.02
    exit_deg: float = 8.0
    n_conv: int = 5
    n_div: int = 14
    info: dict = field(default_factory=dict)

    def contour(self):
        z_t = self.z_top - self.l_conv
        r_e = self.r_exit_out - self.wall / math.cos(math.radians(self.exit_deg))
        s = np.linspace(0.0, 1.0, self.n_conv + 1)
        z_c = self.z_top - s * self.l_conv
        r_c = self.r_throat_in + (self.r_top_in - self.r_throat_in) * 0.5 * (1.0 + np.cos(np.pi * s))
        depth = z_t - self.z_exit
        te = math.tan(math.radians(self.exit_deg))
        d_ctrl = 0.75 * depth
        tn = te + (r_e - self.r_throat_in - te * depth) / d_ctrl
        p0 = np.array([self.r_throat_in, z_t])
        p1 = np.array([self.r_throat_in + tn * d_ctrl, z_t - d_ctrl])
        p2 = np.array([r_e, self.z_exit])
        t = np.linspace(0.0, 1.0, self.n_div + 1)[1:, None]
        bez = (1 - t) ** 2 * p0 + 2 * (1 - t) * t * p1 + t**2 * p2
        r_in = np.concatenate([r_c, bez[:, 0]])
        z = np.concatenate([z_c, bez[:, 1]])
        slope = np.gradient(r_in, z)
        slope[0] = 0.0  # the cosine blend is flat at the top
        slope[-1] = -te  # dr/dz at the exit (r grows as z falls)
        r_out = r_in + self.wall * np.sqrt(1.0 + slope**2)
        assert np.all(np.diff(z) < 0) and np.all(r_in > 0)
        self.info = dict(
            z_throat=z_t,
            r_exit_in=r_e,
            initial_deg=math.degrees(math.atan(tn)),
            r_top_out=float(r_out[0]),
            r_throat_out=float(r_out[self.n_conv]),
            r_exit_out=float(r_out[-1]),
        )
        return r_in, r_out, z

    def mesh(self) -> trimesh.Trimesh:
        r_in, r_out, z = self.contour()
        # counter-clockwise in (r, z): exit inner -> exit outer -> up the outer side -> top inner
        # -> down the inner side
        loop = (
            [(r_in[-1], z[-1]), (r_out[-1], z[-1])]
            + [(r_out[i], z[i]) for i in range(len(z) - 2, -1, -1)]
            + [(r_in[i], z[i]) for i in range(len(z))]
        )
        return revolve(loop)


# ----------------------------------------------------------------------------------------------
# checks
# ----------------------------------------------------------------------------------------------


def _winding(points: np.ndarray, tris: np.ndarray) -> np.ndarray:
    """Generalised winding number of closed triangle mesh ``tris`` at ``points`` (1 inside, 0 out)."""
    out = np.empty(len(points))
    for k in range(0, len(points), 256):
        a = tris[None, :, 0, :] - points[k : k + 256, None, :]
        b = tris[None, :, 1, :] - points[k : k + 256, None, :]
        c = tris[None, :, 2, :] - points[k : k + 256, None, :]
        la, lb, lc = (np.linalg.norm(v, axis=2) for v in (a, b, c))
        det = np.einsum("pti,pti->pt", a, np.cross(b, c))
        den = (
            la * lb * lc
            + np.einsum("pti,pti->pt", a, b) * lc
            + np.einsum("pti,pti->pt", a, c) * lb
            + np.einsum("pti,pti->pt", b, c) * la
        )
        out[k : k + 256] = (2.0 * np.arctan2(det, den)).sum(axis=1) / (4.0 * np.pi)
    return out


def _samples(m: trimesh.Trimesh) -> np.ndarray:
    return np.vstack([m.vertices, m.triangles_center])


def _min_distance(points: np.ndarray, m: trimesh.Trimesh) -> float:
    tris = m.triangles
    best = np.inf
    for k in range(0, len(points), 64):
        p = points[k : k + 64]
        tt = np.repeat(tris[None], len(p), axis=0).reshape(-1, 3, 3)
        pp = np.repeat(p, len(tris), axis=0)
        cp = trimesh.triangles.closest_point(tt, pp)
        best = min(best, float(np.linalg.norm(cp - pp, axis=1).min()))
    return best


def part_gaps(parts: list[tuple[str, trimesh.Trimesh]]) -> list[tuple[str, str, float]]:
    """Smallest sampled distance between every pair of parts whose boxes come within 0.1 m.

    Asserts that no sample point (vertex or face centre) of one part is inside another part.
    """
    gaps = []
    for i in range(len(parts)):
        for j in range(i + 1, len(parts)):
            (na, a), (nb, b) = parts[i], parts[j]
            lo = np.maximum(a.bounds[0], b.bounds[0])
            hi = np.minimum(a.bounds[1], b.bounds[1])
            if np.any(lo - hi > 0.1):
                continue
            for p, q in ((a, b), (b, a)):
                w = _winding(_samples(p), q.triangles)
                assert np.all(w < 0.5), f"{na} and {nb} intersect"
            d = min(_min_distance(_samples(a), b), _min_distance(_samples(b), a))
            assert d > 0.004, f"{na} and {nb} are {d:.4f} m apart"
            gaps.append((na, nb, d))
    return gaps


def assemble(parts: list[tuple[str, trimesh.Trimesh]]) -> tuple[trimesh.Trimesh, list]:
    for name, m in parts:
        assert m.is_watertight and m.is_winding_consistent and m.volume > 0, name
    gaps = part_gaps(parts)
    mesh = trimesh.util.concatenate([m for _, m in parts])
    mesh = trimesh.Trimesh(vertices=mesh.vertices, faces=mesh.faces, process=True)
    assert mesh.is_watertight, "mesh not watertight"
    assert mesh.is_winding_consistent, "mesh winding inconsistent"
    assert mesh.volume > 0, "mesh volume not positive"
    assert abs(mesh.volume - sum(m.volume for _, m in parts)) < 1e-9 * max(1.0, mesh.volume)
    assert len(mesh.faces) <= MAX_FACES, len(mesh.faces)
    return mesh, gaps


def stl_bytes(mesh: trimesh.Trimesh) -> bytes:
    data = trimesh.exchange.stl.export_stl(mesh)
    back = trimesh.load(io.BytesIO(data), file_type="stl")
    assert back.is_watertight and back.is_winding_consistent and back.volume > 0, "STL reload"
    assert abs(back.volume / mesh.volume - 1.0) < 1e-5
    return data


def uniform_props(mesh: trimesh.Trimesh, mass: float):
    m = mesh.copy()
    m.density = mass / mesh.volume
    return np.asarray(m.center_mass), np.asarray(m.moment_inertia)


# ----------------------------------------------------------------------------------------------
# formatting
# ----------------------------------------------------------------------------------------------


def num(x) -> str:
    if isinstance(x, (bool, str)):
        return str(x)
    if isinstance(x, (int, np.integer)):
        return str(int(x))
    s = repr(float(x))
    assert "e" not in s and "n" not in s, s  # PyYAML reads 5.45e7 as a string: keep plain decimals
    return s


def flow(v) -> str:
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k}: {flow(x)}" for k, x in v.items()) + "}"
    if isinstance(v, (list, tuple, np.ndarray)):
        return "[" + ", ".join(flow(x) for x in v) + "]"
    return num(v)


def f(x: float, nd: int = 3) -> str:
    return f"{round(float(x), nd) + 0.0:,.{nd}f}".replace(",", " ")


def mat3(a, nd: int = 1) -> str:
    return "[" + ", ".join("[" + ", ".join(f(x, nd) for x in row) + "]" for row in np.asarray(a)) + "]"


def vec3(a, nd: int = 3) -> str:
    return "(" + ", ".join(f(x, nd) for x in a) + ")"


@dataclass
class Target:
    name: str
    title: str
    description: str
    mass: float
    com: list
    inertia: list
    material: str
    parts: list
    cylinder: dict | None
    threshold: float
    readme: callable
    size: str
    max_ch_vertex: int = 48
    # how far outside the collision hulls the visual surface may lie in the coverage check [m]: the
    # depth a knot can sink into the drawn surface (decimated hulls lie inside curved surfaces)
    coverage_tolerance: float = 0.01
    # CoACD's threshold for the reachable solid's slabs that are not convex (netsim/targets/reachable.py), if not
    # the threshold above
    slab_threshold: float | None = None
    mesh: trimesh.Trimesh | None = None
    gaps: list | None = None
    extra: dict = field(default_factory=dict)

    def decomposition(self) -> dict:
        d = dict(DECOMP_DEFAULTS)
        d["threshold"] = self.threshold
        d["max_ch_vertex"] = self.max_ch_vertex
        if self.slab_threshold is not None:
            d["slab_threshold"] = self.slab_threshold
        return d

    def yaml_text(self) -> str:
        lines = [
            "# generated by tools/make_targets.py: edit the generator, not this file",
            f"name: {self.name}",
            f"description: {self.description}",
            "mesh: visual.stl",
            f"mass_kg: {num(self.mass)}",
            f"com_m: {flow(self.com)}",
            f"inertia_kg_m2: {flow(self.inertia)}",
            f"material: {self.material}",
        ]
        if self.cylinder is not None:
            lines.append(f"cylinder: {flow(self.cylinder)}")
        lines.append(f"decomposition: {flow(self.decomposition())}")
        lines.append(f"coverage_tolerance_m: {num(self.coverage_tolerance)}")
        text = "\n".join(lines) + "\n"
        back = yaml.safe_load(text)
        want = dict(
            name=self.name,
            description=self.description,
            mesh="visual.stl",
            mass_kg=float(self.mass),
            com_m=[float(x) for x in self.com],
            inertia_kg_m2=[[float(x) for x in r] for r in self.inertia],
            material=self.material,
        )
        if self.cylinder is not None:
            want["cylinder"] = self.cylinder
        want["decomposition"] = self.decomposition()
        want["coverage_tolerance_m"] = float(self.coverage_tolerance)
        assert back == want, (back, want)
        inertia = np.array(self.inertia)
        assert np.allclose(inertia, inertia.T)
        ev = np.linalg.eigvalsh(inertia)
        assert ev.min() > 0 and ev[0] + ev[1] >= ev[2], "inertia violates the triangle inequality"
        return text


def mesh_facts(t: Target) -> str:
    m = t.mesh
    ext = m.bounds[1] - m.bounds[0]
    hull = m.convex_hull.volume
    com_u, inertia_u = uniform_props(m, t.mass)
    gap_lines = "".join(f"  - {a} / {b}: {f(d * 100, 1)} cm\n" for a, b, d in t.gaps if d < 0.1)
    gap_lines = gap_lines or "  - (no two parts within 10 cm)\n"
    return (
        f"- Faces {len(m.faces)}, vertices {len(m.vertices)}; watertight {m.is_watertight}, winding "
        f"consistent {m.is_winding_consistent}; {len(t.parts)} disjoint part(s): "
        + ", ".join(n for n, _ in t.parts)
        + ".\n"
        f"- Bounds: x [{f(m.bounds[0][0])}, {f(m.bounds[1][0])}], y [{f(m.bounds[0][1])}, "
        f"{f(m.bounds[1][1])}], z [{f(m.bounds[0][2])}, {f(m.bounds[1][2])}] m; extents "
        f"{f(ext[0])} × {f(ext[1])} × {f(ext[2])} m.\n"
        f"- Volume {f(m.volume, 4)} m³; convex-hull volume {f(hull, 2)} m³ (ratio {f(m.volume / hull, 4)}).\n"
        + (
            ""
            if len(t.parts) == 1
            else "- Smallest sampled gap between neighbouring parts (vertices and face centres to the other "
            f"part's triangles), for parts closer than 10 cm:\n{gap_lines}"
        )
        + f"- Plausibility only (NOT used): the mesh filled uniformly with the published mass "
        f"({f(t.mass / m.volume, 2)} kg/m³) has its CoM at {vec3(com_u)} m and inertia about that "
        f"CoM {mat3(inertia_u)} kg m².\n"
    )


def decomposition_section(t: Target) -> str:
    changed = "" if t.max_ch_vertex == 48 else " (raised from netsim's 48 for this target, see below)"
    return (
        "## Decomposition parameters\n\n"
        "`decomposition` in target.yaml holds the CoACD parameters: CoACD's defaults except "
        f"`threshold: {t.threshold}` and `max_ch_vertex: {t.max_ch_vertex}`{changed}; `seed: 0`. netsim "
        "merges the block over its own defaults (netsim.targets.assets.COACD_DEFAULTS), which add "
        "`decimate: true`, so every hull is cut down to `max_ch_vertex` vertices (without `decimate` "
        "CoACD ignores `max_ch_vertex`). `python tools/make_targets.py --check` runs CoACD the same way "
        "and reports the hull count, the hulls' total volume over the mesh volume, and how far the "
        "mesh's vertices lie outside the hulls (the depth the net can sink into the visual surface).\n\n"
        f"{t.extra['decomp_note']}\n\n"
        "## Convex decomposition\n\n"
        f"{manifest_section(t)}"
    )


def manifest_section(t: Target) -> str:
    """The shipped decompositions as `netsim decompose` recorded them in hulls/ (the solid a net can reach, the
    default) and hulls_mesh/ (the mesh as drawn, `target.hulls: mesh`), each from its manifest.json."""
    rows = []
    for folder, solid, what in (
        ("hulls", "reachable", "the solid a net can reach (the default)"),
        ("hulls_mesh", "mesh", "the mesh as drawn (`target.decomposition.solid: mesh`)"),
    ):
        mf = SCENES / t.name / folder / "manifest.json"
        if not mf.is_file():
            rows.append(
                f"| `{folder}/` | {what} | not decomposed yet: `netsim decompose {t.name} --solid {solid}` |||||"
            )
            continue
        man = json.loads(mf.read_text())
        cov, v = man["coverage"], man["hull_vertices"]
        longest = cov.get("longest_hull_m")
        seams = cov.get("seam_faces")
        surface = "exterior" if cov.get("surface") == "exterior" else "whole"
        rows.append(
            f"| `{folder}/` | {what} | {len(v)} | {min(v)}–{max(v)} | "
            f"{'—' if longest is None else f'{longest:.2f} m'} | {'—' if seams is None else seams} | "
            f"{100 * cov['surface_covered_fraction']:.2f} % of the {surface} surface within "
            f"{100 * cov['tolerance_m']:.0f} cm ({cov['surface_samples'] if 'surface_samples' in cov else '—'} samples) | "
            f"{cov['largest_gap_m'] * 1e3:.2f} mm |"
        )
    version = ""
    mf = SCENES / t.name / "hulls" / "manifest.json"
    if mf.is_file():
        version = f" with CoACD {json.loads(mf.read_text())['coacd_version']}"
    return (
        f"Written by `netsim decompose {t.name}`{version} (one STL per hull; each folder's `manifest.json` holds "
        "the cache key, the parameters and this check):\n\n"
        "| folder | solid | hulls | vertices per hull | longest hull | seam faces | coverage | largest gap |\n"
        "|---|---|---|---|---|---|---|---|\n" + "\n".join(rows) + "\n\n"
        "The hulls carry no mass; the body's mass properties are the published ones above.\n"
    )


# ----------------------------------------------------------------------------------------------
# the targets
# ----------------------------------------------------------------------------------------------


def zenit2() -> Target:
    r_o, wall, length = 1.95, 0.03, 10.2
    r_i = r_o - wall
    z_bh, t_bh, r_bh = -3.5, 0.03, 1.90
    bh0, bh1 = z_bh - t_bh / 2, z_bh + t_bh / 2
    z_fb = length / 2 - 0.5  # forward bulkhead (the oxidiser tank's top), recessed 0.5 m below the rim
    fb0, fb1 = z_fb - t_bh / 2, z_fb + t_bh / 2
    ch_top = bh0 - 0.015
    ch_len, ch_r = 0.80, 0.30
    ch_bot = ch_top - ch_len
    noz = Nozzle(
        z_top=ch_bot - 0.01,
        r_top_in=0.26,
        l_conv=0.20,
        r_throat_in=0.15,
        z_exit=-5.9,
        r_exit_out=0.95,
        wall=0.02,
        exit_deg=8.0,
        n_conv=5,
        n_div=14,
    )
    parts = [
        ("tube", tube(r_i, r_o, -length / 2, length / 2)),
        ("forward bulkhead", cylinder(r_bh, fb0, fb1)),
        ("aft bulkhead", cylinder(r_bh, bh0, bh1)),
        ("combustion chamber", cylinder(ch_r, ch_bot, ch_top)),
        ("nozzle", noz.mesh()),
    ]
    mass = 9000.0
    ixx_tube = mass * (3 * (r_o**2 + r_i**2) + length**2) / 12
    izz_tube = mass * (r_o**2 + r_i**2) / 2
    t = Target(
        name="zenit2",
        title="Zenit-2 stage 2 (SL-16 rocket body)",
        description="Zenit-2 second stage, a 10.2 m x 3.9 m aluminium tube with forward and aft bulkheads and the RD-120 engine bell",
        mass=mass,
        com=[0.0, 0.0, -1.183],
        inertia=[[94880.0, 0.0, 0.0], [0.0, 94880.0, 0.0], [0.0, 0.0, 46295.5]],
        material="aluminium",
        parts=parts,
        cylinder=dict(axis=[0.0, 0.0, 1.0], centre_m=[0.0, 0.0, 0.0], radius_m=r_o, length_m=length),
        threshold=0.04,
        slab_threshold=0.1,
        readme=None,
        size="11.0 m long (tube 10.2 m), 3.9 m diameter",
        max_ch_vertex=128,
        coverage_tolerance=0.01,
    )
    t.extra.update(
        z_fb=z_fb,
        fb0=fb0,
        fb1=fb1,
        r_o=r_o,
        r_i=r_i,
        length=length,
        z_bh=z_bh,
        t_bh=t_bh,
        r_bh=r_bh,
        bh0=bh0,
        bh1=bh1,
        ch_top=ch_top,
        ch_bot=ch_bot,
        ch_r=ch_r,
        noz=noz,
        ixx_tube=ixx_tube,
        izz_tube=izz_tube,
    )
    t.extra["decomp_note"] = (
        "Measured with CoACD 1.0.14 and decimation on (`--check`), before the forward bulkhead was "
        "added (the shipped decomposition's numbers are in the next section): "
        "38 hulls of at most 48 vertices, hull volume 2.46 × the mesh volume, mesh vertices at most "
        "4.4 cm (mean 0.3 cm) outside the hulls. The walls are thin (3 cm tube, 2 cm nozzle), and the "
        "hull of a wall arc fills the chord behind it: the tube comes out in arcs of about 30° (chord "
        "sagitta 6.6 cm, about 2.5 × the wall's volume), one hull joins the bulkhead to the ring of "
        "tube wall around it (closing the 2 cm gap), and the chamber and nozzle hulls fill their "
        "insides. The hulls' outer faces lie on the mesh's outer surface, which is what the net meets. "
        "Other thresholds, measured the same way: 0.05 gives 25 hulls at 4.86 × (60° arcs, 26 cm "
        "sagitta; 8.5 cm outside); 0.03 gives 44 hulls at 2.32 × (4.0 cm); 0.02 gives 76 hulls at "
        "1.58 × (2.9 cm). Getting within +40 % of a 3 cm wall would take about 80 hulls. "
        "At 48 vertices per hull the decimated wall arcs no longer met: gaps of a few centimetres "
        "between neighbouring hulls let a 1 cm sphere through the wall (tests/test_targets.py, "
        "69 of 142 spheres); at 128 vertices the surface lies at most 2 mm outside the hulls and "
        "no sphere passes."
    )
    t.readme = readme_zenit2
    return t


def readme_zenit2(t: Target) -> str:
    e = t.extra
    noz: Nozzle = e["noz"]
    ni = noz.info
    m = t.mesh
    mass = t.mass
    s6_top = 20.0 - e["length"] / 2
    shift = mass * 1.183**2
    return f"""# Zenit-2 stage 2 (`zenit2`)

The second stage of the Zenit-2 launcher (SL-16 rocket body), a large aluminium stage left in low
orbit; the target of scenarios S6, S7 and S8 (`docs/models/scenarios.md`). Generated by
`tools/make_targets.py`; do not edit the files by hand.

## Body frame

Origin at the geometric centre of the tube; z along the tube axis; the engine end at -z (so the
published CoM, z = -1.183 m, lies towards the engine). x and y are any pair completing a
right-handed frame (the geometry is axisymmetric to the 48-segment tessellation; the first segment
vertex lies on +x).

## Geometry (`visual.stl`, metres, body frame)

| part | numbers | source |
|---|---|---|
| tube | open thick-walled tube, outer radius {e["r_o"]} m, wall {e["r_o"] - e["r_i"]:.2f} m (inner radius {e["r_i"]:.2f} m), length {e["length"]} m, z ∈ [{-e["length"] / 2}, {e["length"] / 2}]; open at both ends (annulus cross-section) | docs/models/targets.md#target-bodies (the source's inertia model: "thick-walled open tube 10.2 m × 3.9 m, 3 cm wall") |
| forward bulkhead | flat disc, radius {e["r_bh"]} m, thickness {e["t_bh"]} m, z ∈ [{e["fb0"]:.3f}, {e["fb1"]:.3f}], 0.5 m below the forward rim; 2 cm radial gap to the tube wall | netsim's choice (the top of the propellant tank, flattened): with only an aft bulkhead the tethered S6 net flew 8.6 m down the open tube onto it (measured), which a real stage's tank dome forbids |
| aft bulkhead | flat disc, radius {e["r_bh"]} m, thickness {e["t_bh"]} m, z ∈ [{e["bh0"]:.3f}, {e["bh1"]:.3f}] (centre z = {e["z_bh"]}); 2 cm radial gap to the tube wall | netsim's choice: the engine mount; without the bulkheads the stage is an open pipe that a net could pass through |
| combustion chamber | solid cylinder, radius {e["ch_r"]} m, z ∈ [{e["ch_bot"]:.3f}, {e["ch_top"]:.3f}] ({e["ch_top"] - e["ch_bot"]:.2f} m long); 1.5 cm below the bulkhead | netsim's choice (RD-120 layout, simplified) |
| nozzle | revolved thin shell, wall {noz.wall} m along the normal; gas side: {noz.r_top_in} m radius at the top (z = {noz.z_top:.3f}), cosine blend over {noz.l_conv} m to a throat of radius {noz.r_throat_in} m (0.3 m diameter) at z = {ni["z_throat"]:.3f}, then a quadratic-Bezier bell (initial angle {ni["initial_deg"]:.1f}°, exit angle {noz.exit_deg:.0f}°) to the exit at z = {noz.z_exit}; exit outer diameter {2 * noz.r_exit_out:.2f} m; 1 cm below the chamber | exit diameter and throat: netsim's choice; the notes give the RD-120 envelope diameter 1.95 m as an upper bound (its nozzle exit diameter was not found); the exit plane at z = -5.9 makes the overall length 11.0 m (docs/models/targets.md#target-bodies: "11 m long, 3.9 m wide") |

Overall: z from {m.bounds[0][2]:.3f} (nozzle exit) to {m.bounds[1][2]:.3f} (forward rim): 11.0 m long,
3.9 m in diameter. {SECTIONS} segments around every part.

{mesh_facts(t)}
## Mass properties (`target.yaml`)

From docs/models/targets.md#target-bodies (the source's values), used as published:

- mass {f(mass, 1)} kg;
- CoM (0, 0, -1.183) m in the body frame;
- inertia about the CoM, body axes: diag(94 880, 94 880, 46 295.5) kg m².

`cylinder` (the bounding cylinder used by closure metrics): axis +z, centre at the origin, radius
{e["r_o"]} m, length {e["length"]} m (the tube; the nozzle's 0.8 m below it is not part of it).

Material: aluminium (docs/models/targets.md#target-bodies).

Context (notes, not used): the satobs.org tumble pages give about 10.4 m × 3.9 m and 8300 kg after
burnout; the RD-120 is 3.87 m long (turbopumps and lines are not modelled; the chamber and nozzle
here span {e["bh0"] - noz.z_exit:.2f} m below the bulkhead).

## Inconsistencies found

1. **I_zz.** The thick-walled open tube (R_o = {e["r_o"]}, R_i = {e["r_i"]:.2f}, L = {e["length"]} m,
   m = {f(mass, 0)} kg) gives I_xx = I_yy = m(3(R_o²+R_i²)+L²)/12 = {f(e["ixx_tube"], 1)} kg m², which
   matches the published 94 880, but I_zz = m(R_o²+R_i²)/2 = {f(e["izz_tube"], 1)} kg m², not the
   published 46 295.5. The published I_zz is not reachable by any mass distribution inside the
   1.95 m radius: even a thin ring at R_o gives m R_o² = {f(mass * e["r_o"] ** 2, 1)} kg m². netsim
   uses the published value (the tensor is still physical: it satisfies the triangle inequality).
2. **CoM vs inertia.** A uniform tube has its CoM at its centre, and the published I_xx is the tube
   formula about that centre; about a CoM 1.183 m away the same tube would have
   I_xx = {f(e["ixx_tube"], 0)} + m·1.183² = {f(e["ixx_tube"] + shift, 0)} kg m². The published CoM and
   inertia do not come from one mass distribution; netsim uses both as published.
3. **S6 distances.** docs/models/scenarios.md S6 puts the target centred 20 m from the net plane with its top
   face 15.9 m away, which implies a half-length of 4.1 m (an 8.2 m body). The 10.2 m tube's top face
   is {e["length"] / 2} m from its centre, so it would be {s6_top:.1f} m from the net plane. netsim keeps
   the tube centred at 20 m (the published CoM at 21.183 m): its top rim is 14.9 m away
   (`configs/zenit_tether_controls.yaml`).

{decomposition_section(t)}"""


def apollo_stage() -> Target:
    r, l_cyl = 1.95, 8.6
    z_aft, z_fwd = -l_cyl / 2, l_cyl / 2
    dome_h = 0.9
    n_dome = 10
    ang = np.linspace(0.0, np.pi / 2, n_dome + 1)
    dome = [(r * math.cos(a), z_fwd + dome_h * math.sin(a)) for a in ang[:-1]] + [(0.0, z_fwd + dome_h)]
    tank = revolve([(0.0, z_aft), (r, z_aft)] + dome)
    gap = 0.01
    cone_top = z_aft - gap
    cone_bot = cone_top - 0.5
    cone = revolve([(0.0, cone_bot), (0.5, cone_bot), (1.2, cone_top), (0.0, cone_top)])
    z_exit = z_fwd + dome_h - 11.0
    noz = Nozzle(
        z_top=cone_bot - gap,
        r_top_in=0.28,
        l_conv=0.15,
        r_throat_in=0.17,
        z_exit=z_exit,
        r_exit_out=0.90,
        wall=0.02,
        exit_deg=8.0,
        n_conv=4,
        n_div=12,
    )
    parts = [("tank", tank), ("thrust cone", cone), ("engine bell", noz.mesh())]
    t = Target(
        name="apollo_stage",
        title="Apollo-like upper stage",
        description="Apollo-like (S-IVB-like) upper stage, 11 m x 3.9 m closed aluminium tank with forward dome, aft thrust cone and J-2-like bell",
        mass=11900.0,
        com=[-0.604, -0.115, -0.339],
        inertia=[[63371.5, 108.328, 464.155], [108.328, 63384.9, -825.275], [464.155, -825.275, 16523.1]],
        material="aluminium",
        parts=parts,
        cylinder=dict(axis=[0.0, 0.0, 1.0], centre_m=[0.0, 0.0, 0.0], radius_m=r, length_m=l_cyl),
        threshold=0.05,
        readme=None,
        size="11.0 m long, 3.9 m diameter",
        max_ch_vertex=128,
        coverage_tolerance=0.07,
    )
    t.extra.update(
        r=r,
        l_cyl=l_cyl,
        z_aft=z_aft,
        z_fwd=z_fwd,
        dome_h=dome_h,
        n_dome=n_dome,
        cone_top=cone_top,
        cone_bot=cone_bot,
        noz=noz,
        gap=gap,
    )
    t.extra["decomp_note"] = (
        "Measured with CoACD 1.0.14 and decimation on (`--check`): "
        "6 hulls of at most 128 vertices, hull volume 0.985 × the mesh volume, mesh vertices at most "
        "6.4 cm (mean 0.6 cm) outside the hulls: the tank (one hull), the thrust cone, and the bell as "
        "four quadrant hulls that fill its inside. `max_ch_vertex` is 128 here because CoACD's "
        "decimation of the 529-vertex tank hull to netsim's 48 loses 8 % of the volume and leaves the "
        "mesh up to 23 cm outside the hulls (96: 0.961 ×, 12 cm). Other thresholds at 128: 0.03 gives "
        "16 hulls at 0.982 × (4.8 cm; it also cuts slabs off the convex tank); 0.02 gives 27 hulls at "
        "0.959 × (3.7 cm)."
    )
    t.readme = readme_apollo
    return t


def readme_apollo(t: Target) -> str:
    e = t.extra
    noz: Nozzle = e["noz"]
    ni = noz.info
    m = t.mesh
    com = np.array(t.com)
    off_axis = math.hypot(com[0], com[1])
    return f"""# Apollo-like upper stage (`apollo_stage`)

The "Apollo-like upper stage" of docs/models/targets.md#target-bodies (11 m long, 3.9 m diameter, 11 900 kg), the tumbling
target of scenario S5 (`docs/models/scenarios.md`). The source gives only the envelope and the
mass properties; the shape here is netsim's choice: an S-IVB-like layout (closed tank, forward dome,
aft thrust cone, one bell engine) scaled to that envelope. It is not the real S-IVB (17.8 m × 6.6 m).
Generated by `tools/make_targets.py`; do not edit the files by hand.

## Body frame

Origin at the geometric centre of the cylindrical section; z along the long axis (the published
I_zz = 16 523.1 kg m² is the smallest moment, so z is the long axis), the engine at -z (the
published CoM has z = -0.339 m, aft of the centre, towards the engine). x and y complete a
right-handed frame; the geometry is axisymmetric (48 segments, the first vertex on +x).

## Geometry (`visual.stl`, metres, body frame)

| part | numbers | source |
|---|---|---|
| tank | closed cylinder, radius {e["r"]} m, z ∈ [{e["z_aft"]}, {e["z_fwd"]}] ({e["l_cyl"]} m), flat aft end, forward dome = half an ellipsoid of revolution (semi-axes {e["r"]} m radial, {e["dome_h"]} m axial, {e["n_dome"]} profile segments), tip at z = {e["z_fwd"] + e["dome_h"]:.1f}; one solid | diameter: docs/models/targets.md#target-bodies (3.9 m); the split of the 11 m into cylinder and dome: netsim's choice |
| thrust cone | solid frustum, radius 1.2 m at z = {e["cone_top"]:.2f} to 0.5 m at z = {e["cone_bot"]:.2f} (0.5 m tall); {e["gap"] * 100:.0f} cm below the tank | netsim's choice |
| engine bell | revolved thin shell, wall {noz.wall} m along the normal; gas side: {noz.r_top_in} m radius at the top (z = {noz.z_top:.2f}), cosine blend over {noz.l_conv} m to a throat of radius {noz.r_throat_in} m at z = {ni["z_throat"]:.2f}, quadratic-Bezier bell (initial angle {ni["initial_deg"]:.1f}°, exit angle {noz.exit_deg:.0f}°) to the exit at z = {noz.z_exit:.2f}, exit outer radius {noz.r_exit_out} m; {noz.z_top - noz.z_exit:.2f} m long; {e["gap"] * 100:.0f} cm below the cone | netsim's choice (J-2-like, throat/exit ratio close to the J-2's; its length set by the 11 m total) |

Overall: z from {m.bounds[0][2]:.3f} (bell exit) to {m.bounds[1][2]:.3f} (dome tip): 11.0 m long
(docs/models/targets.md#target-bodies), 3.9 m in diameter.

{mesh_facts(t)}
## Mass properties (`target.yaml`)

From docs/models/targets.md#target-bodies, used as published:

- mass {f(t.mass, 1)} kg;
- CoM (-0.604, -0.115, -0.339) m in the body frame;
- inertia about the CoM, body axes: [[63 371.5, 108.328, 464.155], [108.328, 63 384.9, -825.275],
  [464.155, -825.275, 16 523.1]] kg m².

`cylinder` (the bounding cylinder used by closure metrics): axis +z, centre at the origin (the
centre of the cylindrical section), radius {e["r"]} m, length {e["l_cyl"]} m (the cylindrical
section only; the dome, cone and bell are outside it).

Material: aluminium (docs/models/targets.md#target-bodies).

## Inconsistencies found

- The published CoM lies {off_axis:.3f} m off the axis of a body whose published envelope is a
  cylinder, and the tensor has small products of inertia: the source's mass model is not
  axisymmetric (internal equipment, presumably). netsim's geometry is axisymmetric and is not
  meant to reproduce them; the published values are used.
- The published moments are small for the envelope: a uniform solid cylinder of 11 900 kg,
  radius 1.95 m, length 11 m has I_zz = m R²/2 = {f(t.mass * 1.95**2 / 2, 0)} and
  I_xx = m(3R² + L²)/12 = {f(t.mass * (3 * 1.95**2 + 11**2) / 12, 0)} kg m², against the published
  16 523 and 63 372 (radii of gyration {math.sqrt(16523.1 / t.mass):.2f} m and
  {math.sqrt(63371.5 / t.mass):.2f} m): the source's mass sits closer to the centre than a uniform
  body or a thin shell would put it. Used as published.

{decomposition_section(t)}"""


def envisat() -> Target:
    body = box([-2.5, 0.0, -2.5], [0.0, 10.0, 0.0])
    asar = box([-1.25 - 0.65, 0.0, -2.75], [-1.25 + 0.65, 10.0, -2.70])
    boom = box([-1.35, -4.98, -1.35], [-1.15, -0.02, -1.15])
    array = box([-1.25 - 2.45, -12.2, -1.25 - 0.06], [-1.25 + 2.45, -5.0, -1.25 + 0.06])
    parts = [("main body", body), ("ASAR antenna", asar), ("array boom", boom), ("solar array", array)]
    t = Target(
        name="envisat",
        title="Envisat",
        description="Envisat (simplified) - 10 x 2.5 x 2.5 m main body, 10 x 1.3 m ASAR plate, 4.9 x 7.2 m solar array on a boom",
        mass=8000.0,
        com=[-1.220, 3.509, -1.464],
        inertia=[[96977.9, 680.194, 205.104], [680.194, 14015.2, -7999.64], [205.104, -7999.64, 94688.4]],
        material="aluminium",
        parts=parts,
        cylinder=None,
        threshold=0.02,
        readme=None,
        size="22.2 × 4.9 × 2.75 m (body 10 × 2.5 × 2.5 m)",
    )
    t.extra["decomp_note"] = (
        "Measured with CoACD 1.0.14 and decimation on (`--check`): "
        "5 hulls (boxes, 8-16 vertices), hull volume 1.001 × the mesh volume, mesh vertices at most "
        "0.1 cm outside: the main body, the antenna, and the solar array in three pieces whose middle "
        "strip shares a hull with the boom. At 0.03 and above CoACD merges the main body and the ASAR "
        "antenna into one hull (4 hulls, 1.062 ×), which fills the 0.2 m stand-off under the body that "
        "the net's threads should wrap (S9); 0.005 gives 8 hulls at 1.000 ×."
    )
    t.readme = readme_envisat
    return t


def readme_envisat(t: Target) -> str:
    m = t.mesh
    com_u, inertia_u = uniform_props(m, t.mass)
    pub = np.array(t.inertia)
    pub_com = np.array(t.com)
    m_array = t.mass * (5.0 - pub_com[1]) / (5.0 + 8.6)
    vol_array = dict(t.parts)["solar array"].volume
    return f"""# Envisat (`envisat`)

ESA's Envisat, the ~8 t Earth-observation satellite dead in orbit since 2012; the target of
scenario S9 (`docs/models/scenarios.md`). The geometry is docs/models/targets.md#target-bodies's simplified one (the
source's model). Generated by `tools/make_targets.py`; do not edit the files by hand.

## Body frame

Chosen so that the published CoM (-1.220, 3.509, -1.464) m falls inside the main body: origin at a
corner of the main body box, which spans x ∈ [-2.5, 0], y ∈ [0, 10], z ∈ [-2.5, 0]. y is the long
axis (the published I_yy = 14 015.2 kg m² is the smallest moment); the solar array is at -y; the
ASAR antenna is under the body's bottom face (-z side).

## Geometry (`visual.stl`, metres, body frame): four disjoint boxes

| part | extents (x × y × z) | position | source |
|---|---|---|---|
| main body | 2.5 × 10 × 2.5 | x ∈ [-2.5, 0], y ∈ [0, 10], z ∈ [-2.5, 0] | docs/models/targets.md#target-bodies ("main body ≈ 10 × 2.5 × 2.5 m") |
| ASAR antenna | 1.3 × 10 × 0.05 | x ∈ [-1.9, -0.6] (centred at -1.25), y ∈ [0, 10], z ∈ [-2.75, -2.70]: 0.2 m below the body's bottom face; its struts are omitted | size: notes (ESA: 10 × 1.3 m); thickness, stand-off, placement: netsim's choice (docs/models/index.md: "thin antenna") |
| array boom | 0.2 × 4.96 × 0.2 | square beam along y, x ∈ [-1.35, -1.15], y ∈ [-4.98, -0.02], z ∈ [-1.35, -1.15]: 2 cm gaps to the body and to the array | netsim's choice |
| solar array | 4.9 × 7.2 × 0.12 | x ∈ [-3.7, 1.2] (centred at -1.25), y ∈ [-12.2, -5.0], z ∈ [-1.31, -1.19] (centred at -1.25) | size: docs/models/targets.md#target-bodies (4.9 × 7.2 × 0.12 m); placement: netsim's choice |

{mesh_facts(t)}
## Mass properties (`target.yaml`)

From docs/models/targets.md#target-bodies ("8000 kg, uniform"), used as published:

- mass {f(t.mass, 1)} kg;
- CoM (-1.220, 3.509, -1.464) m in the body frame;
- inertia about the CoM, body axes: [[96 977.9, 680.194, 205.104], [680.194, 14 015.2, -7 999.64],
  [205.104, -7 999.64, 94 688.4]] kg m².

Plausibility check: netsim's geometry filled uniformly ({f(t.mass / m.volume, 2)} kg/m³ over
{f(m.volume, 4)} m³) against the published values:

| | uniform-density mesh | published (used) |
|---|---|---|
| CoM (m) | {vec3(com_u)} | (-1.220, 3.509, -1.464) |
| I_xx, I_yy, I_zz (kg m²) | {f(inertia_u[0, 0], 1)}, {f(inertia_u[1, 1], 1)}, {f(inertia_u[2, 2], 1)} | {f(pub[0, 0], 1)}, {f(pub[1, 1], 1)}, {f(pub[2, 2], 1)} |
| I_xy, I_xz, I_yz (kg m²) | {f(inertia_u[0, 1], 1)}, {f(inertia_u[0, 2], 1)}, {f(inertia_u[1, 2], 1)} | {f(pub[0, 1], 3)}, {f(pub[0, 2], 3)}, {f(pub[1, 2], 2)} |

(Off-diagonal entries as trimesh writes them, -∫ x y dm; the source's sign convention for its
products is not stated.) The published values are used. Both make y the long axis, but the
published I_xx and I_zz are {pub[0, 0] / inertia_u[0, 0]:.2f} and {pub[2, 2] / inertia_u[2, 2]:.2f} × the
uniform-density ones and I_yy is {pub[1, 1] / inertia_u[1, 1]:.2f} ×, and the published CoM sits
{5.0 - pub_com[1]:.3f} m from the main body's centre towards the array, against {5.0 - com_u[1]:.3f} m for
uniform density: read as a point mass at the array's centre (y = -8.6) with the rest at the body's
centre, the published CoM puts about {m_array:.0f} kg ({100 * m_array / t.mass:.0f} %) at the array,
where uniform density puts {100 * vol_array / m.volume:.1f} % of the volume. The source's mass model
is evidently not uniform over this geometry.

Material: aluminium (docs/models/targets.md#target-bodies).

## Inconsistencies found

- Real Envisat measures about 26 × 10 × 5 m in orbit, its launch mass was 8211 kg and its solar
  array is about 14 × 5 m (notes); the source's simplified model (8000 kg, a 4.9 × 7.2 m array) is
  smaller. netsim keeps the source's model, as the notes say.
- "8000 kg, uniform" in docs/models/index.md cannot hold for this geometry: uniform density gives the CoM and
  inertia in the table above, not the published ones.

{decomposition_section(t)}"""


def _legendre(l: int, m: int, x: np.ndarray) -> np.ndarray:
    """Associated Legendre function P_l^m(x), m >= 0, without the Condon-Shortley phase."""
    pmm = np.ones_like(x)
    s = np.sqrt(np.clip(1.0 - x * x, 0.0, None))
    fact = 1.0
    for _ in range(m):
        pmm = pmm * fact * s
        fact += 2.0
    if l == m:
        return pmm
    pm1 = x * (2 * m + 1) * pmm
    if l == m + 1:
        return pm1
    for ll in range(m + 2, l + 1):
        pll = (x * (2 * ll - 1) * pm1 - (ll + m - 1) * pmm) / (ll - m)
        pmm, pm1 = pm1, pll
    return pm1


def real_sh(l: int, m: int, u: np.ndarray) -> np.ndarray:
    """Orthonormal real spherical harmonic Y_lm at unit vectors u (integral of Y^2 over the sphere = 1)."""
    ct = np.clip(u[:, 2], -1.0, 1.0)
    phi = np.arctan2(u[:, 1], u[:, 0])
    am = abs(m)
    n = math.sqrt((2 * l + 1) / (4 * math.pi) * math.factorial(l - am) / math.factorial(l + am))
    p = _legendre(l, am, ct)
    if m == 0:
        return n * p
    trig = np.cos(am * phi) if m > 0 else np.sin(am * phi)
    return math.sqrt(2.0) * n * p * trig


def asteroid_bennu_like(rms: float = 0.03, slope: float = 2.0) -> Target:
    a, b, c = 12.5, 10.0, 10.0
    sphere = trimesh.creation.icosphere(subdivisions=4)
    u = sphere.vertices / np.linalg.norm(sphere.vertices, axis=1, keepdims=True)
    rng = np.random.default_rng(ASTEROID_SEED)
    coef = []
    for l in range(2, 5):
        for m in range(-l, l + 1):
            coef.append((l, m, float(rng.standard_normal()) / l**slope))
    scale = rms / math.sqrt(sum(x * x for _, _, x in coef) / (4 * math.pi))
    coef = [(l, m, x * scale) for l, m, x in coef]
    delta = np.zeros(len(u))
    for l, m, x in coef:
        delta += x * real_sh(l, m, u)
    r_ell = 1.0 / np.sqrt((u[:, 0] / a) ** 2 + (u[:, 1] / b) ** 2 + (u[:, 2] / c) ** 2)
    verts = u * (r_ell * (1.0 + delta))[:, None]
    raw = trimesh.Trimesh(vertices=verts, faces=sphere.faces, process=False)
    assert raw.is_watertight and raw.is_winding_consistent and raw.volume > 0
    # centre on the (uniform-density) centroid and turn onto the principal axes, smallest moment on x
    com = np.asarray(raw.center_mass)
    w, vec = np.linalg.eigh(np.asarray(raw.moment_inertia))
    for k in range(3):
        if vec[k, k] < 0:
            vec[:, k] = -vec[:, k]
    if np.linalg.det(vec) < 0:
        vec[:, 2] = -vec[:, 2]
    tilt = math.degrees(math.acos(np.clip((np.trace(vec) - 1) / 2, -1, 1)))
    tilt_axis = np.array([vec[2, 1] - vec[1, 2], vec[0, 2] - vec[2, 0], vec[1, 0] - vec[0, 1]])
    tilt_axis /= np.linalg.norm(tilt_axis)
    verts2 = (verts - com) @ vec
    mesh = trimesh.Trimesh(vertices=verts2, faces=sphere.faces, process=False)
    assert mesh.is_watertight and mesh.is_winding_consistent and mesh.volume > 0
    inertia_chk = np.asarray(mesh.moment_inertia)
    assert np.abs(inertia_chk - np.diag(np.diag(inertia_chk))).max() < 1e-9 * np.abs(inertia_chk).max()
    assert np.linalg.norm(mesh.center_mass) < 1e-9
    parts = [("asteroid", mesh)]
    t = Target(
        name="asteroid_bennu_like",
        title="Small Bennu-like asteroid",
        description="small Bennu-like asteroid, an irregular convex 25 x 20 x 20 m rock (seeded low-order surface noise on an ellipsoid)",
        mass=54500000.0,
        com=[0.0, 0.0, 0.0],
        inertia=[[8710000000.0, 0.0, 0.0], [0.0, 11160000000.0, 0.0], [0.0, 0.0, 11160000000.0]],
        material="rock",
        parts=parts,
        cylinder=None,
        threshold=0.1,
        max_ch_vertex=512,
        coverage_tolerance=0.15,
        readme=None,
        size="about 25 × 20 × 20 m (semi-axes 12.5 × 10 × 10 m)",
    )
    t.extra.update(
        a=a,
        b=b,
        c=c,
        rms=rms,
        coef=coef,
        delta=delta,
        com_raw=com,
        tilt=tilt,
        tilt_axis=tilt_axis,
        w_raw=w,
        rms_nodes=float(np.sqrt(np.mean(delta**2))),
    )
    t.extra["decomp_note"] = (
        "Measured with CoACD 1.0.14 and decimation on (`--check`): "
        "1 hull at every threshold (the body is strictly convex), of at most 512 vertices: hull "
        "volume 0.984 × the mesh volume, mesh vertices 6.5 cm mean, 15.2 cm max outside the hull. "
        "`max_ch_vertex` is 512 here because CoACD's decimation of the 2562-vertex hull is coarse: at "
        "netsim's 48 the hull holds 0.807 × the volume and the surface lies up to 1.65 m (mean 0.72 m) "
        "outside it; 128: 0.928 ×, 0.61 m; 256: 0.965 ×, 0.29 m. Without decimation the one hull keeps "
        "all 2562 vertices (1.000 ×, 0.3 cm)."
    )
    t.readme = readme_asteroid
    return t


def readme_asteroid(t: Target) -> str:
    e = t.extra
    m = t.mesh
    a, b, c = e["a"], e["b"], e["c"]
    rho = 1300.0
    v_ell = 4 / 3 * math.pi * a * b * c
    m_ell = rho * v_ell
    i_ell = [m_ell * (b * b + c * c) / 5, m_ell * (a * a + c * c) / 5, m_ell * (a * a + b * b) / 5]
    A, B, C = 2 * a, 2 * b, 2 * c
    v_big = 4 / 3 * math.pi * A * B * C
    m_big = rho * v_big
    i_big = [m_big * (B * B + C * C) / 5, m_big * (A * A + C * C) / 5]
    coef_rows = "\n".join(f"| {l} | {m_} | {x:+.6f} |" for l, m_, x in e["coef"])
    ext = (m.bounds[1] - m.bounds[0]) / 2
    d = e["delta"]
    hull_ratio = m.volume / m.convex_hull.volume
    _, i_u = uniform_props(m, rho * m.volume)
    return f"""# Small Bennu-like asteroid (`asteroid_bennu_like`)

The "small asteroid (Bennu-like)" of docs/models/targets.md#target-bodies, the target of scenario S10
(`docs/models/scenarios.md`): an irregular, convex rocky body about 25 × 20 × 20 m. It is
not a model of Bennu itself (about 490 m across, public OSIRIS-REx figures; its radar and
OSIRIS-REx shape models cannot be downloaded here, notes). Generated by `tools/make_targets.py`;
do not edit the files by hand.

## Body frame

Origin at the centre of the body (the centroid of the mesh's volume); x, y, z along the principal
axes of the uniform-density mesh, x the long axis (smallest moment).

## How the shape was made (netsim's choice; the notes ask for a deterministic, seeded body)

1. An icosphere, `trimesh.creation.icosphere(subdivisions=4)` ({len(m.faces)} faces, {len(m.vertices)}
   vertices); its unit vertex directions u.
2. The ellipsoid's radius along u, r_e(u) = (u_x²/a² + u_y²/b² + u_z²/c²)^(-1/2), with the semi-axes
   of docs/models/targets.md#target-bodies: a = {a}, b = {b}, c = {c} m.
3. Radial noise of low order, r(u) = r_e(u)·(1 + δ(u)), δ(u) = Σ_(l=2..4) Σ_(m=-l..l) a_lm Y_lm(u),
   with Y_lm the orthonormal real spherical harmonics (associated Legendre functions of cos θ times
   cos mφ or sin |m|φ, i.e. products of cosines and sines of the direction angles). No l = 0 or 1
   terms, so the noise neither inflates nor shifts the body to first order. a_lm =
   N(0,1)/l² from `numpy.random.default_rng({ASTEROID_SEED})`, drawn in the order l = 2..4,
   m = -l..l, then scaled together so that the RMS of δ over the sphere is {e["rms"] * 100:.0f} %
   (at the mesh vertices: {e["rms_nodes"] * 100:.2f} %; δ from {d.min() * 100:+.2f} % to
   {d.max() * 100:+.2f} %).
4. Shifted by the centroid of the noisy body ({vec3(e["com_raw"], 4)} m) and turned onto its
   principal axes (a rotation of {e["tilt"]:.2f}° about {vec3(e["tilt_axis"])}, mostly about x because the ellipsoid's y and z axes are equal and the noise picks the pair), so the CoM is at the origin and the
   uniform-density inertia is diagonal.

The coefficients (after scaling):

| l | m | a_lm |
|---|---|---|
{coef_rows}

Result:

- Half-extents along x, y, z: {ext[0]:.3f}, {ext[1]:.3f}, {ext[2]:.3f} m (the ellipsoid's 12.5, 10, 10).
- Convexity: volume / convex-hull volume = {hull_ratio:.6f} ({m.volume:.2f} / {m.convex_hull.volume:.2f} m³);
  the body is strictly convex ({len(m.convex_hull.vertices)} of its {len(m.vertices)} vertices lie on the hull).
  Low-order noise (l ≤ 4) of this size keeps it so; the "irregular" of docs/models/index.md is in the outline,
  not in concavities.
- Uniform density 1300 kg/m³ over this mesh: mass {m.volume * rho:.4g} kg, inertia diag({i_u[0, 0]:.4g},
  {i_u[1, 1]:.4g}, {i_u[2, 2]:.4g}) kg m² (plausibility only, NOT used). The noise makes I_yy and I_zz
  differ by {100 * (i_u[2, 2] / i_u[1, 1] - 1):.1f} %; the published ones are equal.

{mesh_facts(t)}
## Mass properties (`target.yaml`)

From docs/models/targets.md#target-bodies, used as published:

- mass 5.45e7 kg (written 54500000.0);
- CoM at the centre, (0, 0, 0);
- inertia diag(8.71e9, 11.16e9, 11.16e9) kg m².

Material: rock (docs/models/targets.md#target-bodies: E = 50 GPa, ν = 0.25; μ = 0.2 against the net and aluminium).

## Inconsistency found

An ellipsoid of semi-axes {a} × {b} × {c} m at ρ = 1300 kg/m³ (docs/models/targets.md#target-bodies) has volume
{v_ell:.1f} m³, mass {m_ell:.4g} kg and inertia I = diag(m(b²+c²)/5, m(a²+c²)/5, m(a²+b²)/5) =
diag({i_ell[0]:.4g}, {i_ell[1]:.4g}, {i_ell[2]:.4g}) kg m². The published mass 5.45e7 kg and inertia
diag(8.71e9, 11.16e9, 11.16e9) match semi-axes {A:.0f} × {B:.0f} × {C:.0f} m instead: mass {m_big:.4g} kg,
I_x = m(b²+c²)/5 = {i_big[0]:.4g}, I_y = I_z = m(a²+c²)/5 = {i_big[1]:.4g} kg m². The source seems to
have used the dimensions 25 × 20 × 20 m as semi-axes. netsim keeps the published shape (it fits
S10's 40 m net) and the published mass properties (scenario S10 is the source's); a config can
override them. With the published values the body is 8× as massive as its shape at 1300 kg/m³
(an implied density of {t.mass / m.volume:.0f} kg/m³ over this mesh) and its moments are 32×.

{decomposition_section(t)}"""


TARGETS = {
    "zenit2": zenit2,
    "apollo_stage": apollo_stage,
    "envisat": envisat,
    "asteroid_bennu_like": asteroid_bennu_like,
}


# ----------------------------------------------------------------------------------------------
# driver
# ----------------------------------------------------------------------------------------------


def build(name: str) -> Target:
    t = TARGETS[name]()
    t.mesh, t.gaps = assemble(t.parts)
    return t


def write(t: Target) -> dict[str, bytes]:
    folder = SCENES / t.name
    folder.mkdir(parents=True, exist_ok=True)
    files = {"visual.stl": stl_bytes(t.mesh), "target.yaml": t.yaml_text().encode(), "README.md": t.readme(t).encode()}
    for fname, data in files.items():
        (folder / fname).write_bytes(data)
    return files


def scenes_readme(targets: list[Target]) -> str:
    def mass(x: float) -> str:
        return f(x, 0) if x < 1e6 else f"{x:.3g}"

    def hulls(t: Target) -> str:
        mf = SCENES / t.name / "hulls" / "manifest.json"
        return str(len(json.loads(mf.read_text())["hulls"])) if mf.is_file() else "not decomposed yet"

    rows = "\n".join(
        f"| [`{t.name}/`]({t.name}/README.md) | {t.title} | {t.size} | {mass(t.mass)} kg | {hulls(t)} |"
        for t in targets
    )
    return f"""# Debris targets

Each folder holds a target's watertight surface mesh in its body frame (`visual.stl`, metres), its
mass properties and CoACD parameters (`target.yaml`), and a README with every number's source and
the inconsistencies found in them, and its convex decomposition (`hulls/`, written by `netsim
decompose`). All are generated by `python tools/make_targets.py` (one with `--only NAME`; `--check`
also runs CoACD once per target); do not edit them by hand. Sources:
`docs/models/targets.md`.

| folder | target | size | mass | hulls |
|---|---|---|---|---|
{rows}
"""


def netsim_coacd_defaults() -> dict:
    """The CoACD defaults netsim merges under an asset's `decomposition` block (it adds `decimate`)."""
    try:
        sys.path.insert(0, str(ROOT))
        from netsim.targets.assets import COACD_DEFAULTS

        return dict(COACD_DEFAULTS)
    except Exception:  # noqa: BLE001 - netsim not importable: its values as of this writing
        return {**DECOMP_DEFAULTS, "decimate": True}


def coacd_check(t: Target) -> dict:
    """Run CoACD once as netsim would (its defaults under the asset's block) and print what came out.

    'outside' is how far the mesh's vertices lie outside the union of the hulls (the largest plane
    violation of the nearest hull: the depth the net can sink into the visual surface).
    """
    import coacd

    coacd.set_log_level("warn")
    p = {**netsim_coacd_defaults(), **t.decomposition()}
    mesh = t.mesh
    t0 = time.perf_counter()
    parts = coacd.run_coacd(coacd.Mesh(mesh.vertices, mesh.faces), **p)
    dt = time.perf_counter() - t0
    outside = np.full(len(mesh.vertices), np.inf)
    vol = 0.0
    for v, _ in parts:
        h = trimesh.convex.convex_hull(np.asarray(v))
        vol += h.volume
        d = np.einsum("ij,ij->i", h.face_normals, h.triangles[:, 0])
        outside = np.minimum(outside, (mesh.vertices @ h.face_normals.T - d).max(axis=1))
    outside = np.clip(outside, 0.0, None)
    res = dict(
        hulls=len(parts),
        ratio=vol / mesh.volume,
        max_vertices=max(len(v) for v, _ in parts),
        outside_mean=float(outside.mean()),
        outside_max=float(outside.max()),
        seconds=dt,
    )
    print(
        f"{t.name}: CoACD threshold {p['threshold']}, max_ch_vertex {p['max_ch_vertex']}, decimate "
        f"{p.get('decimate', False)}: {res['hulls']} hulls, hull volume / mesh volume {res['ratio']:.3f}, "
        f"largest hull {res['max_vertices']} vertices, mesh vertices outside the hulls by "
        f"{res['outside_mean'] * 100:.1f} cm mean / {res['outside_max'] * 100:.1f} cm max, {dt:.1f} s",
        flush=True,
    )
    return res


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--only", choices=sorted(TARGETS), help="generate this target only")
    ap.add_argument("--check", action="store_true", help="run CoACD once per target and print hull stats")
    args = ap.parse_args(argv)
    names = [args.only] if args.only else list(TARGETS)
    built = []
    for name in names:
        t = build(name)
        files = write(t)
        print(
            f"{name}: {len(t.mesh.faces)} faces, volume {t.mesh.volume:.4f} m^3, watertight "
            f"{t.mesh.is_watertight}, visual.stl sha256 {hashlib.sha256(files['visual.stl']).hexdigest()}",
            flush=True,
        )
        built.append(t)
    if not args.only:
        (SCENES / "README.md").write_text(scenes_readme(built))
    if args.check:
        for t in built:
            coacd_check(t)
    return 0


if __name__ == "__main__":
    sys.exit(main())
