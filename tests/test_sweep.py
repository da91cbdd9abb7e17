"""Sweep files: expansion (pure, no physics) and a small resumable, failure-isolated run."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from netsim.config import ConfigError, load_config
from netsim.sweep.expand import corner_mass_for_ratio_of, expand, load_sweep

ROOT = Path(__file__).resolve().parents[1]


def _write(tmp_path, text: str) -> Path:
    p = tmp_path / "s.yaml"
    p.write_text(f"base: {ROOT / 'configs/deploy_5m.yaml'}\n" + text)
    return p


def test_shipped_grid_sizes_and_order():
    sw = load_sweep(ROOT / "configs/sweeps/deploy_ve_theta.yaml")
    pts = expand(sw)
    assert len(pts) == 5 * 7
    assert pts[0].params == {"ejection.corner_speed": 0.5, "ejection.shooting_angle_deg": 10.0}
    assert pts[-1].params == {"ejection.corner_speed": 10.0, "ejection.shooting_angle_deg": 70.0}


def test_zipped_and_crossed_axes(tmp_path):
    sw = load_sweep(_write(tmp_path, """axes:
  - {path: ejection.corner_speed, values: [1.0, 2.0, 3.0]}
  - zip:
      - {path: net.corner_mass, values: [0.1, 0.5]}
      - {path: ejection.net_speed, values: [0.0, 1.0]}
"""))
    pts = expand(sw)
    assert len(pts) == 3 * 2
    assert {(p.params["net.corner_mass"], p.params["ejection.net_speed"]) for p in pts} == {(0.1, 0.0), (0.5, 1.0)}


def test_monte_carlo_draws_are_reproducible_and_seeded(tmp_path):
    text = """seed: {seed}
samples: 50
axes:
  - {{path: ejection.shooting_angle_deg, values: [30.0, 40.0]}}
  - {{path: ejection.corner_speed, distribution: {{kind: normal, mean: 2.5, std: 0.01}}}}
"""
    a = expand(load_sweep(_write(tmp_path, text.format(seed=1))))
    b = expand(load_sweep(_write(tmp_path, text.format(seed=1))))
    c = expand(load_sweep(_write(tmp_path, text.format(seed=2))))
    assert len(a) == 2 * 50 and [p.params for p in a] == [p.params for p in b]
    assert [p.params for p in a] != [p.params for p in c]
    v = np.array([p.params["ejection.corner_speed"] for p in a[:50]])
    assert abs(v.mean() - 2.5) < 4 * 0.01 / np.sqrt(50) and 0.005 < v.std() < 0.015
    # the same draws for every grid point (common random numbers)
    assert [p.params["ejection.corner_speed"] for p in a[:50]] == [p.params["ejection.corner_speed"] for p in a[50:]]


def test_derived_corner_mass_ratio_sets_the_share():
    sw = load_sweep(ROOT / "configs/sweeps/deploy_ve_mass.yaml")
    base = load_config(sw.base, list(sw.overrides))
    from netsim.net.model import build_square_net

    for p in expand(sw, corner_mass_for_ratio_of(base))[:5]:
        cfg = load_config(sw.base, list(p.overrides))
        net = build_square_net(cfg)
        M_c = 4 * cfg.net.corner_mass
        r = M_c / float(net.masses.sum())
        assert abs(r - p.params["derived.corner_mass_ratio"]) < 1e-9, (r, p.params)


@pytest.mark.parametrize("text, expected", [
    ("axes: 3\n", "axes: expected a list"),
    ("axes:\n  - {path: a.b}\n", "exactly one of values, range or distribution"),
    ("axes:\n  - {path: a.b, distribution: {kind: normal, mean: 1}}\n", "distribution: expected kind"),
    ("axes:\n  - {path: a.b, distribution: {kind: normal, mean: 1, std: 1}}\n", "samples: axes with a distribution"),
    ("axes:\n  - zip: [{path: a, values: [1, 2]}, {path: b, values: [1]}]\n", "different lengths"),
    ("colour: red\n", "colour: unknown key"),
])
def test_bad_sweep_files_are_one_line_errors(tmp_path, text, expected):
    with pytest.raises(ConfigError, match=expected) as err:
        load_sweep(_write(tmp_path, text))
    assert "\n" not in str(err.value)


def test_small_sweep_runs_resumes_and_isolates_a_bad_point(tmp_path):
    """Four S1 points (one invalid: a negative corner speed) on 2 workers: three completed rows and one
    'invalid' row; run again: nothing is recomputed and the table is the same."""
    import pyarrow.parquet as pq

    from netsim.sweep.run import run_sweep

    sw = load_sweep(_write(tmp_path, """set: [sim.duration=0.2, sim.timestep=1.0e-3, output.period=0.02]
axes:
  - {path: ejection.corner_speed, values: [1.0, 2.0, 3.0, -1.0]}
"""))
    out = tmp_path / "out"
    first = run_sweep(sw, out, workers=2)
    assert first["run"] == 4 and first["skipped"] == 0
    t = pq.read_table(out / "results.parquet").to_pylist()
    assert [r["status"] for r in t] == ["completed", "completed", "completed", "invalid"], t
    assert "ejection.corner_speed" in t[3]["message"]
    assert all(r["mouth_area_max_ratio"] > 0 for r in t[:3])
    stamps = {p: (p / "result.json").stat().st_mtime_ns for p in (out / "points").iterdir()}
    again = run_sweep(sw, out, workers=2)
    assert again["run"] == 0 and again["skipped"] == 4
    assert stamps == {p: (p / "result.json").stat().st_mtime_ns for p in (out / "points").iterdir()}
    assert pq.read_table(out / "results.parquet").to_pylist() == t
    assert (out / "results.csv").read_text().count("\n") == 5


def test_sweep_plot_heatmap_from_a_results_table(tmp_path):
    """A 2 x 2 grid's results become one heatmap per metric."""
    from netsim.sweep.plots import sweep_plots
    from netsim.sweep.run import run_sweep

    sw = load_sweep(_write(tmp_path, """set: [sim.duration=0.2, sim.timestep=1.0e-3, output.period=0.02]
axes:
  - {path: ejection.corner_speed, values: [1.0, 2.0]}
  - {path: ejection.shooting_angle_deg, values: [30.0, 45.0]}
metrics: [mouth_area_max_ratio, distance_travelled_m]
"""))
    run_sweep(sw, tmp_path / "out", workers=1)
    files = sweep_plots(tmp_path / "out")
    assert sorted(f.name for f in files) == ["distance_travelled_m.png", "mouth_area_max_ratio.png"]
    assert all(f.stat().st_size > 1000 for f in files)
