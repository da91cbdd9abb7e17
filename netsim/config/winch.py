"""The winch, its named controls and laws, and the main tether (docs/models/chaser_tether_winch.md)."""

from __future__ import annotations

from functools import cache
from pathlib import Path
from typing import Literal

import yaml
from pydantic import Field, field_validator, model_validator

from netsim.config.base import ConfigError, ConfigModel
from netsim.config.chaser import check_phases_in_order


class WinchPhase(ConfigModel):
    """One window of the winch schedule: from ``start`` on, the winch runs in ``mode``."""

    start: float = Field(0.0, ge=0, description="start of this phase [s]")
    mode: Literal["free", "locked", "rate", "pd"] = Field(..., description="winch mode in this phase")
    rate: float = Field(0.0, description="dL_t/dt for mode 'rate': > 0 pays out, < 0 reels in [m/s]")


class WinchConfig(ConfigModel):
    """The winch on the chaser (docs/models/chaser_tether_winch.md#chaser): a slider whose position is the paid-out length L_t, with
    the drum's inertia, a brake and a force-limited velocity servo (netsim/components/winch.py)."""

    control: Literal["custom", "D1", "D2", "D3", "D4", "D5", "D6", "C1", "C2", "C3", "C4", "C5", "C6"] = Field(
        "custom",
        description="a named deployment (D1-D6) or capture (C1-C6) control of docs/models/chaser_tether_winch.md#chaser (sets the "
        "schedule), or 'custom'",
    )
    switch_time: float = Field(17.0, ge=0, description="t_w, when the named controls D2-D5 leave free spooling [s]")
    schedule: tuple[WinchPhase, ...] = Field(
        (WinchPhase(start=0.0, mode="free"),), description="phases in time order (used when control is 'custom')"
    )
    brake_force: float = Field(
        0.0,
        ge=0,
        description="dry friction of a free-spooling winch: it pays out only while the line tension exceeds this [N]",
    )
    motor_force_limit: float = Field(
        2000.0,
        gt=0,
        description="largest force the winch motor exerts on the line in modes locked, rate and pd; "
        "beyond it the drum slips [N]",
    )
    servo_stiffness: float = Field(
        1e6,
        gt=0,
        description="stiffness of the winch's velocity servo (locked, rate, pd) about its integrated "
        "reference; critically damped on the drum's inertia [N/m]",
    )
    spool: Literal["static", "split", "drum"] = Field(
        "static",
        description="where the stored cable is and how it enters the line (netsim/tether/spool.py): 'static', "
        "the source's model, a non-rotating spool (the line sees the drum's own inertia m_w / 2 and picks the "
        "cable up, a force rho_l v^2 against pay-out with half its power lost); 'split', the same drum, but a "
        "released piece is split off the line at the port and keeps the line's speed, bringing its kinetic "
        "energy rho_l v^3 / 2 with it (booked as the release transfer); or 'drum', the cable wound on the "
        "turning drum (its inertia and radius grow with the layers)",
    )
    radius: float = Field(
        0.05,
        gt=0,
        description="r_w, drum (core) radius [m]; the drum's own inertia seen by the "
        "line is I_w / r_w^2 = m_w / 2 (solid cylinder)",
    )
    height: float = Field(0.02, gt=0, description="h_w, drum height [m]: with spool 'drum', the width of the windings")
    cable_packing: float = Field(
        0.785398,
        gt=0,
        le=1,
        description="spool 'drum': fraction of the winding volume the cable fills (pi/4: "
        "round cable in square layers) [-]",
    )
    mass: float = Field(
        0.1,
        gt=0,
        description="m_w, drum mass [kg] (carried by the chaser; its spin inertia is the winch slider's armature)",
    )
    pd_quantity: Literal["tether_tension", "net_distance", "cord_perimeter"] = Field(
        "tether_tension",
        description="measured quantity of mode 'pd': winch tension [N], chaser-net distance [m], "
        "or the closing cords' mean length along the mouth [m] (tether-actuated closure, docs/models/closing.md#cords-and-rings)",
    )
    pd_setpoint: float = Field(0.0, description="set point of mode 'pd' [N or m]")
    pd_kp: float = Field(0.0, description="rate per unit error of mode 'pd' [m/s per N or 1/s]")
    pd_kd: float = Field(0.0, description="rate per unit error rate of mode 'pd' [m per N or -]")
    max_rate: float = Field(10.0, gt=0, description="largest |dL_t/dt| the winch can run [m/s]")
    tension_limit: float | None = Field(
        None, gt=0, description="lock the winch while any tether tension exceeds this (mode 'pd') [N]"
    )
    tension_lock: Literal["relay", "take_up"] = Field(
        "relay",
        description="how mode 'pd' applies tension_limit each step: 'relay' locks the winch for a step "
        "whenever the last step's tension exceeded the limit (the source's law read per step); 'take_up' does the "
        "same and, reeling in closing cords, reels per step no more than takes each cord to the limit (the relay's "
        "continuous-time sliding mode, without its step-rate chatter; a tether line: as 'relay')",
    )

    @field_validator("control")
    @classmethod
    def _control_is_shipped(cls, v: str) -> str:
        if v != "custom" and v not in named_winch_controls():
            raise ValueError(f"{v}: not in configs/data/winch_controls.yaml")
        return v

    @model_validator(mode="after")
    def _schedule_in_order(self) -> WinchConfig:
        check_phases_in_order(self.schedule)
        return self

    def law(self) -> WinchLaw:
        """The control law of modes 'rate' and 'pd' (a resumed run's ``takeover.winch`` replaces it)."""
        return WinchLaw(**{k: getattr(self, k) for k in WinchLaw.model_fields})

    def phases(self) -> tuple[WinchPhase, ...]:
        """The schedule in force: the named control's (docs/models/chaser_tether_winch.md#chaser; configs/data/winch_controls.yaml, with
        "t_w" the switch time) or the custom one."""
        if self.control == "custom":
            return self.schedule
        return tuple(
            WinchPhase(**{**p, "start": self.switch_time if p["start"] == "t_w" else float(p["start"])})
            for p in named_winch_controls()[self.control]
        )


class WinchLaw(ConfigModel):
    """The winch's control law in modes 'rate' and 'pd': the winch section's pd_*, max_rate and tension_*
    fields (their descriptions there), one value a run carries and a take-over replaces."""

    pd_quantity: Literal["tether_tension", "net_distance", "cord_perimeter"] = "tether_tension"
    pd_setpoint: float = 0.0
    pd_kp: float = 0.0
    pd_kd: float = 0.0
    max_rate: float = Field(10.0, gt=0)
    tension_limit: float | None = Field(None, gt=0)
    tension_lock: Literal["relay", "take_up"] = "relay"


class WinchTakeover(WinchLaw):
    """A new winch controller from the take-over on (a resumed run's own law: the captured run's closing PD
    is a closing law, not a towing one). ``mode`` from the take-over on, then the ``later`` phases at the run's
    own times (a tow locks the line at the burn's cut-off); the law's fields (WinchLaw) have the winch
    section's meaning, and those left out take that section's defaults, not the captured run's."""

    mode: Literal["free", "locked", "rate", "pd"] = Field(..., description="the winch's mode from the take-over on")
    rate: float = Field(0.0, description="mode 'rate': dL_t/dt, > 0 pays out [m/s]")
    later: tuple[WinchPhase, ...] = Field(
        (),
        description="phases after the take-over's mode, at the run's times, in increasing order [{start, mode, rate}]",
    )

    @model_validator(mode="after")
    def _later_in_order(self) -> WinchTakeover:
        starts = [p.start for p in self.later]
        if any(b <= a for a, b in zip(starts, starts[1:])):
            raise ValueError("later: phases must be in increasing time order")
        return self

    def law(self) -> WinchLaw:
        return WinchLaw(**{k: getattr(self, k) for k in WinchLaw.model_fields})


def _data_file(name: str) -> Path:
    """A data file shipped beside the configs (configs/data in a checkout, netsim/_data in a wheel)."""
    pkg = Path(__file__).resolve().parents[1]  # the netsim package
    for candidate in (pkg.parent / "configs" / "data" / name, pkg / "_data" / name):
        if candidate.is_file():
            return candidate
    raise ConfigError(f"{name}: the shipped data file is not installed")


@cache
def named_winch_controls() -> dict:
    """The named deployment (D1-D6) and capture (C1-C6) controls of docs/models/chaser_tether_winch.md#chaser, read once."""
    return yaml.safe_load(_data_file("winch_controls.yaml").read_text())


class TetherConfig(ConfigModel):
    """Main tether from the chaser's winch to a net node (docs/models/chaser_tether_winch.md#chaser): a chain of beads joined by
    tension-only segments, paid out from the winch bead by bead (netsim/tether)."""

    enabled: bool = Field(False, description="model the chaser, tether and winch")
    radius: float = Field(2e-3, gt=0, description="r_t [m]")
    density: float = Field(1390.0, gt=0, description="rho_t [kg/m^3]")
    young_modulus: float = Field(70e9, gt=0, description="E_t [Pa]")
    tensile_strength: float = Field(
        3.4e9,
        gt=0,
        description="the tether's tensile strength [Pa]: the breaking load is strength x pi r^2 (netsim.laws.strength). "
        "The source gives none; netsim's default is a para-aramid fibre's (Technora, whose 70 GPa and 1390 "
        "kg/m^3 are the published inputs); a knot or splice weakens a line, which the towing assessment's "
        "strength factor (capture.tow_strength_factor) covers",
    )
    axial_damping_ratio: float = Field(0.5, ge=0, description="damping ratio of one segment's axial mode [-]")
    bending: bool = Field(True, description="bending stiffness EI = E pi r^4/4 between segments")
    bending_damping_ratio: float = Field(
        0.014,
        ge=0,
        description="xi_b, the tether's bending damping ratio (the source's S3 value): the joints' dampers have "
        "beta = 2 xi_b / omega_b, omega_b one cantilevered segment's first mode, so each small planar mode of "
        "frequency omega is damped at beta omega / 2 (netsim.slender.chain_bending) [-]",
    )
    segment_length: float = Field(0.5, gt=0, description="length of one paid-out segment [m]")
    max_length: float = Field(60.0, ge=0, description="tether on the drum: deployable length [m] (0: a massless cord)")
    attach_node: int | None = Field(
        None, ge=1, description="thesis number of the net node it is tied to; default the central knot"
    )
