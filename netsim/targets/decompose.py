"""Convex decomposition of a target mesh with CoACD, cached on disk.

MuJoCo collides a mesh geom as its convex hull, so a concave target (an open tube, a nozzle, a
spacecraft with booms) is split into convex pieces, each its own mesh geom on the target's body.

Cache: the key is the SHA-256 of the mesh file's bytes (or, for a mesh made in memory, of its vertex and
face arrays), the canonical JSON of the CoACD parameters and the CoACD version. The file's bytes, not
the arrays a mesh loader makes of them, so the key does not change with the loader's version. A shipped asset keeps its hulls in ``scenes/<name>/hulls/``
(``manifest.json`` + one STL per hull); any other mesh, or an asset with other parameters, is cached
under ``$NETSIM_CACHE_DIR/hulls/<key>/`` (default ``~/.cache/netsim``). A hit costs milliseconds;
a miss runs CoACD (seconds to minutes).

Coverage check, recorded in the manifest: the hulls' total volume over the mesh's (hulls overstate
the body: mass properties never come from them), and the fraction of points sampled on the mesh
surface (area-weighted) that lie inside the union of the hulls within ``COVERAGE_TOLERANCE_M``.
"""

from __future__ import annotations

import hashlib
import json
import os
import time
from dataclasses import dataclass
from pathlib import Path
from typing import cast

import numpy as np

from netsim.targets.convex import hull_halfspaces, run_coacd

COVERAGE_TOLERANCE_M = 0.01  # default: a surface point is covered if at most this far outside every hull
COVERAGE_SAMPLES = 20000
COVERAGE_SEED = 7


@dataclass(frozen=True)
class HullSet:
    """The convex pieces of a mesh: ``hulls`` as (vertices [V, 3] [m], faces [F, 3]) in the mesh frame,
    and the manifest (key, parameters, versions, coverage)."""

    hulls: list
    manifest: dict
    folder: Path


def coacd_version() -> str:
    from importlib.metadata import version

    return version("coacd")


def mesh_bytes(mesh) -> bytes:
    """The bytes that identify a mesh made in memory: its vertex and face arrays."""
    return (
        np.ascontiguousarray(mesh.vertices, dtype="<f8").tobytes()
        + np.ascontiguousarray(mesh.faces, dtype="<i8").tobytes()
    )


def split_params(params: dict) -> tuple[dict, dict | None]:
    """(CoACD's parameters, netsim.targets.reachable's or None for the mesh as drawn) of a
    decomposition block."""
    from netsim.targets.assets import COACD_DEFAULTS, REACHABLE_KEYS

    coacd = {k: v for k, v in params.items() if k not in REACHABLE_KEYS}
    if params.get("solid", COACD_DEFAULTS["solid"]) == "mesh":
        return coacd, None
    # netsim's defaults where a block leaves a key out (an asset's block has them all, merged at load)
    return coacd, {k: params[k] if params.get(k) is not None else COACD_DEFAULTS[k] for k in REACHABLE_KEYS}


def cache_key(source: bytes, params: dict) -> str:
    """SHA-256 of the mesh's identifying bytes (its file, or :func:`mesh_bytes`), the parameters and
    the CoACD version. The mesh as drawn (solid 'mesh') is keyed by CoACD's parameters alone, as it was
    before the reachable solid existed, so its shipped hulls stay current."""
    coacd, reach = split_params(params)
    h = hashlib.sha256()
    h.update(source)
    h.update(json.dumps(coacd if reach is None else {**coacd, **reach}, sort_keys=True).encode())
    h.update(coacd_version().encode())
    return h.hexdigest()


def cache_dir() -> Path:
    return Path(os.environ.get("NETSIM_CACHE_DIR", Path.home() / ".cache" / "netsim")) / "hulls"


def _read(folder: Path, key: str) -> HullSet | None:
    import trimesh

    mf = folder / "manifest.json"
    if not mf.is_file():
        return None
    manifest = json.loads(mf.read_text())
    if manifest.get("key") != key:
        return None
    hulls = []
    for name in manifest["hulls"]:
        # merge the STL's per-face vertices; (trimesh types load() as any Geometry: force="mesh" gives a Trimesh)
        m = cast(trimesh.Trimesh, trimesh.load(str(folder / name), force="mesh", process=True))
        hulls.append((np.asarray(m.vertices, float), np.asarray(m.faces, np.int64)))
    return HullSet(hulls, manifest, folder)


def coverage(mesh, hulls: list, tolerance: float = COVERAGE_TOLERANCE_M, exterior_probe: float | None = None) -> dict:
    """Volume ratio and surface coverage of ``hulls`` over ``mesh`` (see the module docstring).

    ``exterior_probe`` [m]: the coverage of the surface a probe of that radius reaches from outside
    (netsim.targets.reachable) instead of the whole surface: a filled cavity's walls are inside the
    hulls' solid, not on it. Also reported: the hulls' count, their longest extent [m] and the seam
    faces left between hulls (netsim.targets.seams.seam_faces)."""
    import trimesh

    pts, face = trimesh.sample.sample_surface(mesh, COVERAGE_SAMPLES, seed=COVERAGE_SEED)  # area-weighted
    keep = np.ones(len(pts), bool)
    if exterior_probe is not None:
        from netsim.targets.reachable import ReachableGrid, exterior_mask

        grid = ReachableGrid(mesh, exterior_probe, float(np.max(mesh.extents)) / 192)
        keep = exterior_mask(mesh, pts, face, grid)
    pts = pts[keep]
    outside = np.full(len(pts), np.inf)
    hull_volume = 0.0
    longest = 0.0
    for v, _f in hulls:
        eq = hull_halfspaces(v)
        outside = np.minimum(outside, (pts @ eq[:, :3].T + eq[:, 3]).max(axis=1))
        hull_volume += float(trimesh.convex.convex_hull(v).volume)
        longest = max(longest, float(np.max(np.linalg.norm(v[:, None] - v[None], axis=-1))))
    covered = outside <= tolerance
    from netsim.targets.seams import seam_faces

    seams = sum(len(x) for x in seam_faces([np.asarray(v, float) for v, _ in hulls]))
    return {
        "mesh_volume_m3": float(mesh.volume),
        "hull_volume_m3": hull_volume,
        "volume_ratio": hull_volume / float(mesh.volume) if mesh.volume > 0 else None,
        "surface": "exterior" if exterior_probe is not None else "whole",
        "surface_samples": int(len(pts)),
        "surface_covered_fraction": float(covered.mean()),
        "largest_gap_m": float(max(outside.max(), 0.0)),
        "tolerance_m": float(tolerance),
        "hull_count": len(hulls),
        "longest_hull_m": longest,
        "seam_faces": int(seams),
    }


def decompose(
    mesh,
    params: dict,
    shipped_folder: Path | None = None,
    write_to: Path | None = None,
    tolerance: float = COVERAGE_TOLERANCE_M,
    source: bytes | None = None,
) -> HullSet:
    """The hulls of ``mesh`` for CoACD ``params``: from ``shipped_folder`` if its manifest matches, else
    from the cache, else computed; stored in ``write_to`` (default the cache) when not already there.
    ``tolerance``: the coverage check's [m]; ``source``: the bytes of the file the mesh was read from
    (the cache key; default the mesh's arrays)."""
    import trimesh

    key = cache_key(source if source is not None else mesh_bytes(mesh), params)
    hulls, seconds, solid_report = None, None, None
    for folder in ([shipped_folder] if shipped_folder is not None else []) + [cache_dir() / key]:
        hit = _read(folder, key)
        if hit is not None:
            if write_to is None or folder == write_to:
                return hit
            hulls, seconds = hit.hulls, hit.manifest.get("coacd_seconds")
            solid_report = hit.manifest.get("reachable_solid")
            break
    if hulls is None:
        import sys

        print(
            f"netsim: convex-decomposing the target mesh with CoACD (once; cached under {write_to or cache_dir()})",
            file=sys.stderr,
            flush=True,
        )
        t0 = time.perf_counter()
        coacd, reach = split_params(params)
        if reach is None:
            hulls = run_coacd(mesh, coacd)
        else:
            from netsim.targets.reachable import reachable_hulls

            hulls, solid_report = reachable_hulls(mesh, reach, coacd)
        seconds = round(time.perf_counter() - t0, 2)
    out = write_to if write_to is not None else cache_dir() / key
    out.mkdir(parents=True, exist_ok=True)
    for old in out.glob("hull_*.stl"):
        old.unlink()
    names = []
    for k, (v, f) in enumerate(hulls):
        name = f"hull_{k:03d}.stl"
        trimesh.Trimesh(v, f, process=False).export(str(out / name))
        names.append(name)
    manifest = {
        "key": key,
        "coacd_version": coacd_version(),
        "parameters": params,
        "hulls": names,
        "hull_vertices": [int(len(v)) for v, _ in hulls],
        "coacd_seconds": seconds,
        "coverage": coverage(mesh, hulls, tolerance, exterior_probe=exterior_probe(params)),
    }
    if solid_report is not None:
        manifest["reachable_solid"] = solid_report
    (out / "manifest.json").write_text(json.dumps(manifest, indent=2) + "\n")
    return HullSet(hulls, manifest, out)


def exterior_probe(params: dict) -> float | None:
    """The probe radius the coverage check explores the outside with [m], or None for the whole surface
    (the mesh as drawn)."""
    _, reach = split_params(params)
    return None if reach is None else float(reach["probe_radius"])


def shipped_folder(asset) -> Path | None:
    """Where an asset keeps the hulls of its decomposition block: ``hulls/`` for the reachable solid,
    ``hulls_mesh/`` for the mesh as drawn."""
    if asset.folder is None:
        return None
    _, reach = split_params(asset.decomposition)
    return asset.folder / ("hulls" if reach is not None else "hulls_mesh")


def asset_hulls(asset, write_shipped: bool = False) -> HullSet:
    """The hulls of a :class:`~netsim.targets.assets.TargetAsset` (``write_shipped``: store a fresh
    decomposition in the asset's own ``hulls/`` folder, as ``netsim decompose`` does)."""
    mesh = asset.load_mesh()
    shipped = shipped_folder(asset)
    return decompose(
        mesh,
        dict(asset.decomposition),
        shipped_folder=shipped,
        write_to=shipped if write_shipped else None,
        tolerance=asset.coverage_tolerance,
        source=Path(asset.mesh_path).read_bytes(),
    )
