"""The orbit field's cost against a step, side by side in one process (issue #20: <= 5 % of a step).

    python tools/orbit_cost.py [CONFIG] [--seconds S]

Builds the scene with ``orbit.enabled``, runs it S simulated seconds (default 2), and times the orbit
component's before_step alone against the whole advance, interleaved in the same run."""
from __future__ import annotations

import argparse
import time
from pathlib import Path

from netsim.config_io import load_config
from netsim.sim.simulate import make_engine

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("config", nargs="?", default=str(ROOT / "configs/zenit.yaml"))
    ap.add_argument("--seconds", type=float, default=2.0)
    args = ap.parse_args()
    cfg = load_config(args.config, ["orbit.enabled=true", "output.progress=false"])
    _, engine, _ = make_engine(cfg)
    orbit = engine.parts.get("orbit")
    engine.advance(10)  # compile the kernels
    steps = int(round(args.seconds / cfg.sim.timestep))
    t0 = time.perf_counter()
    engine.advance(steps)
    whole = time.perf_counter() - t0
    t0 = time.perf_counter()
    saved = engine.data.qfrc_applied.copy()
    for _ in range(steps):
        orbit.before_step(engine)
    alone = time.perf_counter() - t0
    engine.data.qfrc_applied[:] = saved
    m = engine.model
    print(f"{cfg.name}: {len(orbit.point_bodies)} point bodies, {len(orbit.rigid_bodies)} rigid, {steps} steps of "
          f"{cfg.sim.timestep:g} s: step (with the orbit) {1e6 * whole / steps:.1f} us, orbit field "
          f"{1e6 * alone / steps:.2f} us = {100 * alone / whole:.2f} % of a step (nq {m.nq})")


if __name__ == "__main__":
    main()
