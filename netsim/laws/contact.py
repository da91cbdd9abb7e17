"""Compliant normal-contact force models of docs/models/contact.md#normal-force, pure numpy/scipy (no MuJoCo).

Everything is SI: lengths [m], speeds [m/s], forces [N], moduli [Pa], stiffness ``k_bar`` of a
Hertz law [N/m^n] (n = 1.5: N/m^1.5), hysteresis factor ``lambda`` [N s/m^(n+1)], restitution
slope ``alpha_c`` [s/m] (restitution law e = 1 - alpha_c v0).

Sign conventions: ``delta`` > 0 is the penetration (overlap) of the two bodies, ``delta_dot`` its
rate (> 0 while approaching / compressing, < 0 while separating), ``v0`` > 0 the normal approach
speed at the start of the impact (delta = 0), held constant for the whole impact. The force is the
repulsive normal force magnitude: it pushes the bodies apart when positive; a negative value pulls.

Models (selectable by name in :data:`NORMAL_FORCE_MODELS`, all ``F_n(delta, delta_dot, v0, params)``):

* ``kelvin_voigt`` (linear): ``F_n = k_c delta + c_c delta_dot``, ``k_c = k_bar (2 delta_max/3)^(n-1)``,
  ``c_c = 2 xi sqrt(m_c k_c)``. NOT clipped: near the end of the restitution phase ``k_c delta`` is
  small while ``c_c delta_dot`` is negative, so the force pulls (the known artefact).
* Hunt-Crossley family, ``F_n = max(0, k_bar delta^n + lambda delta^n delta_dot)`` with lambda from
  the restitution law ``e = 1 - alpha_c v0``:

  ===================== ==================================================================
  hunt_crossley          lambda = 1.5 alpha_c k_bar
  herbert_mcwhannell     lambda = 1.5 alpha_c k_bar / (1 - alpha_c v0 + alpha_c^2 v0^2)
  lee_wang               lambda = 0.75 alpha_c k_bar
  lankarani_nikravesh    lambda = 1.5 alpha_c k_bar (1 - alpha_c v0 / 2)
  zhang_sharf            k_bar ln[(lambda v0 + k_bar)/(-lambda (1 - alpha_c v0) v0 + k_bar)]
                         - 2 lambda v0 + alpha_c lambda v0^2 = 0
  ===================== ==================================================================

Exact restitution of the Hunt-Crossley form (used to build Zhang-Sharf and to predict the others).
For ``m delta_ddot = -delta^n (k + lambda delta_dot)`` with constant lambda, dividing by delta_dot
and integrating gives ``int u/(k + lambda u) du = -int delta^n d delta / m``; the compression
(u: v0 -> 0) and restitution (u: 0 -> -e v0) phases cover the same delta range, hence
``int_{-e v0}^{v0} u/(k + lambda u) du = 0``, i.e. with ``z = lambda v0 / k``::

    g(z, e) = ln[(1 + z)/(1 - e z)] - (1 + e) z = 0.

This is independent of n and of the mass. With e = 1 - alpha_c v0 it is exactly the Zhang-Sharf
equation (divided by k), so Zhang-Sharf reproduces e = 1 - alpha_c v0 exactly, and
:func:`restitution_of_lambda` gives the restitution each other model actually achieves. The
velocity never crosses -k/lambda during restitution (there du/d delta = 0), so a Hunt-Crossley force
starting at delta = 0 never becomes negative; the clip at zero only matters for contacts that start
with an overlap or with a lambda changed mid-impact.

Root choice for Zhang-Sharf: z = 0 (lambda = 0) is always a root of g(., e). For 0 < e < 1,
g(z) ~ -(1 - e^2) z^2 / 2 < 0 for small z > 0 and g -> +inf as z -> 1/e (the restitution force
k + lambda u would reach zero at u = -e v0). Since g'(0) = 0 and g''(z) = e^2/(1 - e z)^2 - 1/(1 + z)^2
changes sign once (at z = (1 - e)/(2 e)), g first decreases then increases: exactly one root in
(0, 1/e), and that is the physical one (positive damping, force >= 0 throughout the impact). It is found
with Brent's method in the variable w = -ln(1 - e z) (which resolves roots within exp(-1/e) of 1/e
for small e), bracketed by halving from z = 0.75 (1 - e) until g < 0 and doubling until g > 0. e = 1 gives lambda = 0; e <= 0 (alpha_c v0 >= 1)
has no finite solution (a plastic impact) and raises ValueError.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy.optimize import brentq

# ----------------------------------------------------------------------------- material helpers


def effective_modulus(E1, nu1, E2, nu2):
    """Hertz effective modulus E* [Pa]: 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2 (standard form).

    E1, E2: Young's moduli [Pa]; nu1, nu2: Poisson ratios [-]. Vectorised (numpy broadcasting).
    (The source prints the sum of E/(1 - nu^2), about 4x larger for equal materials; its published
    pair stiffnesses follow the standard form, see tests/test_contact_friction.py.)
    """
    E1, nu1, E2, nu2 = (np.asarray(a, dtype=float) for a in (E1, nu1, E2, nu2))
    return 1.0 / ((1.0 - nu1**2) / E1 + (1.0 - nu2**2) / E2)


def effective_shear_modulus(G1, nu1, G2, nu2):
    """Mindlin/Johnson effective shear modulus G* [Pa] = [(2 - nu1)/G1 + (2 - nu2)/G2]^-1."""
    G1, nu1, G2, nu2 = (np.asarray(a, dtype=float) for a in (G1, nu1, G2, nu2))
    return 1.0 / ((2.0 - nu1) / G1 + (2.0 - nu2) / G2)


def equivalent_radius(R1, R2=np.inf):
    """R_eq = R1 R2 / (R1 + R2) [m]; R2 = inf (default) is a plane, giving R_eq = R1."""
    R1 = np.asarray(R1, dtype=float)
    R2 = np.asarray(R2, dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        inv = 1.0 / R1 + np.where(np.isinf(R2), 0.0, 1.0 / R2)
    return 1.0 / inv


def hertz_stiffness(R_eq, E_star, lumping_divisor=1.0):
    """Hertz sphere contact stiffness k_bar = 4/3 sqrt(R_eq) E* / lumping_divisor [N/m^1.5].

    R_eq [m]: equivalent radius (the sphere radius for sphere-plane); E_star [Pa]: effective
    modulus. ``lumping_divisor``: the source divides Hertz stiffnesses by 10 to compensate the
    lumping of mass at the nodes (docs/models/contact.md#normal-force); default 1 (pure Hertz).
    """
    return 4.0 / 3.0 * np.sqrt(np.asarray(R_eq, dtype=float)) * np.asarray(E_star, dtype=float) / lumping_divisor


def hertz_max_penetration(k_bar, m, v0, n=1.5):
    """Maximum penetration [m] of an undamped Hertz impact (F = k_bar delta^n), mass m [kg], speed v0:
    delta_max = ((n + 1) m v0^2 / (2 k_bar))^(1/(n+1)) (= (5 m v0^2 / (4 k_bar))^0.4 for n = 1.5)."""
    return ((n + 1.0) * np.asarray(m, float) * np.asarray(v0, float) ** 2 / (2.0 * np.asarray(k_bar, float))) ** (
        1.0 / (n + 1.0)
    )


def hertz_penetration(F_n, k_bar, n=1.5):
    """Static penetration [m] under a normal load F_n [N]: delta = (F_n / k_bar)^(1/n)."""
    return (np.asarray(F_n, float) / np.asarray(k_bar, float)) ** (1.0 / n)


# ----------------------------------------------------------------------------- parameters


@dataclass(frozen=True)
class ContactParams:
    """Parameters of one contact pair.

    k_bar: Hertz stiffness [N/m^n]; alpha_c: restitution slope [s/m] (e = 1 - alpha_c v0);
    n: force exponent (1.5 = Hertz). Linear Kelvin-Voigt only: delta_max [m] (the penetration
    at which the linear spring is matched to the Hertz law), xi [-] damping ratio, m_c [kg]
    (m_i for sphere-plane, the reduced mass for sphere-sphere).
    """

    k_bar: float
    alpha_c: float = 0.0
    n: float = 1.5
    delta_max: float | None = None
    xi: float = 0.0
    m_c: float | None = None


# ----------------------------------------------------------------------------- restitution relations


def _g(z: float, e: float) -> float:
    """g(z, e) = ln[(1 + z)/(1 - e z)] - (1 + e) z (see the module docstring)."""
    return np.log1p(z) - np.log1p(-e * z) - (1.0 + e) * z


@lru_cache(maxsize=4096)
def zhang_sharf_z(e: float) -> float:
    """Dimensionless Zhang-Sharf damping z = lambda v0 / k_bar achieving restitution e exactly.

    The nontrivial root of g(z, e) = 0 in (0, 1/e); see the module docstring for the root choice.
    e = 1 -> 0; e <= 0 or e > 1 -> ValueError.
    """
    e = float(e)
    if not 0.0 < e <= 1.0:
        raise ValueError(f"restitution e = {e} outside (0, 1]: alpha_c v0 must be < 1 for Zhang-Sharf")
    if e == 1.0:
        return 0.0

    # Solve in w = -ln(1 - e z) in (0, inf): for small e the root lies within ~exp(-1/e) of 1/e,
    # which z cannot resolve in floating point but w can.
    def gw(w):
        z = -np.expm1(-w) / e
        return np.log1p(z) + w - (1.0 + e) * z

    lo = -np.log1p(-e * min(0.75 * (1.0 - e), 0.5 / e))
    while gw(lo) >= 0.0:  # halve towards 0, where g ~ -(1 - e^2) z^2 / 2 < 0
        lo *= 0.5
        if lo < 1e-300:
            raise RuntimeError(f"no bracket for the Zhang-Sharf root at e = {e}")
    hi = 2.0 * lo
    while gw(hi) <= 0.0:
        hi *= 2.0
    w = brentq(gw, lo, hi, xtol=1e-300, rtol=4 * np.finfo(float).eps, maxiter=500)
    return float(-np.expm1(-w) / e)


def restitution_of_lambda(lam, k_bar, v0):
    """Exact coefficient of restitution [-] of a Hunt-Crossley-form impact with constant lambda:
    the root e in (0, min(1, 1/z)) of g(z, e) = 0, z = lambda v0 / k_bar. Vectorised via a loop."""
    lam, k_bar, v0 = np.broadcast_arrays(np.asarray(lam, float), np.asarray(k_bar, float), np.asarray(v0, float))
    out = np.empty(lam.shape)
    for idx in np.ndindex(lam.shape):
        z = lam[idx] * v0[idx] / k_bar[idx]
        if z <= 0.0:
            out[idx] = 1.0
            continue
        top = min(1.0, 1.0 / z) * (1.0 - 1e-14)
        f = lambda e: _g(z, e)  # noqa: E731, B023  (used in this iteration only; increasing in e, < 0 at e = 0)
        out[idx] = brentq(f, 0.0, top, xtol=1e-300, rtol=4 * np.finfo(float).eps) if f(top) > 0 else top
    return out if out.ndim else float(out)


def damping_ratio_for_restitution(e):
    """Damping ratio xi [-] of a linear spring-dashpot whose (unclipped) half-cycle contact has
    restitution e: e = exp(-pi xi / sqrt(1 - xi^2))  ->  xi = -ln e / sqrt(pi^2 + ln^2 e)."""
    le = np.log(np.asarray(e, float))
    return -le / np.sqrt(np.pi**2 + le**2)


# ----------------------------------------------------------------------------- hysteresis factors


def _lam_hunt_crossley(k_bar, alpha_c, v0):
    return 1.5 * alpha_c * k_bar * np.ones_like(np.asarray(v0, float))


def _lam_herbert_mcwhannell(k_bar, alpha_c, v0):
    av = alpha_c * np.asarray(v0, float)
    return 1.5 * alpha_c * k_bar / (1.0 - av + av**2)


def _lam_lee_wang(k_bar, alpha_c, v0):
    return 0.75 * alpha_c * k_bar * np.ones_like(np.asarray(v0, float))


def _lam_lankarani_nikravesh(k_bar, alpha_c, v0):
    return 1.5 * alpha_c * k_bar * (1.0 - alpha_c * np.asarray(v0, float) / 2.0)


def _lam_zhang_sharf(k_bar, alpha_c, v0):
    k_bar, alpha_c, v0 = np.broadcast_arrays(
        np.asarray(k_bar, float), np.asarray(alpha_c, float), np.asarray(v0, float)
    )
    out = np.empty(v0.shape)
    for idx in np.ndindex(v0.shape):
        v = float(v0[idx])
        out[idx] = 0.0 if v <= 0.0 else zhang_sharf_z(1.0 - float(alpha_c[idx]) * v) * float(k_bar[idx]) / v
    return out if out.ndim else float(out)


HYSTERESIS_FACTORS: dict[str, Callable] = {
    "hunt_crossley": _lam_hunt_crossley,
    "herbert_mcwhannell": _lam_herbert_mcwhannell,
    "lee_wang": _lam_lee_wang,
    "lankarani_nikravesh": _lam_lankarani_nikravesh,
    "zhang_sharf": _lam_zhang_sharf,
}


def hysteresis_factor(model: str, k_bar, alpha_c, v0):
    """lambda [N s/m^(n+1)] of a Hunt-Crossley-family ``model`` for impact speed v0 [m/s] (> 0).
    Compute it once per impact and keep it (it depends on v0 only, not on the current state)."""
    return HYSTERESIS_FACTORS[model](k_bar, alpha_c, v0)


# ----------------------------------------------------------------------------- normal-force laws


def kelvin_voigt_coefficients(params: ContactParams):
    """(k_c [N/m], c_c [N s/m]) of the linear model: k_c = k_bar (2 delta_max/3)^(n-1),
    c_c = 2 xi sqrt(m_c k_c)."""
    if params.delta_max is None or params.m_c is None:
        raise ValueError("kelvin_voigt needs ContactParams.delta_max and .m_c")
    k_c = params.k_bar * (2.0 * params.delta_max / 3.0) ** (params.n - 1.0)
    return k_c, 2.0 * params.xi * np.sqrt(params.m_c * k_c)


def kelvin_voigt_force(delta, delta_dot, v0, params: ContactParams):
    """Linear spring-dashpot normal force [N] for delta > 0 (0 where delta <= 0). Not clipped:
    it pulls (F_n < 0) when c_c delta_dot < -k_c delta. v0 is unused (kept for the common signature)."""
    delta = np.asarray(delta, float)
    k_c, c_c = kelvin_voigt_coefficients(params)
    return np.where(delta > 0.0, k_c * delta + c_c * np.asarray(delta_dot, float), 0.0)


def _hc_family(model: str) -> Callable:
    def force(delta, delta_dot, v0, params: ContactParams):
        delta = np.asarray(delta, float)
        lam = hysteresis_factor(model, params.k_bar, params.alpha_c, v0)
        dn = np.where(delta > 0.0, np.abs(delta), 0.0) ** params.n
        return np.maximum(0.0, dn * (params.k_bar + lam * np.asarray(delta_dot, float)))

    force.__name__ = f"{model}_force"
    force.__doc__ = (
        f"{model} normal force [N]: max(0, k_bar delta^n + lambda delta^n delta_dot), lambda "
        f"from v0 [m/s] (see module docstring); 0 where delta <= 0. Never pulls."
    )
    return force


NORMAL_FORCE_MODELS: dict[str, Callable] = {"kelvin_voigt": kelvin_voigt_force}
NORMAL_FORCE_MODELS.update({name: _hc_family(name) for name in HYSTERESIS_FACTORS})

hunt_crossley_force = NORMAL_FORCE_MODELS["hunt_crossley"]
herbert_mcwhannell_force = NORMAL_FORCE_MODELS["herbert_mcwhannell"]
lee_wang_force = NORMAL_FORCE_MODELS["lee_wang"]
lankarani_nikravesh_force = NORMAL_FORCE_MODELS["lankarani_nikravesh"]
zhang_sharf_force = NORMAL_FORCE_MODELS["zhang_sharf"]


def normal_force(model: str, delta, delta_dot, v0, params: ContactParams):
    """Dispatch to ``NORMAL_FORCE_MODELS[model]``; see the module docstring."""
    try:
        f = NORMAL_FORCE_MODELS[model]
    except KeyError:
        raise KeyError(f"unknown contact model {model!r}; choose from {sorted(NORMAL_FORCE_MODELS)}") from None
    return f(delta, delta_dot, v0, params)


def intended_restitution(alpha_c, v0):
    """The restitution law of docs/models/contact.md#normal-force: e = 1 - alpha_c v0 [-]."""
    return 1.0 - np.asarray(alpha_c, float) * np.asarray(v0, float)


# ----------------------------------------------------------------------------- 1-D impact


def simulate_impact(
    model: str, params: ContactParams, m: float, v0: float, rtol: float = 1e-11, n_samples: int = 4001
) -> dict:
    """Integrate one sphere-plane impact in 1-D: m delta_ddot = -F_n(delta, delta_dot, v0), from
    delta = 0, delta_dot = v0 [m/s] > 0 until separation (delta back to 0), mass m [kg].

    Returns {"e": achieved restitution -delta_dot_end / v0, "contact_time_s", "delta_max_m",
    "force_min_N" (minimum force while in contact, end point included), "force_max_N",
    "t", "delta", "delta_dot", "force" (dense samples)}.
    """
    f = NORMAL_FORCE_MODELS[model]
    d_scale = float(hertz_max_penetration(params.k_bar, m, v0, params.n))
    t_scale = d_scale / v0

    def rhs(t, y):
        return [y[1], -float(f(y[0], y[1], v0, params)) / m]

    def separation(t, y):
        return y[0]

    # scipy's solve_ivp reads its event options as attributes set on the function
    separation.terminal, separation.direction = True, -1  # type: ignore[attr-defined]
    from scipy.integrate import solve_ivp

    sol = solve_ivp(
        rhs,
        (0.0, 100.0 * t_scale),
        [0.0, v0],
        method="DOP853",
        rtol=rtol,
        atol=[1e-3 * rtol * d_scale, 1e-3 * rtol * v0],
        events=separation,
        dense_output=True,
        max_step=t_scale / 50,
    )
    if not sol.t_events[0].size:
        raise RuntimeError(f"{model}: no separation within {100 * t_scale:g} s")
    t_sep = float(sol.t_events[0][0])
    y_sep = sol.y_events[0][0]
    t = np.linspace(0.0, t_sep, n_samples)
    Y = sol.sol(t)
    Y[:, -1] = y_sep
    delta = np.maximum(Y[0], 0.0)
    force = np.array([float(f(d, dd, v0, params)) for d, dd in zip(Y[0], Y[1])])
    # the force law at the separation instant itself, evaluated just inside the contact
    f_end = float(f(max(y_sep[0], 0.0) + 1e-12 * d_scale, y_sep[1], v0, params))
    return {
        "e": float(-y_sep[1] / v0),
        "contact_time_s": t_sep,
        "delta_max_m": float(delta.max()),
        "force_min_N": float(min(force[1:-1].min(), f_end)),
        "force_max_N": float(force.max()),
        "t": t,
        "delta": Y[0],
        "delta_dot": Y[1],
        "force": force,
    }
