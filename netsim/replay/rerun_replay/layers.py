"""The layer framework: a layer's base class, the blueprint slots its views go to, and the context every
layer gets (the log, derived quantities, the recording and the column-wise send helpers)."""

from __future__ import annotations

import enum
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from netsim.log.reader import RunLog
from netsim.replay.derived import Derived

TIMELINE = "sim_time"
APPLICATION_ID = "netsim"
BATCH_FRAMES = 256  # frames per send_columns call (one Rerun chunk each)


class Slot(str, enum.Enum):
    """Where a layer's view goes in the blueprint."""

    SPATIAL = "spatial"  # left column, with the 3D view (e.g. a 2D top view, a camera)
    PLOTS = "plots"  # right column, stacked time series
    INFO = "info"  # under the 3D view (text: config, metadata)


@dataclass
class ReplayContext:
    """What a layer gets: the log, derived quantities, the recording, and send helpers."""

    log: RunLog
    derived: Derived
    rec: Any  # rr.RecordingStream
    batch_frames: int = BATCH_FRAMES
    timeline: str = TIMELINE
    options: dict = field(default_factory=dict)  # blueprint options (collapse_panels, eye, ...)

    @property
    def n_frames(self) -> int:
        return len(self.log.t)

    def batches(self) -> Iterable[slice]:
        for start in range(0, self.n_frames, self.batch_frames):
            yield slice(start, min(start + self.batch_frames, self.n_frames))

    def time_column(self, sl: slice, times: np.ndarray | None = None):
        import rerun as rr

        t = self.log.t if times is None else times
        return rr.TimeColumn(self.timeline, duration=np.asarray(t[sl], dtype=np.float64))

    def send_batched(self, entity: str, columns_for: Callable[[slice], Any], times: np.ndarray | None = None) -> None:
        """``rr.send_columns(entity, [sim_time[sl]], columns_for(sl))`` for every batch of frames.

        ``times``: the sample times of the data (default the log's ``t``), for series sampled apart
        from the net (e.g. the tether's)."""
        import rerun as rr

        n = self.n_frames if times is None else len(times)
        for start in range(0, n, self.batch_frames):
            sl = slice(start, min(start + self.batch_frames, n))
            rr.send_columns(entity, indexes=[self.time_column(sl, times)], columns=columns_for(sl), recording=self.rec)

    def send_scalar(
        self,
        entity: str,
        values: np.ndarray,
        name: str | None = None,
        color: Sequence[int] | None = None,
        width: float | None = None,
        times: np.ndarray | None = None,
    ) -> None:
        """One time series [T] (with its name/colour logged once, static)."""
        import rerun as rr

        values = np.asarray(values, dtype=np.float64)
        if name is not None or color is not None or width is not None:
            rr.log(entity, rr.SeriesLines(names=name, colors=color, widths=width), static=True, recording=self.rec)
        self.send_batched(entity, lambda sl: rr.Scalars.columns(scalars=values[sl]), times=times)

    def log_static(self, entity: str, *archetypes) -> None:
        import rerun as rr

        rr.log(entity, *archetypes, static=True, recording=self.rec)


class Layer:
    """Base layer: override :meth:`log` and :meth:`views` (and :meth:`applies` if conditional)."""

    name = "layer"

    def applies(self, ctx: ReplayContext) -> bool:
        return True

    def log(self, ctx: ReplayContext) -> None:
        raise NotImplementedError

    def views(self, ctx: ReplayContext) -> list[tuple[Slot, Any]]:
        return []


def time_series_view(origin: str, name: str, **kwargs):
    import rerun.blueprint as rrb

    return rrb.TimeSeriesView(origin=origin, name=name, **kwargs)
