"""PNG figures of a logged run (matplotlib Figure objects, saved with the Agg canvas; no pyplot), from a registry of panels.

A panel is a function ``(PlotContext) -> matplotlib Figure | None`` registered under a name; it
returns None when the log has nothing for it (e.g. no square net, no winch). Later run types add
panels without touching this module's callers:

    from netsim.replay.plots import panel

    @panel("winch_length", order=60)
    def winch_length(ctx):
        if "winch_length_m" not in ctx.log.scalars:
            return None
        fig, ax = ctx.figure()
        ax.plot(ctx.log.t, ctx.log.scalars["winch_length_m"])
        return fig

``make_plots(log, out_dir)`` writes ``<name>.png`` for every applicable panel, in ``order``.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from netsim.log.reader import RunLog
from netsim.metrics.deployment import EFFECTIVE_AREA_FRACTION
from netsim.replay.derived import Derived, as_log

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.figure import Figure

DPI = 120
FIGSIZE = (7.0, 4.0)


@dataclass
class PlotContext:
    log: RunLog
    derived: Derived
    title: str = ""

    def figure(self, nrows: int = 1, ncols: int = 1, figsize: tuple[float, float] = FIGSIZE, **kw):
        from matplotlib.figure import Figure  # no pyplot: no global backend state, Agg on savefig

        fig = Figure(figsize=figsize, layout="constrained")
        ax = fig.subplots(nrows, ncols, **kw)
        return fig, ax

    def finish(self, fig, ax, ylabel: str, title: str, xlabel: str = "time [s]", legend: bool = True):
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.set_title(f"{self.title}: {title}" if self.title else title)
        ax.grid(True, alpha=0.3)
        if legend and ax.get_legend_handles_labels()[0]:
            ax.legend(loc="best", fontsize="small")
        return fig


@dataclass(frozen=True)
class Panel:
    name: str
    make: Callable[[PlotContext], Figure | None]
    order: int = 100


PANELS: dict[str, Panel] = {}


def panel(name: str, order: int = 100):
    """Register a panel function under ``name`` (replaces a panel of the same name)."""

    def deco(fn):
        PANELS[name] = Panel(name, fn, order)
        return fn

    return deco


def registered_panels() -> list[Panel]:
    return sorted(PANELS.values(), key=lambda p: (p.order, p.name))


# --- deployment panels -----------------------------------------------------------------------------


@panel("mouth_area", order=10)
def mouth_area(ctx: PlotContext):
    d = ctx.derived
    if d.mouth_area is None:
        return None
    t, A = ctx.log.t, d.mouth_area
    fig, ax = ctx.figure()
    ax.plot(t, A, lw=1.5, label="A(t)")
    if d.net_side is not None:
        L2 = d.net_side**2
        ax.axhline(
            EFFECTIVE_AREA_FRACTION * L2,
            color="C3",
            ls="--",
            lw=1,
            label=f"{EFFECTIVE_AREA_FRACTION} L² = {EFFECTIVE_AREA_FRACTION * L2:.2f} m²",
        )
        ax.axhline(L2, color="0.5", ls=":", lw=1, label=f"L² = {L2:.2f} m²")
    i = d.i_max_area
    ratio = f" = {A[i] / d.net_side**2:.3f} L²" if d.net_side else ""
    ax.plot(t[i], A[i], "o", color="C1", label=f"A_max = {A[i]:.2f} m²{ratio} at t = {t[i]:.2f} s")
    return ctx.finish(fig, ax, "mouth area [m²]", "mouth area")


def snapshot_indices(t: np.ndarray, i_special: int | None, n: int = 6) -> list[int]:
    """About ``n`` sample indices spread over the run, always including ``i_special``."""
    if len(t) == 0:
        return []
    idx = set(np.linspace(0, len(t) - 1, n).round().astype(int).tolist())
    if i_special is not None:
        # drop the regular index nearest the special one so the two do not overlap
        near = min(idx, key=lambda i: abs(i - i_special))
        if abs(near - i_special) < max(1, len(t) // (2 * n)) and near not in (0, len(t) - 1):
            idx.discard(near)
        idx.add(int(i_special))
    return sorted(idx)


@panel("mouth_shape", order=20)
def mouth_shape(ctx: PlotContext):
    import matplotlib as mpl

    d = ctx.derived
    if d.topo is None:
        return None
    t, pos = ctx.log.t, ctx.log.pos
    idx = snapshot_indices(t, d.i_max_area)
    fig, ax = ctx.figure(figsize=(7.6, 5.8))
    cmap = mpl.colormaps["viridis"]
    per = d.topo.perimeter
    for k, i in enumerate(idx):
        xy = pos[i, per, :2]
        xy = np.vstack([xy, xy[:1]])
        special = i == d.i_max_area
        color = "C3" if special else cmap(k / max(1, len(idx) - 1))
        label = f"t = {t[i]:.2f} s" + (" (A_max)" if special else "")
        ax.plot(xy[:, 0], xy[:, 1], "-", color=color, lw=2.2 if special else 1.2, label=label)
        cm = pos[i, d.topo.corner_mass_nodes, :2]
        ax.plot(cm[:, 0], cm[:, 1], "s", color=color, ms=4)
    ax.plot([], [], "s", color="0.4", ms=4, label="corner masses")
    ax.set_aspect("equal", adjustable="datalim")
    ctx.finish(fig, ax, "y [m]", "mouth shape (x-y projection)", xlabel="x [m]", legend=False)
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize="small")
    return fig


@panel("net_height", order=30)
def net_height(ctx: PlotContext):
    d = ctx.derived
    if d.net_height is None:
        return None
    fig, ax = ctx.figure()
    ax.plot(ctx.log.t, d.net_height, color="C2", label="h(t)")
    if d.i_max_area is not None:
        ax.axvline(ctx.log.t[d.i_max_area], color="0.5", ls=":", lw=1, label="time of A_max")
    return ctx.finish(fig, ax, "net height [m]", "net height")


@panel("centroid_velocity", order=40)
def centroid_velocity(ctx: PlotContext):
    d = ctx.derived
    if d.centroid_velocities is None or d.centroid_bounds is None:
        return None
    vc, vn = d.centroid_velocities
    b = d.centroid_bounds
    t = ctx.log.t
    fig, ax = ctx.figure()
    ax.plot(t, vc[:, 2], color="C1", label="corner masses v̄_c,z")
    ax.plot(t, vn[:, 2], color="C0", label="net proper v̄_net,z")
    for (lo, hi), color, name in ((b["v_corner_bounds_m_s"], "C1", "v̄_c"), (b["v_net_bounds_m_s"], "C0", "v̄_net")):
        ax.axhline(lo, color=color, ls="--", lw=0.9, label=f"{name} bounds [{lo:.3f}, {hi:.3f}]")
        ax.axhline(hi, color=color, ls="--", lw=0.9)
    ax.axhline(b["p0_over_M_m_s"], color="k", ls=":", lw=0.9, label=f"p0/M = {b['p0_over_M_m_s']:.3f}")
    ctx.finish(fig, ax, "velocity along z [m/s]", "centroid velocities and analytic bounds", legend=False)
    ax.legend(loc="lower right", fontsize="small")
    return fig


def selected_threads(log: RunLog, d: Derived) -> list[tuple[int, str]]:
    """A few threads worth showing, labelled with thesis numbers (1-based): the most loaded corner
    thread, the most loaded inner thread, and a thread at the net centre (square nets)."""
    if log.tension.size == 0:
        return []
    links, cm = log.links, d.is_corner_mass
    corner = cm[links].any(axis=1)
    peak = log.tension.max(axis=0)
    picks: list[tuple[int, str]] = []
    for sel, what in ((corner, "most loaded corner thread"), (~corner, "most loaded inner thread")):
        if sel.any():
            j = int(np.flatnonzero(sel)[np.argmax(peak[sel])])
            picks.append((j, what))
    if d.topo is not None:
        c = d.topo.central_node
        at_centre = np.flatnonzero((links == c).any(axis=1) & ~corner)
        if len(at_centre) and int(at_centre[0]) not in [j for j, _ in picks]:
            picks.append((int(at_centre[0]), "central thread"))
    return [(j, f"{what} {j + 1} (nodes {links[j, 0] + 1}-{links[j, 1] + 1})") for j, what in picks]


@panel("tension", order=50)
def tension(ctx: PlotContext):
    log = ctx.log
    if log.tension.size == 0 and "max_tension_N" not in log.scalars:
        return None
    fig, ax = ctx.figure()
    t = log.t
    if "peak_tension_since_last_N" in log.scalars:
        ax.plot(
            t,
            log.scalars["peak_tension_since_last_N"],
            color="0.6",
            lw=1.0,
            label="peak since the previous sample (all steps)",
        )
    if "max_tension_N" in log.scalars:
        ax.plot(t, log.scalars["max_tension_N"], color="k", lw=1.4, label="max over threads (sampled)")
    elif log.tension.size:
        ax.plot(t, log.tension.max(axis=1), color="k", lw=1.4, label="max over threads")
    for n, (j, label) in enumerate(selected_threads(log, ctx.derived)):
        ax.plot(t, log.tension[:, j], lw=1.0, alpha=0.9, color=f"C{n}", ls=("-", "--", ":")[n % 3], label=label)
    return ctx.finish(fig, ax, "tension [N]", "thread tensions")


@panel("energy", order=60)
def energy(ctx: PlotContext):
    """The system's kinetic energy, every potential energy a component declares, and the mechanical
    energy of the books (netsim.metrics.books)."""
    from netsim.metrics.books import mechanical_energy

    log = ctx.log
    if log.part("system") is None:
        return None
    fig, ax = ctx.figure()
    ke = log.channel("system")["kinetic_energy_J"]
    ax.plot(log.t[: len(ke)], ke, label="kinetic (system)")
    for key, name in log.declared("potential_energy"):
        v = log.channel(key)[name]
        if np.any(v):
            ax.plot(log.t[: len(v)], v, label=f"{key}: {name.removesuffix('_J').replace('_', ' ')}")
    mech = mechanical_energy(log)
    ax.plot(log.t[: len(mech)], mech, color="k", lw=1.4, label="mechanical (books)")
    return ctx.finish(fig, ax, "energy [J]", "energies")


# --- tether, winch (runs with a tether only) -------------------------------------------------------


def _line(log) -> dict:
    """The observables of the line the chaser's winch reels (netsim.log.reader.RunLog.reeled_line)."""
    return log.reeled_line()[1]


@panel("winch", order=70)
def winch(ctx: PlotContext):
    """Tether length (paid out by the winch, actual port-to-net span) over winch rate (commanded,
    achieved = finite difference of the paid-out length)."""
    d = ctx.derived
    if not d.has_tether:
        return None
    w, line, t = ctx.log.channel("winch"), _line(ctx.log), d.tether_t
    fig, (ax_l, ax_r) = ctx.figure(2, 1, figsize=(7.0, 5.6), sharex=True)
    ax_l.plot(t, w["length_m"], color="C0", lw=1.5, label="paid out L_t")
    ax_l.plot(t, line["span_m"], color="C1", lw=1.2, ls="--", label="actual span (port to net)")
    ctx.finish(fig, ax_l, "tether length [m]", "winch: tether length", xlabel="")
    cmd = np.asarray(w["rate_cmd_m_s"], dtype=float)
    ax_r.plot(t, d.winch_rate_achieved, color="C0", lw=1.0, label="achieved dL_t/dt")
    if np.isfinite(cmd).any():
        ax_r.plot(t, cmd, color="C3", lw=1.5, ls="--", label="commanded")  # NaN (free spooling): gaps
    else:
        ax_r.plot([], [], color="C3", ls="--", label="commanded: none (free spooling)")
    ctx.finish(fig, ax_r, "winch rate [m/s]", "winch rate")
    ax_r.ticklabel_format(axis="y", useOffset=False)
    vals = np.concatenate([d.winch_rate_achieved, cmd])
    vals = vals[np.isfinite(vals)]
    if len(vals) and np.ptp(vals) < 0.1:  # a constant rate: no axis zoomed on round-off
        mid = 0.5 * (vals.min() + vals.max())
        ax_r.set_ylim(mid - 0.5, mid + 0.5)
    return fig


@panel("tether_tension", order=80)
def tether_tension(ctx: PlotContext):
    d = ctx.derived
    if not d.has_tether:
        return None
    line, t = _line(ctx.log), d.tether_t
    fig, ax = ctx.figure()
    ax.plot(t, line["max_tension_N"], color="k", lw=1.4, label="max over tether segments")
    ax.plot(t, line["winch_tension_N"], color="C4", lw=1.0, label="at the winch")
    return ctx.finish(fig, ax, "tension [N]", "tether tensions")


@panel("contacts", order=90)
def contacts(ctx: PlotContext):
    """Capture runs: simultaneous contacts over time, and the normal and friction forces on the nodes
    of metrics.capture.REPORTED_NODES (S4: node 15 on the top face, node 9 on the lateral one)."""
    from netsim.metrics.capture import REPORTED_NODES

    c = ctx.log.channel("target")
    if not c:
        return None
    c = {**c, "t": c["t_s"]}
    fig, (ax_n, ax_f) = ctx.figure(2, 1, figsize=(7.0, 5.6), sharex=True)
    ax_n.step(c["t"], c["target_contacts"], where="post", color="C0", lw=1.2, label="node-target")
    ax_n.step(c["t"], c["node_contacts"], where="post", color="C1", lw=1.0, label="node-node")
    ctx.finish(fig, ax_n, "contacts [-]", "simultaneous contacts", xlabel="")
    for k, node in enumerate(REPORTED_NODES):
        if node <= c["normal_force_N"].shape[1]:
            ax_f.plot(c["t"], c["normal_force_N"][:, node - 1], color=f"C{k}", lw=1.2, label=f"node {node} normal")
            ax_f.plot(
                c["t"],
                c["friction_force_N"][:, node - 1],
                color=f"C{k}",
                lw=1.0,
                ls="--",
                label=f"node {node} friction",
            )
    return ctx.finish(fig, ax_f, "force [N]", "contact forces (sampled)")


# --- driver ----------------------------------------------------------------------------------------


def make_plots(
    log_path: str | Path | RunLog, out_dir: str | Path, panels: Sequence[str] | None = None, title: str | None = None
) -> list[Path]:
    """Write one PNG per applicable panel into ``out_dir``; returns the paths written.

    Args:
        log_path: a netsim log (``run.mcap``) or a RunLog.
        out_dir: created if missing.
        panels: names of the panels to draw (default: every registered panel).
        title: prefix of the figure titles (default: the scenario name from the run metadata).
    """
    log = as_log(log_path)
    if len(log.t) == 0:
        return []
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    ctx = PlotContext(
        log=log, derived=Derived(log), title=title if title is not None else log.metadata.get("scenario", "")
    )
    chosen: Iterable[Panel]
    if panels is None:
        chosen = registered_panels()
    else:
        unknown = [p for p in panels if p not in PANELS]
        if unknown:
            raise KeyError(f"unknown plot panel(s) {unknown}; known: {sorted(PANELS)}")
        chosen = [PANELS[p] for p in panels]
    written = []
    for p in chosen:
        fig = p.make(ctx)
        if fig is None:
            continue
        path = out_dir / f"{p.name}.png"
        fig.savefig(path, dpi=DPI)
        written.append(path)
    return written
