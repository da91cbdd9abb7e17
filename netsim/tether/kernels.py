"""Compiled per-step kernels of the bead-chain tether: the chain's bending forces and their damping (each
joint by netsim.slender.chain_bending.bending_joint and damping_joint) deposited on the beads, the net and the chaser, and the
reel segment's row for the coming step. They read MjData state and write model and
data fields in place; nothing is allocated per step."""

from __future__ import annotations

import numpy as np

from netsim.jit import njit
from netsim.laws.quaternion import quat_to_mat_into
from netsim.laws.tendon_limit import implicit_row
from netsim.slender.chain_bending import bending_joint, damping_joint


@njit(cache=True)
def body_point_state(qpos, qvel, qadr, dadr, fixed_pos, local, R, out_p, out_v):
    """World position and velocity of a point fixed in a free body (``local`` [3] in its frame; the chaser's
    tether port): ``qadr``/``dadr`` its free joint's addresses, < 0: the body is fixed at ``fixed_pos``. Writes R [3, 3], out_p [3], out_v [3]."""
    if qadr < 0:
        for a in range(3):
            out_p[a] = fixed_pos[a] + local[a]
            out_v[a] = 0.0
            for b in range(3):
                R[a, b] = 1.0 if a == b else 0.0
        return
    quat_to_mat_into(qpos[qadr + 3 : qadr + 7], R)
    # free joint: linear velocity in the world frame, angular velocity in the body frame
    wx, wy, wz = qvel[dadr + 3], qvel[dadr + 4], qvel[dadr + 5]
    cx = wy * local[2] - wz * local[1]
    cy = wz * local[0] - wx * local[2]
    cz = wx * local[1] - wy * local[0]
    for a in range(3):
        out_p[a] = qpos[qadr + a] + R[a, 0] * local[0] + R[a, 1] * local[1] + R[a, 2] * local[2]
        out_v[a] = qvel[dadr + a] + R[a, 0] * cx + R[a, 1] * cy + R[a, 2] * cz


@njit(cache=True)
def _add_chaser_force(qfrc, dadr, R, centre, point, f):
    """Generalised force of a world force f applied at ``point`` on the free chaser (origin ``centre``,
    rotation R): the force on the translational dofs, R^T ((p - x) x f) on the rotational ones."""
    rx, ry, rz = point[0] - centre[0], point[1] - centre[1], point[2] - centre[2]
    tx, ty, tz = ry * f[2] - rz * f[1], rz * f[0] - rx * f[2], rx * f[1] - ry * f[0]
    for a in range(3):
        qfrc[dadr + a] += f[a]
        qfrc[dadr + 3 + a] += R[0, a] * tx + R[1, a] * ty + R[2, a] * tz


@njit(cache=True)
def _deposit(qfrc, p, f, k, node_dadr, bead_dadr, port_force):
    """Add the force f on chain point p (0: attach node, 1..k: beads, k+1: the port)."""
    if p == 0:
        if node_dadr >= 0:
            for a in range(3):
                qfrc[node_dadr + a] += f[a]
    elif p == k + 1:
        for a in range(3):
            port_force[a] += f[a]
    else:
        for a in range(3):
            qfrc[bead_dadr[p - 1] + a] += f[a]


@njit(cache=True)
def tether_bending(
    qpos,
    qfrc,
    node_qadr,
    node_dadr,
    node_pos0,
    bead_qadr,
    bead_dadr,
    bead_pos0,
    n_released,
    port,
    R,
    chaser_qadr,
    chaser_dadr,
    chaser_fixed_centre,
    k_b,
    k_reel,
    rest,
    segment_length,
    clamped,
    k_clamp,
    pts,
):
    """Bending forces of the released chain (attach node, beads 1..k, port) for the coming step,
    added to ``qfrc`` (qfrc_applied, which the engine clears before every step's hooks, so that
    several components can act on a shared body); returns the bending energy [J]. Fade references: half the rest length for the segments (only a slack chain
    piling up reaches them), a quarter segment for the reel piece (it grows from zero after a
    release, so its joint starts at zero energy). ``clamped``: the line leaves the port along the
    chaser's -z with a bending moment (a cantilever root, k_clamp), the B3 test stand."""
    k = n_released
    if k < 1:
        return 0.0
    chaser_centre = qpos[chaser_qadr : chaser_qadr + 3] if chaser_qadr >= 0 else chaser_fixed_centre
    # chain points
    for a in range(3):
        pts[0, a] = node_pos0[a] + (qpos[node_qadr + a] if node_qadr >= 0 else 0.0)
        pts[k + 1, a] = port[a]
    for i in range(k):
        for a in range(3):
            pts[i + 1, a] = bead_pos0[i, a] + qpos[bead_qadr[i] + a]
    fa = np.empty(3)
    fb = np.empty(3)
    fc = np.empty(3)
    port_force = np.zeros(3)
    energy = 0.0
    for j in range(k):  # the joint at bead j+1, between pieces j and j+1 (piece k is the reel)
        kj = k_b[j] if j < k - 1 else k_reel
        r1 = 0.5 * rest[j]
        r2 = 0.5 * rest[j + 1] if j < k - 1 else 0.25 * segment_length
        energy += bending_joint(pts[j], pts[j + 1], pts[j + 2], kj, r1, r2, fa, fb, fc)
        _deposit(qfrc, j, fa, k, node_dadr, bead_dadr, port_force)
        _deposit(qfrc, j + 1, fb, k, node_dadr, bead_dadr, port_force)
        _deposit(qfrc, j + 2, fc, k, node_dadr, bead_dadr, port_force)
    if clamped:
        virtual = pts[k + 1] + 0.5 * segment_length * R[:, 2]
        energy += bending_joint(
            pts[k], pts[k + 1], virtual, k_clamp, 0.25 * segment_length, 0.25 * segment_length, fa, fb, fc
        )
        for a in range(3):
            qfrc[bead_dadr[k - 1] + a] += fa[a]
        port_force += fb
        if chaser_dadr >= 0:
            _add_chaser_force(qfrc, chaser_dadr, R, chaser_centre, virtual, fc)
    if chaser_dadr >= 0:
        _add_chaser_force(qfrc, chaser_dadr, R, chaser_centre, port, port_force)
    return energy


@njit(cache=True)
def _point_velocity(qvel, p, k, node_dadr, bead_dadr, v_port, out):
    """Velocity of chain point p (0: attach node, 1..k: beads, k+1: the port) into ``out`` [3]."""
    for a in range(3):
        if p == 0:
            out[a] = qvel[node_dadr + a] if node_dadr >= 0 else 0.0
        elif p == k + 1:
            out[a] = v_port[a]
        else:
            out[a] = qvel[bead_dadr[p - 1] + a]


@njit(cache=True)
def tether_bending_damping(
    qpos,
    qvel,
    qfrc,
    qfrc_damping,
    node_dadr,
    bead_dadr,
    n_released,
    v_port,
    R,
    chaser_qadr,
    chaser_dadr,
    chaser_fixed_centre,
    k_b,
    k_reel,
    beta,
    rest,
    segment_length,
    clamped,
    k_clamp,
    pts,
):
    """The damping of :func:`tether_bending`'s joints (netsim.slender.chain_bending.damping_joint, beta [s])
    at the chain points ``pts`` that it wrote this step, with the points' velocities (``v_port`` the port's),
    added to ``qfrc`` and, alone, to ``qfrc_damping`` (the books); returns their power [W] (<= 0)."""
    k = n_released
    if k < 1 or beta == 0.0:
        return 0.0
    chaser_centre = qpos[chaser_qadr : chaser_qadr + 3] if chaser_qadr >= 0 else chaser_fixed_centre
    va, vb, vc = np.empty(3), np.empty(3), np.empty(3)
    fa, fb, fc = np.empty(3), np.empty(3), np.empty(3)
    port_force = np.zeros(3)
    port_twice = np.zeros(3)  # the second sink's copy of the port's share (port_force carries it)
    power = 0.0
    for j in range(k):
        kj = k_b[j] if j < k - 1 else k_reel
        r1 = 0.5 * rest[j]
        r2 = 0.5 * rest[j + 1] if j < k - 1 else 0.25 * segment_length
        _point_velocity(qvel, j, k, node_dadr, bead_dadr, v_port, va)
        _point_velocity(qvel, j + 1, k, node_dadr, bead_dadr, v_port, vb)
        _point_velocity(qvel, j + 2, k, node_dadr, bead_dadr, v_port, vc)
        power += damping_joint(pts[j], pts[j + 1], pts[j + 2], va, vb, vc, kj, beta, r1, r2, fa, fb, fc)
        _deposit(qfrc, j, fa, k, node_dadr, bead_dadr, port_force)
        _deposit(qfrc, j + 1, fb, k, node_dadr, bead_dadr, port_force)
        _deposit(qfrc, j + 2, fc, k, node_dadr, bead_dadr, port_force)
        _deposit(qfrc_damping, j, fa, k, node_dadr, bead_dadr, port_twice)
        _deposit(qfrc_damping, j + 1, fb, k, node_dadr, bead_dadr, port_twice)
        _deposit(qfrc_damping, j + 2, fc, k, node_dadr, bead_dadr, port_twice)
    if clamped:
        # the virtual point moves with the chaser: v_port + omega x (virtual - port)
        virtual = pts[k + 1] + 0.5 * segment_length * R[:, 2]
        _point_velocity(qvel, k, k, node_dadr, bead_dadr, v_port, va)
        arm = virtual - pts[k + 1]
        if chaser_dadr >= 0:
            wb = qvel[chaser_dadr + 3 : chaser_dadr + 6]
            w = R @ wb
            vc[0] = v_port[0] + w[1] * arm[2] - w[2] * arm[1]
            vc[1] = v_port[1] + w[2] * arm[0] - w[0] * arm[2]
            vc[2] = v_port[2] + w[0] * arm[1] - w[1] * arm[0]
        else:
            vc[:] = v_port
        power += damping_joint(
            pts[k],
            pts[k + 1],
            virtual,
            va,
            v_port,
            vc,
            k_clamp,
            beta,
            0.25 * segment_length,
            0.25 * segment_length,
            fa,
            fb,
            fc,
        )
        for a in range(3):
            qfrc[bead_dadr[k - 1] + a] += fa[a]
            qfrc_damping[bead_dadr[k - 1] + a] += fa[a]
        port_force += fb
        if chaser_dadr >= 0:
            _add_chaser_force(qfrc, chaser_dadr, R, chaser_centre, virtual, fc)
            _add_chaser_force(qfrc_damping, chaser_dadr, R, chaser_centre, virtual, fc)
    if chaser_dadr >= 0:
        _add_chaser_force(qfrc, chaser_dadr, R, chaser_centre, pts[k + 1], port_force)
        _add_chaser_force(qfrc_damping, chaser_dadr, R, chaser_centre, pts[k + 1], port_force)
    return power


@njit(cache=True)
def line_piece(
    qpos, qvel, chaser_qadr, chaser_dadr, chaser_fixed_centre, port_local, R, port, v_port, end_qadr, end_dadr, end_pos0
):
    """Port state (written into R [3, 3], port [3], v_port [3]) and the straight paid-out piece from the
    port to the line's last released point (a 3-slide body: end_qadr/end_dadr, end_pos0): returns its
    (length [m], lengthening rate [m/s])."""
    body_point_state(qpos, qvel, chaser_qadr, chaser_dadr, chaser_fixed_centre, port_local, R, port, v_port)
    ux = end_pos0[0] + (qpos[end_qadr] if end_qadr >= 0 else 0.0) - port[0]
    uy = end_pos0[1] + (qpos[end_qadr + 1] if end_qadr >= 0 else 0.0) - port[1]
    uz = end_pos0[2] + (qpos[end_qadr + 2] if end_qadr >= 0 else 0.0) - port[2]
    vx = (qvel[end_dadr] if end_dadr >= 0 else 0.0) - v_port[0]
    vy = (qvel[end_dadr + 1] if end_dadr >= 0 else 0.0) - v_port[1]
    vz = (qvel[end_dadr + 2] if end_dadr >= 0 else 0.0) - v_port[2]
    piece = np.sqrt(ux * ux + uy * uy + uz * uz)
    rate = (vx * ux + vy * uy + vz * uz) / piece if piece > 0.0 else 0.0
    return piece, rate


@njit(cache=True)
def reel_row(
    tid,
    upper,
    reel_rest,
    length,
    rate,
    stiffness_length_floor,
    EA,
    relaxation_time,
    invweight,
    h,
    predictive,
    tendon_range,
    tendon_solref,
    tendon_solimp,
):
    """Set the reel tendon's limit row for the coming step: a tension-only Kelvin-Voigt piece of rest
    length ``reel_rest`` (stiffness EA / max(reel_rest, floor), damping relaxation_time x stiffness:
    the same material as the segments), implicit law; with ``predictive``, a slack reel whose
    length [m] and rate [m/s] carry it past ``upper`` within the step acts in this step. Returns
    the stiffness the row has [N/m]: EA / l, or less where the row is capped (implicit_row)."""
    K = EA / max(reel_rest, stiffness_length_floor)
    C = relaxation_time * K
    d = implicit_row(K, C, invweight, h, tendon_solref[tid], tendon_solimp[tid])
    if d >= 1e-4:  # the implicit row: solref[0] = -K d R with R = w (1 - d) / d
        K_row = -tendon_solref[tid, 0] / (invweight * (1.0 - d))
    else:
        K_row = K
    tendon_range[tid, 1] = upper
    if predictive and d >= 1e-4:
        x = length - upper
        if x <= 0.0 and x + h * rate > 0.0:
            b = (1.0 / h) * (1.0 + K * x / ((K * h + C) * rate))
            tendon_range[tid, 1] = length * (1.0 - 1e-13)
            tendon_solref[tid, 0] = 0.0
            tendon_solref[tid, 1] = -b * d
    return K_row
