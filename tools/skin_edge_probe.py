"""Is the threads' skin's contact law passive where a thread meets a hull's edge or seam? (issue #19)

    python tools/skin_edge_probe.py [--config configs/zenit.yaml] [-V skin -V seams]

Takes the skin's solref / solimp and the median knot's mass from the config's compiled scene (the same rows the
run uses, netsim.components.rigid_target), then builds a bare MuJoCo scene: one 1 m thread of the skin's
radius between two such knots (3 slides each, a 1D flex, no tendon), frictionless, at the config's step.

- **Sliding off an edge**: the thread settles on a box's top face under gravity, is given 1 m/s along x and
  slides off the box's edge, at 0, 30 and 60 degrees to the edge's normal; and the same across a seam of two
  boxes first. KE + m g z must not rise: the largest rise is printed, relative to the slide's kinetic energy.
- **Pressed across a seam**: the same slide at 100 g (a load like the cords' cinch, pressing the skin into the
  hulls), on one long face, across two boxes that abut (a decomposition's cut) and across two that overlap by
  2 cm (`target.seam_overlap`): the largest rise, the largest gain in one step, and the elastic energy the
  contacts hold at rest (what a contact taking over the load at full depth can release). For a bare skin, for
  ends with spheres of the skin's radius (the cable net's section points) and of the knots' radius (the lumped
  net), each on mesh hulls (what a target's decomposition is: one contact per capsule-mesh pair) and on box
  primitives (a dedicated collider with two).
- **Impact**: the thread dropped onto the face at 0.3, 1 and 3 m/s from three heights (the contact found at
  different depths within its first step), no gravity: the rebound's kinetic energy over the incoming.
"""
from __future__ import annotations

import argparse

import numpy as np

from netsim.scene import names
from netsim.verify.skin_edge import SkinRow, pressed_elastic_energy, slide_energy_gain, thread_on_boxes


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default="configs/zenit.yaml")
    ap.add_argument("-V", dest="variants", action="append", default=None)
    args = ap.parse_args()
    import mujoco

    from netsim.config_io import load_config
    from netsim.sim.simulate import make_engine

    cfg = load_config(args.config, ["sim.duration=0.01"], args.variants or ["skin", "seams"])
    net, engine, _ = make_engine(cfg)
    m0 = engine.model
    skin = SkinRow(solref=tuple(m0.flex_solref[0]), solimp=tuple(m0.flex_solimp[0]),
                   knot_mass=float(np.median(net.masses[~net.is_corner_mass])), radius=float(m0.flex_radius[0]))
    h, g = float(m0.opt.timestep), -9.81
    print(f"skin solref {np.array(skin.solref)}, solimp d {skin.solimp[0]:.6g}, knot {skin.knot_mass * 1e3:.3f} g, "
          f"radius {skin.radius * 1e3:.2f} mm, h {h:g} s\n")
    one_box = ((1.0, 2.0, 0.5, -0.6, 0.0, -0.5),)
    seam = ((0.5, 2.0, 0.5, -0.6, 0.0, -0.5), (0.5, 2.0, 0.5, 0.4, 0.0, -0.5))
    knots = np.flatnonzero(~net.is_corner_mass[:net.n_knots])
    median_knot = int(knots[np.argsort(net.masses[knots])[len(knots) // 2]])
    knot_radius = float(net.radii[median_knot])
    gid = m0.geom(names.node_body(median_knot)).id
    knot_row = (tuple(m0.geom_solref[gid]), tuple(m0.geom_solimp[gid]))  # the knots' law (contact.mujoco_law)
    ends = (("bare skin", None, None),
            ("ends of the skin's radius with the skin's row (a cable net's section points)", skin.radius, None),
            ("ends of the skin's radius with the knots' row (contact.section_point_law: knots)", skin.radius, knot_row),
            (f"ends of the median knot's radius, {knot_radius * 1e3:.2f} mm, with the knots' row (a lumped net's knots)",
             knot_radius, knot_row))
    print("| slide off the edge, mesh hulls | thread ends | thread to the edge's normal [deg] "
          "| largest rise of KE + m g z / slide KE |")
    print("|---|---|---|---|")
    for label, boxes in (("one box", one_box), ("across a seam, then off", seam)):
        for end_label, end_radius, end_row in ends:
            for angle in (0, 30, 60):
                rise, _ = slide_energy_gain(skin, boxes, h, g, slide_s=1.5, angle_deg=angle, end_sphere_radius=end_radius,
                                            end_row=end_row)
                print(f"| {label} | {end_label} | {angle} | {rise:.2e} |")
    print("\n| pressed slide at 100 g | thread ends | hull | largest rise / slide KE | largest gain in one step "
          "/ slide KE | the contacts' elastic energy at rest / slide KE |")
    print("|---|---|---|---|---|---|")
    paths = (("one long face", ((3.0, 3.0, 0.5, 0.0, 0.0, -0.5),)),
             ("across two abutting boxes", ((1.0, 2.0, 0.5, -1.1, 0.0, -0.5), (0.5, 2.0, 0.5, 0.4, 0.0, -0.5))),
             ("across two boxes overlapping by 2 cm", ((1.0, 2.0, 0.5, -1.1, 0.0, -0.5), (0.5, 2.0, 0.5, 0.38, 0.0, -0.5))))
    for end_label, end_radius, end_row in ends:
        for hull in ("mesh", "box"):
            stored = pressed_elastic_energy(skin, h, g * 100.0, hull, end_radius, end_row)
            for label, boxes in paths:
                # the thread on the first box, 0.6 m from the seam
                rise, gain = slide_energy_gain(skin, boxes, h, g * 100.0, slide_s=0.9, shift_x=-0.7, hull=hull,
                                               end_sphere_radius=end_radius, end_row=end_row)
                print(f"| {label} | {end_label} | {hull} | {rise:.2e} | {gain:.2e} | {stored:.2e} |")
    print("\n| impact of the bare skin on a mesh face, speed [m/s] | contact depth at its first step [mm] "
          "| rebound KE / incoming |")
    print("|---|---|---|")
    for v in (0.3, 1.0, 3.0):
        for gap in (0.1e-3, 0.37e-3, 0.7e-3):
            m, d = thread_on_boxes(skin, one_box, h, 0.0, angle_deg=30)
            d.qpos[2] = d.qpos[5] = gap  # the skin's surface this far above the face
            d.qvel[:] = [0, 0, -v, 0, 0, -v]
            for _ in range(int(0.4 / h)):
                mujoco.mj_step(m, d)
            depth = max(0.0, v * h - gap) * 1e3
            print(f"| {v} | {depth:.2f} | {0.5 * float(d.qvel @ d.qvel) / v ** 2:.4f} |")


if __name__ == "__main__":
    main()
