"""Speed levers of the headline run (issue #17), measured side by side in one invocation.

    python tools/headline_levers.py [--out runs/levers] [--only baseline]

1. The friction cone, before any speed: a knot resting on a box hull under gravity is given 0.5 m/s
   along the face, with MuJoCo's elliptic cone (netsim's) and with the pyramidal one (the same pair
   parameters; the compiled model's ``opt.cone`` changed). A cone whose slide is not a Coulomb slide
   is no speed lever.
2. `netsim run configs/zenit.yaml` per lever, each in its own process, one after the other: its wall
   time and its CPU time (user + system seconds: on a machine busy with other jobs the CPU time is
   what the run itself cost; MuJoCo runs one thread), and the outcome (captured, closure, enclosed),
   so that a faster lever that changes the physics is seen to.
3. The solver in the contact-dominated phase: the headline stepped to ``--solver-at`` seconds (80 s:
   ~150 node-hull contacts), then 0.5 s windows with each solver in turn, the shipped one first and
   last (the cost drifts as the contacts change): CPU per step and the solver's iterations.
4. The capture metrics alone on the baseline's log, with the capture-quality index computed at
   every sample and every ``capture.quality_period`` (0.1 s, the default).
Prints Markdown tables.
"""
from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import time
from pathlib import Path

LEVERS = {
    "baseline": [],
}


def cone_check(v0: float = 0.5, settle_s: float = 1.5, slide_s: float = 1.5) -> list[tuple]:
    """(cone, direction, slide distance [m], speed at the end [m/s]) of a knot on a 3 x 3 x 1 m box."""
    import tempfile

    import mujoco
    import numpy as np
    import trimesh

    from netsim.config_io import load_config
    from netsim.sim.engine import MujocoEngine
    from netsim.sim.simulate import build

    box = Path(tempfile.mkdtemp()) / "box.stl"
    trimesh.creation.box((3.0, 3.0, 1.0)).export(str(box))
    out = []
    for cone in ("elliptic", "pyramidal"):
        for label, direction in (("along x", (1.0, 0.0)), ("diagonal", (0.5 ** 0.5, 0.5 ** 0.5))):
            cfg = load_config(None, ["net.nodes_per_side=2", "ejection.corner_speed=0", "target.kind=rigid",
                                     f"target.mesh={box}", "target.density=100", "target.fixed=true",
                                     "target.position=[0,0,-0.56]", "sim.timestep=1e-3", "output.period=1e-3",
                                     "sim.gravity=[0,0,-9.81]"])
            _, scene = build(cfg)
            e = MujocoEngine(scene)
            m, d = e.model, e.data
            m.opt.cone = getattr(mujoco.mjtCone, f"mjCONE_{cone.upper()}")
            b = m.body("node_1").id
            dof, q = m.body_dofadr[b], m.jnt_qposadr[m.body_jntadr[b]]
            for _ in range(int(settle_s / m.opt.timestep)):
                mujoco.mj_step(m, d)
            x0 = d.qpos[q: q + 2].copy()
            d.qvel[dof: dof + 2] = v0 * np.asarray(direction)
            for _ in range(int(slide_s / m.opt.timestep)):
                mujoco.mj_step(m, d)
            out.append((cone, label, float(np.linalg.norm(d.qpos[q: q + 2] - x0)),
                        float(np.linalg.norm(d.qvel[dof: dof + 3]))))
    return out


def solver_phases(at_s: float, window_s: float = 0.5) -> list[tuple]:
    """(solver, ms of CPU per step, mean solver iterations, mean contacts) per window."""
    import mujoco
    import numpy as np

    from netsim.config_io import load_config
    from netsim.sim.simulate import make_engine

    cfg = load_config("configs/zenit.yaml", ["output.progress=false"])
    _, engine, _ = make_engine(cfg)
    m, d = engine.model, engine.data
    engine.advance(int(round(at_s / engine.timestep)))
    n = int(round(window_s / engine.timestep))
    out = []
    for name, solver, iterations, tol in (("pgs 1e-8 / 200 (shipped)", "PGS", 200, 1e-8), ("cg 1e-8 / 200", "CG", 200, 1e-8),
                                          ("newton 1e-8 / 50", "NEWTON", 50, 1e-8), ("pgs 1e-8 / 200 again", "PGS", 200, 1e-8)):
        m.opt.solver = getattr(mujoco.mjtSolver, f"mjSOL_{solver}")
        m.opt.iterations, m.opt.tolerance = iterations, tol
        iters, cons = [], []
        t0 = time.process_time()
        for _ in range(n // 10):
            engine.advance(10)
            iters.append(int(d.solver_niter[0]))
            cons.append(int(d.ncon))
        out.append((name, 1e3 * (time.process_time() - t0) / n, float(np.mean(iters)), float(np.mean(cons))))
    return out


def _child_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def metrics_time(log_file: Path, period: float) -> float:
    """CPU seconds to compute the capture metrics of a log (in a fresh process, imports excluded), the
    index computed every ``period`` seconds (in place of the logged config's capture.quality_period)."""
    code = ("import time, sys; from netsim import read_log; from netsim.metrics import capture; "
            f"log = read_log({str(log_file)!r}); th = capture._thresholds; "
            f"capture._thresholds = lambda log: {{**th(log), 'quality_period': {period!r}}}; "
            "t = time.process_time(); capture.capture_metrics(log); sys.stdout.write(str(time.process_time() - t))")
    return float(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path("runs/levers"))
    ap.add_argument("--only", nargs="*", default=None, help="levers to run (none: only the cone check and solvers)")
    ap.add_argument("--metrics-of", type=Path, default=None, help="time the capture metrics of this log instead")
    ap.add_argument("--solver-at", type=float, default=80.0, help="time of the solver windows [s]; 0 skips them")
    a = ap.parse_args()
    print("| friction cone | slide | distance [m] | speed after 1.5 s [m/s] |")
    print("|---|---|---|---|")
    for cone, label, dist, speed in cone_check():
        print(f"| {cone} | {label} | {dist:.4f} | {speed:.3g} |", flush=True)
    print()
    rows = []
    for name, overrides in LEVERS.items():
        if a.only and name not in a.only:
            continue
        out = a.out / name
        cmd = ["netsim", "run", "configs/zenit.yaml", "--out", str(out), "--set", "output.progress=false"]
        for o in overrides:
            cmd += ["--set", o]
        cpu0, t0 = _child_cpu(), time.perf_counter()
        subprocess.run(cmd, check=True, capture_output=True)
        wall, cpu = time.perf_counter() - t0, _child_cpu() - cpu0
        m = json.loads((out / "metrics.json").read_text())
        rows.append((name, " ".join(overrides) or "—", wall, cpu, m))
        print(f"{name}: wall {wall:.0f} s, cpu {cpu:.0f} s", file=sys.stderr, flush=True)
    print("| lever | overrides | wall [s] | CPU [s] | captured | closure [s] | enclosed [s] "
          "| max contacts | momentum drift |")
    print("|---|---|---|---|---|---|---|---|---|")
    f = lambda v, s="{:.2f}": "—" if v is None else s.format(v)  # noqa: E731
    for name, ov, wall, cpu, m in rows:
        print(f"| {name} | `{ov}` | {wall:.0f} | {cpu:.0f} | {'yes' if m.get('captured') else 'no'} "
              f"| {f(m.get('closure_time_s'))} | {f(m.get('enclosed_duration_s'), '{:.1f}')} "
              f"| {m.get('max_target_contacts')} | {f(m.get('momentum_drift_rel'), '{:.0e}')} |")


    if a.solver_at > 0:
        print()
        print(f"| solver from t = {a.solver_at:g} s, 0.5 s each | CPU per step [ms] | solver iterations | contacts |")
        print("|---|---|---|---|")
        for name, ms, it, nc in solver_phases(a.solver_at):
            print(f"| {name} | {ms:.2f} | {it:.1f} | {nc:.0f} |", flush=True)
    log_file = a.metrics_of or (a.out / rows[0][0] / "run.mcap" if rows else None)
    if log_file is not None:
        print()
        print("| capture metrics on the baseline log | CPU [s] |")
        print("|---|---|")
        for period in (0.0, 0.1):
            print(f"| quality index every {'sample' if period == 0 else f'{period:g} s'} | "
                  f"{metrics_time(log_file, period):.1f} |", flush=True)


if __name__ == "__main__":
    main()
