"""Quantities derived from a :class:`~netsim.log.reader.RunLog` that both the Rerun replay and the
plots use (computed once per log, lazily). numpy only."""

from __future__ import annotations

from functools import cached_property
from pathlib import Path

import numpy as np

from netsim.log.reader import RunLog, read_log
from netsim.metrics import deployment
from netsim.net.topology import SquareNetTopology


def as_log(log_or_path) -> RunLog:
    """A RunLog, reading the file when given a path."""
    return log_or_path if isinstance(log_or_path, RunLog) else read_log(Path(log_or_path))


def mean_thrust_magnitude(log: RunLog) -> np.ndarray:
    """[T] the thrusters' mean force over the control period that ends at each sample [N]: the impulse's
    rate. The thrusters fire full-thrust pulses at the start of each control period, so the last step's
    thrust alone aliases (it reads 0 or the full pair force)."""
    import yaml

    p = log.channel("propulsion")
    t = np.asarray(p["t_s"], float)
    impulse = np.asarray(p["impulse_Ns"], float)
    cfg = yaml.safe_load(log.config_yaml) if log.config_yaml else {}
    period = float((((cfg or {}).get("chaser") or {}).get("propulsion") or {}).get("control_period", 0.1))
    before = np.interp(t - period, t, impulse, left=impulse[0] if len(t) else 0.0)
    return (impulse - before) / period


def mean_thrust(log: RunLog) -> np.ndarray:
    """[T, 3] the thrusters' mean force over the last complete control period [N, scene frame], as the
    propulsion component logs it (``thrust_mean_N``); for a log without it, the impulse's rate along the
    last firing direction the samples caught (zero where they caught none)."""
    p = log.channel("propulsion")
    if "thrust_mean_N" in p:
        return np.asarray(p["thrust_mean_N"], float)
    f = np.asarray(p["thrust_N"], float)
    unit = np.zeros_like(f)
    norm = np.linalg.norm(f, axis=1)
    unit[norm > 0] = f[norm > 0] / norm[norm > 0, None]
    for k in range(1, len(unit)):  # hold the last firing direction through samples that caught no pulse
        if norm[k] == 0:
            unit[k] = unit[k - 1]
    return unit * mean_thrust_magnitude(log)[:, None]


class Derived:
    """Lazy views on one log: square-net topology, net side, mouth area, net height, centroids."""

    def __init__(self, log: RunLog):
        self.log = log

    @cached_property
    def config(self) -> dict:
        if not self.log.config_yaml:
            return {}
        import yaml

        try:
            cfg = yaml.safe_load(self.log.config_yaml)
        except yaml.YAMLError:
            return {}
        return cfg if isinstance(cfg, dict) else {}

    @cached_property
    def topo(self) -> SquareNetTopology | None:
        """The square-net topology, or None for a net that is not a square grid."""
        ns = self.log.nodes_per_side
        if not ns:
            return None
        topo = SquareNetTopology(int(ns))
        return topo if topo.n_nodes == self.log.n_knots else None  # a cable net's section points follow the knots

    @cached_property
    def mesh_length(self) -> float | None:
        l0 = (self.config.get("net") or {}).get("mesh_length")
        if l0 is not None:
            return float(l0)
        if self.topo is not None:  # inner threads' rest length (knot length aside)
            return float(np.median(self.log.rest_length[: self.topo.n_inner_threads]))
        return None

    @cached_property
    def net_side(self) -> float | None:
        """L_net [m] = (Ns - 1) l0."""
        if self.topo is None or self.mesh_length is None:
            return None
        return (self.topo.nodes_per_side - 1) * self.mesh_length

    @cached_property
    def is_corner_mass(self) -> np.ndarray:
        flags = self.log.topology.get("is_corner_mass")
        if flags is not None and len(flags) == self.log.pos.shape[1]:
            return np.asarray(flags, dtype=bool)
        out = np.zeros(self.log.pos.shape[1], dtype=bool)
        if self.topo is not None:
            out[self.topo.corner_mass_nodes] = True
        return out

    @cached_property
    def radii(self) -> np.ndarray:
        r = self.log.topology.get("radius_m")
        if r is not None and len(r) == self.log.pos.shape[1]:
            return np.asarray(r, dtype=float)
        return np.full(self.log.pos.shape[1], 0.01)

    @cached_property
    def mouth_area(self) -> np.ndarray | None:
        return None if self.topo is None else deployment.mouth_area(self.log.pos, self.topo)

    @cached_property
    def net_height(self) -> np.ndarray | None:
        return None if self.topo is None else deployment.net_height(self.log.pos, self.topo)

    @cached_property
    def centroid_velocities(self):
        """(v_c, v_net) [T, 3] or None."""
        if self.topo is None:
            return None
        return deployment.centroid_velocities(self.log.vel, self.log.masses, self.topo)

    @cached_property
    def centroid_bounds(self) -> dict | None:
        if self.topo is None or len(self.log.t) == 0:
            return None
        return deployment.centroid_bounds(self.log.vel[0], self.log.masses, self.topo)

    @cached_property
    def i_max_area(self) -> int | None:
        return None if self.mouth_area is None or len(self.mouth_area) == 0 else int(np.argmax(self.mouth_area))

    # --- tether, winch, chaser (runs with a tether only) ----------------------------------------

    @property
    def has_tether(self) -> bool:
        return self.log.part("winch") is not None and len(self.log.channel("winch")["t_s"]) > 0

    @cached_property
    def tether_t(self) -> np.ndarray | None:
        """Sample times of the tether series [s] (the net's sample times that carry a tether sample)."""
        return np.asarray(self.log.channel("winch")["t_s"], dtype=float) if self.has_tether else None

    @cached_property
    def winch_rate_achieved(self) -> np.ndarray | None:
        """dL_t/dt [m/s]: finite difference of the paid-out length over the sample times (central
        inside, one-sided at the ends; zeros for a single sample), to 1e-9 m/s."""
        if not self.has_tether:
            return None
        t, L = self.tether_t, np.asarray(self.log.channel("winch")["length_m"], dtype=float)
        assert t is not None, "has_tether"
        if len(t) < 2:
            return np.zeros_like(L)
        # rounded to 1 nm/s: float round-off of L_t (~1e-12 m/s) would otherwise set a plot's scale
        return np.round(np.gradient(L, t), 9)

    @cached_property
    def chaser_side(self) -> float | None:
        """L_ch [m], the chaser cube's side (resolved config; None without a tether)."""
        if not self.has_tether:
            return None
        side = (self.config.get("chaser") or {}).get("side")
        return float(side) if side is not None else 1.5  # ChaserConfig's default
