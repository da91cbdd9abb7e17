"""The point body of slender models: a sphere on three world-axis slides (a net knot, a corner mass, a
tether bead). Its qpos rows are its position offset from the body's reference point, and equal its
qvel rows, which the compiled kernels rely on."""
from __future__ import annotations

import mujoco

AXES = {"x": (1.0, 0.0, 0.0), "y": (0.0, 1.0, 0.0), "z": (0.0, 0.0, 1.0)}


def add_point_body(parent, name: str, pos, joint_name, fixed: bool = False):
    """A body at ``pos`` under ``parent`` (an MjSpec body) with three slide joints named
    ``joint_name(axis)`` (none if ``fixed``); the caller adds its geom and sites."""
    body = parent.add_body(name=name, pos=pos)
    if not fixed:
        for axis, vec in AXES.items():
            body.add_joint(name=joint_name(axis), type=mujoco.mjtJoint.mjJNT_SLIDE, axis=vec)
    return body
