"""The source's standard closure (closing.model: source) and the capture-quality index."""

from pathlib import Path

import numpy as np
import pytest

from netsim import load_config, read_log, simulate
from netsim.components.closing import SourceClosure
from netsim.metrics.capture import capture_quality, surface_samples
from netsim.metrics.capture.envelopment import _hull_equations

CONFIGS = Path(__file__).resolve().parents[1] / "configs"
MOMENTUM_TOL = 1e-9
BALANCE_TOL = 1e-5
LATCH_SLACK_M = 1e-3  # a latched pair may open by the latch row's elastic give under the pull, no more


@pytest.fixture(scope="module")
def source_closure_run(tmp_path_factory):
    """S1's 5 m net, the corner-only source closure from 1.5 s (the net is near its first maximum)."""
    cfg = load_config(
        CONFIGS / "deploy_5m.yaml",
        [
            "closing.kind=corner",
            "closing.model=source",
            "closing.activation_time=1.5",
            "closing.source_force=1.0",
            "sim.duration=4",
            "sim.timestep=2e-4",
            "output.period=0.01",
        ],
    )
    out = tmp_path_factory.mktemp("source_closure")
    run = simulate(cfg, out, progress=False)
    assert run.result.status == "completed", run.result.message
    return run, read_log(out / "run.mcap"), cfg


@pytest.mark.slow  # a scenario-length run or a process-kill regression: the slow tier
def test_source_closure_books_close(source_closure_run):
    """The pull is internal (equal and opposite on each pair): momentum stays exact, and its work is in
    the work-energy balance."""
    run, _, _ = source_closure_run
    m = run.metrics
    assert m["momentum_drift_rel"] <= MOMENTUM_TOL, f"momentum drifted by {m['momentum_drift_rel']:.3g}"
    assert m["energy_balance_rel_error"] <= BALANCE_TOL, (
        f"work-energy balance off by {m['energy_balance_rel_error']:.3g}"
    )


def test_source_closure_draws_the_corners_in_and_latches(source_closure_run):
    """The corner masses are drawn together after activation, and an adjacent pair that came within the
    latch distance never separates again (beyond the latch's floor, the pull's fade distance)."""
    _, log, cfg = source_closure_run
    corners = np.flatnonzero(np.asarray(log.topology["is_corner_mass"], bool))
    pc = log.pos[:, corners]
    spread = np.linalg.norm(pc - pc.mean(axis=1, keepdims=True), axis=2).mean(axis=1)
    k_act = int(np.searchsorted(log.t, 1.5))
    assert spread[-1] < 0.5 * spread[k_act], f"corner spread {spread[k_act]:.3f} m -> {spread[-1]:.3f} m"
    pairs = log.part("closing")["pairs"]
    latched_any = False
    for a, b in pairs:
        d = np.linalg.norm(log.pos[:, a] - log.pos[:, b], axis=1)
        after = (log.t >= 1.5) & (d <= cfg.closing.source_latch_distance)
        if not after.any():
            continue
        latched_any = True
        k0 = int(np.flatnonzero(after)[0])
        # the latch holds the pair at its closest so far, but never below the pull's fade distance
        floor = SourceClosure.PULL_FADE_FRACTION * cfg.closing.source_latch_distance
        opening = float(np.max(d[k0:] - np.maximum(np.minimum.accumulate(d[k0:]), floor)))
        assert opening <= LATCH_SLACK_M, f"latched pair ({a}, {b}) opened by {opening:.4g} m"
    assert latched_any, "no pair came within the latch distance"


def _cube_surface():
    v = np.array([[x, y, z] for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-0.5, 0.5)])
    return surface_samples([v])


def test_capture_quality_counts_the_surface_inside_the_bag():
    """A unit cube inside a bag of nodes scores 1; shifted half out of the hull it scores 1/2; the
    same cube beyond the mouth (the perimeter's plane, seen from the bottom knot) scores 0."""
    pts, w = _cube_surface()
    # a bag: a 4 x 4 perimeter square at z = -1 (the mouth), a bottom knot at z = +1.5, a box of nodes
    rim = np.array([[x, y, -1.0] for x, y in ((-2, -2), (2, -2), (2, 2), (-2, 2))])
    top = np.array([[x, y, 1.0] for x, y in ((-2, -2), (2, -2), (2, 2), (-2, 2))])
    pos = np.vstack([rim, top, [[0.0, 0.0, 1.5]]])
    perimeter, bottom = np.arange(4), 8
    eq = _hull_equations(pos)
    assert capture_quality(pos, eq, pts, w, perimeter, bottom) == pytest.approx(1.0)
    q = capture_quality(pos, eq, pts + [2.0, 0.0, 0.0], w, perimeter, bottom)  # centred on the hull's x = 2 face
    assert 0.4 < q < 0.6, f"a cube half outside the hull scored {q:.3f}"
    # a node far below the mouth stretches the hull past it: the cube at z = -2 is inside the hull but
    # on the far side of the mouth's plane z = -1
    deep = np.vstack([pos, [[0.0, 0.0, -4.0]]])
    q_mouth = capture_quality(deep, _hull_equations(deep), pts + [0.0, 0.0, -2.0], w, perimeter, bottom)
    assert q_mouth == 0.0, f"a cube beyond the mouth scored {q_mouth:.3f}"
    assert capture_quality(deep, _hull_equations(deep), pts + [0.0, 0.0, -2.0], w, None, None) == pytest.approx(1.0)
