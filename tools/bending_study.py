"""Usage:

    python tools/bending_study.py --s1c runs/bending_s1c          # runs S1c twice, writes the figure
    python tools/bending_study.py --sweep runs/sweeps/bending_sensitivity   # RMSE table of a kept-log sweep
    python tools/bending_study.py ... [--img docs/img]            # where the figures go

The bending study of issue #18 (docs/models/bending.md#augmented-model): S1c with and without bending threads,
and the sensitivity of the difference to the mesh length and the braid model.

``--s1c``: S1c (configs/deploy_5m_fine.yaml at 5e-4 s) with the standard net and with solid-rod
threads; the figure (docs/img/bending_s1c.png) shows the mouth's outline from above and the net's
side view at six times, and the mouth area, height and diagonal over time; the position RMSE between
the two runs (netsim.metrics.compare) is printed as JSON; the two runs' folders stay under the given one.
``--sweep``: every point of configs/sweeps/bending_sensitivity.yaml against the standard run of the
same mesh (the sweep has no cross-point metric): max-over-nodes and mean position RMSE, as a Markdown
table and a figure (docs/img/bending_sensitivity.png).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
SNAP_TIMES = (0.5, 1.0, 1.5, 2.0, 2.5, 3.0)


def run_s1c(out: Path) -> dict:
    from netsim import simulate
    from netsim.config_io import load_config
    from netsim.log.reader import read_log

    logs = {}
    for model in ("none", "solid_rod"):
        cfg = load_config(
            ROOT / "configs/deploy_5m_fine.yaml", ["sim.timestep=5e-4", f"net.bending={model}", "output.progress=false"]
        )
        run = simulate(cfg, out / model, progress=False)
        assert run.result.status == "completed", run.result.message
        logs[model] = read_log(out / model / "run.mcap")
    return logs


def s1c_figure(logs: dict, path: Path) -> dict:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from netsim.metrics.compare import compare_runs
    from netsim.metrics.deployment import mouth_area, mouth_diagonal, net_height
    from netsim.net.topology import SquareNetTopology

    a, b = logs["none"], logs["solid_rod"]
    topo = SquareNetTopology(a.nodes_per_side)
    L = (topo.nodes_per_side - 1) * a.mesh_length
    fig = plt.figure(figsize=(13, 8), layout="constrained")
    grid = fig.add_gridspec(3, len(SNAP_TIMES))
    style = {"none": ("0.35", "standard (no bending)"), "solid_rod": ("tab:red", "solid-rod threads")}
    rim = np.r_[topo.perimeter, topo.perimeter[0]]
    for c, ts in enumerate(SNAP_TIMES):
        top, side = fig.add_subplot(grid[0, c]), fig.add_subplot(grid[1, c])
        for key, log in logs.items():
            k = int(np.argmin(np.abs(log.t - ts)))
            p = log.pos[k]
            color, label = style[key]
            top.plot(p[rim, 0], p[rim, 1], color=color, lw=1.4, label=label)
            side.plot(p[: topo.n_net_nodes, 0], p[: topo.n_net_nodes, 2], ".", color=color, ms=2)
            side.plot(p[topo.corner_mass_nodes, 0], p[topo.corner_mass_nodes, 2], "o", color=color, ms=4)
        top.set_title(f"t = {ts:.1f} s")
        top.set_aspect("equal")
        top.set_xlabel("x [m]")
        side.set_xlabel("x [m]")
        if c == 0:
            top.set_ylabel("mouth from above: y [m]")
            side.set_ylabel("side view: z [m]")
            top.legend(fontsize="x-small", loc="lower left")
    series = [
        ("mouth area / L²", lambda log: mouth_area(log.pos, topo) / L**2),
        ("net height [m]", lambda log: np.array([net_height(p, topo) for p in log.pos])),
        ("mouth diagonal [m]", lambda log: mouth_diagonal(log.pos, topo)),
    ]
    span = len(SNAP_TIMES) // 3
    for c, (label, fn) in enumerate(series):
        ax = fig.add_subplot(grid[2, c * span : (c + 1) * span])
        for key, log in logs.items():
            ax.plot(log.t, fn(log), color=style[key][0], lw=1.4, label=style[key][1])
        ax.set_xlabel("time [s]")
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    cmp = compare_runs(a, b)
    fig.suptitle(
        f"S1c (5 m net, l0 0.5 m, 5e-4 s): bending threads (solid rod) against the standard net; "
        f"position RMSE max over nodes {cmp['max_rmse_pos_m']:.3f} m"
    )
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    return cmp


def _braid(net: dict) -> str:
    """The sweep's braid label of a resolved config's ``net`` section."""
    if net["bending"] == "independent_fibres":
        return f"fibres {net['packing']:g}"
    return {"none": "none", "solid_rod": "solid rod", "given": "measured"}[net["bending"]]


def sweep_rmse(sweep_dir: Path) -> list[dict]:
    """Each kept-log point against the standard point of the same mesh length (read from the points'
    resolved configs, so the pairing needs nothing but the sweep's folder)."""
    import yaml

    from netsim.log.reader import read_log
    from netsim.metrics.compare import compare_runs

    runs = {}
    for folder in sorted((sweep_dir / "points").glob("*")):
        if not ((folder / "run.mcap").is_file() and (folder / "result.json").is_file()):
            continue
        net = yaml.safe_load((folder / "config.yaml").read_text())["net"]
        runs[(float(net["mesh_length"]), _braid(net))] = folder
    rows = []
    order = ["solid rod", "fibres 0.2", "fibres 0.3", "fibres 0.4", "measured"]
    for (mesh, braid), folder in sorted(
        runs.items(), key=lambda kv: (kv[0][0], order.index(kv[0][1]) if kv[0][1] in order else -1)
    ):
        base = runs.get((mesh, "none"))
        if base is None or braid == "none":
            continue
        c = compare_runs(read_log(base / "run.mcap"), read_log(folder / "run.mcap"))
        rows.append(
            {
                "mesh_length_m": mesh,
                "braid": braid,
                "max_rmse_pos_m": c["max_rmse_pos_m"],
                "mean_rmse_pos_m": c["mean_rmse_pos_m"],
            }
        )
    return rows


def sweep_outputs(rows: list[dict], figure: Path) -> str:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    lines = ["| l0 [m] | braid | max RMSE over nodes [m] | mean RMSE [m] |", "|---|---|---|---|"]
    lines += [
        f"| {r['mesh_length_m']:.2f} | {r['braid']} | {r['max_rmse_pos_m']:.4f} | {r['mean_rmse_pos_m']:.4f} |"
        for r in rows
    ]
    fig, ax = plt.subplots(figsize=(7, 4), layout="constrained")
    for braid in dict.fromkeys(r["braid"] for r in rows):
        sel = [r for r in rows if r["braid"] == braid]
        ax.plot([r["mesh_length_m"] for r in sel], [r["max_rmse_pos_m"] for r in sel], "o-", label=braid)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("mesh length l0 [m]")
    ax.set_ylabel("max position RMSE against no bending [m]")
    ax.set_title("S1c: what bending changes, by mesh length and braid model")
    ax.grid(True, alpha=0.3, which="both")
    ax.legend(fontsize="small")
    fig.savefig(figure, dpi=110)
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--s1c", type=Path, help="run S1c with and without bending into this folder")
    ap.add_argument("--sweep", type=Path, help="a kept-log run of configs/sweeps/bending_sensitivity.yaml")
    ap.add_argument("--img", type=Path, default=ROOT / "docs/img")
    args = ap.parse_args()
    if args.s1c:
        cmp = s1c_figure(run_s1c(args.s1c), args.img / "bending_s1c.png")
        print(json.dumps(cmp, indent=2))
    if args.sweep:
        print(sweep_outputs(sweep_rmse(args.sweep), args.img / "bending_sensitivity.png"))


if __name__ == "__main__":
    main()
