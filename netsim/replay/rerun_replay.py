"""A netsim log -> a Rerun recording (saved .rrd and/or a spawned viewer), with a blueprint.

Everything is sent column-wise (``rr.send_columns``) in batches of frames, on a sim-time *duration*
timeline (``sim_time``), so a 60 s, 500-node, 100 Hz log converts in about a second.

The recording is assembled from **layers**. A layer logs its own entities and contributes views to
the blueprint; adding a feature (target meshes, contacts...) is adding a layer (see
:class:`TetherLayer` for the tether, winch and chaser):

    class TautLayer(Layer):
        name = "taut"
        def applies(self, ctx): return "taut_threads" in ctx.log.scalars
        def log(self, ctx): ctx.send_scalar("plots/taut/n", ctx.log.scalars["taut_threads"])
        def views(self, ctx): return [(Slot.PLOTS, time_series_view("plots/taut", "taut threads"))]

    build_recording("run.mcap", save="run.rrd", layers=[*default_layers(), TautLayer()])

3D entities go under ``/world`` (one 3D view shows all of it); time series under ``/plots/<panel>``.

rerun is imported inside functions only, so ``import netsim`` stays light.
"""

from __future__ import annotations

import enum
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from netsim.log.reader import RunLog
from netsim.metrics.deployment import EFFECTIVE_AREA_FRACTION
from netsim.replay.derived import Derived, as_log, mean_thrust, mean_thrust_magnitude

TIMELINE = "sim_time"
APPLICATION_ID = "netsim"
BATCH_FRAMES = 256  # frames per send_columns call (one Rerun chunk each)
MAX_STACKED_PLOTS = 4  # more time-series views than this go in a two-column grid

KNOT_COLOR = (70, 130, 220)
CORNER_MASS_COLOR = (235, 90, 40)
THREAD_COLOR = (150, 150, 150)
CORNER_THREAD_COLOR = (235, 160, 60)
THREAD_RADIUS_UI = -1.0  # negative radius = UI points (a physical 1 mm thread would be invisible)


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


# --- the net: knots, corner masses, threads --------------------------------------------------------


def thread_strips(links: np.ndarray, ref_pos: np.ndarray) -> list[np.ndarray]:
    """Cover every link exactly once with polylines (node-index chains), preferring straight
    continuation at each node (rows and columns of a grid come out as single strips).

    Fewer, longer strips mean fewer points per frame than one 2-point strip per thread.
    """
    links = np.asarray(links, dtype=np.int64).reshape(-1, 2)
    n = int(links.max()) + 1 if len(links) else 0
    adj: list[list[int]] = [[] for _ in range(n)]
    for k, (i, j) in enumerate(links):
        adj[i].append(k)
        adj[j].append(k)
    used = np.zeros(len(links), dtype=bool)
    remaining = np.array([len(a) for a in adj])

    def other(k: int, i: int) -> int:
        a, b = links[k]
        return int(b if a == i else a)

    strips = []
    while not used.all():
        # start at an odd-degree node with free links if any (fewer strips), else any free node
        free_nodes = np.flatnonzero(remaining > 0)
        odd = free_nodes[remaining[free_nodes] % 2 == 1]
        start = int(odd[0] if len(odd) else free_nodes[0])
        chain, node, direction = [start], start, None
        while True:
            cands = [k for k in adj[node] if not used[k]]
            if not cands:
                break
            if direction is None:
                k = cands[0]
            else:

                def alignment(k: int, node: int = node, direction: np.ndarray = direction) -> float:
                    d = ref_pos[other(k, node)] - ref_pos[node]
                    nrm = np.linalg.norm(d)
                    return float(d @ direction / nrm) if nrm > 0 else -1.0

                k = max(cands, key=alignment)
            used[k] = True
            nxt = other(k, node)
            remaining[node] -= 1
            remaining[nxt] -= 1
            d = ref_pos[nxt] - ref_pos[node]
            nrm = np.linalg.norm(d)
            direction = d / nrm if nrm > 0 else None
            chain.append(nxt)
            node = nxt
        strips.append(np.array(chain, dtype=np.int64))
    return strips


def _line_strips_column(pos: np.ndarray, strips: list[np.ndarray]):
    """LineStrips3D columns for frames pos [F, N, 3]: every frame holds the same strips."""
    import pyarrow as pa
    import rerun as rr

    order = np.concatenate(strips)
    lengths = np.array([len(s) for s in strips], dtype=np.int64)
    frames = pos.shape[0]
    pts = np.ascontiguousarray(pos[:, order, :], dtype=np.float32).reshape(-1)
    offsets = np.concatenate([[0], np.cumsum(np.tile(lengths, frames))]).astype(np.int32)
    dtype = rr.components.LineStrip3DBatch._ARROW_DATATYPE  # list<fixed_size_list<float32 not null>[3] not null>
    inner = pa.FixedSizeListArray.from_arrays(pa.array(pts, type=pa.float32()), type=dtype.value_type)
    strips_arr = pa.ListArray.from_arrays(pa.array(offsets, type=pa.int32()), inner, type=dtype)
    return rr.LineStrips3D.columns(strips=strips_arr).partition(np.full(frames, len(strips)))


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


# --- time series -----------------------------------------------------------------------------------


class DeploymentLayer(Layer):
    """Mouth area with the 0.8 L^2 reference, and net height (square nets only)."""

    name = "deployment"

    def applies(self, ctx):
        return ctx.derived.topo is not None

    def log(self, ctx):
        d = ctx.derived
        ctx.send_scalar("plots/mouth_area/A", d.mouth_area, name="A(t) [m²]", color=(31, 119, 180))
        if d.net_side is not None:
            ref = np.full(ctx.n_frames, EFFECTIVE_AREA_FRACTION * d.net_side**2)
            ctx.send_scalar(
                "plots/mouth_area/ref_0_8_L2",
                ref,
                name=f"{EFFECTIVE_AREA_FRACTION} L² [m²]",
                color=(200, 60, 60),
                width=1.0,
            )
            ctx.send_scalar(
                "plots/mouth_area/L2",
                np.full(ctx.n_frames, d.net_side**2),
                name="L² [m²]",
                color=(120, 120, 120),
                width=0.5,
            )
        ctx.send_scalar("plots/net_height/h", d.net_height, name="h(t) [m]", color=(44, 160, 44))

    def views(self, ctx):
        return [
            (Slot.PLOTS, time_series_view("plots/mouth_area", "mouth area [m²]")),
            (Slot.PLOTS, time_series_view("plots/net_height", "net height [m]")),
        ]


class ScalarPanelLayer(Layer):
    """A panel of logged scalars (``RunLog.scalars`` names) that are present in the log."""

    def __init__(self, name: str, title: str, series: Sequence[tuple[str, str, tuple[int, int, int]]]):
        self.name, self.title, self.series = name, title, list(series)

    def applies(self, ctx):
        return any(key in ctx.log.scalars for key, _, _ in self.series)

    def log(self, ctx):
        for key, label, color in self.series:
            if key in ctx.log.scalars:
                ctx.send_scalar(f"plots/{self.name}/{key}", ctx.log.scalars[key], name=label, color=color)

    def views(self, ctx):
        return [(Slot.PLOTS, time_series_view(f"plots/{self.name}", self.title))]


class TensionLayer(ScalarPanelLayer):
    """Max thread tension, plus the four corner threads' tensions."""

    def __init__(self):
        super().__init__("tension", "thread tension [N]", [("max_tension_N", "max tension [N]", (214, 39, 40))])

    def applies(self, ctx):
        return "max_tension_N" in ctx.log.scalars or ctx.log.tension.size > 0

    def log(self, ctx):
        super().log(ctx)
        if ctx.log.tension.size == 0:
            return
        cm = ctx.derived.is_corner_mass
        corner = np.flatnonzero(cm[ctx.log.links].any(axis=1))
        if len(corner):
            ctx.send_scalar(
                "plots/tension/corner_threads_max",
                ctx.log.tension[:, corner].max(axis=1),
                name="max corner-thread tension [N]",
                color=(255, 150, 40),
            )


class EnergyLayer(Layer):
    """The system's kinetic energy, each potential energy a component declares (netsim.components.
    observables), and the mechanical energy of the books (netsim.metrics.books)."""

    name = "energy"

    def applies(self, ctx):
        return ctx.log.part("system") is not None

    def log(self, ctx):
        from netsim.metrics.books import mechanical_energy

        log = ctx.log
        ctx.send_scalar(
            "plots/energy/kinetic",
            log.channel("system")["kinetic_energy_J"],
            name="kinetic, system [J]",
            color=(31, 119, 180),
        )
        for key, name in log.declared("potential_energy"):
            v = log.channel(key)[name]
            if np.any(v):
                ctx.send_scalar(f"plots/energy/{key}/{name}", v, name=f"{key}: {name.removesuffix('_J')} [J]")
        ctx.send_scalar(
            "plots/energy/mechanical", mechanical_energy(log), name="mechanical, books [J]", color=(44, 160, 44)
        )

    def views(self, ctx):
        return [(Slot.PLOTS, time_series_view("plots/energy", "energy [J]"))]


def energy_layer() -> EnergyLayer:
    return EnergyLayer()


# --- tether, winch and chaser ----------------------------------------------------------------------

TETHER_COLOR = (40, 200, 120)
TETHER_RADIUS_UI = -2.0
CHASER_COLOR = (175, 180, 195)


def _polyline_column(shapes: Sequence[np.ndarray]):
    """LineStrips3D columns of one strip per frame, with a point count that may vary by frame."""
    import pyarrow as pa
    import rerun as rr

    lengths = np.array([len(s) for s in shapes], dtype=np.int64)
    pts = np.ascontiguousarray(
        np.concatenate([np.asarray(s, dtype=np.float32).reshape(-1, 3) for s in shapes])
        if len(shapes)
        else np.zeros((0, 3), np.float32)
    ).reshape(-1)
    offsets = np.concatenate([[0], np.cumsum(lengths)]).astype(np.int32)
    dtype = rr.components.LineStrip3DBatch._ARROW_DATATYPE
    inner = pa.FixedSizeListArray.from_arrays(pa.array(pts, type=pa.float32()), type=dtype.value_type)
    strips_arr = pa.ListArray.from_arrays(pa.array(offsets, type=pa.int32()), inner, type=dtype)
    return rr.LineStrips3D.columns(strips=strips_arr).partition(np.ones(len(shapes), dtype=np.int64))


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


class TargetLayer(Layer):
    """The capture target and its contacts.

    - a fixed cylinder (S4): drawn once;
    - a rigid target: its visual mesh, static in the entity's own frame, moved by a per-frame
      Transform3D (the logged centre of mass and attitude); its convex hulls under ``target/hulls``
      (hidden by default: toggle the entity in the viewer);
    - the nodes pressing on the target, per frame, as red points;
    - the contact counts over time.

    Applies to logs with a target component."""

    name = "target"

    def __init__(self, root: str = "world", show_hulls: bool = False):
        self.root, self.show_hulls = root, show_hulls

    def applies(self, ctx):
        return ctx.log.part("target") is not None

    def log(self, ctx):
        import rerun as rr

        tg = ctx.log.part("target")
        entity = f"{self.root}/target"
        if tg["kind"] == "cylinder":
            ctx.log_static(
                entity,
                rr.Cylinders3D(
                    lengths=[tg["height_m"]],
                    radii=[tg["radius_m"]],
                    centers=[tg["centre_m"]],
                    colors=[(140, 150, 175, 160)],
                    fill_mode=rr.components.FillMode.Solid,
                ),
            )
        else:
            ctx.log_static(
                f"{entity}/mesh",
                rr.Mesh3D(
                    vertex_positions=np.asarray(tg["mesh_vertices_m"], np.float32),
                    triangle_indices=np.asarray(tg["mesh_faces"], np.uint32),
                    albedo_factor=(160, 168, 188, 255),
                ),
            )
            from scipy.spatial import ConvexHull

            for k, v in enumerate(tg["hull_vertices_m"]):
                v = np.asarray(v, np.float32)
                ctx.log_static(
                    f"{entity}/hulls/{k}",
                    rr.Mesh3D(
                        vertex_positions=v,
                        triangle_indices=ConvexHull(v).simplices.astype(np.uint32),
                        albedo_factor=(80, 180, 230, 90),
                    ),
                )
            pose = np.asarray(ctx.log.channel("target")["pose"], np.float64)
            xyzw = pose[:, [4, 5, 6, 3]].astype(np.float32)  # log: qw qx qy qz; Rerun: x y z w
            times = ctx.log.channel("target")["t_s"]
            ctx.send_batched(
                entity,
                lambda sl: rr.Transform3D.columns(translation=pose[sl, :3].astype(np.float32), quaternion=xyzw[sl]),
                times=times,
            )
        c = ctx.log.channel("target")
        c = {**c, "t": c["t_s"]}
        pos = ctx.log.pos[: len(c["t"])]
        pressing = c["normal_force_N"] > 0
        counts = pressing.sum(axis=1)
        pts = pos[pressing].astype(np.float32)  # frame after frame, only the pressing nodes
        ctx.log_static(f"{self.root}/contacts", rr.Points3D.from_fields(colors=(220, 30, 30), radii=-4.0))
        ctx.send_batched(
            f"{self.root}/contacts",
            lambda sl: rr.Points3D.columns(positions=pts[counts[: sl.start].sum() : counts[: sl.stop].sum()]).partition(
                counts[sl]
            ),
            times=c["t"],
        )
        ctx.send_scalar(
            "plots/contacts/target",
            c["target_contacts"],
            name="node-target contacts",
            color=(31, 119, 180),
            times=c["t"],
        )
        ctx.send_scalar(
            "plots/contacts/nodes", c["node_contacts"], name="node-node contacts", color=(255, 127, 14), times=c["t"]
        )

    def views(self, ctx):
        return [(Slot.PLOTS, time_series_view("plots/contacts", "contacts [-]"))]

    def hidden(self) -> list[str]:
        """Entities the blueprint hides at start (the hull layer unless asked for)."""
        return [] if self.show_hulls else [f"{self.root}/target/hulls/**"]


class CordLayer(Layer):
    """Closing cords (one line strip per cord through its rings, per frame), the rings (the cords'
    intermediate points) and the cord tensions over time. Applies to logs with cords."""

    name = "cords"

    def __init__(self, root: str = "world"):
        self.root = root

    def applies(self, ctx):
        return bool(ctx.log.instances("cord"))

    def log(self, ctx):
        import rerun as rr

        for key in ctx.log.instances("cord"):
            cord = ctx.log.channel(key)
            name = key.split("/", 1)[-1]
            t, shapes = cord["t_s"], cord["points"]
            entity = f"{self.root}/cords/{name}"
            ctx.log_static(entity, rr.LineStrips3D.from_fields(radii=THREAD_RADIUS_UI, colors=(220, 40, 40)))
            ctx.send_batched(entity, lambda sl, shapes=shapes: _polyline_column(shapes[sl]), times=t)
            rings = np.array([s[1:-1] for s in shapes], np.float32)
            if rings.shape[1]:
                ctx.log_static(f"{entity}/rings", rr.Points3D.from_fields(colors=(250, 200, 40), radii=-5.0))
                ctx.send_batched(
                    f"{entity}/rings",
                    lambda sl, rings=rings: rr.Points3D.columns(positions=rings[sl].reshape(-1, 3)).partition(
                        np.full(sl.stop - sl.start, rings.shape[1])
                    ),
                    times=t,
                )
            ctx.send_scalar(f"plots/cord_tension/{name}", cord["tension_N"], name=f"{name} [N]", times=t)

    def views(self, ctx):
        return [(Slot.PLOTS, time_series_view("plots/cord_tension", "cord tension [N]"))]


ORBIT_AXIS_LENGTH_M = 5.0  # the LVLH triad's arrows
THRUST_ARROW_M_PER_N = 0.1  # a thrust arrow's length per newton of mean thrust


class OrbitLayer(Layer):
    """The orbit frame (``orbit:``): the local-vertical local-horizontal triad at the scene origin, radial
    (red), along-track (green) and orbit normal (blue), drawn once."""

    name = "orbit"

    def __init__(self, root: str = "world"):
        self.root = root

    def applies(self, ctx):
        return ctx.log.part("orbit") is not None

    def log(self, ctx):
        import rerun as rr

        o = ctx.log.part("orbit")
        radial, normal = np.asarray(o["radial_axis"], float), np.asarray(o["normal_axis"], float)
        along = np.cross(normal, radial)  # the orbital velocity's direction: h x r
        vectors = ORBIT_AXIS_LENGTH_M * np.stack([radial, along, normal])
        ctx.log_static(
            f"{self.root}/orbit_frame",
            rr.Arrows3D(
                origins=np.zeros((3, 3)),
                vectors=vectors,
                colors=[(220, 50, 50), (50, 180, 50), (50, 90, 220)],
                labels=["radial", "along-track", "orbit normal"],
            ),
        )


class PropulsionLayer(Layer):
    """The chaser's thrust (``chaser.propulsion``): an arrow at the chaser per frame along the mean thrust
    (:func:`mean_thrust`), and panels of the mean thrust, the chaser's delta-v, and after a capture the
    target's angular rate and the chaser-target distance."""

    name = "propulsion"

    def __init__(self, root: str = "world"):
        self.root = root

    def applies(self, ctx):
        return ctx.log.part("propulsion") is not None and ctx.log.part("chaser") is not None

    def log(self, ctx):
        import rerun as rr

        log = ctx.log
        t = np.asarray(log.channel("propulsion")["t_s"], float)
        force = mean_thrust(log)
        chaser = np.asarray(log.channel("chaser")["pose"], float)[: len(t), :3]
        entity = f"{self.root}/chaser_thrust"
        ctx.log_static(entity, rr.Arrows3D.from_fields(colors=(250, 140, 0)))
        vectors = (THRUST_ARROW_M_PER_N * force).astype(np.float32)
        ctx.send_batched(
            entity, lambda sl: rr.Arrows3D.columns(origins=chaser[sl].astype(np.float32), vectors=vectors[sl]), times=t
        )
        ctx.send_scalar(
            "plots/thrust/mean", mean_thrust_magnitude(log), name="mean thrust [N]", color=(250, 140, 0), times=t
        )
        ctx.send_scalar(
            "plots/delta_v/chaser",
            log.channel("propulsion")["delta_v_m_s"],
            name="chaser delta-v [m/s]",
            color=(31, 119, 180),
            times=t,
        )
        target = log.channel("target")
        if "angular_velocity_rad_s" in target:
            tt = np.asarray(target["t_s"], float)
            n = min(len(tt), len(chaser))
            rate = np.degrees(np.linalg.norm(np.asarray(target["angular_velocity_rad_s"], float), axis=1))
            ctx.send_scalar("plots/target_rate/rate", rate, name="target |w| [deg/s]", color=(148, 103, 189), times=tt)
            distance = np.linalg.norm(chaser[:n] - np.asarray(target["position_m"], float)[:n], axis=1)
            ctx.send_scalar(
                "plots/separation/com",
                distance,
                name="chaser-target CoM distance [m]",
                color=(44, 160, 44),
                times=tt[:n],
            )

    def views(self, ctx):
        views = [
            (Slot.PLOTS, time_series_view("plots/thrust", "thrust [N]")),
            (Slot.PLOTS, time_series_view("plots/delta_v", "delta-v [m/s]")),
        ]
        if "angular_velocity_rad_s" in ctx.log.channel("target"):
            views += [
                (Slot.PLOTS, time_series_view("plots/target_rate", "target angular rate [deg/s]")),
                (Slot.PLOTS, time_series_view("plots/separation", "separation [m]")),
            ]
        return views


class ConfigLayer(Layer):
    """The resolved config (YAML) and the run metadata as a text document."""

    name = "config"

    def log(self, ctx):
        import rerun as rr

        lines = ["```yaml", ctx.log.config_yaml.rstrip() or "# (no config in the log)", "```"]
        meta = {**ctx.log.metadata, **{f"status.{k}": v for k, v in ctx.log.status.items()}}
        if meta:
            lines += ["", "**run**", "", *(f"- {k}: `{v}`" for k, v in meta.items())]
        ctx.log_static("info/config", rr.TextDocument("\n".join(lines), media_type=rr.MediaType.MARKDOWN))

    def views(self, ctx):
        import rerun.blueprint as rrb

        return [(Slot.INFO, rrb.TextDocumentView(origin="info/config", name="config"))]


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


# --- assembly --------------------------------------------------------------------------------------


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


if __name__ == "__main__":
    raise SystemExit(main())
