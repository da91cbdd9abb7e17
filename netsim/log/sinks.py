"""Output sinks: the runner hands every output sample to each sink (MCAP file, memory, ...)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np


@dataclass
class Sample:
    """One output sample: every publisher's observables (netsim.observe).

    Attributes:
        t: simulated time [s].
        values: component key (``net``, ``winch``, ``cord/closing_1``, ``system``) -> observable name
            -> value, as the components declared them.
    """

    t: float
    values: dict[str, dict[str, Any]]

    @property
    def positions(self) -> np.ndarray:
        """[N, 3] node positions [m]."""
        return self.values["net"]["nodes"][:, :3]

    @property
    def velocities(self) -> np.ndarray:
        """[N, 3] node velocities [m/s]."""
        return self.values["net"]["nodes"][:, 3:]

    @property
    def tensions(self) -> np.ndarray:
        """[K] thread tensions [N]."""
        return self.values["net"]["tension_N"]

    def of(self, key: str) -> dict[str, Any]:
        """The observables of component ``key`` ({} if the scene has none)."""
        return self.values.get(key, {})


@dataclass
class RunHeader:
    """What a log needs to be self-contained (written before the first sample)."""

    config_yaml: str
    scene_xml: str
    topology: dict  # {"layout": 2, "parts": {key: record}} (netsim.sim.runner.parts_record)
    metadata: dict[str, str]


class Sink(Protocol):
    def begin(self, header: RunHeader) -> None: ...

    def write(self, sample: Sample) -> None: ...

    def end(self, status: dict[str, str]) -> None: ...


@dataclass
class MemorySink:
    """Keeps every sample in memory (tests, verification cases)."""

    samples: list[Sample] = field(default_factory=list)
    header: RunHeader | None = None
    status: dict[str, str] = field(default_factory=dict)

    def begin(self, header: RunHeader) -> None:
        self.header = header

    def write(self, sample: Sample) -> None:
        self.samples.append(sample)

    def end(self, status: dict[str, str]) -> None:
        self.status = dict(status)

    def series(self, key: str, name: str) -> np.ndarray:
        """[T, ...] one observable of component ``key`` over the samples."""
        return np.array([s.values[key][name] for s in self.samples])

    def arrays(self) -> dict[str, np.ndarray]:
        """t [T], pos [T,N,3], vel [T,N,3], tension [T,K] and one [T] array per scalar of the net and
        of the system's books (``system_<name>``)."""
        out = {
            "t": np.array([s.t for s in self.samples]),
            "pos": np.array([s.positions for s in self.samples]),
            "vel": np.array([s.velocities for s in self.samples]),
            "tension": np.array([s.tensions for s in self.samples]),
        }
        if self.samples:
            for key, prefix in (("net", ""), ("system", "system_")):
                for name, value in self.samples[0].of(key).items():
                    if np.ndim(value) == 0:
                        out[prefix + name] = self.series(key, name)
        return out
