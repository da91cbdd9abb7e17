"""A sweep file's declarative ``table:`` section, rendered by ``netsim sweep-plot`` as Markdown and as a
figure: the published tables are data beside the sweep that produces them, not a script each.

::

    table:
      title: "S3: the tethered 22 m net, both spool models"
      columns:                                  # one row per point, in the sweep's order
        - {label: spool, value: label.spool}    # a results column: a swept path, a metric, status, ...
        - {label: A_max/L², value: mouth_area_max_ratio, format: "{:.3f}"}
        - {label: beyond distal [s], value: beyond_distal_s, format: intervals}
      probabilities:                            # Monte-Carlo: how often each outcome happens
        group_by: [label.closure]               #   one row per group (the draws are the rest)
        outcome: capture_outcome                #   a categorical (or yes/no) column
      figure:                                   # optional
        kind: bars                              #   bars | probabilities
        group: label.control                    #   bars: one group of bars per value of this column,
        series: [label.spool]                   #   one bar per combination of these,
        values: [mouth_area_max_ratio]          #   one panel per metric
      notes: "free text printed under the table"

A ``format`` is a Python format (``"{:.2f}"``) or one of ``yesno`` (a flag), ``intervals`` (a list of
[start, end] times), ``text`` (as it is, the default). A missing value (an event that did not happen,
a failed point) reads "—". The probabilities are counts with their 95 % Wilson score intervals.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

from netsim.config import ConfigError

NAMED_FORMATS = ("text", "yesno", "intervals")
FIGURE_KINDS = ("bars", "probabilities")
#: the columns every results row has besides the swept paths and the metrics
ROW_COLUMNS = ("sample", "status", "message", "wall_time_s", "seed", "key")


def check_table(spec, src: str, known_columns: set[str] | None) -> dict:
    """The ``table:`` section checked (a one-line ConfigError naming the field otherwise).
    ``known_columns``: the results' columns when the sweep lists its metrics (None: any)."""
    where = "table"
    if not isinstance(spec, dict):
        raise ConfigError(f"{src}: {where}: expected a mapping")
    unknown = set(spec) - {"title", "columns", "probabilities", "figure", "notes"}
    if unknown:
        raise ConfigError(f"{src}: {where}.{sorted(unknown)[0]}: unknown key")
    if not isinstance(spec.get("title"), str):
        raise ConfigError(f"{src}: {where}.title: a table needs a title")

    def column(name, at: str) -> None:
        if not isinstance(name, str):
            raise ConfigError(f"{src}: {at}: expected a column name, got {name!r}")
        if known_columns is not None and name not in known_columns and name not in ROW_COLUMNS:
            raise ConfigError(f"{src}: {at}: {name!r} is not a results column (not swept, not in metrics)")

    columns = spec.get("columns") or []
    if not isinstance(columns, list) or not (columns or spec.get("probabilities")):
        raise ConfigError(f"{src}: {where}.columns: expected a list of {{label, value, format}}")
    for k, col in enumerate(columns):
        at = f"{where}.columns[{k}]"
        if not isinstance(col, dict) or not {"label", "value"} <= set(col) or set(col) - {"label", "value", "format"}:
            raise ConfigError(f"{src}: {at}: expected {{label, value, format}}")
        column(col["value"], at + ".value")
        fmt = col.get("format", "text")
        if fmt not in NAMED_FORMATS:
            try:
                fmt.format(1.5)
            except (ValueError, IndexError, KeyError, AttributeError):
                raise ConfigError(
                    f"{src}: {at}.format: {fmt!r} is neither a Python format like "
                    f"'{{:.2f}}' nor one of {', '.join(NAMED_FORMATS)}"
                ) from None
    prob = spec.get("probabilities")
    if prob is not None:
        at = f"{where}.probabilities"
        if not isinstance(prob, dict) or "outcome" not in prob or set(prob) - {"group_by", "outcome", "order"}:
            raise ConfigError(f"{src}: {at}: expected {{group_by, outcome, order}}")
        for c in outcome_columns(prob):
            column(c, at + ".outcome")
        for c in prob.get("group_by") or []:
            column(c, at + ".group_by")
    fig = spec.get("figure")
    if fig is not None:
        at = f"{where}.figure"
        if not isinstance(fig, dict) or fig.get("kind") not in FIGURE_KINDS:
            raise ConfigError(f"{src}: {at}.kind: expected one of {', '.join(FIGURE_KINDS)}")
        if fig["kind"] == "bars":
            if not {"group", "values"} <= set(fig):
                raise ConfigError(f"{src}: {at}: bars need a group column and values")
            column(fig["group"], at + ".group")
            for c in [*(fig.get("series") or []), *fig["values"]]:
                column(c, at)
        elif prob is None:
            raise ConfigError(f"{src}: {at}: a probabilities figure needs table.probabilities")
    return spec


def outcome_columns(prob: dict) -> list[str]:
    """The categorical columns a probabilities section counts (``outcome``: one name or a list)."""
    return [prob["outcome"]] if isinstance(prob["outcome"], str) else list(prob["outcome"])


def _parsed(value):
    """A results cell as Python: lists and mappings are stored as JSON text."""
    if isinstance(value, str) and value[:1] in "[{":
        try:
            return json.loads(value)
        except ValueError:
            return value
    return value


def cell(value, fmt: str = "text") -> str:
    """One Markdown cell."""
    value = _parsed(value)
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "—"
    if fmt == "yesno":
        return "yes" if value else "no"
    if fmt == "intervals":
        if not value:
            return "—"
        shown = ", ".join(f"{a:.1f}–{b:.1f}" for a, b in value[:3])
        return shown + (f" (+{len(value) - 3})" if len(value) > 3 else "")
    if fmt == "text":
        if isinstance(value, bool):
            return "yes" if value else "no"
        if isinstance(value, (list, tuple)):
            return "+".join(map(str, value)) or "—"
        return str(value).replace("|", "\\|")
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return str(value)
    return fmt.format(value)


def wilson(k: int, n: int, z: float = 1.959964) -> tuple[float, float]:
    """95 % Wilson score interval of a proportion k / n (how often an event happens in n draws)."""
    if n == 0:
        return float("nan"), float("nan")
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return max(0.0, centre - half), min(1.0, centre + half)


def _outcome(row: dict, column: str):
    v = _parsed(row.get(column))
    if row.get("status") != "completed":
        return f"run {row.get('status')}"  # a failed draw is counted, not dropped
    return cell(v) if isinstance(v, bool) else ("—" if v is None else str(v))


def outcome_probabilities(rows: list[dict], group_by: list[str], outcome: str, order=None) -> list[dict]:
    """Per group: the draws run, and for each outcome its count, fraction and 95 % Wilson interval; the
    draws not run yet (a study stopped early) are counted apart (``pending``), not as an outcome."""
    groups: dict[tuple, list] = {}
    pending: dict[tuple, int] = {}
    for r in rows:
        key = tuple(cell(r.get(c)) for c in group_by)
        groups.setdefault(key, [])
        if r.get("status") == "pending":
            pending[key] = pending.get(key, 0) + 1
        else:
            groups[key].append(_outcome(r, outcome))
    seen = list(dict.fromkeys(o for outs in groups.values() for o in outs))
    names = [o for o in (order or []) if o in seen] + [o for o in seen if o not in (order or [])]
    out = []
    for key, outs in groups.items():
        n = len(outs)
        counts = {o: outs.count(o) for o in names}
        out.append(
            {
                "group": key,
                "draws": n,
                "pending": pending.get(key, 0),
                "outcomes": {o: (c, c / n if n else float("nan"), *wilson(c, n)) for o, c in counts.items()},
            }
        )
    return out


def render_markdown(spec: dict, rows: list[dict], header: list[str]) -> str:
    """The table (and the probabilities) as Markdown, under ``header`` lines (the command that made it)."""
    lines = [f"### {spec['title']}", "", *header, ""]
    columns = spec.get("columns") or []
    if columns:
        lines.append("| " + " | ".join(c["label"] for c in columns) + " |")
        lines.append("|" + "---|" * len(columns))
        for r in rows:
            cells = []
            for c in columns:
                text = cell(r.get(c["value"]), c.get("format", "text"))
                if c["value"] == "status" and r.get("message"):
                    text += ": " + cell(r["message"])
                cells.append(text)
            lines.append("| " + " | ".join(cells) + " |")
        lines.append("")
    prob = spec.get("probabilities") or {}
    for outcome in outcome_columns(prob) if prob else []:
        group_by = list(prob.get("group_by") or [])
        table = outcome_probabilities(rows, group_by, outcome, prob.get("order"))
        names = list(dict.fromkeys(o for g in table for o in g["outcomes"]))
        lines.append(f"How often each `{outcome}` happens: count (fraction, its 95 % Wilson interval) of the draws.")
        lines.append("")
        lines.append(
            "| "
            + " | ".join([*(g.removeprefix("label.") for g in group_by), "draws run", *names, "not run yet"])
            + " |"
        )
        lines.append("|" + "---|" * (len(group_by) + 2 + len(names)))
        for g in table:
            cells = [*g["group"], str(g["draws"])]
            for o in names:
                c, p, lo, hi = g["outcomes"][o]
                cells.append(f"{c} ({100 * p:.0f} %, {100 * lo:.0f}–{100 * hi:.0f} %)" if g["draws"] else "—")
            lines.append("| " + " | ".join(cells + [str(g["pending"])]) + " |")
        lines.append("")
    if spec.get("notes"):
        lines += [spec["notes"].strip(), ""]
    return "\n".join(lines)


def render_figure(spec: dict, rows: list[dict], path: Path) -> Path | None:
    """The table's figure (``figure:``) as a PNG at ``path``; None when the table has none."""
    fig_spec = spec.get("figure")
    if not fig_spec:
        return None
    import numpy as np
    from matplotlib.figure import Figure

    if fig_spec["kind"] == "bars":
        group, series, values = fig_spec["group"], list(fig_spec.get("series") or []), list(fig_spec["values"])
        groups = list(dict.fromkeys(cell(r.get(group)) for r in rows))
        kinds = list(dict.fromkeys(tuple(cell(r.get(s)) for s in series) for r in rows))
        fig = Figure(figsize=(max(5.0, 0.9 * len(groups) + 2.0), 2.6 * len(values) + 0.6), layout="constrained")
        axes = fig.subplots(len(values), 1, squeeze=False)[:, 0]
        width = 0.8 / max(1, len(kinds))
        for ax, metric in zip(axes, values):
            for j, kind in enumerate(kinds):
                ys = np.full(len(groups), np.nan)
                for r in rows:
                    v = _parsed(r.get(metric))
                    if (
                        tuple(cell(r.get(s)) for s in series) == kind
                        and isinstance(v, (int, float))
                        and not isinstance(v, bool)
                    ):
                        ys[groups.index(cell(r.get(group)))] = v
                ax.bar(
                    np.arange(len(groups)) + (j - (len(kinds) - 1) / 2) * width,
                    ys,
                    width,
                    label=", ".join(kind) or metric,
                )
            ax.set_xticks(range(len(groups)), groups, fontsize=8)
            ax.set_ylabel(metric, fontsize=8)
            if len(kinds) > 1:
                ax.legend(fontsize=7)
        axes[0].set_title(spec["title"], fontsize=9)
    else:  # probabilities: stacked outcome fractions per group, one panel per outcome column
        prob = spec["probabilities"]
        columns = outcome_columns(prob)
        n_groups = len({tuple(cell(r.get(c)) for c in prob.get("group_by") or []) for r in rows})
        fig = Figure(figsize=(6.5, (0.4 * n_groups + 1.4) * len(columns) + 0.6), layout="constrained")
        axes = fig.subplots(len(columns), 1, squeeze=False)[:, 0]
        for ax, outcome in zip(axes, columns):
            table = outcome_probabilities(rows, list(prob.get("group_by") or []), outcome, prob.get("order"))
            names = list(dict.fromkeys(o for g in table for o in g["outcomes"]))
            left = np.zeros(len(table))
            for o in names:
                frac = np.array([g["outcomes"][o][1] for g in table])
                ax.barh(range(len(table)), frac, left=left, label=o)
                left += frac
            ax.set_yticks(range(len(table)), [" / ".join(g["group"]) or "all" for g in table], fontsize=8)
            ax.set_xlim(0, 1)
            ax.set_xlabel(f"fraction of the draws: {outcome} (Wilson intervals in the table)", fontsize=8)
            ax.legend(fontsize=7, ncols=min(4, len(names)), loc="lower center", bbox_to_anchor=(0.5, 1.0))
        axes[0].set_title(spec["title"], fontsize=9, pad=30)
    fig.savefig(path, dpi=110)
    return path
