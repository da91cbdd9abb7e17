"""The ``netsim`` command line. Every user error is one line on stderr and a non-zero exit."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import typer

from netsim.config import ConfigError
from netsim.config_io import config_reference, config_reference_page, load_config
from netsim.sim.runner import progress_wanted

app = typer.Typer(
    add_completion=False,
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    help="netsim: tether-net deployment and capture simulation on MuJoCo.",
)

EXIT_USAGE, EXIT_DIVERGED, EXIT_INTERRUPTED = 2, 3, 130


def _print_version(value: bool) -> None:
    if value:
        from netsim.sim.simulate import versions

        typer.echo(" ".join(f"{k} {v}" for k, v in versions().items()))
        raise typer.Exit()


@app.callback()
def _root(
    version: bool = typer.Option(
        False,
        "--version",
        callback=_print_version,
        is_eager=True,
        help="print the versions of netsim and of what its results depend on, and exit",
    ),
) -> None:
    """netsim: tether-net deployment and capture simulation on MuJoCo."""


def fail(message: str, code: int = EXIT_USAGE) -> None:
    typer.echo(f"error: {message}", err=True)
    raise typer.Exit(code)


def _output_file(path: Path, option: str) -> Path:
    """``path`` if a file can be written there; else one line naming the option and the problem."""
    parent = path.parent
    if path.is_dir():
        fail(f"{option} {path}: is a folder; give a file name")
    if not parent.is_dir():
        fail(
            f"{option} {path}: the folder {parent} does not exist"
            if not parent.exists()
            else f"{option} {path}: {parent} is not a folder"
        )
    return path


def _output_folder(path: Path, option: str) -> Path:
    """``path`` as a folder to write into (made, with its parents, when missing); else one line."""
    for p in (path, *path.parents):
        if p.exists():
            if not p.is_dir():
                fail(f"{option} {path}: {p} is a file, not a folder")
            break
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        fail(f"{option} {path}: cannot be made ({exc.strerror})")
    return path


def _load(config: Path, overrides: list[str] | None, variants: list[str] | None = None):
    try:
        return load_config(config, overrides or [], variants or [])
    except ConfigError as exc:
        fail(str(exc))


SetOption = typer.Option(None, "--set", help="override a config key: a.b.c=value (repeatable)")
VariantOption = typer.Option(
    None,
    "--variant",
    "-V",
    help="apply a named variant of the config's `variants:` (repeatable, in order, before --set)",
)

METRICS_SHOWN = [
    ("mouth_area_max_ratio", "A_max / L^2", "{:.4f}"),
    ("time_of_max_area_s", "time of A_max [s]", "{:.3f}"),
    ("distance_travelled_m", "distance travelled at A_max [m]", "{:.3f}"),
    ("effective_period_s", "effective period (A > 0.8 L^2) [s]", "{:.3f}"),
    ("max_tension_N", "max thread tension [N]", "{:.1f}"),
    ("max_tether_tension_N", "max tether tension [N]", "{:.1f}"),
    ("tether_length_final_m", "tether length at the end [m]", "{:.2f}"),
    ("winch_rate_achieved_m_s", "achieved pay-out rate [m/s]", "{:.4f}"),
    ("first_contact_s", "first contact with the target [s]", "{:.3f}"),
    ("closure_s", "closure [s]", "{:.3f}"),
    ("reopening_s", "re-opening [s]", "{:.3f}"),
    ("envelopment_s", "envelopment from [s]", "{:.3f}"),
    ("envelopment_duration_s", "longest envelopment [s]", "{:.2f}"),
    ("sufficient_for_closure", "envelopment long enough for closure", "{}"),
    ("slip_off_s", "slip-off [s]", "{:.3f}"),
    ("fly_away", "fly-away", "{}"),
    ("capture_outcome", "capture outcome", "{}"),
    ("beyond_distal_total_s", "corner masses beyond the distal plane [s]", "{:.2f}"),
    ("max_target_contacts", "most simultaneous target contacts", "{:d}"),
    ("closure_time_s", "mouth closed on the target at [s]", "{:.2f}"),
    ("enclosed_duration_s", "enclosed for [s]", "{:.1f}"),
    ("captured", "captured (enclosed to the end)", "{}"),
    ("max_cord_tension_N", "max closing-cord tension [N]", "{:.1f}"),
    ("threads_through_target_max", "threads through the target, most at once", "{:d}"),
    ("chaser_attitude_excursion_deg", "chaser attitude excursion [deg]", "{:.1f}"),
    ("min_chaser_target_clearance_m", "chaser-target clearance, min [m]", "{:.2f}"),
    ("momentum_drift_rel", "momentum drift (rel)", "{:.2e}"),
    ("energy_balance_rel_error", "work-energy balance error (rel)", "{:.2e}"),
    ("mechanical_energy_max_rise_rel", "mechanical energy rise (rel)", "{:.2e}"),
    ("solver_iterations_mean", "solver iterations a step, mean", "{:.1f}"),
    ("solver_capped_steps", "steps the solver stopped at its cap", "{:d}"),
    ("sim_duration_s", "simulated [s]", "{:.3f}"),
    ("wall_time_s", "wall time [s]", "{:.2f}"),
]


def print_metrics(metrics: dict) -> None:
    width = max(len(label) for _, label, _ in METRICS_SHOWN)
    for key, label, fmt in METRICS_SHOWN:
        if key in metrics:
            value = metrics[key]
            typer.echo(f"  {label:<{width}}  {'none' if value is None else fmt.format(value)}")


#: [s of wall per simulated s per node] of the reference integrator on S4 (40 nodes against the cylinder, with
#: its contact events): 79 s for 2.5 s simulated on the project's 2-core VM, against 0.45 s in MuJoCo
REFERENCE_WALL_PER_SIM_S_PER_NODE = 79.0 / 2.5 / 40


def reference_engine_estimate(cfg) -> str:
    """What a run on the reference engine is in for: a rough wall time from S4's measured rate."""
    nodes = cfg.net.nodes_per_side**2 + 4
    minutes = REFERENCE_WALL_PER_SIM_S_PER_NODE * nodes * cfg.sim.duration / 60.0
    return (
        f"engine: reference, the independent adaptive integrator (for verification), is slow: S4's rate "
        f"(32 s of wall per simulated second for 40 nodes, 2-core VM) puts these {nodes} nodes over "
        f"{cfg.sim.duration:g} s at about {minutes:.0f} min; --engine mujoco runs the scenario in MuJoCo"
    )


@app.command()
def run(
    config: Path = typer.Argument(..., help="scenario YAML"),
    set_: list[str] | None = SetOption,
    variant: list[str] | None = VariantOption,
    out: Path | None = typer.Option(None, "--out", help="output folder (default runs/<name>[-<variant>])"),
    engine: str | None = typer.Option(None, "--engine", help="mujoco or reference (same as --set engine=...)"),
    from_: str | None = typer.Option(
        None,
        "--from",
        help="continue from a checkpoint: RUN_DIR (its last), RUN_DIR@t (the one at t [s]) or a .ckpt file",
    ),
):
    """Run a scenario: writes run.mcap, metrics.json, config.yaml and scene.xml (and checkpoints/)."""
    cfg = _load(config, (set_ or []) + ([f"engine={engine}"] if engine else []), variant)
    from netsim.laws.tendon_limit import ThreadMappingError
    from netsim.sim.simulate import simulate

    out_dir = out if out is not None else Path("runs") / (cfg.name + (f"-{cfg.variant}" if cfg.variant else ""))
    if cfg.engine == "reference":
        typer.echo(f"warning: {reference_engine_estimate(cfg)}", err=True)
    try:
        result = simulate(cfg, out_dir, resume_from=from_)
    except (ThreadMappingError, ConfigError, ValueError) as exc:
        fail(str(exc))
    typer.echo(
        f"{cfg.name}: {result.result.status}, {result.result.t_end:.3f} s simulated in "
        f"{result.result.wall_time_s:.2f} s -> {out_dir}/"
    )
    print_metrics(result.metrics)
    if result.result.status == "diverged":
        fail(f"simulation diverged: {result.result.message} (log kept up to the last good sample)", EXIT_DIVERGED)
    if result.result.status == "interrupted":
        fail(result.result.message + " (log kept)", EXIT_INTERRUPTED)
    if result.result.status == "failed":
        fail(f"run stopped: {result.result.message} (log kept up to the last good sample)", EXIT_DIVERGED)


@app.command()
def scene(
    config: Path = typer.Argument(..., help="scenario YAML"),
    set_: list[str] | None = SetOption,
    variant: list[str] | None = VariantOption,
    output: Path = typer.Option(..., "-o", "--output", help="MJCF file to write"),
):
    """Write the generated MuJoCo scene (MJCF) of a scenario."""
    cfg = _load(config, set_, variant)
    from netsim.sim.simulate import build

    _output_file(output, "--output")
    _, sc = build(cfg)
    output.write_text(sc.to_xml())
    typer.echo(f"wrote {output} ({sc.model.nbody - 1} bodies, {sc.model.ntendon} tendons)")


@app.command()
def export(log: Path = typer.Argument(..., help="run.mcap"), output: Path = typer.Argument(..., help="OUT.npz")):
    """Export a log to numpy: t, pos, vel, mass, links, rest_length, tension."""
    from netsim.log.reader import LogError, export_npz, read_log

    _output_file(output, "OUT.npz")
    try:
        data = read_log(log)
    except LogError as exc:
        fail(str(exc))
    export_npz(data, output)
    typer.echo(
        f"wrote {output}: {len(data.t)} samples, {data.pos.shape[1]} nodes, {data.links.shape[0]} threads"
        + (" (log was truncated)" if data.truncated else "")
    )


@app.command()
def metrics(log: Path = typer.Argument(..., help="run.mcap")):
    """Recompute the metrics of a logged run and print them as JSON."""
    from netsim.log.reader import LogError, read_log
    from netsim.metrics.summary import metrics_from_log

    try:
        typer.echo(json.dumps(metrics_from_log(read_log(log)), indent=2))
    except LogError as exc:
        fail(str(exc))


@app.command()
def compare(
    run_a: Path = typer.Argument(..., help="first run.mcap (or its folder)"),
    run_b: Path = typer.Argument(..., help="second run.mcap (or its folder)"),
    as_json: bool = typer.Option(False, "--json", help="print the comparison as JSON"),
):
    """Compare two runs of the same net: RMSE of positions and velocities at common output times."""
    from netsim.log.reader import LogError, read_log
    from netsim.metrics.compare import compare_runs

    logs = []
    for p in (run_a, run_b):
        try:
            logs.append(read_log(p / "run.mcap" if p.is_dir() else p))
        except LogError as exc:
            fail(str(exc))
    try:
        result = compare_runs(*logs)
    except ValueError as exc:
        fail(str(exc))
    if as_json:
        typer.echo(json.dumps(result, indent=2))
        return
    typer.echo(f"{result['common_samples']} common samples up to t = {result['t_end_s']:.3f} s")
    typer.echo(
        f"  position RMSE: max over nodes {1000 * result['max_rmse_pos_m']:.3f} mm "
        f"(node {result['worst_node_pos']}), mean {1000 * result['mean_rmse_pos_m']:.3f} mm"
    )
    typer.echo(
        f"  velocity RMSE: max over nodes {result['max_rmse_vel_m_s']:.4f} m/s, "
        f"mean {result['mean_rmse_vel_m_s']:.4f} m/s"
    )
    if "mouth_area_max_ratio_a" in result:
        typer.echo(
            f"  A_max/L^2: {result['mouth_area_max_ratio_a']:.4f} vs {result['mouth_area_max_ratio_b']:.4f}; "
            f"largest difference in A/L^2 {result['max_mouth_area_ratio_difference']:.4f}, "
            f"in net height {1000 * result['max_net_height_difference_m']:.1f} mm"
        )


@app.command()
def sweep(
    sweep_file: Path = typer.Argument(..., help="sweep YAML (configs/sweeps/)"),
    out: Path = typer.Option(..., "--out", help="output folder (points/, results.parquet, results.csv)"),
    workers: int = typer.Option(1, "--workers", help="parallel runs"),
    executor: str = typer.Option("process", "--executor", help="process (a local pool) or dask"),
    address: str | None = typer.Option(None, "--address", help="a Dask scheduler's address (default: a local cluster)"),
    keep_logs: bool = typer.Option(False, "--keep-logs", help="keep every point's run.mcap"),
    dry_run: bool = typer.Option(False, "--dry-run", help="list the points and exit"),
    remeasure: bool = typer.Option(
        False,
        "--remeasure",
        help="recompute the finished points' metrics from their kept logs with the current code (runs nothing)",
    ),
    set_: list[str] = typer.Option(
        [],
        "--set",
        help="with --remeasure: judge the logs by another capture threshold, capture.KEY=VALUE (repeatable; needs --into)",
    ),
    into: Path | None = typer.Option(
        None, "--into", help="with --remeasure --set: the folder that gets that table (the recorded one stays)"
    ),
):
    """Run a parameter sweep or Monte-Carlo study; resumable (finished points are skipped)."""
    from netsim.sweep.expand import load_sweep
    from netsim.sweep.run import SweepInterrupted, capture_overrides, plan, run_sweep
    from netsim.sweep.run import remeasure as remeasure_points

    try:
        sw = load_sweep(sweep_file)
        if (set_ or into is not None) and not remeasure:
            raise ConfigError("--set and --into go with --remeasure (a sweep's own settings are in its file)")
        if remeasure:
            overrides = capture_overrides(set_)
            c = remeasure_points(sw, out, workers, overrides=overrides, into=into)
            typer.echo(
                f"{sw.name}: {c['remeasured']} of {c['points']} points remeasured from their logs"
                + (f" with {', '.join(f'capture.{k}={v}' for k, v in overrides.items())}" if overrides else "")
                + f", {c['without_log']} finished without a kept log -> {into or out}/results.parquet"
            )
            return
        if dry_run:
            for p, key, resolved in plan(sw):
                typer.echo(f"{p.index:4d} {key} {'invalid ' if resolved is None else ''}{p.params}")
            return
        counts = run_sweep(
            sw,
            out,
            workers=workers,
            executor=executor,
            address=address,
            keep_logs=keep_logs,
            progress=progress_wanted("auto"),
        )
    except ConfigError as exc:
        fail(str(exc))
    except SweepInterrupted as exc:
        typer.echo(str(exc), err=True)
        raise typer.Exit(130) from None
    typer.echo(
        f"{sw.name}: {counts['points']} points, {counts['run']} run now ({counts['failed_now']} failed), "
        f"{counts['skipped']} already done -> {out}/results.parquet, results.csv"
    )


@app.command("sweep-plot")
def sweep_plot(
    folder: Path = typer.Argument(..., help="a sweep's output folder (with results.parquet)"),
    metric: list[str] | None = typer.Option(None, "--metric", help="metrics to plot (default: all numeric)"),
    x: str | None = typer.Option(None, "--x", help="swept path on the x axis"),
    y: str | None = typer.Option(None, "--y", help="swept path on the y axis"),
    into: Path | None = typer.Option(
        None,
        "--into",
        help="a Markdown page whose block "
        "<!-- sweep-table: NAME --> ... <!-- /sweep-table --> gets the "
        "sweep's declared table",
    ),
):
    """The sweep's declared table (DIR/plots/<name>.md, .png), and heatmaps, line plots or Monte-Carlo
    histograms of its metrics (PNG, DIR/plots/)."""
    from netsim.sweep.plots import embed_table, sweep_plots

    if not (folder / "results.parquet").is_file():
        fail(f"{folder}: no results.parquet (run netsim sweep first)")
    files = sweep_plots(folder, metric, x, y)
    for f in files:
        typer.echo(str(f))
    if into is not None:
        try:
            embed_table(folder, into)
        except ValueError as exc:
            fail(str(exc))
        typer.echo(f"{into}: table updated")


@app.command()
def optimize(
    study_file: Path = typer.Argument(..., help="study YAML (configs/studies/)"),
    out: Path = typer.Option(..., "--out", help="output folder (study.db, points/, trials.csv)"),
    workers: int = typer.Option(1, "--workers", help="parallel runs (a trial's draws)"),
    executor: str = typer.Option("process", "--executor", help="process (a local pool), dask, or inline"),
    address: str | None = typer.Option(None, "--address", help="a Dask scheduler's address (default: a local cluster)"),
    validate: int = typer.Option(
        0,
        "--validate",
        help="then run the best design and the base config's own on this many fresh draws (the optimiser never saw "
        "them) -> validation.json",
    ),
    search: bool = typer.Option(
        True,
        "--search/--no-search",
        help="--no-search: run no trial, only the validation (--validate N) of the best trial so far and the base "
        "config's design; the validation's points are cached, so a later search's validation reuses them",
    ),
):
    """Search a design space for the designs that meet a study's objectives under its uncertainty (Optuna);
    resumable: the same command goes on where a killed study stopped."""
    from netsim.optimize.run import best_trials, trial_rows
    from netsim.optimize.run import optimize as run_study
    from netsim.optimize.run import validate as validate_designs
    from netsim.optimize.study import load_study

    if executor not in ("process", "dask", "inline"):
        fail(f"--executor: expected process, dask or inline, got {executor!r}")
    if not search and not validate:
        fail("--no-search: nothing to do without --validate N")
    try:
        st = load_study(study_file)
        if search:
            done = run_study(st, out, workers=workers, executor=executor, address=address, log=typer.echo)
            typer.echo(
                f"{st.name}: {done.finished} trials finished ({done.run_now} now), {done.wall_time_s:.0f} s in all"
                f"{'; stopped by the wall-time budget' if done.stopped_by == 'wall_time' else ''} -> {out}/trials.csv"
            )
        best = best_trials(st, trial_rows(st, out))
        designs: dict[str, dict] = {}
        if not best:
            typer.echo("no trial meets every constraint on every rung's draws: no best design")
        else:
            b = best[0]
            typer.echo(
                f"best: trial {b['trial']}: "
                + ", ".join(f"{v.path}={b[v.path]}" for v in st.variables)
                + " -> "
                + ", ".join(f"{m.name} {b[m.name]:.4g}" for m in st.objectives)
            )
            designs["best"] = {v.path: b[v.path] for v in st.variables}
        designs["base"] = {}
        if validate:
            rows = validate_designs(st, out, designs, validate, workers=workers, executor=executor, address=address)
            for r in rows:
                typer.echo(
                    f"{r['design']} on {r['draws']} fresh draws: "
                    + ", ".join(f"{m.name} {r[m.name]:.4g}" for m in st.objectives)
                    + ("" if r["feasible"] else " (breaks a constraint)")
                )
    except ConfigError as exc:
        fail(str(exc))


@app.command("optimize-plot")
def optimize_plot(folder: Path = typer.Argument(..., help="a study's output folder (with study.db)")):
    """The study's report: best designs with their probability intervals, convergence, parameter importance,
    slices and (several objectives) the Pareto front (DIR/plots/<name>.md and PNGs)."""
    from netsim.optimize.report import study_report

    if not (folder / "study.db").is_file() or not (folder / "study.json").is_file():
        fail(f"{folder}: no study.db (run netsim optimize first)")
    try:
        for f in study_report(folder):
            typer.echo(str(f))
    except ConfigError as exc:
        fail(str(exc))


@app.command()
def decompose(
    assets: list[str] | None = typer.Argument(None, help="asset names or folders (default: every shipped asset)"),
    solid: str | None = typer.Option(
        None,
        "--solid",
        help="'reachable' (the solid a net can reach, into "
        "hulls/) or 'mesh' (the mesh as drawn, into hulls_mesh/); default "
        "the asset's decomposition block",
    ),
    force: bool = typer.Option(False, "--force", help="recompute even when the shipped hulls match"),
):
    """Convex-decompose target assets with CoACD into their hulls/ folders (manifest with coverage)."""
    import dataclasses
    import time

    from netsim.targets.assets import SHIPPED, AssetError, load_asset
    from netsim.targets.decompose import asset_hulls, shipped_folder

    if solid not in (None, "reachable", "mesh"):
        fail(f"--solid: expected 'reachable' or 'mesh', got {solid!r}")
    for name in assets or list(SHIPPED):
        try:
            asset = load_asset(name)
        except AssetError as exc:
            fail(str(exc))
        if solid is not None:
            asset = dataclasses.replace(asset, decomposition={**asset.decomposition, "solid": solid})
        folder = shipped_folder(asset)
        if force and folder is not None and (folder / "manifest.json").is_file():
            (folder / "manifest.json").unlink()
        t0 = time.perf_counter()
        hs = asset_hulls(asset, write_shipped=True)
        cov = hs.manifest["coverage"]
        typer.echo(
            f"{asset.name}: {len(hs.hulls)} hulls (longest {cov.get('longest_hull_m', float('nan')):.2f} m, "
            f"{cov.get('seam_faces', 0)} seam faces), hull/mesh volume {cov['volume_ratio']:.3f}, "
            f"{cov.get('surface', 'whole')} surface covered {100 * cov['surface_covered_fraction']:.2f} % "
            f"(largest gap {cov['largest_gap_m']:.3f} m), {time.perf_counter() - t0:.1f} s -> {hs.folder}"
        )


def _verify_case_names() -> str:
    from netsim.verify import CASES

    return ", ".join(CASES)


@app.command()
def verify(
    cases: list[str] | None = typer.Argument(
        None, help="case names (default: all but crossverify_S1c, which takes minutes): " + _verify_case_names()
    ),
    as_json: bool = typer.Option(
        False,
        "--json",
        help="print each case's pass/fail and its checks' measured and expected values and tolerances as JSON",
    ),
):
    """Run named verification cases and print measured against expected values (exit 1 if one fails)."""
    from netsim.verify import CASES, run_cases

    names = cases or [c for c in CASES if c != "crossverify_S1c"]  # that one takes minutes: ask for it
    unknown = [c for c in names if c not in CASES]
    if unknown:
        fail(f"unknown verification case {unknown[0]!r}; known: {', '.join(CASES)}")
    results = run_cases(names)
    if as_json:
        typer.echo(json.dumps({name: r.as_json() for name, r in results.items()}, indent=2))
    else:
        for name, r in results.items():
            typer.echo(f"{name}: {'PASS' if r.passed else 'FAIL'}  ({r.description})")
            for c in r.checks:
                typer.echo(f"  {c.line()}")
    if not all(r.passed for r in results.values()):
        raise typer.Exit(1)


def _has_display() -> bool:
    """Whether a viewer window can open here: always on macOS and Windows; on Linux, an X or Wayland display."""
    import os

    return not sys.platform.startswith("linux") or bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


@app.command()
def replay(
    log: Path = typer.Argument(..., help="run.mcap"),
    save: Path | None = typer.Option(None, "--save", help="write a Rerun .rrd instead of opening a viewer"),
    spawn: bool | None = typer.Option(None, "--spawn/--no-spawn", help="open a viewer (default: unless --save)"),
):
    """Replay a log in Rerun: 3D net, mouth area, height, tensions, energies, config."""
    from netsim.log.reader import LogError
    from netsim.replay.rerun_replay import build_recording

    spawn = (save is None) if spawn is None else spawn
    if spawn and not _has_display():
        fail(
            "no display to open the Rerun viewer on: write a recording with --save RUN.rrd and open it where "
            "there is one (rerun RUN.rrd)"
        )
    if save is not None:
        _output_file(save, "--save")
    try:
        r = build_recording(log, save=save, spawn=spawn)
    except LogError as exc:
        fail(str(exc))
    typer.echo(f"{r.n_frames} frames" + (f" -> {r.saved}" if r.saved else ""))


@app.command()
def plot(
    log: Path = typer.Argument(..., help="run.mcap"),
    out: Path | None = typer.Option(None, "--out", help="output folder (default: <log folder>/plots)"),
):
    """PNG figures of a log: mouth area and shape, net height, centroid velocities, tensions, energy."""
    from netsim.log.reader import LogError
    from netsim.replay.plots import make_plots

    if not log.exists():
        fail(f"{log}: no such log file")
    folder = _output_folder(out if out is not None else log.parent / "plots", "--out")
    try:
        paths = make_plots(log, folder)
    except LogError as exc:
        fail(str(exc))
    for p in paths:
        typer.echo(str(p))


@app.command("config-reference")
def config_reference_cmd(
    into: Path | None = typer.Option(
        None, "--into", help="rewrite this page below its marker line (docs/configuration.md) instead of printing"
    ),
):
    """Print every config key with its default and unit (Markdown)."""
    if into is None:
        typer.echo(config_reference())
        return
    if not into.is_file():
        fail(f"--into {into}: no such page")
    try:
        into.write_text(config_reference_page(into.read_text(encoding="utf-8")), encoding="utf-8")
    except ValueError as exc:
        fail(f"--into {into}: {exc}")
    typer.echo(f"wrote {into}")


def main() -> None:
    try:
        app()
    except KeyboardInterrupt:
        typer.echo("interrupted", err=True)
        sys.exit(EXIT_INTERRUPTED)


if __name__ == "__main__":
    main()
