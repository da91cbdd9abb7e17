"""Usage:

    python tools/post_capture_report.py RUN_DIR

The post-capture report of a resumed run (issue #20, S12): the target's angular rate over time and its
decay time constant, the cords' tension peaks, the net's hold, the chaser's station error and its
propellant. Prints a Markdown table and the figure's path; writes the figure RUN_DIR/post_capture.png.
A run with a burn (S13) also gets the towing assessment (netsim.metrics.tow) as a second table and a
second figure, RUN_DIR/tow.png: the thrust and the line's tension against the rigid tow's share, the
chaser-target and net-target distances, the net's contacts with the target.

The decay time constant is the least-squares fit of ln |w(t)| = ln |w0| - t / tau over the run (a
constant rate gives tau = inf, printed as "none")."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from netsim.log.reader import read_log


def report(run: Path) -> tuple[str, dict]:
    log = read_log(run / "run.mcap")
    metrics = json.loads((run / "metrics.json").read_text())
    t = log.t
    w = np.linalg.norm(np.asarray(log.channel("target")["angular_velocity_rad_s"]), axis=1)
    slope = float(np.polyfit(t - t[0], np.log(np.maximum(w, 1e-300)), 1)[0])
    tau = -1.0 / slope if slope < 0 else float("inf")
    cords = log.instances("cord")
    peaks = {k: float(np.max(log.channel(k)["peak_tension_N"])) for k in cords}
    chaser = np.asarray(log.channel("chaser")["pose"])[:, :3]
    station_error = float(np.linalg.norm(chaser - chaser[0], axis=1).max())
    prop = log.channel("propulsion") if "propulsion" in log.parts else None
    out = {
        "resumed_at_s": float(t[0]),
        "end_s": float(t[-1]),
        "target_rate_start_deg_s": float(np.degrees(w[0])),
        "target_rate_end_deg_s": float(np.degrees(w[-1])),
        "target_rate_decay_time_constant_s": tau,
        "max_cord_peak_tension_N": max(peaks.values()) if peaks else float("nan"),
        "chaser_station_error_max_m": station_error,
        "chaser_delta_v_m_s": float(prop["delta_v_m_s"][-1] - prop["delta_v_m_s"][0]) if prop else 0.0,
        "propellant_kg": float(prop["propellant_kg"][-1] - prop["propellant_kg"][0]) if prop else 0.0,
        "enclosed_s": metrics.get("enclosed_duration_s"),
        "captured": metrics.get("captured"),
        "captured_com_in_hull": metrics.get("captured_com_in_hull"),
        "energy_balance_rel_error": metrics.get("energy_balance_rel_error"),
        "wall_time_s": metrics.get("wall_time_s"),
    }
    table = _table("quantity", out)
    _figure(run, t, w, log, cords)
    tow = {k: v for k, v in metrics.items() if k.startswith("tow_")}
    if tow:
        table += "\n" + _table("towing", tow)
        _tow_figure(run, log, tow)
    return table, out


def _table(header: str, values: dict) -> str:
    rows = "\n".join(f"| {k} | {f'{v:.4g}' if isinstance(v, float) else v} |" for k, v in values.items())
    return f"| {header} | value |\n|---|---|\n{rows}\n"


def _tow_figure(run: Path, log, tow: dict) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = log.t
    _, line = log.reeled_line()
    chaser = np.asarray(log.channel("chaser")["pose"])[:, :3]
    target = np.asarray(log.channel("target")["position_m"])
    from netsim.metrics.capture import net_centre_of_mass
    from netsim.replay.derived import mean_thrust_magnitude

    net = net_centre_of_mass(log)

    thrust = mean_thrust_magnitude(log)  # the pulses' mean over a control period
    fig, ax = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    ax[0].plot(t, thrust, color="0.5", lw=0.8, label="thrust (mean over a control period)")
    ax[0].plot(t, line["winch_tension_N"], lw=0.8, label="line tension at the winch")
    if tow.get("tow_line_tension_rigid_tow_N"):
        ax[0].hlines(
            tow["tow_line_tension_rigid_tow_N"],
            tow["tow_burn_start_s"],
            tow["tow_cut_off_s"],
            colors="k",
            linestyles="--",
            label="rigid tow's share",
        )
    ax[0].set_ylabel("force [N]")
    ax[0].legend(fontsize=7)
    ax[1].plot(t, np.linalg.norm(chaser - target, axis=1), label="chaser - target CoM")
    ax[1].plot(t, np.linalg.norm(net - target, axis=1), label="net CoM - target CoM")
    ax[1].set_ylabel("distance [m]")
    ax[1].legend(fontsize=7)
    ax[2].plot(t, log.channel("target")["target_contacts"], lw=0.7)
    ax[2].set_ylabel("net-target contacts")
    ax[2].set_xlabel("t [s]")
    for a in ax:
        a.axvspan(tow["tow_burn_start_s"], tow["tow_cut_off_s"], color="orange", alpha=0.12)
    fig.tight_layout()
    fig.savefig(run / "tow.png", dpi=110)


def _figure(run: Path, t, w, log, cords) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    ax[0].plot(t, np.degrees(w))
    ax[0].set_ylabel("target |w| [deg/s]")
    for k in cords:
        ax[1].plot(t, log.channel(k)["peak_tension_N"], lw=0.7, label=k)
    ax[1].set_ylabel("cord peak tension [N]")
    ax[1].legend(fontsize=7)
    chaser = np.asarray(log.channel("chaser")["pose"])[:, :3]
    target = np.asarray(log.channel("target")["position_m"])
    ax[2].plot(t, np.linalg.norm(chaser - target, axis=1))
    ax[2].set_ylabel("chaser-target distance [m]")
    ax[2].set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(run / "post_capture.png", dpi=110)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", type=Path, help="a run's folder (run.mcap, metrics.json)")
    args = ap.parse_args()
    table, out = report(args.run)
    print(table)
    print(f"figure: {args.run / 'post_capture.png'}")


if __name__ == "__main__":
    main()
