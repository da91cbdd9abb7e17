"""Replays and pictures of a logged run.

- :func:`netsim.replay.rerun_replay.build_recording`: a netsim log -> a Rerun recording (.rrd and/or a
  spawned viewer), built from "layers" (net, metrics, energies, config...).
- :func:`netsim.replay.plots.make_plots`: a netsim log -> PNG figures (matplotlib, Agg), built from a
  registry of panels.

Nothing heavy (rerun, matplotlib) is imported here: ``import netsim.replay`` stays light.
"""

from __future__ import annotations

__all__ = ["build_recording", "make_plots"]


def build_recording(*args, **kwargs):
    """See :func:`netsim.replay.rerun_replay.build_recording`."""
    from netsim.replay.rerun_replay import build_recording as _build

    return _build(*args, **kwargs)


def make_plots(*args, **kwargs):
    """See :func:`netsim.replay.plots.make_plots`."""
    from netsim.replay.plots import make_plots as _make

    return _make(*args, **kwargs)
