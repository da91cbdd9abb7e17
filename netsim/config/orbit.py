"""After the capture: the orbit field and the takeover of a resumed state (docs/models/orbit.md)."""

from __future__ import annotations

import numpy as np
from pydantic import Field, model_validator

from netsim.config.base import ConfigModel
from netsim.config.winch import WinchTakeover


class OrbitConfig(ConfigModel):
    """Relative motion in a circular reference orbit (netsim.laws.orbit): off by default (deployment and
    capture last minutes; the source neglects the orbit there)."""

    enabled: bool = Field(
        False,
        description="apply the Clohessy-Wiltshire terms (tidal, out-of-plane, Coriolis) "
        "to every body and the gravity-gradient torque to rigid bodies; the scene frame is then the "
        "orbit's LVLH frame, its origin on the reference orbit",
    )
    altitude: float = Field(
        800e3,
        gt=0,
        description="altitude of the circular reference orbit [m] (gives the mean "
        "motion with the Earth's GM and equatorial radius)",
    )
    mean_motion: float | None = Field(None, gt=0, description="n [rad/s], instead of the altitude")
    radial_axis: tuple[float, float, float] = Field(
        (0.0, 0.0, 1.0), description="the radial (outward, away from the Earth) direction in the scene frame [unit]"
    )
    normal_axis: tuple[float, float, float] = Field(
        (0.0, 1.0, 0.0),
        description="the orbit normal (along the orbital angular momentum) in the scene frame "
        "[unit]; along-track is normal x radial",
    )

    @model_validator(mode="after")
    def _axes_orthonormal(self) -> OrbitConfig:
        r, h = np.asarray(self.radial_axis, float), np.asarray(self.normal_axis, float)
        for name, a in (("radial_axis", r), ("normal_axis", h)):
            if abs(np.linalg.norm(a) - 1.0) > 1e-9:
                raise ValueError(f"{name}: {list(a)} is not a unit vector")
        if abs(r @ h) > 1e-9:
            raise ValueError("radial_axis and normal_axis must be perpendicular")
        return self

    def resolved_mean_motion(self) -> float:
        """n [rad/s]: ``mean_motion``, or that of the circular orbit at ``altitude``."""
        from netsim.laws.orbit import mean_motion

        return float(self.mean_motion) if self.mean_motion is not None else mean_motion(self.altitude)


class TakeoverConfig(ConfigModel):
    """Edits a resumed run (``netsim run CONFIG --from ...``) makes to the state it takes over, before its
    first step; refused on a run that starts at t = 0."""

    target_angular_velocity_body_deg_s: tuple[float, float, float] | None = Field(
        None,
        description="set the target's angular velocity, in its body frame, about its centre of mass "
        "(its CoM velocity kept; the net is not moved) [deg/s]",
    )

    winch: WinchTakeover | None = Field(
        None,
        description="replace the chaser winch's controller from the take-over on (a mode, then the later "
        "phases at the run's times); none: the captured run's controller goes on",
    )

    @property
    def edits_state(self) -> bool:
        return self.target_angular_velocity_body_deg_s is not None or self.winch is not None
