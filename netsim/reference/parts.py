"""The reference engine's parts: its net and its cylinder contacts as publishers of observables."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from netsim.lifecycle import Component
from netsim.net.readout import NetReadout

if TYPE_CHECKING:
    from netsim.reference.engine import ReferenceEngine


class ReferenceNet(NetReadout, Component):
    """The reference engine's net, as a publisher of the net's observables (netsim.components.net.NetReadout)."""

    def __init__(self, engine: ReferenceEngine):
        self.engine, self.net = engine, engine.net
        self.positions, self.velocities = engine.positions, engine.velocities
        self.tensions, self.take_peak_tension = engine.tensions, engine.take_peak_tension


class ReferenceContacts(Component):
    """The reference engine's cylinder contacts, published as a target's are (netsim.components.target)."""

    kind = "target"
    anchored = True  # the cylinder is fixed

    def __init__(self, engine: ReferenceEngine):
        self.engine = engine

    def observables(self) -> list:
        from netsim.contact.observables import contact_observables

        def read(engine) -> dict:
            c = self.engine.contact_state()
            assert c is not None, "published only when the engine has contacts"
            return {
                **c,
                "normal_force_N": np.asarray(c["normal_force_N"], float),
                "friction_force_N": np.asarray(c["friction_force_N"], float),
            }

        return contact_observables(read)

    def topology(self) -> dict:
        c = self.engine.contacts.cyl
        return {"kind": "cylinder", "centre_m": list(c.centre), "radius_m": c.radius, "height_m": c.height}
