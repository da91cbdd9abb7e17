"""One scenario end to end: config -> lumped net -> scene -> engine -> runner -> log -> metrics."""
from __future__ import annotations

import json
import platform
import signal
import subprocess
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

import netsim
from netsim.config import Config, ConfigError
from netsim.config_io import dump_config
from netsim.log.mcap_sink import McapSink
from netsim.log.reader import read_log
from netsim.log.sinks import RunHeader, Sink
from netsim.metrics.summary import metrics_from_log
from netsim.net.model import LumpedNet, build_square_net
from netsim.components import components_for
from netsim.scene.builder import Scene, SceneSettings, build_scene
from netsim.sim.engine import MujocoEngine
from netsim.sim.runner import Runner, RunResult, progress_wanted


@dataclass
class RunOutput:
    result: RunResult
    metrics: dict
    out_dir: Path | None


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
        return subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True, timeout=5,
                              cwd=Path(__file__).resolve().parent).stdout.strip() or "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def run_metadata(cfg: Config) -> dict[str, str]:
    return {"netsim": netsim.__version__, "mujoco": mujoco.__version__, "numpy": np.__version__,
            "python": platform.python_version(), "engine": cfg.engine, "scenario": cfg.name,
            "seed": str(cfg.sim.seed), "git_sha": _git_sha()}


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


def simulate(cfg: Config, out_dir: str | Path | None = None, extra_sinks: tuple[Sink, ...] = (),
             progress: bool | None = None) -> RunOutput:
    """Run a scenario. With ``out_dir``: writes run.mcap, metrics.json, config.yaml (and scene.xml
    for the MuJoCo engine) there."""
    net, engine, scene_xml = make_engine(cfg)
    config_yaml = dump_config(cfg)
    sinks: list[Sink] = list(extra_sinks)
    out = Path(out_dir) if out_dir is not None else None
    if out is not None:
        out.mkdir(parents=True, exist_ok=True)
        (out / "config.yaml").write_text(config_yaml)
        if scene_xml:
            (out / "scene.xml").write_text(scene_xml)
        sinks.append(McapSink(out / "run.mcap"))
    runner = Runner(engine, net, cfg.sim.duration, cfg.output.period, sinks, divergence=cfg.sim.divergence,
                    progress=progress_wanted(cfg.output.progress) if progress is None else progress)
    header = RunHeader(config_yaml=config_yaml, scene_xml=scene_xml, topology={},
                       metadata=run_metadata(cfg))
    with sigterm_as_interrupt():
        result = runner.run(header)
    metrics: dict = {"status": result.status, "message": result.message}
    if out is not None:
        metrics.update(metrics_from_log(read_log(out / "run.mcap")))
        metrics["wall_time_s"] = result.wall_time_s
        metrics.update(engine.diagnostics())
        (out / "metrics.json").write_text(json.dumps(metrics, indent=2) + "\n")
    return RunOutput(result=result, metrics=metrics, out_dir=out)
