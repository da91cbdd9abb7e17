"""Closing-mechanism outcomes (issue #11): S7 (tether-actuated, published and many rings, three
timesteps), S8 (standard closures and the safety scenarios), S9 (Envisat), S10 (asteroid).

    python tools/closing_table.py [--out runs/closing] [--workers 2] [--only NAME...] [--from-logs]

Each row is `netsim run <config> [-V variant]`; metrics from netsim/metrics/capture.py.
"""
from __future__ import annotations

import argparse
import json
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from netsim import load_config, read_log, simulate
from netsim.sim.simulate import metrics_from_log

JOBS = [
    ("S7 (shipped: 2e-3 s)", "configs/zenit.yaml", []),
    ("S7 at 1e-3 s", "configs/zenit.yaml", ["step_1e-3"]),
    ("S7 at 5e-4 s", "configs/zenit.yaml", ["step_5e-4"]),
    ("S7 many rings at 1e-3 s", "configs/zenit.yaml", ["many_rings", "step_1e-3"]),
    ("S8 perimeter", "configs/zenit_standard_closure.yaml", []),
    ("S8 corner only", "configs/zenit_standard_closure.yaml", ["corner_only"]),
    ("S8 safety 1 (300 s)", "configs/zenit_standard_closure.yaml", ["safety_1"]),
    ("S8 safety 2 (60 s)", "configs/zenit_standard_closure.yaml", ["safety_2"]),
    ("S9 Envisat", "configs/envisat.yaml", []),
    ("S10 asteroid", "configs/asteroid.yaml", []),
]


def _run(job):
    config, variants, out = job
    return simulate(load_config(config, ["output.progress=false"], variants), out, progress=False).metrics


def _name(label: str) -> str:
    return label.replace(" ", "_").replace("(", "").replace(")", "").replace(":", "").replace("-", "m")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default="runs/closing")
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--only", nargs="*", default=None)
    ap.add_argument("--from-logs", action="store_true")
    args = ap.parse_args()
    jobs = [(label, cfg, v, Path(args.out) / _name(label)) for label, cfg, v in JOBS
            if not args.only or any(o in label for o in args.only)]
    # the longest first, so the pool ends together
    order = sorted(jobs, key=lambda j: -load_config(j[1], [], j[2]).sim.duration / load_config(j[1], [], j[2]).sim.timestep)
    if not args.from_logs:
        with ProcessPoolExecutor(args.workers) as pool:
            list(pool.map(_run, [(cfg, v, out) for _, cfg, v, out in order]))
    fmt = lambda x, f="{:.2f}": "—" if x is None else f.format(x)  # noqa: E731
    print("| run | captured | closure [s] | enclosed [s] | escape [s] | first contact [s] | outcome | max cord T [N] "
          "| max tether T [N] | max thread T [N] | max reel-in [m/s] | threads through target | deepest thread cut [m] "
          "| min chaser clearance [m] "
          "| chaser attitude [deg] | wall [s] | status |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    rows = {}
    for label, _, _, out in jobs:
        m = json.loads((out / "metrics.json").read_text())
        if args.from_logs:
            m.update(metrics_from_log(read_log(out / "run.mcap")))
        rows[label] = m
        print(f"| {label} | {'yes' if m.get('captured') else 'no'} | {fmt(m.get('closure_time_s'))} "
              f"| {fmt(m.get('enclosed_duration_s'), '{:.1f}')} | {fmt(m.get('escape_s'))} | {fmt(m.get('first_contact_s'))} "
              f"| {m.get('capture_outcome')} | {fmt(m.get('max_cord_tension_N'), '{:.1f}')} "
              f"| {fmt(m.get('max_tether_tension_N'), '{:.1f}')} | {fmt(m.get('max_tension_N'), '{:.1f}')} "
              f"| {fmt(m.get('max_reel_in_speed_m_s'))} | {m.get('threads_through_target_max', '—')} "
              f"| {fmt(m.get('thread_penetration_max_m'))} "
              f"| {fmt(m.get('min_chaser_target_clearance_m'))} | {fmt(m.get('chaser_attitude_excursion_deg'), '{:.1f}')} "
              f"| {fmt(m.get('wall_time_s'), '{:.0f}')} | {m['status']} |", flush=True)
    Path(args.out).mkdir(parents=True, exist_ok=True)
    (Path(args.out) / "summary.json").write_text(json.dumps(rows, indent=2))


if __name__ == "__main__":
    main()
