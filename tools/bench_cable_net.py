"""The cable net's cost beside the lumped net's on the same scenario, one run after the other (issue #19).

    python tools/bench_cable_net.py                      # S9b and S9: lumped, then the cable-net variants
    python tools/bench_cable_net.py --cases s9b          # one scenario
    python tools/bench_cable_net.py --variants cable_net_fast

Each run is a whole `netsim run` in its own process under `/usr/bin/time -v` (peak resident memory), into a
temporary folder; the run's own wall time is its metrics' `wall_time_s` (the stepping, the log and the metrics;
the process's time adds the import and the scene build). Run it on an idle machine: the table is only as good as
the other cores are quiet. Prints Markdown (paste it into BENCHMARKS.md).
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

CASES = {"s9b": "configs/solar_panel.yaml", "s9": "configs/envisat.yaml"}


def _run(config: str, variants: list[str], out: Path) -> dict:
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
    return {"wall": float(metrics["wall_time_s"]), "process": process_s, "rss_gb": rss_kb / 1e6,
            "rise": float(metrics.get("mechanical_energy_max_rise_rel", float("nan")))}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", default="s9b,s9", help="comma-separated: " + ", ".join(CASES))
    ap.add_argument("--variants", default="cable_net,cable_net_fast", help="the cable-net variants, comma-separated")
    args = ap.parse_args()
    from netsim.config_io import load_config
    from netsim.net.model import build_square_net

    variants = [v for v in args.variants.split(",") if v]
    print(f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}, "
          f"{time.strftime('%Y-%m-%d')}\n")
    print("| scenario | net | nodes | step [s] | simulated [s] | run wall [s] | process wall [s] | wall / lumped "
          "| real-time factor | peak RSS [GB] | rise / E0 |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for case in [c for c in args.cases.split(",") if c]:
            config = CASES[case]
            lumped = None
            for v in [None] + variants:
                cfg = load_config(config, [], [v] if v else [])
                r = _run(config, [v] if v else [], Path(tmp) / f"{case}_{v or 'lumped'}")
                lumped = lumped or r["wall"]
                n = build_square_net(cfg).n_nodes  # knots, corner masses and a cable net's section points
                print(f"| {case} | {v or 'lumped'} | {n} | {cfg.sim.timestep:g} | {cfg.sim.duration:g} | {r['wall']:.1f} "
                      f"| {r['process']:.1f} | {r['wall'] / lumped:.2f} | {cfg.sim.duration / r['wall']:.3f}x "
                      f"| {r['rss_gb']:.2f} | {r['rise']:.1e} |", flush=True)


if __name__ == "__main__":
    main()
