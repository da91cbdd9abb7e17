"""The orbit's and the chaser's propulsion layers: the LVLH triad, the thrust arrow and its panels."""

from __future__ import annotations

import numpy as np

from netsim.replay.derived import mean_thrust, mean_thrust_magnitude
from netsim.replay.rerun_replay.layers import Layer, Slot, time_series_view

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
