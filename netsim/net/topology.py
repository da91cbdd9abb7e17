"""Square-net topology of docs/models/net.md#topology: thesis node numbering and the connectivity table.

Everything here is pure integer bookkeeping (no physics, no MuJoCo). Indices are 0-based in code;
the thesis numbers nodes and threads from 1, so thesis node ``i`` is index ``i - 1``.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np


@dataclass(frozen=True)
class SquareNetTopology:
    """Connectivity of an ``Ns x Ns`` net with four corner masses.

    Attributes:
        nodes_per_side: ``Ns``, number of knots along one side of the net proper (>= 2).
    """

    nodes_per_side: int

    def __post_init__(self) -> None:
        if self.nodes_per_side < 2:
            raise ValueError("nodes_per_side must be >= 2")

    @property
    def n_net_nodes(self) -> int:
        """Ns², the knots of the net proper (thesis nodes 1..Ns²)."""
        return self.nodes_per_side**2

    @property
    def n_nodes(self) -> int:
        """N = Ns² + 4: net knots followed by the four corner masses."""
        return self.n_net_nodes + 4

    @property
    def n_inner_threads(self) -> int:
        return 2 * self.nodes_per_side * (self.nodes_per_side - 1)

    @property
    def n_threads(self) -> int:
        return self.n_inner_threads + 4

    @cached_property
    def corner_net_nodes(self) -> np.ndarray:
        """0-based indices of the net-proper corners 1, Ns, Ns²-Ns+1, Ns² (in corner-mass order)."""
        ns = self.nodes_per_side
        return np.array([0, ns - 1, ns * ns - ns, ns * ns - 1])

    @cached_property
    def corner_mass_nodes(self) -> np.ndarray:
        """0-based indices of the corner masses (thesis nodes Ns²+1..Ns²+4)."""
        return np.arange(self.n_net_nodes, self.n_nodes)

    @cached_property
    def grid_col_row(self) -> np.ndarray:
        """[Ns², 2] (column, row) of each net-proper knot: node i sits at ((i-1) mod Ns, (i-1) div Ns)."""
        idx = np.arange(self.n_net_nodes)
        return np.stack([idx % self.nodes_per_side, idx // self.nodes_per_side], axis=1)

    @cached_property
    def links(self) -> np.ndarray:
        """[N_T, 2] 0-based node pairs (i < j) of every thread, in thesis order.

        Inner threads come from scanning all pairs i < j of net nodes (1-based) and keeping
        (j = i+1 and i mod Ns != 0) or (j = i+Ns); for a fixed i the horizontal neighbour comes first.
        Then the four corner threads (corner knot, corner mass).
        """
        ns = self.nodes_per_side
        pairs = []
        for i in range(1, ns * ns + 1):  # the scan over j > i only ever hits j = i+1 and j = i+Ns
            if i % ns != 0:
                pairs.append((i, i + 1))
            if i + ns <= ns * ns:
                pairs.append((i, i + ns))
        inner = np.array(pairs, dtype=np.int64) - 1
        corner = np.stack([self.corner_net_nodes, self.corner_mass_nodes], axis=1)
        return np.concatenate([inner, corner]).astype(np.int64)

    @cached_property
    def is_corner_thread(self) -> np.ndarray:
        """[N_T] bool, True for the four corner threads."""
        flags = np.zeros(self.n_threads, dtype=bool)
        flags[self.n_inner_threads :] = True
        return flags

    @cached_property
    def perimeter(self) -> np.ndarray:
        """0-based perimeter knots in order around the square (docs/models/metrics.md "mouth polygon").

        1..Ns along the first row, up the right edge, back along the top row, down the left edge.
        """
        ns = self.nodes_per_side
        grid = np.arange(ns * ns).reshape(ns, ns)  # grid[row, col]
        bottom = grid[0, :]
        right = grid[1:, ns - 1]
        top = grid[ns - 1, -2::-1]
        left = grid[-2:0:-1, 0]
        return np.concatenate([bottom, right, top, left])

    @cached_property
    def centre_nodes(self) -> np.ndarray:
        """0-based knots whose mean z defines the net's inner point for the net height (docs/models/metrics.md):
        the centre knot (Ns^2 + 1)/2 for odd Ns, the four central knots for even Ns. The reference's odd-Ns
        formula c = Ns(Ns + 1)/2 names the last knot of the middle row, the midpoint of an edge, not the
        centre (a slip in the source's definition; its even-Ns knots are the central four)."""
        ns = self.nodes_per_side
        if ns % 2 == 1:
            return np.array([(ns * ns + 1) // 2 - 1])
        d = ns * (ns - 1) // 2
        c = ns * (ns + 1) // 2
        return np.array([d, d + 1, c, c + 1]) - 1

    @cached_property
    def central_node(self) -> int:
        """0-based knot nearest the net centre (the tether attachment by default)."""
        ns = self.nodes_per_side
        return int((ns // 2) * ns + ns // 2)

    def mirror_x(self) -> np.ndarray:
        """[N] permutation mapping each node to its mirror image across the y-z plane (x -> -x)."""
        ns = self.nodes_per_side
        col, row = self.grid_col_row.T
        net = row * ns + (ns - 1 - col)
        corners = self.n_net_nodes + np.array([1, 0, 3, 2])
        return np.concatenate([net, corners])

    def mirror_y(self) -> np.ndarray:
        """[N] permutation mapping each node to its mirror image across the x-z plane (y -> -y)."""
        ns = self.nodes_per_side
        col, row = self.grid_col_row.T
        net = (ns - 1 - row) * ns + col
        corners = self.n_net_nodes + np.array([2, 3, 0, 1])
        return np.concatenate([net, corners])
