"""Usage:

    python tools/bench.py                    # --case run: S1, S1c at their timesteps and at 1e-3 s, 21x21 net, S3, S5-S7
    python tools/bench.py --quick            # --case run, two S1c rows only (a smoke test)
    python tools/bench.py --only LABEL ...   # --case run, the rows of those labels (CASES)
    python tools/bench.py --bending          # --case bending: the threads' bending against the standard net
    python tools/bench.py --contact          # --case contact: the headline's contact models side by side
    python tools/bench.py --threads          # --case threads: 1 against 2 MuJoCo worker threads (sim.threads)
    python tools/bench.py --case sweep [configs/sweeps/deploy_ve_theta.yaml] [--keep DIR]
    python tools/bench.py --case cable-net [--only s9b s9] [--variants cable_net,cable_net_fast]
    python tools/bench.py --case hulls [--thresholds 0.05 0.03 0.02 0.01] [--window 15 25]
    python tools/bench.py --case orbit [--config configs/zenit.yaml] [--seconds 2]
    python tools/bench.py --case reference [--only S1 S1c] [--method DOP853] [--rtol 1e-9] [--duration S] [--scipy]
    python tools/bench.py --case skin RUN@40 [RUN@80 ...] [--config configs/zenit.yaml] [--variants V1,V2]
                          [--set KEY=VALUE ...] [--steps 200]

The benchmark harness: every case prints one machine line (CPU, cores, MuJoCo, Python, date), then a Markdown
table (paste it into BENCHMARKS.md); only --case sweep --keep writes anything that stays (the sweep's folder).
Run it on an idle machine: a table is only as good as the other cores are quiet.

- ``run`` (the default; CASES): the whole ``netsim run`` against a bare ``mj_step`` loop on the same model and
  timestep. The bare loop: the config's scene is built and compiled (``netsim.sim.simulate.build``) and a
  ``MujocoEngine`` made from it, which binds and initialises every component (initial velocities, the cable's
  mass on the drum, the beads already paid out); then ``mj_step`` is called on that model and data for the run's
  number of steps, with no hook, no bookkeeping and no log. With the implicit law and no tether that is the
  run's physics, so the ratio is the runner's overhead (hooks, work/peak bookkeeping, log, metrics). The
  predictive law and the tether also do per-step physics outside mj_step (activation, bending, bead release,
  the reel row and the winch servo): for those rows the ratio includes that physics, and the bare loop's own
  trajectory differs (no bead ever leaves the drum, no thread is predicted), so its constraint count differs
  too. Each case is measured side by side in one process: bare loop, then the full run (scene build, stepping
  with work/peak bookkeeping, MCAP log, metrics), repeated; the best of ``--repeats`` is reported. The full run
  also times its own mj_step calls ("mj_step inside the run"): the same model stepped through the run's own
  states, so "run / its mj_step" is what netsim costs on top of MuJoCo even where the bare loop's differs.
- ``bending`` (BENDING_CASES, issue #18): each case with the standard net and with solid-rod threads
  (``net.bending``), whole runs side by side, best of ``--repeats``, with the dofs of each.
- ``contact`` (CONTACT_CASES, issue #32): the headline (configs/zenit.yaml) with each contact model, whole runs,
  with what each run measured (capture, enclosure, threads through the target, penetration, energy books).
- ``threads`` (THREAD_CASES, issue #32): each case at ``sim.threads`` 1 and 2, whole runs side by side.
- ``sweep``: one sweep file run into fresh folders, one configuration after the other, by a local process pool
  with 1 and with 2 workers and by a local Dask cluster (``distributed.LocalCluster``, 2 worker processes, one
  thread each): wall time of each, speed-up against 1 worker, and whether each results table equals the
  1-worker one metric for metric (every column but the points' own wall times). ``--keep DIR``: the 2-worker
  process-pool folder is copied to DIR (a finished sweep to plot).
- ``cable-net`` (issue #19): the cable net's cost beside the lumped net's on the same scenario (CABLE_NET_CASES:
  s9b, s9), one run after the other. Each run is a whole ``netsim run`` in its own process under
  ``/usr/bin/time -v`` (peak resident memory), into a temporary folder; the run's own wall time is its metrics'
  ``wall_time_s`` (the stepping, the log and the metrics; the process's time adds the import and the scene
  build).
- ``hulls`` (issue #10): contact cost against hull count: the S5 net (445 bodies, 844 threads) against the
  Apollo-like stage decomposed with CoACD at several thresholds (more, smaller hulls), and against no target,
  side by side in one process on one core. For each case the run goes from t = 0 to the window's start, then the
  window is timed (the net is on the stage then: first contact at ~10 s). Reported: hulls, their vertices, the
  mean number of node-hull contacts in the window, wall seconds of the window, ms per step, the collision stage
  alone (``mj_collision``, broad and narrow phase, at the window's last state) and the real-time factor. The
  net's state differs between cases (a different hull set moves it differently), so the whole step's cost mixes
  contact and the number of taut threads; the collision stage is the contact cost itself.
- ``orbit`` (issue #20: <= 5 % of a step): the scene built with ``orbit.enabled``, run ``--seconds`` simulated
  seconds, and the orbit component's before_step alone timed against the whole advance, in the same run; one line.
- ``reference``: the speed of the reference integrator (netsim.reference) on the S1 deployments: case, stepper,
  nodes, threads, simulated s, wall s, RHS evaluations, accepted steps, switching events, and the work-energy
  closure |KE - KE0 - W_thread| / KE0 at the end; ``--scipy`` also runs scipy's DOP853 class (not compiled).
- ``skin`` (docs/notes/cable_net.md): where a step of a skinned run goes. Make the checkpoints first, e.g.
  ``netsim run configs/zenit.yaml --set 'output.checkpoints=[40.0,80.0]' --out runs/zenit``
  then ``--case skin runs/zenit@40 runs/zenit@80`` (another scene:
  ``--case skin RUN@15 --config configs/envisat.yaml --variants cable_net --set sim.timestep=1e-3``). At each
  checkpoint the run is restored and stepped 20 steps on; then, on copies of its data (the run itself is stepped
  by the engine, with its hooks), each stage is timed over ``--steps`` steps: the kinematics, the flex and tendon
  pass, the collision, the constraint build, ``mj_step1`` and ``mj_step2`` whole, and the constraint rows with
  the nonzeros of their rows of A R, which each pgs iteration sweeps (``--set`` may change the solver: its
  settings are applied after the checkpoint's own are restored). Then the collision alone at the
  state: as built, with the skin's contype cleared (the knots' spheres only), with the hulls limited to fewer
  vertices (``maxhullvert``), with looser convex-collision settings, and with the net moved 100 m away (the
  broadphase alone). The element-hull candidate pairs are counted as MuJoCo's midphase passes them: a thread's
  world AABB (with the skin's radius) against a hull's oriented box.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import mujoco
import numpy as np

from netsim.config_io import load_config
from netsim.scene.builder import SOLVERS  # the config name -> mjtSolver mapping the scene is built with
from netsim.sim.simulate import build, make_engine, simulate

ROOT = Path(__file__).resolve().parents[1]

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
#: sim.threads 1 against 2 (issue #32), whole runs side by side: label, config, variants
THREAD_CASES = [
    ("S7 zenit.yaml (headline), 120 s", "configs/zenit.yaml", []),
    # netsim disables constraint islands (netsim/scene/builder.py), so a second thread splits only the collision;
    # under newton the collision is a larger share of the bagged step than under pgs
    ("S7 headline, newton (-V solve_newton), 120 s", "configs/zenit.yaml", ["solve_newton"]),
    ("S5 scenario 1 (default), 120 s", "configs/apollo_tumbling.yaml", []),
    ("S3 D1 (default), 30 s", "configs/deploy_tether_22m.yaml", []),
]
#: the headline's contact models side by side (issue #32): label, variants
CONTACT_CASES = [
    ("threads' skin, speculative contacts (default)", []),
    ("knots only (-V knots)", ["knots"]),
    ("skin, late contacts (-V skin_late_contacts)", ["skin_late_contacts"]),
    # the solver at the shipped contact model: what the bagged state's solve costs (BENCHMARKS.md)
    ("skin, pgs at 1e-6 (-V solve_1e-6)", ["solve_1e-6"]),
    ("skin, newton at 1e-10 (-V solve_newton)", ["solve_newton"]),
]
#: the sweep case's executors: (executor, workers)
SWEEP_EXECUTORS = (("process", 1), ("process", 2), ("dask", 2))
#: the cable-net case's scenarios
CABLE_NET_CASES = {"s9b": "configs/solar_panel.yaml", "s9": "configs/envisat.yaml"}
#: the hulls case's scene
HULLS_CONFIG = "configs/apollo_tumbling.yaml"
#: the reference case's deployments: config, simulated time [s]
REFERENCE_CASES = {"S1": ("configs/deploy_5m.yaml", 6.0), "S1c": ("configs/deploy_5m_fine.yaml", 3.0)}
#: the default --variants per case
DEFAULT_VARIANTS = {"cable-net": "cable_net,cable_net_fast", "skin": ""}


# ------------------------------------------------------------------ shared helpers
def cpu_name() -> str:
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine() or "unknown"


def machine_line() -> str:
    return (
        f"machine: {cpu_name()}, {os.cpu_count()} cores; MuJoCo {mujoco.__version__}, "
        f"Python {platform.python_version()}; {time.strftime('%Y-%m-%d')}"
    )


def bare_loop_seconds(cfg) -> float:
    """Wall time [s] of a bare mj_step loop over the config's compiled model, from the run's initial state."""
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


def variants_of(args, case: str) -> list[str]:
    text = args.variants if args.variants is not None else DEFAULT_VARIANTS.get(case, "")
    return [v for v in text.split(",") if v]


# ------------------------------------------------------------------ run, bending, contact, threads
def run_table(repeats: int, only, quick: bool) -> None:
    """The whole run against a bare mj_step loop, each case side by side, best of ``repeats``."""
    print(
        "| case | thread law | solver | nodes | threads | timestep [s] | simulated [s] | bare mj_step [s] | netsim run [s] "
        "| real-time factor | run / bare | mj_step inside the run [s] | run / its mj_step |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for label, path, overrides in CASES:
        if (quick and label not in QUICK) or (only and label not in only):
            continue
        cfg = load_config(path, overrides + ["output.progress=false"])
        bare = min(bare_loop_seconds(cfg) for _ in range(repeats))
        full, inside = min(full_run_seconds(cfg) for _ in range(repeats))
        ns = cfg.net.nodes_per_side
        print(
            f"| {label} | {cfg.sim.thread_law} | {cfg.sim.solver} | {ns * ns + 4} | {2 * ns * (ns - 1) + 4} | {cfg.sim.timestep:g} "
            f"| {cfg.sim.duration:g} | {bare:.2f} | {full:.2f} | {cfg.sim.duration / full:.2f} | {full / bare:.2f} "
            f"| {inside:.2f} | {full / inside:.2f} |",
            flush=True,
        )


def bending_table(repeats: int, only) -> None:
    """Standard net against solid-rod threads (net.bending), whole runs, best of ``repeats``."""
    print(
        "| case | nodes | dofs standard / bending | timestep [s] | simulated [s] | standard [s] | bending [s] "
        "| bending / standard |"
    )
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
        print(
            f"| {label} | {ns * ns + 4} | {dofs[0]} / {dofs[1]} | {cfg.sim.timestep:g} | {cfg.sim.duration:g} "
            f"| {walls[0]:.2f} | {walls[1]:.2f} | {walls[1] / walls[0]:.2f} |",
            flush=True,
        )


def contact_table(repeats: int) -> None:
    """The headline with each contact model, whole runs, best of ``repeats``, with what each run measured."""
    print(
        "| model | nodes | simulated [s] | run wall time [s] | / the first row | captured (quality index) | enclosed [s] "
        "| threads through, most at once | deepest thread in the stage [mm] | most target contacts "
        "| mechanical-energy rise [E0] | balance [E0] | solver iterations a step, mean | steps at the cap "
        "| steps taken again |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    first = None
    for label, variants in CONTACT_CASES:
        cfg = load_config("configs/zenit.yaml", ["output.progress=false"], variants)
        runs = [full_run(cfg) for _ in range(repeats)]
        wall, m = min(runs, key=lambda r: r[0])
        first = first or wall
        ns = cfg.net.nodes_per_side
        print(
            f"| {label} | {ns * ns + 4} | {cfg.sim.duration:g} | {wall:.1f} | {wall / first:.2f} "
            f"| {m.get('captured_quality_index')} | {m.get('enclosed_duration_s_quality_index') or 0.0:.1f} "
            f"| {m.get('threads_through_target_max')} | {1e3 * (m.get('thread_penetration_max_m') or 0.0):.2f} "
            f"| {m.get('max_target_contacts')} | {m.get('mechanical_energy_max_rise_rel', float('nan')):.2g} "
            f"| {m.get('energy_balance_rel_error', float('nan')):.2g} | {m.get('solver_iterations_mean', float('nan')):.1f} "
            f"| {m.get('solver_capped_steps')} | {m.get('retried_steps')} |",
            flush=True,
        )


def threads_table(repeats: int, only) -> None:
    """Each case at sim.threads 1 and 2, whole runs side by side, best of ``repeats``."""
    print("| case | nodes | simulated [s] | 1 thread [s] | 2 threads [s] | 1 / 2 |")
    print("|---|---|---|---|---|---|")
    for label, path, variants in THREAD_CASES:
        if only and label not in only:
            continue
        walls = []
        for n in (1, 2):
            cfg = load_config(path, ["output.progress=false", f"sim.threads={n}"], variants)
            walls.append(min(full_run(cfg)[0] for _ in range(repeats)))
        ns = cfg.net.nodes_per_side
        print(
            f"| {label} | {ns * ns + 4} | {cfg.sim.duration:g} | {walls[0]:.1f} | {walls[1]:.1f} "
            f"| {walls[0] / walls[1]:.2f} |",
            flush=True,
        )


# ------------------------------------------------------------------ sweep
def sweep_results(folder: Path) -> list[dict]:
    """A finished sweep's results table, every column but the points' own wall times."""
    import pyarrow.parquet as pq

    return [
        {k: v for k, v in r.items() if k != "wall_time_s"}
        for r in pq.read_table(folder / "results.parquet").to_pylist()
    ]


def sweep_table(sweep_file: str, keep: str | None) -> None:
    """The sweep run by each of SWEEP_EXECUTORS into fresh folders, one after the other."""
    from netsim.sweep.expand import load_sweep
    from netsim.sweep.run import run_sweep

    sw = load_sweep(sweep_file)
    rows, first = [], None
    with tempfile.TemporaryDirectory() as tmp:
        for executor, workers in SWEEP_EXECUTORS:
            out = Path(tmp) / f"{executor}{workers}"
            t0 = time.perf_counter()
            counts = run_sweep(sw, out, workers=workers, executor=executor)
            wall = time.perf_counter() - t0
            table = sweep_results(out)
            first = first if first is not None else (table, wall)
            failed = sum(r["status"] != "completed" for r in table)
            rows.append((executor, workers, counts["points"], failed, wall, first[1] / wall, table == first[0]))
            if keep and (executor, workers) == ("process", 2):
                shutil.rmtree(keep, ignore_errors=True)
                shutil.copytree(out, keep)
    print(f"{sw.name}\n")
    print("| executor | workers | points | failed | wall [s] | speed-up vs 1 worker | table identical to 1 worker |")
    print("|---|---|---|---|---|---|---|")
    for executor, workers, n, failed, wall, speedup, same in rows:
        print(f"| {executor} | {workers} | {n} | {failed} | {wall:.1f} | {speedup:.2f} | {'yes' if same else 'NO'} |")


# ------------------------------------------------------------------ cable-net
def timed_process_run(config: str, variants: list[str], out: Path) -> dict:
    """`netsim run` in its own process under /usr/bin/time -v: the run's wall [s], the process's [s], peak RSS [GB]
    and the mechanical-energy rise [E0]."""
    cmd = ["/usr/bin/time", "-v", sys.executable, "-m", "netsim.cli", "run", config, "--out", str(out)]
    for v in variants:
        cmd += ["-V", v]
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True)
    process_s = time.perf_counter() - t0
    if proc.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed:\n{proc.stderr[-2000:]}")
    rss_kb = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", proc.stderr).group(1))
    metrics = json.loads((out / "metrics.json").read_text())
    return {
        "wall": float(metrics["wall_time_s"]),
        "process": process_s,
        "rss_gb": rss_kb / 1e6,
        "rise": float(metrics.get("mechanical_energy_max_rise_rel", float("nan"))),
    }


def cable_net_table(cases: list[str], variants: list[str]) -> None:
    """Each scenario's lumped run, then its cable-net variants, one after the other."""
    from netsim.net.model import build_square_net

    unknown = [c for c in cases if c not in CABLE_NET_CASES]
    if unknown:
        raise SystemExit(f"--case cable-net: unknown --only {unknown}; one of {', '.join(CABLE_NET_CASES)}")
    print(
        "| scenario | net | nodes | step [s] | simulated [s] | run wall [s] | process wall [s] | wall / lumped "
        "| real-time factor | peak RSS [GB] | rise / E0 |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for case in cases:
            config = CABLE_NET_CASES[case]
            lumped = None
            for v in [None] + variants:
                cfg = load_config(config, [], [v] if v else [])
                r = timed_process_run(config, [v] if v else [], Path(tmp) / f"{case}_{v or 'lumped'}")
                lumped = lumped or r["wall"]
                n = build_square_net(cfg).n_nodes  # knots, corner masses and a cable net's section points
                print(
                    f"| {case} | {v or 'lumped'} | {n} | {cfg.sim.timestep:g} | {cfg.sim.duration:g} | {r['wall']:.1f} "
                    f"| {r['process']:.1f} | {r['wall'] / lumped:.2f} | {cfg.sim.duration / r['wall']:.3f}x "
                    f"| {r['rss_gb']:.2f} | {r['rise']:.1e} |",
                    flush=True,
                )


# ------------------------------------------------------------------ hulls
def hull_window(overrides: list[str], window: tuple[float, float]) -> dict:
    """The S5 scene with ``overrides`` run to the window's start, then the window timed (see the docstring)."""
    cfg = load_config(HULLS_CONFIG, ["output.progress=false", *overrides])
    _, engine, _ = make_engine(cfg)
    h = cfg.sim.timestep
    engine.advance(int(round(window[0] / h)))
    target = engine.parts.get("target")
    count = next(o for o in target.observables() if o.name == "target_contacts") if target is not None else None
    n_steps = int(round((window[1] - window[0]) / h))
    chunk = max(1, int(round(0.1 / h)))
    contacts, wall = [], 0.0
    for _ in range(n_steps // chunk):
        t0 = time.perf_counter()
        engine.advance(chunk)
        wall += time.perf_counter() - t0
        if target is not None:
            contacts.append(count.read(engine))
    # the collision stage alone (broad and narrow phase) at the window's last state
    m, d = engine.model, engine.data
    reps = 200
    t0 = time.perf_counter()
    for _ in range(reps):
        mujoco.mj_collision(m, d)
    collision_ms = 1e3 * (time.perf_counter() - t0) / reps
    hulls = len(target.hulls.hulls) if target is not None else 0
    verts = int(np.mean([len(v) for v, _ in target.hulls.hulls])) if hulls else 0
    steps = chunk * (n_steps // chunk)
    return {
        "hulls": hulls,
        "mean_hull_vertices": verts,
        "mean_contacts": float(np.mean(contacts)) if contacts else 0.0,
        "wall_s": wall,
        "ms_per_step": 1e3 * wall / max(steps, 1),
        "collision_ms": collision_ms,
        "real_time_factor": steps * h / wall if wall else float("nan"),
    }


def hulls_table(thresholds: list[float], window: tuple[float, float]) -> None:
    """No target, then the stage at each CoACD threshold, in one process."""
    print("one process")
    print(
        "| target | hulls | vertices per hull (mean) | mean contacts | window [s] | wall [s] | ms / step | collision stage [ms] | × real time |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    cases = [("none", ["target.kind=none"])] + [
        (f"Apollo-like stage, CoACD threshold {t}", [f"target.decomposition.threshold={t}"]) for t in thresholds
    ]
    for label, overrides in cases:
        r = hull_window(overrides, window)
        print(
            f"| {label} | {r['hulls']} | {r['mean_hull_vertices']} | {r['mean_contacts']:.1f} | "
            f"{window[0]:g}–{window[1]:g} | {r['wall_s']:.2f} | {r['ms_per_step']:.3f} | "
            f"{r['collision_ms']:.3f} | {r['real_time_factor']:.2f} |",
            flush=True,
        )


# ------------------------------------------------------------------ orbit
def orbit_cost(config: str, seconds: float) -> None:
    """The orbit component's before_step alone against the whole advance, in the same run."""
    cfg = load_config(config, ["orbit.enabled=true", "output.progress=false"])
    _, engine, _ = make_engine(cfg)
    orbit = engine.parts.get("orbit")
    engine.advance(10)  # compile the kernels
    steps = max(1, int(round(seconds / cfg.sim.timestep)))
    t0 = time.perf_counter()
    engine.advance(steps)
    whole = time.perf_counter() - t0
    t0 = time.perf_counter()
    saved = engine.data.qfrc_applied.copy()
    for _ in range(steps):
        orbit.before_step(engine)
    alone = time.perf_counter() - t0
    engine.data.qfrc_applied[:] = saved
    m = engine.model
    print(
        f"{cfg.name}: {len(orbit.point_bodies)} point bodies, {len(orbit.rigid_bodies)} rigid, {steps} steps of "
        f"{cfg.sim.timestep:g} s: step (with the orbit) {1e6 * whole / steps:.1f} us, orbit field "
        f"{1e6 * alone / steps:.2f} us = {100 * alone / whole:.2f} % of a step (nq {m.nq})"
    )


# ------------------------------------------------------------------ reference
def reference_run(
    name: str, method: str, rtol: float, atol: float, duration: float | None = None, compiled: bool = True
) -> dict:
    """One S1 deployment by the reference integrator: its cost and its work-energy closure."""
    from netsim.metrics.energy import kinetic_energy
    from netsim.net import build_square_net
    from netsim.reference import ReferenceEngine

    path, t_end = REFERENCE_CASES[name]
    t_end = duration or t_end
    net = build_square_net(load_config(ROOT / path))
    engine = ReferenceEngine(net, timestep=0.01, rtol=rtol, atol=atol, method=method, compiled=compiled)
    if compiled:
        ReferenceEngine(net, timestep=1e-4, rtol=rtol, atol=atol, method=method).advance(1)  # JIT warm-up
    ke0 = float(kinetic_energy(net.masses, net.velocities))
    wall0 = time.perf_counter()
    engine.advance(max(1, int(round(t_end / engine.timestep))))
    wall = time.perf_counter() - wall0
    ke = float(kinetic_energy(net.masses, engine.velocities()))
    return {
        "case": name,
        "nodes": net.n_nodes,
        "threads": net.n_threads,
        "sim_s": engine.time,
        "wall_s": wall,
        "rhs": engine.rhs_evaluations,
        "steps": engine.accepted_steps,
        "events": engine.switch_events,
        "balance": abs(ke - ke0 - engine.thread_work) / ke0,
        "problem": engine.problems() or "",
    }


def reference_table(
    names: list[str], method: str, rtol: float, atol: float, duration: float | None, scipy: bool
) -> None:
    unknown = [n for n in names if n not in REFERENCE_CASES]
    if unknown:
        raise SystemExit(f"--case reference: unknown --only {unknown}; one of {', '.join(REFERENCE_CASES)}")
    print(f"method {method}, rtol {rtol:g}, atol {atol:g}")
    print(
        f"{'case':<5} {'stepper':<9} {'nodes':>5} {'threads':>7} {'sim s':>6} {'wall s':>8} {'RHS evals':>10} {'steps':>8} "
        f"{'events':>7} {'|dKE-W|/KE0':>12}"
    )
    runs = [(name, compiled) for name in names for compiled in ((True, False) if scipy else (True,))]
    for name, compiled in runs:
        r = reference_run(name, method, rtol, atol, duration, compiled=compiled and method == "DOP853")
        print(
            f"{r['case']:<5} {'compiled' if compiled else 'scipy':<9} {r['nodes']:>5} {r['threads']:>7} "
            f"{r['sim_s']:>6.2f} {r['wall_s']:>8.1f} {r['rhs']:>10} "
            f"{r['steps']:>8} {r['events']:>7} {r['balance']:>12.2e} {r['problem']}",
            flush=True,
        )


# ------------------------------------------------------------------ skin
def restored_engine(source: str, config: str, sets: list[str], variants: list[str]):
    """(net, engine) of ``config`` restored from the checkpoint ``source`` (RUN_DIR@t), then stepped 20 steps."""
    from netsim.sim import checkpoint as ckpt_io

    cfg = load_config(config, sets, variants)
    net, engine, _ = make_engine(cfg)
    ckpt_io.restore(engine, ckpt_io.load(ckpt_io.find(source)))
    # the checkpoint restores its own run's solver options: --set's solver settings are applied after it
    opt = engine.model.opt
    opt.solver = SOLVERS[cfg.sim.solver]
    opt.tolerance, opt.iterations = cfg.sim.solver_tolerance, cfg.sim.solver_iterations
    engine.advance(20)
    return net, engine


def collision_ms(model, data, n: int = 200) -> tuple[float, int]:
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
    stages = {
        "kinematics": lambda: (mujoco.mj_kinematics(m, s), mujoco.mj_comPos(m, s)),
        "flex + tendons": lambda: (mujoco.mj_flex(m, s), mujoco.mj_tendon(m, s)),
        "collision": lambda: mujoco.mj_collision(m, s),
        "constraint build": lambda: mujoco.mj_makeConstraint(m, s),
        "mj_step1 (all of the above and more)": lambda: mujoco.mj_step1(m, s),
        "mj_step2 (solve, integrate)": lambda: mujoco.mj_step2(m, s),
    }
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
    hulls = [
        g
        for g in range(m.ngeom)
        if m.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH and (m.geom_contype[g] or m.geom_conaffinity[g])
    ]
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


def collision_levers(engine, scene_xml: str) -> list[tuple[str, float, int]]:
    """The collision alone at the engine's state: as built, and with each lever (see the docstring)."""
    m, d = engine.model, engine.data
    out = [("as built", *collision_ms(m, d))]
    saved = m.flex_contype.copy(), m.flex_conaffinity.copy()
    m.flex_contype[:] = 0
    m.flex_conaffinity[:] = 0
    out.append(("skin off (the knots' spheres only)", *collision_ms(m, d)))
    m.flex_contype[:], m.flex_conaffinity[:] = saved
    tol, iters = m.opt.ccd_tolerance, m.opt.ccd_iterations
    m.opt.ccd_tolerance = 1e-3
    out.append(("ccd_tolerance 1e-3 (1e-6 built)", *collision_ms(m, d)))
    m.opt.ccd_tolerance, m.opt.ccd_iterations = tol, 10
    out.append((f"ccd_iterations 10 ({iters} built)", *collision_ms(m, d)))
    m.opt.ccd_iterations = iters
    for k in (32, 16):
        xml = re.sub(r'maxhullvert="(\d+)"', lambda mm, k=k: f'maxhullvert="{min(int(mm.group(1)), k)}"', scene_xml)
        mk = mujoco.MjModel.from_xml_string(xml)
        out.append((f"hulls of at most {k} vertices", *collision_ms(mk, d)))
    far = mujoco.MjData(m)
    mujoco.mj_copyData(far, m, d)
    qadr = engine.net_part.qadr  # each node's x-slide qpos address, -1 for a fixed node
    far.qpos[qadr[qadr >= 0]] += 100.0
    out.append(("the net 100 m away (broadphase only)", *collision_ms(m, far)))
    return out


def solve_matrix(model, data) -> list[tuple[str, int, int]]:
    """(constraint kind, rows, nonzeros of the rows of A R = J M^-1 J^T + R): what one pgs iteration
    sweeps. A contact row on a rigid target couples, through the target's 6 dofs, to every other
    contact row on it."""
    types = data.efc_type[: data.nefc]
    nnz = data.efc_AR_rownnz[: data.nefc]
    names = {int(v): k.removeprefix("mjCNSTR_").lower() for k, v in mujoco.mjtConstraint.__members__.items()}
    return [(names.get(int(t), str(t)), int((types == t).sum()), int(nnz[types == t].sum())) for t in np.unique(types)]


def skin_tables(sources: list[str], config: str, sets: list[str], variants: list[str], steps: int) -> None:
    """Per checkpoint: the stages' cost a step, the candidate pairs, the collision under each lever."""
    from netsim.sim import checkpoint as ckpt_io

    for source in sources:
        net, engine = restored_engine(source, config, sets, variants)
        d = engine.data
        print(f"\n### {source}: t = {d.time:.2f} s, {d.ncon} contacts, {d.nefc} constraint rows\n")
        print("| stage | ms a step |\n|---|---|")
        for k, v in stage_costs(engine, steps).items():
            print(f"| {k} | {v:.3f} |")
        print("\n| constraint rows | rows | nonzeros of their rows of A R (a pgs iteration's work) |\n|---|---|---|")
        for kind, rows, nnz in solve_matrix(engine.model, engine.data):
            print(f"| {kind} | {rows} | {nnz} |")
        xml_path = ckpt_io.find(source).parents[1] / "scene.xml"
        levers = collision_levers(engine, xml_path.read_text())
        pairs = candidate_pairs(net, engine)
        skin_ms = levers[0][1] - levers[1][1]
        print(
            f"\n{pairs} thread-hull candidate pairs: the skin's {skin_ms:.3f} ms of collision is "
            f"{1e3 * skin_ms / max(pairs, 1):.2f} µs a pair\n"
        )
        print("| collision at this state | ms | contacts |\n|---|---|---|")
        for label, ms, ncon in levers:
            print(f"| {label} | {ms:.3f} | {ncon} |", flush=True)


# ------------------------------------------------------------------ main
CASE_NAMES = ("run", "bending", "contact", "threads", "sweep", "cable-net", "hulls", "orbit", "reference", "skin")


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", choices=CASE_NAMES, default=None, help="what to measure (default: run)")
    ap.add_argument(
        "inputs",
        nargs="*",
        help="sweep: the sweep file (default configs/sweeps/deploy_ve_theta.yaml); "
        "skin: the checkpoints, RUN_DIR@t of a run of --config",
    )
    ap.add_argument(
        "--only",
        nargs="*",
        default=None,
        help="the rows to run: run/bending/threads: case labels (default: all); cable-net: s9b s9; reference: S1 S1c",
    )
    ap.add_argument("--repeats", type=int, default=3, help="run/bending/contact/threads: best of this many")
    g = ap.add_argument_group("shorthands")
    g.add_argument("--quick", action="store_true", help="--case run with two S1c rows only (a smoke test)")
    g.add_argument("--bending", action="store_true", help="= --case bending (BENDING_CASES)")
    g.add_argument("--contact", action="store_true", help="= --case contact (CONTACT_CASES)")
    g.add_argument("--threads", action="store_true", help="= --case threads (THREAD_CASES)")
    g = ap.add_argument_group("sweep")
    g.add_argument("--keep", default=None, help="copy the 2-worker process-pool results here")
    g = ap.add_argument_group("cable-net, skin, orbit")
    g.add_argument(
        "--variants",
        default=None,
        help="comma-separated; cable-net: the cable-net variants (default "
        f"{DEFAULT_VARIANTS['cable-net']}); skin: the run's variants (default: none, the config as shipped)",
    )
    g.add_argument("--config", default=None, help="orbit, skin: the scene (default configs/zenit.yaml)")
    g.add_argument("--set", dest="sets", action="append", default=[], help="skin: the run's --set overrides, KEY=VALUE")
    g.add_argument("--steps", type=int, default=200, help="skin: steps each stage is timed over")
    g.add_argument("--seconds", type=float, default=2.0, help="orbit: simulated seconds timed")
    g = ap.add_argument_group("hulls")
    g.add_argument("--thresholds", nargs="*", type=float, default=[0.05, 0.03, 0.02, 0.01])
    g.add_argument("--window", nargs=2, type=float, default=[15.0, 25.0], help="the timed window [s]")
    g = ap.add_argument_group("reference")
    g.add_argument("--method", default="DOP853")
    g.add_argument("--rtol", type=float, default=1e-9)
    g.add_argument("--atol", type=float, default=1e-12)
    g.add_argument("--duration", type=float, default=None, help="override the simulated time [s]")
    g.add_argument("--scipy", action="store_true", help="also run scipy's DOP853 class (not compiled), side by side")
    args = ap.parse_args(argv)

    shorthands = [n for n in ("bending", "contact", "threads") if getattr(args, n)]
    if len(shorthands) > 1 or (shorthands and args.case not in (None, shorthands[0])):
        ap.error("give one case: --case NAME or one of --bending, --contact, --threads")
    case = args.case or (shorthands[0] if shorthands else "run")
    if args.inputs and case not in ("sweep", "skin"):
        ap.error(f"--case {case} takes no positional arguments")
    if case == "skin" and not args.inputs:
        ap.error("--case skin needs the checkpoints, RUN_DIR@t")
    if case == "sweep" and len(args.inputs) > 1:
        ap.error("--case sweep takes one sweep file")
    config = args.config or str(ROOT / "configs/zenit.yaml")

    print(machine_line() + "\n")
    if case == "run":
        run_table(args.repeats, args.only, args.quick)
    elif case == "bending":
        bending_table(args.repeats, args.only)
    elif case == "contact":
        contact_table(args.repeats)
    elif case == "threads":
        threads_table(args.repeats, args.only)
    elif case == "sweep":
        sweep_table(args.inputs[0] if args.inputs else str(ROOT / "configs/sweeps/deploy_ve_theta.yaml"), args.keep)
    elif case == "cable-net":
        cable_net_table(args.only or list(CABLE_NET_CASES), variants_of(args, case))
    elif case == "hulls":
        hulls_table(args.thresholds, tuple(args.window))
    elif case == "orbit":
        orbit_cost(config, args.seconds)
    elif case == "reference":
        reference_table(
            args.only or list(REFERENCE_CASES), args.method, args.rtol, args.atol, args.duration, args.scipy
        )
    elif case == "skin":
        skin_tables(args.inputs, config, args.sets, variants_of(args, case), args.steps)


if __name__ == "__main__":
    main()
