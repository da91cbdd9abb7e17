"""A target's contact observables (netsim.observe), shared by every engine's target: the MuJoCo
targets (netsim.components.target, rigid_target) and the reference engine's cylinder. No MuJoCo here."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from netsim.observe import Observable, PerSample, Role, scalar


def contact_observables(read: Callable[[Any], dict], elastic: bool = False) -> list[Observable]:
    """The contact observables from ``read(engine)``, a contact readout (target_contacts,
    node_contacts, normal_force_N [N], friction_force_N [N], and with ``elastic`` the contact springs'
    stored energy contact_elastic_energy_J [J], a potential of the energy books) taken once a sample."""
    now = PerSample(read)
    springs = (
        [
            scalar(
                "contact_elastic_energy_J",
                "J",
                lambda e: float(now(e)["contact_elastic_energy_J"]),
                Role.POTENTIAL_ENERGY,
                doc="k delta^2 / 2 summed over the contacts",
            )
        ]
        if elastic
        else []
    )
    return [
        scalar("target_contacts", "1", lambda e: float(now(e)["target_contacts"]), doc="node-target contacts pressing"),
        scalar("node_contacts", "1", lambda e: float(now(e)["node_contacts"]), doc="node-node contacts pressing"),
        Observable(
            "normal_force_N",
            "N",
            lambda e: now(e)["normal_force_N"],
            shape=("n_nodes",),
            doc="per node, the target's normal force on it",
        ),
        Observable(
            "friction_force_N",
            "N",
            lambda e: now(e)["friction_force_N"],
            shape=("n_nodes",),
            doc="per node, the magnitude of the target's friction force on it",
        ),
    ] + springs
