"""The cable net against the lumped net on model.md §7's verification case (S1c, 5 m net, 0.5 m mesh,
l_knot = 5 mm, 3 s, no bending): position RMSE of the knots and bullets against the lumped net run by the
reference integrator, the mouth's largest area, how straight the inner threads end (knot spacing / l0),
and the section points' kinetic energy relative to their knots (the threads' transverse waves).

    python tools/cable_deployment.py [--out runs/cable_deployment] [--quick]

The source reports a max / mean RMSE of 0.12 / 0.084 m for its cable net against its lumped net.
Writes a Markdown table to stdout (docs/cable_net.md quotes it)."""
from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from netsim import simulate
from netsim.config_io import load_config
from netsim.log.reader import read_log
from netsim.metrics.compare import compare_runs
from netsim.metrics.deployment import mouth_area
from netsim.net.topology import SquareNetTopology

CASE = "configs/deploy_5m_fine.yaml"
BASE = ["net.knot_length=0.005", "output.period=0.01", "output.progress=false"]
CONVERGED = ["sim.solver=pgs", "sim.solver_tolerance=1e-10", "sim.solver_iterations=200"]
#: label, overrides; the cable nets need pgs or newton: cg does not converge on their light, stiff
#: sections within 200 iterations (the work-energy balance then fails by 4e-2)
CASES = [
    ("lumped, reference engine (yardstick)", ["engine=reference"]),
    ("lumped, MuJoCo 1e-3 s", ["sim.timestep=1e-3"]),
    ("cable 2 sections, lumped chain, 5e-4 s", ["net.model=cable", "net.cable_sections=2", "sim.timestep=5e-4", *CONVERGED]),
    ("cable 4 sections, lumped chain, 5e-4 s", ["net.model=cable", "net.cable_sections=4", "sim.timestep=5e-4", *CONVERGED]),
    ("cable 4 sections, lumped chain, 2e-4 s", ["net.model=cable", "net.cable_sections=4", "sim.timestep=2e-4", *CONVERGED]),
    ("cable 8 sections, lumped chain, 2e-4 s", ["net.model=cable", "net.cable_sections=8", "sim.timestep=2e-4", *CONVERGED]),
    ("cable 4 sections, source mass, 2e-5 s", ["net.model=cable", "net.cable_sections=4", "net.cable_mass=source",
                                               "sim.timestep=2e-5", *CONVERGED]),
]


def transverse_energy(log, t: float) -> float:
    """The section points' kinetic energy relative to the velocity interpolated between their thread's
    two nodes [J] at time t (0 for a lumped net)."""
    n = int(log.topology.get("sections_per_thread", 1))
    if n < 2:
        return 0.0
    k = min(int(np.searchsorted(log.t, t)), len(log.t) - 1)
    v, m = log.vel[k], log.masses
    chains = log.links.reshape(-1, n, 2)
    ends = chains[:, 0, 0], chains[:, -1, 1]
    frac = (np.arange(1, n) / n)[None, :, None]
    interp = (1 - frac) * v[ends[0]][:, None, :] + frac * v[ends[1]][:, None, :]
    points = chains[:, 1:, 0]  # each section point, thread after thread
    rel = v[points] - interp
    return float(0.5 * np.sum(m[points] * np.sum(rel**2, axis=-1)))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path("runs/cable_deployment"))
    ap.add_argument("--quick", action="store_true", help="skip the 2e-5 s source-mass case (minutes)")
    args = ap.parse_args()
    topo = SquareNetTopology(11)
    rows, yard = [], None
    for label, over in CASES:
        if args.quick and "2e-5" in label:
            continue
        folder = args.out / "".join(ch if ch.isalnum() else "_" for ch in label)
        t0 = time.perf_counter()
        out = simulate(load_config(CASE, BASE + over), folder, progress=False)
        wall = time.perf_counter() - t0
        log = read_log(folder / "run.mcap")
        m = out.metrics
        if yard is None:
            yard = log
        c = compare_runs(yard, log) if log is not yard else None
        inner = topo.links[~topo.is_corner_thread]
        p = log.pos[-1]
        spacing = np.linalg.norm(p[inner[:, 1]] - p[inner[:, 0]], axis=1) / 0.5
        area = mouth_area(log.pos, topo) / 25.0
        rows.append((label, log.pos.shape[1], m["status"], float(area.max()), spacing.mean(), spacing.min(),
                     transverse_energy(log, 3.0), c["max_rmse_pos_m"] if c else 0.0, c["mean_rmse_pos_m"] if c else 0.0,
                     m.get("energy_balance_rel_error"), m.get("mechanical_energy_max_rise_rel"), wall))
    print("| case | nodes | status | A_max / L² | knot spacing / l0 at 3 s, mean / min | section points' KE "
          "relative to their knots at 3 s [J] | RMSE vs the reference lumped net, max / mean [m] | balance / E0 | "
          "mechanical-energy rise / E0 | wall [s] |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r[0]} | {r[1]} | {r[2]} | {r[3]:.3f} | {r[4]:.3f} / {r[5]:.3f} | {r[6]:.3f} | {r[7]:.3f} / {r[8]:.3f} "
              f"| {r[9]:.1e} | {r[10]:.1e} | {r[11]:.1f} |")


if __name__ == "__main__":
    main()
