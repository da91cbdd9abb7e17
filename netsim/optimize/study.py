"""Optimisation study files (``configs/studies/*.yaml``) and their checks: a pure module, no physics.

A study file, in the sweep files' style (netsim.sweep.expand)::

    name: s5_capture
    description: "S5 scenario 1 made to capture"
    base: ../apollo_tumbling.yaml        # the base config, relative to the study file
    variants: []                         # the base config's variants applied to every evaluation
    set: [sim.duration=120]              # --set overrides applied to every evaluation
    seed: 7                              # seeds the sampler and the draws
    variables:                           # the design: any config path (or a sweep's derived path)
      - {path: ejection.corner_speed, kind: float, low: 1.0, high: 4.0}
      - {path: net.corner_mass, kind: log_float, low: 0.2, high: 2.0}
      - {path: net.nodes_per_side, kind: int, low: 15, high: 25}
      - {path: closing.kind, kind: choice, values: [none, corner]}
    uncertainty:                         # sweep axes with a distribution, drawn per evaluation
      - {path: "ejection.perturbation.corner_speed_factors[0]", distribution: {kind: normal, mean: 1, std: 0.001}}
    objectives:                          # one (TPE, CMA-ES) or several (NSGA-II)
      - {metric: capture_outcome_quality_index, equals: enveloped_sufficient, statistic: wilson_lower,
         direction: maximize, name: capture_probability_lower_bound,
         tie_break: [{metric: envelopment_duration_s_quality_index, statistic: mean, direction: maximize}]}
    constraints:                         # a design that breaks one is never the best
      - {metric: max_cord_tension_N, statistic: max, le: 400.0, name: cord_tension}
    budget: {trials: 40, draws: [4, 12, 20], wall_time_s: 10800}
    sampler: tpe                         # tpe, cmaes, nsga2 or random

Statistics over an evaluation's draws: ``probability`` (the fraction whose metric equals ``equals``, or is
true without it), ``wilson_lower`` / ``wilson_upper`` (its 95 % Wilson interval's bounds), ``mean``,
``min``, ``max``. A draw that failed (diverged, invalid) counts as not meeting ``equals`` and as breaking
every constraint. ``budget.draws`` are the multi-fidelity rungs: every trial is evaluated on the first
rung's draws, and successive halving decides which go on to the next (the best third at each rung).

``tie_break`` (one objective only): measures that order designs whose objective is equal, in turn. A
probability over a few draws takes few values (0 of 4 captures is 0 for most designs of a hard problem),
and a sampler and a pruner that see a flat objective search at random and promote every tie. The value
the sampler sees is the objective plus ``TIE_BREAK_WEIGHT`` times each tie-break squashed into (-1, 1),
``TIE_BREAK_WEIGHT`` squared for the second: below the smallest step between two Wilson bounds on up to a
thousand draws, so a tie-break never outranks a difference in the objective. The objective reported is the
objective itself.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from netsim.config import ConfigError
from netsim.config_io import read_yaml_file

KINDS = ("float", "log_float", "int", "choice")
STATISTICS = ("probability", "wilson_lower", "wilson_upper", "mean", "min", "max")
SAMPLERS = ("tpe", "cmaes", "nsga2", "random")
MAX_TIE_BREAKS = 2
TIE_BREAK_WEIGHT = 1e-6
TOP_KEYS = {
    "name",
    "description",
    "base",
    "variants",
    "set",
    "seed",
    "variables",
    "uncertainty",
    "objectives",
    "constraints",
    "budget",
    "sampler",
}


@dataclass(frozen=True)
class Variable:
    """A decision variable: a config path and its range (float, log_float, int) or choices."""

    path: str
    kind: str
    low: float | None = None
    high: float | None = None
    values: tuple = ()


@dataclass(frozen=True)
class Measure:
    """A statistic of one metric over an evaluation's draws: an objective (with a direction) or a
    constraint (with a bound, le or ge)."""

    name: str
    metric: str
    statistic: str
    equals: Any = None
    direction: str = "maximize"
    le: float | None = None
    ge: float | None = None
    tie_break: tuple[Measure, ...] = ()

    def violation(self, value: float) -> float:
        """How far ``value`` breaks the bound (<= 0: met), in the metric's unit."""
        if value != value:  # NaN: a statistic over no finished draw breaks the bound
            return float("inf")
        if self.le is not None:
            return value - self.le
        assert self.ge is not None, "a constraint has le or ge (checked on load)"
        return self.ge - value


@dataclass(frozen=True)
class Study:
    name: str
    description: str
    base: Path
    variants: tuple[str, ...]
    overrides: tuple[str, ...]
    seed: int
    variables: tuple[Variable, ...]
    uncertainty: tuple[dict, ...]
    objectives: tuple[Measure, ...]
    constraints: tuple[Measure, ...]
    trials: int
    draws: tuple[int, ...]
    wall_time_s: float | None
    sampler: str
    source: str = "<study>"

    @property
    def metrics(self) -> tuple[str, ...]:
        """Every metric the study reads."""
        measures = (*self.objectives, *(t for m in self.objectives for t in m.tie_break), *self.constraints)
        return tuple(dict.fromkeys(m.metric for m in measures))


def _err(src: str, where: str, msg: str) -> ConfigError:
    return ConfigError(f"{src}: {where}: {msg}")


def _number(v: Any, src: str, where: str) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise _err(src, where, f"expected a number, got {v!r}")
    return float(v)


def _variable(v: Any, src: str, where: str) -> Variable:
    if not isinstance(v, dict) or "path" not in v:
        raise _err(src, where, "expected {path, kind, low, high} or {path, kind: choice, values}")
    unknown = set(v) - {"path", "kind", "low", "high", "values"}
    if unknown:
        raise _err(src, where, f"unknown key(s) {sorted(unknown)}")
    kind = v.get("kind", "float")
    if kind not in KINDS:
        raise _err(src, where + ".kind", f"{kind!r}: expected one of {', '.join(KINDS)}")
    if kind == "choice":
        values = v.get("values")
        if not isinstance(values, list) or len(values) < 2:
            raise _err(src, where + ".values", "a choice needs a list of at least two values")
        return Variable(path=str(v["path"]), kind=kind, values=tuple(values))
    if "low" not in v or "high" not in v:
        raise _err(src, where, f"a {kind} variable needs low and high")
    low, high = _number(v["low"], src, where + ".low"), _number(v["high"], src, where + ".high")
    if not low < high:
        raise _err(src, where, f"low {low:g} must be below high {high:g}")
    if kind == "log_float" and low <= 0:
        raise _err(src, where + ".low", f"a log_float range must be positive, got {low:g}")
    if kind == "int" and (low != int(low) or high != int(high)):
        raise _err(src, where, "an int variable's low and high are integers")
    return Variable(path=str(v["path"]), kind=kind, low=low, high=high)


def _measure(m: Any, src: str, where: str, constraint: bool, tie_break_allowed: bool = True) -> Measure:
    if not isinstance(m, dict) or "metric" not in m:
        raise _err(src, where, "expected {metric, statistic, ...}")
    allowed = {"metric", "statistic", "equals", "name"} | ({"le", "ge"} if constraint else {"direction"})
    if not constraint and tie_break_allowed:
        allowed.add("tie_break")
    unknown = set(m) - allowed
    if unknown:
        raise _err(src, where, f"unknown key(s) {sorted(unknown)}")
    statistic = m.get("statistic", "mean")
    if statistic not in STATISTICS:
        raise _err(src, where + ".statistic", f"{statistic!r}: expected one of {', '.join(STATISTICS)}")
    name = str(m.get("name", f"{statistic}_{m['metric']}"))
    if constraint:
        bounds = [k for k in ("le", "ge") if k in m]
        if len(bounds) != 1:
            raise _err(src, where, "a constraint needs exactly one bound, le or ge")
        bound = _number(m[bounds[0]], src, f"{where}.{bounds[0]}")
        return Measure(
            name=name,
            metric=str(m["metric"]),
            statistic=statistic,
            equals=m.get("equals"),
            le=bound if bounds[0] == "le" else None,
            ge=bound if bounds[0] == "ge" else None,
        )
    direction = m.get("direction", "maximize")
    if direction not in ("maximize", "minimize"):
        raise _err(src, where + ".direction", f"{direction!r}: expected maximize or minimize")
    ties = m.get("tie_break") or []
    if not isinstance(ties, list) or len(ties) > MAX_TIE_BREAKS:
        raise _err(src, where + ".tie_break", f"expected a list of at most {MAX_TIE_BREAKS} measures")
    tie_break = tuple(
        _measure(t, src, f"{where}.tie_break[{k}]", False, tie_break_allowed=False) for k, t in enumerate(ties)
    )
    return Measure(
        name=name,
        metric=str(m["metric"]),
        statistic=statistic,
        equals=m.get("equals"),
        direction=direction,
        tie_break=tie_break,
    )


def load_study(path: str | Path) -> Study:
    """Read and check a study file (one-line ConfigError naming the field on a problem)."""
    from netsim.sweep.expand import check_axis

    path = Path(path)
    src = str(path)
    data = read_yaml_file(path, "study file", "configs/studies/s5_capture.yaml")
    if not isinstance(data, dict):
        raise ConfigError(f"{src}: a study file is a mapping (name, base, variables, objectives, ...)")
    unknown = set(data) - TOP_KEYS
    if unknown:
        raise _err(src, "top level", f"unknown key(s) {sorted(unknown)}")
    for key in ("name", "base", "variables", "objectives", "budget"):
        if key not in data:
            raise _err(src, key, "required")
    base = (path.parent / str(data["base"])).resolve()
    if not base.is_file():
        raise _err(src, "base", f"{data['base']!r}: no such config file")
    variables = data["variables"]
    if not isinstance(variables, list) or not variables:
        raise _err(src, "variables", "expected a list of at least one decision variable")
    vs = tuple(_variable(v, src, f"variables[{k}]") for k, v in enumerate(variables))
    paths = [v.path for v in vs]
    if len(set(paths)) != len(paths):
        raise _err(src, "variables", "a path appears twice")
    uncertainty = data.get("uncertainty") or []
    if not isinstance(uncertainty, list):
        raise _err(src, "uncertainty", "expected a list of sweep axes with a distribution")
    for k, ax in enumerate(uncertainty):
        check_axis(ax, src, f"uncertainty[{k}]")
        if "distribution" not in ax or ax.get("path") in paths:
            raise _err(src, f"uncertainty[{k}]", "an uncertainty is a distribution on a path that is not a variable")
    objectives = data["objectives"]
    if not isinstance(objectives, list) or not objectives:
        raise _err(src, "objectives", "expected a list of at least one objective")
    obj = tuple(_measure(m, src, f"objectives[{k}]", False) for k, m in enumerate(objectives))
    if len(obj) > 1 and any(m.tie_break for m in obj):
        raise _err(src, "objectives", "tie_break orders one objective's ties; with several, the Pareto front decides")
    names = [m.name for m in obj] + [t.name for m in obj for t in m.tie_break]
    if len(set(names)) != len(names):
        raise _err(src, "objectives", "two measures have the same name (give the tie-break a name)")
    cons = tuple(_measure(m, src, f"constraints[{k}]", True) for k, m in enumerate(data.get("constraints") or []))
    budget = data["budget"]
    if not isinstance(budget, dict) or "trials" not in budget:
        raise _err(src, "budget", "expected {trials, draws, wall_time_s}")
    unknown = set(budget) - {"trials", "draws", "wall_time_s"}
    if unknown:
        raise _err(src, "budget", f"unknown key(s) {sorted(unknown)}")
    trials = budget["trials"]
    if not isinstance(trials, int) or isinstance(trials, bool) or trials < 1:
        raise _err(src, "budget.trials", f"expected a positive integer, got {trials!r}")
    draws = budget.get("draws", [1])
    draws = [draws] if isinstance(draws, int) and not isinstance(draws, bool) else draws
    if (
        not isinstance(draws, list)
        or not draws
        or not all(isinstance(n, int) and not isinstance(n, bool) and n >= 1 for n in draws)
        or any(b <= a for a, b in zip(draws, draws[1:]))
    ):
        raise _err(src, "budget.draws", f"expected increasing positive integers (the rungs), got {draws!r}")
    if not uncertainty and draws != [1]:
        raise _err(src, "budget.draws", "without an uncertainty every draw is the same run: use draws: [1]")
    wall = budget.get("wall_time_s")
    if wall is not None:
        wall = _number(wall, src, "budget.wall_time_s")
    sampler = data.get("sampler", "nsga2" if len(obj) > 1 else "tpe")
    if sampler not in SAMPLERS:
        raise _err(src, "sampler", f"{sampler!r}: expected one of {', '.join(SAMPLERS)}")
    if len(obj) > 1 and sampler == "cmaes":
        raise _err(src, "sampler", "cmaes optimises one objective; use nsga2 or tpe for several")
    seed = data.get("seed", 0)
    if not isinstance(seed, int) or isinstance(seed, bool):
        raise _err(src, "seed", f"expected an integer, got {seed!r}")
    variants = data.get("variants") or []
    overrides = data.get("set") or []
    if not isinstance(variants, list) or not all(isinstance(v, str) for v in variants):
        raise _err(src, "variants", "expected a list of variant names")
    if not isinstance(overrides, list) or not all(isinstance(v, str) for v in overrides):
        raise _err(src, "set", "expected a list of path=value overrides")
    return Study(
        name=str(data["name"]),
        description=str(data.get("description", "")),
        base=base,
        variants=tuple(variants),
        overrides=tuple(overrides),
        seed=seed,
        variables=vs,
        uncertainty=tuple(uncertainty),
        objectives=obj,
        constraints=cons,
        trials=trials,
        draws=tuple(draws),
        wall_time_s=wall,
        sampler=sampler,
        source=src,
    )
