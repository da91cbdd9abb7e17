"""Usage:

    python tools/snapshot.py RUN.mcap OUT.png [--times 0 amax 6] [--elev 25 --azim -60]

3D matplotlib pictures of the net (knots, corner masses, threads; a rigid target's mesh and the closing
cords where the log has them) at chosen times of a netsim log. Writes OUT.png and prints its path.
The fallback of tools/screenshot.py where the Rerun viewer cannot render (no Vulkan driver): pure
matplotlib (Agg), one 3D panel per time, with a common scale. ``amax`` is the time of the largest
mouth area.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def snapshot(
    log_path: Path, out: Path, times: list[str] | None = None, elev: float = 25.0, azim: float = -60.0, dpi: int = 120
) -> Path:
    from matplotlib.figure import Figure
    from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection

    import netsim
    from netsim.replay.derived import Derived

    log = netsim.read_log(log_path)
    d = Derived(log)
    times = times or ["0", "amax", str(float(log.t[-1]))]
    idx = [
        d.i_max_area if w == "amax" and d.i_max_area is not None else int(np.argmin(np.abs(log.t - float(w))))
        for w in times
    ]
    cm = d.is_corner_mass
    links = log.links
    corner_thread = cm[links].any(axis=1)
    # the same cube size around every picture (equal axes, centred on the net)
    half = 0.55 * max(float(np.ptp(log.pos[i], axis=0).max()) for i in idx) or 1.0
    fig = Figure(figsize=(4.2 * len(idx), 4.6), layout="constrained")
    for n, i in enumerate(idx):
        ax = fig.add_subplot(1, len(idx), n + 1, projection="3d")
        p = log.pos[i]
        centre = p.mean(axis=0)
        for mask, color, lw in ((~corner_thread, "0.35", 0.9), (corner_thread, "tab:orange", 1.2)):
            ax.add_collection3d(Line3DCollection(p[links[mask]], colors=color, linewidths=lw))
        tg = log.part("target") or {}
        if tg.get("kind") == "rigid":
            # the target's visual mesh in its logged pose (every 4th face is enough for a picture)
            from netsim.laws.quaternion import quat_to_matrices

            poses = log.channel("target")["pose"]
            pose = poses[min(i, len(poses) - 1)]
            R = quat_to_matrices(pose[None, 3:])[0]
            V = np.asarray(tg["mesh_vertices_m"]) @ R.T + pose[:3]
            F = np.asarray(tg["mesh_faces"])
            ax.add_collection3d(Poly3DCollection(V[F], facecolors=(0.6, 0.64, 0.72, 0.35), edgecolors="none"))
        for key in log.instances("cord"):  # closing cords through their rings
            points = log.channel(key)["points"]
            seg = points[min(i, len(points) - 1)]
            ax.plot(*seg.T, color="tab:red", lw=1.6)
        ax.scatter(*p[~cm].T, s=6, c="tab:blue", depthshade=False, label="knots")
        ax.scatter(*p[cm].T, s=28, c="tab:red", depthshade=False, label="corner masses")
        for k, c in enumerate(centre):
            getattr(ax, "set_" + "xyz"[k] + "lim")(c - half, c + half)
        ax.set_box_aspect((1, 1, 1))
        ax.view_init(elev=elev, azim=azim)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_zlabel("z [m]")
        label = f"t = {log.t[i]:.2f} s"
        if d.mouth_area is not None and d.net_side:
            label += f", A = {d.mouth_area[i] / d.net_side**2:.2f} L²"
            if i == d.i_max_area:
                label += " (max)"
        ax.set_title(label)
        if n == 0:
            ax.legend(loc="upper left", fontsize="small")
    name = log.metadata.get("scenario", "")
    if name:
        fig.suptitle(name)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=dpi)
    return out


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("log", type=Path)
    p.add_argument("out", type=Path)
    p.add_argument("--times", nargs="+", default=None, help="sim times [s] or 'amax' (default: 0 amax end)")
    p.add_argument("--elev", type=float, default=25.0)
    p.add_argument("--azim", type=float, default=-60.0)
    a = p.parse_args(argv)
    print(snapshot(a.log, a.out, a.times, a.elev, a.azim))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
