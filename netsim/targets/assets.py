"""Target assets: the mesh, the mass properties and the material of a rigid target.

A shipped asset is a folder of ``scenes/`` holding ``visual.stl`` (watertight, metres, body frame),
``target.yaml`` (published mass properties, material, the bounding cylinder of cylinder-like stages,
CoACD parameters) and ``hulls/`` (the decomposition, netsim.targets.decompose). The user's own mesh
(OBJ/STL/PLY) gets the same treatment; its mass properties come from the config, or from the true
mesh and a density. Collision hulls never carry mass: hull volumes overstate the body's.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

#: CoACD's defaults (coacd 1.0.14's run_coacd) except decimate/max_ch_vertex (netsim bounds every hull's
#: vertex count: the narrow-phase cost), overridden by an asset's and a config's values
COACD_DEFAULTS = {
    "threshold": 0.05,
    "max_convex_hull": -1,
    "preprocess_mode": "auto",
    "preprocess_resolution": 50,
    "resolution": 2000,
    "mcts_nodes": 20,
    "mcts_iterations": 150,
    "mcts_max_depth": 3,
    "decimate": True,
    "max_ch_vertex": 48,
    "seed": 0,
    # netsim's: decompose the solid a net can reach (netsim.targets.reachable), or the mesh as drawn
    "solid": "reachable",
    "probe_radius": 0.05,
    "voxel_size": None,
    "refit_band": None,
    "convex_tolerance": None,
    "slab_threshold": None,
}
#: the keys of the decomposition block that are netsim's, not CoACD's (netsim.targets.reachable)
REACHABLE_KEYS = ("solid", "probe_radius", "voxel_size", "refit_band", "convex_tolerance", "slab_threshold")
SHIPPED = ("zenit2", "apollo_stage", "envisat", "asteroid_bennu_like")


class AssetError(ValueError):
    """A target asset or mesh that cannot be used (one line naming the field and the problem)."""


def scenes_root() -> Path:
    """The folder of shipped assets: ``scenes/`` next to the package (a source checkout), or the copy
    packaged inside it (a wheel)."""
    pkg = Path(__file__).resolve().parents[1]
    for candidate in (pkg.parent / "scenes", pkg / "_scenes"):
        if candidate.is_dir():
            return candidate
    raise AssetError("scenes/: the shipped target assets are not installed")


@dataclass(frozen=True)
class TargetAsset:
    """A rigid target in its body (mesh) frame.

    mass [kg]; com [3] centre of mass in the body frame [m]; inertia [3, 3] about the centre of mass,
    body axes [kg m^2]; material: a key of netsim.contact.materials.MATERIALS; cylinder: the bounding
    cylinder {axis, centre_m, radius_m, length_m} of a cylinder-like stage (closure metrics) or None;
    decomposition: CoACD parameters; folder: the asset folder (its shipped hulls), or None."""

    name: str
    mesh_path: Path
    mass: float
    com: np.ndarray
    inertia: np.ndarray
    material: str
    cylinder: dict | None = None
    decomposition: dict = field(default_factory=dict)
    folder: Path | None = None
    coverage_tolerance: float = 0.01  # [m] how far outside the hulls the visual surface may lie (coverage check)

    def load_mesh(self):
        return load_mesh(self.mesh_path)


def load_mesh(path: Path):
    """The mesh at ``path`` as one trimesh.Trimesh (a scene is concatenated)."""
    import trimesh

    try:
        mesh = trimesh.load(str(path), force="mesh", process=True)
    except Exception as exc:  # trimesh raises many kinds for unreadable files
        raise AssetError(f"target.mesh: cannot read {path} ({exc.__class__.__name__}: {exc})") from None
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
        raise AssetError(f"target.mesh: {path} holds no triangles")
    return mesh


def _inertia_matrix(values) -> np.ndarray:
    a = np.asarray(values, float)
    if a.shape == (6,):
        xx, yy, zz, xy, xz, yz = a
        return np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
    if a.shape == (3, 3):
        return 0.5 * (a + a.T)
    raise AssetError(f"inertia: expected 6 values (Ixx, Iyy, Izz, Ixy, Ixz, Iyz) or a 3x3 matrix, got shape {a.shape}")


def check_inertia(inertia: np.ndarray, where: str) -> None:
    """A physical inertia tensor: symmetric positive definite, principal moments obeying the triangle
    inequality (to 1e-9 relative)."""
    if not np.allclose(inertia, inertia.T, rtol=0, atol=1e-9 * np.abs(inertia).max()):
        raise AssetError(f"{where}: the inertia tensor is not symmetric")
    p = np.linalg.eigvalsh(inertia)
    if p[0] <= 0:
        raise AssetError(f"{where}: the inertia tensor is not positive definite (principal moments {p.tolist()})")
    if p[0] + p[1] < p[2] * (1 - 1e-9):
        raise AssetError(f"{where}: principal moments {p.tolist()} violate the triangle inequality I1 + I2 >= I3")


def load_asset(name_or_folder: str, base: Path | None = None) -> TargetAsset:
    """A shipped asset by name (a folder of scenes/) or any folder holding a target.yaml."""
    folder = Path(name_or_folder)
    if not (folder / "target.yaml").is_file():
        candidates = [scenes_root() / name_or_folder]
        if base is not None:
            candidates.insert(0, base / name_or_folder)
        for c in candidates:
            if (c / "target.yaml").is_file():
                folder = c
                break
        else:
            known = ", ".join(sorted(p.name for p in scenes_root().iterdir() if (p / "target.yaml").is_file()))
            raise AssetError(
                f"target.asset: no asset {name_or_folder!r} (shipped: {known}; or a folder with a target.yaml)"
            )
    meta = yaml.safe_load((folder / "target.yaml").read_text())
    where = f"{folder / 'target.yaml'}"
    try:
        inertia = _inertia_matrix(meta["inertia_kg_m2"])
        asset = TargetAsset(
            name=str(meta.get("name", folder.name)),
            mesh_path=folder / meta.get("mesh", "visual.stl"),
            mass=float(meta["mass_kg"]),
            com=np.asarray(meta["com_m"], float),
            inertia=inertia,
            material=str(meta.get("material", "aluminium")),
            cylinder=meta.get("cylinder"),
            decomposition={**COACD_DEFAULTS, **(meta.get("decomposition") or {})},
            folder=folder,
            coverage_tolerance=float(meta.get("coverage_tolerance_m", 0.01)),
        )
    except KeyError as err:
        raise AssetError(f"{where}: missing key {err.args[0]}") from None
    check_inertia(asset.inertia, where)
    return asset


def mesh_mass_properties(mesh, density: float) -> tuple[float, np.ndarray, np.ndarray]:
    """(mass [kg], centre of mass [3] [m], inertia about it [3, 3] [kg m^2]) of a uniform solid."""
    if not mesh.is_watertight:
        raise AssetError(
            "target.mesh: the mesh is not watertight, so it has no volume: give target.mass, "
            "target.centre_of_mass and target.inertia"
        )
    mesh = mesh.copy()
    mesh.density = density
    return float(mesh.mass), np.asarray(mesh.center_mass, float), np.asarray(mesh.moment_inertia, float)


def resolve_target(target) -> TargetAsset:
    """The asset of config section ``target`` (kind 'rigid') with the config's overrides applied:
    mass, centre of mass and inertia given in the config win over the asset's; a user mesh without them
    takes the true mesh's at ``density`` (or at mass / volume)."""
    import dataclasses

    if target.asset is not None:
        asset = load_asset(target.asset)
    else:
        path = Path(target.mesh)
        if not path.is_file():
            raise AssetError(f"target.mesh: no such file {path}")
        mesh = load_mesh(path)
        if target.mass is not None and target.inertia is not None and target.centre_of_mass is not None:
            mass, com, inertia = target.mass, np.asarray(target.centre_of_mass, float), _inertia_matrix(target.inertia)
        else:
            density = target.density if target.density is not None else None
            if density is None:
                if not mesh.is_watertight:
                    mesh_mass_properties(mesh, 1.0)  # raises the one-line error
                density = target.mass / float(mesh.volume)
            mass, com, inertia = mesh_mass_properties(mesh, density)
        asset = TargetAsset(
            name=path.stem,
            mesh_path=path,
            mass=mass,
            com=com,
            inertia=inertia,
            material="aluminium",
            decomposition=dict(COACD_DEFAULTS),
        )
    over: dict = {}
    if target.mass is not None and target.asset is not None:
        # a new mass without a new inertia scales the published tensor (same shape, same density pattern)
        over["mass"] = float(target.mass)
        if target.inertia is None:
            over["inertia"] = asset.inertia * (target.mass / asset.mass)
    if target.inertia is not None:
        over["inertia"] = _inertia_matrix(target.inertia)
    if target.centre_of_mass is not None:
        over["com"] = np.asarray(target.centre_of_mass, float)
    if target.material is not None:
        over["material"] = target.material
    decomp = {k: v for k, v in target.decomposition.model_dump().items() if v is not None}
    if decomp:
        over["decomposition"] = {**asset.decomposition, **decomp}
    asset = dataclasses.replace(asset, **over)
    check_inertia(asset.inertia, "target.inertia")
    return asset
