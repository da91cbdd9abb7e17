"""Compiled (numba) kernels of the reference engine: the thread law's right-hand side and switching
functions, and a DOP853 stepper that runs many steps in a frozen mode without returning to Python.

Why: the reference integrates ~2e-5 s steps (stability-limited while the net is taut; see
netsim.reference.engine) with 12 right-hand-side evaluations each. In numpy one evaluation of the
40-node net costs ~15-25 us of interpreter and array overhead and scipy's stepper adds ~50 us per step,
so S1 (6 s) took ~95 s; compiled, a step of the same net costs a few microseconds.

The stepper is scipy's DOP853 (scipy.integrate._ivp.rk, coefficients from its dop853_coefficients):
the same stages, the same error estimate (the 5th/3rd-order blend of Hairer's code), the same step
control (safety 0.9, factors 0.2-10, exponent -1/8), so it takes the same steps as scipy's class
would. After every accepted step it evaluates the switching functions at the step end and at three
interior points of a cubic Hermite interpolant; if any leaves its mode it returns, with the stages,
so that the engine builds the exact dense output and locates the switch (netsim.reference.engine).

``NETSIM_NO_JIT=1`` in the environment runs these kernels as plain Python (slow; for debugging).
"""

from __future__ import annotations

import numpy as np
from scipy.integrate._ivp import dop853_coefficients as _dc

from netsim.jit import njit  # numba, or plain Python with NETSIM_NO_JIT set

N_STAGES = _dc.N_STAGES
A = np.ascontiguousarray(_dc.A[:N_STAGES, :N_STAGES])
B = np.ascontiguousarray(_dc.B)
C = np.ascontiguousarray(_dc.C[:N_STAGES])
E3 = np.ascontiguousarray(_dc.E3)
E5 = np.ascontiguousarray(_dc.E5)
SAFETY, MIN_FACTOR, MAX_FACTOR = 0.9, 0.2, 10.0
ERROR_EXPONENT = -1.0 / 8.0

# stepper return codes
REACHED_END, SUSPECT, TOO_SMALL, MAX_STEPS = 0, 1, 2, 3


@njit(cache=True)
def _thread_kinematics(y, a, b, n_free, x_fixed):
    """(d = x_b - x_a [3 values], l = |d|, v_r = (v_b - v_a) . d / l) of the thread between rows a and b
    of the state (rows >= n_free are fixed nodes at x_fixed, at rest)."""
    n3 = 3 * n_free
    dvx = dvy = dvz = 0.0
    if a < n_free:
        dx, dy_, dz = -y[3 * a], -y[3 * a + 1], -y[3 * a + 2]
        dvx, dvy, dvz = -y[n3 + 3 * a], -y[n3 + 3 * a + 1], -y[n3 + 3 * a + 2]
    else:
        f = a - n_free
        dx, dy_, dz = -x_fixed[f, 0], -x_fixed[f, 1], -x_fixed[f, 2]
    if b < n_free:
        dx += y[3 * b]
        dy_ += y[3 * b + 1]
        dz += y[3 * b + 2]
        dvx += y[n3 + 3 * b]
        dvy += y[n3 + 3 * b + 1]
        dvz += y[n3 + 3 * b + 2]
    else:
        f = b - n_free
        dx += x_fixed[f, 0]
        dy_ += x_fixed[f, 1]
        dz += x_fixed[f, 2]
    l = np.sqrt(dx * dx + dy_ * dy_ + dz * dz)
    return dx, dy_, dz, l, (dvx * dx + dvy * dy_ + dvz * dz) / l


@njit(cache=True)
def thread_rhs(
    y, out, n_free, ri, rj, k, kl0, c, L0, mode, physical, inv_m, gravity, m_free, x_fixed, i_wthread, i_wext
):
    """dy/dt of the net (thread tensions, gravity, the two works) into ``out``; ``physical``: apply the
    law (active iff l > l0 and T > 0) instead of the frozen ``mode``. Extra states' rates are zeroed."""
    n3 = 3 * n_free
    for q in range(out.size):
        out[q] = 0.0
    for q in range(n3):
        out[q] = y[n3 + q]
    power = 0.0
    for e in range(ri.size):
        a, b = ri[e], rj[e]
        if not physical and not mode[e]:
            continue
        dx, dy_, dz, l, vr = _thread_kinematics(y, a, b, n_free, x_fixed)
        T = k[e] * l - kl0[e] + c[e] * vr
        if physical and not (l > L0[e] and T > 0.0):
            continue
        s = T / l
        fx, fy, fz = s * dx, s * dy_, s * dz  # T e: the force on node a
        if a < n_free:
            w = inv_m[a]
            out[n3 + 3 * a] += fx * w
            out[n3 + 3 * a + 1] += fy * w
            out[n3 + 3 * a + 2] += fz * w
        if b < n_free:
            w = inv_m[b]
            out[n3 + 3 * b] -= fx * w
            out[n3 + 3 * b + 1] -= fy * w
            out[n3 + 3 * b + 2] -= fz * w
        power -= T * vr
    out[i_wthread] = power
    pg = 0.0
    if gravity[0] != 0.0 or gravity[1] != 0.0 or gravity[2] != 0.0:
        for r in range(n_free):
            for ax in range(3):
                out[n3 + 3 * r + ax] += gravity[ax]
                pg += m_free[r] * gravity[ax] * y[n3 + 3 * r + ax]
    out[i_wext] = pg


@njit(cache=True)
def _switching_value(e, l, vr, k, kl0, c):
    """g = k (l - l0) + min(0, c v_r) [N] of thread e: > 0 iff the law makes it carry tension."""
    cv = c[e] * vr
    return k[e] * l - kl0[e] + (cv if cv < 0.0 else 0.0)


@njit(cache=True)
def thread_switching(y, out, n_free, ri, rj, k, kl0, c, x_fixed):
    """g_k = k (l - l0) + min(0, c v_r) [N] of every thread at state y, into ``out``."""
    for e in range(ri.size):
        a, b = ri[e], rj[e]
        dx, dy_, dz, l, vr = _thread_kinematics(y, a, b, n_free, x_fixed)
        out[e] = _switching_value(e, l, vr, k, kl0, c)


@njit(cache=True)
def hermite_weights(th, h):
    """Cubic Hermite basis at theta = (t - t0)/h of a step of length h [s]: (h00, h10, h01, h11) for
    x(t) = h00 x0 + h10 h v0 + h01 x1 + h11 h v1, and (d00, d10, d01, d11) for its derivative
    v(t) = d00 x0 + d10 v0 + d01 x1 + d11 v1. theta may be a scalar or an array."""
    return (
        2 * th**3 - 3 * th**2 + 1,
        th**3 - 2 * th**2 + th,
        -2 * th**3 + 3 * th**2,
        th**3 - th**2,
        (6 * th**2 - 6 * th) / h,
        3 * th**2 - 4 * th + 1,
        (-6 * th**2 + 6 * th) / h,
        3 * th**2 - 2 * th,
    )


@njit(cache=True)
def _any_post(g, mode):
    for e in range(g.size):
        if (g[e] > 0.0) != mode[e]:
            return True
    return False


@njit(cache=True)
def dop853_run(
    t,
    y,
    f,
    t_end,
    h_abs,
    rtol,
    atol,
    max_step,
    max_steps,
    mode,
    n_free,
    ri,
    rj,
    k,
    kl0,
    c,
    L0,
    inv_m,
    gravity,
    m_free,
    x_fixed,
    i_wthread,
    i_wext,
    K,
    g,
    y_old,
):
    """Step DOP853 in the frozen ``mode`` from (t, y) with f = dy/dt(t, y) towards t_end.

    Returns (code, t, h_abs, t_old, steps); y, f hold the state and derivative at the returned t,
    ``y_old`` the state at t_old (the start of the last step), K its stages (K[0] = f_old, K[12] =
    f_new) and ``g`` the switching functions at t. code: REACHED_END, SUSPECT (the last step may
    contain a switch: the caller locates it from the dense output), TOO_SMALL (step size underflow)
    or MAX_STEPS.
    """
    n = y.size
    n3 = 3 * n_free
    y_new = np.empty(n)
    y_stage = np.empty(n)
    gh = np.empty(ri.size)
    steps = 0
    t_old = t
    while True:
        if t >= t_end:
            return REACHED_END, t, h_abs, t_old, steps
        if steps >= max_steps:
            return MAX_STEPS, t, h_abs, t_old, steps
        min_step = 10.0 * abs(np.nextafter(t, np.inf) - t)
        if h_abs > max_step:
            h_abs = max_step
        elif h_abs < min_step:
            h_abs = min_step
        rejected = False
        while True:
            if h_abs < min_step:
                return TOO_SMALL, t, h_abs, t_old, steps
            t_new = t + h_abs
            if t_new > t_end:
                t_new = t_end
            h = t_new - t
            h_abs = abs(h)
            # stages
            for q in range(n):
                K[0, q] = f[q]
            for s in range(1, N_STAGES):
                for q in range(n):
                    acc = 0.0
                    for j in range(s):
                        acc += K[j, q] * A[s, j]
                    y_stage[q] = y[q] + h * acc
                thread_rhs(
                    y_stage,
                    K[s],
                    n_free,
                    ri,
                    rj,
                    k,
                    kl0,
                    c,
                    L0,
                    mode,
                    False,
                    inv_m,
                    gravity,
                    m_free,
                    x_fixed,
                    i_wthread,
                    i_wext,
                )
            for q in range(n):
                acc = 0.0
                for j in range(N_STAGES):
                    acc += K[j, q] * B[j]
                y_new[q] = y[q] + h * acc
            thread_rhs(
                y_new,
                K[N_STAGES],
                n_free,
                ri,
                rj,
                k,
                kl0,
                c,
                L0,
                mode,
                False,
                inv_m,
                gravity,
                m_free,
                x_fixed,
                i_wthread,
                i_wext,
            )
            # error norm (scipy DOP853._estimate_error_norm)
            e5 = 0.0
            e3 = 0.0
            for q in range(n):
                sc = atol + max(abs(y[q]), abs(y_new[q])) * rtol
                a5 = 0.0
                a3 = 0.0
                for j in range(N_STAGES + 1):
                    a5 += K[j, q] * E5[j]
                    a3 += K[j, q] * E3[j]
                a5 /= sc
                a3 /= sc
                e5 += a5 * a5
                e3 += a3 * a3
            if e5 == 0.0 and e3 == 0.0:
                err = 0.0
            else:
                err = h_abs * e5 / np.sqrt((e5 + 0.01 * e3) * n)
            if err < 1.0:
                if err == 0.0:
                    factor = MAX_FACTOR
                else:
                    factor = min(MAX_FACTOR, SAFETY * err**ERROR_EXPONENT)
                if rejected:
                    factor = min(1.0, factor)
                h_abs *= factor
                break
            h_abs *= max(MIN_FACTOR, SAFETY * err**ERROR_EXPONENT)
            rejected = True
        steps += 1
        t_old = t
        for q in range(n):
            y_old[q] = y[q]
            y[q] = y_new[q]
            f[q] = K[N_STAGES, q]
        t = t_new
        thread_switching(y, g, n_free, ri, rj, k, kl0, c, x_fixed)
        if _any_post(g, mode):
            return SUSPECT, t, h_abs, t_old, steps
        # cubic Hermite interior checks (a thread that goes taut and slack within the step)
        for th in (0.25, 0.5, 0.75):
            h00, h10, h01, h11, d00, d10, d01, d11 = hermite_weights(th, h)
            for q in range(n3):
                x0, x1 = y_old[q], y[q]
                v0, v1 = y_old[n3 + q], y[n3 + q]
                y_stage[q] = h00 * x0 + h10 * h * v0 + h01 * x1 + h11 * h * v1
                y_stage[n3 + q] = d00 * x0 + d10 * v0 + d01 * x1 + d11 * v1
            thread_switching(y_stage, gh, n_free, ri, rj, k, kl0, c, x_fixed)
            if _any_post(gh, mode):
                return SUSPECT, t, h_abs, t_old, steps


@njit(cache=True)
def dense_eval(F, t0, h, y0, t, idx, out):
    """DOP853 dense output (scipy's Dop853DenseOutput) at time t, for the state components ``idx``."""
    x = (t - t0) / h
    n_f = F.shape[0]
    for m in range(idx.size):
        q = idx[m]
        acc = 0.0
        for i in range(n_f):
            acc += F[n_f - 1 - i, q]
            if i % 2 == 0:
                acc *= x
            else:
                acc *= 1.0 - x
        out[m] = acc + y0[q]


@njit(cache=True)
def _pair_switching(z, a, b, n_free, e, k, kl0, c, x_fixed):
    """g of thread e from z = [x_a, v_a, x_b, v_b] (12 values; fixed nodes taken from x_fixed)."""
    if a >= n_free:
        f = a - n_free
        z[0], z[1], z[2], z[3], z[4], z[5] = x_fixed[f, 0], x_fixed[f, 1], x_fixed[f, 2], 0.0, 0.0, 0.0
    if b >= n_free:
        f = b - n_free
        z[6], z[7], z[8], z[9], z[10], z[11] = x_fixed[f, 0], x_fixed[f, 1], x_fixed[f, 2], 0.0, 0.0, 0.0
    dx, dy_, dz = z[6] - z[0], z[7] - z[1], z[8] - z[2]
    dvx, dvy, dvz = z[9] - z[3], z[10] - z[4], z[11] - z[5]
    l = np.sqrt(dx * dx + dy_ * dy_ + dz * dz)
    return _switching_value(e, l, vr=(dvx * dx + dvy * dy_ + dvz * dz) / l, k=k, kl0=kl0, c=c)


@njit(cache=True)
def locate_thread_switch(F, t0, t1, y0, g0, g1, mode, n_free, ri, rj, k, kl0, c, x_fixed):
    """Earliest instant in (t0, t1] where a thread's switching function leaves ``mode``, from the
    step's dense output F: samples at 7 interior points bracket the first crossing of each thread,
    refined by the Illinois method to a few ulp of t. Returns inf if no thread leaves its mode."""
    h = t1 - t0
    n3 = 3 * n_free
    tol = 4.0 * np.spacing(max(abs(t1), h))
    idx = np.empty(12, np.int64)
    z = np.empty(12)
    best = np.inf
    n_s = 9
    for e in range(ri.size):
        a, b = ri[e], rj[e]
        for ax in range(3):
            idx[ax] = 3 * a + ax if a < n_free else 0
            idx[3 + ax] = n3 + 3 * a + ax if a < n_free else 0
            idx[6 + ax] = 3 * b + ax if b < n_free else 0
            idx[9 + ax] = n3 + 3 * b + ax if b < n_free else 0
        m = mode[e]
        # first sample on the far side of the mode: t0, 7 interior points, t1
        lo, glo = t0, g0[e]
        hi, ghi = np.inf, 0.0
        for s in range(1, n_s):
            if s < n_s - 1:
                ts = t0 + h * s / (n_s - 1)
                # (no early exit at ts >= best: a crossing between the previous sample and ts can
                # still precede the best one found so far)
                dense_eval(F, t0, h, y0, ts, idx, z)
                gs = _pair_switching(z, a, b, n_free, e, k, kl0, c, x_fixed)
            else:
                ts, gs = t1, g1[e]
            if (gs > 0.0) != m:
                hi, ghi = ts, gs
                break
            lo, glo = ts, gs
        if hi == np.inf or lo >= best:
            continue
        side_lo = 0
        side_hi = 0
        for _ in range(200):
            if hi - lo <= tol:
                break
            denom = ghi - glo
            tm = (lo * ghi - hi * glo) / denom if denom != 0.0 else 0.5 * (lo + hi)
            if not (lo < tm < hi) or side_lo >= 3 or side_hi >= 3:
                tm = 0.5 * (lo + hi)
            dense_eval(F, t0, h, y0, tm, idx, z)
            gm = _pair_switching(z, a, b, n_free, e, k, kl0, c, x_fixed)
            if (gm > 0.0) != m:
                if side_hi >= 1:
                    glo *= 0.5
                hi, ghi = tm, gm
                side_hi += 1
                side_lo = 0
            else:
                if side_lo >= 1:
                    ghi *= 0.5
                lo, glo = tm, gm
                side_lo += 1
                side_hi = 0
        if hi < best:
            best = hi
    return best
