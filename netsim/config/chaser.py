"""The chaser spacecraft and its propulsion (docs/models/chaser_tether_winch.md)."""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field, model_validator

from netsim.config.base import ConfigModel


def check_phases_in_order(schedule) -> None:
    """A schedule (winch or propulsion) starts at 0 and runs in increasing time order, or a one-line error."""
    starts = [p.start for p in schedule]
    if not starts or starts[0] != 0.0 or any(b <= a for a, b in zip(starts, starts[1:])):
        raise ValueError("schedule: phases must start at 0 and be in increasing time order")


class ThrustPhase(ConfigModel):
    """One window of the chaser's propulsion schedule: from ``start`` on, the thrusters run in ``mode``."""

    start: float = Field(0.0, ge=0, description="start of this phase [s]")
    mode: Literal["free", "station_keeping", "burn"] = Field(
        ...,
        description="free: thrusters off; station_keeping: hold the position the phase starts at (and the "
        "attitude); burn: thrust along 'direction' (attitude held)",
    )
    thrust: float = Field(0.0, ge=0, description="mode 'burn': the thrust [N] (capped by max_thrust per axis)")
    direction: tuple[float, float, float] = Field(
        (0.0, 0.0, 1.0), description="mode 'burn': thrust direction, scene frame [unit]"
    )
    ramp: float = Field(0.0, ge=0, description="mode 'burn': time to ramp the thrust up from 0 [s]")


class PropulsionConfig(ConfigModel):
    """The chaser's thrusters and attitude control (netsim/components/propulsion.py): off by default (the
    chaser flies free during deployment and capture, as in the source)."""

    enabled: bool = Field(False, description="fly the chaser with thrusters (and hold its attitude)")
    schedule: tuple[ThrustPhase, ...] = Field(
        (ThrustPhase(mode="station_keeping"),), description="the propulsion phases, from t = 0 in time order"
    )
    max_thrust: float = Field(20.0, gt=0, description="thrust of one axis' thruster pair [N]")
    min_impulse_bit: float = Field(
        0.02,
        ge=0,
        description="smallest impulse a thruster gives [N s]: a command below it fires nothing in that control period",
    )
    control_period: float = Field(
        0.1, gt=0, description="the thrusters' pulse-width-modulation period [s] (a whole number of steps)"
    )
    isp: float = Field(220.0, gt=0, description="specific impulse [s] (the propellant used: impulse / (Isp g0))")
    station_frequency: float = Field(
        0.05,
        gt=0,
        description="station keeping's natural frequency [rad/s] (critically damped PD on the chaser's own mass)",
    )
    attitude_frequency: float = Field(
        0.5,
        gt=0,
        description="attitude hold's natural frequency [rad/s] (critically damped PD on the chaser's inertia)",
    )
    max_torque: float = Field(1.0, gt=0, description="reaction wheels' torque limit per axis [N m]")

    @model_validator(mode="after")
    def _schedule_in_order(self) -> PropulsionConfig:
        check_phases_in_order(self.schedule)
        for p in self.schedule:
            if p.mode == "burn" and abs(float(np.linalg.norm(p.direction)) - 1.0) > 1e-9:
                raise ValueError(f"schedule: the burn at {p.start:g} s has a direction that is not a unit vector")
        return self


class ChaserConfig(ConfigModel):
    """The chaser spacecraft (docs/models/chaser_tether_winch.md#chaser): a free-floating cube above the stowed net."""

    side: float = Field(1.5, gt=0, description="L_ch, cube side [m]")
    mass: float = Field(1600.0, gt=0, description="m_ch [kg]")
    standoff: float = Field(0.1, ge=0, description="d_ch, distance from the chaser's bottom face to the stowed net [m]")
    velocity: tuple[float, float, float] = Field((0.0, 0.0, 0.0), description="initial velocity [m/s]")
    fixed: bool = Field(False, description="fix the chaser in the inertial frame (a test stand, cable benchmarks)")
    propulsion: PropulsionConfig = Field(default_factory=PropulsionConfig)
