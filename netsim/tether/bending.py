"""Bending of a bead chain: rotational springs between consecutive segments.

For a joint at point b between segments (p_a -> p_b) and (p_b -> p_c), with unit vectors
e1 = (p_b - p_a)/l1, e2 = (p_c - p_b)/l2, the energy E = k_b (1 - e1.e2) (= k_b theta^2/2 for small
angles) gives F = -dE/dx with d(e1.e2)/dp_a = -(P1 e2)/l1, d(e1.e2)/dp_c = (P2 e1)/l2,
d/dp_b = -(sum of both), P = I - e e^T. The forces are internal (they sum to zero and exert no net
torque), so momentum is conserved.

Forces are explicit (evaluated at the start of the step): stable while h omega < ~1, which a real
tether (EI ~ 1e-3 N m^2) meets by orders of magnitude. A clamped root is a joint whose first
segment is a fixed direction (stiffness 2 k_b: it carries half a segment).

Not modelled (yet): bending damping. model.md's xi_b = 0.014 is small, and a damper on the
curvature vector e1 x e2 is not objective (it resists rigid rotation); an objective form is future work.
"""
from __future__ import annotations

import numpy as np


def reel_joint_forces(pa: np.ndarray, pb: np.ndarray, pc: np.ndarray, k_b: float, segment_length: float):
    """Forces on (bead before, last bead, port) of the joint between the last released segment and
    the reel segment, whose stiffness fades with the reel's length l: E = k_b s(l) (1 - e1.e2),
    s = min(1, (l / l_s)^2).

    Why: when the next bead is released (on the reel line, netsim.tether.runtime) this joint becomes
    an ordinary one with the same angle and s = 1, and the new reel joint starts straight with s ~ 0,
    so the bending energy is continuous through releases (no energy is injected). The gradient
    includes the ds/dl term, so the forces stay conservative and internal."""
    fa, fb, fc, _ = bending_forces(pa[None], pb[None], pc[None], 1.0)
    d2 = pc - pb
    l2 = float(np.linalg.norm(d2))
    e1 = (pb - pa) / np.linalg.norm(pb - pa)
    e2 = d2 / l2
    one_minus = 1.0 - float(e1 @ e2)
    if l2 < segment_length:
        s, ds = (l2 / segment_length) ** 2, 2.0 * l2 / segment_length**2
    else:
        s, ds = 1.0, 0.0
    f_len = -k_b * ds * one_minus * e2  # -dE/dp_c of the s(l) factor (and +on p_b)
    fa, fb, fc = k_b * s * fa[0], k_b * s * fb[0] - f_len, k_b * s * fc[0] + f_len
    return fa, fb, fc, k_b * s * one_minus


def bending_forces(pa: np.ndarray, pb: np.ndarray, pc: np.ndarray, k_b):
    """Forces [J, 3] on the three points of each of J joints, and the bending energy [J] in total.

    Args: positions [J, 3] of the points before (a), at (b) and after (c) each joint; k_b [N m/rad]
    (scalar or [J]).
    """
    d1, d2 = pb - pa, pc - pb
    l1 = np.linalg.norm(d1, axis=1, keepdims=True)
    l2 = np.linalg.norm(d2, axis=1, keepdims=True)
    e1, e2 = d1 / l1, d2 / l2
    k = np.broadcast_to(np.asarray(k_b, float), (len(pa),))[:, None]
    dot12 = np.sum(e1 * e2, axis=1, keepdims=True)
    fa = -k * (e2 - dot12 * e1) / l1
    fc = k * (e1 - dot12 * e2) / l2
    fb = -(fa + fc)
    return fa, fb, fc, float(np.sum(k[:, 0] * (1.0 - dot12[:, 0])))
