"""Speed of the reference integrator (netsim.reference) on the S1 deployments.

Prints: case, nodes, threads, simulated s, wall s, RHS evaluations, accepted steps, switching
events, plus the work-energy closure |KE - KE0 - W_thread| / KE0 at the end.

    python tools/reference_speed.py [--method DOP853] [--rtol 1e-9] [--case S1 --case S1c] [--scipy]
"""
from __future__ import annotations

import argparse
import time
from pathlib import Path

from netsim.config_io import load_config
from netsim.metrics.energy import kinetic_energy
from netsim.net import build_square_net
from netsim.reference import ReferenceEngine

ROOT = Path(__file__).resolve().parents[1]
CASES = {"S1": ("configs/deploy_5m.yaml", 6.0), "S1c": ("configs/deploy_5m_fine.yaml", 3.0)}


def run_case(name: str, method: str, rtol: float, atol: float, duration: float | None = None,
             compiled: bool = True) -> dict:
    path, t_end = CASES[name]
    t_end = duration or t_end
    net = build_square_net(load_config(ROOT / path))
    engine = ReferenceEngine(net, timestep=0.01, rtol=rtol, atol=atol, method=method, compiled=compiled)
    if compiled:
        ReferenceEngine(net, timestep=1e-4, rtol=rtol, atol=atol, method=method).advance(1)  # JIT warm-up
    ke0 = float(kinetic_energy(net.masses, net.velocities))
    wall0 = time.perf_counter()
    engine.advance(int(round(t_end / engine.timestep)))
    wall = time.perf_counter() - wall0
    ke = float(kinetic_energy(net.masses, engine.velocities()))
    return {"case": name, "nodes": net.n_nodes, "threads": net.n_threads, "sim_s": engine.time, "wall_s": wall,
            "rhs": engine.rhs_evaluations, "steps": engine.accepted_steps, "events": engine.switch_events,
            "balance": abs(ke - ke0 - engine.thread_work) / ke0, "problem": engine.problems() or ""}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--method", default="DOP853")
    ap.add_argument("--rtol", type=float, default=1e-9)
    ap.add_argument("--atol", type=float, default=1e-12)
    ap.add_argument("--case", action="append", choices=sorted(CASES))
    ap.add_argument("--duration", type=float, default=None, help="override the simulated time [s]")
    ap.add_argument("--scipy", action="store_true", help="also run scipy's DOP853 class (not compiled), side by side")
    a = ap.parse_args()
    print(f"method {a.method}, rtol {a.rtol:g}, atol {a.atol:g}")
    print(f"{'case':<5} {'stepper':<9} {'nodes':>5} {'threads':>7} {'sim s':>6} {'wall s':>8} {'RHS evals':>10} {'steps':>8} "
          f"{'events':>7} {'|dKE-W|/KE0':>12}")
    runs = [(name, compiled) for name in a.case or ["S1", "S1c"] for compiled in ((True, False) if a.scipy else (True,))]
    for name, compiled in runs:
        r = run_case(name, a.method, a.rtol, a.atol, a.duration, compiled=compiled and a.method == "DOP853")
        print(f"{r['case']:<5} {'compiled' if compiled else 'scipy':<9} {r['nodes']:>5} {r['threads']:>7} "
              f"{r['sim_s']:>6.2f} {r['wall_s']:>8.1f} {r['rhs']:>10} "
              f"{r['steps']:>8} {r['events']:>7} {r['balance']:>12.2e} {r['problem']}", flush=True)


if __name__ == "__main__":
    main()
