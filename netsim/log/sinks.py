"""Output sinks: the runner hands every output sample to each sink (MCAP file, memory, ...)."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import numpy as np


@dataclass
class Sample:
    """One output sample. Shapes: N nodes, K threads.

    Attributes:
        t: simulated time [s].
        positions: [N, 3] [m]. velocities: [N, 3] [m/s]. tensions: [K] [N].
        scalars: name -> value, names from netsim.log.schemas.SCALAR_FIELDS (units in the names).
    """

    t: float
    positions: np.ndarray
    velocities: np.ndarray
    tensions: np.ndarray
    scalars: dict[str, float]
    extra: dict = field(default_factory=dict)  # tether_scalars, tether_shape [P, 3], chaser_pose [7]


@dataclass
class RunHeader:
    """What a log needs to be self-contained (written before the first sample)."""

    config_yaml: str
    scene_xml: str
    topology: dict  # masses, links, rest lengths, ... (see netsim.log.mcap_sink.topology_record)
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

    def arrays(self) -> dict[str, np.ndarray]:
        """t [T], pos [T,N,3], vel [T,N,3], tension [T,K] and one [T] array per scalar."""
        out = {
            "t": np.array([s.t for s in self.samples]),
            "pos": np.array([s.positions for s in self.samples]),
            "vel": np.array([s.velocities for s in self.samples]),
            "tension": np.array([s.tensions for s in self.samples]),
        }
        for name in self.samples[0].scalars if self.samples else ():
            out[name] = np.array([s.scalars[name] for s in self.samples])
        return out
