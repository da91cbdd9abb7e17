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

from netsim.replay.rerun_replay.layers import (
    APPLICATION_ID,
    BATCH_FRAMES,
    TIMELINE,
    Layer,
    ReplayContext,
    Slot,
    time_series_view,
)
from netsim.replay.rerun_replay.net import (
    CORNER_MASS_COLOR,
    CORNER_THREAD_COLOR,
    KNOT_COLOR,
    THREAD_COLOR,
    THREAD_RADIUS_UI,
    NetLayer,
)
from netsim.replay.rerun_replay.orbit import ORBIT_AXIS_LENGTH_M, THRUST_ARROW_M_PER_N, OrbitLayer, PropulsionLayer
from netsim.replay.rerun_replay.panels import (
    ConfigLayer,
    DeploymentLayer,
    EnergyLayer,
    ScalarPanelLayer,
    TensionLayer,
    energy_layer,
)
from netsim.replay.rerun_replay.recording import (
    MAX_STACKED_PLOTS,
    Replay,
    build_recording,
    default_layers,
    main,
    make_blueprint,
)
from netsim.replay.rerun_replay.strips import thread_strips
from netsim.replay.rerun_replay.target import CordLayer, TargetLayer
from netsim.replay.rerun_replay.tether import CHASER_COLOR, TETHER_COLOR, TETHER_RADIUS_UI, TetherLayer

__all__ = [
    "APPLICATION_ID",
    "BATCH_FRAMES",
    "CHASER_COLOR",
    "CORNER_MASS_COLOR",
    "CORNER_THREAD_COLOR",
    "ConfigLayer",
    "CordLayer",
    "DeploymentLayer",
    "EnergyLayer",
    "KNOT_COLOR",
    "Layer",
    "MAX_STACKED_PLOTS",
    "NetLayer",
    "ORBIT_AXIS_LENGTH_M",
    "OrbitLayer",
    "PropulsionLayer",
    "Replay",
    "ReplayContext",
    "ScalarPanelLayer",
    "Slot",
    "TETHER_COLOR",
    "TETHER_RADIUS_UI",
    "THREAD_COLOR",
    "THREAD_RADIUS_UI",
    "THRUST_ARROW_M_PER_N",
    "TIMELINE",
    "TargetLayer",
    "TensionLayer",
    "TetherLayer",
    "build_recording",
    "default_layers",
    "energy_layer",
    "main",
    "make_blueprint",
    "thread_strips",
    "time_series_view",
]
