"""S5 robustness table (issue #10): the 20 m net against the tumbling Apollo-like stage, both scenarios,
nominal and every robustness perturbation of scenarios.md S5, classified automatically
(netsim/metrics/capture.py): envelopment / envelopment >= 10 s / slip-off / fly-away.

    python tools/s5_table.py [--out runs/s5] [--workers 2] [--duration 120] [--timestep 2e-3] [--only NAME...]
    python tools/s5_table.py --from-logs      # re-tabulate existing logs with the current metrics

Each row is `netsim run configs/apollo_tumbling.yaml -V <variant>` (scenario 2: `-V scenario2 -V <variant>`).
"""
from __future__ import annotations

import argparse
import json
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from netsim import load_config, read_log, simulate
from netsim.sim.simulate import metrics_from_log

CONFIG = "configs/apollo_tumbling.yaml"
#: (label, scenario-1 variants, scenario-2 variants) in the order of scenarios.md S5; scenario 2 uses
#: x-offsets for the combined cases and its own attitude for the rotations
CASES = [
    ("nominal", [], []),
    ("partial CM failure", ["partial_cm_failure"], ["partial_cm_failure"]),
    ("total CM failure", ["total_cm_failure"], ["total_cm_failure"]),
    ("2 m offset in x", ["x_offset_2m"], ["x_offset_2m"]),
    ("4 m offset in x", ["x_offset_4m"], ["x_offset_4m"]),
    ("2 m offset in y", ["y_offset_2m"], ["y_offset_2m"]),
    ("4 m offset in y", ["y_offset_4m"], ["y_offset_4m"]),
    ("rotated 10 deg about x", ["rotated_10deg"], ["s2_rotated_10deg"]),
    ("rotated 20 deg about x", ["rotated_20deg"], ["s2_rotated_20deg"]),
    ("2 m distance error", ["distance_error_2m"], ["distance_error_2m"]),
    ("2 m offset + partial failure", ["y_offset_2m_partial"], ["x_offset_2m_partial"]),
    ("4 m offset + partial failure", ["y_offset_4m_partial"], ["x_offset_4m_partial"]),
    ("2 m offset + 20 deg rotation", ["offset_2m_rotated_20deg"], ["s2_offset_2m_rotated_20deg"]),
]


def _run(job):
    variants, overrides, out = job
    return simulate(load_config(CONFIG, overrides, variants), out, progress=False).metrics


def _yes(x) -> str:
    return "yes" if x else "no"


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default="runs/s5")
    ap.add_argument("--duration", type=float, default=None)
    ap.add_argument("--timestep", type=float, default=None)
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--only", nargs="*", default=None, help="case labels' first words or 's1'/'s2'")
    ap.add_argument("--from-logs", action="store_true")
    args = ap.parse_args()
    common = ["output.progress=false"]
    if args.duration:
        common.append(f"sim.duration={args.duration}")
    if args.timestep:
        common.append(f"sim.timestep={args.timestep}")
    jobs = []
    for label, v1, v2 in CASES:
        for scen, variants in (("s1", v1), ("s2", ["scenario2", *v2])):
            name = f"{scen}-{label.replace(' ', '_').replace('+', 'and')}"
            if args.only and not any(o in (scen, label.split()[0]) or o == name for o in args.only):
                continue
            jobs.append((scen, label, variants, common, Path(args.out) / name))
    if not args.from_logs:
        with ProcessPoolExecutor(args.workers) as pool:
            list(pool.map(_run, [(v, c, out) for _, _, v, c, out in jobs]))
    print("| scenario | case | first contact [s] | envelopment [s] | longest envelopment [s] | >= 10 s | slip-off [s] "
          "| fly-away | outcome | max contacts | momentum drift | wall [s] | status |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    rows = {}
    fmt = lambda x: "—" if x is None else f"{x:.2f}"  # noqa: E731
    for scen, label, variants, _, out in jobs:
        m = json.loads((out / "metrics.json").read_text())
        if args.from_logs:
            m.update(metrics_from_log(read_log(out / "run.mcap")))
        rows[out.name] = m
        print(f"| {scen[1]} | {label} | {fmt(m.get('first_contact_s'))} | {fmt(m.get('envelopment_s'))} "
              f"| {m.get('envelopment_duration_s', 0):.1f} | {_yes(m.get('sufficient_for_closure'))} "
              f"| {fmt(m.get('slip_off_s'))} | {_yes(m.get('fly_away'))} | {m.get('capture_outcome')} "
              f"| {m.get('max_target_contacts')} | {m.get('momentum_drift_rel', float('nan')):.1e} "
              f"| {m.get('wall_time_s', float('nan')):.0f} | {m['status']} |", flush=True)
    Path(args.out).mkdir(parents=True, exist_ok=True)
    (Path(args.out) / "summary.json").write_text(json.dumps(rows, indent=2))


if __name__ == "__main__":
    main()
