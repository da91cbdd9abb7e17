"""The one interface every stepping engine implements (the MuJoCo engine, the reference engine), and the
controllers' plug-in interface. Each engine publishes the whole system's books beside its components
(netsim.observe.system.SystemBooks).

The runner, the sinks and the metrics see an engine only through :class:`Engine`; nothing checks an
engine's name or probes it with ``hasattr``.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Protocol, runtime_checkable

from netsim.observe.observables import Publisher

if TYPE_CHECKING:  # pragma: no cover
    import numpy as np


class EngineStopped(RuntimeError):
    """An engine could not complete a step (MuJoCo's arena ran out inside it): the message says where and
    which setting to change. The runner ends the run as 'failed', keeping what it logged."""


class Controller(Protocol):
    """Plug-in acting at the runner's hook points (besides the scene's components). Controllers read
    state and write controls or model fields; they never step or forward the physics themselves."""

    def before_step(self, engine: Engine) -> None: ...

    def after_step(self, engine: Engine) -> None: ...


@runtime_checkable
class Engine(Protocol):
    """A stepping engine. After :meth:`advance`, ``time`` and the state are at the end of the last step."""

    name: str
    thread_work: float  # J since t = 0: the work of every constraint force (threads, contacts, servos)
    external_work: float  # J since t = 0: the work of every smooth force (gravity, applied forces, motors)
    residual_work: float  # J since t = 0: the work of a primal constraint solver's unconverged residual (0 if none)

    @property
    def time(self) -> float: ...

    @property
    def timestep(self) -> float: ...

    @property
    def steps(self) -> int: ...

    def advance(self, n_steps: int, controllers: Sequence[Controller] = ()) -> None: ...

    def publishers(self) -> list[Publisher]:
        """Everything that declares observables: the scene's components, then the system's books."""
        ...

    def system_kinetic_energy(self) -> float: ...

    def system_momentum(self) -> np.ndarray: ...

    def system_books(self) -> tuple[float, np.ndarray, float]:
        """(kinetic energy, linear momentum, gravity's potential) of the whole system now, in one pass."""
        ...

    def problems(self) -> str | None: ...

    def warning_count(self) -> int: ...

    def diagnostics(self) -> dict:
        """Engine-specific numbers for metrics.json (accepted steps, switch events, ...)."""
        ...
