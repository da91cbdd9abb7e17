"""S3 results table (issue #4): the 22 m net with chaser, tether and winch under controls D1-D6 and
without a tether.

    python tools/s3_table.py [--out runs/s3] [--duration 30] [--timestep 2e-4] [--workers 2]

Each run is `netsim run configs/deploy_tether_22m.yaml --set winch.control=Dk` (or
`--set tether.enabled=false`), at the config's timestep or --timestep; logs and metrics stay under
--out. Prints a Markdown table with the energy books of each run (largest rise of chaser + drum +
tether + net mechanical energy less the motor's work, as a fraction of E0) and the motor's work.
--workers runs that many at once (wall times are then measured with the cores shared).
"""
from __future__ import annotations

import argparse
import json
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from netsim import load_config, read_log, simulate
from netsim.sim.simulate import metrics_from_log

CONTROLS = [("no tether", ["tether.enabled=false"])] + [(f"D{k}", [f"winch.control=D{k}"]) for k in range(1, 7)]


def _run(job):
    cfg_overrides, out = job
    cfg = load_config("configs/deploy_tether_22m.yaml", cfg_overrides)
    return simulate(cfg, out, progress=False).metrics


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default="runs/s3")
    ap.add_argument("--duration", type=float, default=30.0)
    ap.add_argument("--timestep", type=float, default=None)
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--only", nargs="*", default=None)
    ap.add_argument("--from-logs", action="store_true", help="tabulate existing logs under --out instead of running")
    args = ap.parse_args()
    common = [f"sim.duration={args.duration}", "output.progress=false"]
    if args.timestep:
        common.append(f"sim.timestep={args.timestep}")
    jobs = [(name, overrides + common, Path(args.out) / name.replace(" ", "_")) for name, overrides in CONTROLS
            if not args.only or name in args.only]
    if not args.from_logs:
        with ProcessPoolExecutor(args.workers) as pool:
            list(pool.map(_run, [(o, out) for _, o, out in jobs]))
    rows = {}
    print("| control | A_max/L^2 | effective period [s] | distance travelled [m] | max tether tension [N] "
          "| max after t_w [N] | tether paid out [m] | momentum drift | energy rise / E0 | rise at releases / E0 "
          "| motor work [J] | wall [s] | status |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for name, overrides, out in jobs:
        cfg = load_config("configs/deploy_tether_22m.yaml", overrides)
        m = json.loads((out / "metrics.json").read_text())
        if args.from_logs:  # the metrics as netsim defines them now, from the logged states
            m.update(metrics_from_log(read_log(out / "run.mcap")))
        rows[name] = m
        tt = f"{m['max_tether_tension_N']:.1f}" if "max_tether_tension_N" in m else "—"
        after = "—"
        if cfg.tether.enabled:  # D1-D5 share the free-spooling phase; what the control changes comes after t_w
            log = read_log(out / "run.mcap")
            late = log.t[: len(log.tether["tether_max_tension_N"])] >= cfg.winch.switch_time
            after = f"{log.tether['tether_max_tension_N'][late].max():.1f}" if late.any() else "—"
            m["max_tether_tension_after_switch_N"] = float(after) if after != "—" else None
        paid = f"{m['tether_length_final_m']:.1f}" if "tether_length_final_m" in m else "—"
        rise = m.get("mechanical_energy_max_rise_rel", float("nan"))
        at_rel = f"{m['mechanical_energy_rise_at_releases_rel']:.1e}" if "mechanical_energy_rise_at_releases_rel" in m else "—"
        motor = f"{m['motor_work_J']:.2f}" if "motor_work_J" in m else "—"
        print(f"| {name} | {m.get('mouth_area_max_ratio', float('nan')):.3f} | {m.get('effective_period_s', float('nan')):.2f} "
              f"| {m.get('distance_travelled_m', float('nan')):.2f} | {tt} | {after} | {paid} | {m.get('momentum_drift_rel', float('nan')):.1e} "
              f"| {rise:.1e} | {at_rel} | {motor} | {m['wall_time_s']:.0f} | {m['status']} |", flush=True)
    Path(args.out).mkdir(parents=True, exist_ok=True)
    (Path(args.out) / "summary.json").write_text(json.dumps(rows, indent=2))


if __name__ == "__main__":
    main()
