"""The winch controller: a plug-in at the runner's before-step hook that decides the deployed tether
length L_t(t) from the winch schedule (model.md §8). It never steps the physics; the tether runtime
(netsim.tether.runtime) turns L_t into bead releases and the reel segment's law.

Modes: ``free`` (pays out as pulled, against ``brake_force``; never reels in), ``locked``
(dL_t/dt = 0), ``rate`` (dL_t/dt = the phase's rate, limited to ``max_rate``), ``pd``
(dL_t/dt = kp e + kd de/dt on the measured quantity, locked while any tether tension exceeds
``tension_limit``).
"""
from __future__ import annotations

import numpy as np

from netsim.config import WinchConfig


class WinchController:
    def __init__(self, cfg: WinchConfig):
        self.cfg = cfg
        self.phases = cfg.phases()
        self.length: float | None = None
        self._err_prev: float | None = None
        self.locked_by_tension = False

    def phase_at(self, t: float):
        current = self.phases[0]
        for p in self.phases:
            if t + 1e-12 >= p.start:
                current = p
        return current

    def _measure(self, engine) -> float:
        rt = engine.tether
        if self.cfg.pd_quantity == "tether_tension":
            return rt.tensions()[0]
        net_centre = engine.positions()[: engine.scene.net.topology.n_net_nodes].mean(axis=0)
        return float(np.linalg.norm(net_centre - rt.chaser_state()[0]))

    def before_step(self, engine) -> None:
        rt = engine.tether
        h = engine.timestep
        if self.length is None:
            self.length = rt.rest_length
        phase = self.phase_at(engine.time)
        cfg = self.cfg
        rt.free_spooling = phase.mode == "free"
        if phase.mode == "free":
            rt.brake_force = cfg.brake_force
            self.length = max(self.length, rt.deployed_length())
            rate = float("nan")
        elif phase.mode == "locked":
            rate = 0.0
        elif phase.mode == "rate":
            rate = float(np.clip(phase.rate, -cfg.max_rate, cfg.max_rate))
        else:  # pd
            err = self._measure(engine) - cfg.pd_setpoint
            derr = 0.0 if self._err_prev is None else (err - self._err_prev) / h
            self._err_prev = err
            rate = float(np.clip(cfg.pd_kp * err + cfg.pd_kd * derr, -cfg.max_rate, cfg.max_rate))
            self.locked_by_tension = cfg.tension_limit is not None and rt.tensions()[1] > cfg.tension_limit
            if self.locked_by_tension:
                rate = 0.0
        if not np.isnan(rate):
            self.length += rate * h  # end-of-step length: the reel's row is set up for it
        self.length = rt.set_length(self.length)
        rt.rest_length = self.length
        rt.commanded_rate = rate
        rt.apply_reel()

    def after_step(self, engine) -> None:
        pass
