"""Contacts found before they touch: a contact's row at its true separation (contact.skin_reach_speed).

MuJoCo finds a contact once the two surfaces are within the pair's margin and builds its normal row for the
residual r = dist - margin: a_ref = -B (J v) - K I r (MuJoCo's computation chapter, the reference
acceleration). With a margin that row pushes as if the surfaces were already sunk into each other by the
margin. Written back to r = dist, the row of the implicit (backward-Euler) law is that law at the contact's
true separation: its force f = -k (dist + h v+) - c v+ where that is positive and none where the step leaves
a gap (the solver's f >= 0 does the rest). A contact met within a step is then stopped at the surface in that
step. With no margin the contact is found only after the step that carried the surfaces into each other, sunk
in by up to the approach speed times the step, and the next step's stiff row throws it back out at about that
speed: a discrete contact's late detection turned into a rebound (tests/test_thread_skin.py measures both).

The impedance I must not depend on r (solimp's dmin = dmax, as the implicit law sets them), or the row's
regulariser would still be the margin's.
"""

from __future__ import annotations

import numpy as np

# mjtCone.mjCONE_ELLIPTIC: the contact layer imports no MuJoCo (the value is checked against MuJoCo's enum in
# tests/test_kernels.py)
ELLIPTIC_CONE = 1


def flex_contact_rows(model, data) -> np.ndarray:
    """The constraint rows that carry the residual r of the contacts with a flex side: the normal row of an
    elliptic (or frictionless) contact, every edge of a pyramidal one."""
    n = data.ncon
    if n == 0:
        return np.empty(0, np.int64)
    contacts = data.contact
    flex = contacts.flex[:n]
    start = contacts.efc_address[:n]
    keep = ((flex[:, 0] >= 0) | (flex[:, 1] >= 0)) & (start >= 0)
    start, dim = start[keep], contacts.dim[:n][keep]
    if int(model.opt.cone) == ELLIPTIC_CONE:
        return start.astype(np.int64)
    count = np.where(dim == 1, 1, 2 * (dim - 1))  # a pyramidal contact's edges all carry r
    first = np.repeat(start, count)
    within = np.arange(count.sum()) - np.repeat(np.cumsum(count) - count, count)
    return (first + within).astype(np.int64)


def rows_at_true_separation(model, data) -> int:
    """Between ``mj_step1`` and ``mj_step2``: take the margin back out of the flex contacts' rows (the module
    docstring), a_ref += -K I margin. Returns how many rows were rewritten."""
    rows = flex_contact_rows(model, data)
    if rows.size:
        kbip = data.efc_KBIP[rows]
        data.efc_aref[rows] -= kbip[:, 0] * kbip[:, 2] * data.efc_margin[rows]
    return int(rows.size)
