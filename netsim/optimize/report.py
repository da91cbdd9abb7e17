"""``netsim optimize-plot DIR``: a study's report, Markdown and PNG, like ``sweep-plot``.

- the best designs (the feasible ones evaluated on every rung's draws), with their probability intervals;
- the validation on fresh draws (``netsim optimize --validate N``), beside the base config's own design;
- convergence: every trial's objective and the best feasible one so far;
- parameter importance (Optuna's PED-ANOVA over the finished trials);
- slices: the objective against each variable;
- with two objectives, the Pareto front.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

from netsim.config import ConfigError
from netsim.optimize.run import best_trials, require_optuna, storage_url, trial_rows
from netsim.optimize.study import Study, load_study

TOP = 5  # best designs in the table


def _fmt(v) -> str:
    if isinstance(v, bool) or v is None:
        return "—" if v is None else ("yes" if v else "no")
    if isinstance(v, float):
        return f"{v:.4g}" if math.isfinite(v) else "—"
    return str(v)


def _interval(row: dict, name: str) -> str:
    iv = row.get(f"{name}_interval")
    if not iv:
        return ""
    return f" ({row.get(f'{name}_successes')}/{row.get('draws')}, 95 % Wilson {iv[0]:.2f}–{iv[1]:.2f})"


def _save(fig, path: Path, files: list[Path]) -> Path:
    """Write ``fig`` to ``path`` (PNG), close it and add it to ``files``."""
    import matplotlib.pyplot as plt

    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    files.append(path)
    return path


def _study_of(folder: Path) -> Study:
    meta = json.loads((folder / "study.json").read_text())
    src = Path(meta["source"])
    if not src.is_file():
        raise ConfigError(f"{folder}/study.json: its study file {src} is gone (the report reads its objectives)")
    return load_study(src)


def study_report(folder: str | Path) -> list[Path]:
    """Write DIR/plots/<name>.md and its figures; returns the files."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker

    folder = Path(folder)
    study = _study_of(folder)
    rows = trial_rows(study, folder)
    best = best_trials(study, rows)
    plots = folder / "plots"
    plots.mkdir(exist_ok=True)
    files: list[Path] = []
    m0 = study.objectives[0]
    sign = 1.0 if m0.direction == "maximize" else -1.0
    lines = [
        f"# {study.name}",
        "",
        study.description,
        "",
        f"`netsim optimize {study.source} --out {folder}`: {len(rows)} trials ({_trial_counts(rows)}), "
        f"draws per rung {list(study.draws)}, sampler {study.sampler}, seed {study.seed}.",
        "",
        "## Best designs",
        "",
    ]
    if not best:
        lines += ["No trial met every constraint on every rung's draws.", ""]
    else:
        head = ["trial", *[v.path for v in study.variables], *[m.name for m in study.objectives]]
        head += [c.name for c in study.constraints] + ["draws"]
        lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        for r in best[:TOP]:
            cells = [str(r["trial"]), *[_fmt(r.get(v.path)) for v in study.variables]]
            cells += [_fmt(r.get(m.name)) + _interval(r, m.name) for m in study.objectives]
            cells += [_fmt(r.get(c.name)) for c in study.constraints] + [_fmt(r.get("draws"))]
            lines.append("| " + " | ".join(cells) + " |")
        lines.append("")
        if study.constraints:
            bounds = ", ".join(
                f"{c.name} {'≤' if c.le is not None else '≥'} {c.le if c.le is not None else c.ge:g}"
                for c in study.constraints
            )
            lines += [f"Constraints: {bounds}.", ""]
    vpath = folder / "validation.json"
    if vpath.is_file():
        val = json.loads(vpath.read_text())
        lines += [
            "## On fresh draws",
            "",
            "| design | " + " | ".join(m.name for m in study.objectives) + " | feasible |",
        ]
        lines.append("|---|" + "---|" * len(study.objectives) + "---|")
        for r in val:
            name = r["design"] + (
                " (" + ", ".join(f"{k}={_fmt(v)}" for k, v in r["params"].items()) + ")" if r["params"] else ""
            )
            cells = [_fmt(r.get(m.name)) + _interval(r, m.name) for m in study.objectives]
            lines.append(f"| {name} | " + " | ".join(cells) + f" | {_fmt(r.get('feasible'))} |")
        lines.append("")
    done = [r for r in rows if r["state"] in ("complete", "pruned") and isinstance(r.get(m0.name), (int, float))]
    # convergence
    fig, ax = plt.subplots(figsize=(6, 3.5))
    for state, style in (("complete", "o"), ("pruned", "x")):
        pts = [(r["trial"], r[m0.name]) for r in done if r["state"] == state]
        if pts:
            ax.plot(*zip(*pts), style, label=state, alpha=0.7)
    best_so_far, xs, ys = -math.inf, [], []
    for r in sorted(done, key=lambda r: r["trial"]):
        if r["state"] == "complete" and r["full_draws"] and r["feasible"] and sign * r[m0.name] > best_so_far:
            best_so_far = sign * r[m0.name]
        if math.isfinite(best_so_far):
            xs.append(r["trial"])
            ys.append(sign * best_so_far)
    if xs:
        ax.step(xs, ys, where="post", color="k", label="best feasible so far")
    ax.set_xlabel("trial")
    ax.set_ylabel(m0.name)
    ax.legend(fontsize=8)
    conv = _save(fig, plots / f"{study.name}_convergence.png", files)
    lines += ["## Convergence", "", f"![convergence]({conv.name})", ""]
    # importance
    importance = _importance(study, folder)
    if importance:
        lines += ["## Parameter importance (Optuna's PED-ANOVA)", "", "| variable | importance |", "|---|---|"]
        lines += [f"| {k} | {v:.3f} |" for k, v in importance.items()]
        lines.append("")
    # slices
    fig, axes = plt.subplots(1, len(study.variables), figsize=(3.2 * len(study.variables), 3.0), squeeze=False)
    for ax, v in zip(axes[0], study.variables):
        pts = [(r[v.path], r[m0.name]) for r in done if r.get(v.path) is not None]
        if pts:
            xs_: list = [x for x, _ in pts]
            ys_ = [y for _, y in pts]
            if v.kind == "choice":
                labels = [str(c) for c in v.values]
                xs_ = [labels.index(str(x)) for x in xs_]
                ax.set_xticks(range(len(labels)), labels)
            ax.plot(xs_, ys_, "o", alpha=0.6)
        ax.set_xlabel(v.path, fontsize=8)
        if v.kind == "log_float":
            ax.set_xscale("log")
            # a range under a decade gets a labelled minor tick at every digit, and the labels overlap
            ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
            ax.xaxis.set_major_locator(matplotlib.ticker.LogLocator(subs=(1.0, 2.0, 5.0)))
            ax.xaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
    axes[0][0].set_ylabel(m0.name)
    sl = _save(fig, plots / f"{study.name}_slices.png", files)
    lines += ["## Slices", "", f"![slices]({sl.name})", ""]
    if len(study.objectives) == 2:
        m1 = study.objectives[1]
        fig, ax = plt.subplots(figsize=(4.5, 4))
        pts = [(r[m0.name], r[m1.name]) for r in rows if r["state"] == "complete" and r.get(m1.name) is not None]
        if pts:
            ax.plot(*zip(*pts), "o", alpha=0.4, label="trials")
        front = [(r[m0.name], r[m1.name]) for r in best]
        if front:
            ax.plot(*zip(*sorted(front)), "s-", color="k", label="Pareto front (feasible)")
        ax.set_xlabel(m0.name)
        ax.set_ylabel(m1.name)
        ax.legend(fontsize=8)
        pf = _save(fig, plots / f"{study.name}_pareto.png", files)
        lines += ["## Pareto front", "", f"![pareto]({pf.name})", ""]
    md = plots / f"{study.name}.md"
    md.write_text("\n".join(lines))
    return [md, *files]


def _trial_counts(rows: list[dict]) -> str:
    """How the trials ended: complete, pruned by the successive halving, pruned for a constraint broken for
    good, failed (killed, then asked again), running."""
    n = {
        "complete": sum(r["state"] == "complete" for r in rows),
        "pruned by the successive halving": sum(r["pruned_by"] == "halving" for r in rows),
        "pruned for a constraint broken for good": sum(r["pruned_by"] == "constraint" for r in rows),
        "failed or killed": sum(r["state"] == "fail" for r in rows),
        "running": sum(r["state"] == "running" for r in rows),
    }
    return ", ".join(f"{v} {k}" for k, v in n.items() if v or k == "complete")


def _importance(study: Study, folder: Path) -> dict[str, float]:
    """Importance of each variable for the first objective over the finished trials, by Optuna's default
    evaluator (PED-ANOVA, which ranks what achieves low values: a maximised objective is negated); {} when
    fewer than two trials finished or every value is the same."""
    optuna = require_optuna()
    ostudy = optuna.load_study(study_name=study.name, storage=storage_url(folder))
    finished = [t for t in ostudy.trials if t.state.name == "COMPLETE"]
    if len(finished) < 2 or len({t.values[0] for t in finished}) < 2:
        return {}
    import warnings

    try:
        sign = -1.0 if study.objectives[0].direction == "maximize" else 1.0
        with warnings.catch_warnings():  # its reminder that it ranks low values: the sign above handles it
            warnings.simplefilter("ignore", UserWarning)
            return optuna.importance.get_param_importances(ostudy, target=lambda t: sign * t.values[0])
    except (RuntimeError, ValueError):  # too few distinct designs for the evaluator
        return {}
