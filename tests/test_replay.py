"""Replay (Rerun) and plots (matplotlib) of a short logged S1 run."""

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


def _rerun_cli() -> str | None:
    exe = Path(sys.executable).with_name("rerun")  # the CLI installed by rerun-sdk in this venv
    return str(exe) if exe.is_file() else shutil.which("rerun")


RERUN = _rerun_cli()
needs_rerun_cli = pytest.mark.skipif(RERUN is None, reason="the `rerun` CLI (from rerun-sdk) is not on PATH")


def _verify(rrd: Path) -> None:
    proc = subprocess.run([RERUN, "rrd", "verify", str(rrd)], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, f"rerun rrd verify {rrd} failed:\n{proc.stdout}\n{proc.stderr}"


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("s1_short")
    cfg = netsim.load_config(ROOT / "configs" / "deploy_5m.yaml", ["sim.duration=0.5", "sim.timestep=1e-3"])
    netsim.simulate(cfg, out)
    assert (out / "run.mcap").is_file()
    return out


@pytest.fixture(scope="module")
def log(run_dir):
    return netsim.read_log(run_dir / "run.mcap")


@pytest.fixture(scope="module")
def rrd(run_dir) -> Path:
    from netsim.replay.rerun_replay import build_recording

    path = run_dir / "replay.rrd"
    replay = build_recording(run_dir / "run.mcap", save=path)
    assert replay.saved == path and path.stat().st_size > 0
    assert {layer.name for layer in replay.layers} >= {"net", "deployment", "tension", "energy", "config"}
    return path


def test_import_netsim_stays_light():
    code = (
        "import sys, netsim, netsim.replay; "
        "bad = [m for m in ('rerun', 'matplotlib') if m in sys.modules]; "
        "assert not bad, bad"
    )
    subprocess.run([sys.executable, "-c", code], check=True, timeout=60)


@needs_rerun_cli
def test_saved_rrd_verifies(rrd):
    _verify(rrd)


@needs_rerun_cli
def test_direct_mcap_import_verifies(run_dir, log):
    """`rerun mcap convert` turns our float64 foxglove.PointCloud into Points3D (float32)."""
    out = run_dir / "direct.rrd"
    proc = subprocess.run(
        [RERUN, "mcap", "convert", str(run_dir / "run.mcap"), "--timeline-type", "duration", "-o", str(out)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 0, proc.stderr
    _verify(out)
    pos = _positions(out, "/net/nodes", "message_log_time")
    assert pos.shape == log.pos.shape
    np.testing.assert_allclose(pos, log.pos.astype(np.float32), rtol=0, atol=0)


def _positions(rrd: Path, entity: str, timeline: str) -> np.ndarray:
    """Points3D positions of one entity, [T, n, 3] ordered by ``timeline`` (rerun.chunk.RrdReader)."""
    from rerun.chunk import RrdReader

    times, frames = [], []
    for chunk in RrdReader(rrd).stream().to_chunks():
        if chunk.entity_path != entity or chunk.is_static:
            continue
        rb = chunk.to_record_batch()
        if "Points3D:positions" not in rb.schema.names:
            continue
        times.append(rb.column(timeline).cast("int64").to_numpy())
        col = rb.column("Points3D:positions")
        for row in range(len(col)):
            frames.append(np.asarray(col[row].values.flatten().to_numpy(), dtype=np.float32).reshape(-1, 3))
    order = np.argsort(np.concatenate(times), kind="stable")
    return np.stack(frames)[order]


def test_recording_reads_back_node_positions(rrd, log):
    """Rerun stores positions as float32: equal to the log's positions rounded to float32."""
    d = np.asarray(log.topology["is_corner_mass"], dtype=bool)
    knots = _positions(rrd, "/world/net/knots", "sim_time")
    masses = _positions(rrd, "/world/net/corner_masses", "sim_time")
    assert knots.shape == (len(log.t), int((~d).sum()), 3)
    np.testing.assert_array_equal(knots, log.pos[:, ~d].astype(np.float32))
    np.testing.assert_array_equal(masses, log.pos[:, d].astype(np.float32))


def test_thread_strips_cover_every_link_once(log):
    from netsim.replay.rerun_replay import thread_strips

    strips = thread_strips(log.links, log.pos[0])
    segs = sorted(tuple(sorted((int(a), int(b)))) for s in strips for a, b in zip(s[:-1], s[1:]))
    assert segs == sorted(tuple(sorted(map(int, link))) for link in log.links)
    assert sum(len(s) for s in strips) < 2 * len(log.links)  # cheaper than one 2-point strip per thread


def test_custom_layer_adds_entities_and_views(run_dir, tmp_path):
    import rerun as rr

    from netsim.replay.rerun_replay import Layer, Slot, build_recording, default_layers, time_series_view

    class Dummy(Layer):
        name = "dummy"

        def log(self, ctx):
            ctx.send_scalar("plots/dummy/x", np.arange(ctx.n_frames, dtype=float), name="x")

        def views(self, ctx):
            return [(Slot.PLOTS, time_series_view("plots/dummy", "dummy"))]

    path = tmp_path / "dummy.rrd"
    replay = build_recording(run_dir / "run.mcap", layers=[*default_layers(), Dummy()], save=path)
    assert replay.layers[-1].name == "dummy"
    assert isinstance(replay.rec, rr.RecordingStream)
    # the layer's series is in the recording, one value per frame, as it sent them
    from rerun.chunk import RrdReader

    values = []
    for chunk in RrdReader(path).stream().to_chunks():
        if chunk.entity_path == "/plots/dummy/x" and not chunk.is_static:
            rb = chunk.to_record_batch()
            if "Scalars:scalars" in rb.schema.names:
                values += [v[0] for v in rb.column("Scalars:scalars").to_pylist()]
    log = netsim.read_log(run_dir / "run.mcap")
    assert sorted(values) == list(map(float, range(len(log.t)))), values[:5]


def test_plots_are_nonempty_pngs(run_dir, tmp_path):
    from netsim.replay.plots import PANELS, make_plots

    paths = make_plots(run_dir / "run.mcap", tmp_path / "plots")
    names = {p.stem for p in paths}
    assert {"mouth_area", "mouth_shape", "net_height", "centroid_velocity", "tension", "energy"} <= names
    assert names <= set(PANELS)
    for p in paths:
        assert_drawn(p)


def test_plot_registry_accepts_new_panels(log, tmp_path):
    from netsim.replay import plots

    @plots.panel("test_only_panel", order=999)
    def _extra(ctx):
        fig, ax = ctx.figure()
        ax.plot(ctx.log.t, ctx.log.t)
        return fig

    try:
        paths = plots.make_plots(log, tmp_path, panels=["mouth_area", "test_only_panel"])
        assert [p.name for p in paths] == ["mouth_area.png", "test_only_panel.png"]
    finally:
        plots.PANELS.pop("test_only_panel")
    with pytest.raises(KeyError):
        plots.make_plots(log, tmp_path, panels=["no_such_panel"])


def test_energy_panel_draws_the_declared_energies(log):
    """The energy panel draws the system's kinetic energy, each declared potential energy and the
    books' mechanical energy (netsim.metrics.books), point for point."""
    from netsim.metrics.books import mechanical_energy
    from netsim.replay.derived import Derived
    from netsim.replay.plots import PANELS, PlotContext

    fig = PANELS["energy"].make(PlotContext(log=log, derived=Derived(log)))
    lines = {ln.get_label(): ln.get_ydata() for ln in fig.axes[0].lines}
    np.testing.assert_array_equal(lines["mechanical (books)"], mechanical_energy(log))
    np.testing.assert_array_equal(lines["kinetic (system)"], log.channel("system")["kinetic_energy_J"])
    np.testing.assert_array_equal(lines["net: strain energy"], log.channel("net")["strain_energy_J"])
