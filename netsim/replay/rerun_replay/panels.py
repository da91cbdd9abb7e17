"""The panels beside the 3D view: the time series of the net (mouth area, height, tensions, energies) and
the config's text."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from netsim.metrics.deployment import EFFECTIVE_AREA_FRACTION
from netsim.replay.rerun_replay.layers import Layer, Slot, time_series_view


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
