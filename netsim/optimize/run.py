"""Running an optimisation study on Optuna (netsim.optimize.study): every evaluation a set of sweep points.

- **Every evaluation is a sweep.** A trial's design is a set of single-valued sweep axes, its draws the
  study's distribution axes (netsim.sweep.expand), so its points are content-hashed folders in
  ``DIR/points`` run by the sweep's own ``run_point`` on the sweep's executors. A point already run (by
  this trial's earlier rung, another trial with the same design, or a killed run) is read, not run again.
- **Common draws.** Every trial's k-th draw is the same draw (one seeded generator, sample by sample), so
  designs are compared on the same uncertainty; a rung adds draws and keeps the ones already run. The
  validation draws come from another stream (``VALIDATION_SEED_OFFSET``): the optimiser never saw them.
- **Multi-fidelity.** Every trial is evaluated on the first rung's draws; successive halving over the
  study's own rungs (``_promoted``) decides, rung by rung, which go on (one objective; several objectives
  use every rung).
- **Resumable and seeded.** The study is SQLite in ``DIR/study.db``. Trials run one at a time (their
  draws in parallel), and the sampler of each trial is seeded by the study's seed and the number of trials
  finished before it, so the same seed and budget give the same trials on any executor and after a
  resume. A trial in flight when the study was killed is marked failed and its design asked again first:
  its finished draws are read from their folders.
- **Constraints.** A trial's constraint violations are Optuna's constraints (``Trial.set_constraint``:
  TPE and NSGA-II sample around them); a design that breaks one, or that was not evaluated on every rung, is never the best.
  A design whose constraint no further draw can mend (``broken_for_good``: a max above its bound, a min below
  it, a failed draw) is pruned at the rung that shows it, whatever its objective.
"""

from __future__ import annotations

import csv
import json
import math
import time
from collections.abc import Callable, Sequence
from concurrent.futures import Executor, Future
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from netsim.config import ConfigError
from netsim.optimize.study import TIE_BREAK_WEIGHT, Measure, Study
from netsim.sweep.expand import Sweep
from netsim.sweep.table import wilson

VALIDATION_SEED_OFFSET = 1_000_003  # the fresh draws' generator: seed + this (never an optimisation draw)
SAMPLER_SEED_STRIDE = 7919  # trial n's sampler seed: seed * stride + n (distinct per study and per trial)
CONSTRAINTS_KEY = "constraints"
RUNG_REDUCTION = 3  # successive halving: the best third of the designs at a rung go on to the next


class InlineExecutor(Executor):
    """Runs each job in this process when it is submitted (``--executor inline``: debugging, tests)."""

    def submit(self, fn, /, *args, **kwargs):
        f: Future = Future()
        try:
            f.set_result(fn(*args, **kwargs))
        except BaseException as exc:  # noqa: BLE001 (the future carries it, as a pool's would)
            f.set_exception(exc)
        return f


def storage_url(out: Path) -> str:
    """The study's Optuna storage in its folder: SQLite, DIR/study.db."""
    return f"sqlite:///{(Path(out) / 'study.db').resolve()}"


def _executor(kind: str, workers: int, address: str | None) -> Executor:
    from netsim.sweep.run import make_executor

    return InlineExecutor() if kind == "inline" else make_executor(kind, workers, address)


def require_optuna():
    try:
        import optuna
    except ImportError:
        raise ConfigError("netsim optimize needs Optuna: pip install -e '.[optimize]'") from None
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    return optuna


# ---------------------------------------------------------------------------------------------- evaluation
def design_sweep(study: Study, design: dict, draws: int, seed: int) -> Sweep:
    """The sweep of one design (``{path: value}``; {} is the base config's own) on ``draws`` draws of the
    study's uncertainty from the generator ``seed``."""
    axes = [{"path": path, "values": [value]} for path, value in design.items()]
    axes += [dict(ax) for ax in study.uncertainty]
    return Sweep(
        name=study.name,
        base=study.base,
        overrides=study.overrides,
        variants=study.variants,
        seed=seed,
        samples=draws if study.uncertainty else 0,
        axes=axes,
        metrics=None,
        source=study.source,
    )


def run_design(
    study: Study,
    design: dict,
    draws: int,
    seed: int,
    out: Path,
    ex: Executor,
    evaluate_point: Callable,
    on_point: Callable[[], None] | None = None,
) -> list[dict]:
    """Run (or read) the points of one design on ``draws`` draws; their result.json contents, in draw order,
    each with its folder's ``key``. ``on_point`` is called as each point run now is waited for."""
    from netsim.sweep.run import plan

    planned = plan(design_sweep(study, design, draws, seed))
    jobs = {}
    for p, key, resolved in planned:
        folder = out / "points" / key
        if resolved is not None and not (folder / "result.json").is_file():
            jobs[key] = ex.submit(
                evaluate_point,
                str(p.base or study.base),
                (*study.variants, *p.variants),
                p.overrides,
                str(folder),
                False,
            )
            if on_point is not None and jobs[key].done():  # an inline executor runs the point at submit
                on_point()
    results = []
    for _p, key, resolved in planned:
        if resolved is None:  # the design makes an invalid config: every draw is a failed row
            results.append({"status": "invalid", "message": "invalid config", "metrics": {}, "key": key})
            continue
        if key in jobs:
            jobs[key].result()
            if on_point is not None:
                on_point()
        r = json.loads((out / "points" / key / "result.json").read_text())
        r["key"] = key
        results.append(r)
    return results


def _met(m: Measure, row: dict) -> bool:
    value = row["metrics"].get(m.metric) if row.get("status") == "completed" else None
    if value is None:
        return False
    if m.equals is None:
        return bool(value)
    return str(value).lower() == str(m.equals).lower()


def statistic(m: Measure, rows: Sequence[dict]) -> float:
    """The measure's statistic over the draws ``rows`` (NaN where no finished draw gives a number)."""
    n = len(rows)
    if m.statistic in ("probability", "wilson_lower", "wilson_upper"):
        k = sum(_met(m, r) for r in rows)
        if m.statistic == "probability":
            return k / n if n else math.nan
        lo, hi = wilson(k, n)
        return lo if m.statistic == "wilson_lower" else hi
    values = []
    for r in rows:
        v = r["metrics"].get(m.metric) if r.get("status") == "completed" else None
        if isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v):
            values.append(float(v))
        elif m.le is not None or m.ge is not None:
            return math.nan  # a failed draw breaks a constraint
    if not values:
        return math.nan
    if m.statistic == "mean":
        return sum(values) / len(values)
    return min(values) if m.statistic == "min" else max(values)


def _summary(study: Study, rows: list[dict]) -> dict:
    """Objective values, constraint violations and the probability counts of one design's draws. A
    metric that no finished draw measures (a scenario without a chaser has no clearance) is a
    ConfigError: every design would break or miss it alike."""
    finished = [r for r in rows if r.get("status") == "completed"]
    for m in (*study.objectives, *study.constraints):
        if (
            finished
            and m.statistic in ("mean", "min", "max")
            and all(r["metrics"].get(m.metric) is None for r in finished)
        ):
            raise ConfigError(
                f"{study.source}: {m.name}: metric {m.metric!r} is not measured in this scenario "
                "(null in every finished draw)"
            )
    out: dict[str, Any] = {"draws": len(rows), "failed_draws": sum(r.get("status") != "completed" for r in rows)}
    for m in study.objectives:
        out[m.name] = statistic(m, rows)
        if m.statistic in ("probability", "wilson_lower", "wilson_upper"):
            k = sum(_met(m, r) for r in rows)
            lo, hi = wilson(k, len(rows))
            out[f"{m.name}_successes"], out[f"{m.name}_interval"] = k, [lo, hi]
    for m in study.objectives:
        for t in m.tie_break:
            out[t.name] = statistic(t, rows)
    for c in study.constraints:
        out[c.name] = statistic(c, rows)
    out[CONSTRAINTS_KEY] = [c.violation(out[c.name]) for c in study.constraints]
    out["feasible"] = all(v <= 0 for v in out[CONSTRAINTS_KEY])
    return out


# ---------------------------------------------------------------------------------------------- the study
def _suggest(trial, v) -> Any:
    if v.kind == "float":
        return trial.suggest_float(v.path, v.low, v.high)
    if v.kind == "log_float":
        return trial.suggest_float(v.path, v.low, v.high, log=True)
    if v.kind == "int":
        return trial.suggest_int(v.path, int(v.low), int(v.high))
    return trial.suggest_categorical(v.path, list(v.values))


def _finite(x: float, direction: str) -> float:
    """An objective value Optuna accepts: NaN (no finished draw) is the worst value."""
    if math.isfinite(x):
        return x
    return -1e300 if direction == "maximize" else 1e300


def _tie_terms(m: Measure, values: dict) -> list[float]:
    """The objective's tie-breaks as terms in [-1, 1), larger better: each value squashed by x / (1 + |x|)
    and signed by its direction relative to the objective's; a missing or NaN value is the worst, -1."""
    terms = []
    for t in m.tie_break:
        x = values.get(t.name)
        if isinstance(x, (int, float)) and math.isfinite(x):
            terms.append((1.0 if t.direction == "maximize" else -1.0) * x / (1.0 + abs(x)))
        else:
            terms.append(-1.0)
    return terms


def sampler_value(m: Measure, values: dict) -> float:
    """The value of objective ``m`` that the sampler and the rungs compare: the objective (NaN the worst)
    plus its tie-breaks, each TIE_BREAK_WEIGHT^k below the last (netsim.optimize.study)."""
    v = _finite(values[m.name], m.direction)
    if not m.tie_break or not math.isfinite(values[m.name]):
        return v
    sign = 1.0 if m.direction == "maximize" else -1.0
    return v + sign * sum(TIE_BREAK_WEIGHT ** (k + 1) * x for k, x in enumerate(_tie_terms(m, values)))


def _rung_key(n: int) -> str:
    """The user attribute of a trial's value at the rung of ``n`` draws (successive halving)."""
    return f"rung_{n}"


#: the rung value of a trial pruned because a constraint is broken for good: below every design that can
#: still be feasible, so it counts at the rung without taking one of its places
BROKEN_RUNG_VALUE = 1e300


def broken_for_good(study: Study, summary: dict) -> bool:
    """Whether a constraint is broken so that no further draw can mend it: a ``max`` over the draws above
    its upper bound or a ``min`` below its lower bound (more draws only widen them), or a draw that gave no
    value (a failed run breaks every constraint, and it stays among the draws)."""
    for c, violation in zip(study.constraints, summary[CONSTRAINTS_KEY]):
        if violation > 0 and (
            math.isinf(violation)
            or (c.statistic == "max" and c.le is not None)
            or (c.statistic == "min" and c.ge is not None)
        ):
            return True
    return False


def _promoted(ostudy, trial, m: Measure, n: int, value: float) -> bool:
    """Successive halving at the rung of ``n`` draws: whether the trial's ``value`` is among the best
    1/RUNG_REDUCTION of the values every trial reached at this rung (itself included; with fewer than
    RUNG_REDUCTION there, only the best goes on: nothing yet to compare against but the trials so far)."""
    from optuna.trial import TrialState

    key = _rung_key(n)
    trial.set_user_attr(key, value)
    # a killed trial's design is asked again (optimize): count its measurement once
    others = [t for t in ostudy.get_trials(deepcopy=False) if t.number != trial.number and t.state != TrialState.FAIL]
    competing = [t.user_attrs[key] for t in others if key in t.user_attrs] + [value]
    keep = max(len(competing) // RUNG_REDUCTION, 1)
    ranked = sorted(competing, reverse=m.direction == "maximize")
    cutoff = ranked[keep - 1]
    return value >= cutoff if m.direction == "maximize" else value <= cutoff


def _sampler(study: Study, finished: int):
    optuna = require_optuna()
    seed = study.seed * SAMPLER_SEED_STRIDE + finished
    # the constraints are the trials' own (Trial.set_constraint): TPE and NSGA-II sample around them
    if study.sampler == "tpe":
        return optuna.samplers.TPESampler(seed=seed)
    if study.sampler == "nsga2":
        return optuna.samplers.NSGAIISampler(seed=seed)
    if study.sampler == "random":
        return optuna.samplers.RandomSampler(seed=seed)
    try:
        import cmaes  # noqa: F401 (Optuna's CMA-ES sampler needs it)
    except ImportError:
        raise ConfigError("sampler cmaes needs the cmaes package: pip install cmaes") from None
    return optuna.samplers.CmaEsSampler(seed=seed)


@dataclass
class StudyRun:
    """What a call of :func:`optimize` did: trials finished (in all), run now, and the wall time [s]."""

    finished: int
    run_now: int
    wall_time_s: float
    stopped_by: str  # "trials" or "wall_time"


def _load(study: Study, out: Path):
    optuna = require_optuna()
    directions = [m.direction for m in study.objectives]
    return optuna.create_study(
        study_name=study.name,
        storage=storage_url(out),
        directions=directions,
        load_if_exists=True,
        # successive halving over the study's own rungs (_promoted): Optuna's pruner places its rungs at
        # min_resource x 3^k draws, so rungs of [4, 10, 20] would be checked only at 4
        pruner=optuna.pruners.NopPruner(),
    )


def optimize(
    study: Study,
    out_dir: str | Path,
    workers: int = 1,
    executor: str = "process",
    address: str | None = None,
    evaluate_point: Callable | None = None,
    log: Callable[[str], None] | None = None,
) -> StudyRun:
    """Run the study's trials not run yet into ``out_dir`` (resumable: the same call goes on where a
    killed one stopped). ``evaluate_point``: the job that runs one point (netsim.sweep.run.run_point; a
    stand-in in tests)."""
    from netsim.sweep.run import close_executor, run_point

    require_optuna()  # the install check and its logging level
    from optuna.trial import TrialState

    out = Path(out_dir)
    (out / "points").mkdir(parents=True, exist_ok=True)
    _write_meta(study, out)
    evaluate_point = evaluate_point or run_point
    ostudy = _load(study, out)
    # a trial in flight when the study was killed: failed, and its design asked again first
    for t in ostudy.get_trials(deepcopy=False, states=(TrialState.RUNNING,)):
        ostudy._storage.set_trial_state_values(t._trial_id, TrialState.FAIL)
        ostudy.enqueue_trial(t.params, user_attrs={"resumed_from_trial": t.number})
    elapsed_before = float(ostudy.user_attrs.get("wall_time_s", 0.0))
    t0 = time.perf_counter()

    def mark_time() -> None:
        # stored as each point finishes, not only at a trial's end: a kill then loses at most the points in
        # flight from the study's summed wall time, and the resumed trial reads the finished ones
        ostudy.set_user_attr("wall_time_s", elapsed_before + time.perf_counter() - t0)

    run_now, stopped_by = 0, "trials"
    ex = _executor(executor, workers, address)
    try:
        while True:
            done = ostudy.get_trials(deepcopy=False, states=(TrialState.COMPLETE, TrialState.PRUNED))
            if len(done) >= study.trials:
                break
            if study.wall_time_s is not None and elapsed_before + time.perf_counter() - t0 >= study.wall_time_s:
                stopped_by = "wall_time"
                break
            ostudy.sampler = _sampler(study, len(done))
            trial = ostudy.ask()
            design = {v.path: _suggest(trial, v) for v in study.variables}
            state, values = _evaluate_trial(study, ostudy, trial, design, out, ex, evaluate_point, mark_time)
            if state == "pruned":
                ostudy.tell(trial, state=TrialState.PRUNED)
            else:
                ostudy.tell(trial, values)
            mark_time()
            run_now += 1
            write_trials(study, out)
            if log:
                log(_trial_line(study, ostudy.trials[trial.number]))
    finally:
        close_executor(ex, False)
    write_trials(study, out)
    return StudyRun(len(done), run_now, elapsed_before + time.perf_counter() - t0, stopped_by)


def _evaluate_trial(study, ostudy, trial, design, out, ex, evaluate_point, mark_time) -> tuple[str, list[float]]:
    """Evaluate a design rung by rung; ('pruned', []) or ('complete', objective values). ``mark_time`` stores
    the study's wall time as each point finishes."""
    rungs = study.draws if len(study.objectives) == 1 else study.draws[-1:]
    summary: dict = {}
    pruned = False
    for step, n in enumerate(rungs):
        rows = run_design(study, design, n, study.seed, out, ex, evaluate_point, on_point=mark_time)
        summary = _summary(study, rows)
        for key, value in summary.items():
            trial.set_user_attr(key, value)
        trial.set_user_attr("points", [r["key"] for r in rows])
        if len(rungs) > 1:
            m = study.objectives[0]
            value = sampler_value(m, summary)
            trial.report(value, n)  # the resource: the draws run
            if step < len(rungs) - 1:
                if broken_for_good(study, summary):
                    # it can never be the best: spend no more draws on it, and rank it below every other here
                    trial.set_user_attr("pruned_by", "constraint")
                    trial.set_user_attr(
                        _rung_key(n), -BROKEN_RUNG_VALUE if m.direction == "maximize" else BROKEN_RUNG_VALUE
                    )
                    pruned = True
                else:
                    pruned = not _promoted(ostudy, trial, m, n, value)
                if pruned:
                    break
    # the violations on the draws the trial ended with, set once: Optuna keeps the first value it is given
    for c, violation in zip(study.constraints, summary[CONSTRAINTS_KEY]):
        trial.set_constraint(c.name, violation if math.isfinite(violation) else 1e300)
    if pruned:
        return "pruned", []
    trial.set_user_attr("full_draws", True)
    return "complete", [sampler_value(m, summary) for m in study.objectives]


# ---------------------------------------------------------------------------------------------- readout
def _write_meta(study: Study, out: Path) -> None:
    meta = {
        "name": study.name,
        "description": study.description,
        "source": study.source,
        "variables": [v.path for v in study.variables],
        "objectives": [{"name": m.name, "direction": m.direction, "statistic": m.statistic} for m in study.objectives],
        "constraints": [{"name": c.name, "le": c.le, "ge": c.ge, "statistic": c.statistic} for c in study.constraints],
        "draws": list(study.draws),
        "seed": study.seed,
    }
    (out / "study.json").write_text(json.dumps(meta, indent=1))


def trial_rows(study: Study, out: Path) -> list[dict]:
    """One row per trial: number, state, the design, draws, objectives, constraints, feasibility (none when
    the folder holds no study yet)."""
    optuna = require_optuna()
    if not (Path(out) / "study.db").is_file():
        return []
    try:
        ostudy = optuna.load_study(study_name=study.name, storage=storage_url(out))
    except KeyError:  # the folder's storage holds another study's trials, none of this one's
        return []
    rows = []
    for t in ostudy.get_trials(deepcopy=False):
        row: dict[str, Any] = {"trial": t.number, "state": t.state.name.lower()}
        row.update(t.params)
        a = t.user_attrs
        row["draws"] = a.get("draws")
        for m in (*study.objectives, *(t for o in study.objectives for t in o.tie_break), *study.constraints):
            row[m.name] = a.get(m.name)
        for m in study.objectives:
            if f"{m.name}_interval" in a:
                row[f"{m.name}_successes"] = a[f"{m.name}_successes"]
                row[f"{m.name}_interval"] = a[f"{m.name}_interval"]
        row["feasible"] = a.get("feasible")
        row["full_draws"] = bool(a.get("full_draws"))
        # why a pruned trial stopped: "constraint" (broken for good) or the successive halving
        row["pruned_by"] = a.get("pruned_by", "halving") if row["state"] == "pruned" else None
        row["wall_s"] = t.duration.total_seconds() if t.duration is not None else None
        rows.append(row)
    return rows


def write_trials(study: Study, out: Path) -> Path:
    rows = trial_rows(study, out)
    path = out / "trials.csv"
    keys: list[str] = list(dict.fromkeys(k for r in rows for k in r))
    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in rows:
            w.writerow({k: json.dumps(v) if isinstance(v, list) else v for k, v in r.items()})
    return path


def best_trials(study: Study, rows: list[dict]) -> list[dict]:
    """The candidates for the best design: complete, on every rung's draws, every constraint met; one
    objective: sorted best first; several: the Pareto front (no candidate at least as good in every
    objective and better in one)."""
    cands = [r for r in rows if r["state"] == "complete" and r["full_draws"] and r["feasible"]]
    sign = {m.name: (1.0 if m.direction == "maximize" else -1.0) for m in study.objectives}

    def score(r, m):
        v = r.get(m.name)
        return sign[m.name] * v if isinstance(v, (int, float)) and math.isfinite(v) else -math.inf

    if len(study.objectives) == 1:
        m = study.objectives[0]
        return sorted(cands, key=lambda r: (-score(r, m), *(-x for x in _tie_terms(m, r)), r["trial"]))
    front = []
    for r in cands:
        s = [score(r, m) for m in study.objectives]
        dominated = any(
            all(score(q, m) >= x for m, x in zip(study.objectives, s))
            and any(score(q, m) > x for m, x in zip(study.objectives, s))
            for q in cands
        )
        if not dominated:
            front.append(r)
    return sorted(front, key=lambda r: r["trial"])


def _trial_line(study: Study, t) -> str:
    design = ", ".join(f"{k}={_fmt(v)}" for k, v in t.params.items())
    values = ", ".join(
        f"{m.name} {_fmt(t.user_attrs.get(m.name))}"
        + (f" ({', '.join(f'{b.name} {_fmt(t.user_attrs.get(b.name))}' for b in m.tie_break)})" if m.tie_break else "")
        for m in study.objectives
    )
    feasible = "" if t.user_attrs.get("feasible", True) else ", breaks a constraint"
    return (
        f"trial {t.number} ({t.state.name.lower()}, {t.user_attrs.get('draws')} draws): {design} -> {values}{feasible}"
    )


def _fmt(v) -> str:
    return f"{v:.4g}" if isinstance(v, float) else str(v)


def validate(
    study: Study,
    out_dir: str | Path,
    designs: dict[str, dict],
    draws: int,
    workers: int = 1,
    executor: str = "process",
    address: str | None = None,
    evaluate_point: Callable | None = None,
) -> list[dict]:
    """Each named design on ``draws`` fresh draws (the validation stream, never an optimisation draw):
    its objectives and constraints, the probability counts and Wilson intervals; written to
    ``DIR/validation.json``."""
    from netsim.sweep.run import close_executor, run_point

    out = Path(out_dir)
    (out / "points").mkdir(parents=True, exist_ok=True)
    ex = _executor(executor, workers, address)
    results = []
    try:
        for label, design in designs.items():
            rows = run_design(
                study, design, draws, study.seed + VALIDATION_SEED_OFFSET, out, ex, evaluate_point or run_point
            )
            s = _summary(study, rows)
            results.append({"design": label, "params": design, **s})
    finally:
        close_executor(ex, False)
    (out / "validation.json").write_text(json.dumps(results, indent=1, default=float))
    return results
