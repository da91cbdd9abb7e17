"""Figures from a sweep's results table: heatmaps of metrics over two swept axes (the published
sensitivity figures' form), line plots over one axis, and histograms of Monte-Carlo outcomes."""
from __future__ import annotations

from pathlib import Path

import numpy as np


def _table(folder: Path) -> list[dict]:
    import pyarrow.parquet as pq

    return pq.read_table(Path(folder) / "results.parquet").to_pylist()


def swept_columns(rows: list[dict]) -> list[str]:
    """The swept parameters' columns (dotted paths), in table order."""
    fixed = {"sample", "status", "message", "wall_time_s", "seed", "key"}
    return [c for c in rows[0] if "." in c and c not in fixed] if rows else []


def sweep_plots(folder: str | Path, metrics: list[str] | None = None, x: str | None = None,
                y: str | None = None) -> list[Path]:
    """PNG figures in ``folder/plots``: per metric, a heatmap over (x, y) for a 2-axis grid, a line
    plot over x for one axis, or a histogram across Monte-Carlo samples. Returns the files."""
    from matplotlib.figure import Figure

    folder = Path(folder)
    rows = [r for r in _table(folder) if r["status"] == "completed"]
    if not rows:
        return []
    axes = swept_columns(rows)
    x = x or (axes[0] if axes else None)
    y = y or (axes[1] if len(axes) > 1 else None)
    skip = set(axes) | {"sample", "status", "message", "wall_time_s", "seed", "key"}
    metrics = metrics or [c for c in rows[0] if c not in skip and isinstance(rows[0][c], (int, float))]
    out_dir = folder / "plots"
    out_dir.mkdir(exist_ok=True)
    files = []
    for name in metrics:
        fig = Figure(figsize=(5.2, 4.2), layout="constrained")
        ax = fig.add_subplot()
        if any(r.get("sample") is not None for r in rows) and not y:
            v = np.array([r[name] for r in rows if r.get(name) is not None], float)
            ax.hist(v, bins=min(30, max(5, len(v) // 5)))
            lo, hi = np.percentile(v, [2.5, 97.5]) if v.size else (np.nan, np.nan)
            ax.set_title(f"{name}: mean {v.mean():.4g}, 95 % [{lo:.4g}, {hi:.4g}] (n = {v.size})", fontsize=8)
            ax.set_xlabel(name)
        elif y:
            xs = sorted({r[x] for r in rows})
            ys = sorted({r[y] for r in rows})
            grid = np.full((len(ys), len(xs)), np.nan)
            for r in rows:
                if r.get(name) is not None:
                    grid[ys.index(r[y]), xs.index(r[x])] = r[name]
            im = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis")
            ax.set_xticks(range(len(xs)), [f"{v:g}" for v in xs])
            ax.set_yticks(range(len(ys)), [f"{v:g}" for v in ys])
            ax.set_xlabel(x)
            ax.set_ylabel(y)
            fig.colorbar(im, ax=ax, label=name)
        else:
            pts = sorted((r[x], r[name]) for r in rows if r.get(name) is not None)
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-")
            ax.set_xlabel(x)
            ax.set_ylabel(name)
        f = out_dir / f"{name}.png"
        fig.savefig(f, dpi=110)
        files.append(f)
    return files
