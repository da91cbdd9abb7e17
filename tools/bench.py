"""Benchmark: the whole `netsim run` against a bare `mj_step` loop on the same model and timestep.

The bare loop is built exactly so: the config's scene is built and compiled (`netsim.sim.simulate.build`)
and a `MujocoEngine` is made from it, which binds and initialises every component (initial velocities,
the cable's mass on the drum, the beads already paid out); then `mj_step` is called on that model and
data for the run's number of steps, with no hook, no bookkeeping and no log. With the implicit law
and no tether that is the run's physics, so the ratio is the runner's overhead (hooks, work/peak
bookkeeping, log, metrics). The predictive law and the tether also do per-step physics outside
mj_step (activation, bending, bead release, the reel row and the winch servo): for those rows the
ratio includes that physics, and the bare loop's own trajectory differs (no bead ever leaves the drum,
no thread is predicted), so its constraint count differs too.

    python tools/bench.py                 # S1, S1c at their config timesteps and at 1e-3 s, 21x21 net
    python tools/bench.py --quick         # fewer cases (a smoke test)
    python tools/bench.py --bending       # the threads' bending against the standard net (BENDING_CASES)
    python tools/bench.py --contact       # the headline: the threads' skin (the default) against the knots-only net
    python tools/bench.py --threads       # 1 against 2 MuJoCo worker threads (sim.threads) on THREAD_CASES

Each case is measured side by side in one process: bare loop, then the full run (scene build, stepping
with work/peak bookkeeping, MCAP log, metrics), repeated; the best of the repeats is reported. The full
run also times its own mj_step calls ("mj_step inside the run"): the same model stepped through the
run's own states, so "run / its mj_step" is what netsim costs on top of MuJoCo even where the bare
loop's trajectory differs from the run's.
Prints a Markdown table (paste it into BENCHMARKS.md).
"""
from __future__ import annotations

import argparse
import os
import platform
import tempfile
import time

import mujoco

from netsim.config_io import load_config
from netsim.sim.simulate import build, simulate

CASES = [
    # label, config, overrides
    ("S1 (default)", "configs/deploy_5m.yaml", []),
    ("S1, implicit", "configs/deploy_5m.yaml", ["sim.thread_law=implicit"]),
    ("S1c (default)", "configs/deploy_5m_fine.yaml", []),
    ("S1c, implicit", "configs/deploy_5m_fine.yaml", ["sim.thread_law=implicit"]),
    ("S1c, predictive @1e-3", "configs/deploy_5m_fine.yaml", ["sim.timestep=1e-3"]),
    ("S1c, implicit @1e-3", "configs/deploy_5m_fine.yaml", ["sim.timestep=1e-3", "sim.thread_law=implicit"]),
    ("21x21 net @1e-3", "configs/deploy_5m.yaml", ["net.nodes_per_side=21", "sim.timestep=1e-3", "name=net21"]),
    ("S3 D1 (default), 30 s", "configs/deploy_tether_22m.yaml", []),
    ("S3 D6 (default), 30 s", "configs/deploy_tether_22m.yaml", ["winch.control=D6"]),
    ("S3 D1 @2e-4, first 5 s", "configs/deploy_tether_22m.yaml", ["sim.duration=5", "sim.timestep=2e-4"]),
    ("S5 scenario 1 (default), 120 s", "configs/apollo_tumbling.yaml", []),
    ("S5 scenario 1, no target, 120 s", "configs/apollo_tumbling.yaml", ["target.kind=none", "name=s5_none"]),
    ("S6 C1 (default), 60 s", "configs/zenit_tether_controls.yaml", []),
    ("S7 zenit.yaml (headline), 120 s", "configs/zenit.yaml", []),
]
QUICK = {"S1c, predictive @1e-3", "S1c, implicit @1e-3"}
#: the cost of the threads' bending (issue #18): each case with the standard net and with solid-rod threads,
#: measured side by side in one process, at the step each needs
BENDING_CASES = [
    ("S1c deployment @5e-4", "configs/deploy_5m_fine.yaml", ["sim.timestep=5e-4"]),
    ("S5 scenario 1, first 40 s (deployment + first contacts)", "configs/apollo_tumbling.yaml", ["sim.duration=40"]),
    ("S5 scenario 1, 120 s", "configs/apollo_tumbling.yaml", []),
]

#: sim.threads 1 against 2 (issue #32), whole runs side by side
THREAD_CASES = [
    ("S7 zenit.yaml (headline), 120 s", "configs/zenit.yaml", []),
    ("S5 scenario 1 (default), 120 s", "configs/apollo_tumbling.yaml", []),
    ("S3 D1 (default), 30 s", "configs/deploy_tether_22m.yaml", []),
]
#: the headline's contact models side by side (issue #32): label, variants
CONTACT_CASES = [("threads' skin, speculative contacts (default)", []), ("knots only (-V knots)", ["knots"]),
                 ("skin, late contacts (-V skin_late_contacts)", ["skin_late_contacts"])]


def bare_loop_seconds(cfg) -> float:
    _, scene = build(cfg)
    m = scene.model
    from netsim.sim.engine import MujocoEngine

    eng = MujocoEngine(scene)  # same initial state as the run
    d = eng.data
    n = int(round(cfg.sim.duration / cfg.sim.timestep))
    t0 = time.perf_counter()
    for _ in range(n):
        mujoco.mj_step(m, d)
    return time.perf_counter() - t0


def full_run(cfg) -> tuple[float, dict]:
    """(wall time of the whole run [s], its metrics)."""
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        metrics = simulate(cfg, tmp, progress=False).metrics
        return time.perf_counter() - t0, metrics


def full_run_seconds(cfg) -> tuple[float, float]:
    """(wall time of the whole run, the part of it spent inside mj_step) [s]. The run's own mj_step
    calls are timed: they are a bare loop over the same compiled model along the run's own states, so
    wall / inside is netsim's whole cost (hooks, bookkeeping, sampling, log, metrics) on top of MuJoCo."""
    import netsim.sim.engine as engine_module

    inside = [0.0]
    real_step = mujoco.mj_step

    def timed_step(m, d):
        t = time.perf_counter()
        real_step(m, d)
        inside[0] += time.perf_counter() - t

    engine_module.mujoco.mj_step = timed_step
    try:
        return full_run(cfg)[0], inside[0]
    finally:
        engine_module.mujoco.mj_step = real_step


def cpu_name() -> str:
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--only", nargs="*", default=None, help="case labels to run (default: all)")
    ap.add_argument("--bending", action="store_true", help="the bending cost table (BENDING_CASES) instead")
    ap.add_argument("--contact", action="store_true", help="the headline's contact models (CONTACT_CASES) instead")
    ap.add_argument("--threads", action="store_true", help="1 against 2 worker threads (THREAD_CASES) instead")
    args = ap.parse_args()
    print(f"machine: {cpu_name()}, {os.cpu_count()} cores; mujoco {mujoco.__version__}\n")
    if args.bending:
        bending_table(args.repeats, args.only)
        return
    if args.contact:
        contact_table(args.repeats)
        return
    if args.threads:
        threads_table(args.repeats, args.only)
        return
    print("| case | thread law | solver | nodes | threads | timestep [s] | simulated [s] | bare mj_step [s] | netsim run [s] "
          "| real-time factor | run / bare | mj_step inside the run [s] | run / its mj_step |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for label, path, overrides in CASES:
        if (args.quick and label not in QUICK) or (args.only and label not in args.only):
            continue
        cfg = load_config(path, overrides + ["output.progress=false"])
        bare = min(bare_loop_seconds(cfg) for _ in range(args.repeats))
        full, inside = min(full_run_seconds(cfg) for _ in range(args.repeats))
        ns = cfg.net.nodes_per_side
        print(f"| {label} | {cfg.sim.thread_law} | {cfg.sim.solver} | {ns * ns + 4} | {2 * ns * (ns - 1) + 4} | {cfg.sim.timestep:g} "
              f"| {cfg.sim.duration:g} | {bare:.2f} | {full:.2f} | {cfg.sim.duration / full:.2f} | {full / bare:.2f} "
              f"| {inside:.2f} | {full / inside:.2f} |", flush=True)


def bending_table(repeats: int, only) -> None:
    """Standard net against solid-rod threads (net.bending), whole runs, best of ``repeats``."""
    print("| case | nodes | dofs standard / bending | timestep [s] | simulated [s] | standard [s] | bending [s] "
          "| bending / standard |")
    print("|---|---|---|---|---|---|---|---|")
    for label, path, overrides in BENDING_CASES:
        if only and label not in only:
            continue
        walls, dofs = [], []
        for model in ("none", "solid_rod"):
            cfg = load_config(path, overrides + ["output.progress=false", f"net.bending={model}"])
            walls.append(min(full_run_seconds(cfg)[0] for _ in range(repeats)))
            dofs.append(build(cfg)[1].model.nv)
        ns = cfg.net.nodes_per_side
        print(f"| {label} | {ns * ns + 4} | {dofs[0]} / {dofs[1]} | {cfg.sim.timestep:g} | {cfg.sim.duration:g} "
              f"| {walls[0]:.2f} | {walls[1]:.2f} | {walls[1] / walls[0]:.2f} |", flush=True)


def contact_table(repeats: int) -> None:
    """The headline with each contact model, whole runs, best of ``repeats``, with what each run measured."""
    print("| model | nodes | simulated [s] | run wall time [s] | / the first row | captured (quality index) | enclosed [s] "
          "| threads through, most at once | deepest thread in the stage [mm] | most target contacts "
          "| mechanical-energy rise [E0] | balance [E0] |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    first = None
    for label, variants in CONTACT_CASES:
        cfg = load_config("configs/zenit.yaml", ["output.progress=false"], variants)
        runs = [full_run(cfg) for _ in range(repeats)]
        wall, m = min(runs, key=lambda r: r[0])
        first = first or wall
        ns = cfg.net.nodes_per_side
        print(f"| {label} | {ns * ns + 4} | {cfg.sim.duration:g} | {wall:.1f} | {wall / first:.2f} "
              f"| {m.get('captured_quality_index')} | {m.get('enclosed_duration_s_quality_index') or 0.0:.1f} "
              f"| {m.get('threads_through_target_max')} | {1e3 * (m.get('thread_penetration_max_m') or 0.0):.2f} "
              f"| {m.get('max_target_contacts')} | {m.get('mechanical_energy_max_rise_rel', float('nan')):.2g} "
              f"| {m.get('energy_balance_rel_error', float('nan')):.2g} |", flush=True)


def threads_table(repeats: int, only) -> None:
    """Each case at sim.threads 1 and 2, whole runs side by side, best of ``repeats``."""
    print("| case | nodes | simulated [s] | 1 thread [s] | 2 threads [s] | 1 / 2 |")
    print("|---|---|---|---|---|---|")
    for label, path, overrides in THREAD_CASES:
        if only and label not in only:
            continue
        walls = []
        for n in (1, 2):
            cfg = load_config(path, overrides + ["output.progress=false", f"sim.threads={n}"])
            walls.append(min(full_run(cfg)[0] for _ in range(repeats)))
        ns = cfg.net.nodes_per_side
        print(f"| {label} | {ns * ns + 4} | {cfg.sim.duration:g} | {walls[0]:.1f} | {walls[1]:.1f} "
              f"| {walls[0] / walls[1]:.2f} |", flush=True)


if __name__ == "__main__":
    main()
