"""Cords through rings (netsim.components.cord, model.md §10)."""
from __future__ import annotations

import mujoco
import numpy as np

from netsim.components.base import SceneParts
from netsim.components.cord import CordComponent, CordDesign
from netsim.verify.cords import cord_ring


def test_cord_ring_case():
    """The verify case: ring force = T (u_A + u_B) to 1e-9, length = the winch's within the stretch,
    the ring slides to the middle, the pulley statics to 1e-3."""
    r = cord_ring()
    assert r.passed, "\n".join(c.line() for c in r.checks if not c.passed)


def test_cord_through_many_rings_is_one_length_and_one_tension():
    """A cord through 12 rings on fixed posts, its end on a 2 kg body pulled away by 20 N: the tension
    is the pull, equal in every segment (one tendon, one force), and the length is the sum of the
    segments, stretched by T / (EA / L)."""
    spec = mujoco.MjSpec()
    spec.option.timestep = 1e-3
    spec.option.gravity = [0.0, 0.0, 0.0]
    posts = [(0.3 * k, 0.2 * (-1) ** k, 0.0) for k in range(12)]
    spec.worldbody.add_site(name="start", pos=[-0.3, 0.0, 0.0])
    names = ["start"]
    for k, p in enumerate(posts):
        spec.worldbody.add_site(name=f"ring{k}", pos=list(p))
        names.append(f"ring{k}")
    end = spec.worldbody.add_body(name="end", pos=[3.8, -0.2, 0.0])  # in line with the last post: pulled along x
    end.add_joint(type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[1, 0, 0], damping=20.0)
    end.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[0.02, 0, 0], mass=2.0)
    end.add_site(name="end")
    names.append("end")
    route = tuple(names)
    pts = np.array([[-0.3, 0.0, 0.0], *posts, [3.8, -0.2, 0.0]])
    rest = float(np.linalg.norm(np.diff(pts, axis=0), axis=1).sum()) + 0.05  # slack by 5 cm at the start
    cord = CordComponent(CordDesign(route=route, rest_length=rest, axial_stiffness=1e5), "implicit", 1e-3)
    cord.add_to_spec(spec, SceneParts([cord]))
    m = spec.compile()
    cord.after_compile(m)
    d = mujoco.MjData(m)
    cord.bind(m, d)
    d.xfrc_applied[m.body("end").id, 0] = 20.0
    for _ in range(4000):
        mujoco.mj_step(m, d)
    mujoco.mj_forward(m, d)
    T = cord.tension()
    assert abs(T - 20.0) < 1e-6 * 20, f"tension {T} N against the 20 N pull"
    assert abs(cord.length() - cord.segment_lengths().sum()) < 1e-12
    assert abs(cord.length() - rest * (1 + 20.0 / 1e5)) < 1e-6, (cord.length(), rest)
