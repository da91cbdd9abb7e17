"""The tether's layer: the tether polyline, the chaser, and the tether's and winch's panels."""

from __future__ import annotations

import numpy as np

from netsim.replay.rerun_replay.layers import Layer, Slot, time_series_view
from netsim.replay.rerun_replay.strips import _polyline_column

TETHER_COLOR = (40, 200, 120)
TETHER_RADIUS_UI = -2.0
CHASER_COLOR = (175, 180, 195)


def _contiguous_runs(mask: np.ndarray) -> list[slice]:
    """Slices of the runs of True in a boolean array."""
    edges = np.diff(np.concatenate([[0], mask.astype(np.int8), [0]]))
    return [slice(int(a), int(b)) for a, b in zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1))]


class TetherLayer(Layer):
    """The tether polyline (attach node, released beads, port) and the chaser cube per frame, plus
    panels of tether length (paid out, actual span), winch rate (commanded, achieved) and tensions.

    Applies to logs with a tether only (``RunLog.tether`` non-empty)."""

    name = "tether"

    def __init__(self, root: str = "world"):
        self.root = root

    def applies(self, ctx):
        return ctx.derived.has_tether

    def log(self, ctx):
        import rerun as rr

        d, w = ctx.derived, ctx.log.channel("winch")
        line = ctx.log.reeled_line()[1]
        t = d.tether_t
        shapes = line["shape"]
        entity = f"{self.root}/tether"
        ctx.log_static(entity, rr.LineStrips3D.from_fields(radii=TETHER_RADIUS_UI, colors=TETHER_COLOR))
        ctx.send_batched(entity, lambda sl: _polyline_column(shapes[sl]), times=t)

        pose = np.asarray(ctx.log.channel("chaser")["pose"], dtype=np.float64).reshape(-1, 7)
        half = 0.5 * d.chaser_side
        entity = f"{self.root}/chaser"
        ctx.log_static(
            entity,
            rr.Boxes3D.from_fields(
                half_sizes=[(half, half, half)], colors=CHASER_COLOR, fill_mode=rr.components.FillMode.Solid
            ),
        )
        xyzw = pose[:, [4, 5, 6, 3]].astype(np.float32)  # log: qw qx qy qz; Rerun: x y z w
        ctx.send_batched(
            entity,
            lambda sl: rr.Boxes3D.columns(centers=pose[sl, :3].astype(np.float32), quaternions=xyzw[sl]),
            times=t,
        )

        ctx.send_scalar(
            "plots/tether_length/paid_out", w["length_m"], name="paid out L_t [m]", color=(31, 119, 180), times=t
        )
        ctx.send_scalar(
            "plots/tether_length/span", line["span_m"], name="actual (port to net) [m]", color=(255, 127, 14), times=t
        )
        cmd = np.asarray(w["rate_cmd_m_s"], dtype=float)
        # NaN while free spooling: one series per commanded stretch, so no line bridges a free phase
        for k, run in enumerate(_contiguous_runs(np.isfinite(cmd))):
            ctx.send_scalar(
                f"plots/winch_rate/commanded_{k}", cmd[run], name="commanded [m/s]", color=(214, 39, 40), times=t[run]
            )
        ctx.send_scalar(
            "plots/winch_rate/achieved",
            d.winch_rate_achieved,
            name="achieved dL_t/dt [m/s]",
            color=(31, 119, 180),
            width=1.0,
            times=t,
        )
        ctx.send_scalar(
            "plots/tether_tension/winch",
            line["winch_tension_N"],
            name="winch tension [N]",
            color=(148, 103, 189),
            times=t,
        )
        ctx.send_scalar(
            "plots/tether_tension/max",
            line["max_tension_N"],
            name="max tether tension [N]",
            color=(214, 39, 40),
            times=t,
        )

    def views(self, ctx):
        return [
            (Slot.PLOTS, time_series_view("plots/tether_length", "tether length [m]")),
            (Slot.PLOTS, time_series_view("plots/winch_rate", "winch rate [m/s]")),
            (Slot.PLOTS, time_series_view("plots/tether_tension", "tether tension [N]")),
        ]
