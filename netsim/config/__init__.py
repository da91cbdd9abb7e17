"""Scenario configuration: YAML -> validated, typed, frozen models with SI units.

Every field carries its unit in its description; ``netsim config-reference`` prints them all
(netsim.config_io.config_reference). Reading files, overrides and variants is netsim.config_io; errors
are reported as one line ``file:line: a.b.c: reason`` (:class:`ConfigError`), never as a traceback.
"""

from __future__ import annotations

import math
from typing import Any, Literal

from pydantic import Field, model_validator

from netsim.config.base import ConfigError, ConfigModel
from netsim.config.chaser import ChaserConfig, PropulsionConfig, ThrustPhase, check_phases_in_order
from netsim.config.closing import ClosingConfig
from netsim.config.net import EjectionConfig, NetConfig, PerturbationConfig
from netsim.config.orbit import OrbitConfig, TakeoverConfig
from netsim.config.sim import DivergenceConfig, OutputConfig, ReferenceConfig, SimConfig
from netsim.config.target import CaptureConfig, ContactConfig, DecompositionConfig, TargetConfig
from netsim.config.winch import TetherConfig, WinchConfig, WinchLaw, WinchPhase, WinchTakeover, named_winch_controls


class Config(ConfigModel):
    """A netsim scenario."""

    name: str = Field("run", min_length=1, description="scenario name, recorded in the log")
    description: str = Field("", description="free text")
    engine: Literal["mujoco", "reference"] = Field(
        "mujoco", description="physics engine: 'mujoco', or 'reference' (independent adaptive RK integrator)"
    )
    net: NetConfig = Field(default_factory=NetConfig)
    ejection: EjectionConfig = Field(default_factory=EjectionConfig)
    sim: SimConfig = Field(default_factory=SimConfig)
    chaser: ChaserConfig = Field(default_factory=ChaserConfig)
    tether: TetherConfig = Field(default_factory=TetherConfig)
    winch: WinchConfig = Field(default_factory=WinchConfig)
    target: TargetConfig = Field(default_factory=TargetConfig)
    contact: ContactConfig = Field(default_factory=ContactConfig)
    closing: ClosingConfig = Field(default_factory=ClosingConfig)
    capture: CaptureConfig = Field(default_factory=CaptureConfig)
    reference: ReferenceConfig = Field(default_factory=ReferenceConfig)
    orbit: OrbitConfig = Field(default_factory=OrbitConfig)
    takeover: TakeoverConfig = Field(default_factory=TakeoverConfig)
    output: OutputConfig = Field(default_factory=OutputConfig)
    variants: dict[str, dict[str, Any]] = Field(
        default_factory=dict,
        description="named sets of overrides {dotted.key: value} that --variant NAME applies "
        "(scenario cases, controls, robustness perturbations)",
    )
    variant: str = Field("", description="the variants applied to this config, '+'-joined (set by --variant)")

    @model_validator(mode="after")
    def _output_period_is_whole_steps(self) -> Config:
        ratio = self.output.period / self.sim.timestep
        if ratio < 1 - 1e-9 or abs(ratio - round(ratio)) > 1e-6 * ratio:
            raise ValueError(
                f"output.period ({self.output.period:g} s) must be a whole multiple of sim.timestep "
                f"({self.sim.timestep:g} s)"
            )
        return self

    @model_validator(mode="after")
    def _skin_reach_needs_the_implicit_skin(self) -> Config:
        if self.contact.skin_reach_speed > 0 and self.contact.skin_law != "implicit":
            raise ValueError(
                "contact.skin_reach_speed: a contact found before it touches needs the implicit skin law "
                "(contact.skin_law: implicit); the resolved law's row would push across the margin"
            )
        return self

    @model_validator(mode="after")
    def _orbit_replaces_gravity(self) -> Config:
        if self.orbit.enabled and any(self.sim.gravity):
            raise ValueError("orbit.enabled: the orbit's field replaces uniform gravity; set sim.gravity to [0, 0, 0]")
        if self.orbit.enabled and self.engine != "mujoco":
            raise ValueError("orbit.enabled: only the MuJoCo engine applies the orbit's terms")
        return self

    @model_validator(mode="after")
    def _hook_interval_divides_output(self) -> Config:
        hi = self.reference.hook_interval
        if hi is not None:
            ratio = self.output.period / hi
            if ratio < 1 - 1e-9 or abs(ratio - round(ratio)) > 1e-6 * ratio:
                raise ValueError(
                    f"output.period ({self.output.period:g} s) must be a whole multiple of "
                    f"reference.hook_interval ({hi:g} s)"
                )
        return self

    @property
    def steps_per_output(self) -> int:
        return int(round(self.output.period / self.sim.timestep))

    @property
    def n_outputs(self) -> int:
        """Number of output intervals in the run (the log holds n_outputs + 1 samples, t = 0 included)."""
        return int(math.floor(self.sim.duration / self.output.period + 1e-9))


__all__ = [
    "CaptureConfig",
    "ChaserConfig",
    "ClosingConfig",
    "Config",
    "ConfigError",
    "ConfigModel",
    "ContactConfig",
    "DecompositionConfig",
    "DivergenceConfig",
    "EjectionConfig",
    "NetConfig",
    "OrbitConfig",
    "OutputConfig",
    "PerturbationConfig",
    "PropulsionConfig",
    "ReferenceConfig",
    "SimConfig",
    "TakeoverConfig",
    "TargetConfig",
    "TetherConfig",
    "ThrustPhase",
    "WinchConfig",
    "WinchLaw",
    "WinchPhase",
    "WinchTakeover",
    "check_phases_in_order",
    "named_winch_controls",
]
