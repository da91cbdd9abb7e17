"""Cross-verification study (issue #3): MuJoCo against the independent reference integrator on S1c.

    python tools/crossverify.py [--config configs/deploy_5m_fine.yaml] [--out runs/crossverify]
                                [--timesteps 1e-3 5e-4 2e-4 1e-4 5e-5 2e-5 1e-5] [--laws implicit predictive]

1. The reference at a tight tolerance (the yardstick) and at a looser one (what "converged" means).
2. MuJoCo at each timestep and thread law, compared with the tight reference at the common output
   times: max / mean over nodes of the per-node position RMSE, the same for velocities, A_max/L^2,
   effective period, wall time.
Prints a Markdown table; every run's log and metrics stay under --out.
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

from netsim import load_config, read_log, simulate
from netsim.metrics.compare import compare_runs


def run(path: str, overrides: list[str], out: Path) -> tuple[dict, object]:
    o = simulate(load_config(path, overrides + ["output.progress=false"]), out, progress=False)
    return o.metrics, read_log(out / "run.mcap")


def row(label: str, metrics: dict, cmp: dict | None) -> str:
    if cmp is None:
        cells = ["—"] * 4
    else:
        cells = [f"{1000 * cmp['max_rmse_pos_m']:.2f}", f"{1000 * cmp['mean_rmse_pos_m']:.2f}",
                 f"{cmp['max_rmse_vel_m_s']:.3f}", f"{cmp['mean_rmse_vel_m_s']:.3f}"]
    status = "" if metrics["status"] == "completed" else f" ({metrics['status']})"
    return (f"| {label}{status} | " + " | ".join(cells) + f" | {metrics.get('mouth_area_max_ratio', float('nan')):.4f} "
            f"| {metrics.get('effective_period_s', float('nan')):.3f} | {metrics['wall_time_s']:.1f} |")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--config", default="configs/deploy_5m_fine.yaml")
    ap.add_argument("--out", default="runs/crossverify")
    ap.add_argument("--timesteps", nargs="+", default=["1e-3", "5e-4", "2e-4", "1e-4", "5e-5", "2e-5", "1e-5"])
    ap.add_argument("--laws", nargs="+", default=["implicit", "predictive"])
    ap.add_argument("--tight-rtol", default="1e-10")
    ap.add_argument("--loose-rtol", default="1e-7")
    args = ap.parse_args()
    out = Path(args.out)
    results = {}
    print("| run | max RMSE pos [mm] | mean RMSE pos [mm] | max RMSE vel [m/s] | mean RMSE vel [m/s] "
          "| A_max/L^2 | eff. period [s] | wall [s] |")
    print("|---|---|---|---|---|---|---|---|")
    ref_m, ref = run(args.config, ["engine=reference", f"reference.rtol={args.tight_rtol}"], out / "reference_tight")
    print(row(f"reference rtol {args.tight_rtol} (yardstick)", ref_m, None), flush=True)
    m, log = run(args.config, ["engine=reference", f"reference.rtol={args.loose_rtol}"], out / "reference_loose")
    c = compare_runs(log, ref)
    results["reference_loose"] = {**m, **c}
    print(row(f"reference rtol {args.loose_rtol}", m, c), flush=True)
    for law in args.laws:
        for h in args.timesteps:
            name = f"mujoco_{law}_{h}"
            m, log = run(args.config, [f"sim.thread_law={law}", f"sim.timestep={h}"], out / name)
            c = compare_runs(log, ref) if len(log.t) > 1 else None
            results[name] = {**m, **(c or {})}
            print(row(f"MuJoCo {law}, h = {h} s", m, c), flush=True)
    (out / "summary.json").write_text(json.dumps(results, indent=2))


if __name__ == "__main__":
    main()
