"""One thread in MuJoCo against analytic values (netsim verify cases)."""

import numpy as np
import pytest

from netsim.verify.threads import hanging_mass, thread_pair

G = 9.81
STATIC_TOL = 0.01  # relative, on the static elongation and tension of the hanging mass
PAIR_MOTION_TOL = 0.02  # relative, on the pair's peak stretch and rebound velocity (the step's O(h) error)
TENSION_MAPPING_TOL = 1e-9  # of the peak tension: the engine's tension against k dl + c v (an exact mapping)


def _measured(r) -> dict:
    return {c.quantity: c.measured for c in r.checks}


@pytest.mark.parametrize("law,h", [("implicit", 1e-3), ("implicit", 1e-4), ("predictive", 1e-3), ("explicit", 1e-4)])
def test_hanging_mass_static_elongation(law, h):
    """1 kg on EA = 100 N, L0 = 1 m: Hooke's elongation m g L0 / EA = 0.0981 m, tension m g = 9.81 N."""
    r = hanging_mass(law, h)
    c = _measured(r)
    elongation, tension = 1.0 * G * 1.0 / 100.0, 1.0 * G
    err = abs(c["elongation_m"] - elongation) / elongation
    assert err <= STATIC_TOL, (
        f"{law}, h = {h:g}: elongation {c['elongation_m']:.6g} m vs {elongation:.6g} m ({100 * err:.3g} %)"
    )
    err = abs(c["tension_N"] - tension) / tension
    assert err <= STATIC_TOL, f"{law}, h = {h:g}: tension {c['tension_N']:.6g} N vs {tension:.6g} N ({100 * err:.3g} %)"
    assert r.passed, "; ".join(c.line() for c in r.checks)


def _kelvin_voigt_snap(m1, m2, k, c, v0):
    """(peak stretch [m], rebound relative velocity [m/s]) of two free masses separating at v0 when their
    thread (k, c) goes taut: the damped oscillator x = (v0 / w_d) e^(-s t) sin(w_d t) of the relative
    coordinate (reduced mass mu, s = c / (2 mu)) until its tension k x + c x' falls to zero, after which the
    masses fly apart freely. Closed form: the peak at tan(w_d t) = w_d / s, the release at
    tan(w_d t) = -c w_d / (k - c s) in (pi/2, pi)."""
    mu = m1 * m2 / (m1 + m2)
    s = c / (2 * mu)
    wd = np.sqrt(k / mu - s * s)
    x = lambda t: v0 / wd * np.exp(-s * t) * np.sin(wd * t)  # noqa: E731
    xdot = lambda t: v0 / wd * np.exp(-s * t) * (wd * np.cos(wd * t) - s * np.sin(wd * t))  # noqa: E731
    t_peak = np.arctan2(wd, s) / wd
    t_release = (np.pi - np.arctan2(c * wd, k - c * s)) / wd
    return float(x(t_peak)), float(xdot(t_release))


@pytest.mark.parametrize(
    "law,h",
    [
        pytest.param("predictive", 1e-4, marks=pytest.mark.slow),
        pytest.param("implicit", 1e-4, marks=pytest.mark.slow),
        pytest.param("explicit", 1e-4, marks=pytest.mark.slow),
    ],
)
def test_thread_pair_tension_law_and_motion(law, h):
    """1 kg and 2 kg separating at 1 m/s on a slack thread (k = 100 N/m, c = 2 N s/m): the peak stretch and
    the rebound velocity are the closed-form Kelvin-Voigt snap's (0.06829 m, -0.6995 m/s), and the tension
    is k dl + c v where the law evaluates it."""
    r = thread_pair(law, h)
    c = _measured(r)
    x_peak, v_rebound = _kelvin_voigt_snap(1.0, 2.0, 100.0, 2.0, 1.0)
    err = abs(c["max_elongation_m"] - x_peak) / x_peak
    assert err <= PAIR_MOTION_TOL, (
        f"{law}: peak stretch {c['max_elongation_m']:.6g} m vs {x_peak:.6g} m ({100 * err:.3g} %)"
    )
    err = abs(c["rebound_velocity_m_s"] - v_rebound) / abs(v_rebound)
    assert err <= PAIR_MOTION_TOL, (
        f"{law}: rebound {c['rebound_velocity_m_s']:.6g} m/s vs {v_rebound:.6g} m/s ({100 * err:.3g} %)"
    )
    assert c["tension_law_max_rel_error"] <= TENSION_MAPPING_TOL, (
        f"{law}: the tension departs from k dl + c v by {c['tension_law_max_rel_error']:.3g} of its peak"
    )
    assert r.passed, "; ".join(c.line() for c in r.checks)


@pytest.mark.parametrize(
    "x0,v0", [(-1e-4, -0.01), (-1e-4, 0.0), (-1e-4, 0.02)], ids=["going-slack", "still", "approaching-slowly"]
)
def test_reach_and_retry_rows_meet_an_impulse_within_the_step(x0, v0):
    """A slack thread (x = -0.1 mm) that a force within the step carries taut: with the predictive law's
    reach, or with its retry, the row acts in that step with backward Euler's force,
    f = [K x + (K h + C)(v + h F/m)] / (1 + (K h + C) h / mu), to 1e-9 (the retry takes the step once
    more, and the state it ends in is the reach's to 1e-12); without either the row is absent and the
    thread ends the step stretched with no force (the missed activation). The still thread and the slowly
    approaching one (0 < v < -K x/(K h + C), so b < 0) are the rows no solref expresses: their reference is
    written between MuJoCo's half-steps."""
    import mujoco
    import numpy as np

    from netsim.components.net import NetComponent
    from netsim.scene import names
    from netsim.scene.builder import SceneSettings, build_scene
    from netsim.sim.engine import MujocoEngine
    from netsim.verify.threads import two_nodes

    K, C, L0, m, h, F = 1e4, 10.0, 1.0, 1.0, 1e-3, 200.0
    mu = m / 2.0
    expected = (K * x0 + (K * h + C) * (v0 + h * F / m)) / (1.0 + (K * h + C) * h / mu)
    results = {}
    for mode, reach, retries in (("none", 0.0, 0), ("reach", 1.0, 0), ("retry", 0.0, 2)):
        net = two_nodes([[0, 0, 0], [L0 + x0, 0, 0]], [[0, 0, 0], [v0, 0, 0]], [m, m], [False, False], K, C, L0)
        settings = SceneSettings(timestep=h, thread_law="predictive")
        part = NetComponent(net, "predictive", h, reach_speed=reach, retries=retries)
        engine = MujocoEngine(build_scene(net, settings, [part]))
        d = engine.data
        d.xfrc_applied[mujoco.mj_name2id(engine.model, mujoco.mjtObj.mjOBJ_BODY, names.node_body(1)), 0] = F
        engine.advance(1)
        rows = d.efc_type[: d.nefc] == mujoco.mjtConstraint.mjCNSTR_LIMIT_TENDON
        force = float(d.efc_force[: d.nefc][rows].sum())
        p = engine.positions()
        results[mode] = (force, float(p[1, 0] - p[0, 0] - L0), p.copy(), engine.retried_steps, float(d.time))
    for mode in ("reach", "retry"):
        force, stretch_end = results[mode][:2]
        assert expected > 0 and abs(force - expected) <= 1e-9 * expected, (
            f"{mode} row force {force!r} N against backward Euler's {expected!r} N"
        )
        assert stretch_end > 0, "the case must end the step taut"
    assert results["retry"][3] == 1 and results["reach"][3] == 0, "the retry takes the step exactly once more"
    assert results["retry"][4] == results["none"][4] == h, "a retried step starts again from the saved time"
    moved = np.abs(results["retry"][2] - results["reach"][2]).max()
    assert moved <= 1e-12, f"the retried step ends {moved:.3g} m from the reach's"
    force0, stretch0 = results["none"][:2]
    assert force0 == 0.0 and stretch0 > 0, f"without either: force {force0} N at an end stretch {stretch0:.3g} m"


# a free taut section spinning: the relative gain of its energy over 1 s, with the turning term (measured 5.7e-4
# at 1e-3 s for this case: the O(h^3) the term leaves); without it 0.25
TURNING_ENERGY_TOL = 1e-3


def _spinning_section_energy_gain(h: float, turning: bool, duration: float = 1.0) -> float:
    """E(t_end)/E0 - 1 of two 2 g point masses on a 0.125 m, 4.4e5 N/m undamped thread (a cable-net section),
    spinning at 48 rad/s about their centre from rest length (the thread goes taut at once and carries the
    centripetal pull; no other force, so the energy must stay what it is)."""
    import numpy as np

    from netsim.components.net import NetComponent
    from netsim.scene.builder import SceneSettings, build_scene
    from netsim.sim.engine import MujocoEngine
    from netsim.verify.threads import two_nodes

    l0, m, K, v = 0.125, 2e-3, 4.4e5, 3.0
    net = two_nodes([[-l0 / 2, 0, 0], [l0 / 2, 0, 0]], [[0, -v, 0], [0, v, 0]], [m, m], [False, False], K, 0.0, l0)
    engine = MujocoEngine(
        build_scene(
            net,
            SceneSettings(timestep=h, thread_law="predictive", solver="newton", solver_tolerance=1e-12),
            [NetComponent(net, "predictive", h, turning=turning)],
        )
    )
    engine.advance(int(round(duration / h)))
    x, u = engine.positions(), engine.velocities()
    stretch = max(float(np.linalg.norm(x[1] - x[0])) - l0, 0.0)
    return (0.5 * m * float((u**2).sum()) + 0.5 * K * stretch**2) / (m * v * v) - 1.0


def test_a_spinning_section_keeps_its_energy_with_the_turning_term():
    """MuJoCo's row is the thread's length linearised at the step's start; a turning chord lengthens by
    h^2 |w_perp|^2 / (2 l) more within the step, which no force pays for: the spinning section gains energy,
    at fourth order in h. sim.thread_turning_stretch builds the row for that lengthening too: the gain falls
    below TURNING_ENERGY_TOL and to second order (netsim/laws/tendon_limit.py, "Turning")."""
    plain = {h: _spinning_section_energy_gain(h, False) for h in (1e-3, 5e-4)}
    turned = {h: _spinning_section_energy_gain(h, True) for h in (1e-3, 5e-4)}
    assert plain[1e-3] > 30 * TURNING_ENERGY_TOL, f"the linearised row gains only {plain[1e-3]:.3g}: no effect to fix"
    assert abs(turned[1e-3]) <= TURNING_ENERGY_TOL, (
        f"with the turning term the section still gains {turned[1e-3]:.3g} of its energy in 1 s at 1 ms "
        f"(tolerance {TURNING_ENERGY_TOL:g}; without it {plain[1e-3]:.3g})"
    )
    # the order in h: without the term a halved step gains ~16x less (h^4), with it ~4x (h^2)
    assert plain[1e-3] / plain[5e-4] > 10, plain
    assert 2.5 < turned[1e-3] / turned[5e-4] < 8, turned
