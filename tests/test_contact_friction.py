"""Compliant contact (docs/models/contact.md#normal-force) and friction (F1, F2) of the reference integrator: physical facts."""

import numpy as np
import pytest

from netsim.laws.contact import (
    NORMAL_FORCE_MODELS,
    ContactParams,
    damping_ratio_for_restitution,
    effective_modulus,
    effective_shear_modulus,
    equivalent_radius,
    hertz_max_penetration,
    hertz_stiffness,
    hysteresis_factor,
    intended_restitution,
    normal_force,
    restitution_of_lambda,
    simulate_impact,
    zhang_sharf_z,
)
from netsim.laws.friction import (
    BristleParams,
    bristle_initial_state,
    bristle_law,
    coulomb_sliding_force,
    johnson_tangential_stiffness,
)
from netsim.verify.friction import coulomb_slope_analytic, coulomb_slope_ode, friction_F1, friction_F2

AL_E, AL_NU, AL_G = 69e9, 0.33, 25e9
R_CM = 0.0353  # corner-mass radius of docs/models/contact.md#normal-force [m]
K_AL = float(hertz_stiffness(R_CM, effective_modulus(AL_E, AL_NU, AL_E, AL_NU)))
HC_FAMILY = ["hunt_crossley", "herbert_mcwhannell", "lee_wang", "lankarani_nikravesh", "zhang_sharf"]


# ----------------------------------------------------------------------------- Hertz / materials


def test_published_pair_stiffness_follows_standard_hertz_form():
    published, tol = 9.71e9, 0.005  # 0.5 %: the spec gives R only as "about 0.0353 m"
    err = abs(K_AL - published) / published
    assert err < tol, f"k_bar(Al-Al, R = 0.0353 m) = {K_AL:.4g} N/m vs published {published:.4g} ({100 * err:.2f} %)"
    # netsim combines the moduli harmonically, 1/E* = sum (1 - nu^2)/E: by hand 69e9 / (2 (1 - 0.33^2)) =
    # 3.8716e10 Pa, so 4/3 sqrt(0.0353) E* = 9.6988e9 N/m; not the form printed in the source (E* = sum of
    # E/(1 - nu^2)), which is 4x that for two equal materials and ~4x off the published value
    by_hand = 4 / 3 * np.sqrt(R_CM) * AL_E / (2 * (1 - AL_NU**2))
    assert abs(K_AL - by_hand) <= 1e-12 * by_hand, f"k_bar(Al-Al) = {K_AL!r} N/m vs {by_hand!r} N/m by hand"
    printed = 4 / 3 * np.sqrt(R_CM) * 2 * AL_E / (1 - AL_NU**2)
    assert abs(printed / K_AL - 4.0) <= 1e-12, f"the printed form is {printed / K_AL:.6g} x netsim's, not 4 x"


def test_material_helpers():
    assert float(equivalent_radius(0.1)) == pytest.approx(0.1, rel=1e-15), "sphere-plane R_eq = R"
    assert float(equivalent_radius(0.1, 0.1)) == pytest.approx(0.05, rel=1e-15), "equal spheres R_eq = R/2"
    assert float(effective_modulus(AL_E, AL_NU, AL_E, AL_NU)) == pytest.approx(AL_E / (2 * (1 - AL_NU**2)), rel=1e-14)
    assert float(effective_shear_modulus(AL_G, AL_NU, AL_G, AL_NU)) == pytest.approx(
        AL_G / (2 * (2 - AL_NU)), rel=1e-14
    )
    assert float(hertz_stiffness(R_CM, 1e9, lumping_divisor=10)) == pytest.approx(
        4 / 30 * np.sqrt(R_CM) * 1e9, rel=1e-14
    )
    k_t = float(johnson_tangential_stiffness(R_CM, 1e-6, 7.5e9))
    assert k_t == pytest.approx(8 * np.sqrt(R_CM * 1e-6) * 7.5e9, rel=1e-14), f"k_t = {k_t}"


# ----------------------------------------------------------------------------- restitution


@pytest.mark.parametrize("e", [0.999, 0.95, 0.75, 0.5, 0.2, 0.05, 0.01])
def test_zhang_sharf_root_reproduces_restitution(e):
    z = zhang_sharf_z(e)
    # (for small e the root lies within ~exp(-1/e) of 1/e, so z may round to 1/e itself)
    assert 0.0 < z <= 1.0 / e, f"z = {z} must be the non-trivial root in (0, 1/e = {1 / e})"
    back = restitution_of_lambda(z * 1e9, 1e9, 1.0)
    assert abs(back - e) < 1e-9, f"exact restitution of the Zhang-Sharf lambda = {back!r}, expected {e}"


def test_zhang_sharf_edge_cases():
    assert zhang_sharf_z(1.0) == 0.0, "e = 1 needs no damping"
    with pytest.raises(ValueError):
        zhang_sharf_z(0.0)  # alpha_c v0 = 1: plastic, no finite lambda
    lam = hysteresis_factor("zhang_sharf", K_AL, 0.25, np.array([0.2, 1.0]))
    assert lam.shape == (2,) and np.all(lam > 0), f"vectorised lambda = {lam}"


def test_normal_force_registry_and_sign():
    p = ContactParams(k_bar=K_AL, alpha_c=0.25, delta_max=1e-4, xi=0.1, m_c=0.5)
    for name in NORMAL_FORCE_MODELS:
        f = normal_force(name, np.array([-1e-5, 0.0]), np.array([1.0, 1.0]), 1.0, p)
        assert np.all(f == 0.0), f"{name}: no force without penetration, got {f}"
        pull = normal_force(name, 1e-6, -100.0, 1.0, p)
        if name == "kelvin_voigt":
            assert pull < 0.0, f"linear model must be able to pull: {pull}"
        else:
            assert pull == 0.0, f"{name} must clip at zero, got {pull}"
    with pytest.raises(KeyError):
        normal_force("nope", 1e-5, 0.0, 1.0, p)


M_IMPACT, ALPHA_AL = 0.5, 0.25  # ~ a corner mass on an aluminium target (docs/models/net.md#lumped-masses, §11)


@pytest.mark.parametrize("v0", [0.2, 1.0, 2.0])
@pytest.mark.parametrize("model", list(NORMAL_FORCE_MODELS))
def test_single_impact_restitution(model, v0):
    e_int = float(intended_restitution(ALPHA_AL, v0))
    p = ContactParams(
        k_bar=K_AL,
        alpha_c=ALPHA_AL,
        delta_max=float(hertz_max_penetration(K_AL, M_IMPACT, v0)),
        xi=float(damping_ratio_for_restitution(e_int)),
        m_c=M_IMPACT,
    )
    r = simulate_impact(model, p, M_IMPACT, v0)
    e = r["e"]
    msg = f"{model} v0 = {v0}: e = {e:.6f}, intended 1 - alpha v0 = {e_int:.4f}"
    if model == "kelvin_voigt":
        # xi chosen from e; the (unclipped) half cycle gives it exactly, and the force pulls before separation
        assert abs(e - e_int) < 1e-6, msg
        assert r["force_min_N"] < -0.01 * r["force_max_N"], f"{msg}; min force {r['force_min_N']:.4g} N must be < 0"
        return
    assert r["force_min_N"] >= -1e-9 * r["force_max_N"], f"{msg}; min force {r['force_min_N']:.4g} N must be >= 0"
    # the integration agrees with the exact restitution of the Hunt-Crossley form for this lambda
    e_exact = restitution_of_lambda(hysteresis_factor(model, K_AL, ALPHA_AL, v0), K_AL, v0)
    assert abs(e - e_exact) < 1e-6, f"{msg}; exact HC-form value {e_exact:.6f}"
    if model == "zhang_sharf":
        assert abs(e - e_int) / e_int < 0.01, msg + " (Zhang-Sharf is built to hit it: 1 %)"
    if model in ("hunt_crossley", "herbert_mcwhannell", "lankarani_nikravesh") and e_int >= 0.95:
        assert abs(e - e_int) / e_int < 0.01, msg + " (derived for e -> 1: 1 % at e = 0.95)"


# ----------------------------------------------------------------------------- friction law

P_BR = BristleParams(k_br=5e4, c_br=80.0, mu_s=0.6, mu_k=0.5, v_d=1e-3)


def test_bristle_sliding_force_is_coulomb_along_minus_v():
    rng = np.random.default_rng(1)
    v = rng.normal(size=(200, 3)) * 0.3 + 0.01
    s = rng.normal(size=(200, 3)) * 1e-4  # arbitrary (stale) bristle states
    F_n = rng.uniform(1, 20, 200)
    out = bristle_law(s, v, F_n, P_BR)
    fast = np.linalg.norm(v, axis=1) > P_BR.v_d
    slide = ~out.sticking & fast
    assert slide.sum() > 100, "most samples slide"
    F = out.force[slide]
    ref = coulomb_sliding_force(v[slide], F_n[slide], P_BR.mu_k)
    err = np.abs(F - ref).max() / (P_BR.mu_k * F_n[slide]).min()
    assert err < 1e-12, f"sliding force vs -mu_k F_n v_hat: max relative error {err:.2e}"
    assert np.all(out.s_dot[slide] == 0.0), "sliding bristle does not integrate"
    s_ref = P_BR.mu_k * F_n[slide, None] / P_BR.k_br * v[slide] / np.linalg.norm(v[slide], axis=1)[:, None]
    assert np.allclose(out.s[slide], s_ref, rtol=1e-12, atol=0), "sliding state s = mu F_n/k v_hat"
    st = out.sticking
    assert np.array_equal(out.s_dot[st], v[st]) and np.allclose(out.force[st], -5e4 * s[st] - 80 * v[st])


def test_bristle_initial_state():
    s0, sd0, st = bristle_initial_state(np.array([[0.4, 0.0], [5e-4, 0.0]]), np.array([9.0, 9.0]), P_BR)
    assert not st[0] and st[1], "sliding above v_d, sticking below"
    assert np.allclose(s0[0], [0.5 * 9.0 / 5e4, 0.0]) and np.all(sd0[0] == 0), f"sliding s0 {s0[0]}, s_dot0 {sd0[0]}"
    assert np.all(s0[1] == 0) and np.allclose(sd0[1], [5e-4, 0.0]), f"sticking s0 {s0[1]}, s_dot0 {sd0[1]}"


def test_fixed_step_bristle_law_reproduces_F2_onset():
    """Interface 1 (explicit use of bristle_law): semi-implicit Euler, h = 2e-5 s."""
    m, F_n, h = 2.0, 2.0 * 9.81, 2e-5
    p = BristleParams(5e5, 80.0, 0.5, 0.4, 1e-3)
    x, v, s = np.zeros(2), np.zeros(2), np.zeros(2)
    onset = None
    for i in range(int(0.3 / h)):
        t = i * h
        out = bristle_law(s, v, F_n, p)
        if onset is None and not out.sticking:
            onset = t
        v = v + h * (out.force + np.array([39.24 * t, 0.0])) / m
        x = x + h * v
        s = out.s + h * out.s_dot
    assert onset is not None and abs(onset - 0.25) / 0.25 < 0.04, f"fixed-step slip onset {onset} s vs 0.25 s (4 %)"


# ----------------------------------------------------------------------------- F1 / F2


def test_F1_closed_form_matches_ode():
    a, b = 9.81 * np.sin(np.radians(15)), 0.5 * 9.81 * np.cos(np.radians(15))
    t, x, y, _ = coulomb_slope_analytic(0.4, a, b, 1e-3)
    t2, x2, y2 = coulomb_slope_ode(0.4, a, b, 1e-3)
    for q, u, w in (("t", t, t2), ("x", x, x2), ("y", y, y2)):
        assert abs(u - w) / abs(w) < 1e-7, f"Coulomb slope {q}: closed form {u!r} vs ODE {w!r}"


# F1's ideal-Coulomb reference (1 kg, 15 deg slope, 0.4 m/s across it, mu_k = 0.5), the closed form of
# coulomb_slope_analytic (against its ODE: test_F1_closed_form_matches_ode): it slows to v_d = 1e-3 m/s at
# 0.1179861 s at (18.19132, 6.34700) mm and stops at (18.19132, 6.34723) mm
F1_SLOW_TIME_S = 0.117986102
F1_SLOW_POINT_M = (0.0181913155, 0.0063470004)
F1_STOP_POINT_M = (0.0181913162, 0.0063472278)
STOP_TIME_TOL = 1e-3  # relative: the friction law slides as Coulomb, only event/solver error remains
SLIDE_POINT_TOL_M = 1e-6  # the position when the speed falls to v_d (5e-5 of the 19 mm path)
DIRECTION_TOL_DEG = 1.0  # friction against -v while sliding: a lateral error of sin 1 deg = 1.7 % of mu_k F_n
ONSET_TOL = 0.04  # relative: F2's slip onset against mu_s m g / ramp
SLIDING_FORCE_TOL = 0.02  # relative: F2's sliding friction against mu_k F_n


def _tangential_stiffness(model: str, F_n: float) -> float:
    """k [N/m] of the friction spring: the bristle's 5e4 N/m (F1), or Johnson's k_t = 8 sqrt(R delta) G* of
    the aluminium sphere tip (R = 0.0353 m) on aluminium under F_n, delta = (F_n / k_bar)^(2/3), by hand."""
    if model == "bristle":
        return 5e4
    E_star, G_star = AL_E / (2 * (1 - AL_NU**2)), AL_G / (2 * (2 - AL_NU))
    delta = (F_n / (4 / 3 * np.sqrt(R_CM) * E_star)) ** (2 / 3)
    return 8 * np.sqrt(R_CM * delta) * G_star


@pytest.mark.parametrize("model", ["bristle", pytest.param("johnson", marks=pytest.mark.slow)])
def test_friction_F1(model):
    """F1: the mass slides as Coulomb's and stops where Coulomb's does, within the change of the spring's
    deflection between re-stick and rest, 2 mu_s F_n / k (0.23 mm for the bristle, 1.0 um for Johnson's)."""
    r = friction_F1(model)
    c = {k.quantity: k.measured for k in r.checks}
    err = abs(c["stop_time_s"] - F1_SLOW_TIME_S) / F1_SLOW_TIME_S
    assert err <= STOP_TIME_TOL, f"{model}: slows to v_d at {c['stop_time_s']:.7g} s vs {F1_SLOW_TIME_S} s ({err:.2e})"
    off = np.hypot(r.extra["stop_x_m"] - F1_SLOW_POINT_M[0], r.extra["stop_y_m"] - F1_SLOW_POINT_M[1])
    assert off <= SLIDE_POINT_TOL_M, f"{model}: at v_d the mass is {off:.3g} m from Coulomb's point"
    F_n = 9.81 * np.cos(np.radians(15.0))
    rest_tol = 2 * 0.6 * F_n / _tangential_stiffness(model, F_n)
    off = np.hypot(r.extra["rest_x_m"] - F1_STOP_POINT_M[0], r.extra["rest_y_m"] - F1_STOP_POINT_M[1])
    assert off <= rest_tol, f"{model}: rests {off:.3g} m from Coulomb's stop point (tolerance {rest_tol:.3g} m)"
    assert c["max_direction_error_deg"] <= DIRECTION_TOL_DEG, (
        f"{model}: friction {c['max_direction_error_deg']:.3g} deg off -v while sliding"
    )
    assert c["sticking_at_end"] == 1.0, f"{model}: the mass does not stick at the end (tan 15 deg < mu_s = 0.6)"
    assert r.passed, "; ".join(c.line() for c in r.checks)


@pytest.mark.parametrize("model", ["bristle", "johnson"])
def test_friction_F2(model):
    """F2: 2 kg pulled by 39.24 t N slips when the pull reaches mu_s m g, at 0.5 * 2 * 9.81 / 39.24 = 0.25 s,
    and then slides against mu_k F_n = 7.848 N, opposite its velocity."""
    r = friction_F2(model)
    c = {k.quantity: k.measured for k in r.checks}
    onset = 0.5 * 2.0 * 9.81 / 39.24
    err = abs(c["slip_onset_s"] - onset) / onset
    assert err <= ONSET_TOL, f"{model}: slip onset {c['slip_onset_s']:.6g} s vs {onset:.6g} s ({100 * err:.3g} %)"
    err = abs(c["sliding_friction_over_mu_k_Fn"] - 1.0)
    assert err <= SLIDING_FORCE_TOL, (
        f"{model}: sliding friction {c['sliding_friction_over_mu_k_Fn']:.6g} mu_k F_n at its furthest from mu_k F_n"
    )
    assert c["sliding_direction_error_deg"] <= DIRECTION_TOL_DEG, (
        f"{model}: friction {c['sliding_direction_error_deg']:.3g} deg off -v while sliding"
    )
    assert r.passed, "; ".join(c.line() for c in r.checks)
