"""The whole system's books as a publisher: every engine adds one beside its components."""

from __future__ import annotations

from typing import Any

from netsim.observe.observables import Observable, PerSample, Publisher, Role, scalar


class SystemBooks(Publisher):
    """The whole system's books, published by the engine: kinetic energy of every body, linear
    momentum, gravity's potential, and the work of the constraint and the smooth forces. With the
    components' declared energies (netsim.metrics.books) they close the work-energy balance
    KE - KE0 = W_constraint + W_smooth + W_residual + sum(transfer energies)."""

    kind = "system"

    def __init__(self, engine: Any, anchored: bool = False):
        self.engine = engine
        self._anchored = anchored

    @property
    def anchored(self) -> bool:
        return self._anchored

    def observables(self) -> list[Observable]:
        e = self.engine
        now = PerSample(lambda engine: e.system_books())  # one kinematics pass for all three
        return [
            scalar("kinetic_energy_J", "J", lambda _: now(e)[0], doc="every body, qvel' M qvel / 2"),
            Observable("momentum_Ns", "N s", lambda _: now(e)[1], shape=(3,), doc="linear momentum of every body"),
            scalar(
                "gravity_potential_J",
                "J",
                lambda _: now(e)[2],
                Role.POTENTIAL_ENERGY,
                "-sum m g . x_com over the bodies",
            ),
            scalar(
                "constraint_work_J",
                "J",
                lambda _: e.thread_work,
                doc="work of every constraint force since t = 0 (threads, contacts, servos, brakes)",
            ),
            scalar(
                "smooth_work_J",
                "J",
                lambda _: e.external_work,
                doc="work of every smooth force since t = 0 (gravity, applied forces, motors at their limit)",
            ),
            scalar(
                "solver_residual_work_J",
                "J",
                lambda _: e.residual_work,
                doc="work of a primal solver's unconverged residual M a - f_smooth - J'f since t = 0 (cg, newton; "
                "0 under pgs and on the reference engine)",
            ),
        ]
