"""One thread in MuJoCo against analytic values and an ODE solution (netsim verify cases)."""
import pytest

from netsim.verify.threads import hanging_mass, thread_pair


@pytest.mark.parametrize("law,h", [("implicit", 1e-3), ("implicit", 1e-4), ("predictive", 1e-3), ("explicit", 1e-4)])
def test_hanging_mass_static_elongation(law, h):
    r = hanging_mass(law, h)
    assert r.passed, "; ".join(c.line() for c in r.checks)  # 1 % on 0.0981 m and 9.81 N


@pytest.mark.parametrize("law,h", [("implicit", 1e-4), ("predictive", 1e-4), ("explicit", 1e-4)])
def test_thread_pair_tension_law_and_motion(law, h):
    r = thread_pair(law, h)
    assert r.passed, "; ".join(c.line() for c in r.checks)  # law and motion within 2 %
    assert r.values["tension_law_max_rel_error"] < 1e-9, "the mapping is exact, not approximate"


def test_reach_row_meets_an_impulse_within_the_step():
    """A slack thread (x = -0.1 mm, closing at 1 cm/s) that a force within the step carries taut: with the
    predictive law's reach its row acts in that step with backward Euler's force,
    f = [K x + (K h + C)(v + h F/m)] / (1 + (K h + C) h / mu), to 1e-9; without it the row is absent and
    the thread ends the step stretched with no force (the missed activation the reach removes)."""
    import mujoco
    import numpy as np

    from netsim.components.net import NetComponent
    from netsim.scene import names
    from netsim.scene.builder import SceneSettings, build_scene
    from netsim.sim.engine import MujocoEngine
    from netsim.verify.threads import _two_nodes

    K, C, L0, m, h, F = 1e4, 10.0, 1.0, 1.0, 1e-3, 200.0
    x0, v0 = -1e-4, -0.01
    mu = m / 2.0
    expected = (K * x0 + (K * h + C) * (v0 + h * F / m)) / (1.0 + (K * h + C) * h / mu)
    results = {}
    for reach in (0.0, 1.0):
        net = _two_nodes([[0, 0, 0], [L0 + x0, 0, 0]], [[0, 0, 0], [v0, 0, 0]], [m, m], [False, False], K, C, L0)
        settings = SceneSettings(timestep=h, thread_law="predictive")
        engine = MujocoEngine(build_scene(net, settings, [NetComponent(net, "predictive", h, reach_speed=reach)]))
        d = engine.data
        d.xfrc_applied[mujoco.mj_name2id(engine.model, mujoco.mjtObj.mjOBJ_BODY, names.node_body(1)), 0] = F
        engine.advance(1)
        rows = d.efc_type[:d.nefc] == mujoco.mjtConstraint.mjCNSTR_LIMIT_TENDON
        force = float(d.efc_force[:d.nefc][rows].sum())
        p = engine.positions()
        results[reach] = (force, float(p[1, 0] - p[0, 0] - L0))
    force, stretch_end = results[1.0]
    assert expected > 0 and abs(force - expected) <= 1e-9 * expected, \
        f"reach row force {force!r} N against backward Euler's {expected!r} N"
    assert stretch_end > 0, "the case must end the step taut"
    force0, stretch0 = results[0.0]
    assert force0 == 0.0 and stretch0 > 0, f"without reach: force {force0} N at an end stretch {stretch0:.3g} m"
