"""Typed observables (what each part of a run puts in the log) and the engine's books."""

from netsim.observe.observables import ENERGY_ROLES, Observable, PerSample, Publisher, Role, scalar

__all__ = ["ENERGY_ROLES", "Observable", "PerSample", "Publisher", "Role", "scalar"]
