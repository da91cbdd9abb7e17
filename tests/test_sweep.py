"""Sweep files: expansion (pure, no physics) and a small resumable, failure-isolated run."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from conftest import assert_drawn

from netsim.config import ConfigError
from netsim.config_io import load_config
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
    sw = load_sweep(
        _write(
            tmp_path,
            """axes:
  - {path: ejection.corner_speed, values: [1.0, 2.0, 3.0]}
  - zip:
      - {path: net.corner_mass, values: [0.1, 0.5]}
      - {path: ejection.net_speed, values: [0.0, 1.0]}
""",
        )
    )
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


@pytest.mark.parametrize(
    "text, expected",
    [
        ("axes: 3\n", "axes: expected a list"),
        ("axes:\n  - {path: a.b}\n", "exactly one of values, range or distribution"),
        ("axes:\n  - {path: a.b, distribution: {kind: normal, mean: 1}}\n", "distribution: expected kind"),
        (
            "axes:\n  - {path: a.b, distribution: {kind: normal, mean: 1, std: 1}}\n",
            "samples: axes with a distribution",
        ),
        ("axes:\n  - zip: [{path: a, values: [1, 2]}, {path: b, values: [1]}]\n", "different lengths"),
        ("colour: red\n", "colour: unknown key"),
    ],
)
def test_bad_sweep_files_are_one_line_errors(tmp_path, text, expected):
    with pytest.raises(ConfigError, match=expected) as err:
        load_sweep(_write(tmp_path, text))
    assert "\n" not in str(err.value)


def test_small_sweep_runs_resumes_and_isolates_a_bad_point(tmp_path):
    """Four S1 points (one invalid: a negative corner speed) on 2 workers: three completed rows and one
    'invalid' row; run again: nothing is recomputed and the table is the same."""
    import pyarrow.parquet as pq

    from netsim.sweep.run import run_sweep

    sw = load_sweep(
        _write(
            tmp_path,
            """set: [sim.duration=0.2, sim.timestep=1.0e-3, output.period=0.02]
axes:
  - {path: ejection.corner_speed, values: [1.0, 2.0, 3.0, -1.0]}
""",
        )
    )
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

    sw = load_sweep(
        _write(
            tmp_path,
            """set: [sim.duration=0.2, sim.timestep=1.0e-3, output.period=0.02]
axes:
  - {path: ejection.corner_speed, values: [1.0, 2.0]}
  - {path: ejection.shooting_angle_deg, values: [30.0, 45.0]}
metrics: [mouth_area_max_ratio, distance_travelled_m]
""",
        )
    )
    run_sweep(sw, tmp_path / "out", workers=1)
    files = sweep_plots(tmp_path / "out")
    assert sorted(f.name for f in files) == ["distance_travelled_m.png", "mouth_area_max_ratio.png"]
    for f in files:
        assert_drawn(f)


# points of ~1.5 s each, so that the kill finds workers in the middle of a point
_KILL_SWEEP = """set: [sim.duration=6.0, sim.timestep=2.5e-4, output.period=0.02]
axes:
  - {path: ejection.corner_speed, values: [0.6, 0.8, 1.0, 1.2, 1.4, 1.6, 1.8, 2.0, 2.2, -1.0]}
"""


def _finished(out: Path) -> dict:
    """{point folder: (result.json mtime, bytes)} of the finished points."""
    pts = out / "points"
    return {
        p.name: ((p / "result.json").stat().st_mtime_ns, (p / "result.json").read_bytes())
        for p in (pts.iterdir() if pts.is_dir() else [])
        if (p / "result.json").is_file()
    }


def _children(pid: int) -> list[int]:
    """Live (not zombie) processes whose parent is ``pid`` (Linux /proc)."""
    out = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid and fields[0] != "Z":
            out.append(int(stat.parent.name))
    return out


def _alive(pid: int) -> bool:
    try:
        return (Path("/proc") / str(pid) / "stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


@pytest.mark.slow  # a scenario-length run or a process-kill regression: the slow tier
@pytest.mark.skipif(not Path("/proc/self/stat").is_file(), reason="needs Linux /proc to watch the workers")
@pytest.mark.parametrize("how", ["SIGTERM", "SIGKILL"])
def test_killed_sweep_restarts_without_recomputing_or_losing_rows(tmp_path, how):
    """`netsim sweep` on 2 workers, killed once a few points have finished; no worker survives the
    driver (no point is written after the kill), and the restart runs only the unfinished points:
    every finished result.json is byte- and mtime-identical, the table has one row per point (ten,
    one of them the deliberately invalid point as a failed row), no key twice."""
    import signal
    import subprocess
    import sys
    import time

    import pyarrow.parquet as pq

    sweep = _write(tmp_path, _KILL_SWEEP)
    out = tmp_path / "out"
    cmd = [
        sys.executable,
        "-c",
        "from netsim.cli import main; main()",
        "sweep",
        str(sweep),
        "--out",
        str(out),
        "--workers",
        "2",
    ]
    err_file = tmp_path / "stderr.txt"
    with err_file.open("w") as err_out:  # a file, not a pipe: an orphaned worker must not hold the test up
        proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=err_out, text=True)
    deadline = time.monotonic() + 120
    while len(_finished(out)) < 3 and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    assert proc.poll() is None, f"the sweep ended before it could be killed: {err_file.read_text()}"
    workers = _children(proc.pid)
    assert len(workers) >= 2, workers
    proc.send_signal(getattr(signal, how))
    proc.wait(timeout=60)
    err = err_file.read_text()
    if how == "SIGTERM":
        assert proc.returncode == 130, (proc.returncode, err)
        assert "run the same command again to resume" in err, err
        rows = pq.read_table(out / "results.parquet").to_pylist()
        assert len(rows) == 10 and "pending" in {r["status"] for r in rows}, [r["status"] for r in rows]
        # a point stopped mid-run is unfinished, not a result (its run reports 'interrupted')
        assert "interrupted" not in {json.loads(f.read_text())["status"] for f in out.glob("points/*/result.json")}
        time.sleep(0.2)
    else:
        assert proc.returncode == -signal.SIGKILL
        time.sleep(1.5)  # the workers' parent watch (0.5 s period) has ended them by now
    assert not [w for w in workers if _alive(w)], f"workers {workers} outlived the driver ({how})"
    before = _finished(out)
    time.sleep(1.0)
    assert _finished(out) == before, "a worker went on writing points after the driver was killed"
    assert 3 <= len(before) < 10, len(before)

    again = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert again.returncode == 0, again.stderr
    after = _finished(out)
    assert {k: after[k] for k in before} == before, "a finished point was recomputed"
    rows = pq.read_table(out / "results.parquet").to_pylist()
    assert len(rows) == 10 and len({r["key"] for r in rows}) == 10
    statuses = [r["status"] for r in rows]
    assert statuses.count("completed") == 9 and statuses.count("invalid") == 1, statuses
    assert f"{10 - len(before)} run now" in again.stdout, again.stdout


@pytest.mark.slow  # a scenario-length run or a process-kill regression: the slow tier
def test_dask_local_cluster_gives_the_process_pools_results(tmp_path):
    """The same six deployments (one invalid) through a process pool and through a local Dask cluster
    (LocalCluster, 2 worker processes, started by run_sweep): identical tables, metric for metric
    (the runs are deterministic, so any difference would be the executor's)."""
    pytest.importorskip("distributed")
    import pyarrow.parquet as pq

    from netsim.sweep.run import run_sweep

    sw = load_sweep(
        _write(
            tmp_path,
            """set: [sim.duration=0.3, sim.timestep=1.0e-3, output.period=0.02]
axes:
  - {path: ejection.corner_speed, values: [1.0, 2.0, -1.0]}
  - {path: ejection.shooting_angle_deg, values: [30.0, 45.0]}
""",
        )
    )
    run_sweep(sw, tmp_path / "pool", workers=2, executor="process")
    run_sweep(sw, tmp_path / "dask", workers=2, executor="dask")
    skip = {"wall_time_s"}  # the one column that may differ: the runs' own timing
    pool, dask = (
        [
            {k: v for k, v in r.items() if k not in skip}
            for r in pq.read_table(tmp_path / d / "results.parquet").to_pylist()
        ]
        for d in ("pool", "dask")
    )
    assert [r["status"] for r in pool] == ["completed"] * 4 + ["invalid"] * 2, [r["status"] for r in pool]
    assert all(r["mouth_area_max_ratio"] > 0 for r in pool[:4])
    assert pool == dask, [(a, b) for a, b in zip(pool, dask) if a != b]


def test_list_elements_variants_and_labels(tmp_path):
    """``a.b[k]`` sets one element (the others keep the base's), ``variants`` applies base-config
    variants, ``label.*`` is a column only; bad forms are one-line errors."""
    from netsim.sweep.run import plan

    base = tmp_path / "base.yaml"
    base.write_text(
        (ROOT / "configs/deploy_5m.yaml").read_text()
        + "\nvariants:\n  fast: {ejection.corner_speed: 4.0}\n  wide: {ejection.shooting_angle_deg: 60.0}\n"
    )
    sw = tmp_path / "s.yaml"
    sw.write_text(f"""base: {base}
axes:
  - zip:
      - {{path: label.case, values: [plain, fast, fast_wide]}}
      - {{path: variants, values: [[], fast, [fast, wide]]}}
  - {{path: "ejection.perturbation.corner_speed_factors[2]", values: [0.9]}}
  - {{path: "ejection.perturbation.net_offset[0]", values: [0.001]}}
""")
    planned = plan(load_sweep(sw))
    cfgs = [r for _, _, r in planned]
    assert [c["ejection"]["corner_speed"] for c in cfgs] == [2.5, 4.0, 4.0]
    assert [c["ejection"]["shooting_angle_deg"] for c in cfgs] == [36.87, 36.87, 60.0]
    assert all(c["ejection"]["perturbation"]["corner_speed_factors"] == [1.0, 1.0, 0.9, 1.0] for c in cfgs)
    assert all(c["ejection"]["perturbation"]["net_offset"] == [0.001, 0.0, 0.0] for c in cfgs)
    assert [p.params["label.case"] for p, _, _ in planned] == ["plain", "fast", "fast_wide"]
    assert len({k for _, k, _ in planned}) == 3
    for axis, expected in [
        ('{path: "ejection.corner_speed[0]", values: [1.0]}', "not a list"),
        ('{path: "ejection.perturbation.net_offset[3]", values: [1.0]}', "beyond the list"),
        ('{path: "ejection.net_offset[x]", values: [1.0]}', "key.path[index]"),
        ("{path: variants, values: [3]}", "a name or a list of names"),
    ]:
        sw.write_text(f"base: {base}\naxes:\n  - {axis}\n")
        with pytest.raises(ConfigError, match=expected.replace("[", r"\[")) as err:
            plan(load_sweep(sw))
        assert "\n" not in str(err.value)


def test_growing_a_monte_carlo_study_keeps_its_first_samples(tmp_path):
    """Samples are drawn sample by sample: 20 samples start with the 5 of the 5-sample study, so a grown
    study skips the points already run."""
    text = """seed: 7
samples: {n}
axes:
  - {{path: ejection.corner_speed, distribution: {{kind: normal, mean: 2.5, std: 0.01}}}}
  - {{path: ejection.shooting_angle_deg, distribution: {{kind: uniform, low: 30, high: 40}}}}
"""
    small = expand(load_sweep(_write(tmp_path, text.format(n=5))))
    big = expand(load_sweep(_write(tmp_path, text.format(n=20))))
    assert [p.params for p in big[:5]] == [p.params for p in small]


def test_monte_carlo_summary_and_robustness_table():
    """The summary's interval is Student's for the mean; a missing event counts as a run without it;
    the robustness table marks envelopment by its time and the rest by their flags."""
    from scipy.stats import t

    from netsim.sweep.plots import monte_carlo_summary, robustness_rows

    rng = np.random.default_rng(3)
    vals = rng.normal(5.0, 0.1, 30)
    rows = [{"label.m": "a", "closure_s": float(v)} for v in vals] + [{"label.m": "b", "closure_s": None}] * 4
    a, b = monte_carlo_summary(rows, ["label.m"], "closure_s")
    assert (a["runs"], a["events"], b["runs"], b["events"]) == (30, 30, 4, 0)
    assert abs(a["ci95_half"] - t.ppf(0.975, 29) * vals.std(ddof=1) / np.sqrt(30)) < 1e-12
    lines = robustness_rows(
        [
            {
                "label.case": "nominal",
                "envelopment_s": 9.4,
                "sufficient_for_closure": True,
                "slip_off": False,
                "fly_away": True,
                "status": "completed",
                "message": "",
            }
        ],
        ["label.case"],
    )
    assert lines[2].startswith("| nominal | yes | yes | no | yes | ")


def test_the_net_model_does_not_depend_on_the_blas_thread_count():
    """A process pool's workers run threaded BLAS, a Dask worker one thread (its nanny sets
    OPENBLAS_NUM_THREADS=1). The net's damping comes from its lowest elastic frequency (an eigenvalue
    problem), which threaded LAPACK changes by ~1e-12, enough for a chaotic deployment to differ
    visibly: built under 1 and 2 BLAS threads, the thread damping must be bit-identical."""
    import os
    import subprocess
    import sys

    code = (
        "from netsim.config_io import load_config; from netsim.net.model import build_square_net; "
        "import sys; sys.stdout.write(build_square_net(load_config('configs/deploy_5m_fine.yaml')).damping.tobytes().hex())"
    )
    outs = {}
    for threads in ("1", "2"):
        env = {**os.environ, "OPENBLAS_NUM_THREADS": threads, "OMP_NUM_THREADS": threads}
        outs[threads] = subprocess.run(
            [sys.executable, "-c", code], env=env, cwd=ROOT, capture_output=True, text=True, check=True
        ).stdout
    assert outs["1"] and outs["1"] == outs["2"], "thread damping differs between 1 and 2 BLAS threads"


@pytest.mark.slow  # resolves every shipped study's points: the slow tier
def test_shipped_studies_resolve_and_share_their_draws():
    """Every point of the shipped capture studies is a valid config: the S5 robustness list (26 cases,
    scenario 2 through its variant) and the S4 Monte-Carlo, whose reference-engine sweep draws the
    MuJoCo sweep's first samples (the same perturbation per sample index)."""
    from netsim.sweep.run import plan

    robust = plan(load_sweep(ROOT / "configs/sweeps/robustness.yaml"))
    assert len(robust) == 26 and all(r is not None for _, _, r in robust)
    assert len({k for _, k, _ in robust}) == 26
    s2 = [r for p, _, r in robust if p.params["label.scenario"] == 2]
    assert all(r["target"]["angular_velocity_deg_s"] == [0.0, 5.0, 0.0] for r in s2)
    mc = plan(load_sweep(ROOT / "configs/sweeps/capture_cylinder_mc.yaml"))
    ref = plan(load_sweep(ROOT / "configs/sweeps/capture_cylinder_mc_reference.yaml"))
    assert len(mc) == 4 * 100 and all(r is not None for _, _, r in mc + ref)
    drawn = [c for c in mc[0][0].params if "[" in c]
    assert len(drawn) == 6
    for p, _, r in ref[:3]:
        assert r["engine"] == "reference"
        assert {c: p.params[c] for c in drawn} == {c: mc[p.sample][0].params[c] for c in drawn}


@pytest.mark.parametrize(
    "table, expected",
    [
        ("table: {columns: [{label: a, value: sample}]}", "table.title: a table needs a title"),
        ("table: {title: t, columns: [{label: a}]}", r"table.columns\[0\]: expected \{label, value, format\}"),
        ("table: {title: t, columns: [{label: a, value: nowhere}]}", "'nowhere' is not a results column"),
        ("table: {title: t, columns: [{label: a, value: sample, format: '{:.2q}'}]}", "neither a Python format"),
        ("table: {title: t, columns: [{label: a, value: sample}], figure: {kind: pie}}", "table.figure.kind"),
        (
            "table: {title: t, columns: [{label: a, value: sample}], figure: {kind: probabilities}}",
            "needs table.probabilities",
        ),
    ],
)
def test_bad_table_sections_are_one_line_errors(tmp_path, table, expected):
    text = "axes:\n  - {path: ejection.corner_speed, values: [1.0]}\nmetrics: [mouth_area_max_ratio]\n" + table + "\n"
    with pytest.raises(ConfigError, match=expected) as err:
        load_sweep(_write(tmp_path, text))
    assert "\n" not in str(err.value)


def test_wilson_interval_and_outcome_probabilities():
    """The Wilson score interval against its closed form at k = 0, 7 and n of 20; each group counts
    every outcome seen in any group (zeros included); a failed draw is an outcome, not dropped."""
    from netsim.sweep.table import outcome_probabilities, wilson

    z = 1.959964
    lo, hi = wilson(0, 20)
    assert lo == 0.0 and abs(hi - z * z / (20 + z * z)) < 1e-12, hi  # k = 0: centre and half-width coincide
    lo, hi = wilson(7, 20)
    p, n = 0.35, 20
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * np.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    assert abs(lo - (centre - half)) < 1e-12 and abs(hi - (centre + half)) < 1e-12
    rows = (
        [{"label.c": "a", "captured": True, "status": "completed"}] * 3
        + [{"label.c": "a", "captured": False, "status": "completed"}]
        + [
            {"label.c": "b", "captured": True, "status": "completed"},
            {"label.c": "b", "captured": None, "status": "diverged"},
            {"label.c": "b", "captured": None, "status": "pending"},
        ]
    )
    a, b = outcome_probabilities(rows, ["label.c"], "captured")
    assert a["draws"] == 4 and a["outcomes"]["yes"][:2] == (3, 0.75) and a["outcomes"]["no"][0] == 1
    assert b["outcomes"]["no"][0] == 0 and b["outcomes"]["run diverged"][0] == 1
    assert b["draws"] == 2 and b["pending"] == 1 and "run pending" not in b["outcomes"], b  # not run: apart


def test_declared_table_renders_every_point_and_a_figure(tmp_path):
    """A sweep with a table: section: sweep-plot writes <name>.md with one row per point (an invalid
    point too, with its message) in the declared formats, and the declared bar figure."""
    from netsim.sweep.plots import sweep_plots
    from netsim.sweep.run import run_sweep

    sw = load_sweep(
        _write(
            tmp_path,
            """name: tiny
set: [sim.duration=0.2, sim.timestep=1.0e-3, output.period=0.02]
axes:
  - zip:
      - {path: label.case, values: [slow, fast, bad]}
      - {path: ejection.corner_speed, values: [1.0, 2.0, -1.0]}
metrics: [mouth_area_max_ratio, distance_travelled_m]
table:
  title: "tiny: two speeds"
  columns:
    - {label: case, value: label.case}
    - {label: "v [m/s]", value: ejection.corner_speed, format: "{:.1f}"}
    - {label: A_max/L², value: mouth_area_max_ratio, format: "{:.4f}"}
    - {label: status, value: status}
  figure: {kind: bars, group: label.case, values: [mouth_area_max_ratio]}
""",
        )
    )
    run_sweep(sw, tmp_path / "out", workers=1)
    files = {f.name: f for f in sweep_plots(tmp_path / "out")}
    assert {"tiny.md", "tiny.png"} <= set(files), files
    md = files["tiny.md"].read_text().splitlines()
    rows = [line for line in md if line.startswith("| ") and not line.startswith("| case")]
    assert len(rows) == 3, md
    import pyarrow.parquet as pq

    res = pq.read_table(tmp_path / "out" / "results.parquet").to_pylist()
    assert rows[0] == f"| slow | 1.0 | {res[0]['mouth_area_max_ratio']:.4f} | completed |", rows[0]
    assert rows[2].startswith("| bad | -1.0 | — | invalid: "), rows[2]
    import mujoco

    # the table says which MuJoCo ran its points (the invalid point ran nothing)
    assert res[0]["mujoco_version"] == mujoco.__version__ and res[2]["mujoco_version"] is None, res
    assert any(line.endswith(f"; MuJoCo {mujoco.__version__}.") for line in md), md[:4]
    # a page quotes the table inside its marked block, and keeps the rest as it was
    from netsim.sweep.plots import embed_table

    page = tmp_path / "page.md"
    page.write_text("intro\n<!-- sweep-table: tiny -->\nold table\n<!-- /sweep-table -->\nafter\n")
    embed_table(tmp_path / "out", page)
    text = page.read_text()
    assert (
        text.startswith("intro\n<!-- sweep-table: tiny -->\n### tiny: two speeds")
        and text.endswith("<!-- /sweep-table -->\nafter\n")
        and "old table" not in text
    ), text
    with pytest.raises(ValueError, match="no block <!-- sweep-table: tiny -->"):
        page.write_text("no block here\n")
        embed_table(tmp_path / "out", page)


def test_a_base_axis_spans_configs_with_their_own_variants():
    """closures.yaml runs S8 and S10 from their own configs: each point resolves from its base, with
    that config's variants (source_closure exists in both), and the source pull is swept."""
    from netsim.sweep.run import plan

    pts = plan(load_sweep(ROOT / "configs/sweeps/closures.yaml"))
    assert len(pts) == 16 and all(r is not None for _, _, r in pts)
    by = {
        (p.params["label.scenario"], p.params["label.closure"], p.params["closing.source_force"]): r for p, _, r in pts
    }
    assert by[("S10 asteroid", "source", 3.0)]["target"]["asset"] == "asteroid_bennu_like"
    assert by[("S10 asteroid", "source", 3.0)]["closing"] == {
        **by[("S10 asteroid", "cords", 1.0)]["closing"],
        "model": "source",
        "source_force": 3.0,
    }
    assert by[("S8 corner only", "cords", 1.0)]["closing"]["kind"] == "corner"
    assert by[("S8 safety 1 (300 s)", "source", 1.0)]["sim"]["duration"] == 300.0


@pytest.mark.slow  # a scenario-length run or a process-kill regression: the slow tier
def test_every_shipped_sweep_file_plans():
    """Every sweep under configs/sweeps/ loads (its table section checked) and every point is a valid
    config of its base."""
    from netsim.sweep.run import plan

    files = sorted((ROOT / "configs/sweeps").glob("*.yaml"))
    assert len(files) >= 10
    for f in files:
        bad = [p.params for p, _, r in plan(load_sweep(f)) if r is None]
        assert not bad, (f.name, bad[:2])


def test_remeasure_recomputes_metrics_from_kept_logs(tmp_path):
    """--remeasure on an unchanged code base gives the table it had (every metric is a function of the
    log), keeps what only the run knew (wall time), and counts a point that kept no log."""
    import pyarrow.parquet as pq

    from netsim.sweep.run import remeasure, run_sweep

    sw = load_sweep(
        _write(
            tmp_path,
            """set: [sim.duration=0.2, sim.timestep=1.0e-3, output.period=0.02]
axes:
  - {path: ejection.corner_speed, values: [1.0, 2.0]}
metrics: [mouth_area_max_ratio, distance_travelled_m]
""",
        )
    )
    out = tmp_path / "out"
    run_sweep(sw, out, workers=1, keep_logs=True)
    before = pq.read_table(out / "results.parquet").to_pylist()
    first = next((out / "points").iterdir())
    (first / "run.mcap").unlink()
    counts = remeasure(sw, out, workers=1)
    assert counts == {"points": 2, "remeasured": 1, "without_log": 1}, counts
    after = pq.read_table(out / "results.parquet").to_pylist()
    assert after == before, (before, after)
    # a folder whose name (its resolved config's hash) no longer matches, as after a changed default:
    # the table and --remeasure still find it by the point it records (point.json)
    moved = first.parent / "0000000000000000"
    first.rename(moved)
    again = remeasure(sw, out, workers=1)
    assert again == {"points": 2, "remeasured": 1, "without_log": 1}, again
    rows = pq.read_table(out / "results.parquet").to_pylist()
    assert [r["status"] for r in rows] == ["completed", "completed"], rows
    assert moved.name in {r["key"] for r in rows}


def test_remeasure_judges_kept_logs_by_another_capture_threshold_into_another_table(tmp_path):
    """--remeasure --set capture.envelopment_threshold=X --into DIR: S4's net on the cylinder (3 s) reaches a
    capture-quality index of M; judged at a threshold above M nothing is enveloped, below it envelopment
    starts no later than at the recorded 0.8. The recorded table stays as it was, and a path outside the
    capture thresholds is a one-line error."""
    import pyarrow.parquet as pq

    from netsim.sweep.run import capture_overrides, remeasure, run_sweep

    path = tmp_path / "cyl.yaml"
    path.write_text(
        f"""base: {ROOT / "configs/capture_cylinder.yaml"}
set: [engine=mujoco, sim.duration=3.0, sim.timestep=1.0e-3, output.period=0.02]
axes:
  - {{path: ejection.corner_speed, values: [2.0]}}
metrics: [max_capture_quality, envelopment_s_quality_index]
"""
    )
    sw = load_sweep(path)
    out = tmp_path / "out"
    run_sweep(sw, out, workers=1, keep_logs=True)
    recorded = pq.read_table(out / "results.parquet").to_pylist()
    (row,) = recorded
    top, t_env = row["max_capture_quality"], row["envelopment_s_quality_index"]
    assert t_env is not None and 0.8 <= top < 0.99, row  # the case needs an envelopment below a reachable index

    def judged(threshold: float, name: str) -> dict:
        counts = remeasure(
            sw, out, overrides=capture_overrides([f"capture.envelopment_threshold={threshold}"]), into=tmp_path / name
        )
        assert counts == {"points": 1, "remeasured": 1, "without_log": 0}, counts
        (r,) = pq.read_table(tmp_path / name / "results.parquet").to_pylist()
        return r

    above = judged(round(top + 0.01, 4), "above")
    assert above["envelopment_s_quality_index"] is None, f"enveloped at an index above the run's peak {top:.4f}"
    below = judged(0.5, "below")
    assert below["envelopment_s_quality_index"] is not None and below["envelopment_s_quality_index"] <= t_env, (
        below["envelopment_s_quality_index"],
        t_env,
    )
    assert below["max_capture_quality"] == pytest.approx(top, rel=1e-12), "the index does not depend on the threshold"
    assert pq.read_table(out / "results.parquet").to_pylist() == recorded, "the recorded table changed"
    for bad, says in [
        ("sim.timestep=1e-3", "only the capture thresholds"),
        ("capture.nope=1", "only the capture thresholds"),
        ("capture.envelopment_threshold=high", "a valid number"),
        ("capture.envelopment_threshold=1.5", "less than or equal to 1"),
    ]:
        with pytest.raises(ConfigError) as err:
            capture_overrides([bad])
        assert says in str(err.value) and "\n" not in str(err.value), str(err.value)
    with pytest.raises(ConfigError, match="--into"):
        remeasure(sw, out, overrides={"envelopment_threshold": 0.7})


def test_a_field_of_a_list_element_and_a_sweep_that_resumes_a_state(tmp_path):
    """``a.b[k].f`` sets one field of a mapping element (its other fields and the other elements stay);
    ``from:`` makes every point resume the same checkpoint, which belongs in the point's key; each point
    then continues that state (its log starts where the checkpoint is)."""
    from netsim.config_io import load_config
    from netsim.log.reader import read_log
    from netsim.sim.simulate import simulate
    from netsim.sweep.run import plan, run_sweep

    base = ROOT / "configs/deploy_tether_22m.yaml"
    quick = ["net.nodes_per_side=5", "sim.duration=0.2", "output.progress=false"]
    simulate(load_config(base, quick), tmp_path / "start")
    sched = "[{start: 0.0, mode: station_keeping}, {start: 0.25, mode: burn, thrust: 1.0, ramp: 0.0}]"

    def write(body: str) -> Path:
        path = tmp_path / "resumed.yaml"
        path.write_text(body)
        return path

    text = f"""base: {base}
set: [{", ".join(quick[:1])}, sim.duration=0.3, chaser.propulsion.enabled=true, "chaser.propulsion.schedule={sched}"]
axes:
  - {{path: "chaser.propulsion.schedule[1].thrust", values: [2.0, 5.0]}}
"""
    plain = plan(load_sweep(write(text)))
    phases = [r["chaser"]["propulsion"]["schedule"] for _, _, r in plain]
    assert [p[1]["thrust"] for p in phases] == [2.0, 5.0]
    assert all(p[1]["start"] == 0.25 and p[1]["mode"] == "burn" and p[0]["mode"] == "station_keeping" for p in phases)
    sw = write(f"from: {tmp_path / 'start'}\n" + text)
    resumed = plan(load_sweep(sw))
    assert {k for _, k, _ in resumed}.isdisjoint(k for _, k, _ in plain), "the resumed state is not in the key"
    counts = run_sweep(load_sweep(sw), tmp_path / "out", keep_logs=True)
    assert counts["run"] == 2 and counts["failed_now"] == 0, counts
    for _, k, _ in resumed:
        log = read_log(tmp_path / "out" / "points" / k / "run.mcap")
        assert log.t[0] > 0.19, f"point {k} did not resume the 0.2 s state (first sample {log.t[0]} s)"
    with pytest.raises(ConfigError, match="from"):  # read and planned before its state exists; refused when run
        run_sweep(load_sweep(write(f"from: {tmp_path / 'nowhere'}\n" + text)), tmp_path / "out2")
    bad = text.replace("schedule[1].thrust", "schedule[1].thrusts")
    with pytest.raises(ConfigError, match="no field thrusts"):
        plan(load_sweep(write(bad)))


@pytest.mark.slow  # runs and resumes a sweep of checkpointed points
def test_a_from_axis_resumes_each_point_from_its_own_state(tmp_path):
    """A ``from`` axis gives each point its own state: zipped with a label, the two points resume two runs
    that ended at different times, each log starts at its own state's time, and a missing state is refused
    when the sweep runs (a shipped sweep plans on a clean clone, before its captures are run)."""
    from netsim.config_io import load_config
    from netsim.log.reader import read_log
    from netsim.sim.simulate import simulate
    from netsim.sweep.run import plan, run_sweep

    base = ROOT / "configs/deploy_tether_22m.yaml"
    quick = ["net.nodes_per_side=5", "output.progress=false"]
    simulate(load_config(base, quick + ["sim.duration=0.1"]), tmp_path / "early")
    simulate(load_config(base, quick + ["sim.duration=0.2"]), tmp_path / "late")
    path = tmp_path / "states.yaml"
    body = f"""base: {base}
set: [net.nodes_per_side=5, sim.duration=0.3, output.progress=false]
axes:
  - zip:
      - {{path: label.state, values: [early, late]}}
      - {{path: from, values: [{tmp_path / "early"}, {tmp_path / "late"}]}}
"""
    path.write_text(body)
    planned = plan(load_sweep(path))
    assert [p.resume_from for p, _, _ in planned] == [str(tmp_path / "early"), str(tmp_path / "late")]
    assert planned[0][1] != planned[1][1], "two states, one key"
    counts = run_sweep(load_sweep(path), tmp_path / "out", keep_logs=True)
    assert counts["run"] == 2 and counts["failed_now"] == 0, counts
    starts = [read_log(tmp_path / "out" / "points" / k / "run.mcap").t[0] for _, k, _ in planned]
    assert starts == pytest.approx([0.1, 0.2], abs=1e-6), f"the points resumed at {starts} s"
    path.write_text(body.replace(str(tmp_path / "late"), str(tmp_path / "nowhere")))
    with pytest.raises(ConfigError, match="from"):
        run_sweep(load_sweep(path), tmp_path / "out2")


def test_a_point_key_ignores_the_variants_it_does_not_apply(tmp_path):
    """Editing a base-file variant that a point does not apply keeps the point's key (its results stay
    done); editing the one it applies changes it."""
    from netsim.sweep.run import plan

    text = (ROOT / "configs/deploy_tether_22m.yaml").read_text()
    assert "  drum_spool: {winch.spool: drum}" in text
    base = tmp_path / "base.yaml"
    sweep = tmp_path / "s.yaml"
    sweep.write_text(f"base: {base}\naxes:\n  - {{path: variants, values: [[], [fast]]}}\n")

    def keys(fast_speed: float, unused_spool: str) -> list[str]:
        base.write_text(
            text.replace(
                "  drum_spool: {winch.spool: drum}",
                f"  drum_spool: {{winch.spool: {unused_spool}}}\n  fast: {{ejection.corner_speed: {fast_speed}}}",
            )
        )
        return [k for _, k, _ in plan(load_sweep(sweep))]

    a = keys(3.0, "drum")
    assert keys(3.0, "static") == a, "an unapplied variant's definition moved the keys"
    b = keys(3.5, "drum")
    assert b[0] == a[0] and b[1] != a[1], "the applied variant's edit must change its point's key only"
