"""Single-thread verification cases: the MuJoCo thread against analytic and ODE solutions."""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from netsim.components.net import NetComponent
from netsim.log.sinks import MemorySink, RunHeader
from netsim.net.model import LumpedNet
from netsim.scene.builder import SceneSettings, build_scene
from netsim.sim.engine import MujocoEngine
from netsim.sim.runner import Runner
from netsim.verify.checks import CaseResult, Check

G = 9.81


def two_nodes(positions, velocities, masses, fixed, stiffness, damping, rest=1.0) -> LumpedNet:
    """Two knots joined by one thread (stiffness [N/m], damping [N s/m], rest length [m]): the thread cases'
    net, for the verify cases and the tests."""
    return LumpedNet(
        positions=np.asarray(positions, float),
        velocities=np.asarray(velocities, float),
        masses=np.asarray(masses, float),
        radii=np.full(2, 0.02),
        fixed=np.asarray(fixed, bool),
        links=np.array([[0, 1]]),
        rest_length=np.array([rest]),
        stiffness=np.array([stiffness]),
        damping=np.array([damping]),
        is_corner_mass=np.zeros(2, bool),
    )


def _header() -> RunHeader:
    return RunHeader(config_yaml="", scene_xml="", topology={}, metadata={})


def hanging_mass(thread_law: str = "implicit", timestep: float = 1e-3) -> CaseResult:
    """1 kg hanging from a fixed point on a thread of EA = 100 N, L0 = 1 m, g = 9.81 m/s^2:
    static elongation m g L0 / EA = 0.0981 m, tension m g = 9.81 N (critically damped to settle)."""
    m, EA, L0 = 1.0, 100.0, 1.0
    k = EA / L0
    c = 2.0 * np.sqrt(k * m)
    net = two_nodes([[0, 0, 0], [0, 0, -L0]], np.zeros((2, 3)), [1.0, m], [True, False], k, c, L0)
    engine = MujocoEngine(
        build_scene(
            net,
            SceneSettings(timestep=timestep, thread_law=thread_law, gravity=(0.0, 0.0, -G)),
            [NetComponent(net, thread_law, timestep)],
        )
    )
    sink = MemorySink()
    Runner(engine, net, duration=10.0, output_period=0.1, sinks=[sink]).run(_header())
    last = sink.samples[-1]
    elongation = float(-last.positions[1, 2] - L0)
    return CaseResult(
        description=f"1 kg on EA = 100 N, L0 = 1 m under g = 9.81 ({thread_law} law, h = {timestep:g} s)",
        checks=[
            Check("elongation_m", elongation, m * G * L0 / EA, rel_tol=0.01, unit="m"),
            Check("tension_N", float(last.tensions[0]), m * G, rel_tol=0.01, unit="N"),
        ],
    )


class _TensionLawMonitor:
    """Hook plug-in: after every step where the thread was already taut, compare the engine's tension
    with T = max(0, k dl + c v) evaluated where the thread law evaluates it (start or end of step)."""

    def __init__(self, k: float, c: float, L0: float, evaluate_at_end: bool):
        self.k, self.c, self.L0, self.at_end = k, c, L0, evaluate_at_end
        self.max_abs_error = 0.0
        self.max_tension = 0.0
        self._start: tuple | None = None  # (stretch [m], stretch rate [m/s]) at the start of the step

    def _stretch_rate(self, engine):
        p, v = engine.positions(), engine.velocities()
        d = p[1] - p[0]
        length = np.linalg.norm(d)
        return length - self.L0, float((v[1] - v[0]) @ d / length)

    def before_step(self, engine) -> None:
        self._start = self._stretch_rate(engine)

    def after_step(self, engine) -> None:
        assert self._start is not None, "before_step ran"
        x0, _ = self._start
        if x0 <= 0:  # the limit row exists only for a thread stretched at the start of the step
            return
        x, v = self._stretch_rate(engine) if self.at_end else self._start
        expected = max(0.0, self.k * x + self.c * v)
        f = float(engine.tensions()[0])
        self.max_abs_error = max(self.max_abs_error, abs(f - expected))
        self.max_tension = max(self.max_tension, f)


def pair_reference(m1: float, m2: float, k: float, c: float, gap: float, v0: float, t_end: float):
    """Tight-tolerance ODE of the relative coordinate x = l - L0 (tension-only Kelvin-Voigt):
    returns (max elongation [m], final relative velocity [m/s])."""
    mu = m1 * m2 / (m1 + m2)

    def rhs(t, y):
        x, v = y
        T = max(0.0, k * x + c * v) if x > 0 else 0.0
        return [v, -T / mu]

    sol = solve_ivp(
        rhs, (0, t_end), [-gap, v0], method="DOP853", rtol=1e-11, atol=1e-13, max_step=1e-3, dense_output=True
    )
    tt = np.linspace(0, t_end, 200001)
    x = sol.sol(tt)[0]
    return float(x.max()), float(sol.y[1, -1])


def thread_pair(thread_law: str = "implicit", timestep: float = 1e-4) -> CaseResult:
    """Two free masses (1 kg, 2 kg) on a slack thread (k = 100 N/m, c = 2 N s/m, L0 = 1 m, 0.1 m slack)
    separating at 1 m/s: the thread snaps taut, stretches, releases. The simulated tension must follow
    k dl + c v while taut, and the motion must match the ODE solution."""
    m1, m2, k, c, L0, gap, v0, t_end = 1.0, 2.0, 100.0, 2.0, 1.0, 0.1, 1.0, 1.5
    net = two_nodes([[0, 0, 0], [L0 - gap, 0, 0]], [[0, 0, 0], [v0, 0, 0]], [m1, m2], [False, False], k, c, L0)
    engine = MujocoEngine(
        build_scene(
            net, SceneSettings(timestep=timestep, thread_law=thread_law), [NetComponent(net, thread_law, timestep)]
        )
    )
    monitor = _TensionLawMonitor(k, c, L0, evaluate_at_end=(thread_law in ("implicit", "predictive")))
    sink = MemorySink()
    Runner(engine, net, duration=t_end, output_period=timestep, sinks=[sink], controllers=[monitor]).run(_header())
    a = sink.arrays()
    stretch = np.linalg.norm(a["pos"][:, 1] - a["pos"][:, 0], axis=1) - L0
    v_rel = a["vel"][-1, 1, 0] - a["vel"][-1, 0, 0]
    x_ref, v_ref = pair_reference(m1, m2, k, c, gap, v0, t_end)
    return CaseResult(
        description=f"two free masses snapping a slack thread taut ({thread_law} law, h = {timestep:g} s)",
        checks=[
            Check("tension_law_max_rel_error", monitor.max_abs_error / monitor.max_tension, None, abs_tol=0.02),
            Check("max_elongation_m", float(stretch.max()), x_ref, rel_tol=0.02, unit="m"),
            Check("rebound_velocity_m_s", float(v_rel), v_ref, rel_tol=0.02, unit="m/s"),
        ],
        extra={"max_tension_N": monitor.max_tension},
    )
