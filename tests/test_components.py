"""The component lifecycle: hooks that do nothing are skipped, channels are declared, several
instances of a part live in one scene under prefixes."""

import numpy as np
import pytest

from netsim import load_config
from netsim.components.base import Component, SceneParts
from netsim.components.chaser import ChaserComponent
from netsim.components.net import NetComponent
from netsim.components.tether import TetherComponent, chaser_centre, design, initial_line_length
from netsim.components.winch import DRUM_JOINT, WinchComponent
from netsim.net.model import build_square_net
from netsim.scene.builder import SceneSettings, build_scene
from netsim.sim.engine import MujocoEngine
from pathlib import Path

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


def test_tethered_scene_hooks_and_declared_channels():
    engine = _engine("deploy_tether_22m.yaml", ["net.nodes_per_side=7", "tether.max_length=10"])
    assert {h.__self__.kind for h in engine._before} == {"net", "winch", "tether"}
    assert "chaser" not in {h.__self__.kind for h in engine._before + engine._after}
    engine.advance(10)
    for c in engine.parts:
        keys = set(c.sample(engine))
        assert keys <= set(c.channels), f"{c.kind} logs {sorted(keys - set(c.channels))} without declaring them"


def test_same_kind_twice_needs_prefixes():
    a, b = Component(), Component()
    with pytest.raises(ValueError, match="prefix"):
        SceneParts([a, b])
    a.prefix, b.prefix = "a/", "b/"
    SceneParts([a, b])


def test_two_tethers_on_two_winches():
    """Two prefixed winch + tether pairs on one chaser (the layout of corner-mass winches to come):
    distinct elements, each drum pays out its own line, and the bodies' momentum is conserved."""
    cfg = load_config(CONFIGS / "deploy_5m.yaml", ["tether.enabled=true", "sim.timestep=1e-3",
                                                    "tether.segment_length=0.5", "tether.max_length=5"])
    net = build_square_net(cfg)
    settings = SceneSettings.from_config(cfg.sim)
    chaser = ChaserComponent(cfg.chaser, chaser_centre(cfg.chaser, net), extra_mass=cfg.winch.mass)
    parts = [NetComponent(net, settings.thread_law, settings.timestep), chaser]
    for prefix, node in (("a/", 1), ("b/", 6)):  # tied to two corners of the net proper
        d = design(cfg.tether.model_copy(update={"attach_node": node}), net)
        L0 = initial_line_length(d, chaser.port_position0, net.positions[d.attach_node])
        parts += [WinchComponent(cfg.winch, d.capacity, L0, settings.timestep, min_length=min(L0, 0.25), prefix=prefix),
                  TetherComponent(d, settings.thread_law, settings.timestep, prefix=prefix)]
    engine = MujocoEngine(build_scene(net, settings, parts))
    m = engine.model
    assert m.joint("a/" + DRUM_JOINT).id != m.joint("b/" + DRUM_JOINT).id
    assert m.body("a/tether/bead_1").id != m.body("b/tether/bead_1").id
    p0 = engine.system_momentum()
    engine.advance(2500)
    winches = [c for c in engine.parts if c.kind == "winch"]
    tethers = [c for c in engine.parts if c.kind == "tether"]
    assert all(t.released > 0 for t in tethers), [t.released for t in tethers]
    assert winches[0].length != winches[1].length or winches[0].dadr != winches[1].dadr
    drift = float(np.linalg.norm(engine.system_momentum() - p0))
    assert drift <= 1e-9 * float(np.linalg.norm(p0) + 1.0), f"momentum drifted by {drift:.3g} N s"
