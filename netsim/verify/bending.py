"""Verification of the threads' bending (docs/models/bending.md#augmented-model, netsim.slender.beam): the spec's cantilever, and
the augmented model at zero bending against the standard one."""

from __future__ import annotations

import numpy as np

from netsim.components.net import NetComponent
from netsim.config import NetConfig
from netsim.log.sinks import MemorySink, RunHeader
from netsim.net.model import LumpedNet
from netsim.scene.builder import SceneSettings, build_scene
from netsim.sim.engine import MujocoEngine
from netsim.sim.runner import Runner
from netsim.slender import section
from netsim.verify.checks import CaseResult, Check

G = 9.81


class _TipLoad:
    """Hook plug-in: a constant world force on one node's body (the cantilever's tip load)."""

    def __init__(self, body: str, force):
        self.body, self.force = body, np.asarray(force, float)

    def before_step(self, engine) -> None:
        engine.data.xfrc_applied[engine.model.body(self.body).id, :3] = self.force

    def after_step(self, engine) -> None:
        pass


def cantilever(
    length: float = 0.5,
    radius: float = 0.01,
    young_modulus: float = 69e9,
    density: float = 2700.0,
    tip_load: float = 262.0,
    timestep: float = 2e-5,
    duration: float = 0.6,
    damping_ratio: float = 0.5,
) -> CaseResult:
    """docs/models/bending.md#augmented-model: a 0.5 m aluminium rod clamped at one end, under its own weight and a 262 N
    transverse tip load, as two lumped masses (the root pinned and clamped, the tip carrying half
    the rod's mass) and one bending element, settles at the Euler-Bernoulli deflection
    delta = P L^3 / (3 EI) + w L^4 / (8 EI).

    The lumped model puts the rod's weight at the tip as half its mass, P_w = w L / 2, which it bends
    as P_w L^3 / (3 EI) = w L^4 / (6 EI): 0.2 % above the distributed load's share, inside the 1 %
    tolerance. The damping ratio is raised to 0.5 so that the tip settles within the run (the static
    answer does not depend on it); the deflection is averaged over the last 0.1 s."""
    area = np.pi * radius**2
    EI = float(section.bending_rigidity(young_modulus, radius))
    m_rod = density * area * length
    m_tip = 0.5 * m_rod
    EA = float(section.axial_rigidity(young_modulus, radius))
    net = LumpedNet(
        positions=np.array([[0.0, 0.0, 0.0], [length, 0.0, 0.0]]),
        velocities=np.zeros((2, 3)),
        masses=np.array([0.5 * m_rod, m_tip]),
        radii=np.array([radius, radius]),
        fixed=np.array([True, False]),
        links=np.array([[0, 1]], np.int64),
        rest_length=np.array([length]),
        stiffness=np.array([EA / length]),
        damping=np.array([2.0 * 0.1 * np.sqrt(EA / length * m_tip)]),
        is_corner_mass=np.zeros(2, bool),
    )
    cfg = NetConfig(
        bending="given", bending_rigidity=EI, thread_radius=radius, density=density, bending_damping_ratio=damping_ratio
    )
    settings = SceneSettings(timestep=timestep, thread_law="implicit", gravity=(0.0, 0.0, -G))
    component = NetComponent(net, settings.thread_law, timestep, config=cfg)
    engine = MujocoEngine(build_scene(net, settings, [component]))
    sink = MemorySink()
    Runner(
        engine, net, duration, output_period=1e-3, sinks=[sink], controllers=[_TipLoad("node_2", [0.0, 0.0, -tip_load])]
    ).run(RunHeader("", "", {}, {}))
    t = np.array([s.t for s in sink.samples])
    z = np.array([s.positions[1, 2] for s in sink.samples])
    delta = float(-z[t >= duration - 0.1].mean())
    w = density * area * G
    expected = tip_load * length**3 / (3 * EI) + w * length**4 / (8 * EI)
    energy = sink.series("net", "bending_energy_J")
    return CaseResult(
        "aluminium cantilever (docs/models/bending.md#augmented-model): two lumped masses, one bending element, own weight + 262 N at the tip",
        [Check("tip_deflection_m", delta, expected, rel_tol=0.01, unit="m")],
        extra={
            "tip_deflection_lumped_theory_m": (tip_load + m_tip * G) * length**3 / (3 * EI),
            "tip_sway_last_0.1s_m": float(np.ptp(z[t >= duration - 0.1])),
            "bending_energy_final_J": float(energy[-1]),
        },
    )


def bending_zero_equivalence(duration: float = 1.5, timestep: float = 2e-4) -> CaseResult:
    """docs/models/bending.md#augmented-model: the augmented model with its bending stiffness set to zero reproduces the standard
    model. S1 runs twice: as the standard net, and with every knot carrying a rotor and the beam kernel
    running every step at EI = 0. The largest position RMSE over the nodes and samples must be at
    round-off (<= 1e-9 m): the rotors' extra dofs change nothing the threads see."""
    from netsim.config_io import load_config
    from netsim.net.model import build_square_net

    def run(augmented: bool) -> tuple[np.ndarray, int]:
        cfg = load_config(
            None,
            [f"sim.duration={duration}", f"sim.timestep={timestep}", "output.period=0.01", "sim.thread_law=implicit"]
            + (["net.bending=solid_rod"] if augmented else []),
        )
        net = build_square_net(cfg)
        settings = SceneSettings.from_config(cfg.sim)
        component = NetComponent(net, cfg.sim.thread_law, cfg.sim.timestep, config=cfg.net)
        if augmented:  # the rotors are in the scene (EI > 0 at build); zero stiffness and damping from t = 0
            component._k2[:] = 0.0
            component._beta[:] = 0.0
        engine = MujocoEngine(build_scene(net, settings, [component]))
        sink = MemorySink()
        Runner(engine, net, cfg.sim.duration, cfg.output.period, sinks=[sink]).run(RunHeader("", "", {}, {}))
        return np.array([s.positions for s in sink.samples]), engine.model.nv

    standard, nv_std = run(False)
    augmented, nv_aug = run(True)
    rmse = np.sqrt(np.mean(np.sum((augmented - standard) ** 2, axis=2), axis=1))
    return CaseResult(
        "S1: the augmented model at zero bending against the standard model",
        [Check("max_rmse_pos_m", float(rmse.max()), None, abs_tol=1e-9, unit="m")],
        extra={"dofs_standard": nv_std, "dofs_augmented": nv_aug},
    )
