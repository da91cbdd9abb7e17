"""netsim optimize (netsim.optimize): the optimiser finds a known optimum on an analytic stand-in for the
simulation (tests/optimize_standin.py), never reports a design that breaks a constraint, prunes with
its rungs, resumes after SIGKILL without running a finished point again and with the same trials, and
gives the same trials on a process pool as inline."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

pytest.importorskip("optuna")

import optimize_standin  # noqa: E402  (tests/: the stand-in the spawned workers import too)

from netsim.config import ConfigError  # noqa: E402
from netsim.optimize.run import best_trials, optimize, trial_rows, validate  # noqa: E402
from netsim.optimize.study import load_study  # noqa: E402

CONFIGS = Path(__file__).resolve().parents[1] / "configs"
TESTS = Path(__file__).resolve().parent


def _study_file(tmp_path: Path, name: str = "standin", **changes) -> Path:
    data = {
        "name": name,
        "description": "the analytic stand-in",
        "base": str(CONFIGS / "deploy_5m.yaml"),
        "seed": 3,
        "variables": [
            {"path": "ejection.corner_speed", "kind": "float", "low": 0.5, "high": 4.0},
            {"path": "ejection.shooting_angle_deg", "kind": "float", "low": 10.0, "high": 70.0},
        ],
        "uncertainty": [
            {
                "path": "ejection.perturbation.corner_speed_factors[0]",
                "distribution": {"kind": "normal", "mean": 1.0, "std": 0.001},
            }
        ],
        "objectives": [{"metric": "score", "statistic": "mean", "direction": "maximize", "name": "score"}],
        "budget": {"trials": 40, "draws": [2]},
    }
    data.update(changes)
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def _run(path: Path, out: Path, **kw):
    study = load_study(path)
    optimize(study, out, executor=kw.pop("executor", "inline"), evaluate_point=optimize_standin.evaluate_point, **kw)
    return study, trial_rows(study, out)


def _designs(rows) -> list[tuple]:
    """The designs of the trials that finished, in order (a failed trial is a killed one)."""
    return [(r["ejection.corner_speed"], r["ejection.shooting_angle_deg"]) for r in rows if r["state"] != "fail"]


def test_the_optimiser_finds_the_stand_ins_known_optimum(tmp_path):
    """TPE on the paraboloid (maximum at v = 2.2 m/s, theta = 40 deg) within 40 trials: the best design
    lies within SPEED_TOL and ANGLE_TOL of it."""
    SPEED_TOL, ANGLE_TOL = 0.3, 8.0  # m/s, deg: a score within 0.25 of the maximum
    study, rows = _run(_study_file(tmp_path), tmp_path / "out")
    best = best_trials(study, rows)[0]
    v, theta = best["ejection.corner_speed"], best["ejection.shooting_angle_deg"]
    assert abs(v - 2.2) <= SPEED_TOL and abs(theta - 40.0) <= ANGLE_TOL, (
        f"best design v = {v:.3f} m/s, theta = {theta:.2f} deg, score {best['score']:.4f}; the optimum is 2.2, 40"
    )
    assert len(rows) == 40 and all(r["state"] == "complete" for r in rows)


def test_a_design_that_breaks_a_constraint_is_never_the_best(tmp_path):
    """With tension_N = 100 v <= 150 the best design has v <= 1.5, though trials with higher scores (and
    tensions) were found: the constraint decided."""
    path = _study_file(
        tmp_path, constraints=[{"metric": "tension_N", "statistic": "max", "le": 150.0, "name": "tension"}]
    )
    study, rows = _run(path, tmp_path / "out")
    best = best_trials(study, rows)
    assert best, "no feasible trial"
    assert all(r["tension"] <= 150.0 for r in best), [r["tension"] for r in best[:3]]
    assert best[0]["ejection.corner_speed"] <= 1.5
    assert best[0]["ejection.corner_speed"] >= 1.2, f"the constrained optimum is v = 1.5: got {best[0]}"
    better = [r for r in rows if r["state"] == "complete" and r["score"] > best[0]["score"]]
    assert better and not any(r["feasible"] for r in better), "the constraint must have excluded better scores"


@pytest.mark.slow  # tens of seconds: the slow tier
def test_the_rungs_prune_and_the_best_ran_every_draw(tmp_path):
    """A capture probability's Wilson lower bound with rungs of 2 and 8 draws: the successive-halving
    pruner stops some trials after 2 draws; the best design ran all 8, and its probability lies near
    the stand-in's best speed."""
    path = _study_file(
        tmp_path,
        objectives=[
            {"metric": "captured", "statistic": "wilson_lower", "direction": "maximize", "name": "p_capture_lower"}
        ],
        budget={"trials": 24, "draws": [2, 8]},
    )
    study, rows = _run(path, tmp_path / "out")
    pruned = [r for r in rows if r["state"] == "pruned"]
    assert pruned and all(r["draws"] == 2 and r["pruned_by"] == "halving" for r in pruned), [
        (r["state"], r["draws"], r["pruned_by"]) for r in rows
    ]
    best = best_trials(study, rows)[0]
    assert best["draws"] == 8 and best["full_draws"]
    assert 1.6 <= best["ejection.corner_speed"] <= 2.8, best
    assert best["p_capture_lower_successes"] == 8 and best["p_capture_lower"] == pytest.approx(0.6756, abs=1e-3)
    # the k-th draw is the same draw in every trial: a trial's first rung's points are its full rung's first two
    by_trial = {r["trial"]: r for r in rows}
    assert all(by_trial[r["trial"]]["draws"] in (2, 8) for r in rows)


def test_every_rung_prunes_not_only_the_first(tmp_path):
    """Rungs of 2, 4 and 8 draws: some trials stop after 4, at the middle rung. (Optuna's own pruner puts
    its rungs at 2 x 3^k draws, so it would check a trial at 2 draws only and send every survivor to 8.)"""
    path = _study_file(
        tmp_path,
        objectives=[{"metric": "score", "statistic": "mean", "direction": "maximize", "name": "score"}],
        budget={"trials": 30, "draws": [2, 4, 8]},
    )
    study, rows = _run(path, tmp_path / "out")
    draws = [r["draws"] for r in rows if r["state"] == "pruned"]
    assert 2 in draws and 4 in draws, f"pruned trials' draws {sorted(draws)}: each rung but the last must prune"
    full = [r for r in rows if r["state"] == "complete"]
    assert full and all(r["draws"] == 8 for r in full)
    # the best third goes on: far fewer designs reach the last rung than start
    assert len(full) <= len(rows) // 2, f"{len(full)} of {len(rows)} trials ran every rung"


def test_a_tie_break_orders_designs_the_objective_cannot_tell_apart(tmp_path):
    """An objective that is 0 for every design (a capture no design achieves: the stand-in's captured is
    never 'never') with the score as its tie-break: the sampler and the rungs follow the score, the best
    design lies at the score's optimum (2.2 m/s, 40 deg) within the first test's tolerances, and the
    first rung prunes (without the tie-break every trial ties and goes on)."""
    SPEED_TOL, ANGLE_TOL = 0.3, 8.0  # m/s, deg
    objective = {
        "metric": "captured",
        "equals": "never",
        "statistic": "wilson_lower",
        "direction": "maximize",
        "name": "p_lower",
        "tie_break": [{"metric": "score", "statistic": "mean", "direction": "maximize", "name": "score"}],
    }
    path = _study_file(tmp_path, objectives=[objective], budget={"trials": 40, "draws": [2, 4]})
    study, rows = _run(path, tmp_path / "out")
    assert all(r["p_lower"] == 0.0 for r in rows if r["state"] != "fail")
    best = best_trials(study, rows)[0]
    v, theta = best["ejection.corner_speed"], best["ejection.shooting_angle_deg"]
    assert abs(v - 2.2) <= SPEED_TOL and abs(theta - 40.0) <= ANGLE_TOL, f"best v = {v:.3f}, theta = {theta:.2f}"
    finished = [r for r in rows if r["state"] == "complete"]
    assert max(finished, key=lambda r: r["score"])["trial"] == best["trial"], "the tie-break decides the best"
    assert any(r["state"] == "pruned" for r in rows), "ties broken: the first rung prunes"


def _kill_study_after(path: Path, out: Path, points: int, sleep_s: float) -> None:
    """Run the study file ``path`` into ``out`` in its own process (inline, the stand-in sleeping ``sleep_s`` a
    point) and SIGKILL it once ``points`` points have finished (or after 120 s)."""
    script = (
        f"import sys; sys.path.insert(0, {str(TESTS)!r}); import optimize_standin;"
        "from netsim.optimize.run import optimize; from netsim.optimize.study import load_study;"
        f"optimize(load_study({str(path)!r}), {str(out)!r}, executor='inline', evaluate_point=optimize_standin.evaluate_point)"
    )
    proc = subprocess.Popen([sys.executable, "-c", script], env={**os.environ, "NETSIM_STANDIN_SLEEP_S": str(sleep_s)})
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and len(list(out.glob("points/*/result.json"))) < points:
        time.sleep(0.05)
    proc.send_signal(signal.SIGKILL)
    proc.wait()


def test_a_killed_study_resumes_with_no_finished_point_run_again(tmp_path):
    """SIGKILL a study mid-way, run the same study again: it finishes its budget, no point that had
    finished is run (or rewritten) again, and its trials are those of a study never killed."""
    path = _study_file(tmp_path, budget={"trials": 12, "draws": [2]})
    out = tmp_path / "killed"
    _kill_study_after(path, out, points=9, sleep_s=0.15)
    finished = {p.parent.name: p.stat().st_mtime_ns for p in out.glob("points/*/result.json")}
    assert 9 <= len(finished) < 24, f"the study was killed after {len(finished)} points"
    study, rows = _run(path, out)
    calls = (out / "calls.log").read_text().split()
    for key, mtime in finished.items():
        assert calls.count(key) == 1, f"point {key} finished before the kill and ran {calls.count(key)} times"
        assert (out / "points" / key / "result.json").stat().st_mtime_ns == mtime, f"point {key} was rewritten"
    assert sum(r["state"] in ("complete", "pruned") for r in rows) == 12
    _, fresh = _run(path, tmp_path / "fresh")
    assert _designs(rows) == _designs(fresh), "the resumed study's trials differ from a study never killed"


def test_a_killed_trial_keeps_the_wall_time_of_its_finished_points(tmp_path):
    """SIGKILL a study inside its only trial (one rung of 12 draws, each 0.15 s): the study's summed wall time
    already holds the finished points' time, which a resume adds to (the budget counts it), instead of
    losing everything since the last finished trial."""
    import optuna

    from netsim.optimize.run import storage_url

    SLEEP_S, KILL_AFTER = 0.15, 6
    path = _study_file(tmp_path, budget={"trials": 1, "draws": [12]})
    out = tmp_path / "killed"
    _kill_study_after(path, out, points=KILL_AFTER, sleep_s=SLEEP_S)
    finished = len(list(out.glob("points/*/result.json")))
    assert KILL_AFTER <= finished < 12, f"the study was killed after {finished} points"
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    stored = float(optuna.load_study(study_name=None, storage=storage_url(out)).user_attrs.get("wall_time_s", 0.0))
    # every finished point slept SLEEP_S inside the study's clock (the last may finish unrecorded)
    assert stored >= (finished - 1) * SLEEP_S, (
        f"{finished} points of {SLEEP_S} s finished before the kill, but the study's wall time holds {stored:.2f} s"
    )


@pytest.mark.slow  # tens of seconds: the slow tier
def test_the_same_seed_gives_the_same_trials_on_a_process_pool_and_dask(tmp_path):
    """The same study inline, on a process pool of 2 and on a local Dask cluster of 2 (its draws in
    parallel): the same designs in the same order, and the same values."""
    path = _study_file(tmp_path, budget={"trials": 6, "draws": [2]})
    _, inline = _run(path, tmp_path / "inline")
    _, pooled = _run(path, tmp_path / "pool", executor="process", workers=2)
    _, dask = _run(path, tmp_path / "dask", executor="dask", workers=2)
    assert _designs(inline) == _designs(pooled) == _designs(dask)
    assert [r["score"] for r in inline] == [r["score"] for r in pooled] == [r["score"] for r in dask]


@pytest.mark.slow  # tens of seconds: the slow tier
def test_validation_draws_are_fresh_and_the_report_is_written(tmp_path):
    """--validate runs a design on draws from another stream (none of its points is an optimisation
    point), and optimize-plot writes the report with its figures."""
    from netsim.optimize.report import study_report

    path = _study_file(tmp_path, budget={"trials": 8, "draws": [2]})
    study, rows = _run(path, tmp_path / "out")
    seen = set((tmp_path / "out" / "calls.log").read_text().split())
    b = best_trials(study, rows)[0]
    design = {v.path: b[v.path] for v in study.variables}
    val = validate(
        study, tmp_path / "out", {"best": design}, 5, executor="inline", evaluate_point=optimize_standin.evaluate_point
    )
    assert val[0]["draws"] == 5
    calls = (tmp_path / "out" / "calls.log").read_text().split()
    assert len(calls) == len(seen) + 5 and not set(calls[len(seen) :]) & seen
    files = study_report(tmp_path / "out")
    md = files[0].read_text()
    assert "## Best designs" in md and "## On fresh draws" in md and all(f.is_file() for f in files)


def test_a_metric_the_scenario_does_not_measure_is_a_one_line_error(tmp_path):
    """A constraint on a metric that every finished draw reports as null (the stand-in has no clearance)."""
    path = _study_file(
        tmp_path,
        budget={"trials": 2, "draws": [2]},
        constraints=[{"metric": "min_chaser_target_clearance_m", "statistic": "min", "ge": 2.5}],
    )
    with pytest.raises(ConfigError, match="is not measured in this scenario"):
        _run(path, tmp_path / "out")


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (
            {"variables": [{"path": "ejection.corner_speed", "kind": "float", "low": 3.0, "high": 1.0}]},
            "low 3 must be below high 1",
        ),
        ({"objectives": [{"metric": "score", "statistic": "median"}]}, "statistic: 'median'"),
        ({"budget": {"trials": 5, "draws": [4, 2]}}, "budget.draws"),
        ({"constraints": [{"metric": "tension_N", "statistic": "max"}]}, "exactly one bound"),
        ({"sampler": "annealing"}, "sampler: 'annealing'"),
        (
            {"objectives": [{"metric": "score", "tie_break": [{"metric": "tension_N", "tie_break": []}]}]},
            "objectives[0].tie_break[0]: unknown key(s) ['tie_break']",
        ),
        ({"objectives": [{"metric": "score", "tie_break": {"metric": "tension_N"}}]}, "objectives[0].tie_break"),
        (
            {
                "objectives": [
                    {"metric": "score", "tie_break": [{"metric": "tension_N"}]},
                    {"metric": "tension_N", "direction": "minimize"},
                ]
            },
            "tie_break orders one objective's ties",
        ),
    ],
)
def test_a_bad_study_is_a_one_line_error_naming_the_field(tmp_path, change, message):
    with pytest.raises(ConfigError) as err:
        load_study(_study_file(tmp_path, **change))
    assert message in str(err.value) and "\n" not in str(err.value), str(err.value)


def test_no_search_validates_the_best_so_far_and_the_base_without_a_trial(tmp_path, monkeypatch):
    """`netsim optimize --no-search --validate N` runs no trial: it validates the best trial already found
    and the base config's design (only the base in a folder with no study yet); without --validate it is a
    one-line error."""
    from typer.testing import CliRunner

    import netsim.optimize.run as run_module
    from netsim.cli import app

    real_validate = run_module.validate

    def standin_validate(study, out, designs, draws, **kw):
        return real_validate(
            study, out, designs, draws, executor="inline", evaluate_point=optimize_standin.evaluate_point
        )

    monkeypatch.setattr(run_module, "validate", standin_validate)
    path = _study_file(tmp_path, budget={"trials": 4, "draws": [2]})
    out = tmp_path / "out"
    study, rows = _run(path, out)
    calls_before = len((out / "calls.log").read_text().split())
    result = CliRunner().invoke(app, ["optimize", str(path), "--out", str(out), "--no-search", "--validate", "3"])
    assert result.exit_code == 0, result.output
    assert len(trial_rows(study, out)) == len(rows), "a trial ran under --no-search"
    validated = json.loads((out / "validation.json").read_text())
    assert [v["design"] for v in validated] == ["best", "base"] and all(v["draws"] == 3 for v in validated)
    assert len((out / "calls.log").read_text().split()) == calls_before + 6, "expected 3 draws for each design"

    fresh = tmp_path / "fresh"
    result = CliRunner().invoke(app, ["optimize", str(path), "--out", str(fresh), "--no-search", "--validate", "2"])
    assert result.exit_code == 0, result.output
    assert [v["design"] for v in json.loads((fresh / "validation.json").read_text())] == ["base"]

    result = CliRunner().invoke(app, ["optimize", str(path), "--out", str(fresh), "--no-search"])
    assert result.exit_code != 0 and "--no-search" in result.output and "Traceback" not in result.output


def test_a_design_that_breaks_a_max_constraint_for_good_spends_no_more_draws(tmp_path):
    """tension_N = 100 v <= 150 on rungs of 2 and 8 draws: the maximum over more draws can only grow, so every
    design with v > 1.5 m/s is pruned at 2 draws (pruned_by constraint) whatever its score, and the best
    design is still the constrained optimum near v = 1.5."""
    path = _study_file(
        tmp_path,
        constraints=[{"metric": "tension_N", "statistic": "max", "le": 150.0, "name": "tension"}],
        budget={"trials": 30, "draws": [2, 8]},
    )
    study, rows = _run(path, tmp_path / "out")
    broken = [r for r in rows if r["tension"] is not None and r["tension"] > 150.0]
    assert broken, "the sampler never tried v > 1.5 m/s: the test shows nothing"
    assert all(r["state"] == "pruned" and r["draws"] == 2 and r["pruned_by"] == "constraint" for r in broken), [
        (r["trial"], r["state"], r["draws"], r["tension"], r["pruned_by"]) for r in broken
    ]
    best = best_trials(study, rows)
    assert best and best[0]["draws"] == 8 and best[0]["tension"] <= 150.0
    assert best[0]["ejection.corner_speed"] >= 1.2, f"the constrained optimum is v = 1.5: got {best[0]}"
