"""S4 capture study (scenarios.md S4): every normal-force model with and without friction on the
reference engine, and MuJoCo's linear contact with and without friction; a markdown table of the
event times, contact counts, forces on nodes 15 and 9 and integration time per model, and a figure.

    python tools/capture_study.py [--out runs/capture_study] [--jobs 2] [--only NAME ...] [--from-logs]
"""
from __future__ import annotations

import argparse
import json
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / "configs" / "capture_cylinder.yaml"
MODELS = ("kelvin_voigt", "hunt_crossley", "herbert_mcwhannell", "lee_wang", "lankarani_nikravesh", "zhang_sharf")


def cases() -> list[tuple[str, list[str]]]:
    out = []
    for friction in ("bristle", "none"):
        for model in MODELS:
            out.append((f"reference_{model}_{friction}",
                        ["engine=reference", f"contact.normal_model={model}", f"contact.friction={friction}"]))
    for friction in ("bristle", "none"):
        out.append((f"mujoco_kelvin_voigt_{'coulomb' if friction != 'none' else 'none'}",
                    ["engine=mujoco", "contact.normal_model=kelvin_voigt", f"contact.friction={friction}"]))
    return out


def run_case(args) -> tuple[str, dict]:
    name, overrides, out_root = args
    from netsim.config import load_config
    from netsim.sim.simulate import simulate

    cfg = load_config(CONFIG, overrides + [f"name={name}"])
    res = simulate(cfg, Path(out_root) / name, progress=False)
    return name, res.metrics


def fmt(v, f="{:.2f}"):
    return "—" if v is None else f.format(v)


def table(results: dict[str, dict]) -> str:
    rows = ["| engine | normal model | friction | first contact [s] | closure [s] | re-opening [s] | max contacts "
            "| node 15 max F_n / F_t [N] | node 9 max F_n / F_t [N] | energy balance (rel) | wall [s] |",
            "|---|---|---|---|---|---|---|---|---|---|---|"]
    for name, _ in cases():
        m = results.get(name)
        if m is None:
            continue
        engine, rest = name.split("_", 1)
        model, friction = rest.rsplit("_", 1)
        if m.get("status") != "completed":
            rows.append(f"| {engine} | {model} | {friction} | {m.get('status')}: {m.get('message', '')} |||||||||")
            continue
        rows.append(
            f"| {engine} | {model} | {friction} | {fmt(m['first_contact_s'])} | {fmt(m['closure_s'])} | "
            f"{fmt(m['reopening_s'])} | {m['max_target_contacts']} | "
            f"{m['node_15_max_normal_force_N']:.1f} / {m['node_15_max_friction_force_N']:.2f} | "
            f"{m['node_9_max_normal_force_N']:.1f} / {m['node_9_max_friction_force_N']:.2f} | "
            f"{m['energy_balance_rel_error']:.1e} | {m['wall_time_s']:.0f} |")
    return "\n".join(rows)


def figure(out_root: Path, names: list[str], path: Path) -> None:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    from netsim.log.reader import read_log

    fig = Figure(figsize=(11, 8))
    axes = fig.subplots(3, 1, sharex=True)
    for name in names:
        p = out_root / name / "run.mcap"
        if not p.exists():
            continue
        log = read_log(p)
        c = log.contact
        label = name.replace("reference_", "ref ").replace("mujoco_", "MuJoCo ")
        axes[0].plot(c["t"], c["target_contacts"], lw=0.8, label=label)
        axes[1].plot(c["t"], c["normal_force_N"][:, 14], lw=0.8, label=label)
        axes[2].plot(c["t"], c["normal_force_N"][:, 8], lw=0.8, label=label)
    axes[0].set_ylabel("node-target contacts")
    axes[1].set_ylabel("node 15 F_n [N]")
    axes[2].set_ylabel("node 9 F_n [N]")
    axes[2].set_xlabel("t [s]")
    axes[0].legend(fontsize=6, ncol=2)
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.suptitle("S4: net on a fixed cylinder (R 1 m, H 2 m), sampled every 0.01 s")
    FigureCanvasAgg(fig)
    fig.savefig(path, dpi=110)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=str(ROOT / "runs" / "capture_study"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--only", nargs="*", default=None)
    ap.add_argument("--from-logs", action="store_true", help="only rebuild the table from metrics.json files")
    a = ap.parse_args()
    out_root = Path(a.out)
    todo = [(n, o, str(out_root)) for n, o in cases() if a.only is None or n in a.only]
    if not a.from_logs:
        with ProcessPoolExecutor(a.jobs) as ex:
            for name, metrics in ex.map(run_case, todo):
                print(f"{name}: {metrics.get('status')} {metrics.get('wall_time_s', 0):.0f} s", flush=True)
    results = {}
    for name, _ in cases():
        f = out_root / name / "metrics.json"
        if f.exists():
            results[name] = json.loads(f.read_text())
    text = table(results)
    (out_root / "table.md").write_text(text + "\n")
    print(text)
    figure(out_root, [n for n, _ in cases() if n.endswith(("_bristle", "_coulomb"))], out_root / "s4_contacts.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
