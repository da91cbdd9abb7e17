"""Bending of a chain of point bodies (the bead tether and the cable net's threads): rotational
springs and dampers between consecutive segments. :func:`bending_forces` is the readable numpy form and the test
oracle; :func:`bending_joint` the compiled kernel the per-step loops call.

For a joint at point b between segments (p_a -> p_b) and (p_b -> p_c), with lengths l1, l2, unit
vectors e1, e2 and c = e1.e2, the energy is

    E = k_b s1 s2 (1 - c),     s = min(1, (l / l_ref)^2)

(= k_b theta^2 / 2 for small angles once both segments are at least their reference length). The
fades s1, s2 make the joint vanish smoothly as a segment shrinks to nothing: a slack tether piles
up at the drum with beads on top of each other, and the reel segment starts at zero length after
every bead release. Without them the force k_b / l would be unbounded; with them it is bounded,
the energy is continuous through releases (no energy is injected), and the forces, the exact
gradient F = -dE/dx including the ds/dl terms, stay conservative and internal (they sum to zero,
so momentum is conserved).

Forces are explicit (evaluated at the start of the step): stable while h omega < ~1, which a real
tether (EI ~ 1e-3..1 N m^2) meets by orders of magnitude.

Damping (docs/models/bending.md, c = 2 xi_b k / omega_b): the Rayleigh form of the same energy with the
joint's angle theta = acos(c) as its strain, R = beta k s1 s2 theta_dot^2 / 2 with beta = 2 xi_b / omega_b,
so the forces are F = -beta k s1 s2 theta_dot d(theta)/dx = -beta k s1 s2 (c_dot / sin^2 theta) dc/dx.
theta is the only deformation a three-point joint has (its 9 coordinates less 6 rigid motions less the two
segment lengths), so the damper is objective: a rigid translation or rotation of the joint, in any
direction, leaves c_dot = 0 and dissipates nothing; its power is -beta k s1 s2 theta_dot^2 <= 0; its forces
sum to zero force and zero moment (they are a gradient of a rigid-invariant quantity). A chain has no
material frame (no torsion), so a whirl that keeps every joint's angle (a conical mode) is not damped, and
a planar small oscillation about the straight chain is damped exactly stiffness-proportionally (C = beta K):
each mode's damping ratio is beta omega / 2. A damper on the curvature vector e1 x e2 would not be
objective (it resists rigid rotation).
"""

from __future__ import annotations

import numpy as np

from netsim.jit import njit


def _fade(length: np.ndarray, ref: np.ndarray):
    """s = min(1, (l/ref)^2) and ds/dl."""
    short = length < ref
    s = np.where(short, (length / ref) ** 2, 1.0)
    ds = np.where(short, 2.0 * length / ref**2, 0.0)
    return s, ds


def bending_forces(pa: np.ndarray, pb: np.ndarray, pc: np.ndarray, k_b, ref1, ref2):
    """Forces [J, 3] on the three points of each of J joints, and the bending energy [J] in total.

    Args: positions [J, 3] of the points before (a), at (b) and after (c) each joint; k_b [N m/rad]
    (scalar or [J]); ref1, ref2: reference (rest) lengths [m] of the two segments (scalars or [J]).
    """
    n = len(pa)
    d1, d2 = pb - pa, pc - pb
    l1 = np.linalg.norm(d1, axis=1, keepdims=True)
    l2 = np.linalg.norm(d2, axis=1, keepdims=True)
    degenerate = (l1 < 1e-12) | (l2 < 1e-12)  # coincident points: no direction, and s ~ 0 anyway
    l1, l2 = np.where(degenerate, 1.0, l1), np.where(degenerate, 1.0, l2)
    e1, e2 = d1 / l1, d2 / l2
    k = np.where(degenerate, 0.0, np.broadcast_to(np.asarray(k_b, float), (n,))[:, None])
    r1 = np.broadcast_to(np.asarray(ref1, float), (n,))[:, None]
    r2 = np.broadcast_to(np.asarray(ref2, float), (n,))[:, None]
    s1, ds1 = _fade(l1, r1)
    s2, ds2 = _fade(l2, r2)
    c = np.sum(e1 * e2, axis=1, keepdims=True)
    one_minus = 1.0 - c
    # dc/dp_a = -(e2 - c e1)/l1, dc/dp_c = (e1 - c e2)/l2, dc/dp_b = -(both)
    dca = -(e2 - c * e1) / l1
    dcc = (e1 - c * e2) / l2
    # dE/dp = k [ s2 (1-c) ds1 dl1/dp + s1 (1-c) ds2 dl2/dp - s1 s2 dc/dp ]
    # dl1/dp_a = -e1, dl1/dp_b = e1, dl2/dp_b = -e2, dl2/dp_c = e2
    gA = k * (s2 * one_minus * ds1 * (-e1) - s1 * s2 * dca)
    gC = k * (s1 * one_minus * ds2 * e2 - s1 * s2 * dcc)
    gB = -(gA + gC)
    energy = float(np.sum(k[:, 0] * s1[:, 0] * s2[:, 0] * one_minus[:, 0]))
    return -gA, -gB, -gC, energy


DEGENERATE_M = 1e-12  # coincident chain points: no direction (and the fade is ~0 anyway)


@njit(cache=True)
def _fade_scalar(length, ref):
    if length < ref:
        return (length / ref) ** 2, 2.0 * length / ref**2
    return 1.0, 0.0


@njit(cache=True)
def bending_joint(pa, pb, pc, k_b, ref1, ref2, fa, fb, fc):
    """Forces on the three points of one joint (written into fa, fb, fc [3]) and its energy [J]:
    E = k_b s1 s2 (1 - e1.e2) with the length fades s (bending_forces)."""
    d1 = pb - pa
    d2 = pc - pb
    l1 = np.sqrt(d1[0] ** 2 + d1[1] ** 2 + d1[2] ** 2)
    l2 = np.sqrt(d2[0] ** 2 + d2[1] ** 2 + d2[2] ** 2)
    if l1 < DEGENERATE_M or l2 < DEGENERATE_M or k_b == 0.0:
        fa[:] = 0.0
        fb[:] = 0.0
        fc[:] = 0.0
        return 0.0
    e1 = d1 / l1
    e2 = d2 / l2
    s1, ds1 = _fade_scalar(l1, ref1)
    s2, ds2 = _fade_scalar(l2, ref2)
    c = e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2]
    om = 1.0 - c
    for a in range(3):
        dca = -(e2[a] - c * e1[a]) / l1
        dcc = (e1[a] - c * e2[a]) / l2
        gA = k_b * (s2 * om * ds1 * (-e1[a]) - s1 * s2 * dca)
        gC = k_b * (s1 * om * ds2 * e2[a] - s1 * s2 * dcc)
        fa[a] = -gA
        fc[a] = -gC
        fb[a] = gA + gC
    return k_b * s1 * s2 * om


SIN2_FLOOR = 1e-24  # sin^2 theta below which a joint is straight to round-off: no direction to damp along


def bending_damping_forces(pa, pb, pc, va, vb, vc, k_b, beta, ref1, ref2):
    """Damping forces [J, 3] on the three points of each of J joints and their power [W] in total (<= 0):
    F = -beta k_b s1 s2 theta_dot d(theta)/dp (the module). The readable numpy form; the test oracle.

    Args: positions and velocities [J, 3] of the points a, b, c; k_b [N m/rad]; beta [s]; ref1, ref2: the
    fade lengths [m] (scalars or [J])."""
    n = len(pa)
    d1, d2 = pb - pa, pc - pb
    u1, u2 = vb - va, vc - vb
    l1 = np.linalg.norm(d1, axis=1, keepdims=True)
    l2 = np.linalg.norm(d2, axis=1, keepdims=True)
    e1, e2 = d1 / l1, d2 / l2
    c = np.sum(e1 * e2, axis=1, keepdims=True)
    sin2 = np.sum(np.cross(e1, e2) ** 2, axis=1, keepdims=True)
    de1 = (u1 - e1 * np.sum(e1 * u1, axis=1, keepdims=True)) / l1
    de2 = (u2 - e2 * np.sum(e2 * u2, axis=1, keepdims=True)) / l2
    c_dot = np.sum(de1 * e2 + e1 * de2, axis=1, keepdims=True)
    s1, _ = _fade(l1, np.broadcast_to(np.asarray(ref1, float), (n,))[:, None])
    s2, _ = _fade(l2, np.broadcast_to(np.asarray(ref2, float), (n,))[:, None])
    kb = (
        np.broadcast_to(np.asarray(k_b, float), (n,))[:, None] * np.broadcast_to(np.asarray(beta, float), (n,))[:, None]
    )
    g = np.where(sin2 > SIN2_FLOOR, kb * s1 * s2 * c_dot / np.where(sin2 > SIN2_FLOOR, sin2, 1.0), 0.0)
    dca = -(e2 - c * e1) / l1
    dcc = (e1 - c * e2) / l2
    fa, fc = -g * dca, -g * dcc
    fb = -(fa + fc)
    power = float(np.sum(fa * va + fb * vb + fc * vc))
    return fa, fb, fc, power


@njit(cache=True)
def damping_joint(pa, pb, pc, va, vb, vc, k_b, beta, ref1, ref2, fa, fb, fc):
    """Damping forces on the three points of one joint (written into fa, fb, fc [3]); their power [W]
    (<= 0). :func:`bending_damping_forces` for one joint."""
    d1 = pb - pa
    d2 = pc - pb
    l1 = np.sqrt(d1[0] ** 2 + d1[1] ** 2 + d1[2] ** 2)
    l2 = np.sqrt(d2[0] ** 2 + d2[1] ** 2 + d2[2] ** 2)
    fa[:] = 0.0
    fb[:] = 0.0
    fc[:] = 0.0
    if l1 < DEGENERATE_M or l2 < DEGENERATE_M or k_b == 0.0 or beta == 0.0:
        return 0.0
    e1 = d1 / l1
    e2 = d2 / l2
    c = e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2]
    x0 = e1[1] * e2[2] - e1[2] * e2[1]
    x1 = e1[2] * e2[0] - e1[0] * e2[2]
    x2 = e1[0] * e2[1] - e1[1] * e2[0]
    sin2 = x0 * x0 + x1 * x1 + x2 * x2
    if sin2 <= SIN2_FLOOR:
        return 0.0
    u1 = vb - va
    u2 = vc - vb
    r1 = e1[0] * u1[0] + e1[1] * u1[1] + e1[2] * u1[2]
    r2 = e2[0] * u2[0] + e2[1] * u2[1] + e2[2] * u2[2]
    c_dot = 0.0
    for a in range(3):
        c_dot += (u1[a] - e1[a] * r1) / l1 * e2[a] + e1[a] * (u2[a] - e2[a] * r2) / l2
    s1, _ = _fade_scalar(l1, ref1)
    s2, _ = _fade_scalar(l2, ref2)
    g = beta * k_b * s1 * s2 * c_dot / sin2
    power = 0.0
    for a in range(3):
        fa[a] = g * (e2[a] - c * e1[a]) / l1
        fc[a] = -g * (e1[a] - c * e2[a]) / l2
        fb[a] = -(fa[a] + fc[a])
        power += fa[a] * va[a] + fb[a] * vb[a] + fc[a] * vc[a]
    return power


@njit(cache=True)
def point_chain_damping(qpos, qvel, qfrc, qfrc_damping, pos0, qadr, joints, k_b, beta, ref):
    """Bending damping forces of chains of 3-slide point bodies (the cable net's threads; the arguments of
    :func:`point_chain_bending`, with qvel, beta [J] [s] and ``qfrc_damping``, a second sink that receives
    the damping forces alone, for the books), added to ``qfrc``; returns their power [W] (<= 0)."""
    pa, pb, pc = np.empty(3), np.empty(3), np.empty(3)
    va, vb, vc = np.empty(3), np.empty(3), np.empty(3)
    fa, fb, fc = np.empty(3), np.empty(3), np.empty(3)
    power = 0.0
    for j in range(joints.shape[0]):
        if beta[j] == 0.0:
            continue
        a, b, c = joints[j, 0], joints[j, 1], joints[j, 2]
        for x in range(3):
            pa[x] = pos0[a, x] + (qpos[qadr[a] + x] if qadr[a] >= 0 else 0.0)
            pb[x] = pos0[b, x] + (qpos[qadr[b] + x] if qadr[b] >= 0 else 0.0)
            pc[x] = pos0[c, x] + (qpos[qadr[c] + x] if qadr[c] >= 0 else 0.0)
            va[x] = qvel[qadr[a] + x] if qadr[a] >= 0 else 0.0
            vb[x] = qvel[qadr[b] + x] if qadr[b] >= 0 else 0.0
            vc[x] = qvel[qadr[c] + x] if qadr[c] >= 0 else 0.0
        power += damping_joint(pa, pb, pc, va, vb, vc, k_b[j], beta[j], ref[j], ref[j], fa, fb, fc)
        for x in range(3):
            if qadr[a] >= 0:
                qfrc[qadr[a] + x] += fa[x]
                qfrc_damping[qadr[a] + x] += fa[x]
            if qadr[b] >= 0:
                qfrc[qadr[b] + x] += fb[x]
                qfrc_damping[qadr[b] + x] += fb[x]
            if qadr[c] >= 0:
                qfrc[qadr[c] + x] += fc[x]
                qfrc_damping[qadr[c] + x] += fc[x]
    return power


@njit(cache=True)
def point_chain_bending(qpos, qfrc, pos0, qadr, joints, k_b, ref):
    """Bending forces of chains of 3-slide point bodies (the cable net's threads), added to ``qfrc``
    (qfrc_applied); returns the bending energy [J]. ``joints`` [J, 3]: the bodies (a, b, c) of each
    joint, at b; a body's position is pos0 + qpos[qadr : qadr + 3] (``qadr`` -1: fixed at pos0, no
    force); ``k_b`` [J] [N m/rad]; ``ref`` [J] both segments' fade length [m] (:func:`bending_joint`)."""
    pa, pb, pc = np.empty(3), np.empty(3), np.empty(3)
    fa, fb, fc = np.empty(3), np.empty(3), np.empty(3)
    energy = 0.0
    for j in range(joints.shape[0]):
        a, b, c = joints[j, 0], joints[j, 1], joints[j, 2]
        for x in range(3):
            pa[x] = pos0[a, x] + (qpos[qadr[a] + x] if qadr[a] >= 0 else 0.0)
            pb[x] = pos0[b, x] + (qpos[qadr[b] + x] if qadr[b] >= 0 else 0.0)
            pc[x] = pos0[c, x] + (qpos[qadr[c] + x] if qadr[c] >= 0 else 0.0)
        energy += bending_joint(pa, pb, pc, k_b[j], ref[j], ref[j], fa, fb, fc)
        for x in range(3):
            if qadr[a] >= 0:
                qfrc[qadr[a] + x] += fa[x]
            if qadr[b] >= 0:
                qfrc[qadr[b] + x] += fb[x]
            if qadr[c] >= 0:
                qfrc[qadr[c] + x] += fc[x]
    return energy
