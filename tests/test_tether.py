"""Chaser, tether and winch: cable benchmarks, segment-count independence, winch modes,
conservation of the whole system's momentum."""

from pathlib import Path

import numpy as np
import pytest

from netsim import load_config, read_log, simulate
from netsim.verify.cable import cable_B1, cable_B2, cable_B3, cantilever_tip_deflection, hanging_cable, winch_B4

G = 9.81
CONFIGS = Path(__file__).resolve().parents[1] / "configs"


@pytest.mark.parametrize("segments", [4, 10, 25])
def test_hanging_cable_exact_for_any_segment_count(segments):
    """B2 statics: elongation (m g L + rho g L^2/2)/EA and tension m g + rho g L at the winch,
    independent of the discretisation (beads at segment midpoints; springs EA/l in series)."""
    e, t_winch, _ = hanging_cable(1.0, segments)
    assert abs(e - 0.14715) / 0.14715 < 1e-3, f"{segments} segments: elongation {e:.6f} m, expected 0.14715 m"
    assert abs(t_winch - 2 * G) / (2 * G) < 1e-3, f"{segments} segments: tension {t_winch:.4f} N, expected 19.62 N"


def _measured(r) -> dict:
    return {c.quantity: c.measured for c in r.checks}


def _rel(measured: float, expected: float) -> float:
    return abs(measured - expected) / abs(expected)


def test_B1_B2_B4_pass():
    """B1: 1 kg on a 10 g/m cable (EA = 100 N, L0 = 1 m) from a locked winch stretches
    (m g L0 + rho g L0^2 / 2) / EA = 0.09859 m and pulls the winch with (m + rho L0) g = 9.908 N, to 1 %;
    B2: the same on 1 kg/m, 0.14715 m and 19.62 N, to 2 %; B4: a cord reeled in at 0.1 m/s through two
    rings shortens at that rate to 2 %."""
    b1, b2, b4 = _measured(cable_B1()), _measured(cable_B2()), winch_B4()
    B1_TOL, B2_TOL, B4_TOL = 0.01, 0.02, 0.02  # relative
    for name, got, expected, tol in (
        ("B1 elongation [m]", b1["elongation_m"], (1.0 * G + 0.01 * G / 2) / 100.0, B1_TOL),
        ("B1 winch tension [N]", b1["tension_N"], (1.0 + 0.01) * G, B1_TOL),
        ("B2 tip elongation [m]", b2["tip_elongation_m"], (1.0 * G + 1.0 * G / 2) / 100.0, B2_TOL),
        ("B2 winch tension [N]", b2["max_tension_N"], (1.0 + 1.0) * G, B2_TOL),
        ("B4 length rate [m/s]", b4.extra["length_rate_achieved_m_s"], -0.1, B4_TOL),
    ):
        assert _rel(got, expected) <= tol, f"{name}: {got:.6g} vs {expected:.6g} ({100 * _rel(got, expected):.3g} %)"
    assert b4.passed, "; ".join(c.line() for c in b4.checks)


def _run(tmp_path, name, overrides, duration=4.0):
    cfg = load_config(
        CONFIGS / "deploy_5m.yaml",
        [
            "tether.enabled=true",
            "sim.thread_law=predictive",
            "sim.timestep=2e-4",
            f"sim.duration={duration}",
            "tether.segment_length=0.5",
            "tether.max_length=20",
            "output.period=0.01",
            *overrides,
        ],
    )
    run = simulate(cfg, tmp_path / name, progress=False)
    assert run.result.status == "completed", run.result.message
    return run, read_log(tmp_path / name / "run.mcap")


@pytest.fixture(scope="module")
def free_run(tmp_path_factory):
    return _run(tmp_path_factory.mktemp("free"), "free", ["winch.control=D1"])


@pytest.fixture(scope="module")
def locked_run(tmp_path_factory):
    return _run(tmp_path_factory.mktemp("locked"), "locked", ["winch.control=D2", "winch.switch_time=2.0"])


@pytest.fixture(scope="module")
def rate_run(tmp_path_factory):
    """Free spooling, then paying out at 0.2 m/s once the net's centre flies away faster than that
    (from ~2.2 s): the tether is taut, so its length at the winch follows the command."""
    return _run(
        tmp_path_factory.mktemp("rate"),
        "rate",
        ["winch.schedule=[{start: 0, mode: free}, {start: 2.5, mode: rate, rate: 0.2}]"],
        duration=5.0,
    )


@pytest.fixture(scope="module")
def reel_in_run(tmp_path_factory):
    """Free spooling, then reeling in at 1 m/s: beads go back onto the drum."""
    return _run(
        tmp_path_factory.mktemp("reelin"),
        "reelin",
        ["winch.schedule=[{start: 0, mode: free}, {start: 3.0, mode: rate, rate: -1.0}]"],
        duration=5.0,
    )


MOMENTUM_TOL = 1e-9


def test_reel_in_stows_beads(reel_in_run):
    _, log = reel_in_run
    beads = log.channel("tether")["released_beads"]
    assert beads[log.t >= 4.99][-1] < beads[log.t <= 3.0].max(), f"no bead was stowed: {beads[::50]}"


@pytest.mark.parametrize(
    "case",
    [
        "free_run",
        pytest.param("locked_run", marks=pytest.mark.slow),
        pytest.param("rate_run", marks=pytest.mark.slow),
        "reel_in_run",
    ],
)
def test_system_momentum_conserved(case, request):
    run, log = request.getfixturevalue(case)
    drift = run.metrics["momentum_drift_rel"]
    assert drift <= MOMENTUM_TOL, f"{case}: chaser + tether + net momentum drifted by {drift:.3g} (relative)"
    assert run.metrics["mujoco_warnings"] == 0


def test_free_payout_never_pushes(free_run):
    run, log = free_run
    t, w = log.channel("tether"), log.channel("winch")
    assert t["winch_tension_N"].min() >= 0.0, "a free winch pulled negative (pushed the net)"
    assert t["released_beads"][-1] > 3, "the tether paid out"
    assert np.all(np.diff(w["length_m"]) >= 0), "a free winch never reels in"


def test_locked_means_zero_rate(locked_run):
    """A locked drum is a servo at v = 0 of stiffness K_s (netsim.components.winch): under a line
    tension T it gives way by T / K_s and no more (2 T/K_s for a suddenly applied load)."""
    run, log = locked_run
    t = log.channel("tether")
    after = log.t >= 2.0 + 0.011
    length = log.channel("winch")["length_m"][after]  # the drum's position: the paid-out length
    compliance = 2.0 * t["winch_tension_N"][after].max() / load_config(CONFIGS / "deploy_5m.yaml").winch.servo_stiffness
    assert np.ptp(length) <= compliance, (
        f"locked winch length varied by {np.ptp(length):.3g} m > 2 T_max / K_s = {compliance:.3g} m"
    )
    assert t["max_tension_N"][after].max() > 0, "the locked tether holds the net back"


def test_commanded_rate_is_followed(rate_run):
    run, log = rate_run
    m = run.metrics
    after = log.t > 3.0
    gap = np.abs(log.channel("tether")["span_m"][after] - log.channel("winch")["length_m"][after]).max()
    assert gap < 0.01, f"the line must stay (nearly) straight for this check: span differs by {gap:.3g} m"
    assert log.channel("tether")["winch_tension_N"][after].max() > 0
    assert m["winch_rate_error_rel"] <= 0.02, (
        f"achieved {m['winch_rate_achieved_m_s']:.4f} m/s for a {m['winch_rate_commanded_m_s']} m/s command"
    )


def test_tether_changes_the_deployment(free_run, locked_run):
    """Locking the drum at t_w = 2 s caps the line: from then on the port-to-net span stays within the
    paid-out length (plus the line's stretch under load, < 0.1 %), and the net travels less than half
    as far as with free spooling (measured 2.24 m against 6.25 m)."""
    (_, free), (_, locked) = free_run, locked_run
    after = locked.t >= 2.0 + 0.011
    L_locked = locked.channel("winch")["length_m"][after].max()
    span = locked.channel("tether")["span_m"][after].max()
    assert span <= L_locked * (1 + 1e-3), f"the locked line spans {span:.4f} m with {L_locked:.4f} m paid out"
    assert free.channel("winch")["length_m"][-1] > L_locked + 1.0, "the free drum paid out no more than the locked one"
    d_free, d_locked = (r[0].metrics["distance_travelled_m"] for r in (free_run, locked_run))
    assert d_locked < 0.5 * d_free, f"the locked line held the net back only to {d_locked:.3f} m (free: {d_free:.3f} m)"


@pytest.mark.slow  # a scenario-length run or a process-kill regression: the slow tier
def test_cantilever_bending_B3_10N():
    """B3: EI = 50 N m^2, L0 = 1 m, 10 N at the tip, clamped at the winch: F L^3 / (3 EI) = 0.0667 m."""
    delta = cantilever_tip_deflection(10.0, 50.0, 1.0, 10)
    assert abs(delta - 10.0 / 150.0) / (10.0 / 150.0) < 0.02, f"tip deflection {delta:.5f} m, expected 0.06667 m"


@pytest.mark.slow
@pytest.mark.parametrize("segments", [10, 20])
def test_cantilever_B3_all_variants(segments):
    """B3 on 10 and 20 segments: F L^3 / (3 EI) with EI = 50 N m^2 for 10 N and 4 N on 1 m and 10 N on
    0.8 m, to 2 % (linear theory; the 30 N case, 20 % of the length, is reported only)."""
    B3_TOL = 0.02  # relative
    c = _measured(cable_B3(segments))
    for quantity, F, L in (
        ("tip_deflection_m", 10.0, 1.0),
        ("tip_deflection_4N_m", 4.0, 1.0),
        ("tip_deflection_L0.8m_m", 10.0, 0.8),
    ):
        expected = F * L**3 / (3 * 50.0)
        assert _rel(c[quantity], expected) <= B3_TOL, (
            f"{segments} segments, {F:g} N on {L:g} m: tip deflection {c[quantity]:.6g} m vs {expected:.6g} m "
            f"({100 * _rel(c[quantity], expected):.3g} %)"
        )


RELEASE_ENERGY_TOL = 1e-6  # of E0: the kinetic energy all releases and stows on a turning drum add together
ENERGY_RISE_TOL = 1e-3  # of E0: what the books may gain beyond the motor's work and the booked losses


@pytest.fixture(scope="module")
def drum_runs(tmp_path_factory):
    """The free, rate and reel-in runs with the cable wound on a turning drum (winch.spool: drum)."""
    base = tmp_path_factory.mktemp("drum")
    return {
        "free_run": _run(base, "free", ["winch.control=D1", "winch.spool=drum"]),
        "rate_run": _run(
            base,
            "rate",
            ["winch.schedule=[{start: 0, mode: free}, {start: 2.5, mode: rate, rate: 0.2}]", "winch.spool=drum"],
            duration=5.0,
        ),
        "reel_in_run": _run(
            base,
            "reelin",
            ["winch.schedule=[{start: 0, mode: free}, {start: 3.0, mode: rate, rate: -1.0}]", "winch.spool=drum"],
            duration=5.0,
        ),
    }


def _books(case, spool, request):
    run = request.getfixturevalue(case) if spool == "static" else request.getfixturevalue("drum_runs")[case]
    return run[0].metrics


@pytest.mark.parametrize("spool", ["static", pytest.param("drum", marks=pytest.mark.slow)])
@pytest.mark.parametrize("case", ["free_run", "rate_run", "reel_in_run"])
def test_energy_books_close(case, spool, request):
    """Work-energy balance of the whole system (the drum's kinetic energy included) with either spool.
    Static spool: the pick-up's work against rho_l v^2 and the kinetic energy each released bead then
    carries are booked, and together they are a loss (>= 0). Drum: a release moves exactly its share
    of the drum's spin energy into the bead, so releases add no energy; a stow can only lose."""
    m = _books(case, spool, request)
    assert m["energy_balance_rel_error"] <= 1e-5, (
        f"{case}/{spool}: work-energy balance off by {m['energy_balance_rel_error']:.3g}"
    )
    assert m["mechanical_energy_rise_at_releases_rel"] <= ENERGY_RISE_TOL, (
        f"{case}/{spool}: the books gained {m['mechanical_energy_rise_at_releases_rel']:.3g} E0 at bead releases/stows"
    )
    assert m["momentum_drift_rel"] <= MOMENTUM_TOL, f"{case}/{spool}: momentum drifted by {m['momentum_drift_rel']:.3g}"
    if spool == "static":
        assert m["pickup_loss_rel"] > 0.0, f"{case}: the pick-up booked a gain of {-m['pickup_loss_rel']:.3g} E0"
    else:
        assert m["release_energy_gained_rel"] <= RELEASE_ENERGY_TOL, (
            f"{case}/drum: bead releases/stows added {m['release_energy_gained_rel']:.3g} E0 of kinetic energy"
        )


@pytest.mark.parametrize("spool", ["static", pytest.param("drum", marks=pytest.mark.slow)])
@pytest.mark.parametrize("case", ["free_run", "rate_run", "reel_in_run"])
def test_mechanical_energy_never_rises(case, spool, request):
    """The books (kinetic + strain energy, less the motor's work, plus the booked pick-up loss and bending
    dampers' work) never rise by more than ENERGY_RISE_TOL E0 over their running minimum: damping only takes
    energy out. Reeling in at 1 m/s off the static spool the line snaps taut between stows; without the
    tether's bending dampers (tether.bending_damping_ratio 0) its books rose by 1.06e-3 E0 there, with
    them by 2.0e-5 E0."""
    m = _books(case, spool, request)
    assert m["mechanical_energy_max_rise_rel"] <= ENERGY_RISE_TOL, (
        f"{case}/{spool}: mechanical energy (less motor work, plus booked losses) rose by "
        f"{m['mechanical_energy_max_rise_rel']:.3g} E0"
    )


@pytest.mark.slow  # integrates the pick-up ODE and runs the spool: the slow tier
def test_static_spool_pickup_matches_quadrature():
    """netsim verify spool_pickup: a load pulled off a static spool follows
    (m + m_d + rho_l L) dv/dt = F - rho_l v^2 within 1 %, with the loss rho_l/2 int v^3 dt booked;
    off a turning drum it follows the drum's own equation. The check resolves the pick-up force: the
    paid-out length without it differs by far more than the tolerance."""
    from scipy.integrate import solve_ivp

    from netsim.verify.cable import spool_pickup

    SPOOL_TOL = 0.01  # relative, on the paid-out length, speed and loss after 2 s
    r = spool_pickup()
    c = _measured(r)
    # static spool: 1 kg pulled by 10 N off a spool of 0.1 kg (m_d = m_w / 2 = 0.05 kg), rho_l = 0.1 kg/m, 0.5 m
    # out at rest: (m + m_d + rho_l L) v' = F - rho_l v^2, the loss rho_l / 2 int v^3 dt
    F, m, m_d, rho = 10.0, 1.0, 0.05, 0.1
    sol = solve_ivp(
        lambda t, y: [y[1], (F - rho * y[1] ** 2) / (m + m_d + rho * y[0]), 0.5 * rho * y[1] ** 3],
        (0.0, 2.0),
        [0.5, 0.0, 0.0],
        method="DOP853",
        rtol=1e-11,
        atol=1e-12,
    )
    L_exp, v_exp, loss_exp = sol.y[:, -1]
    # turning drum, derived here: the default drum (m_w 0.1 kg, r_w 5 cm, h_w 2 cm, square packing) holds the
    # 19.5 m of 1 mm cable not out at t = 0. The rim speed is v = w r; the drum turns by I dw/dt = T r (a
    # leaving piece takes its own angular momentum) and the line obeys (m + rho L) dv/dt = F - T, with
    # r^2 = r_w^2 + A S / (pi h_w p), I = m_w r_w^2 / 2 + rho S (r_w^2 + r^2) / 2 for S of cable stored
    m_w, r_w, h_w, pack, area, S0 = 0.1, 0.05, 0.02, np.pi / 4, np.pi * 1e-6, 19.5

    def drum(t, y):
        L, v = y
        S = S0 - (L - 0.5)
        r = np.sqrt(r_w**2 + area * S / (np.pi * h_w * pack))
        I_r2 = (0.5 * m_w * r_w**2 + 0.5 * rho * S * (r_w**2 + r**2)) / r**2
        dr_dL = -area / (2.0 * np.pi * h_w * pack * r)  # the windings shrink as the line pays out
        return [v, (F + I_r2 * v * v * dr_dL / r) / (I_r2 + m + rho * L)]

    drum_sol = solve_ivp(drum, (0.0, 2.0), [0.5, 0.0], method="DOP853", rtol=1e-11, atol=1e-12)
    Ld_exp, vd_exp = drum_sol.y[:, -1]
    for quantity, expected in (
        ("static_paid_out_length_m", L_exp),
        ("static_payout_speed_m_s", v_exp),
        ("static_pickup_loss_J", loss_exp),
        ("drum_paid_out_length_m", Ld_exp),
        ("drum_payout_speed_m_s", vd_exp),
    ):
        assert _rel(c[quantity], expected) <= SPOOL_TOL, (
            f"{quantity}: {c[quantity]:.6g} vs {expected:.6g} ({100 * _rel(c[quantity], expected):.3g} %)"
        )
    assert c["drum_release_energy_abs_J"] <= SPOOL_TOL * loss_exp, (
        f"bead releases off the drum booked {c['drum_release_energy_abs_J']:.3g} J (the static loss is {loss_exp:.3g} J)"
    )
    L = r.values["static_paid_out_length_m"]
    assert r.values["static_paid_out_length_ode_without_pickup_force_m"] > 1.1 * L


def test_split_spool_brings_the_cable_energy_it_books():
    """netsim verify spool_split: a load pulled off a split spool (the paid-out cable keeps the line's speed)
    follows (m + m_d + rho_l L) dv/dt = F within 1 %, and the system gains exactly the energy the tether books
    as the release transfer beyond the pull's work. Without that term the books would miss rho_l/2 int v^3 dt,
    half the pull's work here; and the static spool's pick-up force would leave the load 20 % shorter."""
    from scipy.integrate import solve_ivp

    from netsim.verify.cable import spool_split

    SPOOL_TOL = 0.01  # relative, on the paid-out length, speed and booked transfer after 2 s
    BOOKS_TOL = 1e-3  # relative, the energy gained against the booked transfer (release steps, strain)
    r = spool_split()
    c = _measured(r)
    # 1 kg pulled by 10 N, m_d = 0.05 kg, rho_l = 0.1 kg/m, 0.5 m out at rest: (m + m_d + rho_l L) v' = F, the
    # energy the new cable brings rho_l / 2 int v^3 dt
    F, m, m_d, rho = 10.0, 1.0, 0.05, 0.1
    sol = solve_ivp(
        lambda t, y: [y[1], F / (m + m_d + rho * y[0]), 0.5 * rho * y[1] ** 3],
        (0.0, 2.0),
        [0.5, 0.0, 0.0],
        method="DOP853",
        rtol=1e-11,
        atol=1e-12,
    )
    L_exp, v_exp, brought = sol.y[:, -1]
    for quantity, expected in (
        ("split_paid_out_length_m", L_exp),
        ("split_payout_speed_m_s", v_exp),
        ("split_release_energy_J", brought),
    ):
        assert _rel(c[quantity], expected) <= SPOOL_TOL, (
            f"{quantity}: {c[quantity]:.6g} vs {expected:.6g} ({100 * _rel(c[quantity], expected):.3g} %)"
        )
    booked = c["split_release_energy_J"]
    gained = c["split_energy_gained_J"]
    assert _rel(gained, booked) <= BOOKS_TOL, (
        f"the system gained {gained:.6g} J beyond the pull's work, the tether booked {booked:.6g} J "
        f"({_rel(gained, booked):.3g} relative)"
    )
    assert booked > 0.3 * F * (c["split_paid_out_length_m"] - 0.5), "the transfer is not a small term here"
    assert r.extra["static_paid_out_length_ode_m"] < 0.9 * c["split_paid_out_length_m"]


@pytest.mark.slow  # two 6 s runs at 1e-4 s: the slow tier
def test_damped_cantilever_rings_down_at_the_stiffness_proportional_rate():
    """netsim verify damped_cantilever: the clamped tether let go from a static tip deflection rings down
    with the logarithmic decrement 2 pi xi / sqrt(1 - xi^2), xi = beta omega / 2, within 1 %; without its
    bending dampers it decrements by less than a tenth of that; the dampers' booked work is negative."""
    from netsim.verify.cable import damped_cantilever

    DECREMENT_TOL = 0.01  # relative: the explicit dampers' lag over a step and the peaks' refinement
    r = damped_cantilever()
    c = {k.quantity: k for k in r.checks}
    got, want = c["log_decrement"].measured, c["log_decrement"].expected
    assert _rel(got, want) <= DECREMENT_TOL, (
        f"log decrement {got:.5g} against {want:.5g} ({100 * _rel(got, want):.3g} %)"
    )
    assert abs(c["log_decrement_without_dampers"].measured) <= 0.1 * want, c["log_decrement_without_dampers"]
    assert r.extra["damper_work_J"] < 0, r.extra


def test_released_bead_leaves_at_reel_speed():
    """A winch paying out at 2 m/s pushes cable out: a released bead leaves the port with the port's
    velocity plus the drum's surface speed along the line, and the chaser takes the recoil (the
    bodies' momentum is unchanged by the release)."""
    from netsim.sim.simulate import make_engine

    cfg = load_config(
        CONFIGS / "deploy_5m.yaml",
        [
            "tether.enabled=true",
            "sim.timestep=1e-3",
            "tether.segment_length=0.5",
            "tether.max_length=20",
            "winch.control=D6",
        ],
    )
    _, engine, _ = make_engine(cfg)
    engine.advance(300)
    tether, winch, chaser = engine.component("tether"), engine.component("winch"), engine.component("chaser")
    k, speed = tether.released, winch.speed
    assert speed > 1.9, f"the drum is not paying out at the commanded 2 m/s (speed {speed:.3f} m/s)"
    p_before = engine.system_momentum()
    port, v_port = chaser.port_state()
    engine.data.qpos[winch.qadr] = float(tether.held[k + 1]) + 1e-6  # the drum at the next bead's release
    tether.before_step(engine)
    assert tether.released == k + 1
    prev = tether.bead_positions()[-2] if k else tether.node_position()
    e = (prev - port) / np.linalg.norm(prev - port)
    v_rel = tether._bead_velocity(k) - v_port
    assert np.allclose(v_rel, speed * e, rtol=0, atol=1e-12), (
        f"bead left at {v_rel} m/s, drum {speed:.4f} m/s along {e}"
    )
    dp = float(np.linalg.norm(engine.system_momentum() - p_before))
    assert dp <= 1e-12 * max(1.0, float(np.linalg.norm(p_before))), f"the release changed the momentum by {dp:.3g} N s"


def _stand_run(pull, motor_force_limit, schedule, duration=1.0):
    """The winch on the fixed stand (netsim.verify.cable) with a massless cord to a 0.2 kg load pulled
    away by a constant force (no gravity)."""
    from netsim.config import TetherConfig, WinchConfig
    from netsim.verify.cable import _ConstantPull, _run, _tip

    tether = TetherConfig(
        enabled=True, radius=1e-3, young_modulus=1e10, max_length=0.0, segment_length=2.0, bending=False, attach_node=1
    )
    winch = WinchConfig(schedule=schedule, motor_force_limit=motor_force_limit, mass=2.0, radius=0.1)
    # the load 1.5 m out: above the reel-in end stop (min(L0, l_s / 2) = 1 m)
    engine, sink, _ = _run(
        _tip([0.0, 0.0, -1.5], 0.2),
        tether,
        winch,
        1e-3,
        duration,
        gravity=(0.0, 0.0, 0.0),
        extra_controllers=[_ConstantPull([0.0, 0.0, -pull])],
    )
    t = np.array([s.t for s in sink.samples])
    L = sink.series("winch", "length_m")
    slip = sink.series("winch", "slipping")
    return t, L, slip


def test_motor_force_limit_slips():
    """Reeling in at 0.1 m/s: against a 10 N pull a 200 N motor holds the rate; against 50 N a 20 N
    motor slips, pushes its limit and the drum pays out at a = (F - F_max)/(I/r^2 + m) = 25 m/s^2."""
    from netsim.config import WinchPhase

    schedule = (WinchPhase(start=0.0, mode="rate", rate=-0.1),)
    t, L, slip = _stand_run(10.0, 200.0, schedule)
    rate = np.polyfit(t[t > 0.2], L[t > 0.2], 1)[0]
    assert abs(rate + 0.1) <= 0.002 and not slip[t > 0.2].any(), f"a 200 N motor against 10 N: rate {rate:.4f} m/s"
    t, L, slip = _stand_run(50.0, 20.0, schedule, duration=0.3)
    assert slip[t > 0.05].all(), "against 50 N a 20 N motor must slip"
    a = 2.0 * np.polyfit(t[t > 0.05], L[t > 0.05], 2)[0]
    assert abs(a - 25.0) / 25.0 <= 1e-2, (
        f"slipping drum accelerates at {a:.3f} m/s^2, expected (50 - 20)/(1 + 0.2) = 25"
    )


@pytest.fixture(scope="module")
def s3_d6_run(tmp_path_factory):
    cfg = load_config(CONFIGS / "deploy_tether_22m.yaml", ["winch.control=D6", "sim.duration=3"])
    out = tmp_path_factory.mktemp("s3_d6")
    run = simulate(cfg, out, progress=False)
    assert run.result.status == "completed", run.result.message
    return run


def test_s3_d6_books(s3_d6_run):
    m = s3_d6_run.metrics
    assert m["momentum_drift_rel"] <= MOMENTUM_TOL, f"S3 D6: momentum drifted by {m['momentum_drift_rel']:.3g}"
    assert m["tether_length_final_m"] >= 0.1 + 2.0 * 3.0 - 0.05, f"paid out {m['tether_length_final_m']:.3f} m in 3 s"
    assert m["mechanical_energy_rise_at_releases_rel"] <= ENERGY_RISE_TOL, (
        f"S3 D6: releases raised the books by {m['mechanical_energy_rise_at_releases_rel']:.3g} E0"
    )
    assert m["mujoco_warnings"] == 0


def test_pd_on_tension_settles_at_the_analytic_rate():
    """PD on the line tension, dL/dt = K_P (T - T_set), with a load pulled away by a constant F: the
    steady state has no acceleration, so T = F and the drum pays out at K_P (F - T_set). With a
    tension limit below F the winch locks while the tension exceeds it (docs/models/chaser_tether_winch.md#chaser) and pays out only
    in the dips of the load's bounce on the stiff cord: far less."""
    from netsim.config import WinchPhase

    schedule = (WinchPhase(start=0.0, mode="pd"),)
    kp, F, T_set = 0.05, 10.0, 5.0

    def run(limit):
        from netsim.config import TetherConfig, WinchConfig
        from netsim.verify.cable import _ConstantPull, _run, _tip

        tether = TetherConfig(
            enabled=True,
            radius=1e-3,
            young_modulus=1e10,
            max_length=0.0,
            segment_length=2.0,
            bending=False,
            attach_node=1,
        )
        winch = WinchConfig(
            schedule=schedule,
            mass=2.0,
            radius=0.1,
            pd_quantity="tether_tension",
            pd_setpoint=T_set,
            pd_kp=kp,
            tension_limit=limit,
        )
        _, sink, _ = _run(
            _tip([0.0, 0.0, -1.5], 0.2),
            tether,
            winch,
            1e-3,
            2.0,
            gravity=(0.0, 0.0, 0.0),
            extra_controllers=[_ConstantPull([0.0, 0.0, -F])],
        )
        t = np.array([s.t for s in sink.samples])
        L = sink.series("winch", "length_m")
        return t, L

    t, L = run(None)
    rate = np.polyfit(t[t > 1.0], L[t > 1.0], 1)[0]
    assert abs(rate - kp * (F - T_set)) <= 1e-3 * kp * (F - T_set), (
        f"PD pay-out {rate:.5f} m/s, expected K_P (F - T_set) = {kp * (F - T_set):.5f} m/s"
    )
    t, L = run(8.0)
    locked_rate = np.polyfit(t[t > 1.0], L[t > 1.0], 1)[0]
    assert locked_rate <= 0.25 * rate, f"with the tension lock the drum still paid out {locked_rate:.4f} m/s"


@pytest.mark.parametrize("timestep", [1e-3, 2e-4])
def test_a_taut_line_takes_each_bead_back_with_its_kinetic_energy_at_the_reel_speed(timestep):
    """Pay-out, then reel-in, at 0.5 m/s against a steady 5 N pull: each bead leaves and returns moving with the
    line, so each release gives it, and each stow takes from it, m_b v^2 / 2 (to 1 %), and the tension is the
    pull (to 5 %) (netsim.verify.cable.winch_reel_in). A reel-in that meets a slack line instead stops
    beads that whip on their tension-only rows (docs/scenarios/s06.md)."""
    from netsim.verify.cable import winch_reel_in

    r = winch_reel_in(timestep)
    assert r.extra["stows"] >= 2 and r.extra["releases"] >= 2, f"the stand moved too few beads: {r.extra}"
    failed = [c.line() for c in r.checks if not c.passed]
    assert not failed, f"h = {timestep:g} s: " + "; ".join(failed)
