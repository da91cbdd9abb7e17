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
import yaml

import netsim
from netsim.config import Config, ConfigError, dump_config
from netsim.log.mcap_sink import McapSink, topology_record
from netsim.log.reader import RunLog, read_log
from netsim.log.sinks import RunHeader, Sink
from netsim.metrics.deployment import deployment_metrics
from netsim.metrics.energy import kinetic_energy, linear_momentum
from netsim.net.model import LumpedNet, build_square_net
from netsim.net.topology import SquareNetTopology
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
        from netsim.reference.engine import ReferenceEngine

        if cfg.tether.enabled:
            raise ConfigError("engine: the reference engine has no tether model yet; use engine: mujoco")
        if cfg.target.kind == "rigid":
            raise ConfigError("engine: the reference engine knows only the analytic cylinder target; a rigid "
                              "(mesh) target needs engine: mujoco")
        net = build_square_net(cfg)
        r = cfg.reference
        contacts = reference_contacts(cfg, net)
        if contacts is not None and r.method in ("Radau", "BDF", "LSODA"):
            raise ConfigError(f"reference.method: {r.method} has no contact Jacobian; use DOP853, RK45 or RK23 with a target")
        engine = ReferenceEngine(net, timestep=r.hook_interval or cfg.output.period, rtol=r.rtol, atol=r.atol,
                                 method=r.method, gravity=cfg.sim.gravity, contacts=contacts, compiled=r.compiled)
        return net, engine, ""
    net, scene = build(cfg)
    return net, MujocoEngine(scene), scene.to_xml()


def target_geometry(cfg: Config):
    """The target's contact geometry for the reference engine, or None."""
    if cfg.target.kind == "cylinder":
        from netsim.contact.geometry import Cylinder

        return Cylinder(tuple(cfg.target.centre), cfg.target.radius, cfg.target.height)
    return None


def reference_contacts(cfg: Config, net: LumpedNet):
    """The reference engine's contact model of a config (None without a target)."""
    cyl = target_geometry(cfg)
    if cyl is None:
        return None
    from netsim.contact.materials import target_surface
    from netsim.contact.pairs import node_pairs, target_pairs
    from netsim.reference.contacts import NetContacts

    c = cfg.contact
    return NetContacts(cyl, target_pairs(net, c, target_surface(c, cfg.target), cfg.net.young_modulus),
                       node_pairs(net, c, cfg.net.young_modulus) if c.node_node else None,
                       c.normal_model, c.friction, c.bristle_stiffness, c.bristle_damping, c.stick_velocity)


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
    topology = topology_record(net)
    parts = getattr(engine, "parts", None)
    if parts is not None:  # what each component records of itself (tether shapes, masses, the target)
        for kind in ("tether", "target"):
            c = parts.get(kind)
            if c is not None:
                topology[kind] = c.topology()
        if parts.get("tether") is not None:
            for kind in ("chaser", "winch"):
                topology["tether"].update(parts.get(kind, "").topology())
        cords = [c for c in parts if c.kind == "cord"]
        if cords:
            topology["cords"] = [{"name": c.prefix or "cord", **c.topology()} for c in cords]
            topology["closing_winches"] = [w.prefix for w in parts if w.kind == "winch" and w.host_node is not None]
        if parts.get("closing") is not None:
            topology["closing"] = parts.get("closing").topology()
    elif cfg.target.kind != "none":
        topology["target"] = {"kind": cfg.target.kind, "centre_m": list(cfg.target.centre),
                              "radius_m": cfg.target.radius, "height_m": cfg.target.height}
    header = RunHeader(config_yaml=config_yaml, scene_xml=scene_xml, topology=topology,
                       metadata=run_metadata(cfg))
    with sigterm_as_interrupt():
        result = runner.run(header)
    metrics: dict = {"status": result.status, "message": result.message}
    if out is not None:
        metrics.update(metrics_from_log(read_log(out / "run.mcap")))
        metrics["wall_time_s"] = result.wall_time_s
        metrics["mujoco_warnings"] = engine.warning_count()
        if engine.name == "reference":
            metrics["reference_accepted_steps"] = engine.accepted_steps
            metrics["reference_switch_events"] = engine.switch_events
            if engine.contacts is not None:
                # contacts whose Zeno stick/slip chatter was regularised (netsim.reference.contacts)
                metrics["friction_regularised"] = engine.contacts.regularised
        (out / "metrics.json").write_text(json.dumps(metrics, indent=2) + "\n")
    return RunOutput(result=result, metrics=metrics, out_dir=out)


def metrics_from_log(log: RunLog) -> dict:
    """Deployment metrics of a logged run (needs at least two samples)."""
    if len(log.t) < 2:
        return {"samples": len(log.t)}
    cfg = yaml.safe_load(log.config_yaml) if log.config_yaml else {}
    gravity = (cfg.get("sim") or {}).get("gravity", [0.0, 0.0, 0.0])
    topo = SquareNetTopology(log.nodes_per_side)
    mesh_length = float(log.rest_length[0])  # thread 1 = (1, 2) is an inner thread
    m = deployment_metrics(log.t, log.pos, log.vel, log.masses, topo, mesh_length, log.scalars,
                           gravity_free=not any(gravity))
    m["samples"] = len(log.t)
    m["max_tension_N"] = float(np.max(log.scalars["peak_tension_since_last_N"]))
    if log.tether:
        m.update(tether_metrics(log))
    if log.contact:
        from netsim.metrics.capture import capture_metrics

        m.update(capture_metrics(log))
        # a target takes momentum out of the net: the net's own free-flight checks do not apply (with a
        # tether, tether_metrics already booked the whole system: every body, the target's included)
        m["centroid_bound_violation_m_s"] = None
        if not log.tether:
            m["momentum_drift_rel"] = None
        if log.target and not log.tether and not log.topology["target"].get("fixed", True):
            m.update(free_target_books(log))  # net + free target: a closed system again
    m["log_truncated"] = log.truncated
    return m


def free_target_books(log: RunLog) -> dict:
    """Momentum and work-energy books of the net with a free target and no tether (a closed system):
    p = sum m v of the nodes + m_T v_T; KE of the nodes + the target's (m v^2 + w . L)/2 against the
    initial KE plus the work of all constraint forces (threads and contacts). Relative to the net's
    initial momentum scale and kinetic energy (the target's own would dilute the error)."""
    tr = log.target
    n = min(len(log.t), len(tr["t_s"]))
    m_T = float(log.topology["target"]["mass_kg"])
    v_T = np.stack([tr["vx_m_s"], tr["vy_m_s"], tr["vz_m_s"]], axis=1)[:n]
    w_T = np.stack([tr["wx_rad_s"], tr["wy_rad_s"], tr["wz_rad_s"]], axis=1)[:n]
    L_T = np.stack([tr["Lx_Nms"], tr["Ly_Nms"], tr["Lz_Nms"]], axis=1)[:n]
    masses = log.masses
    p = linear_momentum(masses, log.vel[:n]) + m_T * v_T
    ke_net = kinetic_energy(masses, log.vel[:n])
    ke = ke_net + 0.5 * m_T * np.sum(v_T**2, axis=1) + 0.5 * np.sum(w_T * L_T, axis=1)
    work = (log.scalars["thread_work_J"] + log.scalars["external_work_J"])[:n]
    p_scale = float(np.sum(masses * np.linalg.norm(log.vel[0], axis=1)))
    return {"momentum_drift_rel": float(np.linalg.norm(p - p[0], axis=1).max() / p_scale),
            "energy_balance_rel_error": float(np.abs(ke - ke[0] - work).max() / ke_net[0]),
            "target_angular_momentum_drift_rel": float(np.linalg.norm(L_T - L_T[0], axis=1).max()
                                                       / max(np.linalg.norm(L_T[0]), 1e-300))}


def _rise_at_events(energy: np.ndarray, released: np.ndarray) -> float:
    """Largest rise of ``energy`` [T] over the sample intervals in which the released-bead count
    changed, relative to energy[0] (0 if no bead moved)."""
    changed = np.flatnonzero(np.diff(released) != 0)
    if changed.size == 0:
        return 0.0
    return float(max(0.0, float(np.max(energy[changed + 1] - energy[changed]))) / energy[0])


def tether_metrics(log: RunLog) -> dict:
    """Metrics of a run with chaser and tether: the whole system's momentum and energy (the net's
    own momentum is not conserved when the tether pulls it), tensions, winch tracking."""
    t = log.tether
    p = np.stack([t["system_momentum_x_Ns"], t["system_momentum_y_Ns"], t["system_momentum_z_Ns"]], axis=1)
    ke = t["system_kinetic_energy_J"]
    scale = max(float(np.linalg.norm(p[0])), float(np.sqrt(2 * ke[0] * log.topology["tether"]["chaser_mass_kg"])))
    # the motor's work is energy put in from outside: what the books must not gain is mech - W_motor
    raw = (ke + log.scalars["strain_energy_J"] + t["tether_strain_energy_J"] + t["bending_energy_J"]
           - t["motor_work_J"])
    # the static spool's pick-up (netsim.tether.spool): the line's work against rho_l v^2 (<= 0) and the
    # kinetic energy each released bead then carries are booked; together they are the pick-up loss
    pickup = t["pickup_work_J"]
    pickup_loss = -(pickup + t["release_energy_J"])
    # the source closure's constant pull is work put in from outside, like the motor's
    mech = raw + pickup_loss - t["closing_pull_work_J"]
    # kinetic energy changes by the work of the forces, and at bead releases/stows by what those
    # instantaneous mass transfers do (booked by the tether component, reported separately)
    work = log.scalars["thread_work_J"] + log.scalars["external_work_J"] + t["release_energy_J"]
    out = {
        "momentum_drift_rel": float(np.linalg.norm(p - p[0], axis=1).max() / scale),
        "energy_balance_rel_error": float(np.abs(ke - ke[0] - work).max() / ke[0]),
        "mechanical_energy_max_rise_rel": float((mech - np.minimum.accumulate(mech)).max() / mech[0]),
        "motor_work_J": float(t["motor_work_J"][-1]),
        "release_energy_rel": float(t["release_energy_J"][-1] / ke[0]),
        "release_energy_gained_rel": float(t["release_energy_gained_J"][-1] / ke[0]),
        "pickup_work_J": float(pickup[-1]),
        "pickup_loss_rel": float(pickup_loss[-1] / ke[0]),
        # the largest gain of the books (the pick-up loss added back) over a sample interval in which
        # beads left or returned to the store
        "mechanical_energy_rise_at_releases_rel": _rise_at_events(mech, t["released_beads"]),
        "max_tether_tension_N": float(t["tether_max_tension_N"].max()),
        "max_reel_in_speed_m_s": float(max(0.0, -float(np.min(t["winch_speed_m_s"])))),
        "min_winch_tension_N": float(t["winch_tension_N"].min()),
        "tether_length_final_m": float(t["tether_length_m"][-1]),
    }
    if (log.topology.get("closing") or {}).get("model") == "source":  # the source closure's books (netsim.components.closing.SourceClosure)
        out["closing_pull_work_J"] = float(t["closing_pull_work_J"][-1])
        out["closing_latched_pairs"] = int(t["closing_latched_pairs"][-1])
    # what a control changes comes after its first switch (D1-D5 share the free-spooling phase before t_w)
    switch = log.topology["tether"].get("winch_first_switch_s")
    tension = t["tether_max_tension_N"]
    late = log.t[: len(tension)] >= switch if switch is not None else np.zeros(len(tension), bool)
    out["max_tether_tension_after_switch_N"] = float(tension[late].max()) if late.any() else None
    # achieved pay-out rate while a constant rate is commanded, after a 0.5 s transient
    cmd = t["winch_rate_cmd_m_s"]
    tt = log.t[: len(cmd)]
    steady = ~np.isnan(cmd) & (cmd != 0)
    if steady.sum() > 10:
        c0 = cmd[steady][0]
        window = steady & (cmd == c0) & (tt >= tt[steady][0] + 0.5)
        if window.sum() > 5:
            achieved = np.polyfit(tt[window], t["tether_span_m"][window], 1)[0]
            out["winch_rate_commanded_m_s"] = float(c0)
            out["winch_rate_achieved_m_s"] = float(achieved)
            out["winch_rate_error_rel"] = float(abs(achieved - c0) / abs(c0))
    return out
