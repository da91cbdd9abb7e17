"""Running a sweep: every point on a ``concurrent.futures.Executor`` (a local process pool by default,
a Dask cluster's executor with ``--executor dask``: the same code path), one folder per point, a
results table assembled from the points' own files.

- **Resumable.** A point's folder is named by the hash of its resolved config
  (netsim.sweep.expand.point_key); a folder with a ``result.json`` is done and is not run again.
  Workers write their own folders; the driver only reads them, so a killed sweep loses at most the
  points in flight.
- **Failure-isolated.** A point whose config is invalid, or whose run diverges or raises, becomes a
  row with its status and message; the sweep goes on.
- **Results.** ``DIR/results.parquet`` and ``DIR/results.csv``: one row per point, the swept
  parameters as columns under their dotted paths, then status, message, wall time, seed, key, and
  the metrics (``metrics.json`` names; the sweep's ``metrics`` list, or all scalar metrics).
"""

from __future__ import annotations

import json
import time
import traceback
from collections.abc import Sequence
from concurrent.futures import Executor, ProcessPoolExecutor, as_completed
from pathlib import Path
from typing import Any

import yaml

from netsim.config import ConfigError
from netsim.config_io import dump_config, load_config
from netsim.sweep.expand import (
    Point,
    Sweep,
    axis_parts,
    check_resume_states,
    corner_mass_for_ratio_of,
    expand,
    point_key,
)


def run_point(
    base: str, variants: tuple, overrides: tuple, folder: str, keep_log: bool, resume_from: str | None = None
) -> dict:
    """Run one point into ``folder`` (a worker's job): writes config.yaml and result.json there and
    returns the result row's fields (never raises). ``resume_from``: the state the point continues."""
    from netsim.sim.simulate import simulate

    out = Path(folder)
    out.mkdir(parents=True, exist_ok=True)
    # what the point is, in the sweep's own terms: the table and --remeasure find the folder by it
    # when a changed default has changed the resolved config's hash (the folder's name)
    (out / "point.json").write_text(json.dumps(point_identity(base, variants, overrides, resume_from)))
    t0 = time.perf_counter()
    try:
        cfg = load_config(base, list(overrides) + ["output.progress=false"], list(variants))
        (out / "config.yaml").write_text(dump_config(cfg))
        # a point's state is kept with its log
        run = simulate(cfg, out, progress=False, checkpoints=keep_log, resume_from=resume_from)
        result = {
            "status": run.result.status,
            "message": run.result.message,
            "seed": cfg.sim.seed,
            "metrics": {k: v for k, v in run.metrics.items() if k not in ("status", "message")},
        }
        if not keep_log:
            (out / "run.mcap").unlink(missing_ok=True)
    except ConfigError as exc:
        result = {"status": "invalid", "message": str(exc), "seed": None, "metrics": {}}
    except Exception as exc:  # a failed point is a row, not a crashed sweep
        result = {
            "status": "error",
            "message": f"{exc.__class__.__name__}: {exc}",
            "traceback": traceback.format_exc(limit=5),
            "seed": None,
            "metrics": {},
        }
    result["wall_time_s"] = time.perf_counter() - t0
    if result["status"] == "interrupted":
        # the sweep is being stopped (its driver terminated this worker): the point is unfinished,
        # not a result; without result.json a restart runs it again
        (out / "interrupted.json").write_text(json.dumps(result, indent=1, default=float))
        return result
    tmp = out / "result.json.tmp"
    tmp.write_text(json.dumps(result, indent=1, default=float))
    tmp.replace(out / "result.json")  # atomic: a half-written result never counts as done
    return result


def point_identity(base, variants, overrides, resume_from: str | None = None) -> dict:
    """A point as the sweep file defines it: its config file, variants and overrides (and the state it
    resumes, if any)."""
    ident = {"base": str(Path(base).resolve()), "variants": list(variants), "overrides": list(overrides)}
    if resume_from is not None:
        ident["from"] = str(Path(resume_from).resolve())
    return ident


def point_folders(sweep: Sweep, planned, out: Path) -> list[Path]:
    """Each planned point's folder: the one named by its key, or, where that has no result, a finished
    folder whose point.json is the same point (run before a default changed the key)."""
    by_identity: dict[str, Path] = {}  # point.json text -> its finished folder
    for f in (out / "points").glob("*/point.json"):
        if (f.parent / "result.json").is_file():
            by_identity.setdefault(f.read_text(), f.parent)
    folders = []
    for p, key, _ in planned:
        folder = out / "points" / key
        if not (folder / "result.json").is_file():
            ident = json.dumps(
                point_identity(p.base or sweep.base, (*sweep.variants, *p.variants), p.overrides, p.resume_from)
            )
            folder = by_identity.get(ident, folder)
        folders.append(folder)
    return folders


def plan(sweep: Sweep) -> list[tuple[Point, str, dict | None]]:
    """(point, key, resolved config or None when invalid) for every point."""
    base_cfg = load_config(sweep.base, list(sweep.overrides), list(sweep.variants))
    points = expand(sweep, corner_mass_for_ratio_of(base_cfg), base_cfg.model_dump(mode="json"))
    out: list[tuple[Point, str, dict | None]] = []
    for p in points:
        try:
            cfg = load_config(p.base or sweep.base, list(p.overrides), [*sweep.variants, *p.variants])
            resolved = cfg.model_dump(mode="json")
            # the key is what the run uses: the base file's variant *definitions* are not (the applied ones
            # are in the resolved fields), so editing a variant the point does not apply keeps its results;
            # a resumed point is its config and the state it continues: another checkpoint, another key
            keyed = {k: v for k, v in resolved.items() if k != "variants"}
            # the threads a run uses change its wall time, not its result (bit-identical, sim.threads)
            keyed["sim"] = {k: v for k, v in keyed["sim"].items() if k != "threads"}
            if p.resume_from is not None:
                keyed["resume_from"] = p.resume_from
            out.append((p, point_key(keyed), resolved))
        except ConfigError as exc:
            out.append((p, point_key({"invalid": list(p.overrides), "error": str(exc)}), None))
    return out


class SweepInterrupted(Exception):
    """The sweep was stopped (SIGTERM, SIGINT) before every point ran; what finished is kept."""


def threads_per_worker(workers: int) -> int:
    """MuJoCo threads for each of ``workers`` concurrent points: the cores divided between them."""
    from netsim.sim.engine import THREADS_THAT_PAY, available_cores

    return max(1, min(THREADS_THAT_PAY, available_cores() // max(1, workers)))


def _watch_parent(parent_pid: int, threads: int = 1, period_s: float = 0.5) -> None:
    """Worker initializer: give the worker's runs their share of the cores (``threads``), and exit when
    the driver is gone (e.g. SIGKILLed), so that no orphan worker goes on running or writing points
    behind a restarted sweep."""
    import os
    import threading

    from netsim.sim.engine import THREADS_ENV

    os.environ[THREADS_ENV] = str(threads)

    def watch():
        while True:
            time.sleep(period_s)
            if os.getppid() != parent_pid:
                os._exit(1)

    threading.Thread(target=watch, name="netsim-parent-watch", daemon=True).start()


def make_executor(kind: str, workers: int, address: str | None) -> Executor:
    if kind == "process":
        import multiprocessing as mp
        import os

        return ProcessPoolExecutor(
            max_workers=workers,
            mp_context=mp.get_context("spawn"),
            initializer=_watch_parent,
            initargs=(os.getpid(), threads_per_worker(workers)),
        )
    if kind == "dask":
        try:
            from distributed import Client, LocalCluster
        except ImportError:
            raise ConfigError("--executor dask: install dask[distributed] (pip install 'netsim[cluster]')") from None
        if address:
            client = Client(address)
        else:
            from netsim.sim.engine import THREADS_ENV

            cluster = LocalCluster(
                n_workers=workers,
                threads_per_worker=1,
                processes=True,
                dashboard_address=None,
                env={THREADS_ENV: str(threads_per_worker(workers))},
            )
            client = Client(cluster)
        ex = client.get_executor()
        ex._netsim_client = client  # closed with the executor
        return ex
    raise ConfigError(f"--executor: unknown executor {kind!r} (process or dask)")


def close_executor(ex: Executor, interrupted: bool) -> None:
    """Shut the executor down; on an interrupt, drop the queued points and stop the ones in flight
    (they are unfinished: no result.json, so a restart runs them)."""
    client = getattr(ex, "_netsim_client", None)
    if interrupted:
        procs = list((getattr(ex, "_processes", None) or {}).values())  # shutdown() forgets them
        ex.shutdown(wait=False, cancel_futures=True)
        for proc in procs:
            proc.terminate()
        for proc in procs:
            proc.join(timeout=5)
            if proc.is_alive():
                proc.kill()
    else:
        ex.shutdown(wait=True)
    if client is not None:
        cluster = client.cluster  # the LocalCluster netsim started; None for a cluster at --address
        client.close()
        if cluster is not None:
            cluster.close()


#: the results table is rewritten at most this often while a sweep runs [s] (and at its end), so a
#: killed driver leaves a table at most this old (the points' own files are always complete)
TABLE_PERIOD_S = 10.0


def run_sweep(
    sweep: Sweep,
    out_dir: str | Path,
    workers: int = 1,
    executor: str = "process",
    address: str | None = None,
    keep_logs: bool = False,
    progress: bool = False,
) -> dict:
    """Run every point not done yet; write the results table. Returns counts. Raises
    SweepInterrupted (after writing the table) when stopped by SIGTERM or Ctrl-C."""
    out = Path(out_dir)
    (out / "points").mkdir(parents=True, exist_ok=True)
    planned = plan(sweep)
    grid, drawn = axis_paths(sweep)  # what the table's columns are, for sweep-plot
    (out / "sweep.json").write_text(
        json.dumps(
            {
                "name": sweep.name,
                "source": sweep.source,
                "grid_columns": grid,
                "distribution_columns": drawn,
                "samples": sweep.samples,
                "table": sweep.table,
            },
            indent=1,
        )
    )
    todo = [(p, k) for p, k, _ in planned if not (out / "points" / k / "result.json").is_file()]
    # draw by draw across the groups: a Monte-Carlo study stopped early has the same draws in every
    # group (its paired comparisons stay paired), not all of one group and none of the next
    todo.sort(key=lambda pk: (pk[0].sample if pk[0].sample is not None else -1, pk[0].index))
    done_before = len(planned) - len(todo)
    failures = 0
    bar = None
    if progress and todo:
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

        bar = Progress(
            TextColumn("sweep"),
            BarColumn(),
            MofNCompleteColumn(),
            TextColumn("{task.fields[failed]} failed"),
            TimeRemainingColumn(),
            transient=True,
        )
        bar.start()
        task = bar.add_task("sweep", total=len(todo), failed=0)
    check_resume_states((p.resume_from for p, _ in todo), sweep.source)
    if todo:
        from netsim.sim.simulate import sigterm_as_interrupt

        interrupted = False
        with sigterm_as_interrupt():
            ex = make_executor(executor, workers, address)
            try:
                futures = {
                    ex.submit(
                        run_point,
                        str(p.base or sweep.base),
                        (*sweep.variants, *p.variants),
                        p.overrides,
                        str(out / "points" / k),
                        keep_logs,
                        p.resume_from,
                    ): p
                    for p, k in todo
                }
                last_table = time.monotonic()
                for f in as_completed(futures):
                    failures += f.result().get("status") != "completed"
                    if bar:
                        bar.update(task, advance=1, failed=failures)
                    if time.monotonic() - last_table > TABLE_PERIOD_S:
                        write_results(sweep, planned, out)
                        last_table = time.monotonic()
            except KeyboardInterrupt:  # Ctrl-C, or SIGTERM through sigterm_as_interrupt
                interrupted = True
            finally:
                close_executor(ex, interrupted)
                if bar:
                    bar.stop()
        if interrupted:
            write_results(sweep, planned, out)
            done = sum((out / "points" / k / "result.json").is_file() for _, k, _ in planned)
            raise SweepInterrupted(
                f"sweep stopped (SIGTERM or Ctrl-C): {done} of {len(planned)} points done, "
                f"{len(planned) - done} pending; run the same command again to resume"
            )
    rows = write_results(sweep, planned, out)
    return {"points": len(planned), "run": len(todo), "skipped": done_before, "failed_now": failures, "rows": rows}


def capture_overrides(items: Sequence[str]) -> dict:
    """``capture.KEY=VALUE`` items (the ``capture:`` section's thresholds, netsim.config.target.CaptureConfig)
    as {KEY: value}, parsed as ``--set`` is and checked by that section's own schema; a one-line ConfigError
    for anything else: what a log records is fixed, only how its capture is judged can change."""
    from pydantic import ValidationError

    from netsim.config.target import CaptureConfig
    from netsim.config_io import parse_override

    out = {}
    for item in items:
        path, value = parse_override(item)
        if len(path) != 2 or path[0] != "capture" or path[1] not in CaptureConfig.model_fields:
            raise ConfigError(
                f"--set {item!r}: a remeasure changes only the capture thresholds, capture.KEY=VALUE with KEY one of "
                + ", ".join(sorted(CaptureConfig.model_fields))
            )
        out[path[1]] = value
    try:
        CaptureConfig.model_validate(out)
    except ValidationError as err:
        first = err.errors()[0]
        key = str(first["loc"][0])
        raise ConfigError(f"--set capture.{key}={out[key]!r}: {first['msg']}") from None
    return out


def _judged_by(log, overrides: dict):
    """``log`` with its recorded config's capture section updated by ``overrides`` (the metrics read their
    thresholds there)."""
    if overrides:
        cfg = yaml.safe_load(log.config_yaml) if log.config_yaml else {}
        cfg = cfg or {}
        cfg["capture"] = {**(cfg.get("capture") or {}), **overrides}
        log.config_yaml = yaml.safe_dump(cfg, sort_keys=False)
    return log


def _remeasure_point(folder: str | Path, overrides: dict | None = None, into: str | Path | None = None) -> bool:
    """Recompute one finished point's metrics from its kept log (a worker's job); False without a log.
    ``overrides``: capture thresholds to judge the log by; ``into``: the folder that gets the new
    result.json (and the point's point.json), instead of the point's own."""
    from netsim.log.reader import read_log
    from netsim.metrics.summary import metrics_from_log

    folder = Path(folder)
    log = folder / "run.mcap"
    if not log.is_file():
        return False
    res = json.loads((folder / "result.json").read_text())
    fresh = {
        k: v
        for k, v in metrics_from_log(_judged_by(read_log(log), overrides or {})).items()
        if k not in ("status", "message")
    }
    # what only the run knew (wall time, MuJoCo warnings) stays; everything measured from the log is new
    res["metrics"] = {**{k: v for k, v in res.get("metrics", {}).items() if k not in fresh}, **fresh}
    res["remeasured"] = True
    if overrides:
        res["capture_overrides"] = overrides
    target = Path(into) if into is not None else folder
    target.mkdir(parents=True, exist_ok=True)
    if into is not None and (folder / "point.json").is_file():
        (target / "point.json").write_text((folder / "point.json").read_text())
    tmp = target / "result.json.tmp"
    tmp.write_text(json.dumps(res, indent=1, default=float))
    tmp.replace(target / "result.json")
    return True


def remeasure(
    sweep: Sweep,
    out_dir: str | Path,
    workers: int = 1,
    overrides: dict | None = None,
    into: str | Path | None = None,
) -> dict:
    """Recompute the metrics of every finished point from its kept ``run.mcap`` with the metrics code as
    it is now (each log's own recorded config sets its thresholds), and rewrite the results table: a
    metric improved after a sweep ran does not need the runs again. Points run without --keep-logs
    are counted and left as they are.

    ``overrides`` (capture thresholds, :func:`capture_overrides`) judge every log by other thresholds
    than it recorded, for a sensitivity study; their table goes to the sweep folder ``into``
    (points/<key>/result.json, results.parquet, results.csv, sweep.json), never over the recorded one."""
    out = Path(out_dir)
    if overrides and into is None:
        raise ConfigError("a remeasure with other capture thresholds writes its table elsewhere: give --into DIR")
    if into is not None and Path(into).resolve() == out.resolve():
        raise ConfigError(f"--into {into}: that is the sweep's own folder; give another")
    planned = plan(sweep)
    done = [f for f in point_folders(sweep, planned, out) if (f / "result.json").is_file()]
    targets = [None if into is None else str(Path(into) / "points" / f.name) for f in done]
    with ProcessPoolExecutor(max_workers=max(1, workers)) as pool:
        measured = list(pool.map(_remeasure_point, [str(f) for f in done], [overrides] * len(done), targets))
    table = out if into is None else Path(into)
    if into is not None and (out / "sweep.json").is_file():
        table.mkdir(parents=True, exist_ok=True)
        (table / "sweep.json").write_text((out / "sweep.json").read_text())
    write_results(sweep, planned, table)
    return {"points": len(planned), "remeasured": sum(measured), "without_log": len(measured) - sum(measured)}


def axis_paths(sweep: Sweep) -> tuple[list[str], list[str]]:
    """(grid columns, Monte-Carlo distribution columns) of the results table, in axis order."""
    grid: list[str] = []
    drawn: list[str] = []
    for part in axis_parts(sweep.axes):
        (drawn if "distribution" in part else grid).append(str(part["path"]))
    return grid, drawn


def _cell(value):
    """A swept value as a table cell: a list of variant names reads "a+b" ("" for none)."""
    return "+".join(value) if isinstance(value, (list, tuple)) else value


def _is_cell(value) -> bool:
    """A metric that is a table cell as it is (anything else is stored as JSON text)."""
    return value is None or isinstance(value, (int, float, bool, str))


def write_results(sweep: Sweep, planned, out: Path) -> int:
    """Assemble ``results.parquet`` and ``results.csv`` from the points' folders (the points not run,
    e.g. after a kill, get status 'pending')."""
    import pyarrow as pa
    import pyarrow.csv as pacsv
    import pyarrow.parquet as pq

    rows = []
    for (p, _key, _), folder in zip(planned, point_folders(sweep, planned, out)):
        f = folder / "result.json"
        res: dict[str, Any] = (
            json.loads(f.read_text()) if f.is_file() else {"status": "pending", "message": "", "metrics": {}}
        )
        row = {
            **{path: _cell(p.params[path]) for path in p.params},
            "sample": p.sample,
            "status": res["status"],
            "message": res.get("message", ""),
            "wall_time_s": res.get("wall_time_s"),
            "seed": res.get("seed"),
            "key": folder.name,
        }
        metrics = res.get("metrics", {})
        # the MuJoCo version that ran the point (None: run before runs recorded it): a table says which ran it
        row["mujoco_version"] = metrics.get("mujoco_version")
        for name in sweep.metrics or [k for k, v in metrics.items() if _is_cell(v)]:
            v = metrics.get(name)
            row[name] = v if _is_cell(v) else json.dumps(v)
        rows.append(row)
    columns = list(dict.fromkeys(k for r in rows for k in r))
    table = pa.Table.from_pylist([{c: r.get(c) for c in columns} for r in rows])
    pq.write_table(table, out / "results.parquet")
    pacsv.write_csv(table, out / "results.csv")
    return len(rows)
