"""The entry point: a netsim log -> a Rerun recording (build_recording), with the default layers and the
blueprint their views make."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from netsim.log.reader import RunLog
from netsim.replay.derived import Derived, as_log
from netsim.replay.rerun_replay.layers import APPLICATION_ID, BATCH_FRAMES, Layer, ReplayContext, Slot
from netsim.replay.rerun_replay.net import NetLayer
from netsim.replay.rerun_replay.orbit import OrbitLayer, PropulsionLayer
from netsim.replay.rerun_replay.panels import ConfigLayer, DeploymentLayer, TensionLayer, energy_layer
from netsim.replay.rerun_replay.target import CordLayer, TargetLayer
from netsim.replay.rerun_replay.tether import TetherLayer

MAX_STACKED_PLOTS = 4  # more time-series views than this go in a two-column grid


def default_layers() -> list[Layer]:
    """The layers of a deployment replay, in blueprint order."""
    return [
        NetLayer(),
        DeploymentLayer(),
        TensionLayer(),
        energy_layer(),
        TetherLayer(),
        TargetLayer(),
        CordLayer(),
        OrbitLayer(),
        PropulsionLayer(),
        ConfigLayer(),
    ]


def make_blueprint(ctx: ReplayContext, layers: Sequence[Layer]):
    import rerun.blueprint as rrb

    slots: dict[Slot, list] = {s: [] for s in Slot}
    for layer in layers:
        for slot, view in layer.views(ctx):
            slots[Slot(slot)].append(view)
    eye = ctx.options.get("eye")
    hidden = [h for layer in layers for h in getattr(layer, "hidden", lambda: [])()]
    main3d = rrb.Spatial3DView(
        origin="world", name="net", eye_controls=eye, contents=["+ $origin/**", *(f"- /{h}" for h in hidden)]
    )
    ctx.options["spatial_view_id"] = str(main3d.id)
    spatial = [main3d] + slots[Slot.SPATIAL]
    left_parts = [rrb.Tabs(*spatial) if len(spatial) > 1 else spatial[0]]
    if slots[Slot.INFO]:
        left_parts.append(rrb.Tabs(*slots[Slot.INFO]) if len(slots[Slot.INFO]) > 1 else slots[Slot.INFO][0])
    left = rrb.Vertical(*left_parts, row_shares=[3, 1][: len(left_parts)]) if len(left_parts) > 1 else left_parts[0]
    collapse = bool(ctx.options.get("collapse_panels", False))
    time_panel = rrb.TimePanel(state="collapsed" if collapse else "expanded", timeline=ctx.timeline)
    if not slots[Slot.PLOTS]:
        return rrb.Blueprint(left, time_panel, collapse_panels=collapse)
    plots = slots[Slot.PLOTS]
    right: rrb.Container
    if len(plots) > MAX_STACKED_PLOTS:  # e.g. net + tether panels: two columns of plots, wider
        right = rrb.Grid(*plots, grid_columns=2)
        shares = [1, 1]
    else:
        right = rrb.Vertical(*plots)
        shares = [3, 2]
    return rrb.Blueprint(rrb.Horizontal(left, right, column_shares=shares), time_panel, collapse_panels=collapse)


@dataclass
class Replay:
    """The result of :func:`build_recording`."""

    rec: Any  # rr.RecordingStream (flushed)
    blueprint: Any  # rrb.Blueprint
    layers: list[Layer] = field(default_factory=list)
    saved: Path | None = None
    n_frames: int = 0
    spatial_view_id: str | None = None  # the main 3D view (for a screenshot of that view only)


def build_recording(
    log_path: str | Path | RunLog,
    save: Path | str | None = None,
    spawn: bool = False,
    layers: Sequence[Layer] | None = None,
    batch_frames: int = BATCH_FRAMES,
    recording_id: str | None = None,
    collapse_panels: bool = False,
    eye=None,
) -> Replay:
    """Convert a netsim log (``run.mcap`` path, or a RunLog) to a Rerun recording.

    Args:
        log_path: the log (a RunLog is used as is).
        save: write an .rrd there (with the blueprint as default blueprint).
        spawn: also stream to a spawned Rerun viewer.
        layers: what to log (default :func:`default_layers`); layers whose ``applies`` is False are skipped.
        batch_frames: frames per ``send_columns`` call.
        recording_id: Rerun recording id (default: from the run metadata, else random).
        collapse_panels: blueprint with the viewer's side and time panels collapsed (screenshots).
        eye: ``rrb.EyeControls3D`` of the 3D view (default: the viewer's automatic eye).

    Returns a :class:`Replay` (the recording stream, the blueprint, the layers used).
    """
    import rerun as rr

    log = as_log(log_path)
    if recording_id is None:
        meta = log.metadata
        recording_id = (
            None
            if not meta
            else f"{meta.get('scenario', 'run')}-{meta.get('git_sha', '')[:8]}-seed{meta.get('seed', '')}"
        )
    rec = rr.RecordingStream(APPLICATION_ID, recording_id=recording_id, send_properties=False)
    ctx = ReplayContext(
        log=log,
        derived=Derived(log),
        rec=rec,
        batch_frames=batch_frames,
        options={"collapse_panels": collapse_panels, "eye": eye},
    )
    active = [layer for layer in (default_layers() if layers is None else list(layers)) if layer.applies(ctx)]
    blueprint = make_blueprint(ctx, active)

    sinks: list[rr.FileSink | rr.GrpcSink] = []
    if save is not None:
        save = Path(save)
        save.parent.mkdir(parents=True, exist_ok=True)
        sinks.append(rr.FileSink(str(save)))
    if spawn:
        rec.spawn(connect=False, hide_welcome_screen=True)  # reuses a viewer already on the port
        sinks.append(rr.GrpcSink())
    if sinks:
        rec.set_sinks(*sinks, default_blueprint=blueprint)
    else:
        rec.memory_recording()  # keep the data in memory; the caller may inspect or save it

    for layer in active:
        layer.log(ctx)
    rec.flush()
    if save is not None and not spawn:
        rec.disconnect()  # closes the file (footer written)
    return Replay(
        rec=rec,
        blueprint=blueprint,
        layers=active,
        saved=save,
        n_frames=ctx.n_frames,
        spatial_view_id=ctx.options.get("spatial_view_id"),
    )


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m netsim.replay.rerun_replay RUN.mcap [--save OUT.rrd] [--no-spawn]``."""
    import argparse
    import time

    p = argparse.ArgumentParser(description=main.__doc__)
    p.add_argument("log")
    p.add_argument("--save", type=Path)
    p.add_argument("--no-spawn", action="store_true")
    a = p.parse_args(argv)
    t0 = time.perf_counter()
    r = build_recording(a.log, save=a.save, spawn=not a.no_spawn)
    print(f"{r.n_frames} frames in {time.perf_counter() - t0:.2f} s" + (f" -> {r.saved}" if r.saved else ""))
    return 0
