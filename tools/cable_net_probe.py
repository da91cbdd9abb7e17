"""Issue #19's first question: which MuJoCo construction lets a thread collide along its length?

A 1 m thread of n sections, as netsim builds threads today: point bodies on three slides (each with a
sphere) joined by tension-only tendon limits. It is dropped under gravity across a thin blade, 1 cm
thick, lying under the middle of its central section, between two bodies. Two collision models:

- ``spheres``: only the point bodies' spheres collide (today's lumped net, and a bead chain);
- ``flex``: the same bodies also carry a raw 1D flex over the thread, a collision skin only (no flex
  elasticity: the tendon limits stay the axial law). Its edges are capsules of the thread's radius,
  and MuJoCo distributes their contact forces to the two end bodies.

The blade is a box geom, or the same box as a mesh geom (the targets' convex hulls are meshes).

    python tools/cable_net_probe.py            # prints a Markdown table (docs/cable_net.md)

Reported: the most contacts at once, where the two bodies either side of the blade end (a held thread
rests with its skin on the blade's top, z ~ +r; one that passed through falls to z ~ -11 m in 1.5 s),
and the wall time per simulated second.
"""
from __future__ import annotations

import time

import mujoco
import numpy as np

LENGTH_M, RADIUS_M, MASS_KG, STEP_S, DURATION_S = 1.0, 0.002, 0.01, 1e-3, 1.5


def thread_xml(n: int, skin: str, obstacle: str) -> str:
    bodies = "".join(
        f'<body name="b{i}" pos="{-LENGTH_M / 2 + i * LENGTH_M / n} 0 0.05">'
        '<joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/>'
        f'<geom type="sphere" size="{RADIUS_M}" mass="{MASS_KG / (n + 1)}" contype="{int(skin == "spheres")}" '
        f'conaffinity="0"/><site name="s{i}"/></body>' for i in range(n + 1))
    tendons = "".join(f'<spatial limited="true" range="0 {LENGTH_M / n}" solreflimit="0.002 1">'
                      f'<site site="s{i}"/><site site="s{i + 1}"/></spatial>' for i in range(n))
    flex = ""
    if skin == "flex":
        flex = (f'<deformable><flex name="thread" dim="1" radius="{RADIUS_M}" '
                f'body="{" ".join(f"b{i}" for i in range(n + 1))}" '
                f'element="{" ".join(f"{i} {i + 1}" for i in range(n))}">'
                '<contact contype="1" conaffinity="0" condim="3" selfcollide="none"/></flex></deformable>')
    half = (0.005, 0.5, 0.2)
    if obstacle == "box":
        blade, assets = (f'<geom name="blade" type="box" size="{half[0]} {half[1]} {half[2]}" pos="0 0 -0.2" '
                         'contype="0" conaffinity="1"/>'), ""
    else:
        corners = " ".join(f"{sx * half[0]} {sy * half[1]} {sz * half[2]}"
                           for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1))
        assets = f'<asset><mesh name="blade" vertex="{corners}"/></asset>'
        blade = '<geom name="blade" type="mesh" mesh="blade" pos="0 0 -0.2" contype="0" conaffinity="1"/>'
    return (f'<mujoco><option timestep="{STEP_S}" gravity="0 0 -9.81" integrator="Euler" cone="elliptic"/>{assets}'
            f'<worldbody>{blade}{bodies}</worldbody><tendon>{tendons}</tendon>{flex}</mujoco>')


def probe(n: int, skin: str, obstacle: str) -> dict:
    # MuJoCo warns that the skin has no elasticity of its own: intended, the tendon limits are the thread
    m = mujoco.MjModel.from_xml_string(thread_xml(n, skin, obstacle))
    d = mujoco.MjData(m)
    most = 0
    t0 = time.perf_counter()
    for _ in range(int(round(DURATION_S / STEP_S))):
        mujoco.mj_step(m, d)
        most = max(most, d.ncon)
    wall = time.perf_counter() - t0
    mid = n // 2  # the blade lies under section mid (n odd: its middle, between two bodies)
    z = [float(d.xpos[m.body(f"b{i}").id][2]) for i in (mid, mid + 1)]
    return {"most_contacts": most, "z_either_side_m": z, "wall_ms_per_s": 1e3 * wall / DURATION_S,
            "held": min(z) > -0.5}  # draped over the blade (a few cm down its sides) or fallen through (-11 m)


def main() -> None:
    print(f"MuJoCo {mujoco.__version__}; a {LENGTH_M} m thread (r {RADIUS_M * 1e3:g} mm) dropped across a 1 cm "
          f"blade under the middle of a section, {STEP_S:g} s steps, {DURATION_S} s\n")
    print("| blade | skin | sections | most contacts | bodies either side of the blade end at z [m] | held | wall [ms per s] |")
    print("|---|---|---|---|---|---|---|")
    for obstacle in ("box", "mesh"):
        for n in (1, 3, 9, 17):
            for skin in ("spheres", "flex"):
                r = probe(n, skin, obstacle)
                z = ", ".join(f"{v:.4f}" for v in r["z_either_side_m"])
                print(f"| {obstacle} | {skin} | {n} | {r['most_contacts']} | {z} | {'yes' if r['held'] else 'no'} "
                      f"| {r['wall_ms_per_s']:.1f} |", flush=True)


if __name__ == "__main__":
    main()
