"""Where a step of the skinned headline goes: MuJoCo's pipeline stages at a checkpoint, the threads' skin's
share of the collision, and the element-hull pairs its narrowphase tests (issue #17, docs/cable_net.md).

    netsim run configs/zenit.yaml -V skin -V seams --set 'output.checkpoints=[40.0,80.0]' --out runs/zenit_skin_seams
    python tools/skin_cost.py runs/zenit_skin_seams@40 runs/zenit_skin_seams@80 [--variants skin,seams]
    python tools/skin_cost.py RUN@15 --config configs/envisat.yaml --variants cable_net --set sim.timestep=1e-3

At each checkpoint the run is restored and stepped 20 steps on; then, on copies of its data (the run itself is
stepped by the engine, with its hooks), each stage is timed over ``--steps`` steps: the kinematics, the flex
and tendon pass, the collision, the constraint build, ``mj_step1`` and ``mj_step2`` whole. Then the collision
alone at the state: as built, with the skin's contype cleared (the knots' spheres only), with the hulls
limited to fewer vertices (``maxhullvert``), with looser convex-collision settings, and with the net moved
100 m away (the broadphase alone). The element-hull candidate pairs are counted as MuJoCo's midphase
passes them: a thread's world AABB (with the skin's radius) against a hull's oriented box. Prints Markdown.
"""
from __future__ import annotations

import argparse
import re
import time

import mujoco
import numpy as np

from netsim.config_io import load_config
from netsim.sim import checkpoint as ckpt_io
from netsim.sim.simulate import make_engine


def _restored(source: str, config: str, sets: list[str], variants: list[str]):
    cfg = load_config(config, sets, variants)
    net, engine, _ = make_engine(cfg)
    ckpt_io.restore(engine, ckpt_io.load(ckpt_io.find(source)))
    engine.advance(20)
    return net, engine


def _collision_ms(model, data, n: int = 200) -> tuple[float, int]:
    """[ms] of one mj_collision at ``data``'s positions, and its contacts (on a scratch data of ``model``)."""
    d = mujoco.MjData(model)
    d.qpos[:] = data.qpos
    mujoco.mj_kinematics(model, d)
    mujoco.mj_comPos(model, d)
    mujoco.mj_flex(model, d)
    for _ in range(20):  # warm the caches: the first calls at a new state cost up to 1.5x
        mujoco.mj_collision(model, d)
    t0 = time.perf_counter()
    for _ in range(n):
        mujoco.mj_collision(model, d)
    return 1e3 * (time.perf_counter() - t0) / n, d.ncon


def stage_costs(engine, steps: int) -> dict[str, float]:
    """[ms] per step of each stage, timed on a copy of the data after each engine step."""
    m = engine.model
    s = mujoco.MjData(m)
    stages = {"kinematics": lambda: (mujoco.mj_kinematics(m, s), mujoco.mj_comPos(m, s)),
              "flex + tendons": lambda: (mujoco.mj_flex(m, s), mujoco.mj_tendon(m, s)),
              "collision": lambda: mujoco.mj_collision(m, s),
              "constraint build": lambda: mujoco.mj_makeConstraint(m, s),
              "mj_step1 (all of the above and more)": lambda: mujoco.mj_step1(m, s),
              "mj_step2 (solve, integrate)": lambda: mujoco.mj_step2(m, s)}
    total = dict.fromkeys(stages, 0.0)
    for _ in range(steps):
        engine.advance(1)
        mujoco.mj_copyData(s, m, engine.data)
        for name, f in stages.items():
            t0 = time.perf_counter()
            f()
            total[name] += time.perf_counter() - t0
    return {k: 1e3 * v / steps for k, v in total.items()}


def candidate_pairs(net, engine) -> int:
    """Thread-hull pairs whose boxes overlap: the thread's world AABB (skin radius included) against the
    hull's oriented bounding box (MuJoCo's mj_collideOBB at the leaves of the body-flex tree)."""
    m, d = engine.model, engine.data
    hulls = [g for g in range(m.ngeom) if m.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH
             and (m.geom_contype[g] or m.geom_conaffinity[g])]
    x = d.xpos[engine.net_part.body_ids]
    a, b = x[net.links[:, 0]], x[net.links[:, 1]]
    r = float(m.flex_radius[0])
    lo, hi = np.minimum(a, b) - r, np.maximum(a, b) + r
    centre, half = 0.5 * (lo + hi), 0.5 * (hi - lo)
    n = 0
    for g in hulls:
        R = d.geom_xmat[g].reshape(3, 3)
        c = d.geom_xpos[g] + R @ m.geom_aabb[g, :3]
        local_c, local_h = (centre - c) @ R, half @ np.abs(R)
        n += int(np.all(np.abs(local_c) <= m.geom_aabb[g, 3:] + local_h, axis=1).sum())
    return n


def collision_levers(net, engine, scene_xml: str) -> list[tuple[str, float, int]]:
    m, d = engine.model, engine.data
    out = [("as built", *_collision_ms(m, d))]
    saved = m.flex_contype.copy(), m.flex_conaffinity.copy()
    m.flex_contype[:] = 0
    m.flex_conaffinity[:] = 0
    out.append(("skin off (the knots' spheres only)", *_collision_ms(m, d)))
    m.flex_contype[:], m.flex_conaffinity[:] = saved
    tol, iters = m.opt.ccd_tolerance, m.opt.ccd_iterations
    m.opt.ccd_tolerance = 1e-3
    out.append(("ccd_tolerance 1e-3 (1e-6 built)", *_collision_ms(m, d)))
    m.opt.ccd_tolerance, m.opt.ccd_iterations = tol, 10
    out.append((f"ccd_iterations 10 ({iters} built)", *_collision_ms(m, d)))
    m.opt.ccd_iterations = iters
    for k in (32, 16):
        xml = re.sub(r'maxhullvert="(\d+)"', lambda mm: f'maxhullvert="{min(int(mm.group(1)), k)}"', scene_xml)
        mk = mujoco.MjModel.from_xml_string(xml)
        out.append((f"hulls of at most {k} vertices", *_collision_ms(mk, d)))
    far = mujoco.MjData(m)
    mujoco.mj_copyData(far, m, d)
    far.qpos[engine.net_part._rows[:, 0]] += 100.0
    out.append(("the net 100 m away (broadphase only)", *_collision_ms(m, far)))
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("checkpoints", nargs="+", help="RUN_DIR@t of a skinned run of --config")
    ap.add_argument("--config", default="configs/zenit.yaml", help="the run's config")
    ap.add_argument("--set", dest="sets", action="append", default=[], help="the run's --set overrides, KEY=VALUE")
    ap.add_argument("--variants", default="skin,seams")
    ap.add_argument("--steps", type=int, default=200)
    args = ap.parse_args()
    variants = [v for v in args.variants.split(",") if v]
    for source in args.checkpoints:
        net, engine = _restored(source, args.config, args.sets, variants)
        d = engine.data
        print(f"\n### {source}: t = {d.time:.2f} s, {d.ncon} contacts, {d.nefc} constraint rows\n")
        print("| stage | ms a step |\n|---|---|")
        for k, v in stage_costs(engine, args.steps).items():
            print(f"| {k} | {v:.3f} |")
        xml_path = ckpt_io.find(source).parents[1] / "scene.xml"
        levers = collision_levers(net, engine, xml_path.read_text())
        pairs = candidate_pairs(net, engine)
        skin_ms = levers[0][1] - levers[1][1]
        print(f"\n{pairs} thread-hull candidate pairs: the skin's {skin_ms:.3f} ms of collision is "
              f"{1e3 * skin_ms / max(pairs, 1):.2f} µs a pair\n")
        print("| collision at this state | ms | contacts |\n|---|---|---|")
        for label, ms, ncon in levers:
            print(f"| {label} | {ms:.3f} | {ncon} |")


if __name__ == "__main__":
    main()
