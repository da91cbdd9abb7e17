"""The net's layer: knots, corner masses and threads in the 3D view."""

from __future__ import annotations

from typing import Any

import numpy as np

from netsim.replay.rerun_replay.layers import Layer, ReplayContext
from netsim.replay.rerun_replay.strips import _line_strips_column, thread_strips

KNOT_COLOR = (70, 130, 220)
CORNER_MASS_COLOR = (235, 90, 40)
THREAD_COLOR = (150, 150, 150)
CORNER_THREAD_COLOR = (235, 160, 60)
THREAD_RADIUS_UI = -1.0  # negative radius = UI points (a physical 1 mm thread would be invisible)


class NetLayer(Layer):
    """Knots and corner masses as points (physical radii), threads as line strips."""

    name = "net"

    def __init__(self, root: str = "world/net"):
        self.root = root

    def log(self, ctx: ReplayContext) -> None:
        import rerun as rr

        log, d = ctx.log, ctx.derived
        ctx.log_static("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP)
        cm = d.is_corner_mass
        groups = [("knots", np.flatnonzero(~cm), KNOT_COLOR), ("corner_masses", np.flatnonzero(cm), CORNER_MASS_COLOR)]
        for name, idx, color in groups:
            if len(idx) == 0:
                continue
            entity = f"{self.root}/{name}"
            ctx.log_static(entity, rr.Points3D.from_fields(radii=d.radii[idx].astype(np.float32), colors=color))

            def points(sl: slice, idx: np.ndarray = idx) -> Any:  # (a def: mypy cannot type a lambda with defaults)
                return rr.Points3D.columns(
                    positions=log.pos[sl][:, idx, :].reshape(-1, 3).astype(np.float32)
                ).partition(np.full(sl.stop - sl.start, len(idx)))

            ctx.send_batched(entity, points)

        links = log.links
        corner_thread = cm[links].any(axis=1)
        ref = log.pos[0] if len(log.t) else np.zeros((log.pos.shape[1], 3))
        for name, sel, color in (
            ("threads", ~corner_thread, THREAD_COLOR),
            ("corner_threads", corner_thread, CORNER_THREAD_COLOR),
        ):
            if not sel.any():
                continue
            strips = thread_strips(links[sel], ref)
            entity = f"{self.root}/{name}"
            ctx.log_static(entity, rr.LineStrips3D.from_fields(radii=THREAD_RADIUS_UI, colors=color))

            def strip_columns(sl: slice, strips: list[np.ndarray] = strips) -> Any:  # (a def, as above)
                return _line_strips_column(log.pos[sl], strips)

            ctx.send_batched(entity, strip_columns)

    def views(self, ctx):
        return []  # drawn by the main 3D view (everything under /world)
