"""Checkpoint and resume: the whole state of a MuJoCo run at a sample time, so that a run split in two at
t continues exactly as the unsplit run did, bit for bit.

What the state is. ``mj_step`` reads only MuJoCo's integration state (qpos, qvel, act, the solver's warm
start, the applied forces, ...), but the components read more between steps and write the model as they
go:

- they read the last step's outputs: its constraint forces (a winch's tension lock, the cords' and
  threads' tensions), the last forward pass's tendon lengths and Jacobian (the take-up lock);
- they write model fields: the predictive law's tendon ranges and damping (netsim.laws.tendon_limit),
  the servo's reference, the reel segment's stiffness, the stored cable's armature and masses;
- they keep their own memory: a winch's phase, servo reference and PD error, a closure's activation
  time, the released beads, the books' running works, peak trackers.

So a checkpoint holds the whole ``MjData`` (MuJoCo's own serialisation of it, with its arena: constraint
rows and contacts), every numeric array of the ``MjModel`` with its option struct, and each component's and the
engine's *value state*: the numbers, owned arrays, immutable inputs (config sections, designs, winch
phases: a closure's activation rewrites a winch's schedule) and the plain netsim objects they hold (found
by walking their attributes, :func:`value_state`); never the views into the model and data, which the
restore fills in place, nor other components (each is captured on its own).

Resuming rebuilds the scene from the config, lets the components bind and initialise as at t = 0, then
copies all of the above over it, in place: the components hold views into the model and data, so those
arrays must stay where they are.

The file is a NumPy ``.npz`` archive read with ``allow_pickle=False``: every array under its own name, the
MjData as MuJoCo's bytes, and one JSON document for the rest (the times, the config, the sizes and the value
states, whose arrays it names). Loading one runs no code from the file: a value object is rebuilt only as
a netsim config model or frozen dataclass named in it, from its fields.
"""

from __future__ import annotations

import base64
import dataclasses
import enum
import importlib
import json
import zipfile
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

import netsim

FORMAT = 2  # 1: a pickle (refused now: loading a pickle runs whatever code it names)
CHECKPOINT_DIR = "checkpoints"
_SKIP = object()
_PLAIN = (bool, int, float, complex, str, bytes, type(None), np.generic)


class CheckpointError(ValueError):
    """A checkpoint that cannot be read or does not fit the scene it should resume."""


def checkpoint_name(t: float) -> str:
    """File name of the checkpoint at simulated time t [s] (sortable, millisecond resolution)."""
    return f"t{t:012.3f}.ckpt"


# ------------------------------------------------------------------ value state
def _is_mujoco_view(a: np.ndarray) -> bool:
    """True if ``a`` views memory that MuJoCo owns (an MjModel or MjData array, or a slice of one)."""
    base = a.base
    while isinstance(base, np.ndarray):
        base = base.base
    return base is not None


def _capture(v, roots: set[int], seen: set[int]):
    if isinstance(v, _PLAIN):
        return v
    if isinstance(v, np.ndarray):
        return _SKIP if _is_mujoco_view(v) else v.copy()
    if id(v) in roots or id(v) in seen:
        return _SKIP
    if isinstance(v, (list, tuple)):
        items = [_capture(x, roots, seen) for x in v]
        return _SKIP if any(x is _SKIP for x in items) else type(v)(items) if isinstance(v, list) else tuple(items)
    if isinstance(v, dict):
        entries = {k: _capture(x, roots, seen) for k, x in v.items()}
        return _SKIP if any(x is _SKIP for x in entries.values()) else entries
    if isinstance(v, (set, frozenset)):
        return v.copy() if all(isinstance(x, _PLAIN) for x in v) else _SKIP
    if _is_value_object(v):  # immutable inputs (a config section, a design, a winch phase): kept as they are
        return v
    if _is_plain_object(v):
        seen.add(id(v))
        return _ObjectState(_attributes(v, roots, seen))
    return _SKIP


def _is_value_object(v) -> bool:
    """A pydantic config or a frozen dataclass: an immutable value, stored as it is."""
    # (typeshed's DataclassInstance declares only __dataclass_fields__; every dataclass has __dataclass_params__)
    if hasattr(type(v), "model_fields"):
        return True
    if not dataclasses.is_dataclass(v) or isinstance(v, type):
        return False
    return bool(type(v).__dataclass_params__.frozen)  # type: ignore[attr-defined]


def _is_plain_object(v) -> bool:
    """A netsim object with mutable state of its own (a predictor, the books): not a config (pydantic),
    not a frozen design, not a function."""
    module = type(v).__module__ or ""
    if not module.startswith("netsim.") or not hasattr(v, "__dict__") or callable(v):
        return False
    return not _is_value_object(v)


@dataclasses.dataclass
class _ObjectState:
    attributes: dict


def _attributes(obj, roots: set[int], seen: set[int]) -> dict:
    out = {}
    for name, v in vars(obj).items():
        s = _capture(v, roots, seen)
        if s is not _SKIP:
            out[name] = s
    return out


def value_state(obj, roots: set[int]) -> dict:
    """The value state of ``obj`` (module docstring): attribute -> copy; ``roots`` the ids of the objects
    that are captured on their own (the engine, every component), skipped where they are referenced."""
    return _attributes(obj, roots, set())


#: attributes a restore leaves as the rebuilt scene has them: a component's config section comes from the
#: resumed run's config, which may differ from the checkpoint's only where a resume allows it
#: (netsim.sim.simulate.RESUMABLE_CHANGES), and may carry fields a newer schema added. A class adds its own
#: in ``kept_on_restore``: the attributes it sets from a resumable config key (the predictive law's reach
#: and retries), which the resumed run's config decides, not the checkpoint
_FROM_THE_CONFIG = ("cfg",)


def _restore_into(obj, state: dict, where: str) -> None:
    kept = _FROM_THE_CONFIG + tuple(getattr(type(obj), "kept_on_restore", ()))
    for name, saved in state.items():
        if name in kept:
            continue
        current = getattr(obj, name, None)
        if isinstance(saved, _ObjectState):
            if current is None or not _is_plain_object(current):
                raise CheckpointError(f"{where}.{name}: the rebuilt scene has no such object")
            _restore_into(current, saved.attributes, f"{where}.{name}")
        elif (
            isinstance(saved, np.ndarray)
            and isinstance(current, np.ndarray)
            and current.shape == saved.shape
            and current.dtype == saved.dtype
            and current.flags.writeable
        ):
            np.copyto(current, saved)  # in place: other objects may hold views of it
        else:
            setattr(obj, name, saved.copy() if isinstance(saved, np.ndarray) else saved)


# ------------------------------------------------------------------ model and data
def _model_arrays(model: mujoco.MjModel) -> dict[str, np.ndarray]:
    out = {}
    for name in dir(model):
        if name.startswith("_"):
            continue
        try:
            v = getattr(model, name)
        except Exception:  # noqa: BLE001 - some attributes are not readable as data
            continue
        if isinstance(v, np.ndarray):
            out[name] = v
    return out


def _option_values(model: mujoco.MjModel) -> dict:
    out = {}
    for name in dir(model.opt):
        if name.startswith("_"):
            continue
        v = getattr(model.opt, name)
        if isinstance(v, (int, float, np.ndarray)):
            out[name] = np.array(v, copy=True) if isinstance(v, np.ndarray) else v
    return out


def _sizes(model: mujoco.MjModel) -> dict[str, int]:
    return {
        k: int(getattr(model, k))
        for k in ("nq", "nv", "nu", "na", "nbody", "njnt", "ngeom", "nsite", "ntendon", "neq", "nmesh", "nflex")
    }


def _serialised_data(engine) -> bytes:
    """The engine's MjData in MuJoCo's own serialisation, with the model as compiled (engine.compiled_model):
    the data's arrays and arena are the run's; the model's run-time fields travel in the checkpoint's ``model``."""
    carrier = mujoco.MjData(engine.compiled_model)
    mujoco.mj_copyData(carrier, engine.compiled_model, engine.data)
    return carrier.__getstate__()


def _deserialised_data(blob: bytes) -> mujoco.MjData:
    data = mujoco.MjData.__new__(mujoco.MjData)
    data.__setstate__(blob)
    return data


# ------------------------------------------------------------------ the file: arrays in npz, the rest in JSON
def _class_path(cls: type) -> str:
    """``module:name`` of a value class, by the shortest package that exports it (``netsim.config:NetConfig``,
    not the section module it lives in), so that a checkpoint survives a module being split or moved."""
    import sys

    module = cls.__module__
    parts = module.split(".")
    for k in range(1, len(parts)):
        candidate = ".".join(parts[:k])
        package = sys.modules.get(candidate)
        if package is not None and "." not in cls.__qualname__ and getattr(package, cls.__qualname__, None) is cls:
            module = candidate
            break
    return f"{module}:{cls.__qualname__}"


def _netsim_class(path: str, where: str) -> type[Any]:
    """The netsim class a checkpoint names (a config model, a frozen dataclass or an enum), and nothing else."""
    module, _, name = path.partition(":")
    if not (module == "netsim" or module.startswith("netsim.")) or not name:
        raise CheckpointError(f"{where}: names {path!r}, not a netsim value class")
    try:
        obj: object = importlib.import_module(module)
        for part in name.split("."):
            obj = getattr(obj, part)
    except (ImportError, AttributeError):
        raise CheckpointError(f"{where}: names {path!r}, which this netsim does not have") from None
    if not isinstance(obj, type) or not (
        hasattr(obj, "model_fields") or dataclasses.is_dataclass(obj) or issubclass(obj, enum.Enum)
    ):
        raise CheckpointError(f"{where}: names {path!r}, not a netsim value class")
    return obj


def _encode(v, arrays: dict[str, np.ndarray], where: str):
    """``v`` as JSON, its arrays moved into ``arrays`` under generated names."""
    if v is None or isinstance(v, bool):
        return v
    if isinstance(v, enum.Enum):
        return {"__enum__": _class_path(type(v)), "value": _encode(v.value, arrays, where)}
    if isinstance(v, np.ndarray) or isinstance(v, np.generic):  # before float: np.float64 is a float
        a = np.asarray(v)
        if a.dtype.hasobject:
            raise CheckpointError(f"{where}: an object array cannot be stored")
        key = f"value_{len(arrays)}"
        arrays[key] = a
        return {"__array__": key, "scalar": isinstance(v, np.generic)}
    if isinstance(v, (str, int, float)):
        return v
    if isinstance(v, complex):
        return {"__complex__": [v.real, v.imag]}
    if isinstance(v, bytes):
        return {"__bytes__": base64.b64encode(v).decode("ascii")}
    if isinstance(v, Path):
        return {"__path__": str(v)}
    if isinstance(v, list):
        return [_encode(x, arrays, f"{where}[{k}]") for k, x in enumerate(v)]
    if isinstance(v, tuple):
        return {"__tuple__": [_encode(x, arrays, f"{where}[{k}]") for k, x in enumerate(v)]}
    if isinstance(v, (set, frozenset)):
        return {"__set__": [_encode(x, arrays, where) for x in sorted(v, key=repr)], "frozen": isinstance(v, frozenset)}
    if isinstance(v, dict):
        return {"__dict__": [[_encode(k, arrays, where), _encode(x, arrays, f"{where}[{k!r}]")] for k, x in v.items()]}
    if isinstance(v, _ObjectState):
        return {"__object__": {k: _encode(x, arrays, f"{where}.{k}") for k, x in v.attributes.items()}}
    if hasattr(type(v), "model_fields"):  # a pydantic config section
        return {"__config__": _class_path(type(v)), "fields": v.model_dump(mode="json")}
    if dataclasses.is_dataclass(v) and not isinstance(v, type):
        # every attribute, not only the declared fields: a frozen design may cache what it derives
        attrs = vars(v) if hasattr(v, "__dict__") else {f.name: getattr(v, f.name) for f in dataclasses.fields(v)}
        return {
            "__dataclass__": _class_path(type(v)),
            "fields": {k: _encode(x, arrays, f"{where}.{k}") for k, x in attrs.items()},
        }
    raise CheckpointError(f"{where}: a {type(v).__name__} cannot be stored in a checkpoint")


def _decode(v, arrays, where: str):
    if isinstance(v, list):
        return [_decode(x, arrays, where) for x in v]
    if not isinstance(v, dict):
        return v
    if "__array__" in v:
        a = np.array(arrays[v["__array__"]])
        return a[()] if v.get("scalar") else a
    if "__complex__" in v:
        return complex(*v["__complex__"])
    if "__bytes__" in v:
        return base64.b64decode(v["__bytes__"])
    if "__path__" in v:
        return Path(v["__path__"])
    if "__tuple__" in v:
        return tuple(_decode(x, arrays, where) for x in v["__tuple__"])
    if "__set__" in v:
        items = [_decode(x, arrays, where) for x in v["__set__"]]
        return frozenset(items) if v.get("frozen") else set(items)
    if "__dict__" in v:
        return {_decode(k, arrays, where): _decode(x, arrays, where) for k, x in v["__dict__"]}
    if "__object__" in v:
        return _ObjectState({k: _decode(x, arrays, f"{where}.{k}") for k, x in v["__object__"].items()})
    if "__enum__" in v:
        return _netsim_class(v["__enum__"], where)(_decode(v["value"], arrays, where))
    if "__config__" in v:
        return _netsim_class(v["__config__"], where).model_validate(v["fields"])
    if "__dataclass__" in v:
        cls: Any = _netsim_class(v["__dataclass__"], where)  # (Any: mypy reads cls.__new__ as type.__new__)
        obj = cls.__new__(cls)  # the fields as saved, without running __init__ or __post_init__ again
        for name, x in v["fields"].items():
            object.__setattr__(obj, name, _decode(x, arrays, f"{where}.{name}"))
        return obj
    raise CheckpointError(f"{where}: an entry of unknown kind ({sorted(v)[:3]})")


# ------------------------------------------------------------------ save / load
def capture(engine, config_yaml: str) -> dict:
    """The checkpoint of a MuJoCo engine now (a dict, see :func:`save`)."""
    components = list(engine.parts)
    roots = {id(engine), *(id(c) for c in components)}
    return {
        "format": FORMAT,
        "netsim": netsim.__version__,
        "mujoco": mujoco.__version__,
        "t_s": float(engine.time),
        "steps": int(engine.steps),
        "config_yaml": config_yaml,
        "sizes": _sizes(engine.model),
        "model": {k: v.copy() for k, v in _model_arrays(engine.model).items()},
        "opt": _option_values(engine.model),
        "data": _serialised_data(engine),
        "engine": value_state(engine, roots),
        "components": {f"{c.kind}/{c.prefix}": value_state(c, roots) for c in components},
    }


def save(path: str | Path, checkpoint: dict) -> Path:
    """Write ``checkpoint`` atomically (a killed write leaves the previous file, never half of one)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    arrays: dict[str, np.ndarray] = {}
    meta = {k: v for k, v in checkpoint.items() if k not in ("model", "data", "engine", "components", "opt")}
    meta["opt"] = _encode(checkpoint["opt"], arrays, "opt")
    meta["engine"] = _encode(checkpoint["engine"], arrays, "engine")
    meta["components"] = {k: _encode(v, arrays, k) for k, v in checkpoint["components"].items()}
    meta["model_fields"] = sorted(checkpoint["model"])
    entries = {f"model_{k}": v for k, v in checkpoint["model"].items()}
    entries.update(arrays)
    entries["mjdata"] = np.frombuffer(checkpoint["data"], dtype=np.uint8)
    entries["meta"] = np.frombuffer(json.dumps(meta).encode("utf-8"), dtype=np.uint8)
    tmp = path.with_suffix(path.suffix + ".tmp")
    with open(tmp, "wb") as f:
        np.savez(f, **entries)
    tmp.replace(path)
    return path


def load(path: str | Path) -> dict:
    """Read a checkpoint (no code in the file runs: module docstring); one-line CheckpointError otherwise."""
    path = Path(path)
    try:
        with np.load(path, allow_pickle=False) as z:
            if "meta" not in z.files or "mjdata" not in z.files:
                raise CheckpointError(f"{path}: not a netsim checkpoint of format {FORMAT}")
            meta = json.loads(z["meta"].tobytes().decode("utf-8"))
            arrays = {k: z[k] for k in z.files}
    except CheckpointError:
        raise
    except (OSError, ValueError, zipfile.BadZipFile, UnicodeDecodeError, KeyError, EOFError) as err:
        old = _is_pickle(path)
        raise CheckpointError(
            f"{path}: "
            + (
                "a checkpoint of the old pickle format, which netsim no longer loads "
                "(it would run the code it names): run the scenario again"
                if old
                else f"not a readable checkpoint ({err})"
            )
        ) from None
    if not isinstance(meta, dict) or meta.get("format") != FORMAT:
        raise CheckpointError(f"{path}: not a netsim checkpoint of format {FORMAT}")
    if meta.get("mujoco") != mujoco.__version__:
        raise CheckpointError(
            f"{path}: written by MuJoCo {meta.get('mujoco')}, this is MuJoCo {mujoco.__version__}: "
            "its data does not carry over between versions"
        )
    ckpt = {k: v for k, v in meta.items() if k not in ("model_fields", "opt", "engine", "components")}
    ckpt["model"] = {k: arrays[f"model_{k}"] for k in meta["model_fields"]}
    ckpt["opt"] = _decode(meta["opt"], arrays, "opt")
    ckpt["engine"] = _decode(meta["engine"], arrays, "engine")
    ckpt["components"] = {k: _decode(v, arrays, k) for k, v in meta["components"].items()}
    ckpt["data"] = arrays["mjdata"].tobytes()
    return ckpt


def _is_pickle(path: Path) -> bool:
    try:
        with open(path, "rb") as f:
            return f.read(2) == b"\x80\x05"
    except OSError:
        return False


def find(source: str | Path) -> Path:
    """The checkpoint ``source`` names: a file, a run folder (its last checkpoint) or ``RUN_DIR@t`` (the
    one at simulated time t [s])."""
    text = str(source)
    at = None
    if "@" in text:
        text, _, t = text.rpartition("@")
        try:
            at = float(t)
        except ValueError:
            raise CheckpointError(f"--from {source}: '{t}' after @ is not a time in seconds") from None
    p = Path(text)
    if p.is_file():
        return p
    folder = p / CHECKPOINT_DIR
    files = sorted(folder.glob("*.ckpt")) if folder.is_dir() else []
    if not files:
        raise CheckpointError(f"--from {source}: no checkpoints in {folder}")
    if at is None:
        return files[-1]
    wanted = folder / checkpoint_name(at)
    if not wanted.is_file():
        have = ", ".join(f.stem[1:].lstrip("0") or "0" for f in files)
        raise CheckpointError(f"--from {source}: no checkpoint at t = {at:g} s (there are: {have})")
    return wanted


def restore(engine, ckpt: dict) -> None:
    """Put a checkpoint's state into a freshly built engine of the same scene, in place."""
    m, d = engine.model, engine.data
    sizes = _sizes(m)
    if sizes != ckpt["sizes"]:
        diff = ", ".join(f"{k} {ckpt['sizes'][k]} -> {v}" for k, v in sizes.items() if ckpt["sizes"][k] != v)
        raise CheckpointError(f"the config builds another scene than the checkpoint's ({diff}): the state fixes it")
    arrays = _model_arrays(m)
    for name, saved in ckpt["model"].items():
        current = arrays.get(name)
        if current is None or current.shape != saved.shape:
            raise CheckpointError(
                f"model field {name}: {saved.shape} in the checkpoint, "
                f"{None if current is None else current.shape} in the scene"
            )
        if current.flags.writeable:
            np.copyto(current, saved)
    for name, v in ckpt["opt"].items():
        if isinstance(v, np.ndarray):
            np.copyto(getattr(m.opt, name), v)
        else:
            setattr(m.opt, name, v)
    src = _deserialised_data(ckpt["data"])
    mujoco.mj_copyData(d, m, src)
    components = {f"{c.kind}/{c.prefix}": c for c in engine.parts}
    lost = sorted(set(ckpt["components"]) - set(components))
    if lost:
        raise CheckpointError(
            f"the scene lacks the checkpoint's components {', '.join(lost)}: their state would be lost"
        )
    # a component the checkpoint does not have (the orbit field: no body, no state of its own) starts as
    # initialised; one that added bodies or tendons has already been refused by the sizes above
    for key, state in ckpt["components"].items():
        _restore_into(components[key], state, key)
    for key in sorted(set(components) - set(ckpt["components"])):
        components[key].join_at(engine)  # it starts now (a propulsion schedule's clock is the run's)
    _restore_into(engine, ckpt["engine"], "engine")
    engine.after_restore()
