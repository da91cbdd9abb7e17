"""Checkpoint and resume (netsim.sim.checkpoint): a run split in two equals the unsplit run bit for bit."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from netsim.config import ConfigError
from netsim.config_io import load_config
from netsim.log.reader import read_log
from netsim.sim.checkpoint import CHECKPOINT_DIR, CheckpointError, checkpoint_name
from netsim.sim.simulate import simulate

ROOT = Path(__file__).resolve().parents[1]
BASE = ROOT / "configs/deploy_tether_22m.yaml"
# a 6 m tethered net paying out at 2 m/s from t = 0 (D6: beads leave the spool), its four corner winches
# reeling the closing cords in from 0.3 s: every kind of run-time state is live at the split
SPLIT_RUN = [
    "net.nodes_per_side=7",
    "closing.kind=corner",
    "closing.activation=time",
    "closing.activation_time=0.3",
    "winch.control=D6",
    "sim.duration=1.0",
    "output.progress=false",
]


def _differences(a, b, k: int) -> list[str]:
    """The channels of log ``b`` that differ from log ``a``'s samples from index ``k`` on."""
    out = []
    assert set(a.parts) == set(b.parts), (sorted(a.parts), sorted(b.parts))
    for key in a.parts:
        ca, cb = a.channel(key), b.channel(key)
        for name in ca:
            xa, xb = list(ca[name])[k:], list(cb[name])
            if len(xa) != len(xb) or not all(
                np.array_equal(np.asarray(p), np.asarray(q), equal_nan=True) for p, q in zip(xa, xb)
            ):
                out.append(f"{key}.{name}")
    return out


def test_a_run_split_at_t_equals_the_unsplit_run_bit_for_bit(tmp_path):
    """Every logged channel of every component (net, tether beads, chaser winch, corner winches, cords, books)
    of the resumed half equals the unsplit run's from the split on, exactly."""
    whole = simulate(load_config(BASE, SPLIT_RUN + ["output.checkpoints=[0.5]"]), tmp_path / "whole")
    assert whole.result.status == "completed", whole.result.message
    assert (tmp_path / "whole" / CHECKPOINT_DIR / checkpoint_name(0.5)).is_file()
    assert (tmp_path / "whole" / CHECKPOINT_DIR / checkpoint_name(1.0)).is_file(), "no checkpoint at the end"
    half = simulate(load_config(BASE, SPLIT_RUN), tmp_path / "half", resume_from=f"{tmp_path / 'whole'}@0.5")
    assert half.result.status == "completed", half.result.message
    a, b = read_log(tmp_path / "whole/run.mcap"), read_log(tmp_path / "half/run.mcap")
    k = int(np.searchsorted(a.t, 0.5 - 1e-9))
    assert b.t[0] == a.t[k] and len(b.t) == len(a.t) - k, (b.t[0], a.t[k], len(b.t), len(a.t) - k)
    assert len(a.parts) >= 10, sorted(a.parts)  # net, chaser, winch, tether, 4 corner winches, 4 cords, ...
    diff = _differences(a, b, k)
    assert not diff, f"{len(diff)} channels differ after the resume: {diff[:6]}"
    assert half.metrics["resumed_at_s"] == pytest.approx(0.5)


def test_a_resumed_run_refuses_a_config_that_changes_the_state(tmp_path):
    """Only the duration, the output and the names may change: anything else is a one-line error naming it."""
    simulate(load_config(BASE, SPLIT_RUN + ["sim.duration=0.2"]), tmp_path / "a")
    with pytest.raises(ConfigError, match="winch.mass"):
        simulate(load_config(BASE, SPLIT_RUN + ["winch.mass=0.2"]), tmp_path / "b", resume_from=tmp_path / "a")
    with pytest.raises(CheckpointError, match="no checkpoint at t = 0.1 s"):
        simulate(load_config(BASE, SPLIT_RUN), tmp_path / "b", resume_from=f"{tmp_path / 'a'}@0.1")
    with pytest.raises(ConfigError, match="sim.duration"):
        simulate(load_config(BASE, SPLIT_RUN + ["sim.duration=0.1"]), tmp_path / "b", resume_from=tmp_path / "a")


def test_a_resume_takes_the_predictive_laws_reach_and_retries_from_its_own_config(tmp_path):
    """The reach and the retries choose each step's rows, not the model's structure: a resumed run may change
    them (RESUMABLE_CHANGES), and the restore must not put the checkpoint's values back over the new ones
    (the net component's, its predictor's and the engine's copies, netsim.sim.checkpoint.kept_on_restore)."""
    from netsim.sim import checkpoint as ckpt_io
    from netsim.sim.simulate import make_engine

    first = simulate(load_config(BASE, SPLIT_RUN + ["sim.duration=0.2"]), tmp_path / "a")
    assert first.result.status == "completed", first.result.message
    law = ["sim.thread_reach_speed=1.5", "sim.thread_retries=2", "sim.thread_retry_energy=1e-6"]
    _, engine, _ = make_engine(load_config(BASE, SPLIT_RUN + law))
    saved = ckpt_io.load(ckpt_io.find(tmp_path / "a"))
    assert saved["engine"]["max_retries"] == 0  # the checkpoint's run had neither
    ckpt_io.restore(engine, saved)
    net = engine.parts.get("net")
    kept = {
        "net.reach_speed": net.reach_speed,
        "predictor.reach_speed": net._predictor.reach_speed,
        "net.retries": net.retries,
        "predictor.retries": net._predictor.retries,
        "predictor.retry_energy": net._predictor.retry_energy,
        "net.needs_mid_step": net.needs_mid_step,
        "engine.max_retries": engine.max_retries,
    }
    assert kept == {
        "net.reach_speed": 1.5,
        "predictor.reach_speed": 1.5,
        "net.retries": 2,
        "predictor.retries": 2,
        "predictor.retry_energy": 1e-6,
        "net.needs_mid_step": True,
        "engine.max_retries": 2,
    }, kept
    # the engine's hooks are the resumed scene's: the checkpoint's run had none to split the step or retry it
    assert len(engine._mid) == 1 and len(engine._retry) == 1, (engine._mid, engine._retry)
    resumed = simulate(
        load_config(BASE, SPLIT_RUN + ["sim.duration=0.4"] + law), tmp_path / "b", resume_from=tmp_path / "a"
    )
    assert resumed.result.status == "completed", resumed.result.message


def test_a_sigtermed_run_leaves_a_resumable_checkpoint(tmp_path):
    """SIGTERM stops a run at the end of its output interval with a checkpoint there and a readable log;
    resumed, it reaches the end with the unsplit run's final state."""
    args = [
        sys.executable,
        "-m",
        "netsim.cli",
        "run",
        str(BASE),
        "--out",
        str(tmp_path / "killed"),
        *[a for s in SPLIT_RUN + ["sim.duration=30"] for a in ("--set", s)],
    ]
    proc = subprocess.Popen(
        args, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env={**os.environ, "PYTHONUNBUFFERED": "1"}
    )
    log = tmp_path / "killed" / "run.mcap"
    deadline = time.time() + 120
    while time.time() < deadline and not (log.is_file() and log.stat().st_size > 200_000):
        time.sleep(0.2)
    proc.send_signal(signal.SIGTERM)
    out, _ = proc.communicate(timeout=120)
    text = out.decode()
    assert "stopped by SIGTERM" in text, text[-800:]
    stopped = sorted((tmp_path / "killed" / CHECKPOINT_DIR).glob("*.ckpt"))
    assert len(stopped) == 1, stopped
    t_stop = read_log(log).t[-1]
    assert abs(float(stopped[0].stem[1:]) - t_stop) < 1e-6, (stopped[0].name, t_stop)
    end = min(round(t_stop + 0.2, 6), 30.0)
    resumed = simulate(
        load_config(BASE, SPLIT_RUN + [f"sim.duration={end}"]), tmp_path / "resumed", resume_from=tmp_path / "killed"
    )
    whole = simulate(load_config(BASE, SPLIT_RUN + [f"sim.duration={end}"]), tmp_path / "whole")
    assert whole.result.status == "completed", whole.result.message
    a, b = read_log(tmp_path / "whole/run.mcap"), read_log(tmp_path / "resumed/run.mcap")
    assert resumed.result.status == "completed" and np.array_equal(a.pos[-1], b.pos[-1]), (
        f"resumed end state differs by {np.abs(a.pos[-1] - b.pos[-1]).max():.3g} m"
    )


def test_a_captured_state_can_be_taken_into_orbit(tmp_path):
    """A checkpoint taken without the orbit resumes with orbit.enabled: the same scene plus the orbit's field
    (no bodies, no state), and the run diverges from the unsplit one only by the field: the first resumed
    samples agree to within what the tidal acceleration moves a node in that time."""
    simulate(load_config(BASE, SPLIT_RUN + ["output.checkpoints=[0.5]"]), tmp_path / "free")
    orbit = simulate(
        load_config(BASE, SPLIT_RUN + ["orbit.enabled=true", "orbit.altitude=400e3"]),
        tmp_path / "orbit",
        resume_from=f"{tmp_path / 'free'}@0.5",
    )
    assert orbit.result.status == "completed", orbit.result.message
    a, b = read_log(tmp_path / "free/run.mcap"), read_log(tmp_path / "orbit/run.mcap")
    assert "orbit" in b.parts and "orbit" not in a.parts
    k = int(np.searchsorted(a.t, 0.5 - 1e-9))
    assert np.array_equal(a.pos[k], b.pos[0]), "the resumed run does not start from the checkpoint"
    dt = a.t[-1] - 0.5
    n = float(b.channel("orbit")["mean_motion_rad_s"][0])
    reach = float(np.abs(a.pos[k]).max()) + 5.0  # m: the farthest node from the orbit's origin, with margin
    bound = 0.5 * (3 * n**2 * reach + 2 * n * 5.0) * dt**2  # tidal plus Coriolis at <= 5 m/s, over dt
    gap = float(np.abs(a.pos[-1] - b.pos[-1]).max())
    assert 0.0 < gap <= bound, f"the orbit moved the net by {gap:.3g} m in {dt:.2f} s (bound {bound:.3g} m)"


def test_a_take_over_hands_the_winch_a_new_law_that_its_checkpoints_carry(tmp_path):
    """``takeover.winch`` replaces the captured run's controller: the D6 winch paying out at 2 m/s is locked
    from the resume on (its length holds to within the servo's compliance, motor force limit / servo
    stiffness); a run resumed from that run's own checkpoint with the original config keeps the new law
    (the law is state) instead of falling back to D6."""
    simulate(load_config(BASE, SPLIT_RUN + ["output.checkpoints=[0.5]"]), tmp_path / "paying")
    locked = SPLIT_RUN + ["takeover.winch={mode: locked}"]
    held = simulate(load_config(BASE, locked), tmp_path / "held", resume_from=f"{tmp_path / 'paying'}@0.5")
    assert held.result.status == "completed", held.result.message
    a, b = read_log(tmp_path / "paying/run.mcap"), read_log(tmp_path / "held/run.mcap")
    paid_out = np.asarray(a.channel("winch")["length_m"])
    k = int(np.searchsorted(a.t, 0.5 - 1e-9))
    assert paid_out[-1] - paid_out[k] > 0.9, "the unsplit D6 run does not pay out (test premise)"
    held_length = np.asarray(b.channel("winch")["length_m"])
    compliance = 2000.0 / 1e6  # m: winch.motor_force_limit / winch.servo_stiffness
    drift = float(np.abs(held_length - held_length[0]).max())
    assert drift <= compliance, f"the locked winch moved {drift:.3g} m (compliance {compliance:.3g} m)"
    later = simulate(
        load_config(BASE, SPLIT_RUN + ["sim.duration=1.2"]), tmp_path / "later", resume_from=tmp_path / "held"
    )
    assert later.result.status == "completed", later.result.message
    again = np.asarray(read_log(tmp_path / "later/run.mcap").channel("winch")["length_m"])
    drift = float(np.abs(again - held_length[0]).max())
    assert drift <= compliance, f"resumed without the take-over, the winch moved {drift:.3g} m: its law was lost"


def test_a_take_over_can_change_the_winch_law_again_later(tmp_path):
    """``takeover.winch.later``: the winch locked from the resume at 0.5 s, then paying out at 1 m/s from the
    run's 0.8 s on (a tow locks its line at the burn's cut-off the same way): the length holds to the servo's
    compliance until 0.8 s and grows by 1 m/s x 0.2 s to the end, to within a step's pay-out."""
    simulate(load_config(BASE, SPLIT_RUN + ["output.checkpoints=[0.5]"]), tmp_path / "paying")
    law = ["takeover.winch={mode: locked, later: [{start: 0.8, mode: rate, rate: 1.0}]}"]
    run = simulate(load_config(BASE, SPLIT_RUN + law), tmp_path / "two", resume_from=f"{tmp_path / 'paying'}@0.5")
    assert run.result.status == "completed", run.result.message
    log = read_log(tmp_path / "two/run.mcap")
    length = np.asarray(log.channel("winch")["length_m"])
    held = length[log.t <= 0.8 + 1e-9]
    compliance = 2000.0 / 1e6  # m: winch.motor_force_limit / winch.servo_stiffness
    assert np.abs(held - held[0]).max() <= compliance, f"locked, it moved {np.abs(held - held[0]).max():.3g} m"
    paid = float(length[-1] - held[-1])
    assert paid == pytest.approx(1.0 * (1.0 - 0.8), abs=1.0 * 2e-3 + compliance), f"paid out {paid:.4g} m in 0.2 s"
    with pytest.raises(ConfigError, match="later"):
        load_config(
            BASE,
            SPLIT_RUN + ["takeover.winch={mode: locked, later: [{start: 0.9, mode: free}, {start: 0.8, mode: free}]}"],
        )


def _small_checkpoint(tmp_path) -> Path:
    run = simulate(load_config(BASE, SPLIT_RUN + ["sim.duration=0.1"]), tmp_path / "small")
    assert run.result.status == "completed", run.result.message
    return tmp_path / "small" / CHECKPOINT_DIR / checkpoint_name(0.1)


def test_a_checkpoint_loads_without_pickle_and_refuses_one(tmp_path):
    """The file is an npz of plain arrays (it loads with allow_pickle=False); a pickle in its place is refused
    with one line, before anything in it is unpickled."""
    import pickle

    from netsim.sim.checkpoint import load

    path = _small_checkpoint(tmp_path)
    with np.load(path, allow_pickle=False) as z:
        assert {"meta", "mjdata"} <= set(z.files) and all(z[k].dtype != object for k in z.files)
    ckpt = load(path)
    assert ckpt["t_s"] == pytest.approx(0.1) and ckpt["steps"] > 0

    class Marker:  # unpickling this would construct it: the loader must never get that far
        def __reduce__(self):
            return (os.system, ("touch " + str(tmp_path / "ran"),))

    evil = tmp_path / "evil.ckpt"
    evil.write_bytes(pickle.dumps({"format": 1, "x": Marker()}, protocol=5))
    with pytest.raises(CheckpointError) as err:
        load(evil)
    assert "old pickle format" in str(err.value) and "\n" not in str(err.value)
    assert not (tmp_path / "ran").exists(), "loading the pickle ran its code"


def test_a_checkpoint_of_another_mujoco_version_is_refused(tmp_path):
    import json
    import zipfile

    from netsim.sim.checkpoint import load

    path = _small_checkpoint(tmp_path)
    with np.load(path, allow_pickle=False) as z:
        entries = {k: z[k] for k in z.files}
    meta = json.loads(entries["meta"].tobytes())
    meta["mujoco"] = "3.0.0"
    entries["meta"] = np.frombuffer(json.dumps(meta).encode(), dtype=np.uint8)
    other = tmp_path / "other.ckpt"
    with open(other, "wb") as f:
        np.savez(f, **entries)
    assert zipfile.is_zipfile(other)
    with pytest.raises(CheckpointError, match="written by MuJoCo 3.0.0, this is MuJoCo"):
        load(other)


def test_cli_from_a_file_that_is_no_checkpoint_is_one_line(tmp_path):
    bogus = tmp_path / "bogus.ckpt"
    bogus.write_text("not a checkpoint")
    r = subprocess.run(
        [
            sys.executable,
            "-m",
            "netsim.cli",
            "run",
            str(BASE),
            "--set",
            "sim.duration=0.2",
            "--out",
            str(tmp_path / "r"),
            "--from",
            str(bogus),
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    lines = r.stderr.strip().splitlines()
    assert r.returncode == 2 and len(lines) == 1 and "not a readable checkpoint" in lines[0], r.stderr
