"""Contact between the net and a target, shared by both engines: target geometry
(:mod:`netsim.contact.geometry`) and the per-pair material parameters (:mod:`netsim.contact.pairs`).
The force laws themselves are in :mod:`netsim.laws.contact` and :mod:`netsim.laws.friction`."""
