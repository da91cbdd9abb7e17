"""Run comparison: RMSE definitions on synthetic data with known answers, and two real runs."""

import numpy as np

from netsim import load_config, read_log, simulate
from netsim.metrics.compare import common_times, compare_runs, rmse_stats


def test_rmse_definitions():
    T, N = 5, 4
    a = np.zeros((T, N, 3))
    b = np.zeros((T, N, 3))
    b[:, 0, 0] = 0.003  # node 1 off by 3 mm all the time
    b[2, 1, 1] = 0.004  # node 2 off by 4 mm at one time
    s = rmse_stats(a, b)
    assert np.isclose(s["max_over_nodes"], 0.003) and s["worst_node"] == 1
    assert np.isclose(s["mean_over_nodes"], (0.003 + np.sqrt(0.004**2 / T)) / N)
    assert np.isclose(s["max_over_time"], np.sqrt((0.003**2 + 0.004**2) / N))


def test_common_times_only():
    ia, ib = common_times(np.array([0.0, 0.01, 0.02, 0.03]), np.array([0.0, 0.02, 0.04]))
    assert list(ia) == [0, 2] and list(ib) == [0, 1]


def test_same_run_twice_is_identical_and_timestep_halving_is_close(configs_dir, tmp_path):
    """Determinism: the same config gives bit-identical logs; two timesteps differ but stay close."""
    base = ["sim.duration=1.0", "sim.timestep=1e-4"]
    logs = []
    for name, extra in (("a", []), ("b", []), ("c", ["sim.timestep=5e-5"])):
        simulate(load_config(configs_dir / "deploy_5m.yaml", base + extra), tmp_path / name, progress=False)
        logs.append(read_log(tmp_path / name / "run.mcap"))
    same = compare_runs(logs[0], logs[1])
    assert same["max_rmse_pos_m"] == 0.0 and same["max_rmse_vel_m_s"] == 0.0
    close = compare_runs(logs[0], logs[2])
    assert 0 < close["max_rmse_pos_m"] < 0.05, f"h = 1e-4 vs 5e-5: {1000 * close['max_rmse_pos_m']:.2f} mm"
