"""Free deployment of S1 and S1b: conservation laws, analytic bounds and symmetry (docs/models/metrics.md)."""

import numpy as np
import pytest

from netsim import load_config, read_log, simulate
from netsim.metrics.deployment import centroid_bounds, centroid_velocities, mirror_asymmetry

MOMENTUM_DRIFT_TOL = 1e-9  # relative; internal forces only -> round-off
ENERGY_BALANCE_TOL = 1e-6  # relative to E0; discrete work sum closes the discrete trajectory's KE
ENERGY_RISE_TOL = 1e-6  # relative to E0; the exact model never gains mechanical energy
SYMMETRY_TOL_M = 0.01  # issue #2: mirror images within 1 cm over the first 3 s
BOUND_TOL_M_S = 1e-9


@pytest.fixture(scope="module")
def s1(configs_dir, tmp_path_factory):
    out = tmp_path_factory.mktemp("s1")
    run = simulate(load_config(configs_dir / "deploy_5m.yaml"), out, progress=False)
    return run, read_log(out / "run.mcap")


@pytest.fixture(scope="module")
def s1b(configs_dir, tmp_path_factory):
    out = tmp_path_factory.mktemp("s1b")
    run = simulate(load_config(configs_dir / "deploy_5m_netvel.yaml"), out, progress=False)
    return run, read_log(out / "run.mcap")


@pytest.mark.parametrize("case", ["s1", "s1b"])
def test_conservation(case, request):
    run, log = request.getfixturevalue(case)
    m = run.metrics
    assert run.result.status == "completed", run.result.message
    assert m["mujoco_warnings"] == 0
    assert m["momentum_drift_rel"] <= MOMENTUM_DRIFT_TOL, f"momentum drift {m['momentum_drift_rel']:.3g}"
    assert m["energy_balance_rel_error"] <= ENERGY_BALANCE_TOL, (
        f"work-energy balance off by {m['energy_balance_rel_error']:.3g} E0"
    )
    assert m["mechanical_energy_max_rise_rel"] <= ENERGY_RISE_TOL, (
        f"mechanical energy rose by {m['mechanical_energy_max_rise_rel']:.3g} E0"
    )
    assert m["energy_dissipated_rel"] > 0.05, "the damped threads must dissipate part of E0"


@pytest.mark.parametrize("case", ["s1", "s1b"])
def test_centroid_velocities_within_analytic_bounds(case, request):
    _, log = request.getfixturevalue(case)
    from netsim.net import SquareNetTopology

    topo = SquareNetTopology(log.nodes_per_side)
    b = centroid_bounds(log.vel[0], log.masses, topo)
    vc, vn = centroid_velocities(log.vel, log.masses, topo)
    for name, v, (lo, hi) in (
        ("corner masses", vc[:, 2], b["v_corner_bounds_m_s"]),
        ("net proper", vn[:, 2], b["v_net_bounds_m_s"]),
    ):
        assert v.min() >= lo - BOUND_TOL_M_S, f"{name}: v_z min {v.min():.6f} below bound {lo:.6f} m/s"
        assert v.max() <= hi + BOUND_TOL_M_S, f"{name}: v_z max {v.max():.6f} above bound {hi:.6f} m/s"


def test_s1b_momentum_per_mass(s1b):
    run, _ = s1b
    assert abs(run.metrics["p0_over_M_m_s"] - (-1.868)) < 1e-3, f"p0/M = {run.metrics['p0_over_M_m_s']:.4f}"


def test_s1_mirror_symmetry_first_3s(s1):
    _, log = s1
    from netsim.net import SquareNetTopology

    first = log.t <= 3.0 + 1e-9
    asym = mirror_asymmetry(log.pos[first], SquareNetTopology(log.nodes_per_side))
    assert asym <= SYMMETRY_TOL_M, f"largest mirror asymmetry {1000 * asym:.2f} mm over the first 3 s"


def test_s1_deploys(s1):
    """The net opens (A_max/L^2 close to 1) and the metrics are internally consistent."""
    run, log = s1
    m = run.metrics
    assert 0.9 < m["mouth_area_max_ratio"] <= 1.0 + 1e-6, f"A_max/L^2 = {m['mouth_area_max_ratio']:.4f}"
    assert 0 < m["time_of_max_area_s"] < 6.0
    assert m["effective_period_s"] > 0.5
    assert np.isclose(m["sim_duration_s"], 6.0)
    assert len(log.t) == 601 and np.allclose(np.diff(log.t), 0.01)


def test_predictive_law_removes_the_snap_energy_gain(configs_dir, tmp_path):
    """At 1 ms the implicit law catches a thread that snaps taut one step late and gains energy
    (measured ~36 % E0 on S1b); the predictive law must cut that by at least 10x."""
    rises = {}
    for law in ("implicit", "predictive"):
        run = simulate(
            load_config(configs_dir / "deploy_5m_netvel.yaml", [f"sim.thread_law={law}", "sim.timestep=1e-3"]),
            tmp_path / law,
            progress=False,
        )
        rises[law] = run.metrics["mechanical_energy_max_rise_rel"]
    assert rises["predictive"] < rises["implicit"] / 10, f"energy rise at 1 ms: {rises}"
    assert rises["predictive"] < 0.05, f"predictive law gains {100 * rises['predictive']:.2f} % E0 at 1 ms"
