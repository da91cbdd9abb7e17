"""One thread of the collision skin on bare boxes: is the skin's contact row passive at a face, an edge, a seam?
(issue #19, docs/notes/cable_net.md). Used by tests/test_thread_skin.py.

The scene: a 1 m thread between two point knots (3 slides each), a 1D flex of the skin's radius with the
given contact row (solref, solimp), no tendon, frictionless, on boxes fixed in the world. It is built as
netsim builds a net on a target, so that the contact MuJoCo makes is the one a run makes:

- the boxes are **mesh hulls** (``hull="mesh"``, the default), as a target's convex decomposition is: MuJoCo
  collides a flex capsule with a mesh through its general convex collider, which returns one contact per
  pair, where a box primitive (``hull="box"``) has a dedicated capsule-box collider that returns two;
- the flex has the node **priority** over the hulls (netsim.scene.collision.NODE_PRIORITY), so the contact
  takes the skin's solref and solimp whole; without it MuJoCo averages the impedance with the hull's default
  (0.95 instead of the skin's 0.9998), a far softer row than any run has;
- with ``end_sphere_radius`` each knot has its own colliding sphere, as the cable net's section points
  (netsim.net.cable: a section point's sphere has the thread's radius) and the lumped net's knots (their own,
  larger, radius) have; with the skin's row, or with ``end_row`` (solref, solimp): in a run a node's sphere
  has the knots' contact law (netsim.contact.pairs, 'resolved' by default: a softer spring than the skin's
  implicit row).
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from netsim.scene.collision import NODE_PRIORITY, TARGET_PRIORITY

SETTLE_S = 0.5  # s on the first box before the slide: the skin's row at rest under the load


@dataclass(frozen=True)
class SkinRow:
    """The skin's contact row and the thread it sits on: solref [2], solimp [5], each knot's mass [kg],
    the skin's radius [m]."""

    solref: tuple[float, float]
    solimp: tuple[float, float, float, float, float]
    knot_mass: float
    radius: float


def _hull_xml(index: int, box, hull: str) -> tuple[str, str]:
    """(asset, geom) of one fixed box: half sizes and centre, 6 numbers [m]."""
    sx, sy, sz, px, py, pz = box
    if hull == "box":
        return (
            "",
            f'<geom type="box" size="{sx} {sy} {sz}" pos="{px} {py} {pz}" condim="1" priority="{TARGET_PRIORITY}"/>',
        )
    if hull == "ridge":  # a prism whose top is a ridge along y over the box's centre (a chord on a convex hull)
        vertices = " ".join(
            [f"{a * sx} {b * sy} {-sz}" for a in (-1, 1) for b in (-1, 1)] + [f"0 {b * sy} {sz}" for b in (-1, 1)]
        )
    elif hull == "mesh":
        vertices = " ".join(f"{a * sx} {b * sy} {c * sz}" for a in (-1, 1) for b in (-1, 1) for c in (-1, 1))
    else:
        raise ValueError(f"hull: 'mesh', 'ridge' or 'box', not {hull!r}")
    return (
        f'<mesh name="hull{index}" vertex="{vertices}"/>',
        f'<geom type="mesh" mesh="hull{index}" pos="{px} {py} {pz}" condim="1" priority="{TARGET_PRIORITY}"/>',
    )


def _row_xml(solref, solimp) -> str:
    """The contact attributes of a node's row: frictionless, with the node priority over the hulls."""
    sr, si = " ".join(f"{v:.12g}" for v in solref), " ".join(f"{v:.12g}" for v in solimp)
    return f'condim="1" priority="{NODE_PRIORITY}" solref="{sr}" solimp="{si}"'


def thread_on_boxes(
    skin: SkinRow,
    boxes,
    timestep: float,
    gravity: float,
    angle_deg: float = 0.0,
    shift_x: float = 0.0,
    hull: str = "mesh",
    end_sphere_radius: float | None = None,
    end_row=None,
) -> tuple[mujoco.MjModel, mujoco.MjData]:
    """The scene above: ``boxes`` (half sizes and centre, 6 numbers each [m]), gravity along z [m/s^2], the
    thread at ``angle_deg`` to x, centred at x = ``shift_x``, resting on z = 0 (its skin, or its knots'
    spheres of ``end_sphere_radius`` [m] when they are the larger, touching it)."""
    parts = [_hull_xml(i, b, hull) for i, b in enumerate(boxes)]
    assets, geoms = "".join(a for a, _ in parts), "".join(g for _, g in parts)
    row = _row_xml(skin.solref, skin.solimp)
    if end_sphere_radius is None:
        sphere = 'size="1e-4" contype="0" conaffinity="0"'
        height = skin.radius
    else:
        sphere = f'size="{end_sphere_radius}" {row if end_row is None else _row_xml(*end_row)}'
        height = max(skin.radius, end_sphere_radius)
    a = np.deg2rad(angle_deg)
    ends = [(shift_x + s * 0.5 * np.cos(a), s * 0.5 * np.sin(a)) for s in (-1.0, 1.0)]
    bodies = "".join(
        f'<body name="{n}" pos="{x} {y} {height}"><joint type="slide" axis="1 0 0"/>'
        f'<joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/>'
        f'<geom type="sphere" mass="{skin.knot_mass}" {sphere}/></body>'
        for n, (x, y) in zip("ab", ends)
    )
    xml = (
        f'<mujoco><option timestep="{timestep}" gravity="0 0 {gravity}" integrator="Euler" solver="Newton" '
        f'tolerance="1e-12" iterations="100"/><asset>{assets}</asset><worldbody>{geoms}{bodies}</worldbody>'
        f'<deformable><flex name="skin" dim="1" body="a b" vertex="0 0 0 0 0 0" element="0 1" '
        f'radius="{skin.radius}"><contact {row}/></flex></deformable></mujoco>'
    )
    model = mujoco.MjModel.from_xml_string(xml)
    return model, mujoco.MjData(model)


def slide_energy_gain(
    skin: SkinRow,
    boxes,
    timestep: float,
    gravity: float,
    slide_s: float,
    angle_deg: float = 0.0,
    shift_x: float = 0.0,
    hull: str = "mesh",
    end_sphere_radius: float | None = None,
    end_row=None,
) -> tuple[float, float]:
    """(largest rise, largest gain in one step) of KE + m g z, over the slide's kinetic energy: the thread
    settles on the boxes for SETTLE_S, is given 1 m/s along x and slides for ``slide_s``. A passive row gains
    nothing beyond the solver's residual."""
    model, data = thread_on_boxes(skin, boxes, timestep, gravity, angle_deg, shift_x, hull, end_sphere_radius, end_row)
    m = skin.knot_mass
    for _ in range(int(SETTLE_S / timestep)):
        mujoco.mj_step(model, data)
    data.qvel[0::3] = 1.0

    def energy() -> float:
        return 0.5 * m * float(data.qvel @ data.qvel) - m * gravity * float(data.qpos[2] + data.qpos[5])

    e0, rise, gain, last = energy(), 0.0, 0.0, 0.0
    for _ in range(int(slide_s / timestep)):
        mujoco.mj_step(model, data)
        now = energy() - e0
        rise, gain, last = max(rise, now), max(gain, now - last), now
    slide_energy = m  # two knots at 1 m/s: 2 x m (1 m/s)^2 / 2
    return rise / slide_energy, gain / slide_energy


def pressed_elastic_energy(
    skin: SkinRow,
    timestep: float,
    gravity: float,
    hull: str = "mesh",
    end_sphere_radius: float | None = None,
    end_row=None,
) -> float:
    """The elastic energy the pressed thread's contacts hold at rest on one face, over the slide's kinetic
    energy: sum over contacts of f |dist| / 2 (a linear spring's f x / 2) after SETTLE_S. A contact that appears
    or vanishes at full depth (another hull taking the load at a seam) can release at most about this."""
    model, data = thread_on_boxes(
        skin,
        ((3.0, 3.0, 0.5, 0.0, 0.0, -0.5),),
        timestep,
        gravity,
        hull=hull,
        end_sphere_radius=end_sphere_radius,
        end_row=end_row,
    )
    for _ in range(int(SETTLE_S / timestep)):
        mujoco.mj_step(model, data)
    f6 = np.zeros(6)
    energy = 0.0
    for i in range(data.ncon):
        mujoco.mj_contactForce(model, data, i, f6)
        energy += 0.5 * abs(f6[0]) * max(0.0, -float(data.contact[i].dist))
    return energy / skin.knot_mass


def drop_on_ridge(
    skin: SkinRow, timestep: float, speed: float, margin: float, start_gap: float, fall_s: float = 0.05
) -> tuple[float, float]:
    """(deepest sink of the skin into the hull [m], rebound speed over the approach speed) of a bare thread
    dropped at ``speed`` [m/s], no gravity, across the ridge of a mesh prism under its middle: one contact,
    as a taut chord meets a convex hull (the headline's threads across the stage). Its skin starts
    ``start_gap`` [m] above the ridge. ``margin`` [m]: the flex's contact margin, its rows written back to the
    true separation each step (netsim.contact.speculative, contact.skin_reach_speed); 0: MuJoCo's contact
    as found."""
    from netsim.contact.speculative import rows_at_true_separation

    model, data = thread_on_boxes(skin, ((1.0, 3.0, 0.5, 0.0, 0.0, -0.5),), timestep, 0.0, hull="ridge")
    model.flex_margin[0] = margin
    data.qpos[2] = data.qpos[5] = start_gap
    data.qvel[2] = data.qvel[5] = -speed
    deepest = 0.0
    for _ in range(int(round(fall_s / timestep))):
        mujoco.mj_step1(model, data)
        if margin > 0.0:
            rows_at_true_separation(model, data)
        mujoco.mj_step2(model, data)
        deepest = max(deepest, -float(0.5 * (data.qpos[2] + data.qpos[5])))  # the thread's middle, on the ridge
    return deepest, float(0.5 * (data.qvel[2] + data.qvel[5])) / speed
