"""Physics checks of the reference integrator (netsim.reference.ReferenceEngine, no MuJoCo).

Each test asserts a physical fact against an independent expectation with a named tolerance.
"""

from __future__ import annotations

import ast
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import minimize_scalar

from netsim.log.sinks import MemorySink, RunHeader
from netsim.metrics.energy import kinetic_energy, linear_momentum, strain_energy
from netsim.reference import ReferenceEngine
from netsim.verify.threads import two_nodes

ROOT = Path(__file__).resolve().parents[1]
RTOL = 1e-9
G = 9.81


def _header() -> RunHeader:
    return RunHeader(config_yaml="", scene_xml="", topology={}, metadata={})


def _pair_ode(m1, m2, k, c, gap, v0, t_end):
    """The 1-D relative coordinate x = l - L0 of two free masses on a tension-only Kelvin-Voigt thread,
    solved with DOP853 at rtol 1e-12 with the two switching points (x = 0 going taut, T = 0 going slack)
    located as events, so no step straddles a kink. Returns (max x, relative velocity at t_end)."""
    mu = m1 * m2 / (m1 + m2)
    kw = dict(method="DOP853", rtol=1e-12, atol=1e-14, dense_output=True)

    def slack(t, y):
        return [y[1], 0.0]

    def taut(t, y):
        return [y[1], -(k * y[0] + c * y[1]) / mu]

    def goes_taut(t, y):
        return y[0]

    goes_taut.terminal, goes_taut.direction = True, 1

    def goes_slack(t, y):
        return k * y[0] + c * y[1]

    goes_slack.terminal, goes_slack.direction = True, -1

    a = solve_ivp(slack, (0, t_end), [-gap, v0], events=goes_taut, **kw)
    t1 = a.t_events[0][0]
    b = solve_ivp(taut, (t1, t_end), [0.0, v0], events=goes_slack, **kw)
    t2, y2 = b.t_events[0][0], b.y_events[0][0]
    x_max = -minimize_scalar(lambda t: -b.sol(t)[0], bounds=(t1, t2), method="bounded", options={"xatol": 1e-12}).fun
    return float(x_max), float(y2[1])  # after release the relative velocity stays constant


class _Stretch:
    """Controller: thread stretch l - L0 after every hook step."""

    def __init__(self):
        self.t, self.x = [], []

    def before_step(self, engine) -> None:
        pass

    def after_step(self, engine) -> None:
        p = engine.positions()
        self.t.append(engine.time)
        self.x.append(float(np.linalg.norm(p[1] - p[0]) - 1.0))


def test_thread_pair_snap_matches_relative_ode():
    """Two free masses (1 kg, 2 kg) on a slack thread (k = 100 N/m, c = 2 N s/m, L0 = 1 m, 0.1 m slack)
    separating at 1 m/s: max elongation and rebound velocity match the 1-D relative-coordinate ODE."""
    m1, m2, k, c, L0, gap, v0, t_end = 1.0, 2.0, 100.0, 2.0, 1.0, 0.1, 1.0, 1.0
    net = two_nodes([[0, 0, 0], [L0 - gap, 0, 0]], [[0, 0, 0], [v0, 0, 0]], [m1, m2], [False, False], k, c, L0)
    engine = ReferenceEngine(net, timestep=5e-4, rtol=RTOL)
    probe = _Stretch()
    engine.advance(int(round(t_end / engine.timestep)), controllers=[probe])
    x = np.array(probe.x)
    i = int(np.argmax(x))
    # parabola through the three samples around the maximum (sampling error ~ dt^3)
    denom = x[i - 1] - 2 * x[i] + x[i + 1]
    x_max = x[i] - 0.125 * (x[i + 1] - x[i - 1]) ** 2 / denom
    v = engine.velocities()
    v_rebound = float(v[1, 0] - v[0, 0])
    x_ref, v_ref = _pair_ode(m1, m2, k, c, gap, v0, t_end)
    tol = 1e-4
    assert abs(x_max / x_ref - 1) <= tol, f"max elongation {x_max:.9g} m vs ODE {x_ref:.9g} m (rel tol {tol:g})"
    assert abs(v_rebound / v_ref - 1) <= tol, f"rebound velocity {v_rebound:.9g} m/s vs ODE {v_ref:.9g} m/s"
    assert engine.time == pytest.approx(t_end, abs=1e-12)
    assert engine.steps == int(round(t_end / engine.timestep))
    assert engine.problems() is None and engine.warning_count() == 0


def test_hanging_mass_static_elongation():
    """1 kg hanging on EA = 100 N, L0 = 1 m, g = 9.81, critical damping: elongation m g L0 / EA = 0.0981 m,
    tension m g, and the gravity work equals m g times the drop."""
    m, EA, L0 = 1.0, 100.0, 1.0
    k = EA / L0
    c = 2.0 * np.sqrt(k * m)
    net = two_nodes([[0, 0, 0], [0, 0, -L0]], np.zeros((2, 3)), [1.0, m], [True, False], k, c, L0)
    engine = ReferenceEngine(net, timestep=0.1, rtol=RTOL, gravity=(0.0, 0.0, -G))
    engine.advance(100)  # 10 s = 100 time constants
    p = engine.positions()
    elongation = float(-p[1, 2] - L0)
    expected = m * G * L0 / EA
    tol = 1e-4
    assert abs(elongation / expected - 1) <= tol, f"static elongation {elongation:.9g} m vs {expected:.9g} m"
    tension = float(engine.tensions()[0])
    assert abs(tension / (m * G) - 1) <= tol, f"tension {tension:.9g} N vs m g = {m * G:.9g} N"
    assert np.allclose(p[0], 0.0), f"the fixed node moved to {p[0]}"
    w_grav = m * G * elongation
    assert abs(engine.external_work / w_grav - 1) <= 1e-6, (
        f"gravity work {engine.external_work:.9g} J vs m g drop {w_grav:.9g} J"
    )


@pytest.fixture(scope="module")
def s1_run():
    """S1 (40 nodes, 64 threads) for 1.5 s under the Runner (first snaps at ~0.8 s)."""
    from netsim.config_io import load_config
    from netsim.net import build_square_net
    from netsim.sim.runner import Runner

    net = build_square_net(load_config(ROOT / "configs/deploy_5m.yaml"))
    engine = ReferenceEngine(net, timestep=0.01, rtol=RTOL)
    sink = MemorySink()
    result = Runner(engine, net, duration=1.5, output_period=0.01, sinks=[sink]).run(_header())
    return net, engine, sink, result


def test_runner_drives_reference_engine(s1_run):
    net, engine, sink, result = s1_run
    assert result.status == "completed", f"run ended '{result.status}': {result.message}"
    assert result.samples == 151 and len(sink.samples) == 151, f"{result.samples} samples, expected 151"
    assert result.steps == 150 and abs(result.t_end - 1.5) < 1e-12, f"steps {result.steps}, t_end {result.t_end}"
    a = sink.arrays()
    assert a["pos"].shape == (151, net.n_nodes, 3) and a["tension"].shape == (151, net.n_threads)
    assert np.all(a["peak_tension_since_last_N"][1:] >= a["max_tension_N"][1:] - 1e-9), (
        "peak tension since the last sample is below the sampled tension"
    )
    assert a["max_tension_N"].max() > 0, "no thread ever went taut in 1.5 s of S1"


def test_linear_momentum_conserved(s1_run):
    net, _, sink, _ = s1_run
    a = sink.arrays()
    p = linear_momentum(net.masses, a["vel"])
    drift = float(np.abs(p - p[0]).max() / np.linalg.norm(p[0]))
    tol = 1e-9
    assert drift <= tol, f"relative momentum drift {drift:.3g} > {tol:g} (|p0| = {np.linalg.norm(p[0]):.6g} N s)"


def test_work_energy_balance_closes(s1_run):
    net, _, sink, _ = s1_run
    a = sink.arrays()
    ke = a["kinetic_energy_J"]
    work = a["system_constraint_work_J"]
    err = float(np.abs(ke - ke[0] - work).max() / ke[0])
    tol = 1e3 * RTOL
    assert err <= tol, f"max |KE - KE0 - W_thread| / KE0 = {err:.3g} > {tol:g}"
    assert work[-1] < -1e-3 * ke[0], "the threads did no (dissipative) work; no snap was simulated"


def test_mechanical_energy_never_increases(s1_run):
    net, _, sink, _ = s1_run
    a = sink.arrays()
    e = a["system_kinetic_energy_J"] + a["strain_energy_J"]
    e_check = a["kinetic_energy_J"] + strain_energy(a["pos"], net.links, net.rest_length, net.stiffness)
    assert np.allclose(e, e_check, rtol=1e-12), "the published books differ from metrics.energy on the node states"
    tol = 1e3 * RTOL * e[0]
    rise = float(np.max(e - np.minimum.accumulate(e)))
    assert rise <= tol, f"mechanical energy rose by {rise:.3g} J above its running minimum (tol {tol:.3g} J)"
    assert e[-1] < e[0], f"no dissipation: E(1.5 s) = {e[-1]:.9g} J, E0 = {e[0]:.9g} J"


def test_fixed_modes_match_physical_law_where_smooth():
    """Before any thread goes taut the motion is free flight: positions are r0 + v0 t exactly."""
    from netsim.config_io import load_config
    from netsim.net import build_square_net

    net = build_square_net(load_config(ROOT / "configs/deploy_5m.yaml"))
    engine = ReferenceEngine(net, timestep=0.05, rtol=RTOL)
    engine.advance(6)  # 0.3 s, all slack
    err = float(np.abs(engine.positions() - (net.positions + 0.3 * net.velocities)).max())
    assert err <= 1e-12, f"free-flight position error {err:.3g} m"
    assert np.all(engine.tensions() == 0.0)
    assert abs(kinetic_energy(net.masses, engine.velocities()) - kinetic_energy(net.masses, net.velocities)) < 1e-12


def test_no_mujoco_in_reference_package():
    """The reference must be independent of the engine it checks."""
    for path in (ROOT / "netsim" / "reference").glob("*.py"):
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            names = []
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                names = [node.module or ""]
            for n in names:
                assert (
                    not n.startswith("mujoco") and not n.startswith("netsim.sim") and not n.startswith("netsim.scene")
                ), f"{path.name} imports {n}"


def test_compiled_kernels_match_the_numpy_law():
    """The compiled right-hand side and switching functions (netsim.reference.kernels) are the numpy
    ones of netsim.reference.dynamics to round-off, in a frozen mode and with the physical law."""
    from netsim.config_io import load_config
    from netsim.net import build_square_net
    from netsim.reference import kernels
    from netsim.reference.dynamics import NetDynamics

    net = build_square_net(load_config(ROOT / "configs" / "deploy_5m.yaml"))
    dyn = NetDynamics(net, gravity=(0.0, 0.0, -G))
    rng = np.random.default_rng(1)
    y = dyn.pack(
        net.positions * 3.0 + 0.01 * rng.standard_normal(net.positions.shape), rng.standard_normal(net.velocities.shape)
    )
    mode = rng.random(net.n_threads) > 0.3
    args = (dyn.n_free, dyn.ri, dyn.rj, dyn.k, dyn.k_l0, dyn.c, dyn.L0)
    tail = (
        1.0 / dyn.m_free,
        dyn.gravity,
        dyn.m_free,
        dyn.x_fixed.reshape(-1, 3),
        dyn.i_thread_work,
        dyn.i_external_work,
    )
    for physical, m in ((False, mode), (True, None)):
        out = np.empty(dyn.n_state)
        kernels.thread_rhs(y, out, *args, mode, physical, *tail)
        ref = dyn.rhs(y, m)
        err = np.max(np.abs(out - ref)) / np.max(np.abs(ref))
        assert err < 1e-13, f"compiled rhs (physical={physical}) differs by {err:.2e} (relative)"
    g = np.empty(net.n_threads)
    kernels.thread_switching(y, g, *args[:6], dyn.x_fixed.reshape(-1, 3))
    err = np.max(np.abs(g - dyn.switching(y))) / np.max(np.abs(g))
    assert err < 1e-13, f"compiled switching differs by {err:.2e} (relative)"


def test_compiled_stepper_follows_scipy_dop853():
    """The compiled DOP853 stepper and scipy's class integrate S1 (0-1.2 s, through the first snaps)
    to the same trajectory within the tolerance-level difference of two event-located runs."""
    from netsim.config_io import load_config
    from netsim.net import build_square_net

    net = build_square_net(load_config(ROOT / "configs" / "deploy_5m.yaml"))
    runs = {}
    for compiled in (True, False):
        eng = ReferenceEngine(net, timestep=0.01, compiled=compiled)
        eng.advance(120)
        assert eng.problems() is None, eng.problems()
        runs[compiled] = (eng.positions(), eng.thread_work)
    dx = float(np.abs(runs[True][0] - runs[False][0]).max())
    tol = 1e-7  # [m]: rtol 1e-9 on ~3 m, grown through ~30 located snaps
    assert dx < tol, f"compiled vs scipy positions differ by {dx:.2e} m (tol {tol:g} m)"
    dw = abs(runs[True][1] - runs[False][1])
    assert dw < 1e-8, f"thread work differs by {dw:.2e} J"


def test_compiled_locator_finds_the_earliest_switch_of_a_step():
    """Two slack threads go taut inside one step, the one with the higher index first (x = 0.55 of
    the step, between dense samples 0.5 and 0.625) and the other at x = 0.6: the locator must return
    the earlier instant, whatever the order it examines the threads in. (A locator that stopped
    sampling a thread at the best instant found so far missed such switches: S1c drifted by 2 cm.)"""
    from netsim.reference import kernels

    L0, t0, h = 1.0, 0.0, 1e-3
    # threads (0, 1) and (2, 3) along x; node 0 and 2 at rest, nodes 1 and 3 move linearly
    x_start = np.array([L0 - 0.6e-3, L0 - 0.55e-3])  # thread lengths at t0
    dx = np.array([1e-3, 1e-3])  # length change over the step
    pos0 = np.array([[0, 0, 0], [x_start[0], 0, 0], [0, 5, 0], [x_start[1], 5, 0]], float)
    vel = np.zeros((4, 3))
    vel[1, 0], vel[3, 0] = dx[0] / h, dx[1] / h
    n_free = 4
    y0 = np.concatenate([pos0.ravel(), vel.ravel(), [0.0, 0.0]])
    F = np.zeros((7, y0.size))
    F[0, :12] = (vel * h).ravel()  # the interpolant y0 + x F[0]: exact linear motion
    y1 = y0 + F[0]
    ri, rj = np.array([0, 2]), np.array([1, 3])
    k, c = np.array([1e5, 1e5]), np.array([10.0, 10.0])
    kl0 = k * L0
    x_fixed = np.zeros((0, 3))
    g0 = np.empty(2)
    g1 = np.empty(2)
    kernels.thread_switching(y0, g0, n_free, ri, rj, k, kl0, c, x_fixed)
    kernels.thread_switching(y1, g1, n_free, ri, rj, k, kl0, c, x_fixed)
    mode = np.zeros(2, bool)
    t_s = kernels.locate_thread_switch(F, t0, t0 + h, y0, g0, g1, mode, n_free, ri, rj, k, kl0, c, x_fixed)
    expect = t0 + 0.55 * h
    assert abs(t_s - expect) < 1e-12 * h + 1e-15, f"located {t_s:.15g} s, earliest switch at {expect:.15g} s"
