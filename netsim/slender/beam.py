"""Bending of a thread between two rotating knots: the co-rotational Euler-Bernoulli beam element
(docs/models/bending.md#augmented-model, the augmented lumped model).

Each knot carries an orientation R (a rotor: a ball joint). Thread k from knot i to knot j keeps, in
each knot's frame, the direction it left that knot in at rest: a_i in i's frame, b_j in j's (both
pointing i -> j). Now t_i = R_i a_i, t_j = R_j b_j, and the chord is e = (x_j - x_i) / |x_j - x_i|.
The end rotations relative to the chord are the vectors theta_i = e x t_i, theta_j = e x t_j, and the
element's energy is the Hermite beam's with no transverse displacement in its co-rotated frame,

    U = (2 EI / l0) (|theta_i|^2 + theta_i . theta_j + |theta_j|^2).

Its two limits are the spec's stiffnesses, exactly: a relative rotation theta of the ends (pure
bending, theta_i = -theta_j = theta / 2) costs EI theta^2 / (2 l0) (k_b = EI / l0), and a cantilever
(i clamped, j free to turn) deflected by delta costs 3 EI delta^2 / (2 l0^3) (k_t = 3 EI / l0^3, with
the free end turned by 3 delta / (2 l0): the Euler-Bernoulli tip slope P l^2 / 2EI). U depends only
on dot products of vectors that turn with the element, so it is blind to rigid motions: the forces
and torques sum to zero force and zero moment (momentum and angular momentum are kept).

Damping (docs/models/bending.md#augmented-model, c = 2 xi_b k / omega_b): the same stiffness times beta = 2 xi_b / omega_b,
acting on the co-rotated rates theta_dot - omega_ref x theta, where omega_ref is the element's rigid
spin (the chord's rotation rate plus the ends' mean spin about the chord). A rigid motion of a bent
element therefore dissipates nothing, and the damping power is -beta theta_dot' K theta_dot <= 0.

A folded thread (its knots closer than a fade length l_f, ``net.bending_fade_ratio`` x l0) has no
meaningful chord to bend about, and the beam's transverse stiffness k2 / l^2 would grow without bound
as its knots meet (measured: S1c with solid-rod threads created 1.2 E0 of energy where a corner thread
folded to 0.03 l0). Its energy fades as U = s U_beam, s = min(1, (l / l_f)^2), like the tether's
joints (netsim.slender.chain_bending): the stiffness stays below k2 / l_f^2, the forces stay the exact
gradient (the fade's own term is along the chord) and nothing is created or lost.

Forces are explicit (at the start of the step), like the tether's bending: stable while h omega < 2,
omega the stiffest rotor mode (a knot's spin inertia against 4 EI / l0 per thread).
"""

from __future__ import annotations

import numpy as np

from netsim.jit import njit

DEGENERATE_M = 1e-12  # coincident knots: no chord direction


def element_energy(theta_i: np.ndarray, theta_j: np.ndarray, k2) -> np.ndarray:
    """U = k2 (|theta_i|^2 + theta_i . theta_j + |theta_j|^2) [J] per element, k2 = 2 EI / l0 (numpy form)."""
    return k2 * (np.sum(theta_i * theta_i, -1) + np.sum(theta_i * theta_j, -1) + np.sum(theta_j * theta_j, -1))


@njit(cache=True, inline="always")
def _cross(a0, a1, a2, b0, b1, b2):
    return a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0


@njit(cache=True, inline="always")
def _rot(w, x, y, z, v0, v1, v2):
    """R(q) v for a unit quaternion q = (w, x, y, z)."""
    return (
        (1 - 2 * (y * y + z * z)) * v0 + 2 * (x * y - w * z) * v1 + 2 * (x * z + w * y) * v2,
        2 * (x * y + w * z) * v0 + (1 - 2 * (x * x + z * z)) * v1 + 2 * (y * z - w * x) * v2,
        2 * (x * z - w * y) * v0 + 2 * (y * z + w * x) * v1 + (1 - 2 * (x * x + y * y)) * v2,
    )


@njit(cache=True)
def beam_forces(
    qpos, qvel, qfrc, links, node_qadr, node_dadr, node_pos0, rot_qadr, rot_dadr, tan_i, tan_j, k2, beta, fade
):
    """Add every element's bending forces (on the knots' slides) and torques (on their rotors' ball
    joints, in the rotor's frame as MuJoCo's ball dofs are) to ``qfrc``; returns the elastic energy [J].

    Args: links [K, 2] 0-based knots of each element; node_qadr / node_dadr [N]: qpos / dof address of
    each knot's x slide (-1: fixed); node_pos0 [N, 3]: positions at qpos = 0; rot_qadr / rot_dadr [N]:
    the knot's rotor quaternion / angular dofs (-1: no rotor, the knot's frame stays the world's);
    tan_i, tan_j [K, 3]: rest directions a_i, b_j in the two knots' frames; k2 [K] = 2 EI / l0 [N m];
    beta [K] = 2 xi_b / omega_b [s]; fade [K]: the chord length below which the element fades [m].
    Scalar arithmetic throughout: nothing is allocated per element."""
    energy = 0.0
    X = np.empty((2, 3))
    V = np.empty((2, 3))
    Q = np.empty((2, 4))
    Wd = np.empty((2, 3))  # world spin of each end
    T = np.empty((2, 3))
    TH = np.empty((2, 3))
    THD = np.empty((2, 3))
    S = np.empty((2, 3))  # g + sd per end
    for k in range(links.shape[0]):
        if k2[k] == 0.0:
            continue
        for s in range(2):
            n = links[k, s]
            a = node_qadr[n]
            b = node_dadr[n]
            for c in range(3):
                X[s, c] = node_pos0[n, c] + (qpos[a + c] if a >= 0 else 0.0)
                V[s, c] = qvel[b + c] if b >= 0 else 0.0
        d0, d1, d2 = X[1, 0] - X[0, 0], X[1, 1] - X[0, 1], X[1, 2] - X[0, 2]
        ell = np.sqrt(d0 * d0 + d1 * d1 + d2 * d2)
        if ell < DEGENERATE_M:
            continue
        e0, e1, e2 = d0 / ell, d1 / ell, d2 / ell
        if ell < fade[k]:  # a folded thread: U = s U_beam, s = (l / l_f)^2 (see the module)
            sf, dsf = (ell / fade[k]) ** 2, 2.0 * ell / fade[k] ** 2
        else:
            sf, dsf = 1.0, 0.0
        for s in range(2):
            n = links[k, s]
            ra = rot_qadr[n]
            if ra >= 0:
                qn = np.sqrt(qpos[ra] ** 2 + qpos[ra + 1] ** 2 + qpos[ra + 2] ** 2 + qpos[ra + 3] ** 2)
                for c in range(4):
                    Q[s, c] = qpos[ra + c] / qn
                rd = rot_dadr[n]
                Wd[s, 0], Wd[s, 1], Wd[s, 2] = _rot(
                    Q[s, 0], Q[s, 1], Q[s, 2], Q[s, 3], qvel[rd], qvel[rd + 1], qvel[rd + 2]
                )  # body-frame spin
            else:
                Q[s, 0], Q[s, 1], Q[s, 2], Q[s, 3] = 1.0, 0.0, 0.0, 0.0
                Wd[s, 0] = Wd[s, 1] = Wd[s, 2] = 0.0
            tv = tan_i[k] if s == 0 else tan_j[k]
            T[s, 0], T[s, 1], T[s, 2] = _rot(Q[s, 0], Q[s, 1], Q[s, 2], Q[s, 3], tv[0], tv[1], tv[2])
            TH[s, 0], TH[s, 1], TH[s, 2] = _cross(e0, e1, e2, T[s, 0], T[s, 1], T[s, 2])
        # chord rate and the element's rigid spin
        dd0, dd1, dd2 = V[1, 0] - V[0, 0], V[1, 1] - V[0, 1], V[1, 2] - V[0, 2]
        ed = e0 * dd0 + e1 * dd1 + e2 * dd2
        ed0, ed1, ed2 = (dd0 - e0 * ed) / ell, (dd1 - e1 * ed) / ell, (dd2 - e2 * ed) / ell
        axial = 0.5 * ((Wd[0, 0] + Wd[1, 0]) * e0 + (Wd[0, 1] + Wd[1, 1]) * e1 + (Wd[0, 2] + Wd[1, 2]) * e2)
        r0, r1, r2 = _cross(e0, e1, e2, ed0, ed1, ed2)
        r0, r1, r2 = r0 + axial * e0, r1 + axial * e1, r2 + axial * e2
        for s in range(2):
            a0, a1, a2 = _cross(ed0, ed1, ed2, T[s, 0], T[s, 1], T[s, 2])
            c0, c1, c2 = _cross(Wd[s, 0], Wd[s, 1], Wd[s, 2], T[s, 0], T[s, 1], T[s, 2])
            b0, b1, b2 = _cross(e0, e1, e2, c0, c1, c2)
            f0, f1, f2 = _cross(r0, r1, r2, TH[s, 0], TH[s, 1], TH[s, 2])
            THD[s, 0], THD[s, 1], THD[s, 2] = a0 + b0 - f0, a1 + b1 - f1, a2 + b2 - f2
        # generalised stresses: elastic g = dU/dtheta, damping beta dU/dtheta at theta_dot
        kk = sf * k2[k]
        kd = beta[k] * kk
        u_beam = 0.0
        W0 = W1 = W2 = 0.0
        for s in range(2):
            o = 1 - s
            u_beam += (
                TH[s, 0] * (TH[s, 0] + TH[o, 0]) + TH[s, 1] * (TH[s, 1] + TH[o, 1]) + TH[s, 2] * (TH[s, 2] + TH[o, 2])
            )
            sd0 = kd * (2.0 * THD[s, 0] + THD[o, 0])
            sd1 = kd * (2.0 * THD[s, 1] + THD[o, 1])
            sd2 = kd * (2.0 * THD[s, 2] + THD[o, 2])
            w0, w1, w2 = _cross(TH[s, 0], TH[s, 1], TH[s, 2], sd0, sd1, sd2)  # the damping's spin term
            W0, W1, W2 = W0 + w0, W1 + w1, W2 + w2
            S[s, 0] = kk * (2.0 * TH[s, 0] + TH[o, 0]) + sd0
            S[s, 1] = kk * (2.0 * TH[s, 1] + TH[o, 1]) + sd1
            S[s, 2] = kk * (2.0 * TH[s, 2] + TH[o, 2]) + sd2
        # sum over the ends counted theta_i.theta_j twice: U = k2 (|ti|^2 + ti.tj + |tj|^2)
        u_beam = k2[k] * (u_beam - (TH[0, 0] * TH[1, 0] + TH[0, 1] * TH[1, 1] + TH[0, 2] * TH[1, 2]))
        energy += sf * u_beam
        ce0 = ce1 = ce2 = 0.0
        for s in range(2):
            x0, x1, x2 = _cross(T[s, 0], T[s, 1], T[s, 2], S[s, 0], S[s, 1], S[s, 2])
            ce0, ce1, ce2 = ce0 + x0, ce1 + x1, ce2 + x2
        x0, x1, x2 = _cross(W0, W1, W2, e0, e1, e2)
        ce0, ce1, ce2 = ce0 - x0, ce1 - x1, ce2 - x2
        ce = e0 * ce0 + e1 * ce1 + e2 * ce2
        fr = u_beam * dsf  # the fade's own gradient, along the chord
        g0 = (ce0 - e0 * ce) / ell + fr * e0  # dU/dd (and dD/dd_dot)
        g1 = (ce1 - e1 * ce) / ell + fr * e1
        g2 = (ce2 - e2 * ce) / ell + fr * e2
        eW = 0.5 * (e0 * W0 + e1 * W1 + e2 * W2)
        for s in range(2):
            n = links[k, s]
            b = node_dadr[n]
            if b >= 0:
                sign = 1.0 if s == 0 else -1.0  # d = x_j - x_i
                qfrc[b] += sign * g0
                qfrc[b + 1] += sign * g1
                qfrc[b + 2] += sign * g2
            rd = rot_dadr[n]
            if rd >= 0:
                y0, y1, y2 = _cross(S[s, 0], S[s, 1], S[s, 2], e0, e1, e2)
                z0, z1, z2 = _cross(T[s, 0], T[s, 1], T[s, 2], y0, y1, y2)
                t0, t1, t2 = -(z0 - eW * e0), -(z1 - eW * e1), -(z2 - eW * e2)
                l0, l1, l2 = _rot(Q[s, 0], -Q[s, 1], -Q[s, 2], -Q[s, 3], t0, t1, t2)  # to the rotor's frame
                qfrc[rd] += l0
                qfrc[rd + 1] += l1
                qfrc[rd + 2] += l2
    return energy


def cantilever_frequency(EI: float, linear_density: float, length: float) -> float:
    """omega_1 = 1.8751^2 sqrt(EI / (mu l^4)) [rad/s]: the first bending mode of a uniform cantilever."""
    return 1.875104068711961**2 * float(np.sqrt(EI / (linear_density * length**4)))
