"""Figures and tables from a sweep's results (``netsim sweep-plot DIR``), by the sweep's form:

- **Monte-Carlo** (the sweep has distribution axes): per metric, the distribution of each grid
  group's samples (e.g. one per contact model) as overlaid histograms, and ``monte_carlo_summary.md``:
  per group and metric the number of samples, how many had the event (an event that does not
  happen is a null), mean, standard deviation, the 95 % confidence interval of the mean (Student t)
  and the 2.5-97.5 % range of the samples.
- **Capture classification** (the results carry ``capture_outcome``): the robustness table,
  ``robustness_table.md`` and ``.png``: per case envelopment / envelopment >= 10 s / slip-off /
  fly-away (docs/models/scenarios.md S5's classification) with the event times.
- **Grids**: per metric a heatmap over two swept axes (the published sensitivity figures' form,
  values written in the cells) or a line plot over one.

Files go to ``DIR/plots``.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import TypeGuard

import numpy as np

from netsim.sweep.table import render_figure, render_markdown, wilson

_FIXED = {"sample", "status", "message", "wall_time_s", "seed", "key"}
#: the capture classification's columns (netsim.metrics.capture), in the published table's order
CLASSIFICATION = (
    ("envelopment", "envelopment_s"),
    (">= 10 s", "sufficient_for_closure"),
    ("slip-off", "slip_off"),
    ("fly-away", "fly_away"),
)


def load_results(folder: str | Path) -> tuple[list[dict], dict]:
    """(rows of results.parquet, the sweep's description: grid and distribution columns)."""
    import pyarrow.parquet as pq

    folder = Path(folder)
    rows = pq.read_table(folder / "results.parquet").to_pylist()
    meta_file = folder / "sweep.json"
    if meta_file.is_file():
        meta = json.loads(meta_file.read_text())
    else:  # a table written before sweep.json existed: every dotted column is a grid axis
        meta = {"grid_columns": swept_columns(rows), "distribution_columns": []}
    return rows, meta


def swept_columns(rows: list[dict]) -> list[str]:
    """The swept parameters' columns (dotted paths and ``variants``), in table order."""
    return [c for c in rows[0] if ("." in c or c == "variants") and c not in _FIXED] if rows else []


def _is_value(x) -> TypeGuard[float]:
    """A finite number (not a flag, not a missing event)."""
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def _classified(row: dict, column: str) -> bool:
    """Whether a run has a classification: an event time column (``*_s``) by its presence, a flag by
    its value."""
    return row.get(column) is not None if column.endswith("_s") else bool(row.get(column))


def _group_key(row: dict, grid: list[str]) -> str:
    """A grid group's name: its label columns when it has some (they name the case), else its values."""
    labels = [c for c in grid if c.startswith("label.")]
    return ", ".join(f"{row[c]}" for c in (labels or grid) if c in row) or "all"


def paired_differences(rows: list[dict], grid: list[str], metric: str) -> list[dict]:
    """Per grid group after the first: the mean difference to the first group over the Monte-Carlo
    samples where both have the event (the draws are common to the groups, so the difference of
    each sample is paired), with the 95 % interval of that mean (Student t)."""
    by_group: dict[str, dict] = {}
    for r in rows:
        v = r.get(metric)
        if r.get("sample") is not None and _is_value(v):
            by_group.setdefault(_group_key(r, grid), {})[r["sample"]] = float(v)
    names = list(dict.fromkeys(_group_key(r, grid) for r in rows))
    if len(names) < 2 or names[0] not in by_group:
        return []
    first = by_group[names[0]]
    out = []
    for name in names[1:]:
        other = by_group.get(name, {})
        d = np.array([other[s] - first[s] for s in sorted(set(first) & set(other))])
        std, half = _mean_interval(d)
        out.append(
            {
                "group": name,
                "versus": names[0],
                "pairs": int(d.size),
                "mean": float(d.mean()) if d.size else float("nan"),
                "ci95_half": half,
            }
        )
    return out


def _mean_interval(v: np.ndarray) -> tuple[float, float]:
    """Half-width of the 95 % confidence interval of the mean (Student t), NaN below two samples."""
    if v.size < 2:
        return float("nan"), float("nan")
    from scipy.stats import t

    half = float(t.ppf(0.975, v.size - 1) * v.std(ddof=1) / math.sqrt(v.size))
    return float(v.std(ddof=1)), half


def monte_carlo_summary(rows: list[dict], grid: list[str], metric: str) -> list[dict]:
    """Per grid group: n runs, n with the event, mean, std, 95 % CI half-width of the mean, 2.5/97.5 %."""
    groups: dict[str, list] = {}
    for r in rows:
        groups.setdefault(_group_key(r, grid), []).append(r.get(metric))
    out = []
    for name, vals in groups.items():
        v = np.array([x for x in vals if _is_value(x)], float)
        std, half = _mean_interval(v)
        lo, hi = np.percentile(v, [2.5, 97.5]) if v.size else (np.nan, np.nan)
        out.append(
            {
                "group": name,
                "runs": len(vals),
                "events": int(v.size),
                "event_fraction_ci95": wilson(int(v.size), len(vals)),
                "mean": float(v.mean()) if v.size else float("nan"),
                "std": std,
                "ci95_half": half,
                "p2_5": float(lo),
                "p97_5": float(hi),
                "values": v,
            }
        )
    return out


def _fmt(x: float | None, digits: int = 3) -> str:
    """Fixed decimals for ordinary magnitudes, significant digits for small ones (an error of 1e-9)."""
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "—"
    return f"{x:.{digits}f}" if x == 0 or abs(x) >= 10**-digits * 100 else f"{x:.2g}"


def robustness_rows(rows: list[dict], grid: list[str]) -> list[str]:
    """The robustness table as markdown lines, one row per point."""
    names = [c for c in grid if c != "variants"] or grid
    head = (
        [c.removeprefix("label.") for c in names]
        + [label for label, _ in CLASSIFICATION]
        + ["first contact [s]", "envelopment [s]", "longest envelopment [s]", "slip-off [s]", "outcome", "status"]
    )
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        yes = ["yes" if _classified(r, col) else "no" for _, col in CLASSIFICATION]
        cells = (
            [str(r.get(c)) for c in names]
            + yes
            + [
                _fmt(r.get("first_contact_s"), 2),
                _fmt(r.get("envelopment_s"), 2),
                _fmt(r.get("envelopment_duration_s"), 1),
                _fmt(r.get("slip_off_s"), 2),
                str(r.get("capture_outcome") or "—"),
                f"{r['status']}{': ' + r['message'] if r.get('message') else ''}",
            ]
        )
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def sweep_plots(
    folder: str | Path, metrics: list[str] | None = None, x: str | None = None, y: str | None = None
) -> list[Path]:
    """Figures (and the summary tables) in ``folder/plots``; returns the files written."""
    folder = Path(folder)
    all_rows, meta = load_results(folder)
    rows = [r for r in all_rows if r["status"] == "completed"]
    out_dir = folder / "plots"
    out_dir.mkdir(exist_ok=True)
    spec = table_spec(meta)
    files = []
    if spec is not None:  # the sweep's declared table: every point is a row, failed and pending ones too
        files += declared_table(spec, all_rows, meta, folder, out_dir)
    if not rows:
        return files
    grid = [c for c in meta["grid_columns"] if c in rows[0] or c == "variants"]
    drawn = list(meta.get("distribution_columns") or [])
    skip = set(swept_columns(rows)) | set(grid) | set(drawn) | _FIXED
    metrics = metrics or [
        c
        for c in rows[0]
        if c not in skip
        and any(  # an event may be null in some runs
            _is_value(r.get(c)) for r in rows
        )
    ]
    if drawn:
        return files + _monte_carlo(rows, grid, metrics, out_dir)
    if "capture_outcome" in rows[0] and spec is None:
        files += _robustness(all_rows, grid, out_dir)
    numeric = [c for c in grid if all(isinstance(r.get(c), (int, float)) for r in rows)]
    x = x or (numeric[0] if numeric else None)
    y = y or (numeric[1] if len(numeric) > 1 else None)
    if x is None:
        return files
    return files + _grid(rows, metrics, x, y, out_dir)


def table_spec(meta: dict) -> dict | None:
    """The sweep's ``table:`` section: from its sweep file as it is now (a table edited after the run
    renders without re-running), else as recorded in sweep.json when the sweep ran."""
    from netsim.sweep.expand import load_sweep

    source = meta.get("source")
    if source and Path(source).is_file():
        return load_sweep(source).table
    return meta.get("table")


def declared_table(spec: dict, rows: list[dict], meta: dict, folder: Path, out_dir: Path) -> list[Path]:
    """``plots/<name>.md`` (and ``.png`` with a figure) from the sweep's ``table:`` section."""
    done = sum(r["status"] == "completed" for r in rows)
    wall = sum(r.get("wall_time_s") or 0.0 for r in rows)
    versions = sorted({str(r["mujoco_version"]) for r in rows if r.get("mujoco_version")})
    ran_on = f"MuJoCo {', '.join(versions)}" if versions else "MuJoCo version not recorded"
    header = [
        f"`netsim sweep {meta.get('source', '<sweep file>')} --out {folder}` then `netsim sweep-plot {folder}`: "
        f"{len(rows)} points, {done} completed, {wall / 60:.0f} min of run wall time in all; {ran_on}."
    ]
    name = meta.get("name") or folder.name
    md = out_dir / f"{name}.md"
    md.write_text(render_markdown(spec, rows, header))
    png = render_figure(
        spec,
        [r for r in rows if r["status"] == "completed"] if spec.get("figure", {}).get("kind") == "bars" else rows,
        out_dir / f"{name}.png",
    )
    return [md] + ([png] if png else [])


def embed_table(folder: Path, page: Path) -> None:
    """Replace the block ``<!-- sweep-table: NAME -->`` ... ``<!-- /sweep-table -->`` of a Markdown page
    with the sweep's rendered table (``plots/NAME.md``): a page quotes a table where it is generated,
    never by hand. ValueError (one line) when the page has no such block or the table is missing."""
    import re

    meta = json.loads((folder / "sweep.json").read_text())
    name = meta.get("name") or folder.name
    table = folder / "plots" / f"{name}.md"
    if not table.is_file():
        raise ValueError(f"{folder}: no declared table {table.name} (the sweep file has no table: section)")
    text = page.read_text()
    pattern = re.compile(rf"(<!-- sweep-table: {re.escape(name)} -->\n).*?(<!-- /sweep-table -->)", re.S)
    if not pattern.search(text):
        raise ValueError(f"{page}: no block <!-- sweep-table: {name} --> ... <!-- /sweep-table -->")
    page.write_text(pattern.sub(lambda m: m.group(1) + table.read_text() + m.group(2), text, count=1))


def _monte_carlo(rows, grid, metrics, out_dir: Path) -> list[Path]:
    from matplotlib.figure import Figure

    files, md = (
        [],
        [
            "| metric | group | runs | with the event (95 % CI of the fraction) | mean | std | 95 % CI of the mean "
            "| 2.5-97.5 % of the runs |",
            "|---|---|---|---|---|---|---|---|",
        ],
    )
    for name in metrics:
        summary = monte_carlo_summary(rows, grid, name)
        fig = Figure(figsize=(6.0, 4.2), layout="constrained")
        ax = fig.add_subplot()
        pooled = np.concatenate([s["values"] for s in summary]) if summary else np.zeros(0)
        bins = np.histogram_bin_edges(pooled, bins=min(30, max(5, pooled.size // 8))) if pooled.size else 10
        for s in summary:
            lo, hi = s["event_fraction_ci95"]
            md.append(
                f"| {name} | {s['group']} | {s['runs']} | {s['events']} ({100 * lo:.0f}-{100 * hi:.0f} %) | "
                f"{_fmt(s['mean'])} | {_fmt(s['std'])} | "
                f"± {_fmt(s['ci95_half'])} | [{_fmt(s['p2_5'])}, {_fmt(s['p97_5'])}] |"
            )
            if s["values"].size:
                # (matplotlib's stub wants bins as a Sequence; it takes the edges as an array)
                ax.hist(
                    s["values"],
                    bins=bins,  # type: ignore[arg-type]
                    histtype="step",
                    linewidth=1.4,
                    label=f"{s['group']}: {_fmt(s['mean'])} ± {_fmt(s['ci95_half'])} ({s['events']}/{s['runs']})",
                )
        ax.set_xlabel(name)
        ax.set_ylabel("runs")
        ax.set_title(f"{name}: mean ± 95 % CI of the mean (runs with the event / runs)", fontsize=8)
        if summary:
            ax.legend(fontsize=7)
        f = out_dir / f"{name}.png"
        fig.savefig(f, dpi=110)
        files.append(f)
    diffs = [
        "",
        "Paired differences (the same draws in every group): mean of (group − first group) over the samples "
        "where both have the event, with its 95 % interval. A difference whose interval excludes 0 is the "
        "model's, not the perturbations'.",
        "",
        "| metric | group − first group | pairs | mean difference | 95 % CI |",
        "|---|---|---|---|---|",
    ]
    for name in metrics:
        for d in paired_differences(rows, grid, name):
            diffs.append(
                f"| {name} | {d['group']} − {d['versus']} | {d['pairs']} | {_fmt(d['mean'])} | "
                f"± {_fmt(d['ci95_half'])} |"
            )
    summary_file = out_dir / "monte_carlo_summary.md"
    summary_file.write_text("\n".join(md + (diffs if len(diffs) > 5 else [])) + "\n")
    return [summary_file, *files]


def _robustness(rows, grid, out_dir: Path) -> list[Path]:
    from matplotlib.figure import Figure

    md = out_dir / "robustness_table.md"
    md.write_text("\n".join(robustness_rows(rows, grid)) + "\n")
    names = [c for c in grid if c != "variants"] or grid
    labels = [" / ".join(str(r.get(c)) for c in names) for r in rows]
    cells = np.array([[_classified(r, col) for _, col in CLASSIFICATION] for r in rows], float)
    fig = Figure(figsize=(6.5, 0.28 * len(rows) + 1.0), layout="constrained")
    ax = fig.add_subplot()
    good = cells.copy()
    good[:, 2:] = 1.0 - good[:, 2:]  # green is good: envelopment and >= 10 s yes, slip-off and fly-away no
    ax.imshow(good, aspect="auto", cmap="RdYlGn", vmin=-0.3, vmax=1.3)
    for i, r in enumerate(rows):
        for j, (_, col) in enumerate(CLASSIFICATION):
            t = r.get("envelopment_duration_s") if col == "sufficient_for_closure" else r.get(col)
            text = ("yes" if cells[i, j] else "no") if not isinstance(t, float) else f"{t:.1f} s"
            ax.text(j, i, text, ha="center", va="center", fontsize=6)
    ax.set_xticks(range(len(CLASSIFICATION)), [c for c, _ in CLASSIFICATION], fontsize=8)
    ax.set_yticks(range(len(rows)), labels, fontsize=6)
    png = out_dir / "robustness_table.png"
    fig.savefig(png, dpi=120)
    return [md, png]


def _grid(rows, metrics, x, y, out_dir: Path) -> list[Path]:
    from matplotlib.figure import Figure

    files = []
    for name in metrics:
        fig = Figure(figsize=(5.2, 4.2), layout="constrained")
        ax = fig.add_subplot()
        if y:
            xs = sorted({r[x] for r in rows})
            ys = sorted({r[y] for r in rows})
            grid = np.full((len(ys), len(xs)), np.nan)
            for r in rows:
                if isinstance(r.get(name), (int, float)):
                    grid[ys.index(r[y]), xs.index(r[x])] = r[name]
            im = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis")
            for (i, j), v in np.ndenumerate(grid):
                if np.isfinite(v):
                    # dark text on viridis' light end (matplotlib's stub types Normalize's result as ArrayLike;
                    # a scalar in gives a scalar out)
                    bright = im.norm(v) > 0.6  # type: ignore[operator]
                    ax.text(j, i, f"{v:.3g}", ha="center", va="center", fontsize=6, color="k" if bright else "w")
            ax.set_xticks(range(len(xs)), [f"{v:g}" for v in xs])
            ax.set_yticks(range(len(ys)), [f"{v:g}" for v in ys])
            ax.set_xlabel(x)
            ax.set_ylabel(y)
            fig.colorbar(im, ax=ax, label=name)
        else:
            pts = sorted((r[x], r[name]) for r in rows if isinstance(r.get(name), (int, float)))
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-")
            ax.set_xlabel(x)
            ax.set_ylabel(name)
        f = out_dir / f"{name}.png"
        fig.savefig(f, dpi=110)
        files.append(f)
    return files
