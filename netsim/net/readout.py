"""The net's observables (netsim.observe), shared by every engine's net: the MuJoCo
net component and the reference engine's view of its nodes. No MuJoCo here."""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, ClassVar

import numpy as np

from netsim.metrics.energy import kinetic_energy, linear_momentum, strain_energy
from netsim.observe import Observable, PerSample, Role, scalar

if TYPE_CHECKING:  # pragma: no cover
    from netsim.net.model import LumpedNet


class NetReadout:
    """The net's observables, for any holder of a :class:`LumpedNet` (``self.net``) that reads node
    positions, velocities and thread tensions (the MuJoCo net component, the reference engine's view).

    The net's own kinetic energy and momentum are readings (the whole system's are the engine's books);
    its threads' strain energy is a potential energy of the system."""

    kind: ClassVar[str] = "net"
    # what the holder provides (methods of the MuJoCo net component, the reference engine's bound methods)
    net: LumpedNet
    positions: Callable[[], np.ndarray]  # [N, 3] node positions [m]
    velocities: Callable[[], np.ndarray]  # [N, 3] node velocities [m/s]
    tensions: Callable[[], np.ndarray]  # [K] thread tensions applied in the last step [N]
    take_peak_tension: Callable[[], float]  # largest thread tension since the last take [N], and reset

    def observables(self) -> list[Observable]:
        net = self.net
        free = ~net.fixed
        now = PerSample(lambda engine: (self.positions(), self.velocities(), self.tensions()))

        def nodes(engine):
            pos, vel, _ = now(engine)
            return np.hstack([pos, vel])

        def kinetic(engine):
            return float(kinetic_energy(net.masses[free], now(engine)[1][free]))

        def strain(engine):
            return float(strain_energy(now(engine)[0], net.links, net.rest_length, net.stiffness))

        return [
            Observable(
                "nodes",
                "m, m/s",
                nodes,
                shape=("n_nodes", 6),
                encoding="points",
                fields=("x", "y", "z", "vx", "vy", "vz"),
                doc="node positions and velocities, thesis order",
            ),
            Observable(
                "tension_N",
                "N",
                lambda e: now(e)[2],
                shape=("n_threads",),
                doc="thread tensions applied in the last step",
            ),
            scalar("kinetic_energy_J", "J", kinetic, doc="the net's own kinetic energy"),
            scalar("strain_energy_J", "J", strain, Role.POTENTIAL_ENERGY, "the threads' elastic energy"),
            scalar("max_tension_N", "N", lambda e: float(now(e)[2].max(initial=0.0))),
            scalar(
                "peak_tension_since_last_N",
                "N",
                lambda e: self.take_peak_tension(),
                doc="largest thread tension in any step since the last sample",
            ),
            scalar("taut_threads", "1", lambda e: float(np.count_nonzero(now(e)[2] > 0))),
            Observable(
                "momentum_Ns",
                "N s",
                lambda e: linear_momentum(net.masses[free], now(e)[1][free]),
                shape=(3,),
                doc="the net's own linear momentum",
            ),
        ]

    @property
    def anchored(self) -> bool:
        return bool(self.net.fixed.any())

    def topology(self) -> dict:
        """The lumped net's description (float64 round-trips exactly through JSON)."""
        net = self.net
        topo = net.topology
        return {
            "n_nodes": net.n_nodes,
            "n_threads": net.n_threads,
            "nodes_per_side": topo.nodes_per_side if topo is not None else None,
            "mass_kg": net.masses.tolist(),
            "radius_m": net.radii.tolist(),
            "is_corner_mass": net.is_corner_mass.tolist(),
            "fixed": net.fixed.tolist(),
            "links": net.links.tolist(),
            "rest_length_m": net.rest_length.tolist(),
            "stiffness_N_per_m": net.stiffness.tolist(),
            "damping_Ns_per_m": net.damping.tolist(),
            "damping_frequency_rad_s": net.damping_frequency,
            "model": net.model,
            "mesh_length_m": float(net.thread_rest_length[0]) if net.n_threads else None,
            "n_knots": net.n_knots,
            "sections_per_thread": int(net.extra.get("sections_per_thread", 1)),
        }
