"""Replay (Rerun) and plots of a short tethered run: tether polyline, chaser box, winch panels."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import assert_drawn

import netsim

ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / "configs" / "deploy_tether_22m.yaml"


def _rerun_cli() -> str | None:
    exe = Path(sys.executable).with_name("rerun")
    return str(exe) if exe.is_file() else shutil.which("rerun")


RERUN = _rerun_cli()
needs_rerun_cli = pytest.mark.skipif(RERUN is None, reason="the `rerun` CLI (from rerun-sdk) is not on PATH")


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory) -> Path:
    """A small tethered run (7x7 net) whose winch pays out 2 m/s (D6): beads get released, so the
    tether polyline's point count changes over the run."""
    out = tmp_path_factory.mktemp("s3_tiny")
    cfg = netsim.load_config(
        CONFIG, ["sim.duration=1.0", "net.nodes_per_side=7", "tether.max_length=10", "winch.control=D6"]
    )
    netsim.simulate(cfg, out)
    return out


@pytest.fixture(scope="module")
def log(run_dir):
    log = netsim.read_log(run_dir / "run.mcap")
    tether = log.channel("tether")
    assert tether and len(tether["shape"]) == len(tether["t_s"]) > 10
    counts = {len(s) for s in tether["shape"]}
    assert len(counts) > 1, f"the test wants a varying tether point count, got {counts}"
    return log


@pytest.fixture(scope="module")
def rrd(run_dir, log) -> Path:
    from netsim.replay.rerun_replay import build_recording

    path = run_dir / "replay.rrd"
    replay = build_recording(log, save=path)
    assert replay.saved == path and path.stat().st_size > 0
    assert {layer.name for layer in replay.layers} >= {"net", "deployment", "tension", "energy", "tether", "config"}
    return path


def _chunks(rrd: Path, entity: str):
    from rerun.chunk import RrdReader

    for chunk in RrdReader(rrd).stream().to_chunks():
        if chunk.entity_path == entity and not chunk.is_static:
            yield chunk.to_record_batch()


def _column_rows(rrd: Path, entity: str, column: str):
    """(times [ns], rows) of one component column of one entity, ordered by sim_time."""
    times, rows = [], []
    for rb in _chunks(rrd, entity):
        if column not in rb.schema.names:
            continue
        times.append(rb.column("sim_time").cast("int64").to_numpy())
        rows.extend(rb.column(column).to_pylist())
    order = np.argsort(np.concatenate(times), kind="stable")
    return np.concatenate(times)[order], [rows[i] for i in order]


@needs_rerun_cli
def test_tethered_rrd_verifies(rrd):
    proc = subprocess.run([RERUN, "rrd", "verify", str(rrd)], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, f"rerun rrd verify failed:\n{proc.stdout}\n{proc.stderr}"


def test_tether_strips_read_back_equal_the_log_shape(rrd, log):
    times, rows = _column_rows(rrd, "/world/tether", "LineStrips3D:strips")
    tether = log.channel("tether")
    assert len(rows) == len(tether["shape"])
    np.testing.assert_allclose(times, np.asarray(tether["t_s"]) * 1e9, rtol=0, atol=1.0)  # ns, truncated
    for row, shape in zip(rows, tether["shape"]):
        assert len(row) == 1  # one strip per frame
        got = np.asarray(row[0], dtype=np.float32)
        np.testing.assert_array_equal(got, np.asarray(shape).astype(np.float32))


def test_chaser_box_follows_the_pose(rrd, log):
    import yaml

    _, centers = _column_rows(rrd, "/world/chaser", "Boxes3D:centers")
    _, quats = _column_rows(rrd, "/world/chaser", "Boxes3D:quaternions")
    pose = log.channel("chaser")["pose"]
    np.testing.assert_array_equal(np.array([c[0] for c in centers], dtype=np.float32), pose[:, :3].astype(np.float32))
    np.testing.assert_array_equal(
        np.array([q[0] for q in quats], dtype=np.float32), pose[:, [4, 5, 6, 3]].astype(np.float32)
    )
    from rerun.chunk import RrdReader

    side = yaml.safe_load(log.config_yaml)["chaser"]["side"]
    for chunk in RrdReader(rrd).stream().to_chunks():
        if chunk.entity_path == "/world/chaser" and chunk.is_static:
            rb = chunk.to_record_batch()
            if "Boxes3D:half_sizes" in rb.schema.names:
                np.testing.assert_allclose(rb.column("Boxes3D:half_sizes").to_pylist()[-1][0], [side / 2] * 3)
                break
    else:
        pytest.fail("no static Boxes3D:half_sizes on /world/chaser")


def test_winch_series(rrd, log):
    from netsim.replay.derived import Derived

    d = Derived(log)
    t = d.tether_t
    cmd = log.channel("winch")["rate_cmd_m_s"]
    ok = np.isfinite(cmd)
    # the drum is a servo with inertia (netsim.components.winch): each bead release moves mass off the
    # drum and the servo restores the rate within a few steps, so single samples deviate (<= 1 %),
    # while the mean rate is the command
    np.testing.assert_allclose(d.winch_rate_achieved[2:-1][ok[2:-1]], cmd[2:-1][ok[2:-1]], rtol=0.01)
    mean = np.mean(d.winch_rate_achieved[2:-1][ok[2:-1]])
    assert abs(mean - 2.0) <= 1e-3, f"mean pay-out rate {mean:.6f} m/s for a 2 m/s command"
    for entity in (
        "/plots/tether_length/paid_out",
        "/plots/tether_length/span",
        "/plots/winch_rate/achieved",
        "/plots/tether_tension/winch",
        "/plots/tether_tension/max",
    ):
        times, rows = _column_rows(rrd, entity, "Scalars:scalars")
        assert len(rows) == len(t), entity
    _, rows = _column_rows(rrd, "/plots/winch_rate/commanded_0", "Scalars:scalars")
    np.testing.assert_array_equal(np.array(rows).ravel(), cmd[ok])


def test_tether_plot_panels(log, tmp_path):
    from netsim.replay.plots import make_plots

    paths = make_plots(log, tmp_path, panels=["winch", "tether_tension", "mouth_area"])
    assert [p.stem for p in paths] == ["winch", "tether_tension", "mouth_area"]
    for p in paths:
        assert_drawn(p)


def test_no_tether_log_skips_the_tether_layer_and_panels(tmp_path):
    from netsim.replay.plots import make_plots
    from netsim.replay.rerun_replay import build_recording

    cfg = netsim.load_config(CONFIG, ["sim.duration=0.1", "net.nodes_per_side=5", "tether.enabled=false"])
    netsim.simulate(cfg, tmp_path / "run")
    log = netsim.read_log(tmp_path / "run" / "run.mcap")
    assert log.part("tether") is None and log.part("winch") is None
    replay = build_recording(log)
    assert "tether" not in {layer.name for layer in replay.layers}
    names = {p.stem for p in make_plots(log, tmp_path / "plots")}
    assert "mouth_area" in names and not names & {"winch", "tether_tension"}


def test_orbit_frame_and_thrust_arrows(tmp_path):
    """A tethered run in orbit with a 10 N burn along +x from 0.3 s: the replay draws the LVLH triad once
    (radial, along-track = normal x radial, normal; 5 m each) and a thrust arrow at the chaser per frame
    whose length is the mean thrust (the impulse's rate, 0.1 m per N): zero before the burn, 1 m along +x
    once the burn has filled a sample interval."""
    from rerun.chunk import RrdReader

    from netsim.replay.rerun_replay import ORBIT_AXIS_LENGTH_M, THRUST_ARROW_M_PER_N, build_recording

    cfg = netsim.load_config(
        CONFIG,
        [
            "sim.duration=0.8",
            "net.nodes_per_side=5",
            "winch.control=D6",
            "orbit.enabled=true",
            "orbit.altitude=800e3",
            "chaser.propulsion.enabled=true",
            "chaser.propulsion.schedule=[{start: 0, mode: free}, {start: 0.3, mode: burn, thrust: 10, direction: [1, 0, 0]}]",
        ],
    )
    netsim.simulate(cfg, tmp_path / "run")
    log = netsim.read_log(tmp_path / "run/run.mcap")
    replay = build_recording(log, save=tmp_path / "r.rrd")
    assert {"orbit", "propulsion"} <= {layer.name for layer in replay.layers}
    static = {}
    for chunk in RrdReader(tmp_path / "r.rrd").stream().to_chunks():
        if chunk.entity_path == "/world/orbit_frame" and chunk.is_static:
            rb = chunk.to_record_batch()
            if "Arrows3D:vectors" in rb.schema.names:
                static = np.asarray(rb.column("Arrows3D:vectors").to_pylist()[-1])
    o = log.part("orbit")
    radial, normal = np.asarray(o["radial_axis"]), np.asarray(o["normal_axis"])
    np.testing.assert_allclose(static, ORBIT_AXIS_LENGTH_M * np.stack([radial, np.cross(normal, radial), normal]))
    times, rows = _column_rows(tmp_path / "r.rrd", "/world/chaser_thrust", "Arrows3D:vectors")
    arrows = np.array([r[0] for r in rows])
    t = times * 1e-9
    assert np.abs(arrows[t < 0.3 - 1e-6]).max() == 0.0, "a thrust arrow before the burn"
    late = arrows[t > 0.45]
    np.testing.assert_allclose(
        late,
        np.tile([10.0 * THRUST_ARROW_M_PER_N, 0.0, 0.0], (len(late), 1)),
        atol=0.02,
        err_msg="the arrow is not the burn's mean thrust",
    )
