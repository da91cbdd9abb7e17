"""What a component puts in the log: typed observables, in the form of dm_control's.

A component (any :class:`Publisher`) declares its outputs by returning :class:`Observable` objects
from :meth:`Publisher.observables`. Each has a name (the log field, with its SI unit
in the name), a unit, a shape, an encoding, a :class:`Role` and a callable that reads the value from
the engine once per output sample. Everything downstream iterates over the declarations and names no
component's channels:

- the log schema (:mod:`netsim.log.schemas`) builds one message per component from them, and the MCAP
  sink writes what they read;
- the topology record stores them, so the reader decodes any log without knowing its components;
- the energy books (:func:`netsim.metrics.books.energy_books`) sum the observables by role.

This package imports no engine and no component: engines, components, the log and the metrics all use it.

Roles say what a value means to the books of the whole system:

- ``potential_energy`` [J]: stored energy (a thread's strain, a tether's bending); mechanical energy
  is the system's kinetic energy plus every potential energy.
- ``supplied_work`` [J]: cumulative work put in by a source outside the mechanics (a winch motor, a
  prescribed closing pull); the mechanical energy may rise by that much.
- ``loss_work`` [J]: cumulative work (<= 0) of a modelled loss that is an applied force (the static
  spool's pick-up); its magnitude is energy the mechanics gave up on purpose.
- ``transfer_energy`` [J]: cumulative kinetic energy that a mass transfer put in or took out (a bead
  leaving or joining the store): no force did it, so the work-energy balance counts it as work and the
  mechanical books take it out.
- ``state``: any other reading (positions, tensions, counts), no book.

Encodings: ``value`` (a float, or a fixed-shape float array written as a repeated field of the
component's state message), ``points`` (a variable number of rows of ``fields``, a foxglove
PointCloud on its own topic) and ``pose`` ([x y z qw qx qy qz], a foxglove PoseInFrame on its own topic).
"""

from __future__ import annotations

import enum
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, ClassVar


class Role(str, enum.Enum):
    STATE = "state"
    POTENTIAL_ENERGY = "potential_energy"
    SUPPLIED_WORK = "supplied_work"
    LOSS_WORK = "loss_work"
    TRANSFER_ENERGY = "transfer_energy"


ENCODINGS = ("value", "points", "pose")
#: roles whose value is an energy or a work, in joules
ENERGY_ROLES = (Role.POTENTIAL_ENERGY, Role.SUPPLIED_WORK, Role.LOSS_WORK, Role.TRANSFER_ENERGY)


@dataclass(frozen=True)
class Observable:
    """One output of a component.

    Attributes:
        name: the log field; ends in its SI unit (``motor_work_J``) unless dimensionless.
        unit: SI unit ('J', 'N', 'm', 'm/s', '1', ...).
        read: ``read(engine)`` -> the value now (a float, an array of ``shape``, or [P, len(fields)] points).
        role: what the value means to the energy books (:class:`Role`).
        shape: () for a scalar; a fixed shape for an array value (ints, or a name such as
            ``("n_nodes",)`` that says what it counts; the runner records the first sample's actual shape).
        encoding: 'value', 'points' or 'pose'.
        fields: the column names of a 'points' observable.
        doc: one line for the log's own description.
    """

    name: str
    unit: str
    read: Callable[[Any], Any] = field(compare=False, repr=False)
    role: Role = Role.STATE
    shape: tuple = ()
    encoding: str = "value"
    fields: tuple[str, ...] = ("x", "y", "z")
    doc: str = ""

    def __post_init__(self):
        if self.encoding not in ENCODINGS:
            raise ValueError(f"observable {self.name}: encoding {self.encoding!r} is not one of {ENCODINGS}")
        if self.role in ENERGY_ROLES and (self.unit != "J" or self.shape != () or self.encoding != "value"):
            raise ValueError(f"observable {self.name}: a {self.role.value} is a scalar in J")

    def declaration(self) -> dict:
        """What the log's topology record keeps of this observable (JSON)."""
        out = {
            "name": self.name,
            "unit": self.unit,
            "role": self.role.value,
            "shape": list(self.shape),
            "encoding": self.encoding,
            "doc": self.doc,
        }
        if self.encoding == "points":
            out["fields"] = list(self.fields)
        return out


def scalar(name: str, unit: str, read: Callable[[Any], Any], role: Role = Role.STATE, doc: str = "") -> Observable:
    """A float observable (the common case)."""
    return Observable(name, unit, read, role=role, doc=doc)


class PerSample:
    """Memo of one readout per output sample: observables that share a computation (a contact sweep,
    a rigid body's state) read it once. Keyed by the engine's step count, which changes every advance."""

    def __init__(self, compute: Callable[[Any], Any]):
        self.compute = compute
        self._key: int | None = None
        self._value: Any = None

    def __call__(self, engine) -> Any:
        key = engine.steps
        if key != self._key:
            self._value, self._key = self.compute(engine), key
        return self._value


class Publisher:
    """Anything that puts observables in the log: every scene component (netsim.lifecycle.Component
    adds the simulation lifecycle to this) and the engine's books (netsim.observe.system).

    ``kind`` names its role; ``prefix`` tells instances of one kind apart; ``key`` is its name in the
    log (``winch``, ``cord/closing_1``)."""

    kind: ClassVar[str] = "publisher"
    prefix: str = ""

    def observables(self) -> list[Observable]:
        """The typed outputs, in log order."""
        return []

    def before_sample(self, engine: Any) -> None:
        """Called once per output period before the observables are read (a once-a-sample update)."""

    def topology(self) -> dict:
        """What the log's topology attachment records of this publisher (shapes, masses, names)."""
        return {}

    @property
    def anchored(self) -> bool:
        """True if it holds something fixed in the world (a fixed target, a fixed chaser, pinned nodes):
        the system's momentum is then not conserved."""
        return False

    @property
    def key(self) -> str:
        return f"{self.kind}/{self.prefix.rstrip('/_')}" if self.prefix else self.kind

    def overrides(self, hook: str) -> bool:
        """True if this object's class implements ``hook`` itself (a hook left as the base's no-op is skipped)."""
        base = next(c for c in reversed(type(self).__mro__) if hook in vars(c))
        return getattr(type(self), hook) is not vars(base)[hook]
