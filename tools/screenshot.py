"""Usage:

    python tools/screenshot.py RUN.mcap OUT.png [--time amax|SECONDS] [--size 1600x900] [--view all|3d]
                               [--eye-dir X Y Z] [--eye-scale S]

Screenshot of the Rerun viewer showing a netsim log, headless: writes OUT.png and prints its path.

Builds the replay (netsim.replay.rerun_replay) into a temporary .rrd, starts ``rerun --headless`` on
a free port, opens the file, puts the time cursor at ``--time`` (default: the time of maximum mouth
area) and saves a screenshot through ``rerun.experimental.ViewerClient``. The 3D eye frames the net,
and in a tethered run the tether and the chaser too.

Needs a Vulkan driver; on Debian without a GPU: ``apt-get install mesa-vulkan-drivers`` (lavapipe,
software rendering, a few seconds per picture). Without one the viewer exits with "No graphics
adapter was found" and this script says so (exit 2). ``tools/snapshot.py`` draws a matplotlib
picture instead where no Vulkan driver can be installed.
"""

from __future__ import annotations

import argparse
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _rerun_exe() -> str:
    exe = Path(sys.executable).with_name("rerun")
    found = str(exe) if exe.is_file() else shutil.which("rerun")
    if not found:
        raise SystemExit("error: the `rerun` CLI (rerun-sdk) is not on PATH")
    return found


def _stop_group(proc: subprocess.Popen) -> None:
    for sig in (signal.SIGTERM, signal.SIGKILL):
        try:
            os.killpg(proc.pid, sig)
        except ProcessLookupError:
            return
        try:
            proc.wait(timeout=10)
            time.sleep(0.2)
        except subprocess.TimeoutExpired:
            continue
        try:  # children of the launcher may outlive it for a moment
            os.killpg(proc.pid, 0)
        except ProcessLookupError:
            return


# the eye's offset from the target is direction x scale x scene size: above and aside
EYE_DIRECTION = (0.9, -1.25, 0.75)
EYE_SCALE = 0.85
# a tethered scene is tall (chaser far above the net): a little lower and farther, so all of it fits
TETHER_EYE_DIRECTION = (0.9, -1.25, 0.6)
TETHER_EYE_SCALE = 1.1


def scene_points(log, d, i: int):
    """Points the picture must show at sample i: the net, and with a tether its polyline and the
    chaser cube's corners (extent of its bounding sphere)."""
    import numpy as np

    pts = [log.pos[i]]
    if d.has_tether:
        j = int(np.argmin(np.abs(d.tether_t - log.t[i])))
        line = log.reeled_line()[1]
        pts.append(np.asarray(line["shape"][j]).reshape(-1, 3))
        c = log.channel("chaser")["pose"][j, :3]
        r = 0.5 * np.sqrt(3.0) * d.chaser_side
        pts.append(c + r * np.array([[1, 1, 1], [-1, -1, -1]], dtype=float))
    return np.concatenate(pts)


def _eye(log, d, t: float, direction=None, scale: float | None = None):
    """An orbital eye looking at the middle of the scene (net; with a tether, the box around net,
    tether and chaser) at time t from above and aside, ``scale`` x |direction| scene sizes away
    (defaults per scene kind above)."""
    import numpy as np
    import rerun.blueprint as rrb

    if direction is None:
        direction = TETHER_EYE_DIRECTION if d.has_tether else EYE_DIRECTION
    if scale is None:
        scale = TETHER_EYE_SCALE if d.has_tether else EYE_SCALE

    i = int(np.argmin(np.abs(log.t - t)))
    pts = scene_points(log, d, i)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    target = 0.5 * (lo + hi) if d.has_tether else log.pos[i].mean(axis=0)
    span = float((hi - lo).max()) or 1.0
    offset = np.asarray(direction, dtype=float) * scale * span
    return rrb.EyeControls3D(
        kind=rrb.Eye3DKind.Orbital, position=target + offset, look_target=target, eye_up=(0.0, 0.0, 1.0)
    )


def screenshot(
    log_path: Path,
    out: Path,
    when: str = "amax",
    size: str = "1600x900",
    view: str = "all",
    timeout_s: float = 60.0,
    eye_direction=None,
    eye_scale: float | None = None,
) -> Path:
    """Write a PNG screenshot of the viewer at sim time ``when`` ("amax", or seconds)."""
    from rerun.experimental import ViewerClient

    import netsim
    from netsim.replay.derived import Derived
    from netsim.replay.rerun_replay import TIMELINE, build_recording

    log = netsim.read_log(log_path)
    d = Derived(log)
    t = (
        float(log.t[d.i_max_area])
        if when == "amax" and d.i_max_area is not None
        else float(log.t[-1])
        if when == "amax"
        else float(when)
    )
    out = out.resolve()
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        rrd = Path(tmp) / "replay.rrd"
        replay = build_recording(log, save=rrd, collapse_panels=True, eye=_eye(log, d, t, eye_direction, eye_scale))
        port = _free_port()
        env = dict(os.environ, RERUN_ANALYTICS="0")
        env.setdefault("XDG_RUNTIME_DIR", tmp)
        viewer = subprocess.Popen(
            [_rerun_exe(), "--headless", "--window-size", size, "--port", str(port), "--hide-welcome-screen"],
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            env=env,
            text=True,
            start_new_session=True,
        )
        # the venv's `rerun` is a launcher that starts the real binary as a child: end the whole
        # (new, ours only) process group afterwards
        try:
            client = None
            deadline = time.monotonic() + timeout_s
            while client is None:
                if viewer.poll() is not None:
                    log_text = viewer.stdout.read() if viewer.stdout else ""
                    hint = (
                        " (no Vulkan driver? apt-get install mesa-vulkan-drivers)"
                        if "adapter" in log_text.lower()
                        else ""
                    )
                    raise RuntimeError(f"the headless viewer exited{hint}:\n{log_text[-2000:]}")
                try:
                    client = ViewerClient.connect(f"rerun+http://127.0.0.1:{port}/proxy")
                    client.get_state()
                except Exception:  # noqa: BLE001 - not listening yet
                    client = None
                    if time.monotonic() > deadline:
                        raise
                    time.sleep(0.3)
            client.open(str(rrd))
            client.set_time(TIMELINE, duration=t, play_state="paused")
            # the headless viewer paints on request only: a first picture, then a pause, lets the
            # chunks load and the start-up notification fade before the real one
            client.save_screenshot(str(out), view_id=None)
            time.sleep(4.0)
            client.set_time(TIMELINE, duration=t, play_state="paused")
            client.save_screenshot(str(out), view_id=replay.spatial_view_id if view == "3d" else None)
        finally:
            _stop_group(viewer)
    if not out.is_file():
        raise RuntimeError(f"the viewer did not write {out}")
    return out


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("log", type=Path)
    p.add_argument("out", type=Path)
    p.add_argument("--time", default="amax", help="sim time [s] of the picture, or 'amax' (default)")
    p.add_argument("--size", default="1600x900", help="viewer size in logical points, e.g. 1600x900")
    p.add_argument("--view", choices=["all", "3d"], default="all", help="whole viewer, or the 3D view only")
    p.add_argument(
        "--eye-dir",
        type=float,
        nargs=3,
        default=None,
        metavar=("X", "Y", "Z"),
        help=f"direction from the scene's middle to the eye (default {EYE_DIRECTION}, "
        f"with a tether {TETHER_EYE_DIRECTION})",
    )
    p.add_argument(
        "--eye-scale",
        type=float,
        default=None,
        help=f"eye distance per scene size along --eye-dir (default {EYE_SCALE}, with a tether {TETHER_EYE_SCALE})",
    )
    a = p.parse_args(argv)
    try:
        path = screenshot(a.log, a.out, a.time, a.size, a.view, eye_direction=a.eye_dir, eye_scale=a.eye_scale)
    except RuntimeError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
