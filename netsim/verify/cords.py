"""Verification of cords through rings (netsim.components.cord)."""

from __future__ import annotations

import mujoco
import numpy as np

from netsim.components.cord import CordComponent, CordDesign
from netsim.lifecycle import SceneParts
from netsim.verify.checks import CaseResult, Check

G = 9.81


def cord_ring(
    mass: float = 1.0,
    span: float = 2.0,
    L_start: float = 3.0,
    L_end: float = 2.5,
    reel_s: float = 2.0,
    EA: float = 1e5,
    timestep: float = 1e-3,
    duration: float = 12.0,
) -> CaseResult:
    """A cord from a fixed point A = (-span/2, 0, 0) through a ring on a free 1 kg body (gravity -z)
    to B = (+span/2, 0, 0), where a programmed winch reels it in from L_start to L_end over reel_s.
    The ring starts 0.5 m off centre; the cord goes taut under the ring's weight and the ring slides
    along it to the middle (its slides are damped; damping does no work at rest). Checks:

    - the ring's body feels the vector sum of the two segment tensions: the constraint force on its
      dofs is T (u_A + u_B), T the cord's tension, u the unit vectors from the ring to A and to B,
      at every taut step;
    - the sum of the segment lengths follows the length the winch sets: it exceeds it by the cord's
      stretch (T - C s') / K (K = EA/L, C its damping, s' the stretch rate), from the reel's start on;
    - the ring slides to the middle: equal segments, x = 0;
    - at rest, the pulley-on-a-rope statics: depth sqrt((l/2)^2 - (span/2)^2), tension
      m g / (2 sin alpha) with sin alpha = depth / (l/2)."""
    spec = mujoco.MjSpec()
    spec.option.timestep = timestep
    spec.option.gravity = [0.0, 0.0, -G]
    spec.option.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
    spec.worldbody.add_site(name="A", pos=[-0.5 * span, 0.0, 0.0])
    spec.worldbody.add_site(name="B", pos=[0.5 * span, 0.0, 0.0])
    ring = spec.worldbody.add_body(name="ring", pos=[0.5, 0.0, -0.5])
    for axis in ((1, 0, 0), (0, 1, 0), (0, 0, 1)):
        ring.add_joint(type=mujoco.mjtJoint.mjJNT_SLIDE, axis=list(axis), damping=2.0)
    ring.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[0.02, 0, 0], mass=mass)
    ring.add_site(name="ring")
    cord = CordComponent(
        CordDesign(route=("A", "ring", "B"), rest_length=L_start, axial_stiffness=EA), "implicit", timestep
    )
    cord.add_to_spec(spec, SceneParts([cord]))
    model = spec.compile()
    cord.after_compile(model)
    data = mujoco.MjData(model)
    cord.bind(model, data)
    mujoco.mj_forward(model, data)
    ring_id = model.body("ring").id
    dofs = np.arange(model.body_dofadr[ring_id], model.body_dofadr[ring_id] + 3)
    worst_resultant, worst_length = 0.0, 0.0
    n = int(round(duration / timestep))
    w = model.tendon_invweight0[cord.tendon]
    for k in range(n):
        t = k * timestep
        L_set = L_start + (L_end - L_start) * min(max((t - 1.0) / reel_s, 0.0), 1.0)  # reel from t = 1 s
        reel_rate = (L_end - L_start) / reel_s if 1.0 <= t < 1.0 + reel_s else 0.0
        cord.set_rest_length(L_set)
        mujoco.mj_step(model, data)
        T = cord.tension()
        if T > 1.0:
            p = data.site_xpos[cord.site_ids]  # the kinematics the step's forces were computed with
            u_a, u_b = p[0] - p[1], p[2] - p[1]
            expect = T * (u_a / np.linalg.norm(u_a) + u_b / np.linalg.norm(u_b))
            worst_resultant = max(worst_resultant, float(np.linalg.norm(data.qfrc_constraint[dofs] - expect) / T))
            if t >= 1.0:  # from the reel's start (the first snap taut is a transient)
                K = EA / L_set
                C = 2.0 * cord.design.damping_ratio * np.sqrt(K / w)
                stretch = (T - C * (float(data.ten_velocity[cord.tendon]) - reel_rate)) / K
                l_now = float(np.sum(np.linalg.norm(np.diff(p, axis=0), axis=1)))
                worst_length = max(worst_length, abs(l_now - L_set - stretch) / L_set)
    mujoco.mj_forward(model, data)
    p = data.site_xpos[cord.site_ids]
    seg = np.linalg.norm(np.diff(p, axis=0), axis=1)
    l = float(seg.sum())
    depth_expect = float(np.sqrt((0.5 * l) ** 2 - (0.5 * span) ** 2))
    sin_a = depth_expect / (0.5 * l)
    T = cord.tension()
    return CaseResult(
        description=f"cord A -> ring ({mass:g} kg) -> B, span {span:g} m, reeled {L_start:g} -> {L_end:g} m",
        checks=[
            Check("ring_force_vs_segment_resultant_rel", worst_resultant, None, abs_tol=1e-9),
            Check("length_vs_winch_rel", worst_length, None, abs_tol=1e-3),
            Check("ring_x_at_rest_m", abs(float(p[1, 0])), None, abs_tol=1e-3, unit="m"),
            Check("segment_difference_at_rest_m", abs(float(seg[0] - seg[1])), None, abs_tol=2e-3, unit="m"),
            Check("ring_depth_m", -float(p[1, 2]), depth_expect, rel_tol=1e-3, unit="m"),
            Check("tension_at_rest_N", T, mass * G / (2 * sin_a), rel_tol=1e-3, unit="N"),
        ],
        extra={"final_cord_length_m": l, "start_offset_m": 0.5},
    )


def closing_winch(
    rate: float = 0.5,
    corner_mass: float = 0.5,
    L0: float = 3.0,
    timestep: float = 1e-3,
    hold_s: float = 0.5,
    reel_s: float = 3.0,
) -> CaseResult:
    """A corner-mass winch (netsim.components.winch hosted in a node's body) reels in its cord, tied to a
    fixed point 3 m away, at ``rate``: the cord's rest length follows the command within 1 %, and the
    line's reaction acts on the corner mass: the momentum of the corner mass and its drum changes by
    the cord's impulse, m_total dv = integral T u dt, to 1e-5 (no gravity, nothing else acts; the
    impulse is summed from the tendon row's force step by step, 3500 steps, solver tolerance 1e-10)."""
    from netsim.components.net import NetComponent
    from netsim.components.winch import WinchComponent
    from netsim.config import WinchConfig, WinchPhase
    from netsim.net.model import LumpedNet
    from netsim.scene import names
    from netsim.scene.builder import SceneSettings, build_scene
    from netsim.sim.engine import MujocoEngine

    net = LumpedNet(
        positions=np.array([[0.0, 0.0, 0.0], [L0, 0.0, 0.0]]),
        velocities=np.zeros((2, 3)),
        masses=np.array([corner_mass, 1.0]),
        radii=np.array([0.03, 0.03]),
        fixed=np.array([False, True]),
        links=np.zeros((0, 2), np.int64),
        rest_length=np.zeros(0),
        stiffness=np.zeros(0),
        damping=np.zeros(0),
        is_corner_mass=np.array([True, False]),
    )
    wcfg = WinchConfig(
        schedule=(WinchPhase(start=0.0, mode="locked"), WinchPhase(start=hold_s, mode="rate", rate=-rate)),
        mass=0.1,
        radius=0.02,
        motor_force_limit=1e4,
        max_rate=max(rate, 0.1),
    )
    winch = WinchComponent(
        wcfg, capacity=L0, initial_length=L0, timestep=timestep, min_length=0.2, prefix="cw/", host_node=0
    )
    cord = CordComponent(
        CordDesign(route=(names.node_site(1),), rest_length=L0, axial_stiffness=1e5),
        "implicit",
        timestep,
        prefix="cw/",
        winch=winch,
    )
    settings = SceneSettings(timestep=timestep, thread_law="implicit", gravity=(0.0, 0.0, 0.0))
    engine = MujocoEngine(build_scene(net, settings, [NetComponent(net, "implicit", timestep), winch, cord]))
    m, d = engine.model, engine.data
    body = m.body(names.node_body(0)).id
    dof = int(m.body_dofadr[body])
    m_total = corner_mass + float(m.body_mass[m.body(winch.name("winch/spool")).id])
    n = int(round((hold_s + reel_s) / timestep))
    t_list, L_list, impulse = [], [], np.zeros(3)
    v0 = d.qvel[dof : dof + 3].copy()
    for _ in range(n):
        engine.advance(1)
        T = cord.tension()
        p = d.site_xpos[cord.site_ids]
        u = (p[1] - p[0]) / np.linalg.norm(p[1] - p[0])
        impulse += timestep * T * u
        t_list.append(engine.time)
        L_list.append(cord.current_rest_length())
    t, L = np.array(t_list), np.array(L_list)
    reeling = t > hold_s + 0.2
    achieved = float(np.polyfit(t[reeling], L[reeling], 1)[0])
    dp = m_total * (d.qvel[dof : dof + 3] - v0)
    err = float(np.linalg.norm(dp - impulse) / max(float(np.linalg.norm(impulse)), 1e-300))
    return CaseResult(
        description=f"corner-mass winch ({corner_mass:g} kg) reels a cord to a fixed point in at {rate:g} m/s",
        checks=[
            Check("reel_rate_m_s", -achieved, rate, rel_tol=0.01, unit="m/s"),
            Check("corner_mass_momentum_vs_cord_impulse_rel", err, None, abs_tol=1e-5),
        ],
        extra={"cord_impulse_Ns": float(np.linalg.norm(impulse)), "final_rest_length_m": float(L[-1])},
    )
