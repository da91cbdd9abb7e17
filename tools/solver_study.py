"""MuJoCo constraint-solver study on S1c: accuracy against cost over solver, tolerance, iterations, timestep.

    PYTHONPATH=. python tools/solver_study.py [--config configs/deploy_5m_fine.yaml] [--out runs/solver_study]
        [--timesteps 1e-3 2e-4 5e-5 2e-5] [--sweep-timesteps 1e-3 2e-4] [--fine-timestep 2e-5]
        [--fine-solvers cg pgs] [--tolerances 1e-6 1e-8 1e-10 1e-12] [--iterations 5 10 20 50]
        [--timing SOLVER:TOL:ITERS:H ...] [--timing-rounds 2] [--niter-check] [--reuse]
        [--doc docs/solver_study.md] [--json docs/solver_study.json]

The study as published: `PYTHONPATH=. python tools/solver_study.py --niter-check` (about 15-20 min on an
idle 2-core machine; --reuse afterwards re-renders the doc from runs/solver_study without running).

What it measures. S1c (125 nodes, 3 s, predictive thread law) is run through the normal API
(netsim.load_config with --set-style overrides, netsim.simulate) for each setting:

1. every --timesteps value with each solver at its converged setting (cg 1e-12/200, newton 1e-10/50,
   pgs 1e-10/200);
2. at each --sweep-timesteps value, and at --fine-timestep for --fine-solvers: the tolerance sweep
   (cg, newton and pgs at their converged iteration cap) and the iteration sweep (tolerance 1e-15, so
   the iteration cap is what stops the solver; cg, newton and pgs);
3. the converged settings at --fine-timestep once more, at the end, to show the wall-time noise;
4. the candidate defaults (--timing) --timing-rounds more times, interleaved, for their wall times.

Each row records the wall time of the run (metrics['wall_time_s'], the stepping loop), the max and
mean over nodes of the per-node position RMSE against the reference-engine yardstick (rtol 1e-10,
tools/crossverify.py's run and netsim.metrics.compare.compare_runs), the same against the converged
cg run at the same timestep (the solver's own share of the error), the energy metrics of
metrics.json, the max tension, and the solver iterations per step. The iteration count is sampled:
MuJoCo's data.solver_niter after the last step of every output interval (one step per 10 ms of
simulated time, 300 samples), not every step; --niter-check compares that sample with the count of
every step for the converged settings at the first timestep.

Writes a Markdown table to stdout and to --doc (text under a "## Findings" heading already in --doc
is kept), and the raw rows to --json. Run logs stay under --out.
"""
from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import subprocess
import sys
from contextlib import contextmanager
from pathlib import Path

import mujoco
import numpy as np

import netsim.sim.simulate as _simulate_module
from netsim import read_log
from netsim.metrics.compare import compare_runs

sys.path.insert(0, str(Path(__file__).resolve().parent))
from crossverify import run  # noqa: E402  (tools/crossverify.py: simulate + read_log of one setting)

CONVERGED = {"cg": (1e-12, 200), "newton": (1e-10, 50), "pgs": (1e-10, 200)}
ITERATION_LIMITED_TOL = 1e-15
TOLERANCE_SOLVERS = ("cg", "newton", "pgs")  # the brief asked for cg and newton; pgs is cheap to add
ITERATION_SOLVERS = ("cg", "newton", "pgs")
GROUPS = ("converged", "tolerance", "iterations", "repeat", "timing")
# the candidate defaults of a first pass (solver:tolerance:iterations:timestep), timed again at the end
TIMING_DEFAULT = ["newton:1e-10:50:1e-3", "newton:1e-10:20:1e-3", "cg:1e-12:200:1e-3", "pgs:1e-10:200:1e-3",
                  "pgs:1e-15:50:1e-3", "cg:1e-12:200:2e-5", "cg:1e-10:200:2e-5", "pgs:1e-10:200:2e-5",
                  "pgs:1e-6:200:2e-5", "pgs:1e-8:200:2e-5", "newton:1e-10:50:2e-5"]
ENERGY_KEYS = ("energy_balance_rel_error", "mechanical_energy_max_rise_rel", "energy_dissipated_rel",
               "momentum_drift_rel")


@contextmanager
def solver_iterations(samples: list[int], every_step: bool = False):
    """While active, every MuJoCo engine that netsim.simulate builds appends data.solver_niter (summed
    over islands; they are off) to ``samples`` after each of its advance() calls, i.e. after the last
    step of every output interval. ``every_step``: advance one step at a time and record every step
    (exact, but the extra Python calls distort the wall time)."""
    original = _simulate_module.make_engine

    def make_engine(cfg):
        net, engine, xml = original(cfg)
        if engine.name == "mujoco":
            advance, niter = engine.advance, engine.data.solver_niter

            def counted(n_steps, controllers=()):
                if every_step:
                    for _ in range(n_steps):
                        advance(1, controllers)
                        samples.append(int(niter.sum()))
                else:
                    advance(n_steps, controllers)
                    samples.append(int(niter.sum()))

            engine.advance = counted
        return net, engine, xml

    _simulate_module.make_engine = make_engine
    try:
        yield
    finally:
        _simulate_module.make_engine = original


def overrides(solver: str, tol: float, iters: int, h: str) -> list[str]:
    return [f"sim.solver={solver}", f"sim.solver_tolerance={tol:g}", f"sim.solver_iterations={iters}",
            f"sim.timestep={h}"]


def loadavg() -> str:
    try:
        return Path("/proc/loadavg").read_text().strip()
    except OSError:
        return "n/a"


def now() -> str:
    return datetime.datetime.now().astimezone().isoformat(timespec="seconds")


def nproc() -> str:
    try:
        return subprocess.run(["nproc"], capture_output=True, text=True, timeout=5).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return str(os.cpu_count())


class Study:
    def __init__(self, config: str, out: Path, yardstick, reuse: bool = False):
        self.config, self.out, self.yardstick, self.reuse = config, out, yardstick, reuse
        self.rows: list[dict] = []
        self.done: dict[tuple, dict] = {}
        self.cg_logs: dict[str, object] = {}  # timestep -> log of the converged cg run

    def setting(self, group: str, solver: str, tol: float, iters: int, h: str, tag: str = "") -> dict:
        """Run one setting (or, with --reuse, read back its row from an earlier study under --out).
        ``tag``: a repeated run (its own directory and row); untagged settings run once per study."""
        key = (solver, float(tol), int(iters), float(h))
        if not tag and key in self.done:  # already run in another group: same numbers
            return self.done[key]
        name = f"{solver}_tol{tol:g}_it{iters}_h{h}" + (f"_{tag}" if tag else "")
        is_cg = (solver, float(tol), int(iters)) == ("cg", *CONVERGED["cg"])
        saved = self.out / name / "solver_study_row.json"
        if self.reuse and saved.is_file():
            row = {**json.loads(saved.read_text()), "group": group, "tag": tag}
            if is_cg and h not in self.cg_logs and row["status"] == "completed":
                self.cg_logs[h] = read_log(self.out / name / "run.mcap")
        else:
            row = self._run(group, solver, tol, iters, h, tag, name, is_cg)
            saved.write_text(json.dumps(row, indent=2) + "\n")
        self.rows.append(row)
        if not tag:
            self.done[key] = row
        print(table_row(row), flush=True)
        return row

    def _run(self, group, solver, tol, iters, h, tag, name, is_cg) -> dict:
        samples: list[int] = []
        with solver_iterations(samples):
            m, log = run(self.config, overrides(solver, tol, iters, h), self.out / name)
        ok = len(log.t) > 1
        c = compare_runs(log, self.yardstick) if ok else None
        if is_cg and ok and h not in self.cg_logs:
            self.cg_logs[h] = log
        cg = self.cg_logs.get(h)
        d = compare_runs(log, cg) if ok and cg is not None and cg is not log else None
        return {
            "group": group, "tag": tag, "solver": solver, "tolerance": float(tol), "iterations": int(iters),
            "timestep_s": float(h), "status": m["status"], "message": m.get("message", ""),
            "wall_time_s": m["wall_time_s"],
            "max_rmse_pos_mm": 1000 * c["max_rmse_pos_m"] if c else None,
            "mean_rmse_pos_mm": 1000 * c["mean_rmse_pos_m"] if c else None,
            "max_rmse_vel_m_s": c["max_rmse_vel_m_s"] if c else None,
            "max_rmse_pos_vs_cg_mm": 1000 * d["max_rmse_pos_m"] if d else (0.0 if cg is log else None),
            "mean_rmse_pos_vs_cg_mm": 1000 * d["mean_rmse_pos_m"] if d else (0.0 if cg is log else None),
            **{k: m.get(k) for k in ENERGY_KEYS},
            "max_tension_N": m.get("max_tension_N"),
            "mouth_area_max_ratio": m.get("mouth_area_max_ratio"),
            "mujoco_warnings": m.get("mujoco_warnings"),
            "solver_niter_sampled_mean": float(np.mean(samples)) if samples else None,
            "solver_niter_sampled_max": int(np.max(samples)) if samples else None,
            "loadavg": loadavg(), "date": now(),
        }


def fmt(x, spec: str) -> str:
    return "—" if x is None else format(x, spec)


TABLE_HEAD = ("| group | solver | tol | iter | h [s] | wall [s] | max / mean RMSE pos vs ref [mm] "
              "| max / mean vs converged cg, same h [mm] | niter/step (sampled mean / max) "
              "| energy balance err | mech. energy max rise | max tension [N] | status |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|")


def table_row(r: dict) -> str:
    status = r["status"] if r["status"] == "completed" else f"**{r['status']}**"
    return (f"| {r['group']} | {r['solver']} | {r['tolerance']:.0e} | {r['iterations']} | {r['timestep_s']:g} "
            f"| {r['wall_time_s']:.2f} | {fmt(r['max_rmse_pos_mm'], '.2f')} / {fmt(r['mean_rmse_pos_mm'], '.2f')} "
            f"| {fmt(r['max_rmse_pos_vs_cg_mm'], '.2f')} / {fmt(r['mean_rmse_pos_vs_cg_mm'], '.2f')} "
            f"| {fmt(r['solver_niter_sampled_mean'], '.1f')} / {fmt(r['solver_niter_sampled_max'], 'd')} "
            f"| {fmt(r['energy_balance_rel_error'], '.1e')} | {fmt(r['mechanical_energy_max_rise_rel'], '.1e')} "
            f"| {fmt(r['max_tension_N'], '.0f')} | {status} |")


def niter_check(config: str, out: Path, h: str) -> list[dict]:
    """Sampled against every-step iteration counts for the converged settings at timestep h."""
    res = []
    for solver, (tol, iters) in CONVERGED.items():
        sampled, every = [], []
        with solver_iterations(sampled):
            run(config, overrides(solver, tol, iters, h), out / f"niter_sampled_{solver}_h{h}")
        with solver_iterations(every, every_step=True):
            run(config, overrides(solver, tol, iters, h), out / f"niter_every_{solver}_h{h}")
        res.append({"solver": solver, "timestep_s": float(h), "sampled_mean": float(np.mean(sampled)),
                    "every_step_mean": float(np.mean(every)), "every_step_max": int(np.max(every)),
                    "steps": len(every)})
        print(f"niter check {solver} h={h}: sampled mean {res[-1]['sampled_mean']:.2f}, every-step mean "
              f"{res[-1]['every_step_mean']:.2f} (max {res[-1]['every_step_max']}, {len(every)} steps)", flush=True)
    return res


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--config", default="configs/deploy_5m_fine.yaml")
    ap.add_argument("--out", default="runs/solver_study")
    ap.add_argument("--timesteps", nargs="+", default=["1e-3", "2e-4", "5e-5", "2e-5"])
    ap.add_argument("--sweep-timesteps", nargs="*", default=["1e-3", "2e-4"])
    ap.add_argument("--fine-timestep", default="2e-5")
    ap.add_argument("--fine-solvers", nargs="*", default=["cg", "pgs"],
                    help="solvers swept at --fine-timestep too: the two most promising of a first pass (the cheapest "
                         "at 2e-5 s; newton takes ~1 iteration per step there, so its caps do not matter)")
    ap.add_argument("--tolerances", nargs="*", type=float, default=[1e-6, 1e-8, 1e-10, 1e-12])
    ap.add_argument("--iterations", nargs="*", type=int, default=[5, 10, 20, 50])
    ap.add_argument("--repeat-solvers", nargs="*", default=["cg", "newton", "pgs"],
                    help="converged settings re-run at --fine-timestep at the end (wall-time noise)")
    ap.add_argument("--yardstick-rtol", default="1e-10")
    ap.add_argument("--timing", nargs="*", default=TIMING_DEFAULT, metavar="SOLVER:TOL:ITERS:H",
                    help="candidate defaults timed again, interleaved, --timing-rounds times at the end")
    ap.add_argument("--timing-rounds", type=int, default=2)
    ap.add_argument("--reuse", action="store_true",
                    help="reuse the yardstick and every setting already run under --out (their rows, wall times "
                         "included, come back from solver_study_row.json); only missing settings run")
    ap.add_argument("--niter-check", action="store_true",
                    help="also compare sampled and every-step solver iteration counts at the first timestep")
    ap.add_argument("--doc", default="docs/solver_study.md")
    ap.add_argument("--json", default="docs/solver_study.json")
    args = ap.parse_args()
    out = Path(args.out)
    started = datetime.datetime.now().astimezone()
    env = {"date": started.isoformat(timespec="seconds"), "nproc": nproc(), "loadavg_start": loadavg(),
           "cpu": platform.processor() or platform.machine(), "mujoco": mujoco.__version__,
           "git_sha": _simulate_module._git_sha(), "config": args.config, "command": " ".join(sys.argv)}

    ref_log_path = out / "reference" / "run.mcap"
    if args.reuse and ref_log_path.is_file():
        ref_metrics, ref = json.loads((out / "reference" / "metrics.json").read_text()), read_log(ref_log_path)
        print(f"yardstick: reused {ref_log_path}", flush=True)
    else:
        ref_metrics, ref = run(args.config, ["engine=reference", f"reference.rtol={args.yardstick_rtol}"],
                               out / "reference")
    env["yardstick"] = {"engine": "reference", "rtol": float(args.yardstick_rtol),
                        "wall_time_s": ref_metrics["wall_time_s"], "max_tension_N": ref_metrics.get("max_tension_N"),
                        **{k: ref_metrics.get(k) for k in ENERGY_KEYS}}
    print(f"yardstick reference rtol {args.yardstick_rtol}: wall {ref_metrics['wall_time_s']:.1f} s", flush=True)

    st = Study(args.config, out, ref, reuse=args.reuse)
    print(TABLE_HEAD, flush=True)
    for h in args.timesteps:  # 1. converged settings (cg first: the same-h comparison needs it)
        for solver, (tol, iters) in CONVERGED.items():
            st.setting("converged", solver, tol, iters, h)
    sweeps = [(h, list(TOLERANCE_SOLVERS), list(ITERATION_SOLVERS)) for h in args.sweep_timesteps]
    if args.fine_solvers:
        sweeps.append((args.fine_timestep, [s for s in TOLERANCE_SOLVERS if s in args.fine_solvers],
                       [s for s in ITERATION_SOLVERS if s in args.fine_solvers]))
    for h, tol_solvers, it_solvers in sweeps:  # 2. tolerance and iteration sweeps
        if h not in st.cg_logs:
            st.setting("converged", "cg", *CONVERGED["cg"], h)
        for solver in tol_solvers:
            for tol in args.tolerances:
                st.setting("tolerance", solver, tol, CONVERGED[solver][1], h)
        for solver in it_solvers:
            for iters in args.iterations:
                st.setting("iterations", solver, ITERATION_LIMITED_TOL, iters, h)
    for solver in args.repeat_solvers:  # 3. noise: the converged settings at the fine timestep again
        st.setting("repeat", solver, *CONVERGED[solver], args.fine_timestep, tag="repeat1")
    timing = [(sv, float(tol), int(it), h) for sv, tol, it, h in (t.split(":") for t in args.timing)]
    for r in range(1, args.timing_rounds + 1):  # 4. the candidate defaults, interleaved rounds
        for sv, tol, it, h in timing:
            st.setting("timing", sv, tol, it, h, tag=f"timing{r}")
    checks = []
    if args.niter_check:
        saved = out / "niter_check.json"
        if args.reuse and saved.is_file():
            checks = json.loads(saved.read_text())
        else:
            checks = niter_check(args.config, out, args.timesteps[0])
            saved.write_text(json.dumps(checks, indent=2) + "\n")
    env["loadavg_end"] = loadavg()
    env["elapsed_s"] = (datetime.datetime.now().astimezone() - started).total_seconds()
    env["runs_date_range"] = [min(r["date"] for r in st.rows), max(r["date"] for r in st.rows)]
    env["mujoco_wall_time_total_s"] = sum(r["wall_time_s"] for r in st.rows)

    rows = sorted(st.rows, key=lambda r: (-r["timestep_s"], GROUPS.index(r["group"]),
                                          r["solver"], -r["tolerance"], r["iterations"], r["tag"]))
    Path(args.json).parent.mkdir(parents=True, exist_ok=True)
    Path(args.json).write_text(json.dumps({"environment": env, "rows": rows, "niter_check": checks}, indent=2) + "\n")
    doc = Path(args.doc)
    findings = ""
    if doc.is_file() and "\n## Findings" in doc.read_text():
        findings = doc.read_text().split("\n## Findings", 1)[1]
    y = env["yardstick"]
    text = "\n".join([
        "# MuJoCo solver settings on S1c: accuracy against cost",
        "",
        f"Produced by `{env['command']}` (tools/solver_study.py; raw rows in `{args.json}`).",
        "",
        f"- Runs made {env['runs_date_range'][0]} to {env['runs_date_range'][1]}; table written by an invocation "
        f"started {env['date']}. "
        f"`nproc` = {env['nproc']}; load average (`/proc/loadavg`) at the start of this invocation "
        f"`{env['loadavg_start']}`, at its end `{env['loadavg_end']}`; each row's, taken when its run ended, is in "
        f"the JSON. MuJoCo {env['mujoco']}, netsim at {env['git_sha'][:10]}. Sum of the MuJoCo runs' wall times "
        f"{env['mujoco_wall_time_total_s'] / 60:.1f} min (plus the yardstick, log reading and the iteration check).",
        "- The machine is shared with other jobs, so wall times are noisy: every setting ran once, the "
        "converged settings at the finest timestep once more (group `repeat`), and the candidate defaults "
        f"{args.timing_rounds} more times, interleaved, at the end (group `timing`; summary below the table). "
        "The trajectories are bit-reproducible (repeats give identical RMSE); only the wall time varies.",
        f"- Case: `{args.config}` (S1c, 125 nodes, 224 threads, 3 s, predictive thread law, output every 10 ms).",
        f"- Yardstick: the reference engine at rtol {y['rtol']:g} ({y['wall_time_s']:.1f} s). RMSE: per node over "
        "the 301 common output times, max and mean over the 125 nodes (netsim.metrics.compare.compare_runs). "
        "\"vs converged cg, same h\": the same RMSE against the cg 1e-12/200 run at the same timestep, i.e. "
        "what the solver setting alone changes.",
        "- Converged settings: cg 1e-12/200, newton 1e-10/50, pgs 1e-10/200. Iteration sweep: tolerance 1e-15, "
        "so the iteration cap stops the solver.",
        "- niter/step: MuJoCo's `solver_niter` after the last step of each output interval (300 samples), "
        "not every step. Energy: `energy_balance_rel_error` (work-energy balance, max over time / E0) and "
        "`mechanical_energy_max_rise_rel` (largest rise of KE + strain energy / E0) from metrics.json; "
        f"the yardstick has {fmt(y['energy_balance_rel_error'], '.1e')} and "
        f"{fmt(y['mechanical_energy_max_rise_rel'], '.1e')}, max tension {fmt(y['max_tension_N'], '.0f')} N.",
        "",
        TABLE_HEAD,
        *[table_row(r) for r in rows],
        "",
    ])
    if timing:
        text += ("\nWall time of the candidate defaults over all their runs (the table's rows; 1-min load "
                 "average in brackets):\n\n| solver | tol | iter | h [s] | niter/step | max / mean RMSE vs ref [mm] "
                 "| wall times [s] | min wall [s] |\n|---|---|---|---|---|---|---|---|\n")
        for sv, tol, it, h in timing:
            same = [r for r in st.rows if (r["solver"], r["tolerance"], r["iterations"], r["timestep_s"])
                    == (sv, tol, it, float(h))]
            walls = ", ".join(f"{r['wall_time_s']:.2f} ({r['loadavg'].split()[0]})" for r in same)
            r0 = same[0]
            text += (f"| {sv} | {tol:.0e} | {it} | {float(h):g} | {fmt(r0['solver_niter_sampled_mean'], '.1f')} "
                     f"| {fmt(r0['max_rmse_pos_mm'], '.2f')} / {fmt(r0['mean_rmse_pos_mm'], '.2f')} | {walls} "
                     f"| {min(r['wall_time_s'] for r in same):.2f} |\n")
    if checks:
        text += "\nIteration-count sample against every step (converged settings, h = " + args.timesteps[0] + " s):\n\n"
        text += "| solver | sampled mean | every-step mean | every-step max |\n|---|---|---|---|\n"
        text += "".join(f"| {c['solver']} | {c['sampled_mean']:.2f} | {c['every_step_mean']:.2f} "
                        f"| {c['every_step_max']} |\n" for c in checks)
    text += "\n## Findings" + (findings if findings else "\n\n(to be written)\n")
    doc.write_text(text)


if __name__ == "__main__":
    main()
