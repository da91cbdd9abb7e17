"""Solver settings on S3 (the 533-node tethered net, D1, 30 s at 1e-3 s): cost against the energy
books and tensions, the S3 half of docs/solver_study.md (tools/solver_study.py does S1c).

    python tools/solver_study_s3.py [--out runs/solver_study_s3] [--duration 30]

Runs one setting at a time (the wall times are comparable only on an idle machine) and prints a
Markdown table: wall time, real-time factor, A_max/L^2, the largest rise of the energy books (less
motor work) over the run and over release intervals, the work-energy balance, the largest tether
tension and the momentum drift.
"""
from __future__ import annotations

import argparse
import os
from pathlib import Path

from netsim import load_config, simulate

SETTINGS = [("pgs", 1e-8, 200), ("pgs", 1e-10, 200), ("pgs", 1e-6, 200), ("newton", 1e-10, 20),
            ("newton", 1e-8, 20), ("cg", 1e-12, 200), ("cg", 1e-8, 200)]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default="runs/solver_study_s3")
    ap.add_argument("--duration", type=float, default=30.0)
    args = ap.parse_args()
    print(f"load average at the start: {open('/proc/loadavg').read().split()[:3]}, {os.cpu_count()} cores\n")
    print("| solver | tol | iter | wall [s] | real-time factor | A_max/L^2 | energy rise / E0 | rise at releases / E0 "
          "| work-energy balance | max tether tension [N] | momentum drift |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for solver, tol, it in SETTINGS:
        cfg = load_config("configs/deploy_tether_22m.yaml", [
            f"sim.solver={solver}", f"sim.solver_tolerance={tol}", f"sim.solver_iterations={it}",
            f"sim.duration={args.duration}", "output.progress=false"])
        m = simulate(cfg, Path(args.out) / f"{solver}_{tol:g}_{it}", progress=False).metrics
        print(f"| {solver} | {tol:g} | {it} | {m['wall_time_s']:.1f} | {args.duration / m['wall_time_s']:.2f} "
              f"| {m['mouth_area_max_ratio']:.3f} | {m['mechanical_energy_max_rise_rel']:.1e} "
              f"| {m['mechanical_energy_rise_at_releases_rel']:.1e} | {m['energy_balance_rel_error']:.1e} "
              f"| {m['max_tether_tension_N']:.2f} | {m['momentum_drift_rel']:.1e} |", flush=True)


if __name__ == "__main__":
    main()
