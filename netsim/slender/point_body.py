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


#: a rotor's mass as a fraction of its knot's: it carries only the spin inertia (its centre sits on its ball
#: joint and never moves); the knot's mass moves with the point body
ROTOR_MASS_FRACTION = 1e-6


def add_rotor(parent, name: str, pos, spin_inertia: float, mass: float):
    """The orientation of a point body that bends threads (netsim.slender.beam): a body on a ball joint
    at ``pos`` with the knot's spin inertia [kg m^2], no geom. A sphere's spin and translation are
    independent, so the rotor needs no translation of its own: it is a world body, and the beam forces
    couple it to its knot. Added after every point body, so that the point bodies' qpos rows stay their
    dof rows."""
    body = parent.add_body(name=name, pos=pos)
    body.explicitinertial = True
    body.ipos = [0.0, 0.0, 0.0]  # the centre on the joint (MjSpec would otherwise take the body's pos)
    body.mass = mass * ROTOR_MASS_FRACTION
    body.inertia = [spin_inertia] * 3
    body.add_joint(name=name, type=mujoco.mjtJoint.mjJNT_BALL)
    return body
