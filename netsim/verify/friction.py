"""Friction verification cases F1 and F2 of docs/models/contact.md#normal-force (pure numpy/scipy, no MuJoCo).

A point mass on a plane with one friction contact, integrated in the plane (2-D tangential motion,
constant normal force) by an event-driven adaptive integrator: the friction law is frozen in a mode
(sticking/sliding, mu regime) during each solve_ivp segment, the switching functions of
:func:`netsim.laws.friction.bristle_switching` end a segment, and
:func:`netsim.laws.friction.bristle_decide` applies the physical law at the switching instant.

Friction models (``model``):

* ``bristle``: damped bristle with the case's k_br, c_br.
* ``bristle_undamped``: the same with c_br = 0.
* ``johnson``: Johnson micro-slip (undamped tangential spring k_t = 8 sqrt(R_eq delta) G*) of a
  Hertzian sphere-on-plane contact: an aluminium sphere of radius R = 0.0353 m (the corner-mass
  radius of docs/models/contact.md#normal-force) on an aluminium plane, E = 69 GPa, nu = 0.33, G = 25 GPa (docs/models/targets.md#target-bodies), no
  lumping divisor; the penetration is the static Hertz one under the case's normal force,
  delta = (F_n / k_bar)^(2/3). The point mass does not roll (only its contact tip is a sphere).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from scipy.integrate import solve_ivp

from netsim.laws.contact import effective_modulus, effective_shear_modulus, hertz_penetration, hertz_stiffness
from netsim.laws.friction import (
    BristleParams,
    bristle_decide,
    bristle_initial_state,
    bristle_mode_force,
    bristle_slide_deflection,
    bristle_switching,
    bristle_switching_directions,
    bristle_trial_force,
    johnson_params,
    regime_coefficient,
)
from netsim.verify.checks import CaseResult, Check

G = 9.81
# Johnson set-up: aluminium sphere tip on an aluminium plane (docs/models/contact.md#normal-force, §11)
JOHNSON_R = 0.0353
AL_E, AL_NU, AL_G = 69e9, 0.33, 25e9
FRICTION_MODELS = ("bristle", "bristle_undamped", "johnson")


def _params(model: str, k_br, c_br, mu_s, mu_k, v_d, F_n) -> tuple[BristleParams, dict]:
    base = BristleParams(k_br=k_br, c_br=c_br, mu_s=mu_s, mu_k=mu_k, v_d=v_d)
    if model == "bristle":
        return base, {}
    if model == "bristle_undamped":
        return replace(base, c_br=0.0), {}
    if model == "johnson":
        k_bar = float(hertz_stiffness(JOHNSON_R, effective_modulus(AL_E, AL_NU, AL_E, AL_NU)))
        delta = float(hertz_penetration(F_n, k_bar))
        G_star = float(effective_shear_modulus(AL_G, AL_NU, AL_G, AL_NU))
        p = johnson_params(JOHNSON_R, delta, G_star, mu_s, mu_k, v_d)
        return p, {
            "johnson_R_m": JOHNSON_R,
            "johnson_k_bar_N_m1.5": k_bar,
            "johnson_delta_m": delta,
            "johnson_G_star_Pa": G_star,
            "johnson_k_t_N_m": float(p.k_br),
        }
    raise KeyError(f"unknown friction model {model!r}; choose from {FRICTION_MODELS}")


def simulate_planar_contact(
    m, F_n, p: BristleParams, x0, v0, t_end, g_t=(0.0, 0.0), f_ext=None, rtol=1e-10, atol=1e-13, max_events=20000
):
    """Point mass m [kg] sliding on a plane: m a = F_friction + f_ext(t) + m g_t, constant F_n [N].

    x0, v0: [2] initial in-plane position [m] and velocity [m/s]; g_t: [2] in-plane gravity [m/s^2];
    f_ext: callable t -> [2] applied force [N]. Returns (segments, events): segments is a list of
    (OdeSolution, t0, t1, sticking, fast), events a list of (t, kind, sticking, fast) after each
    mode decision (kind 0: mu regime, 1: stick limit / slip re-alignment).
    """
    g_t = np.asarray(g_t, float)
    f_ext = f_ext or (lambda t: np.zeros(2))
    v0 = np.asarray(v0, float)
    s0, _, sticking = bristle_initial_state(v0, F_n, p)
    fast = bool(np.linalg.norm(v0) > p.v_d)
    sticking = bool(sticking)
    y = np.concatenate([np.asarray(x0, float), v0, s0])
    t = 0.0
    segments, events = [], [(0.0, -1, sticking, fast)]
    stalls = 0

    def rhs(t, y, st, fa):
        F, s_dot = bristle_mode_force(y[4:6], y[2:4], F_n, st, fa, p)
        return np.concatenate([y[2:4], (F + f_ext(t)) / m + g_t, s_dot])

    while t < t_end:
        dirs = bristle_switching_directions(sticking, fast)
        evs = []
        for i in range(2):
            ev = (lambda i: lambda t, y, st, fa: bristle_switching(y[4:6], y[2:4], F_n, st, fa, p)[i])(i)  # noqa: B023
            # scipy's solve_ivp reads its event options as attributes set on the function
            ev.terminal, ev.direction = True, float(dirs[i])  # type: ignore[attr-defined]
            evs.append(ev)
        sol = solve_ivp(
            rhs,
            (t, t_end),
            y,
            method="DOP853",
            rtol=rtol,
            atol=atol,
            events=evs,
            dense_output=True,
            args=(sticking, fast),
        )
        if sol.status < 0:
            raise RuntimeError(sol.message)
        t_new = float(sol.t[-1])
        segments.append((sol.sol, t, t_new, sticking, fast))
        if sol.status == 0:
            break
        kind = 0 if sol.t_events[0].size else 1
        y = sol.y_events[kind][0].copy()
        t_new = float(sol.t_events[kind][0])
        stalls = stalls + 1 if t_new - t < 1e-12 else 0
        if stalls > 50 or len(events) > max_events:
            raise RuntimeError(f"friction mode switching stalls at t = {t_new}")
        if np.linalg.norm(y[2:4]) < 1e-9 * p.v_d:
            # the slip has stopped (a sliding contact's v_t . s crossed zero by v_t -> 0): take v_t = 0
            # exactly, so that slip directions are not taken from rounding noise
            y[2:4] = 0.0
        s, v = y[4:6], y[2:4]
        new_fast = (not fast) if kind == 0 else None
        s_new, st_new, fa_new = bristle_decide(s, v, F_n, p, sticking_before=sticking, fast_before=fast, fast=new_fast)
        st_new = bool(st_new)
        tie = _stick_limit_tie(t_new, y[0:4], s_new, F_n, p, bool(fa_new), m, g_t, f_ext)
        if tie is not None:
            # |F*| = mu F_n to rounding (the stick limit reached from inside, an undamped bristle
            # re-checked while sliding, a slide that has just stopped): stick unless |F*| is growing
            st_new = not tie
            if not st_new:
                d = v if np.linalg.norm(v) > 0 else s_new
                s_new = bristle_slide_deflection(
                    regime_coefficient(fa_new, p.mu_s, p.mu_k), F_n, p.k_br, d / np.linalg.norm(d)
                )
        y[4:6] = s_new
        t, sticking, fast = t_new, st_new, bool(fa_new)
        events.append((t, kind, sticking, fast))
    return segments, events


def _stick_limit_tie(t, xv, s, F_n, p: BristleParams, fast, m, g_t, f_ext, rel=1e-9):
    """The law's tie-break. None unless the trial force is at the stick limit to rounding
    (| |F*| - mu F_n | <= rel mu F_n); then True if |F*| is growing in the sticking mode (so sticking
    would end at once: the contact slides), False if not (it sticks)."""
    v = xv[2:4]
    F = bristle_trial_force(s, v, p)
    mu = p.mu_k if fast else p.mu_s
    nF = np.linalg.norm(F)
    if abs(nF - mu * F_n) > rel * mu * F_n or nF == 0.0:
        return None
    a = (F + f_ext(t)) / m + g_t
    rate = float(F @ (-p.k_br * v - p.c_br * a))  # (1/2) d|F*|^2/dt in the sticking mode
    if abs(rate) <= 1e-9 * nF * p.k_br * p.v_d:  # v = 0 and c = 0: the second derivative decides
        rate = float(F @ (-p.k_br * a))
    return rate > 0.0


def sample(segments, F_n, p: BristleParams, n_per_segment=400):
    """Dense samples of every segment: dict of t [N], x, v, s [N, 2], force [N, 2], sticking, fast [N]."""
    out: dict[str, list[np.ndarray]] = {k: [] for k in ("t", "x", "v", "s", "force", "sticking", "fast")}
    for sol, t0, t1, st, fa in segments:
        if t1 <= t0:
            continue
        tt = np.linspace(t0, t1, n_per_segment)
        Y = sol(tt).T
        F, _ = bristle_mode_force(
            Y[:, 4:6], Y[:, 2:4], np.full(tt.size, F_n), np.full(tt.size, st), np.full(tt.size, fa), p
        )
        for k, val in (
            ("t", tt),
            ("x", Y[:, 0:2]),
            ("v", Y[:, 2:4]),
            ("s", Y[:, 4:6]),
            ("force", F),
            ("sticking", np.full(tt.size, st)),
            ("fast", np.full(tt.size, fa)),
        ):
            out[k].append(val)
    return {k: np.concatenate(v) for k, v in out.items()}


def _angle_deg(a, b):
    """Angle [deg] between row vectors a and b (atan2 of |cross| and dot: accurate near 0)."""
    cross = np.abs(a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0])
    return np.degrees(np.arctan2(cross, np.sum(a * b, axis=1)))


# ----------------------------------------------------------------------------- F1 analytic solution


def coulomb_slope_analytic(V0, a, b, V_end=0.0):
    """Ideal Coulomb sliding on an incline, initial velocity V0 [m/s] horizontal (across the slope).

    a = g sin(theta) [m/s^2] (down the fall line), b = mu_k g cos(theta) [m/s^2] (friction
    deceleration), kappa = b / a > 1 (the block stops). With phi the angle between the velocity and the
    fall line (phi0 = 90 deg), dV/dt = a cos(phi) - b and V dphi/dt = -a sin(phi) give
    V = V0 tan^kappa(phi/2) / sin(phi); with u = tan(phi/2) the elapsed time and the displacements across
    (x) and down (y) the slope until the speed has fallen to V_end are

        t = V0/(2a)   [ (1 - u^(k-1))/(k-1) + (1 - u^(k+1))/(k+1) ]
        x = V0^2/(2a) [ (1 - u^(2k-1))/(2k-1) + (1 - u^(2k+1))/(2k+1) ]
        y = V0^2/(4a) [ (1 - u^(2k-2))/(2k-2) - (1 - u^(2k+2))/(2k+2) ]

    with u = u_end solving V0 u^k (1 + u^2)/(2u) = V_end (u_end = 0 for a full stop: t = V0 k/(a (k^2-1)),
    x = 2 k V0^2/(a (4k^2-1)), y = V0^2/(4 a (k^2-1))). Returns (t [s], x [m], y [m], phi_end [rad]).
    """
    k = b / a
    if k <= 1.0:
        raise ValueError("the block does not stop (mu_k <= tan(theta))")
    if V_end > 0.0:
        from scipy.optimize import brentq

        u = brentq(lambda u: V0 * u**k * (1 + u * u) / (2 * u) - V_end, 1e-300 ** (1 / k), 1.0, xtol=1e-300, rtol=1e-15)
    else:
        u = 0.0
    t = V0 / (2 * a) * ((1 - u ** (k - 1)) / (k - 1) + (1 - u ** (k + 1)) / (k + 1))
    x = V0**2 / (2 * a) * ((1 - u ** (2 * k - 1)) / (2 * k - 1) + (1 - u ** (2 * k + 1)) / (2 * k + 1))
    y = V0**2 / (4 * a) * ((1 - u ** (2 * k - 2)) / (2 * k - 2) - (1 - u ** (2 * k + 2)) / (2 * k + 2))
    return t, x, y, 2 * np.arctan(u)


def coulomb_slope_ode(V0, a, b, V_end, rtol=1e-12):
    """The same ideal Coulomb sliding by solve_ivp (independent of the closed form): (t, x, y)."""

    def rhs(t, y):
        v = y[2:4]
        return [v[0], v[1], -b * v[0] / np.hypot(*v), a - b * v[1] / np.hypot(*v)]

    stop = lambda t, y: np.hypot(y[2], y[3]) - V_end  # noqa: E731
    stop.terminal, stop.direction = True, -1
    sol = solve_ivp(rhs, (0, 100 * V0 / (b - a)), [0, 0, V0, 0], method="DOP853", rtol=rtol, atol=1e-15, events=stop)
    return float(sol.t_events[0][0]), float(sol.y_events[0][0][0]), float(sol.y_events[0][0][1])


# ----------------------------------------------------------------------------- cases


def friction_F1(model: str = "bristle", t_end: float = 0.6) -> CaseResult:
    """(F1) 1 kg on a 15 deg slope, 0.4 m/s across the slope, k_br = 5e4 N/m, c_br = 80 N s/m,
    v_d = 1e-3 m/s, mu_s = 0.6, mu_k = 0.5: slides on a curved path and sticks (tan 15 deg < mu_s).

    Checks (against the ideal-Coulomb closed form :func:`coulomb_slope_analytic`):
    * stop_time_s: first time |v| <= v_d, against the Coulomb time to slow to v_d; 0.1 %: the sliding
      force is Coulomb by construction, so only solver/event error (~1e-9) remains.
    * slide_end_point_error_m: position at that instant against the closed form; 1e-6 m (5e-5 of the
      ~19 mm path).
    * end_point_error_m: rest position (the equilibrium about the final bristle anchor, = x(t_end) once
      the damped bristle has settled) against the Coulomb stop point; at most 2 mu_s F_n / k_br, the
      largest change of the elastic bristle deflection between re-stick and rest (the Coulomb model
      has none): 0.23 mm for the bristle.
    * max_direction_error_deg: max angle between friction force and -v_t while sliding (sliding branch
      of the law and |v_t| > v_d); 1 deg, i.e. a lateral force error of sin 1 deg = 1.7 % of
      mu_k F_n, below the 2 % force tolerance of F2. (While *sticking*, the bristle spring may move the
      mass faster than v_d as it relaxes, with the force along +v: that is not sliding.)
    * sticking_at_end: the contact is in the sticking branch at t_end.
    """
    m, theta, V0 = 1.0, np.radians(15.0), 0.4
    k_br, c_br, v_d, mu_s, mu_k = 5e4, 80.0, 1e-3, 0.6, 0.5
    F_n = m * G * np.cos(theta)
    p, extra = _params(model, k_br, c_br, mu_s, mu_k, v_d, F_n)
    a, b = G * np.sin(theta), mu_k * G * np.cos(theta)
    segments, events = simulate_planar_contact(m, F_n, p, [0.0, 0.0], [V0, 0.0], t_end, g_t=(0.0, a))
    smp = sample(segments, F_n, p)
    # first instant the speed falls to v_d: the first regime event (fast -> slow)
    t_stop = next(t for t, kind, st, fa in events if kind == 0 and not fa)
    sol_stop = next(sol for sol, t0, t1, st, fa in segments if t0 <= t_stop <= t1)
    x_stop = sol_stop(t_stop)[0:2]
    t_ref, x_ref, y_ref, phi_ref = coulomb_slope_analytic(V0, a, b, v_d)
    T_full, X_full, Y_full, _ = coulomb_slope_analytic(V0, a, b, 0.0)
    last = segments[-1]
    y_end = last[0](last[2])
    sticking_end = bool(last[3])
    # rest point: equilibrium of the mass about the final bristle anchor (anchor = x - s), so that an
    # undamped bristle's residual vibration about it does not count; for the damped one = x(t_end)
    rest = y_end[0:2] - y_end[4:6] + m * np.array([0.0, a]) / float(p.k_br)
    sliding = (np.linalg.norm(smp["v"], axis=1) > v_d) & ~smp["sticking"]
    dir_err = _angle_deg(smp["force"][sliding], -smp["v"][sliding])
    k_t = float(p.k_br)
    extra.update(
        {
            "model": model,
            "coulomb_full_stop_time_s": T_full,
            "coulomb_stop_x_m": X_full,
            "coulomb_stop_y_m": Y_full,
            "rest_x_m": float(rest[0]),
            "rest_y_m": float(rest[1]),
            "stop_x_m": float(x_stop[0]),
            "stop_y_m": float(x_stop[1]),
            "slip_direction_at_stop_deg_from_fall_line": float(np.degrees(phi_ref)),
            "mode_switches": len(events) - 1,
            "final_x_m": float(y_end[0]),
            "final_y_m": float(y_end[1]),
            "final_speed_m_s": float(np.linalg.norm(y_end[2:4])),
            "max_speed_while_sticking_m_s": float(np.linalg.norm(smp["v"][smp["sticking"]], axis=1).max()),
            "final_friction_N": float(np.linalg.norm(smp["force"][-1])),
            "expected_rest_friction_N": m * a,
        }
    )
    return CaseResult(
        description=f"F1: 1 kg on a 15 deg slope, 0.4 m/s across it, mu_s 0.6 / mu_k 0.5 ({model}, "
        f"k = {k_t:.4g} N/m, c = {float(p.c_br):g} N s/m)",
        checks=[
            Check("stop_time_s", t_stop, t_ref, rel_tol=1e-3, unit="s"),
            Check(
                "slide_end_point_error_m",
                float(np.hypot(x_stop[0] - x_ref, x_stop[1] - y_ref)),
                None,
                abs_tol=1e-6,
                unit="m",
            ),
            Check(
                "end_point_error_m",
                float(np.hypot(rest[0] - X_full, rest[1] - Y_full)),
                None,
                abs_tol=2 * mu_s * F_n / k_t,
                unit="m",
            ),
            Check(
                "max_direction_error_deg", float(dir_err.max()) if dir_err.size else 0.0, None, abs_tol=1.0, unit="deg"
            ),
            Check("sticking_at_end", float(sticking_end), 1.0, abs_tol=0.0),
        ],
        extra=extra,
    )


def friction_F2(model: str = "bristle", t_end: float = 0.5) -> CaseResult:
    """(F2) 2 kg on a horizontal plane pulled by F_x = 39.24 t N, k_br = 5e5 N/m, c_br = 80 N s/m,
    v_d = 1e-3 m/s, mu_s = 0.5, mu_k = 0.4.

    Checks: slip_onset_s (first stick -> slide switch) = mu_s m g / 39.24 = 0.25 s within 4 %;
    sliding_friction_over_mu_k_Fn: the sample of |F_t| / (mu_k F_n) furthest from 1 during established
    sliding (|v| > v_d and t >= onset + 0.05 s) within 2 %; sliding_direction_error_deg <= 1 deg.
    """
    m, ramp = 2.0, 39.24
    k_br, c_br, v_d, mu_s, mu_k = 5e5, 80.0, 1e-3, 0.5, 0.4
    F_n = m * G
    p, extra = _params(model, k_br, c_br, mu_s, mu_k, v_d, F_n)
    segments, events = simulate_planar_contact(
        m, F_n, p, [0.0, 0.0], [0.0, 0.0], t_end, f_ext=lambda t: np.array([ramp * t, 0.0])
    )
    smp = sample(segments, F_n, p)
    onset = next(t for t, kind, st, fa in events if kind == 1 and not st)
    est = (smp["t"] >= onset + 0.05) & (np.linalg.norm(smp["v"], axis=1) > v_d) & ~smp["sticking"]
    ratio = np.linalg.norm(smp["force"][est], axis=1) / (mu_k * F_n)
    worst = float(ratio[np.argmax(np.abs(ratio - 1.0))]) if ratio.size else np.nan
    dir_err = _angle_deg(smp["force"][est], -smp["v"][est])
    before = smp["t"] < onset
    extra.update(
        {
            "model": model,
            "peak_static_friction_over_mu_s_Fn": float(
                np.linalg.norm(smp["force"][before], axis=1).max() / (mu_s * F_n)
            ),
            "mean_sliding_friction_over_mu_k_Fn": float(ratio.mean()) if ratio.size else np.nan,
            "displacement_at_onset_m": float(
                next(sol(onset)[0] for sol, t0, t1, st, fa in segments if t0 <= onset <= t1)
            ),
            "mode_switches": len(events) - 1,
            "final_speed_m_s": float(smp["v"][-1, 0]),
        }
    )
    return CaseResult(
        description=f"F2: 2 kg on a plane pulled by 39.24 t N, mu_s 0.5 / mu_k 0.4 ({model}, "
        f"k = {float(p.k_br):.4g} N/m, c = {float(p.c_br):g} N s/m)",
        checks=[
            Check("slip_onset_s", onset, mu_s * m * G / ramp, rel_tol=0.04, unit="s"),
            Check("sliding_friction_over_mu_k_Fn", worst, 1.0, rel_tol=0.02),
            Check(
                "sliding_direction_error_deg",
                float(dir_err.max()) if dir_err.size else np.nan,
                None,
                abs_tol=1.0,
                unit="deg",
            ),
        ],
        extra=extra,
    )


def friction_F1_johnson() -> CaseResult:
    """F1 with the Johnson micro-slip model (aluminium sphere tip, see the module docstring)."""
    return friction_F1("johnson")


def friction_F2_johnson() -> CaseResult:
    """F2 with the Johnson micro-slip model (aluminium sphere tip, see the module docstring)."""
    return friction_F2("johnson")
