"""Screenshot of the Rerun viewer showing a netsim log, headless.

    python tools/screenshot.py RUN.mcap OUT.png [--time amax|SECONDS] [--size 1600x900] [--view all|3d]

Builds the replay (netsim.replay.rerun_replay) into a temporary .rrd, starts ``rerun --headless`` on
a free port, opens the file, puts the time cursor at ``--time`` (default: the time of maximum mouth
area) and saves a screenshot through ``rerun.experimental.ViewerClient``.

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


def _eye(log, d, t: float):
    """An orbital eye looking at the net at time t from above and aside, about 2 net sides away."""
    import numpy as np
    import rerun.blueprint as rrb

    i = int(np.argmin(np.abs(log.t - t)))
    target = log.pos[i].mean(axis=0)
    span = float(np.ptp(log.pos[i], axis=0).max()) or 1.0
    offset = np.array([0.9, -1.25, 0.75]) * 0.85 * span
    return rrb.EyeControls3D(kind=rrb.Eye3DKind.Orbital, position=target + offset, look_target=target,
                             eye_up=(0.0, 0.0, 1.0))


def screenshot(log_path: Path, out: Path, when: str = "amax", size: str = "1600x900", view: str = "all",
               timeout_s: float = 60.0) -> Path:
    """Write a PNG screenshot of the viewer at sim time ``when`` ("amax", or seconds)."""
    from rerun.experimental import ViewerClient

    import netsim
    from netsim.replay.derived import Derived
    from netsim.replay.rerun_replay import TIMELINE, build_recording

    log = netsim.read_log(log_path)
    d = Derived(log)
    t = float(log.t[d.i_max_area]) if when == "amax" and d.i_max_area is not None else \
        float(log.t[-1]) if when == "amax" else float(when)
    out = out.resolve()
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        rrd = Path(tmp) / "replay.rrd"
        replay = build_recording(log, save=rrd, collapse_panels=True, eye=_eye(log, d, t))
        port = _free_port()
        env = dict(os.environ, RERUN_ANALYTICS="0")
        env.setdefault("XDG_RUNTIME_DIR", tmp)
        viewer = subprocess.Popen([_rerun_exe(), "--headless", "--window-size", size, "--port", str(port),
                                   "--hide-welcome-screen"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                  env=env, text=True, start_new_session=True)
        # the venv's `rerun` is a launcher that starts the real binary as a child: end the whole
        # (new, ours only) process group afterwards
        try:
            client = None
            deadline = time.monotonic() + timeout_s
            while client is None:
                if viewer.poll() is not None:
                    log_text = viewer.stdout.read() if viewer.stdout else ""
                    hint = " (no Vulkan driver? apt-get install mesa-vulkan-drivers)" \
                        if "adapter" in log_text.lower() else ""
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
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("log", type=Path)
    p.add_argument("out", type=Path)
    p.add_argument("--time", default="amax", help="sim time [s] of the picture, or 'amax' (default)")
    p.add_argument("--size", default="1600x900", help="viewer size in logical points, e.g. 1600x900")
    p.add_argument("--view", choices=["all", "3d"], default="all", help="whole viewer, or the 3D view only")
    a = p.parse_args(argv)
    try:
        path = screenshot(a.log, a.out, a.time, a.size, a.view)
    except RuntimeError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
