"""Net topology, lumped masses and materials, initial state (pure numpy; no MuJoCo)."""

from netsim.net.model import LumpedNet, build_square_net
from netsim.net.topology import SquareNetTopology

__all__ = ["LumpedNet", "SquareNetTopology", "build_square_net"]
