"""Contact cost against hull count (issue #10): the S5 net (445 bodies, 844 threads) against the
Apollo-like stage decomposed with CoACD at several thresholds (more, smaller hulls), and against no
target, side by side in one process on one core.

    python tools/bench_contacts.py [--thresholds 0.05 0.03 0.02 0.01] [--window 15 25]

For each case: the run from t = 0 to the window's start, then the window timed (the net is in contact
with the stage then: first contact at ~10 s). Reported: hulls, their vertices, the mean number of
node-hull contacts in the window, wall seconds of the window, ms per step, the collision stage alone
(`mj_collision`, broad and narrow phase, at the window's last state) and the real-time factor. The
net's state differs between cases (a different hull set moves it differently), so the whole step's
cost mixes contact and the number of taut threads; the collision stage is the contact cost itself.
"""
from __future__ import annotations

import argparse
import platform
import time

import numpy as np

from netsim.config_io import load_config
from netsim.sim.simulate import make_engine

CONFIG = "configs/apollo_tumbling.yaml"


def measure(overrides: list[str], window: tuple[float, float]) -> dict:
    cfg = load_config(CONFIG, ["output.progress=false", *overrides])
    _, engine, _ = make_engine(cfg)
    h = cfg.sim.timestep
    engine.advance(int(round(window[0] / h)))
    target = engine.parts.get("target")
    count = next(o for o in target.observables() if o.name == "target_contacts") if target is not None else None
    n_steps = int(round((window[1] - window[0]) / h))
    chunk = int(round(0.1 / h))
    contacts, wall = [], 0.0
    for _ in range(n_steps // chunk):
        t0 = time.perf_counter()
        engine.advance(chunk)
        wall += time.perf_counter() - t0
        if target is not None:
            contacts.append(count.read(engine))
    # the collision stage alone (broad and narrow phase) at the window's last state
    import mujoco

    m, d = engine.model, engine.data
    reps = 200
    t0 = time.perf_counter()
    for _ in range(reps):
        mujoco.mj_collision(m, d)
    collision_ms = 1e3 * (time.perf_counter() - t0) / reps
    hulls = len(target.hulls.hulls) if target is not None else 0
    verts = int(np.mean([len(v) for v, _ in target.hulls.hulls])) if hulls else 0
    steps = chunk * (n_steps // chunk)
    return {"hulls": hulls, "mean_hull_vertices": verts, "mean_contacts": float(np.mean(contacts)) if contacts else 0.0,
            "wall_s": wall, "ms_per_step": 1e3 * wall / steps, "collision_ms": collision_ms, "real_time_factor": steps * h / wall}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--thresholds", nargs="*", type=float, default=[0.05, 0.03, 0.02, 0.01])
    ap.add_argument("--window", nargs=2, type=float, default=[15.0, 25.0])
    args = ap.parse_args()
    print(f"machine: {platform.processor() or platform.machine()}, {platform.python_version()}, one process")
    print("| target | hulls | vertices per hull (mean) | mean contacts | window [s] | wall [s] | ms / step | collision stage [ms] | × real time |")
    print("|---|---|---|---|---|---|---|---|---|")
    cases = [("none", ["target.kind=none"])] + [
        (f"Apollo-like stage, CoACD threshold {t}", [f"target.decomposition.threshold={t}"]) for t in args.thresholds]
    for label, overrides in cases:
        r = measure(overrides, tuple(args.window))
        print(f"| {label} | {r['hulls']} | {r['mean_hull_vertices']} | {r['mean_contacts']:.1f} | "
              f"{args.window[0]:g}–{args.window[1]:g} | {r['wall_s']:.2f} | {r['ms_per_step']:.3f} | "
              f"{r['collision_ms']:.3f} | {r['real_time_factor']:.2f} |", flush=True)


if __name__ == "__main__":
    main()
