"""Independent reference integrator of the lumped net (docs/models/net.md#thread-tension): pure numpy/scipy, no MuJoCo.

:class:`ReferenceEngine` has the interface of netsim.sim.engine.MujocoEngine that
netsim.sim.runner.Runner drives, so any run can be repeated with an adaptive high-order ODE solver.
"""

from netsim.reference.dynamics import NetDynamics
from netsim.reference.engine import ReferenceEngine

__all__ = ["NetDynamics", "ReferenceEngine"]
