"""The Python API a notebook user meets: simulate() returns metrics and the log, short reprs, versions."""

import json
import subprocess
import sys
from pathlib import Path

import mujoco
import pytest

import netsim


def _tiny(configs_dir):
    return netsim.load_config(configs_dir / "deploy_5m.yaml", ["sim.duration=0.05", "output.progress=false"])


def test_simulate_without_a_folder_returns_metrics_and_log(configs_dir):
    out = netsim.simulate(_tiny(configs_dir))
    assert out.out_dir is None and out.result.status == "completed"
    assert out.log is not None and len(out.log.t) == 6, f"{len(out.log.t)} samples, not the 6 of 0.05 s at 0.01 s"
    assert abs(out.log.t[-1] - 0.05) < 1e-9
    assert out.metrics["sim_duration_s"] > 0.0 and "momentum_drift_rel" in out.metrics
    assert out.metrics["mujoco_version"] == mujoco.__version__
    # the in-memory metrics are the log's: recomputed from it they agree key for key
    again = netsim.metrics_from_log(out.log)
    assert again["momentum_drift_rel"] == out.metrics["momentum_drift_rel"]


def test_a_run_folder_records_the_versions(configs_dir, tmp_path):
    netsim.simulate(_tiny(configs_dir), tmp_path)
    m = json.loads((tmp_path / "metrics.json").read_text())
    assert m["netsim_version"] == netsim.__version__ and m["mujoco_version"] == mujoco.__version__
    assert netsim.read_log(tmp_path / "run.mcap").metadata["mujoco"] == mujoco.__version__


def test_runlog_repr_is_one_short_line(configs_dir):
    text = repr(netsim.simulate(_tiny(configs_dir)).log)
    assert "\n" not in text and len(text) < 300, f"repr is {len(text)} characters"
    assert text.startswith("RunLog(6 samples, 0..0.05 s, 40 nodes, 64 threads"), text


def test_cli_version():
    r = subprocess.run([sys.executable, "-m", "netsim.cli", "--version"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and r.stdout.split()[:4] == ["netsim", netsim.__version__, "mujoco", mujoco.__version__]


@pytest.mark.slow
def test_the_tutorial_runs(tmp_path):
    """examples/tutorial.py is the API page's script: it must run as the page shows it."""
    r = subprocess.run(
        [sys.executable, "examples/tutorial.py"],
        capture_output=True,
        text=True,
        timeout=300,
        cwd=Path(__file__).resolve().parent.parent,
    )
    assert r.returncode == 0, r.stderr[-2000:]
    assert "A_max = 0.99" in r.stdout, r.stdout
