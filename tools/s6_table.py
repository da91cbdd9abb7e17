"""S6 table (issue #10): the tethered 22 m net against a non-rotating Zenit-2 stage 2 under the capture
controls C1-C6 (model.md §8): first contact, the intervals with all corner masses beyond the target's
distal plane and their length, closure, re-opening, peak tether tension and the chaser's clearance.

    python tools/s6_table.py [--out runs/s6] [--workers 2] [--duration 60] [--timestep 1e-3] [--only C1 C3]
    python tools/s6_table.py --from-logs

Each row is `netsim run configs/zenit_tether_controls.yaml --set winch.control=Ck`.
"""
from __future__ import annotations

import argparse
import json
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from netsim import load_config, read_log, simulate
from netsim.sim.simulate import metrics_from_log

CONFIG = "configs/zenit_tether_controls.yaml"
CONTROLS = [f"C{k}" for k in range(1, 7)]


def _run(job):
    overrides, out = job
    return simulate(load_config(CONFIG, overrides), out, progress=False).metrics


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default="runs/s6")
    ap.add_argument("--duration", type=float, default=None)
    ap.add_argument("--timestep", type=float, default=None)
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--only", nargs="*", default=None)
    ap.add_argument("--from-logs", action="store_true")
    args = ap.parse_args()
    common = ["output.progress=false"]
    if args.duration:
        common.append(f"sim.duration={args.duration}")
    if args.timestep:
        common.append(f"sim.timestep={args.timestep}")
    jobs = [(c, [f"winch.control={c}", *common], Path(args.out) / c) for c in CONTROLS if not args.only or c in args.only]
    if not args.from_logs:
        with ProcessPoolExecutor(args.workers) as pool:
            list(pool.map(_run, [(o, out) for _, o, out in jobs]))
    fmt = lambda x: "—" if x is None else f"{x:.2f}"  # noqa: E731
    print("| control | first contact [s] | beyond distal plane [s] | total beyond [s] | closure [s] | re-opening [s] "
          "| envelopment [s] | longest envelopment [s] | outcome | max tether tension [N] | min chaser clearance [m] "
          "| momentum drift | wall [s] | status |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    rows = {}
    for name, _, out in jobs:
        m = json.loads((out / "metrics.json").read_text())
        if args.from_logs:
            m.update(metrics_from_log(read_log(out / "run.mcap")))
        rows[name] = m
        iv = m.get("beyond_distal_s") or []
        windows = ", ".join(f"{a:.1f}–{b:.1f}" for a, b in iv[:3]) + (f" (+{len(iv) - 3})" if len(iv) > 3 else "") or "—"
        print(f"| {name} | {fmt(m.get('first_contact_s'))} | {windows} | {m.get('beyond_distal_total_s', 0):.1f} "
              f"| {fmt(m.get('closure_s'))} | {fmt(m.get('reopening_s'))} | {fmt(m.get('envelopment_s'))} "
              f"| {m.get('envelopment_duration_s', 0):.1f} | {m.get('capture_outcome')} | {m.get('max_tether_tension_N', float('nan')):.1f} "
              f"| {fmt(m.get('min_chaser_target_clearance_m'))} | {m.get('momentum_drift_rel', float('nan')):.1e} "
              f"| {m.get('wall_time_s', float('nan')):.0f} | {m['status']} |", flush=True)
    Path(args.out).mkdir(parents=True, exist_ok=True)
    (Path(args.out) / "summary.json").write_text(json.dumps(rows, indent=2))


if __name__ == "__main__":
    main()
