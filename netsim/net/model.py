"""The lumped-parameter model both engines simulate: nodes (point masses) joined by tension-only
Kelvin-Voigt threads. :func:`build_square_net` makes it from a config (docs/models/net.md#topology)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from netsim.config import Config, EjectionConfig, NetConfig
from netsim.net import properties
from netsim.net.topology import SquareNetTopology


@dataclass(frozen=True)
class LumpedNet:
    """Nodes and threads, with the initial state. Shapes: N nodes, K threads.

    Attributes:
        positions: [N, 3] initial positions [m].
        velocities: [N, 3] initial velocities [m/s].
        masses: [N] lumped masses [kg].
        radii: [N] sphere radii for display/contact [m].
        fixed: [N] True for nodes fixed in the inertial frame (anchors of verification cases).
        links: [K, 2] 0-based node indices (i, j); the tension acts +T e on i, -T e on j, e = i->j.
        rest_length: [K] unstretched lengths l_k0 [m].
        stiffness: [K] k_k = EA/l0 [N/m].
        damping: [K] c_k [N s/m].
        is_corner_mass: [N] True for the four corner bullets.
        topology: the square-net topology, or None for hand-made node sets.
        damping_frequency: omega_n1 used for the damping [rad/s] (NaN when damping was given directly).
    """

    positions: np.ndarray
    velocities: np.ndarray
    masses: np.ndarray
    radii: np.ndarray
    fixed: np.ndarray
    links: np.ndarray
    rest_length: np.ndarray
    stiffness: np.ndarray
    damping: np.ndarray
    is_corner_mass: np.ndarray
    topology: SquareNetTopology | None = None
    damping_frequency: float = float("nan")
    extra: dict = field(default_factory=dict)

    @property
    def n_nodes(self) -> int:
        return self.positions.shape[0]

    @property
    def n_threads(self) -> int:
        return self.links.shape[0]

    @property
    def total_mass(self) -> float:
        return float(self.masses[~self.fixed].sum())

    @property
    def model(self) -> str:
        """'lumped', or 'cable' for a net whose threads are chains of sections (netsim.net.cable)."""
        return self.extra.get("model", "lumped")

    @property
    def thread_rest_length(self) -> np.ndarray:
        """[K0] the rest length of each whole thread, knot to knot [m] (a cable net's sections are a
        fraction of it); the first is an inner thread's, l0, and the last a corner thread's."""
        return self.extra.get("thread_rest_length", self.rest_length)

    @property
    def n_knots(self) -> int:
        """The knots and corner bullets (the thesis-numbered nodes); a cable net's section points follow."""
        return int(self.extra.get("n_knots", self.n_nodes))


def stowed_positions(topo: SquareNetTopology, net: NetConfig, ej: EjectionConfig) -> np.ndarray:
    """[N, 3] stowed positions (docs/models/net.md#stowed-state-and-ejection): knots on a square grid of pitch alpha*l0 in z = 0,
    centred on the net axis; corner masses on the outward diagonal of their corner knot at
    distance alpha*l_CT0. (The source gives no placement for the bullets; this is the project's.)"""
    ns = topo.nodes_per_side
    pitch = ej.stowing_ratio * net.mesh_length
    col, row = topo.grid_col_row.T
    half = (ns - 1) / 2.0
    pos = np.zeros((topo.n_nodes, 3))
    pos[: topo.n_net_nodes, 0] = (col - half) * pitch
    pos[: topo.n_net_nodes, 1] = (row - half) * pitch
    outward = corner_outward_directions()
    pos[topo.corner_mass_nodes] = pos[topo.corner_net_nodes] + ej.stowing_ratio * net.corner_thread_length_m * outward
    pos += np.asarray(ej.perturbation.net_offset)
    return pos


def corner_outward_directions() -> np.ndarray:
    """[4, 3] unit vectors in the x-y plane pointing outward along each corner's diagonal."""
    s = 1.0 / np.sqrt(2.0)
    return np.array([[-s, -s, 0.0], [s, -s, 0.0], [-s, s, 0.0], [s, s, 0.0]])


def ejection_velocities(topo: SquareNetTopology, ej: EjectionConfig) -> np.ndarray:
    """[N, 3] ejection velocities (docs/models/net.md#stowed-state-and-ejection): knots (0, 0, -v_e,net); corner masses at speed v_e,
    angle theta from -z, outward along their diagonal, each scaled by its corner_speed_factor; a failed corner
    flies at a fraction of that."""
    vel = np.zeros((topo.n_nodes, 3))
    vel[: topo.n_net_nodes, 2] = -ej.net_speed
    theta = np.radians(ej.shooting_angle_deg)
    speed = ej.corner_speed * np.asarray(ej.perturbation.corner_speed_factors, float)
    if ej.perturbation.failed_corner is not None:
        speed[ej.perturbation.failed_corner - 1] *= ej.perturbation.failed_corner_speed_factor
    dirs = corner_outward_directions() * np.sin(theta)
    dirs[:, 2] = -np.cos(theta)
    vel[topo.corner_mass_nodes] = speed[:, None] * dirs
    return vel


def build_square_net(cfg: Config) -> LumpedNet:
    """The square net of the config, stowed and ejected."""
    net, ej = cfg.net, cfg.ejection
    topo = SquareNetTopology(net.nodes_per_side)
    links = topo.links
    corner_thread = topo.is_corner_thread
    rest = np.where(corner_thread, net.corner_thread_length_m, net.mesh_length)
    radius = np.where(corner_thread, net.corner_thread_radius, net.thread_radius)

    extra = np.zeros(topo.n_nodes)
    extra[: topo.n_net_nodes] = properties.thread_mass(net.density, net.thread_radius, net.knot_length)
    extra[topo.corner_mass_nodes] = net.corner_mass
    masses = properties.node_masses(topo.n_nodes, links, properties.thread_mass(net.density, radius, rest), extra)

    stiffness = properties.axial_stiffness(net.young_modulus, radius, rest)
    if net.damping_frequency is not None:
        omega = net.damping_frequency
    else:
        omega = properties.lowest_elastic_frequency(taut_positions(topo, net), links, stiffness, masses)
    damping = properties.axial_damping(stiffness, net.axial_damping_ratio, omega)

    is_cm = np.zeros(topo.n_nodes, dtype=bool)
    is_cm[topo.corner_mass_nodes] = True
    radii = np.where(
        is_cm,
        properties.sphere_radius(np.maximum(net.corner_mass, 1e-12), net.corner_mass_density),
        properties.sphere_radius(masses, net.density),
    )
    lumped = LumpedNet(
        positions=stowed_positions(topo, net, ej),
        velocities=ejection_velocities(topo, ej),
        masses=masses,
        radii=radii,
        fixed=np.zeros(topo.n_nodes, dtype=bool),
        links=links,
        rest_length=rest,
        stiffness=stiffness,
        damping=damping,
        is_corner_mass=is_cm,
        topology=topo,
        damping_frequency=omega,
    )
    if net.model == "cable":
        from netsim.net.cable import subdivide

        return subdivide(lumped, net.cable_sections, radius, extra, net.density, net.cable_mass)
    return lumped


def taut_positions(topo: SquareNetTopology, net: NetConfig) -> np.ndarray:
    """[N, 3] the flat net with every thread exactly at its rest length (for the modal analysis)."""
    from netsim.config import EjectionConfig  # the stowed geometry with alpha = 1

    return stowed_positions(topo, net, EjectionConfig(stowing_ratio=1.0))
