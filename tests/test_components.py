"""The component lifecycle: hooks that do nothing are skipped, outputs are declared observables, several
instances of a part live in one scene under prefixes."""

from pathlib import Path

import numpy as np
import pytest

from netsim import load_config
from netsim.components.chaser import ChaserComponent
from netsim.components.net import NetComponent
from netsim.components.tether import TetherComponent, chaser_centre, design, initial_line_length
from netsim.components.winch import DRUM_JOINT, WinchComponent
from netsim.lifecycle import Component, SceneParts
from netsim.net.model import build_square_net
from netsim.scene.builder import SceneSettings, build_scene
from netsim.sim.engine import MujocoEngine

CONFIGS = Path(__file__).resolve().parents[1] / "configs"


def _engine(path, overrides=()):
    from netsim.sim.simulate import make_engine

    _, engine, _ = make_engine(load_config(CONFIGS / path, list(overrides)))
    return engine


def test_passive_components_are_not_called_per_step():
    engine = _engine("capture_cylinder.yaml", ["engine=mujoco", "contact.normal_model=kelvin_voigt"])
    per_step = {hook.__self__.kind for hook in engine._before + engine._after}
    assert "target" not in per_step, "the fixed cylinder has no per-step physics: its hooks must be skipped"
    assert per_step == {"net"}


def test_tethered_scene_hooks_and_declared_observables(tmp_path):
    """Every component's outputs are its declared observables: the log holds one topic per declared
    state message, point cloud and pose and nothing else, each declared observable comes back with one
    value per sample, and the energies carry their roles."""
    from mcap.reader import make_reader

    from netsim.log.reader import read_log
    from netsim.sim.simulate import simulate

    engine = _engine("deploy_tether_22m.yaml", ["net.nodes_per_side=7", "tether.max_length=10"])
    assert {h.__self__.kind for h in engine._before} == {"net", "winch", "tether"}
    assert "chaser" not in {h.__self__.kind for h in engine._before + engine._after}

    cfg = load_config(
        CONFIGS / "deploy_tether_22m.yaml",
        ["net.nodes_per_side=7", "tether.max_length=10", "sim.duration=0.05", "output.period=0.01"],
    )
    simulate(cfg, tmp_path, progress=False)
    log = read_log(tmp_path / "run.mcap")
    declared = set()
    for key, record in log.parts.items():
        declared.add(f"/{key}/state")
        declared.update(f"/{key}/{d['name']}" for d in record["observables"] if d["encoding"] != "value")
        for d in record["observables"]:
            values = log.channel(key)[d["name"]]
            assert len(values) == len(log.t) == 6, f"{key}.{d['name']}: {len(values)} values for {len(log.t)} samples"
    with open(tmp_path / "run.mcap", "rb") as f:
        topics = {c.topic for c in make_reader(f).get_summary().channels.values()}
    assert topics == declared, f"undeclared topics {sorted(topics - declared)}, missing {sorted(declared - topics)}"
    assert set(log.parts) == {"net", "chaser", "winch", "tether", "system"}
    roles = {(k, n) for k, n in log.declared("potential_energy")}
    assert roles == {
        ("net", "strain_energy_J"),
        ("tether", "strain_energy_J"),
        ("tether", "bending_energy_J"),
        ("system", "gravity_potential_J"),
    }, roles
    assert log.declared("supplied_work") == [("winch", "motor_work_J")]
    # the static spool's pick-up and the tether's bending dampers
    assert set(log.declared("loss_work")) == {("winch", "pickup_work_J"), ("tether", "bending_damping_work_J")}


def test_an_energy_is_a_scalar_in_joules():
    from netsim.observe import Observable, Role

    with pytest.raises(ValueError, match="scalar in J"):
        Observable("stored_N", "N", lambda e: 0.0, role=Role.POTENTIAL_ENERGY)
    with pytest.raises(ValueError, match="encoding"):
        Observable("x", "m", lambda e: 0.0, encoding="table")


def test_same_kind_twice_needs_prefixes():
    a, b = Component(), Component()
    with pytest.raises(ValueError, match="prefix"):
        SceneParts([a, b])
    a.prefix, b.prefix = "a/", "b/"
    SceneParts([a, b])


def test_two_tethers_on_two_winches():
    """Two prefixed winch + tether pairs on one chaser (the layout of corner-mass winches to come):
    distinct elements, each drum pays out its own line, and the bodies' momentum is conserved."""
    cfg = load_config(
        CONFIGS / "deploy_5m.yaml",
        ["tether.enabled=true", "sim.timestep=1e-3", "tether.segment_length=0.5", "tether.max_length=5"],
    )
    net = build_square_net(cfg)
    settings = SceneSettings.from_config(cfg.sim)
    chaser = ChaserComponent(cfg.chaser, chaser_centre(cfg.chaser, net), extra_mass=cfg.winch.mass)
    parts = [NetComponent(net, settings.thread_law, settings.timestep), chaser]
    for prefix, node in (("a/", 1), ("b/", 6)):  # tied to two corners of the net proper
        d = design(cfg.tether.model_copy(update={"attach_node": node}), net)
        L0 = initial_line_length(d, chaser.port_position0, net.positions[d.attach_node])
        parts += [
            WinchComponent(cfg.winch, d.capacity, L0, settings.timestep, min_length=min(L0, 0.25), prefix=prefix),
            TetherComponent(d, settings.thread_law, settings.timestep, prefix=prefix),
        ]
    engine = MujocoEngine(build_scene(net, settings, parts))
    m = engine.model
    assert m.joint("a/" + DRUM_JOINT).id != m.joint("b/" + DRUM_JOINT).id
    assert m.body("a/tether/bead_1").id != m.body("b/tether/bead_1").id
    p0 = engine.system_momentum()
    engine.advance(2500)
    winches = [c for c in engine.parts if c.kind == "winch"]
    tethers = [c for c in engine.parts if c.kind == "tether"]
    assert all(t.released > 0 for t in tethers), [t.released for t in tethers]
    assert winches[0].dadr != winches[1].dadr, "the two winches share a drum dof"
    for w, t in zip(winches, tethers):  # each drum paid out its own line: its tether's released beads need it
        assert w.length - w.initial_length > 0.5, (
            f"{w.prefix}: the drum paid out only {w.length - w.initial_length:.3f} m"
        )
        assert t.released * t.design.segment_length <= w.length + t.design.segment_length, (
            w.prefix,
            t.released,
            w.length,
        )
    drift = float(np.linalg.norm(engine.system_momentum() - p0))
    assert drift <= 1e-9 * float(np.linalg.norm(p0) + 1.0), f"momentum drifted by {drift:.3g} N s"
