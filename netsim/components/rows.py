"""Compiled readers of MuJoCo's constraint rows and sites, called every step by the components (one
place; a numpy expression on a handful of rows costs more in call overhead than the step's own work:
the S7 headline's four closing cords read through numpy took ~7 s of its 140 s)."""

from __future__ import annotations

import mujoco

from netsim.jit import njit

LIMIT_TENDON = int(mujoco.mjtConstraint.mjCNSTR_LIMIT_TENDON)
EQUALITY = int(mujoco.mjtConstraint.mjCNSTR_EQUALITY)


@njit(cache=True)
def row_force(efc_force, efc_type, efc_id, row_type, row_id):
    """Sum of the forces of the constraint rows of one element (type, id) in the last step."""
    f = 0.0
    for r in range(efc_force.shape[0]):
        if efc_type[r] == row_type and efc_id[r] == row_id:
            f += efc_force[r]
    return f


@njit(cache=True)
def peak_limit_force(efc_force, efc_type, efc_id, limit_type, first_id, end_id, peak):
    """max(peak, largest force of the limit rows of tendons first_id <= id < end_id) [N]."""
    for r in range(efc_force.shape[0]):
        if efc_type[r] == limit_type and first_id <= efc_id[r] < end_id and efc_force[r] > peak:
            peak = efc_force[r]
    return peak


@njit(cache=True)
def polyline_length(points, ids, first):
    """Length [m] of the polyline through ``points[ids[first]], points[ids[first + 1]], ...`` (the
    segments summed in order)."""
    total = 0.0
    for s in range(first, ids.shape[0] - 1):
        a, b = ids[s], ids[s + 1]
        dx = points[b, 0] - points[a, 0]
        dy = points[b, 1] - points[a, 1]
        dz = points[b, 2] - points[a, 2]
        total += (dx * dx + dy * dy + dz * dz) ** 0.5
    return total


@njit(cache=True)
def tendon_length_and_rate(ten_length, ten_J, rowadr, rownnz, colind, tendon, qvel, h, skip_dof):
    """(length [m], rate [m/s] less the part from dof ``skip_dof``) of a tendon at the current state,
    from the data's last forward pass, which describes the start of the last step: l + h J qvel
    (semi-implicit Euler moved qpos by h qvel over that step; J, a step old, is exact to O(h^2) of the
    tendon's curvature). ``skip_dof`` (-1: none): a dof whose motion the caller sets itself (a drum)."""
    rate = 0.0
    skipped = 0.0
    a = rowadr[tendon]
    for i in range(a, a + rownnz[tendon]):
        part = ten_J[i] * qvel[colind[i]]
        rate += part
        if colind[i] == skip_dof:
            skipped += part
    return ten_length[tendon] + h * rate, rate - skipped
