"""The ``netsim`` command line. Every user error is one line on stderr and a non-zero exit."""
from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import List, Optional

import typer

from netsim.config import ConfigError

from netsim.config_io import config_reference, load_config
from netsim.sim.runner import progress_wanted

app = typer.Typer(add_completion=False, no_args_is_help=True, pretty_exceptions_enable=False,
                  help="netsim: tether-net deployment and capture simulation on MuJoCo.")

EXIT_USAGE, EXIT_DIVERGED, EXIT_INTERRUPTED = 2, 3, 130


def fail(message: str, code: int = EXIT_USAGE) -> None:
    typer.echo(f"error: {message}", err=True)
    raise typer.Exit(code)


def _load(config: Path, overrides: list[str] | None, variants: list[str] | None = None):
    try:
        return load_config(config, overrides or [], variants or [])
    except ConfigError as exc:
        fail(str(exc))


SetOption = typer.Option(None, "--set", help="override a config key: a.b.c=value (repeatable)")
VariantOption = typer.Option(None, "--variant", "-V", help="apply a named variant of the config's `variants:` "
                             "(repeatable, in order, before --set)")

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
    ("sim_duration_s", "simulated [s]", "{:.3f}"),
    ("wall_time_s", "wall time [s]", "{:.2f}"),
]


def print_metrics(metrics: dict) -> None:
    width = max(len(label) for _, label, _ in METRICS_SHOWN)
    for key, label, fmt in METRICS_SHOWN:
        if key in metrics:
            value = metrics[key]
            typer.echo(f"  {label:<{width}}  {'none' if value is None else fmt.format(value)}")


@app.command()
def run(config: Path = typer.Argument(..., help="scenario YAML"),
        set_: Optional[List[str]] = SetOption,
        variant: Optional[List[str]] = VariantOption,
        out: Optional[Path] = typer.Option(None, "--out", help="output folder (default runs/<name>[-<variant>])"),
        engine: Optional[str] = typer.Option(None, "--engine", help="mujoco or reference (same as --set engine=...)"),
        from_: Optional[str] = typer.Option(None, "--from", help="continue from a checkpoint: RUN_DIR (its last), "
                                            "RUN_DIR@t (the one at t [s]) or a .ckpt file")):
    """Run a scenario: writes run.mcap, metrics.json, config.yaml and scene.xml (and checkpoints/)."""
    cfg = _load(config, (set_ or []) + ([f"engine={engine}"] if engine else []), variant)
    from netsim.laws.tendon_limit import ThreadMappingError
    from netsim.sim.simulate import simulate

    out_dir = out if out is not None else Path("runs") / (cfg.name + (f"-{cfg.variant}" if cfg.variant else ""))
    try:
        result = simulate(cfg, out_dir, resume_from=from_)
    except (ThreadMappingError, ConfigError, ValueError) as exc:
        fail(str(exc))
    typer.echo(f"{cfg.name}: {result.result.status}, {result.result.t_end:.3f} s simulated in "
               f"{result.result.wall_time_s:.2f} s -> {out_dir}/")
    print_metrics(result.metrics)
    if result.result.status == "diverged":
        fail(f"simulation diverged: {result.result.message} (log kept up to the last good sample)",
             EXIT_DIVERGED)
    if result.result.status == "interrupted":
        fail(result.result.message + " (log kept)", EXIT_INTERRUPTED)
    if result.result.status == "failed":
        fail(f"run stopped: {result.result.message} (log kept up to the last good sample)", EXIT_DIVERGED)


@app.command()
def scene(config: Path = typer.Argument(..., help="scenario YAML"),
          set_: Optional[List[str]] = SetOption,
          variant: Optional[List[str]] = VariantOption,
          output: Path = typer.Option(..., "-o", "--output", help="MJCF file to write")):
    """Write the generated MuJoCo scene (MJCF) of a scenario."""
    cfg = _load(config, set_, variant)
    from netsim.sim.simulate import build

    _, sc = build(cfg)
    output.write_text(sc.to_xml())
    typer.echo(f"wrote {output} ({sc.model.nbody - 1} bodies, {sc.model.ntendon} tendons)")


@app.command()
def export(log: Path = typer.Argument(..., help="run.mcap"), output: Path = typer.Argument(..., help="OUT.npz")):
    """Export a log to numpy: t, pos, vel, mass, links, rest_length, tension."""
    from netsim.log.reader import LogError, export_npz, read_log

    try:
        data = read_log(log)
    except LogError as exc:
        fail(str(exc))
    export_npz(data, output)
    typer.echo(f"wrote {output}: {len(data.t)} samples, {data.pos.shape[1]} nodes, {data.links.shape[0]} threads"
               + (" (log was truncated)" if data.truncated else ""))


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
def compare(run_a: Path = typer.Argument(..., help="first run.mcap (or its folder)"),
            run_b: Path = typer.Argument(..., help="second run.mcap (or its folder)"),
            as_json: bool = typer.Option(False, "--json", help="print the comparison as JSON")):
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
    typer.echo(f"  position RMSE: max over nodes {1000 * result['max_rmse_pos_m']:.3f} mm "
               f"(node {result['worst_node_pos']}), mean {1000 * result['mean_rmse_pos_m']:.3f} mm")
    typer.echo(f"  velocity RMSE: max over nodes {result['max_rmse_vel_m_s']:.4f} m/s, "
               f"mean {result['mean_rmse_vel_m_s']:.4f} m/s")
    if "mouth_area_max_ratio_a" in result:
        typer.echo(f"  A_max/L^2: {result['mouth_area_max_ratio_a']:.4f} vs {result['mouth_area_max_ratio_b']:.4f}; "
                   f"largest difference in A/L^2 {result['max_mouth_area_ratio_difference']:.4f}, "
                   f"in net height {1000 * result['max_net_height_difference_m']:.1f} mm")


@app.command()
def sweep(sweep_file: Path = typer.Argument(..., help="sweep YAML (configs/sweeps/)"),
          out: Path = typer.Option(..., "--out", help="output folder (points/, results.parquet, results.csv)"),
          workers: int = typer.Option(1, "--workers", help="parallel runs"),
          executor: str = typer.Option("process", "--executor", help="process (a local pool) or dask"),
          address: Optional[str] = typer.Option(None, "--address", help="a Dask scheduler's address (default: a local cluster)"),
          keep_logs: bool = typer.Option(False, "--keep-logs", help="keep every point's run.mcap"),
          dry_run: bool = typer.Option(False, "--dry-run", help="list the points and exit"),
          remeasure: bool = typer.Option(False, "--remeasure", help="recompute the finished points' metrics "
                                         "from their kept logs with the current code (runs nothing)")):
    """Run a parameter sweep or Monte-Carlo study; resumable (finished points are skipped)."""
    from netsim.sweep.expand import load_sweep
    from netsim.sweep.run import SweepInterrupted, plan, remeasure as remeasure_points, run_sweep

    try:
        sw = load_sweep(sweep_file)
        if remeasure:
            c = remeasure_points(sw, out, workers)
            typer.echo(f"{sw.name}: {c['remeasured']} of {c['points']} points remeasured from their logs, "
                       f"{c['without_log']} finished without a kept log -> {out}/results.parquet")
            return
        if dry_run:
            for p, key, resolved in plan(sw):
                typer.echo(f"{p.index:4d} {key} {'invalid ' if resolved is None else ''}{p.params}")
            return
        counts = run_sweep(sw, out, workers=workers, executor=executor, address=address, keep_logs=keep_logs,
                           progress=progress_wanted("auto"))
    except ConfigError as exc:
        fail(str(exc))
    except SweepInterrupted as exc:
        typer.echo(str(exc), err=True)
        raise typer.Exit(130)
    typer.echo(f"{sw.name}: {counts['points']} points, {counts['run']} run now ({counts['failed_now']} failed), "
               f"{counts['skipped']} already done -> {out}/results.parquet, results.csv")


@app.command("sweep-plot")
def sweep_plot(folder: Path = typer.Argument(..., help="a sweep's output folder (with results.parquet)"),
               metric: Optional[List[str]] = typer.Option(None, "--metric", help="metrics to plot (default: all numeric)"),
               x: Optional[str] = typer.Option(None, "--x", help="swept path on the x axis"),
               y: Optional[str] = typer.Option(None, "--y", help="swept path on the y axis"),
               into: Optional[Path] = typer.Option(None, "--into", help="a Markdown page whose block "
                                                   "<!-- sweep-table: NAME --> ... <!-- /sweep-table --> gets the "
                                                   "sweep's declared table")):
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
def decompose(assets: Optional[List[str]] = typer.Argument(None, help="asset names or folders (default: every shipped asset)"),
              solid: Optional[str] = typer.Option(None, "--solid", help="'reachable' (the solid a net can reach, into "
                                                  "hulls/) or 'mesh' (the mesh as drawn, into hulls_mesh/); default "
                                                  "the asset's decomposition block"),
              force: bool = typer.Option(False, "--force", help="recompute even when the shipped hulls match")):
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
        typer.echo(f"{asset.name}: {len(hs.hulls)} hulls (longest {cov.get('longest_hull_m', float('nan')):.2f} m, "
                   f"{cov.get('seam_faces', 0)} seam faces), hull/mesh volume {cov['volume_ratio']:.3f}, "
                   f"{cov.get('surface', 'whole')} surface covered {100 * cov['surface_covered_fraction']:.2f} % "
                   f"(largest gap {cov['largest_gap_m']:.3f} m), {time.perf_counter() - t0:.1f} s -> {hs.folder}")


@app.command()
def verify(cases: Optional[List[str]] = typer.Argument(None, help="case names (default: all)"),
           as_json: bool = typer.Option(False, "--json", help="print {case: {quantity: value}} as JSON")):
    """Run named verification cases and print measured against expected values."""
    from netsim.verify import CASES, run_cases

    names = cases or [c for c in CASES if c != "crossverify_S1c"]  # that one takes minutes: ask for it
    unknown = [c for c in names if c not in CASES]
    if unknown:
        fail(f"unknown verification case {unknown[0]!r}; known: {', '.join(CASES)}")
    results = run_cases(names)
    if as_json:
        typer.echo(json.dumps({name: r.values for name, r in results.items()}, indent=2))
    else:
        for name, r in results.items():
            typer.echo(f"{name}: {'PASS' if r.passed else 'FAIL'}  ({r.description})")
            for c in r.checks:
                typer.echo(f"  {c.line()}")
    if not all(r.passed for r in results.values()):
        raise typer.Exit(1)


@app.command()
def replay(log: Path = typer.Argument(..., help="run.mcap"),
           save: Optional[Path] = typer.Option(None, "--save", help="write a Rerun .rrd instead of opening a viewer"),
           spawn: Optional[bool] = typer.Option(None, "--spawn/--no-spawn", help="open a viewer (default: unless --save)")):
    """Replay a log in Rerun: 3D net, mouth area, height, tensions, energies, config."""
    from netsim.log.reader import LogError
    from netsim.replay.rerun_replay import build_recording

    try:
        r = build_recording(log, save=save, spawn=(save is None) if spawn is None else spawn)
    except LogError as exc:
        fail(str(exc))
    typer.echo(f"{r.n_frames} frames" + (f" -> {r.saved}" if r.saved else ""))


@app.command()
def plot(log: Path = typer.Argument(..., help="run.mcap"),
         out: Optional[Path] = typer.Option(None, "--out", help="output folder (default: <log folder>/plots)")):
    """PNG figures of a log: mouth area and shape, net height, centroid velocities, tensions, energy."""
    from netsim.log.reader import LogError
    from netsim.replay.plots import make_plots

    try:
        paths = make_plots(log, out if out is not None else log.parent / "plots")
    except LogError as exc:
        fail(str(exc))
    for p in paths:
        typer.echo(str(p))


@app.command("config-reference")
def config_reference_cmd():
    """Print every config key with its default and unit (Markdown)."""
    typer.echo(config_reference())


def main() -> None:
    try:
        app()
    except KeyboardInterrupt:
        typer.echo("interrupted", err=True)
        sys.exit(EXIT_INTERRUPTED)


if __name__ == "__main__":
    main()
