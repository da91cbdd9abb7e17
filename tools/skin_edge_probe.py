"""Is the threads' skin's contact law passive where a thread meets a hull's edge or seam? (issue #19)

    python tools/skin_edge_probe.py [--config configs/zenit.yaml] [-V skin -V seams]

Takes the skin's solref / solimp and the median knot's mass from the config's compiled scene (the same rows the
run uses, netsim.components.rigid_target), then builds a bare MuJoCo scene: one 1 m thread of the skin's
radius between two such knots (3 slides each, a 1D flex, no tendon), frictionless, at the config's step.

- **Sliding off an edge**: the thread settles on a box's top face under gravity, is given 1 m/s along x and
  slides off the box's edge, at 0, 30 and 60 degrees to the edge's normal; and the same across a seam of two
  boxes first. KE + m g z must not rise: the largest rise is printed, relative to the slide's kinetic energy.
- **Pressed across a seam**: the same slide at 1 g and at 100 g (a load like the cords' cinch, pressing the
  skin into the hulls), on one long face, across two boxes that abut (a decomposition's cut) and across two
  that overlap by 2 cm (`target.seam_overlap`): the largest rise, and the largest gain in one step.
- **Impact**: the thread dropped onto the face at 0.3, 1 and 3 m/s from three heights (the contact found at
  different depths within its first step), no gravity: the rebound's kinetic energy over the incoming.
"""
from __future__ import annotations

import argparse

import mujoco
import numpy as np


def _scene(solref, solimp, mass, radius, h, angle_deg, boxes, gravity) -> str:
    geoms = "".join(f'<geom type="box" size="{sx} {sy} {sz}" pos="{px} {py} {pz}" condim="1"/>'
                    for (sx, sy, sz, px, py, pz) in boxes)
    a = np.deg2rad(angle_deg)
    p1 = np.array([-0.5 * np.cos(a), -0.5 * np.sin(a), radius])
    p2 = np.array([0.5 * np.cos(a), 0.5 * np.sin(a), radius])

    def body(name, p):
        return (f'<body name="{name}" pos="{p[0]} {p[1]} {p[2]}"><joint type="slide" axis="1 0 0"/>'
                f'<joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/>'
                f'<geom type="sphere" size="1e-4" mass="{mass}" contype="0" conaffinity="0"/></body>')

    sr, si = " ".join(f"{v:.12g}" for v in solref), " ".join(f"{v:.12g}" for v in solimp)
    return (f'<mujoco><option timestep="{h}" gravity="0 0 {gravity}" integrator="Euler" solver="Newton" '
            f'tolerance="1e-12" iterations="100"/><worldbody>{geoms}{body("a", p1)}{body("b", p2)}</worldbody>'
            f'<deformable><flex name="skin" dim="1" body="a b" vertex="0 0 0 0 0 0" element="0 1" radius="{radius}">'
            f'<contact condim="1" solref="{sr}" solimp="{si}"/></flex></deformable></mujoco>')


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default="configs/zenit.yaml")
    ap.add_argument("-V", dest="variants", action="append", default=None)
    args = ap.parse_args()
    from netsim.config_io import load_config
    from netsim.sim.simulate import make_engine

    cfg = load_config(args.config, ["sim.duration=0.01"], args.variants or ["skin", "seams"])
    net, engine, _ = make_engine(cfg)
    m0 = engine.model
    solref, solimp = m0.flex_solref[0].copy(), m0.flex_solimp[0].copy()
    mass = float(np.median(net.masses[~net.is_corner_mass]))
    radius, h, g = float(m0.flex_radius[0]), float(m0.opt.timestep), -9.81
    print(f"skin solref {solref}, solimp d {solimp[0]:.6g}, knot {mass * 1e3:.3f} g, radius {radius * 1e3:.2f} mm, "
          f"h {h:g} s\n")
    one_box = ((1.0, 2.0, 0.5, -0.6, 0.0, -0.5),)
    seam = ((0.5, 2.0, 0.5, -0.6, 0.0, -0.5), (0.5, 2.0, 0.5, 0.4, 0.0, -0.5))
    print("| slide off the edge | thread to the edge's normal [deg] | largest rise of KE + m g z / slide KE |")
    print("|---|---|---|")
    for label, boxes in (("one box", one_box), ("across a seam, then off", seam)):
        for angle in (0, 30, 60):
            m = mujoco.MjModel.from_xml_string(_scene(solref, solimp, mass, radius, h, angle, boxes, g))
            d = mujoco.MjData(m)
            for _ in range(int(0.5 / h)):  # settle on the top face
                mujoco.mj_step(m, d)
            d.qvel[0::3] = 1.0

            def energy():
                return 0.5 * mass * float(d.qvel @ d.qvel) - mass * g * float(d.qpos[2] + d.qpos[5])

            e0, rise = energy(), 0.0
            for _ in range(int(1.5 / h)):
                mujoco.mj_step(m, d)
                rise = max(rise, energy() - e0)
            print(f"| {label} | {angle} | {rise / mass:.2e} |")
    print("\n| pressed slide | load | largest rise / slide KE | largest gain in one step / slide KE |")
    print("|---|---|---|---|")
    paths = (("one long face", ((3.0, 3.0, 0.5, 0.0, 0.0, -0.5),)),
             ("across two abutting boxes", ((1.0, 2.0, 0.5, -1.1, 0.0, -0.5), (0.5, 2.0, 0.5, 0.4, 0.0, -0.5))),
             ("across two boxes overlapping by 2 cm", ((1.0, 2.0, 0.5, -1.1, 0.0, -0.5), (0.5, 2.0, 0.5, 0.38, 0.0, -0.5))))
    for label, boxes in paths:
        for load in (1.0, 100.0):
            m = mujoco.MjModel.from_xml_string(_scene(solref, solimp, mass, radius, h, 0, boxes, g * load))
            d = mujoco.MjData(m)
            d.qpos[0] = d.qpos[3] = -0.7  # the thread on the first box, 0.6 m from the seam
            for _ in range(int(0.5 / h)):
                mujoco.mj_step(m, d)
            d.qvel[0::3] = 1.0

            def loaded_energy():
                return 0.5 * mass * float(d.qvel @ d.qvel) - mass * g * load * float(d.qpos[2] + d.qpos[5])

            e0, rise, gain, last = loaded_energy(), 0.0, 0.0, 0.0
            for _ in range(int(0.9 / h)):
                mujoco.mj_step(m, d)
                now = loaded_energy() - e0
                rise, gain, last = max(rise, now), max(gain, now - last), now
            print(f"| {label} | {load:g} g | {rise / mass:.2e} | {gain / mass:.2e} |")
    print("\n| impact speed [m/s] | contact depth at its first step [mm] | rebound KE / incoming |")
    print("|---|---|---|")
    for v in (0.3, 1.0, 3.0):
        for gap in (0.1e-3, 0.37e-3, 0.7e-3):
            m = mujoco.MjModel.from_xml_string(_scene(solref, solimp, mass, radius, h, 30, one_box, 0.0))
            d = mujoco.MjData(m)
            d.qpos[2] = d.qpos[5] = gap  # the skin's surface this far above the face
            d.qvel[:] = [0, 0, -v, 0, 0, -v]
            for _ in range(int(0.4 / h)):
                mujoco.mj_step(m, d)
            depth = max(0.0, v * h - gap) * 1e3
            print(f"| {v} | {depth:.2f} | {0.5 * float(d.qvel @ d.qvel) / v ** 2:.4f} |")


if __name__ == "__main__":
    main()
