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
