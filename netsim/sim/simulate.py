"""One scenario end to end: config -> lumped net -> scene -> engine -> runner -> log -> metrics."""

from __future__ import annotations

import json
import platform
import signal
import subprocess
import tempfile
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

import netsim
from netsim.components import components_for
from netsim.config import Config, ConfigError
from netsim.config_io import dump_config
from netsim.log.mcap_sink import McapSink
from netsim.log.reader import RunLog, read_log
from netsim.log.sinks import RunHeader, Sink
from netsim.metrics.summary import metrics_from_log
from netsim.net.model import LumpedNet, build_square_net
from netsim.scene.builder import Scene, SceneSettings, build_scene
from netsim.sim.engine import MujocoEngine
from netsim.sim.runner import CheckpointPlan, Runner, RunResult, progress_wanted


@dataclass
class RunOutput:
    """What :func:`simulate` returns: how the run ended, its metrics (metrics.json's keys) and its log
    (read back from run.mcap: in memory whether or not a folder was given)."""

    result: RunResult
    metrics: dict
    out_dir: Path | None
    log: RunLog | None = None


def build(cfg: Config) -> tuple[LumpedNet, Scene]:
    """The lumped net and the compiled MuJoCo scene of a config (its components from the registry)."""
    net = build_square_net(cfg)
    try:
        components = components_for(cfg, net)
    except ValueError as err:  # a config that names something the scene cannot have
        raise ConfigError(str(err)) from None
    return net, build_scene(net, SceneSettings.from_config(cfg.sim), components, model_name=cfg.name)


def _git_sha() -> str:
    try:
        return (
            subprocess.run(
                ["git", "rev-parse", "HEAD"],
                capture_output=True,
                text=True,
                timeout=5,
                cwd=Path(__file__).resolve().parent,
            ).stdout.strip()
            or "unknown"
        )
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def versions() -> dict[str, str]:
    """The versions a result depends on (recorded in every log and metrics.json; ``netsim --version``).
    A chaotic run's details differ between MuJoCo minor versions: a table says which one ran it."""
    return {
        "netsim": netsim.__version__,
        "mujoco": mujoco.__version__,
        "numpy": np.__version__,
        "python": platform.python_version(),
    }


def run_metadata(cfg: Config) -> dict[str, str]:
    return {**versions(), "engine": cfg.engine, "scenario": cfg.name, "seed": str(cfg.sim.seed), "git_sha": _git_sha()}


@contextmanager
def sigterm_as_interrupt():
    """While inside, a SIGTERM (a killed job) raises KeyboardInterrupt, as Ctrl-C does, so that the
    caller ends properly (a run closes its log, a sweep stops its workers); outside the main thread it
    does nothing."""

    def handler(signum, frame):
        raise KeyboardInterrupt

    try:
        old = signal.signal(signal.SIGTERM, handler)
    except ValueError:  # not in the main thread
        yield
        return
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, old)


def make_engine(cfg: Config):
    """(lumped net, engine, MJCF text or '' for the reference engine) of a config."""
    if cfg.engine == "reference":
        from netsim.reference.setup import reference_engine

        net = build_square_net(cfg)
        try:
            return net, reference_engine(cfg, net), ""
        except ValueError as err:  # a config the reference engine cannot run
            raise ConfigError(str(err)) from None
    net, scene = build(cfg)
    return net, MujocoEngine(scene), scene.to_xml()


def simulate(
    cfg: Config,
    out_dir: str | Path | None = None,
    extra_sinks: tuple[Sink, ...] = (),
    progress: bool | None = None,
    resume_from: str | Path | None = None,
    checkpoints: bool = True,
) -> RunOutput:
    """Run a scenario and return its metrics and log (:class:`RunOutput`). With ``out_dir``: writes
    run.mcap, metrics.json, config.yaml (and scene.xml for the MuJoCo engine) there, and the checkpoints
    the config asks for (``checkpoints=False``: none); without it, the log goes to a temporary folder that
    is removed once it has been read back into memory.
    ``resume_from``: a checkpoint, a run folder (its last checkpoint) or ``RUN_DIR@t``; the run continues
    from that state to ``cfg.sim.duration`` (netsim.sim.checkpoint); the log holds the samples from there."""
    from netsim.sim import checkpoint as ckpt_io

    ckpt = None
    if resume_from is not None:
        if cfg.engine != "mujoco":
            raise ConfigError("--from: only the MuJoCo engine writes and resumes checkpoints")
        path = ckpt_io.find(resume_from)
        ckpt = ckpt_io.load(path)
        _check_resumable(cfg, ckpt, path)
    if ckpt is None and cfg.takeover.edits_state:
        raise ConfigError("takeover: edits a resumed state; this run starts at t = 0 (run it with --from)")
    net, engine, scene_xml = make_engine(cfg)
    if ckpt is not None:
        ckpt_io.restore(engine, ckpt)
        _take_over(cfg, engine, _saved_config(ckpt, path).takeover)
        if engine.steps * cfg.sim.timestep > cfg.sim.duration + 0.5 * cfg.sim.timestep:
            raise ConfigError(
                f"sim.duration: {cfg.sim.duration:g} s ends before the checkpoint's t = {engine.time:g} s"
            )
    config_yaml = dump_config(cfg)
    sinks: list[Sink] = list(extra_sinks)
    scratch: tempfile.TemporaryDirectory[str] | None = None
    if out_dir is not None:
        out = Path(out_dir)
    else:
        scratch = tempfile.TemporaryDirectory(prefix="netsim_")
        out = Path(scratch.name)
    plan = None
    try:
        out.mkdir(parents=True, exist_ok=True)
        (out / "config.yaml").write_text(config_yaml)
        if scene_xml:
            (out / "scene.xml").write_text(scene_xml)
        sinks.append(McapSink(out / "run.mcap"))
        if checkpoints and cfg.engine == "mujoco" and scratch is None:
            plan = CheckpointPlan(
                folder=out / ckpt_io.CHECKPOINT_DIR,
                times=cfg.output.checkpoints,
                at_end=cfg.output.checkpoint_at_end,
                config_yaml=config_yaml,
            )
        runner = Runner(
            engine,
            net,
            cfg.sim.duration,
            cfg.output.period,
            sinks,
            divergence=cfg.sim.divergence,
            progress=progress_wanted(cfg.output.progress) if progress is None else progress,
            checkpoints=plan,
        )
        metadata = run_metadata(cfg)
        if ckpt is not None:
            metadata["resumed_from"] = str(path)
            metadata["resumed_at_s"] = repr(ckpt["t_s"])
        header = RunHeader(config_yaml=config_yaml, scene_xml=scene_xml, topology={}, metadata=metadata)
        result = runner.run(header)  # it handles SIGTERM itself (netsim.sim.runner.Runner.run)
        metrics: dict = {"status": result.status, "message": result.message}
        log = read_log(out / "run.mcap")
        metrics.update(metrics_from_log(log))
        metrics["wall_time_s"] = result.wall_time_s
        metrics.update(engine.diagnostics())
        if ckpt is not None:
            metrics["resumed_at_s"] = ckpt["t_s"]
        metrics.update({f"{name}_version": v for name, v in versions().items()})
        if scratch is None:
            (out / "metrics.json").write_text(json.dumps(metrics, indent=2) + "\n")
    finally:
        if scratch is not None:
            scratch.cleanup()
    return RunOutput(result=result, metrics=metrics, out_dir=None if scratch is not None else out, log=log)


#: what a resumed run may change in its config; everything else the state fixes. The orbit and the chaser's
#: propulsion add no body and start from the state they find: a captured state can be taken into orbit and
#: flown. ``takeover`` edits the state itself, and hands the winch a new controller (``takeover.winch``).
RESUMABLE_CHANGES = (
    "name",
    "description",
    "variant",
    "variants.",
    "sim.duration",
    "output.",
    "orbit.",
    "chaser.propulsion.",
    "takeover.",
    # the predictive law's options: how each step's rows are chosen, not the model's structure
    "sim.thread_reach_speed",
    "sim.thread_retries",
    "sim.thread_retry_energy",
    "sim.thread_turning_stretch",
)


def _take_over(cfg: Config, engine, applied) -> None:
    """Apply ``cfg.takeover``'s edits to a restored state (before its first step). ``applied``: the
    take-over of the run that wrote the checkpoint; an edit equal to one it made is in the state already
    (a run resumed from its own checkpoint is not spun up or handed a new winch law twice)."""
    take = cfg.takeover
    w_body = take.target_angular_velocity_body_deg_s
    if w_body is not None and w_body != applied.target_angular_velocity_body_deg_s:
        target = engine.parts.get("target")
        if target is None or not hasattr(target, "spin_about_com") or target.fixed:
            raise ConfigError("takeover.target_angular_velocity_body_deg_s: the scene has no free rigid target")
        target.spin_about_com(np.deg2rad(np.asarray(w_body, float)))
    if take.winch is not None and take.winch != applied.winch:
        winch = engine.parts.get("winch", "")  # the chaser's (a corner-mass winch has its cord's prefix)
        if winch is None or winch.host_node is not None:
            raise ConfigError("takeover.winch: the scene has no chaser winch")
        winch.take_over(take.winch.mode, take.winch.rate, take.winch.law(), take.winch.later)


def _saved_config(ckpt: dict, path: Path) -> Config:
    """The config of the run that wrote a checkpoint, or a one-line error."""
    import yaml

    try:
        return Config.model_validate(yaml.safe_load(ckpt["config_yaml"]))
    except Exception as err:  # noqa: BLE001 - a checkpoint from another schema
        raise ConfigError(f"--from {path}: its config no longer loads ({err})") from None


def _flat(d: dict, prefix: str = "") -> dict:
    out = {}
    for k, v in d.items():
        key = f"{prefix}{k}"
        if isinstance(v, dict):
            out.update(_flat(v, key + "."))
        else:
            out[key] = v
    return out


def _check_resumable(cfg: Config, ckpt: dict, path: Path) -> None:
    """A one-line error if ``cfg`` changes what the checkpoint's state fixes."""
    saved = _saved_config(ckpt, path)
    old, new = _flat(saved.model_dump(mode="json")), _flat(cfg.model_dump(mode="json"))
    changed = sorted(
        k
        for k in set(old) | set(new)
        if old.get(k) != new.get(k)
        and not any(k == p or (p.endswith(".") and k.startswith(p)) for p in RESUMABLE_CHANGES)
    )
    if changed:
        raise ConfigError(
            f"--from {path}: the config changes {', '.join(changed[:4])}"
            f"{' ...' if len(changed) > 4 else ''}, which the checkpoint's state fixes; a resumed run "
            f"may change only {', '.join(RESUMABLE_CHANGES)}"
        )
