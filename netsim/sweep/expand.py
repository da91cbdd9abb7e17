"""Sweep files and their expansion into run points: a pure function, no physics.

A sweep file (``configs/sweeps/*.yaml``)::

    name: deploy_ve_theta
    base: ../deploy_5m_fine.yaml         # the base config, relative to the sweep file
    set: [sim.duration=6]                # --set overrides applied to every point
    variants: []                         # the base config's variants applied to every point
    from: runs/zenit                     # optional: every point resumes this run's state (netsim run --from)
    seed: 0                              # seeds the Monte-Carlo draws (and is each point's sim.seed base)
    samples: 0                           # Monte-Carlo draws (needed when an axis has a distribution)
    axes:                                # crossed with each other (a grid)
      - {path: ejection.corner_speed, values: [0.5, 1.0, 2.5]}
      - {path: ejection.shooting_angle_deg, range: {start: 10, stop: 70, num: 7}}
      - zip:                             # zipped: one axis whose points pair the lists
          - {path: net.corner_mass, values: [0.1, 0.5]}
          - {path: name, values: [light, heavy]}
      - {path: ejection.corner_speed, distribution: {kind: normal, mean: 2.5, std: 0.0025}}
    metrics: [mouth_area_max_ratio, effective_period_s]   # columns of the results (default: all)
    table: {title: ..., columns: [...]}  # the published table's form (netsim.sweep.table), for sweep-plot

Axis paths are

- dotted config keys (``ejection.corner_speed``);
- one element of a list-valued key, ``ejection.perturbation.corner_speed_factors[2]`` (the other
  elements keep the base config's values; several indices of one list may be swept together), or one
  field of a mapping element, ``chaser.propulsion.schedule[1].thrust`` (its other fields stay);
- ``base``: a config file (relative to the sweep file) in place of the sweep's ``base``, so one table
  can span scenarios (config x variants: the S7-S10 closures); the sweep's ``base`` is then optional;
- ``from``: the state this point resumes (as the sweep's ``from``), so one table can compare captured
  states (the lumped net's capture against the skinned net's);
- ``variants``: a base-config variant name, or a list of names, applied after the sweep's own
  ``variants`` (the S5 robustness cases are the base config's variants);
- ``label.<name>``: a results column only, no config change (names a case in a zip group);
- a derived parameter: ``derived.corner_mass_ratio`` (M_c / M, the corner masses' share of the net's
  total mass) sets ``net.corner_mass`` from the base net's mass.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from netsim.config import ConfigError
from netsim.config_io import read_yaml_file

DERIVED = ("derived.corner_mass_ratio",)
_INDEXED = re.compile(r"^(?P<path>[A-Za-z_][\w.]*)\[(?P<index>\d+)\](?:\.(?P<field>[A-Za-z_]\w*))?$")


@dataclass(frozen=True)
class Point:
    """One run of a sweep: ``params`` {axis path: value} (what the results table shows), the
    ``overrides`` that make its config, and its Monte-Carlo ``sample`` index (None on a grid)."""

    index: int
    params: dict
    overrides: tuple[str, ...]
    sample: int | None = None
    variants: tuple[str, ...] = ()
    base: Path | None = None  # this point's config, when a ``base`` axis sets it (else the sweep's)
    resume_from: str | None = None  # the state this point resumes, when a ``from`` axis sets it (else the sweep's)


@dataclass(frozen=True)
class Sweep:
    name: str
    base: Path
    overrides: tuple[str, ...]
    variants: tuple[str, ...]
    seed: int
    samples: int
    axes: list
    metrics: tuple[str, ...] | None
    source: str = "<sweep>"
    table: dict | None = None  # the declarative results table (netsim.sweep.table)
    resume_from: str | None = None  # every point resumes this state (a run folder, checkpoint or RUN_DIR@t)
    extra: dict = field(default_factory=dict)


def axis_parts(axes: list) -> list[dict]:
    """Every plain axis of a sweep, a zip group's members in place of the group, in axis order."""
    return [part for ax in axes for part in (ax.get("zip") or [ax])]


def _err(source: str, where: str, msg: str) -> ConfigError:
    return ConfigError(f"{source}: {where}: {msg}")


def load_sweep(path: str | Path) -> Sweep:
    """Read and check a sweep file (one-line ConfigError on a problem)."""
    path = Path(path)
    src = str(path)
    data = read_yaml_file(path, "sweep file", "configs/sweeps/headline_mc.yaml")
    if not isinstance(data, dict):
        raise ConfigError(f"{src}: expected a mapping (name:, base:, axes:, ...), got {type(data).__name__}")
    known = {"name", "description", "base", "set", "variants", "from", "seed", "samples", "axes", "metrics", "table"}
    scenario_sections = {"net", "sim", "target", "chaser", "winch", "tether", "closing", "ejection", "output"}
    if "axes" not in data and "base" not in data and scenario_sections & set(data):
        raise ConfigError(
            f"{src}: a scenario config, not a sweep file (a sweep file names its base: and axes:); "
            "run a scenario with `netsim run`"
        )
    for key in data:
        if key not in known:
            raise _err(src, str(key), "unknown key")
    axes = data.get("axes") or []
    if not isinstance(axes, list):
        raise _err(src, "axes", "expected a list of axes")
    for k, ax in enumerate(axes):
        check_axis(ax, src, f"axes[{k}]")
    base_axis = [p for p in axis_parts(axes) if p["path"] == "base"]
    for p in base_axis:
        if "values" not in p:
            raise _err(src, "base", "a base axis lists its configs under values")
        for v in p["values"]:
            if not (path.parent / str(v)).is_file():
                raise _err(src, "base", f"no such config {v}")
    for p in (p for p in axis_parts(axes) if p["path"] == "from"):
        if "values" not in p:
            raise _err(src, "from", "a from axis lists its states under values")
        for v in p["values"]:
            _resume_from({"from": v}, src)
    if "base" not in data and not base_axis:
        raise _err(src, "base", "a sweep needs a base config (or a base axis)")
    base_name = data["base"] if "base" in data else base_axis[0]["values"][0]
    base = (path.parent / base_name).resolve()
    if not base.is_file():
        raise _err(src, "base", f"no such config {base_name}")
    samples = int(data.get("samples", 0))
    has_dist = any("distribution" in a for a in axis_parts(axes))
    if has_dist and samples < 1:
        raise _err(src, "samples", "axes with a distribution need samples >= 1")
    metrics = tuple(data["metrics"]) if data.get("metrics") else None
    table = None
    if data.get("table") is not None:
        from netsim.sweep.table import check_table

        swept = {str(p["path"]) for p in axis_parts(axes)}
        table = check_table(data["table"], src, swept | set(metrics) if metrics else None)
    return Sweep(
        name=str(data.get("name", path.stem)),
        base=base,
        overrides=tuple(data.get("set") or ()),
        variants=tuple(data.get("variants") or ()),
        seed=int(data.get("seed", 0)),
        samples=samples,
        axes=axes,
        metrics=metrics,
        source=src,
        table=table,
        resume_from=_resume_from(data, src),
    )


def _resume_from(data: dict, src: str) -> str | None:
    """The sweep's ``from``: a run folder, checkpoint or ``RUN_DIR@t`` every point resumes (relative to the
    working directory, as ``netsim run --from``), resolved. Whether it exists is checked when the sweep runs
    (:func:`check_resume_states`): a sweep can be read and planned before its captured states are made."""
    if "from" not in data:
        return None
    value = data["from"]
    if not isinstance(value, str) or not value:
        raise _err(src, "from", "expected a run folder or checkpoint path")
    path, at, t = value.rpartition("@") if "@" in value else (value, "", "")
    return str(Path(path).resolve()) + (at + t)  # the workers' own working directory may differ (a cluster)


def check_resume_states(states, src: str) -> None:
    """Every state the points resume exists (a one-line ConfigError naming ``from`` otherwise)."""
    from netsim.sim.checkpoint import CheckpointError, find

    for value in dict.fromkeys(s for s in states if s is not None):
        try:
            find(value)
        except CheckpointError as exc:
            raise _err(src, "from", str(exc)) from None


def check_axis(ax: Any, src: str, where: str) -> None:
    if not isinstance(ax, dict):
        raise _err(src, where, "expected a mapping")
    if "zip" in ax:
        parts = ax["zip"]
        if not isinstance(parts, list) or not parts:
            raise _err(src, where + ".zip", "expected a list of axes")
        for k, p in enumerate(parts):
            check_axis(p, src, f"{where}.zip[{k}]")
        lengths = {len(_values(p, np.random.default_rng(0), 1)) for p in parts if "distribution" not in p}
        if len(lengths) > 1:
            raise _err(src, where + ".zip", f"zipped axes have different lengths {sorted(lengths)}")
        return
    if "path" not in ax:
        raise _err(src, where, "an axis needs a path")
    path = str(ax["path"])
    if "[" in path and not _INDEXED.match(path):
        raise _err(
            src,
            where + ".path",
            f"{path!r}: a list element is written key.path[index] (or "
            "key.path[index].field, one field of a mapping element)",
        )
    if path == "variants" and "values" in ax:
        for v in ax["values"]:
            names = [v] if isinstance(v, str) else v
            if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
                raise _err(src, where + ".values", f"a variants value is a name or a list of names, got {v!r}")
    kinds = [k for k in ("values", "range", "distribution") if k in ax]
    if len(kinds) != 1:
        raise _err(src, where, "an axis needs exactly one of values, range or distribution")
    if "range" in ax:
        r = ax["range"]
        if not isinstance(r, dict) or not {"start", "stop", "num"} <= set(r) or int(r["num"]) < 1:
            raise _err(src, where + ".range", "expected {start, stop, num >= 1}")
    if "distribution" in ax:
        d = ax["distribution"]
        kind = d.get("kind") if isinstance(d, dict) else None
        need = (
            {"uniform": {"low", "high"}, "normal": {"mean", "std"}, "choice": {"values"}}.get(kind)
            if isinstance(kind, str)
            else None
        )
        if need is None or not need <= set(d):
            raise _err(
                src, where + ".distribution", "expected kind uniform {low, high}, normal {mean, std} or choice {values}"
            )


def _values(ax: dict, rng: np.random.Generator, n: int) -> list:
    """The values of a plain axis; a distribution draws ``n`` (one per Monte-Carlo sample)."""
    if "values" in ax:
        return list(ax["values"])
    if "range" in ax:
        r = ax["range"]
        return [float(v) for v in np.linspace(float(r["start"]), float(r["stop"]), int(r["num"]))]
    d = ax["distribution"]
    if d["kind"] == "uniform":
        return [float(v) for v in rng.uniform(float(d["low"]), float(d["high"]), n)]
    if d["kind"] == "normal":
        return [float(v) for v in rng.normal(float(d["mean"]), float(d["std"]), n)]
    vals = list(d["values"])
    return [vals[int(i)] for i in rng.integers(0, len(vals), n)]


def expand(sweep: Sweep, corner_mass_for_ratio=None, base_values: dict | None = None) -> list[Point]:
    """Every point of the sweep, in a fixed order: the grid axes crossed (a zip group is one axis),
    then, with ``samples``, every grid point repeated per Monte-Carlo sample with the distribution
    axes drawn from one seeded generator (the same file always gives the same points).
    ``corner_mass_for_ratio(ratio) -> m_CM`` resolves ``derived.corner_mass_ratio``; ``base_values``
    (the base config, resolved, as a mapping) gives the unswept elements of an indexed list path."""
    rng = np.random.default_rng(sweep.seed)
    grid_axes, dist_axes = [], []
    for ax in sweep.axes:
        parts = ax.get("zip") or [ax]
        if any("distribution" in p for p in parts):
            dist_axes.append(parts)
        else:
            grid_axes.append(parts)
    grid_choices = []
    for parts in grid_axes:
        columns = [_values(p, rng, 0) for p in parts]
        grid_choices.append([dict(zip([p["path"] for p in parts], combo)) for combo in zip(*columns)])
    n_samples = sweep.samples if dist_axes else 0
    # sample by sample, every distribution axis once: the first k samples do not depend on
    # ``samples``, so growing a study keeps (and skips) the points already run
    draws = [{p["path"]: _values(p, rng, 1)[0] for parts in dist_axes for p in parts} for _ in range(n_samples)]
    points: list[Point] = []
    for combo in itertools.product(*grid_choices) if grid_choices else [()]:
        base_params = {k: v for d in combo for k, v in d.items()}
        for s in range(n_samples) if n_samples else [None]:
            params = dict(base_params)
            if s is not None:
                params.update(draws[s])
            variants = params.get("variants", ())
            variants = (variants,) if isinstance(variants, str) else tuple(variants)
            point_base = (Path(sweep.source).parent / params["base"]).resolve() if "base" in params else None
            point_from = _resume_from({"from": params["from"]}, sweep.source) if "from" in params else None
            points.append(
                Point(
                    index=len(points),
                    params=params,
                    sample=s,
                    variants=variants,
                    base=point_base,
                    resume_from=point_from or sweep.resume_from,
                    overrides=tuple(_overrides(params, sweep, corner_mass_for_ratio, base_values)),
                )
            )
    return points


def _base_value(base_values: dict | None, path: str, sweep: Sweep):
    node = base_values
    for part in path.split("."):
        if not isinstance(node, dict) or part not in node:
            raise ConfigError(f"{sweep.source}: {path}: not a key of the base config")
        node = node[part]
    return node


def _overrides(params: dict, sweep: Sweep, corner_mass_for_ratio, base_values: dict | None = None) -> list[str]:
    out = list(sweep.overrides)
    lists: dict[str, list] = {}  # indexed list paths, assembled element by element
    for path, value in params.items():
        m = _INDEXED.match(path)
        if m:
            base = lists.get(m["path"])
            if base is None:
                base = _base_value(base_values, m["path"], sweep)
                if not isinstance(base, (list, tuple)):
                    raise ConfigError(f"{sweep.source}: {path}: {m['path']} is not a list in the base config")
                base = lists[m["path"]] = list(base)
            k = int(m["index"])
            if k >= len(base):
                raise ConfigError(f"{sweep.source}: {path}: index {k} is beyond the list's {len(base)} elements")
            if m["field"] is None:
                base[k] = value
            elif not isinstance(base[k], dict) or m["field"] not in base[k]:
                raise ConfigError(f"{sweep.source}: {path}: element {k} of {m['path']} has no field {m['field']}")
            else:  # one field of a mapping element (a schedule phase's thrust); its other fields stay
                base[k] = {**base[k], m["field"]: value}
        elif path in ("variants", "base", "from") or path.startswith("label."):
            continue  # applied as variants / the point's config / a results column only
        elif path == "derived.corner_mass_ratio":
            if corner_mass_for_ratio is None:
                raise ConfigError(f"{sweep.source}: {path}: needs the base net to resolve")
            out.append(f"net.corner_mass={corner_mass_for_ratio(float(value))!r}")
        elif path.startswith("derived."):
            raise ConfigError(f"{sweep.source}: {path}: unknown derived parameter (known: {', '.join(DERIVED)})")
        else:
            out.append(f"{path}={json.dumps(value)}")
    out.extend(f"{path}={json.dumps(values)}" for path, values in lists.items())
    return out


def corner_mass_for_ratio_of(base_cfg):
    """m_CM [kg] for a corner-mass share M_c / M = r of the base config's net: the net proper's mass
    M_net stays; M_c = 4 m_CM (the corner threads' mass is part of the net proper's), so
    m_CM = r M_net / (4 (1 - r))."""
    from netsim.net.model import build_square_net

    probe = base_cfg.model_copy(update={"net": base_cfg.net.model_copy(update={"corner_mass": 0.0})})
    net = build_square_net(probe)
    m_net = float(net.masses.sum())

    def f(r: float) -> float:
        if not 0.0 < r < 1.0:
            raise ConfigError(f"derived.corner_mass_ratio: {r} is not in (0, 1)")
        return r * m_net / (4.0 * (1.0 - r))

    return f


def point_key(resolved_config: dict) -> str:
    """The identity of a run: SHA-256 of its resolved config as canonical JSON (the seed is in it)."""
    return hashlib.sha256(json.dumps(resolved_config, sort_keys=True, separators=(",", ":")).encode()).hexdigest()[:16]
