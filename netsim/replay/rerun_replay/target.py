"""The target's layers: the target (cylinder or meshes and hulls) with its contacts, and the closing cords."""

from __future__ import annotations

import numpy as np

from netsim.replay.rerun_replay.layers import Layer, Slot, time_series_view
from netsim.replay.rerun_replay.net import THREAD_RADIUS_UI
from netsim.replay.rerun_replay.strips import _polyline_column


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
