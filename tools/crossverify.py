"""Usage:

    python tools/crossverify.py [--config configs/deploy_5m_fine.yaml] [--out runs/crossverify]
                                [--timesteps 1e-3 5e-4 2e-4 1e-4 5e-5 2e-5 1e-5] [--laws implicit predictive]
                                [--tight-rtol 1e-10] [--loose-rtol 1e-7]
    python tools/crossverify.py --cable [--out runs/cable_deployment] [--quick] [--bending]

Cross-verification study (issue #3): MuJoCo against the independent reference integrator on S1c.

1. The reference at a tight tolerance (the yardstick) and at a looser one (what "converged" means).
2. MuJoCo at each timestep and thread law, compared with the tight reference at the common output
   times: max / mean over nodes of the per-node position RMSE, the same for velocities, A_max/L^2,
   effective period, wall time.
Prints a Markdown table; every run's log and metrics stay under --out, with summary.json (every run's
metrics and comparison).

``--cable``: the cable net against the lumped net on docs/models/cable_net.md#cable-model's verification
case (S1c, 5 m net, 0.5 m mesh, l_knot = 5 mm, 3 s, no bending; CABLE_CASES): position RMSE of the knots
and bullets against the lumped net run by the reference integrator, the mouth's largest area, how
straight the inner threads end (knot spacing / l0), and the section points' kinetic energy relative to
their knots (the threads' transverse waves). The source reports a max / mean RMSE of 0.12 / 0.084 m for
its cable net against its lumped net. ``--quick`` skips the 2e-5 s source-mass case (minutes). Prints a
Markdown table (docs/notes/cable_net.md quotes it); every run's folder stays under --out
(default runs/cable_deployment). ``--bending``: both nets with the braid's bending and its damper
(BENDING_CASES), against MuJoCo's lumped net at 2e-4 s (the reference engine has no bending).
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np

from netsim import load_config, read_log, simulate
from netsim.metrics.compare import compare_runs

#: the --cable study: the case, its common overrides, the converged solver the cable nets need
CABLE_CONFIG = "configs/deploy_5m_fine.yaml"
CABLE_BASE = ["net.knot_length=0.005", "output.period=0.01", "output.progress=false"]
CONVERGED = ["sim.solver=pgs", "sim.solver_tolerance=1e-10", "sim.solver_iterations=200"]
#: label, overrides; the cable nets need pgs or newton: cg does not converge on their light, stiff
#: sections within 200 iterations (the work-energy balance then fails by 4e-2)
CABLE_CASES = [
    ("lumped, reference engine (yardstick)", ["engine=reference"]),
    ("lumped, MuJoCo 1e-3 s", ["sim.timestep=1e-3"]),
    (
        "cable 2 sections, lumped chain, 5e-4 s",
        ["net.model=cable", "net.cable_sections=2", "sim.timestep=5e-4", *CONVERGED],
    ),
    (
        "cable 4 sections, lumped chain, 5e-4 s",
        ["net.model=cable", "net.cable_sections=4", "sim.timestep=5e-4", *CONVERGED],
    ),
    (
        "cable 4 sections, lumped chain, 2e-4 s",
        ["net.model=cable", "net.cable_sections=4", "sim.timestep=2e-4", *CONVERGED],
    ),
    (
        "cable 8 sections, lumped chain, 2e-4 s",
        ["net.model=cable", "net.cable_sections=8", "sim.timestep=2e-4", *CONVERGED],
    ),
    (
        "cable 4 sections, source mass, 2e-5 s",
        ["net.model=cable", "net.cable_sections=4", "net.cable_mass=source", "sim.timestep=2e-5", *CONVERGED],
    ),
]


#: --cable --bending: the same comparison with the braid's bending (net.bending given, EI 1.34e-6 N m^2) in
#: both nets: the lumped net's beams and the cable net's chain law, each with its damper at the net's
#: xi_b (and the cable net without it, to show what the damper does). The reference engine has no bending:
#: the yardstick is the lumped net on MuJoCo at 2e-4 s.
BENDING = ["net.bending=given"]
BENDING_CASES = [
    ("lumped, braid bending, MuJoCo 2e-4 s (yardstick)", ["sim.timestep=2e-4", *BENDING]),
    ("lumped, braid bending, MuJoCo 1e-3 s", ["sim.timestep=1e-3", *BENDING]),
    (
        "cable 4 sections, lumped chain, braid bending, damped, 5e-4 s",
        ["net.model=cable", "net.cable_sections=4", "sim.timestep=5e-4", *CONVERGED, *BENDING],
    ),
    (
        "cable 4 sections, lumped chain, braid bending, undamped, 5e-4 s",
        [
            "net.model=cable",
            "net.cable_sections=4",
            "sim.timestep=5e-4",
            *CONVERGED,
            *BENDING,
            "net.bending_damping_ratio=0",
        ],
    ),
    (
        "cable 4 sections, source mass, braid bending, damped, 2e-5 s",
        ["net.model=cable", "net.cable_sections=4", "net.cable_mass=source", "sim.timestep=2e-5", *CONVERGED, *BENDING],
    ),
]


def run(path: str, overrides: list[str], out: Path) -> tuple[dict, object]:
    o = simulate(load_config(path, overrides + ["output.progress=false"]), out, progress=False)
    return o.metrics, read_log(out / "run.mcap")


def row(label: str, metrics: dict, cmp: dict | None) -> str:
    if cmp is None:
        cells = ["—"] * 4
    else:
        cells = [
            f"{1000 * cmp['max_rmse_pos_m']:.2f}",
            f"{1000 * cmp['mean_rmse_pos_m']:.2f}",
            f"{cmp['max_rmse_vel_m_s']:.3f}",
            f"{cmp['mean_rmse_vel_m_s']:.3f}",
        ]
    status = "" if metrics["status"] == "completed" else f" ({metrics['status']})"
    return (
        f"| {label}{status} | " + " | ".join(cells) + f" | {metrics.get('mouth_area_max_ratio', float('nan')):.4f} "
        f"| {metrics.get('effective_period_s', float('nan')):.3f} | {metrics['wall_time_s']:.1f} |"
    )


def mujoco_study(args, out: Path) -> None:
    """The reference yardstick, the looser reference, then MuJoCo at each law and timestep."""
    results = {}
    print(
        "| run | max RMSE pos [mm] | mean RMSE pos [mm] | max RMSE vel [m/s] | mean RMSE vel [m/s] "
        "| A_max/L^2 | eff. period [s] | wall [s] |"
    )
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


def cable_study(out: Path, quick: bool, cases=CABLE_CASES, extra: list[str] | None = None) -> None:
    """The --cable table: every case of ``cases`` (the first is the yardstick) with ``extra`` overrides."""
    from netsim.metrics.deployment import mouth_area
    from netsim.net.topology import SquareNetTopology

    topo = SquareNetTopology(11)
    rows, yard = [], None
    for label, over in cases:
        if quick and "2e-5" in label:
            continue
        folder = out / "".join(ch if ch.isalnum() else "_" for ch in label)
        t0 = time.perf_counter()
        o = simulate(load_config(CABLE_CONFIG, CABLE_BASE + over + (extra or [])), folder, progress=False)
        wall = time.perf_counter() - t0
        log = read_log(folder / "run.mcap")
        m = o.metrics
        if yard is None:
            yard = log
        c = compare_runs(yard, log) if log is not yard else None
        inner = topo.links[~topo.is_corner_thread]
        p = log.pos[-1]
        spacing = np.linalg.norm(p[inner[:, 1]] - p[inner[:, 0]], axis=1) / 0.5
        area = mouth_area(log.pos, topo) / 25.0
        rows.append(
            (
                label,
                log.pos.shape[1],
                m["status"],
                float(area.max()),
                spacing.mean(),
                spacing.min(),
                transverse_energy(log, 3.0),
                c["max_rmse_pos_m"] if c else 0.0,
                c["mean_rmse_pos_m"] if c else 0.0,
                m.get("energy_balance_rel_error"),
                m.get("mechanical_energy_max_rise_rel"),
                wall,
            )
        )
    print(
        "| case | nodes | status | A_max / L² | knot spacing / l0 at 3 s, mean / min | section points' KE "
        "relative to their knots at 3 s [J] | RMSE vs the reference lumped net, max / mean [m] | balance / E0 | "
        "mechanical-energy rise / E0 | wall [s] |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(
            f"| {r[0]} | {r[1]} | {r[2]} | {r[3]:.3f} | {r[4]:.3f} / {r[5]:.3f} | {r[6]:.3f} | {r[7]:.3f} / {r[8]:.3f} "
            f"| {r[9]:.1e} | {r[10]:.1e} | {r[11]:.1f} |"
        )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--config", default="configs/deploy_5m_fine.yaml")
    ap.add_argument("--out", default=None, help="default runs/crossverify, with --cable runs/cable_deployment")
    ap.add_argument("--timesteps", nargs="+", default=["1e-3", "5e-4", "2e-4", "1e-4", "5e-5", "2e-5", "1e-5"])
    ap.add_argument("--laws", nargs="+", default=["implicit", "predictive"])
    ap.add_argument("--tight-rtol", default="1e-10")
    ap.add_argument("--loose-rtol", default="1e-7")
    ap.add_argument("--cable", action="store_true", help="the cable net against the lumped net (CABLE_CASES) instead")
    ap.add_argument("--quick", action="store_true", help="--cable: skip the 2e-5 s source-mass case (minutes)")
    ap.add_argument(
        "--bending",
        action="store_true",
        help="--cable: both nets with the braid's bending and its damper (BENDING_CASES; the yardstick is MuJoCo's lumped net)",
    )
    args = ap.parse_args()
    if args.cable:
        default_out = "runs/cable_deployment_bending" if args.bending else "runs/cable_deployment"
        cable_study(Path(args.out or default_out), args.quick, BENDING_CASES if args.bending else CABLE_CASES)
    else:
        mujoco_study(args, Path(args.out or "runs/crossverify"))


if __name__ == "__main__":
    main()
