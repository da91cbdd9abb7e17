"""The MCAP log: contents, export contract, divergence, interrupted and killed runs."""

import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from netsim import load_config, read_log, simulate
from netsim.log import MemorySink
from netsim.log.reader import LogError


@pytest.fixture(scope="module")
def short_run(configs_dir, tmp_path_factory):
    out = tmp_path_factory.mktemp("short")
    mem = MemorySink()
    cfg = load_config(configs_dir / "deploy_5m.yaml", ["sim.duration=1.0", "sim.timestep=1e-4"])
    run = simulate(cfg, out, extra_sinks=(mem,), progress=False)
    return out, run, mem


def test_run_writes_its_files(short_run):
    out, run, _ = short_run
    for name in ("run.mcap", "metrics.json", "config.yaml", "scene.xml"):
        assert (out / name).is_file(), name
    metrics = json.loads((out / "metrics.json").read_text())
    for key in (
        "mouth_area_max_ratio",
        "time_of_max_area_s",
        "distance_travelled_m",
        "effective_period_s",
        "momentum_drift_rel",
        "energy_balance_rel_error",
        "sim_duration_s",
        "wall_time_s",
    ):
        assert key in metrics, key


def test_log_is_self_contained_and_exact(short_run):
    out, run, mem = short_run
    log = read_log(out / "run.mcap")
    a = mem.arrays()
    assert not log.truncated and log.status["status"] == "completed"
    np.testing.assert_array_equal(log.pos, a["pos"])  # float64 in the log: bit-exact
    np.testing.assert_array_equal(log.vel, a["vel"])
    np.testing.assert_array_equal(log.tension, a["tension"])
    assert log.config_yaml == (out / "config.yaml").read_text()
    assert log.scene_xml == (out / "scene.xml").read_text()
    assert log.metadata["mujoco"] and log.metadata["seed"] == "0"


def test_export_contract(short_run, tmp_path):
    out, _, mem = short_run
    r = subprocess.run(
        [sys.executable, "-m", "netsim.cli", "export", str(out / "run.mcap"), str(tmp_path / "x.npz")],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert r.returncode == 0, r.stderr
    z = np.load(tmp_path / "x.npz")
    T = len(mem.samples)
    assert z["t"].shape == (T,) and z["pos"].shape == (T, 40, 3) and z["vel"].shape == (T, 40, 3)
    assert z["mass"].shape == (40,) and z["links"].shape == (64, 2) and z["rest_length"].shape == (64,)
    assert z["tension"].shape == (T, 64)
    assert tuple(z["links"][0]) == (0, 1) and tuple(z["links"][63]) == (35, 39)
    assert np.isclose(z["mass"].sum(), 2.3608, atol=1e-4)


def test_scene_xml_reloads_to_the_same_model(short_run):
    import mujoco

    out, _, _ = short_run
    from netsim.sim.simulate import build

    cfg = load_config(out / "config.yaml")
    _, scene = build(cfg)
    m2 = mujoco.MjModel.from_xml_path(str(out / "scene.xml"))
    np.testing.assert_array_equal(m2.tendon_solref_lim, scene.model.tendon_solref_lim)
    np.testing.assert_array_equal(m2.tendon_solimp_lim, scene.model.tendon_solimp_lim)
    np.testing.assert_array_equal(m2.body_mass, scene.model.body_mass)


def test_truncated_log_is_readable(short_run, tmp_path):
    out, _, mem = short_run
    data = (out / "run.mcap").read_bytes()
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(data[: int(0.85 * len(data))])  # past the attachments, inside the chunks
    log = read_log(cut)
    assert log.truncated and 0 < len(log.t) < len(mem.samples)
    np.testing.assert_array_equal(log.pos, mem.arrays()["pos"][: len(log.t)])


def test_not_a_log(tmp_path):
    p = tmp_path / "junk.mcap"
    p.write_bytes(b"hello")
    with pytest.raises(LogError):
        read_log(p)


def test_divergence_is_detected_and_reported(configs_dir, tmp_path):
    """The explicit thread law at 1 ms is far beyond its stability limit on S1: the run must stop,
    say why, keep the log up to the last good sample, and exit with status 3."""
    r = subprocess.run(
        [
            sys.executable,
            "-m",
            "netsim.cli",
            "run",
            str(configs_dir / "deploy_5m.yaml"),
            "--set",
            "sim.thread_law=explicit",
            "--set",
            "sim.timestep=1e-3",
            "--out",
            str(tmp_path),
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert r.returncode == 3, r.stdout + r.stderr
    assert "diverged" in r.stderr and "Traceback" not in r.stderr
    metrics = json.loads((tmp_path / "metrics.json").read_text())
    assert metrics["status"] == "diverged" and metrics["message"]
    log = read_log(tmp_path / "run.mcap")
    assert log.status["status"] == "diverged" and len(log.t) >= 1
    assert np.all(np.isfinite(log.pos)) and np.all(np.isfinite(log.vel)), "no NaN is ever logged"


@pytest.mark.slow  # a scenario-length run or a process-kill regression: the slow tier
def test_killed_run_leaves_a_readable_log(configs_dir, tmp_path):
    cmd = [
        sys.executable,
        "-m",
        "netsim.cli",
        "run",
        str(configs_dir / "deploy_5m_fine.yaml"),
        "--set",
        "sim.duration=100",
        "--out",
        str(tmp_path),
    ]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    mcap = tmp_path / "run.mcap"
    deadline = time.time() + 60
    while time.time() < deadline and (not mcap.exists() or mcap.stat().st_size < 400_000):
        time.sleep(0.2)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    log = read_log(mcap)
    assert log.status.get("status") == "interrupted" and len(log.t) > 10
    # a hard kill (no chance to close the file) still leaves the samples of the flushed chunks
    proc = subprocess.Popen(cmd[:-1] + [str(tmp_path / "k")], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    mcap = tmp_path / "k" / "run.mcap"
    deadline = time.time() + 60
    while time.time() < deadline and (not mcap.exists() or mcap.stat().st_size < 400_000):
        time.sleep(0.2)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait(timeout=30)
    log = read_log(mcap)
    assert log.truncated and len(log.t) > 10 and np.all(np.isfinite(log.pos))


def test_a_force_law_that_fails_mid_run_ends_it_as_failed_with_a_readable_log(configs_dir, tmp_path, monkeypatch):
    """A law re-mapped mid-run that can no longer represent the state (ThreadMappingError: a cord reeled
    below the shortest length the implicit law holds at the step) ends the run as 'failed', with the law's
    message and the time, the log readable up to the last good sample and the metrics computed; the log used
    to say 'completed'."""
    from netsim.components.winch import WinchComponent
    from netsim.laws.tendon_limit import ThreadMappingError

    original = WinchComponent.before_step

    def failing(self, engine):
        if engine.time >= 0.3:
            raise ThreadMappingError("implicit thread law: impedance d above MuJoCo's 0.9999 (test)")
        original(self, engine)

    monkeypatch.setattr(WinchComponent, "before_step", failing)
    cfg = load_config(
        configs_dir / "deploy_tether_22m.yaml", ["net.nodes_per_side=5", "sim.duration=1.0", "output.progress=false"]
    )
    run = simulate(cfg, tmp_path, progress=False)
    assert run.result.status == "failed", run.result.status
    assert "impedance" in run.result.message and "t = 0.3" in run.result.message, run.result.message
    log = read_log(tmp_path / "run.mcap")
    assert log.status["status"] == "failed" and not log.truncated
    assert 0.25 <= log.t[-1] <= 0.3 + 1e-9, f"the log ends at {log.t[-1]} s, not at the last good sample"
    assert run.metrics["status"] == "failed" and "samples" in run.metrics


def test_a_step_that_outgrows_mujocos_arena_ends_the_run_as_failed_naming_the_setting(configs_dir, tmp_path):
    """MuJoCo aborts a step whose stack outgrows the arena with a FatalError; the run ends as 'failed' with
    a one-line message naming sim.arena_memory_mb, the log readable up to the last good sample (it was a
    traceback, with the log's footer lost). A 20 kB arena holds the 5 m net until its threads go taut."""
    cfg = load_config(
        configs_dir / "deploy_5m.yaml", ["sim.arena_memory_mb=0.02", "sim.duration=4.0", "output.progress=false"]
    )
    run = simulate(cfg, tmp_path, progress=False)
    assert run.result.status == "failed", (run.result.status, run.result.message)
    assert "sim.arena_memory_mb" in run.result.message and "\n" not in run.result.message, run.result.message
    log = read_log(tmp_path / "run.mcap")
    assert log.status["status"] == "failed" and not log.truncated and len(log.t) > 10
    assert np.all(np.isfinite(log.pos))
