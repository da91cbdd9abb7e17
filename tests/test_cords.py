"""Cords through rings (netsim.components.cord, docs/models/closing.md#cords-and-rings)."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
import pytest

from netsim.components.cord import CordComponent, CordDesign
from netsim.config_io import load_config
from netsim.lifecycle import SceneParts
from netsim.verify.cords import cord_ring

ROOT = Path(__file__).resolve().parents[1]


RESULTANT_TOL = 1e-9  # of T: the ring's constraint force against T (u_A + u_B)
WINCH_LENGTH_TOL = 1e-3  # of the set length: the segments' sum against the winch's length plus the stretch
RING_CENTRE_TOL_M = 1e-3  # the ring's x at rest (0 by symmetry)
SEGMENT_EQUAL_TOL_M = 2e-3  # |l_A - l_B| at rest
PULLEY_STATICS_TOL = 1e-3  # relative, on the ring's depth and the cord's tension at rest


def _pulley_statics(mass=1.0, span=2.0, rest=2.5, EA=1e5):
    """(depth [m], tension [N]) of a ring of ``mass`` hanging in the middle of an elastic cord of rest length
    ``rest`` between two points ``span`` apart: T = m g / (2 sin a), sin a = depth / (l / 2), the cord
    stretched to l = rest (1 + T / EA); a fixed point from the inextensible cord."""
    l = rest
    for _ in range(50):
        depth = np.sqrt((0.5 * l) ** 2 - (0.5 * span) ** 2)
        T = mass * 9.81 / (2 * depth / (0.5 * l))
        l = rest * (1 + T / EA)
    return float(depth), float(T)


def test_cord_ring_case():
    """The verify case: ring force = T (u_A + u_B), length = the winch's within the stretch, the ring slides
    to the middle, and at rest the pulley statics of a 1 kg ring on a 2.5 m cord over a 2 m span
    (depth 0.7502 m, tension 8.174 N)."""
    r = cord_ring()
    c = {k.quantity: k.measured for k in r.checks}
    assert c["ring_force_vs_segment_resultant_rel"] <= RESULTANT_TOL, (
        f"the ring's force departs from T (u_A + u_B) by {c['ring_force_vs_segment_resultant_rel']:.3g} T"
    )
    assert c["length_vs_winch_rel"] <= WINCH_LENGTH_TOL, (
        f"the cord's length departs from the winch's by {c['length_vs_winch_rel']:.3g} of it"
    )
    assert c["ring_x_at_rest_m"] <= RING_CENTRE_TOL_M, f"the ring rests {c['ring_x_at_rest_m']:.3g} m off centre"
    assert c["segment_difference_at_rest_m"] <= SEGMENT_EQUAL_TOL_M, (
        f"the segments differ by {c['segment_difference_at_rest_m']:.3g} m at rest"
    )
    depth, T = _pulley_statics()
    err = abs(c["ring_depth_m"] - depth) / depth
    assert err <= PULLEY_STATICS_TOL, f"ring depth {c['ring_depth_m']:.6g} m vs {depth:.6g} m ({err:.2e})"
    err = abs(c["tension_at_rest_N"] - T) / T
    assert err <= PULLEY_STATICS_TOL, f"tension {c['tension_at_rest_N']:.6g} N vs {T:.6g} N ({err:.2e})"
    assert r.passed, "\n".join(c.line() for c in r.checks if not c.passed)


def test_cord_through_many_rings_is_one_length_and_one_tension():
    """A cord through 12 rings on fixed posts, its end on a 2 kg body pulled away by 20 N: the tension
    is the pull, equal in every segment (one tendon, one force), and the length is the sum of the
    segments, stretched by T / (EA / L)."""
    spec = mujoco.MjSpec()
    spec.option.timestep = 1e-3
    spec.option.gravity = [0.0, 0.0, 0.0]
    posts = [(0.3 * k, 0.2 * (-1) ** k, 0.0) for k in range(12)]
    spec.worldbody.add_site(name="start", pos=[-0.3, 0.0, 0.0])
    names = ["start"]
    for k, p in enumerate(posts):
        spec.worldbody.add_site(name=f"ring{k}", pos=list(p))
        names.append(f"ring{k}")
    end = spec.worldbody.add_body(name="end", pos=[3.8, -0.2, 0.0])  # in line with the last post: pulled along x
    end.add_joint(type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[1, 0, 0], damping=20.0)
    end.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[0.02, 0, 0], mass=2.0)
    end.add_site(name="end")
    names.append("end")
    route = tuple(names)
    pts = np.array([[-0.3, 0.0, 0.0], *posts, [3.8, -0.2, 0.0]])
    rest = float(np.linalg.norm(np.diff(pts, axis=0), axis=1).sum()) + 0.05  # slack by 5 cm at the start
    cord = CordComponent(CordDesign(route=route, rest_length=rest, axial_stiffness=1e5), "implicit", 1e-3)
    cord.add_to_spec(spec, SceneParts([cord]))
    m = spec.compile()
    cord.after_compile(m)
    d = mujoco.MjData(m)
    cord.bind(m, d)
    d.xfrc_applied[m.body("end").id, 0] = 20.0
    for _ in range(4000):
        mujoco.mj_step(m, d)
    mujoco.mj_forward(m, d)
    T = cord.tension()
    assert abs(T - 20.0) < 1e-6 * 20, f"tension {T} N against the 20 N pull"
    assert abs(cord.length() - cord.segment_lengths().sum()) < 1e-12
    assert abs(cord.length() - rest * (1 + 20.0 / 1e5)) < 1e-6, (cord.length(), rest)
    # the implicit row stores the spring of the force it holds, T^2 / (2 K); at rest that is K dl^2 / 2 of
    # the geometric stretch too (they part only while a ring crosses a kink, CordComponent.strain_energy)
    K = 1e5 / rest
    assert cord.row_is_implicit
    assert abs(cord.strain_energy() - T * T / (2 * K)) <= 1e-12, (cord.strain_energy(), T * T / (2 * K))
    geometric = 0.5 * K * (cord.length() - rest) ** 2
    assert abs(cord.strain_energy() - geometric) <= 1e-6 * geometric, (cord.strain_energy(), geometric)


def test_closing_winch_case():
    """A corner-mass winch reels in at its commanded rate within 1 %, its reaction on the corner mass."""
    from netsim.verify.cords import closing_winch

    rate_tol, momentum_tol = 0.01, 1e-5  # relative: the reel rate; the momentum change against the impulse
    r = closing_winch()
    c = {k.quantity: k.measured for k in r.checks}
    err = abs(c["reel_rate_m_s"] - 0.5) / 0.5
    assert err <= rate_tol, f"reel rate {c['reel_rate_m_s']:.6g} m/s against the commanded 0.5 m/s ({100 * err:.3g} %)"
    assert c["corner_mass_momentum_vs_cord_impulse_rel"] <= momentum_tol, (
        f"the corner mass's momentum change departs from the cord's impulse by "
        f"{c['corner_mass_momentum_vs_cord_impulse_rel']:.3g} of it"
    )
    # the cord pulls (0.38 N s measured), so the momentum check above weighs something
    assert r.extra["cord_impulse_Ns"] > 0.1, f"the cord pulled with only {r.extra['cord_impulse_Ns']:.3g} N s"
    assert r.passed, "\n".join(c.line() for c in r.checks if not c.passed)


@pytest.mark.slow  # two closures run to the mouth's closure
def test_standard_closures_close_the_mouth(tmp_path):
    """The S1 net with each standard closure, reeled in at 0.5 m/s from 2 s: the corner masses gather
    (their distance to their centroid falls at least as fast as a square's half-diagonal whose sides
    shorten at the reel rate, 0.5 / sqrt(2) m/s, less a 20 % margin for the net's own pull), the log
    carries the cords and winches, and the run is clean."""
    from netsim import simulate
    from netsim.log.reader import read_log

    for kind in ("corner", "perimeter"):
        cfg = load_config(
            ROOT / "configs/deploy_5m.yaml",
            [
                f"closing.kind={kind}",
                "closing.activation_time=2.0",
                "sim.duration=4.5",
                "sim.timestep=1e-3",
                "output.progress=false",
            ],
        )
        out = simulate(cfg, tmp_path / kind, progress=False)
        assert out.result.status == "completed", out.result.message
        log = read_log(tmp_path / kind / "run.mcap")
        cords = log.instances("cord")
        winches = [k for k in log.instances("winch") if k != "winch"]
        assert len(cords) == 4 and len(winches) == 4, (cords, winches)
        r = np.linalg.norm(log.pos[:, -4:] - log.pos[:, -4:].mean(axis=1, keepdims=True), axis=2).mean(axis=1)
        k3, k45 = np.searchsorted(log.t, 3.0), len(log.t) - 1
        closing_speed = (r[k3] - r[k45]) / (log.t[k45] - log.t[k3])
        assert closing_speed >= 0.8 * 0.5 / np.sqrt(2), f"{kind}: corners gather at {closing_speed:.3f} m/s"
        for k in winches:
            cmd = log.channel(k)["rate_cmd_m_s"]
            assert np.all(cmd[log.t[: len(cmd)] > 2.01] == -0.5), f"{k}: {cmd[log.t[: len(cmd)] > 2.01][:5]}"


def test_closure_activates_on_first_contact_plus_delay(tmp_path):
    """activation: contact starts the corner winches' reel-in at the first net-target contact plus the
    delay, to the step."""
    import trimesh

    from netsim.sim.simulate import make_engine

    box = tmp_path / "box.stl"
    trimesh.creation.box((3.0, 3.0, 1.0)).export(str(box))
    cfg = load_config(
        ROOT / "configs/deploy_5m.yaml",
        [
            "closing.kind=corner",
            "closing.activation=contact",
            "closing.activation_delay=0.2",
            "target.kind=rigid",
            f"target.mesh={box}",
            "target.density=100",
            "target.fixed=true",
            "target.position=[0,0,-2.5]",
            "sim.timestep=1e-3",
            "output.progress=false",
        ],
    )
    _, engine, _ = make_engine(cfg)
    act = engine.parts.get("closing")
    first = None
    for _ in range(3000):
        engine.advance(1)
        if first is None and engine.data.ncon > 0:
            first = engine.time - engine.timestep  # contacts found at the start of the step just taken
        if act.activated_at is not None:
            break
    assert first is not None and act.activated_at is not None
    assert abs(act.activated_at - (first + 0.2)) <= 1.5e-3, (first, act.activated_at)
    assert all(w.phases[-1].mode == "rate" and w.phases[-1].rate == -cfg.closing.reel_rate for w in act.winches)


def _reel_against_anchor(tension_lock: str, timestep: float, limit: float = 1.0, duration_s: float = 2.0):
    """A winch on a 1e4 kg host reels a 3.2 m cord (EA 2.2e5 N, ~7e4 N/m) towards a fixed anchor 3 m away
    under the PD law at its 2 m/s rate limit, with the tension lock at ``limit``: [steps] cord tension [N]."""
    from netsim.components.net import NetComponent
    from netsim.components.winch import WinchComponent
    from netsim.config import WinchConfig, WinchPhase
    from netsim.net.model import LumpedNet
    from netsim.scene import names
    from netsim.scene.builder import SceneSettings, build_scene
    from netsim.sim.engine import MujocoEngine

    L0, h = 3.0, timestep
    net = LumpedNet(
        positions=np.array([[0.0, 0.0, 0.0], [L0, 0.0, 0.0]]),
        velocities=np.zeros((2, 3)),
        masses=np.array([1e4, 1.0]),
        radii=np.array([0.03, 0.03]),
        fixed=np.array([False, True]),
        links=np.zeros((0, 2), np.int64),
        rest_length=np.zeros(0),
        stiffness=np.zeros(0),
        damping=np.zeros(0),
        is_corner_mass=np.array([True, False]),
    )
    wcfg = WinchConfig(
        schedule=(WinchPhase(start=0.0, mode="pd"),),
        pd_quantity="cord_perimeter",
        pd_setpoint=0.0,
        pd_kp=-1.0,
        pd_kd=0.0,
        tension_limit=limit,
        tension_lock=tension_lock,
        mass=0.1,
        radius=0.02,
        motor_force_limit=1e4,
        max_rate=2.0,
    )
    winch = WinchComponent(wcfg, capacity=L0, initial_length=L0, timestep=h, min_length=0.2, prefix="cw/", host_node=0)
    cord = CordComponent(
        CordDesign(route=(names.node_site(1),), rest_length=L0 + 0.2, axial_stiffness=2.2e5),
        "implicit",
        h,
        prefix="cw/",
        winch=winch,
    )
    settings = SceneSettings(timestep=h, thread_law="implicit", gravity=(0.0, 0.0, 0.0))
    engine = MujocoEngine(build_scene(net, settings, [NetComponent(net, "implicit", h), winch, cord]))
    tension = []
    for _ in range(int(round(duration_s / h))):
        engine.advance(1)
        tension.append(cord.tension())
    return np.array(tension)


def test_take_up_tension_lock_holds_a_reeled_cord_at_its_limit_at_any_step():
    """tension_lock 'take_up': once the cord is taut (t > 1 s), the winch reels exactly as fast as the host
    closes on the anchor, and the cord's tension stays at the limit from below, 0.85-1.0 of it, at 2 ms and at
    0.5 ms alike: the relay's continuous-time sliding mode. (The per-step relay at the same settings jerks the
    cord to 550 N at 2 ms and 82 N at 0.5 ms: its step-rate chatter, docs/notes/validation.md.)"""
    limit = 1.0
    for h in (2e-3, 5e-4):
        tension = _reel_against_anchor("take_up", h, limit)
        held = tension[int(round(1.0 / h)) :]
        assert held.max() <= limit, f"h {h:g} s: the cord reached {held.max():.3f} N against the {limit} N lock"
        assert held.min() >= 0.85 * limit, f"h {h:g} s: the cord fell to {held.min():.3f} N: the winch stopped reeling"
