"""Masses and armatures edited between steps (MuJoCo 4.1, measured).

MuJoCo marks a body "simple" when its joints are slides/hinges along the body axes with no parent
motion (``body_simple``); the mass matrix of its dofs then comes from the compile-time ``dof_M0``, so a
later change of ``body_mass`` or ``dof_armature`` does *not* reach M (mj_crb and mj_step ignore it),
while code that reads ``body_mass`` (momentum books) sees the new value. A bead on three world slides
and a winch slider on a fixed stand are simple bodies. Bodies whose inertia netsim edits at run time
are therefore made non-simple: the composite-rigid-body pass then computes their M from the current
fields. ``dof_simplenum`` counts runs of consecutive simple dofs, so it is recomputed for the whole model.
"""

from __future__ import annotations

import mujoco
import numpy as np


def make_inertia_editable(model: mujoco.MjModel, body_ids) -> None:
    """Let run-time changes of these bodies' ``body_mass`` and their dofs' ``dof_armature`` reach the mass
    matrix (see the module docstring)."""
    ids = np.atleast_1d(np.asarray(body_ids, dtype=np.int64))
    if ids.size == 0:
        return
    model.body_simple[ids] = 0
    simple = model.body_simple[model.dof_bodyid] != 0
    run = 0
    for i in range(model.nv - 1, -1, -1):
        run = run + 1 if simple[i] else 0
        model.dof_simplenum[i] = run
