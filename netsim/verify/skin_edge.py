"""One thread of the collision skin on bare boxes: is the skin's contact row passive at a face, an edge, a seam?
(issue #19, docs/cable_net.md). Used by tests/test_thread_skin.py and tools/skin_edge_probe.py.

The scene: a 1 m thread between two point knots (3 slides each), a 1D flex of the skin's radius with the
given contact row (solref, solimp), no tendon, frictionless, on boxes fixed in the world.
"""
from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

SETTLE_S = 0.5  # s on the first box before the slide: the skin's row at rest under the load


@dataclass(frozen=True)
class SkinRow:
    """The skin's contact row and the thread it sits on: solref [2], solimp [5], each knot's mass [kg],
    the skin's radius [m]."""

    solref: tuple[float, float]
    solimp: tuple[float, float, float, float, float]
    knot_mass: float
    radius: float


def thread_on_boxes(skin: SkinRow, boxes, timestep: float, gravity: float, angle_deg: float = 0.0,
                    shift_x: float = 0.0) -> tuple[mujoco.MjModel, mujoco.MjData]:
    """The scene above: ``boxes`` (half sizes and centre, 6 numbers each [m]), gravity along z [m/s^2], the
    thread at ``angle_deg`` to x, centred at x = ``shift_x``, its skin touching z = 0 from above."""
    geoms = "".join(f'<geom type="box" size="{sx} {sy} {sz}" pos="{px} {py} {pz}" condim="1"/>'
                    for (sx, sy, sz, px, py, pz) in boxes)
    a = np.deg2rad(angle_deg)
    ends = [(shift_x + s * 0.5 * np.cos(a), s * 0.5 * np.sin(a)) for s in (-1.0, 1.0)]
    bodies = "".join(f'<body name="{n}" pos="{x} {y} {skin.radius}"><joint type="slide" axis="1 0 0"/>'
                     f'<joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/>'
                     f'<geom type="sphere" size="1e-4" mass="{skin.knot_mass}" contype="0" conaffinity="0"/></body>'
                     for n, (x, y) in zip("ab", ends))
    sr, si = " ".join(f"{v:.12g}" for v in skin.solref), " ".join(f"{v:.12g}" for v in skin.solimp)
    xml = (f'<mujoco><option timestep="{timestep}" gravity="0 0 {gravity}" integrator="Euler" solver="Newton" '
           f'tolerance="1e-12" iterations="100"/><worldbody>{geoms}{bodies}</worldbody><deformable><flex '
           f'name="skin" dim="1" body="a b" vertex="0 0 0 0 0 0" element="0 1" radius="{skin.radius}"><contact '
           f'condim="1" solref="{sr}" solimp="{si}"/></flex></deformable></mujoco>')
    model = mujoco.MjModel.from_xml_string(xml)
    return model, mujoco.MjData(model)


def slide_energy_gain(skin: SkinRow, boxes, timestep: float, gravity: float, slide_s: float,
                      angle_deg: float = 0.0, shift_x: float = 0.0) -> tuple[float, float]:
    """(largest rise, largest gain in one step) of KE + m g z, over the slide's kinetic energy: the thread
    settles on the boxes for SETTLE_S, is given 1 m/s along x and slides for ``slide_s``. A passive row gains
    nothing beyond the solver's residual."""
    model, data = thread_on_boxes(skin, boxes, timestep, gravity, angle_deg, shift_x)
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
