"""Scenario configuration: YAML -> validated, typed, frozen models with SI units.

Every field carries its unit in its description; ``netsim config-reference`` prints them all
(netsim.config_io.config_reference). Reading files, overrides and variants is netsim.config_io; errors
are reported as one line ``file:line: a.b.c: reason`` (:class:`ConfigError`), never as a traceback.
"""

from __future__ import annotations

import math
from functools import cache
from pathlib import Path
from typing import Any, Literal

import numpy as np
import yaml
from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator


class ConfigError(Exception):
    """A configuration problem, already formatted as one line naming the file, field and reason."""


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, validate_default=True)


class NetConfig(_Model):
    """Square net of docs/models/net.md#topology (lumped masses at the knots)."""

    nodes_per_side: int = Field(6, ge=2, le=201, description="Ns, knots per side of the net proper [-]")
    mesh_length: float = Field(1.0, gt=0, description="l0, unstretched length of an inner thread [m]")
    thread_radius: float = Field(1e-3, gt=0, description="r_net, radius of an inner thread [m]")
    corner_thread_length: float | None = Field(
        None, gt=0, description="l_CT0, unstretched corner-thread length [m]; default sqrt(2)*mesh_length"
    )
    corner_thread_radius: float = Field(2e-3, gt=0, description="r_CT, corner-thread radius [m]")
    corner_mass: float = Field(0.5, ge=0, description="m_CM, mass of each corner bullet (without thread) [kg]")
    knot_length: float = Field(0.0, ge=0, description="l_knot, thread length lumped into each knot's mass [m]")
    density: float = Field(1390.0, gt=0, description="rho_net, thread material density [kg/m^3]")
    young_modulus: float = Field(70e9, gt=0, description="E_net, thread Young's modulus [Pa]")
    tensile_strength: float = Field(
        3.4e9,
        gt=0,
        description="the threads' tensile strength [Pa]: the breaking load is strength x pi r^2 (netsim.laws.strength). "
        "The source gives none; netsim's default is a para-aramid fibre's (Technora, whose 70 GPa and 1390 "
        "kg/m^3 are the published inputs); a knot or splice weakens a line, which the towing assessment's "
        "strength factor (capture.tow_strength_factor) covers",
    )
    axial_damping_ratio: float = Field(0.106, ge=0, description="xi_a, axial damping ratio of the threads [-]")
    damping_frequency: float | None = Field(
        None,
        gt=0,
        description="omega_n1 in c = 2 xi_a k / omega_n1 [rad/s]; default: the lowest non-rigid natural "
        "frequency of the flat taut net (docs/models/net.md#thread-tension), computed",
    )
    corner_mass_density: float = Field(2700.0, gt=0, description="rho_CM, corner-mass density (sphere radius) [kg/m^3]")
    bending: Literal["none", "solid_rod", "independent_fibres", "given"] = Field(
        "none",
        description="the threads' bending stiffness (docs/models/bending.md#augmented-model, the augmented model; netsim/slender/beam.py): "
        "'none', the standard model (axial only); 'solid_rod' EI = E_f pi r^4 / 4; 'independent_fibres' "
        "EI = beta E_f pi r^2 r_f^2 / 4; 'given' EI = net.bending_rigidity. EA stays E_net pi r^2 in every case",
    )
    fibre_modulus: float = Field(73e9, gt=0, description="E_f, the braid's fibre modulus (Technora) [Pa]")
    fibre_radius: float = Field(
        6e-6, gt=0, description="r_f, one fibre's radius, bending 'independent_fibres' (a 12 um aramid filament) [m]"
    )
    packing: float = Field(
        0.3425,
        gt=0,
        le=1,
        description="beta, the braid's packing, bending 'independent_fibres' "
        "(0.3425 matches the measured Technora braid's EA to the limit, docs/models/bending.md#augmented-model) [-]",
    )
    bending_rigidity: float = Field(
        1.34e-6,
        gt=0,
        description="EI of an inner thread, bending 'given' (default: "
        "the measured Technora braid); a corner thread's is (r_CT / r_net)^2 times it, "
        "as a braid's EI grows with its fibre count [N m^2]",
    )
    bending_damping_ratio: float = Field(
        0.014,
        ge=0,
        description="xi_b, the threads' bending damping ratio: "
        "c = 2 xi_b k / omega_b, omega_b a cantilevered thread's first mode [-]",
    )
    corner_thread_bending: bool = Field(
        True,
        description="the corner threads bend too (with their own section; the "
        "spec is silent): the corner masses then carry a rotor as the knots do",
    )
    bending_fade_ratio: float = Field(
        0.2,
        ge=0,
        lt=1,
        description="l_f / l0: a thread whose knots come closer than l_f is folded, and its bending "
        "energy fades as (l / l_f)^2 (netsim/slender/beam.py; 0: no fade) [-]",
    )
    thread_contact: Literal["knots", "skin"] = Field(
        "knots",
        description="what of the net meets a mesh target: 'knots' (the lumped net: the knots' spheres, "
        "so threads pass through parts thinner than the mesh) or 'skin', the threads too: a 1D flex over the knots "
        "as a collision skin of the threads' radius, its contact forces shared by each thread's two knots "
        "(docs/notes/cable_net.md; no mass or dofs added) [-]",
    )
    thread_self_contact: bool = Field(
        False,
        description="with net.thread_contact 'skin': the threads' skin also meets itself (thread-thread "
        "contact, frictional, with the skin's contact law; its cost: docs/notes/cable_net.md) [-]",
    )
    model: Literal["lumped", "cable"] = Field(
        "lumped",
        description="'lumped' (docs/models/net.md#topology: each thread's mass at its two knots) or 'cable' (docs/models/cable_net.md#cable-model: "
        "each thread a chain of net.cable_sections sections with its mass along it, placed by net.cable_mass; "
        "netsim/net/cable.py) [-]",
    )
    cable_sections: int = Field(4, ge=2, le=64, description="sections per thread of the 'cable' net [-]")
    cable_mass: Literal["lumped_chain", "source"] = Field(
        "lumped_chain",
        description="where a 'cable' net's thread mass goes: 'source' (docs/models/cable_net.md#cable-model: the knots keep only "
        "m_knot and m_CM, the section points carry the threads; a knot's axial mode then needs steps of ~1e-5 s) or "
        "'lumped_chain' (each section's mass at its two ends, as the lumped net and the tether's beads do; runs at "
        "5e-4 s with 4 sections) [-]",
    )
    rotor_inertia: Literal["threads", "knot"] = Field(
        "threads",
        description="a bending knot's spin inertia (the spec is silent): 'threads', the knot sphere's "
        "plus its threads' rotary inertia, mu l0^3 / 78 per thread end (the beam's HRZ-lumped mass matrix); "
        "'knot', the sphere's 2 m r^2 / 5 alone (a rotor mode ~100x stiffer: steps below 1e-6 s)",
    )

    @model_validator(mode="after")
    def _cable_sections_do_not_bend_yet(self) -> NetConfig:
        if self.thread_self_contact and self.thread_contact != "skin":
            raise ValueError(
                "net.thread_self_contact needs net.thread_contact = 'skin': thread-thread contact is "
                "the threads' skin meeting itself"
            )
        if self.model == "cable" and self.cable_mass == "source" and self.knot_length <= 0:
            raise ValueError(
                "net.cable_mass = 'source' needs net.knot_length > 0: its knots carry only their own "
                "mass rho pi r^2 l_knot (docs/models/cable_net.md#cable-model), and a massless knot has no dynamics"
            )
        return self

    @property
    def corner_thread_length_m(self) -> float:
        return self.corner_thread_length if self.corner_thread_length is not None else math.sqrt(2) * self.mesh_length


class PerturbationConfig(_Model):
    """Robustness perturbations of the ejection (docs/models/net.md#stowed-state-and-ejection)."""

    failed_corner: int | None = Field(None, ge=1, le=4, description="corner mass 1..4 that fails, or none [-]")
    failed_corner_speed_factor: float = Field(
        0.5, ge=0, le=1, description="speed of the failed corner mass as a fraction of v_e: 0.5 partial, 0 total [-]"
    )
    net_offset: tuple[float, float, float] = Field(
        (0.0, 0.0, 0.0), description="rigid offset of the whole stowed net (x, y, z) [m]"
    )
    corner_speed_factors: tuple[float, float, float, float] = Field(
        (1.0, 1.0, 1.0, 1.0),
        description="each corner mass's ejection speed as a multiple of v_e (corners 1..4), "
        "e.g. a Monte-Carlo jitter; a failed corner's factor multiplies it [-]",
    )

    @field_validator("corner_speed_factors")
    @classmethod
    def _non_negative_factors(cls, v):
        if any(f < 0 for f in v):
            raise ValueError(f"every factor must be >= 0, got {list(v)}")
        return v


class EjectionConfig(_Model):
    """Stowed state and ejection velocities (docs/models/net.md#stowed-state-and-ejection)."""

    stowing_ratio: float = Field(0.25, gt=0, le=1, description="alpha_net, stowed pitch / mesh length [-]")
    corner_speed: float = Field(2.5, ge=0, description="v_e, corner-mass ejection speed [m/s]")
    shooting_angle_deg: float = Field(
        36.87, ge=0, lt=90, description="theta, angle between a corner mass's velocity and -z [deg]"
    )
    net_speed: float = Field(0.0, ge=0, description="v_e,net, ejection speed of the net-proper knots along -z [m/s]")
    perturbation: PerturbationConfig = Field(default_factory=PerturbationConfig)


class DivergenceConfig(_Model):
    """When a run counts as diverged (it then stops, keeps its log and reports why)."""

    max_speed: float = Field(1e3, gt=0, description="any node faster than this [m/s] is divergence")
    max_strain: float = Field(0.5, gt=0, description="any thread stretched beyond this fraction of its rest length [-]")


class SimConfig(_Model):
    """Integration settings of the MuJoCo engine."""

    duration: float = Field(6.0, gt=0, description="simulated time t_f [s]")
    timestep: float = Field(5e-5, gt=0, le=0.1, description="physics step h [s]")
    thread_law: Literal["implicit", "predictive", "explicit"] = Field(
        "implicit",
        description="how tendon limits realise the Kelvin-Voigt thread: 'implicit' (backward-Euler spring, "
        "stable at large h), 'predictive' (implicit, and threads going taut within a step act in that step) "
        "or 'explicit' (exact force law, needs omega*h < ~0.6); see netsim/laws/tendon_limit.py",
    )
    thread_reach_speed: float = Field(
        0.0,
        ge=0,
        description="predictive law only: v_r [m/s]; a slack thread that a change of its rate by up "
        "to v_r within the step would carry taut, x + h (v + v_r) > 0, also gets its implicit row in the step, so a "
        "contact's or a cord's impulse within the step that carries it taut meets its spring in the same solve "
        "(0: only threads the start-of-step velocity carries taut; netsim/laws/tendon_limit.py, 'Reach')",
    )
    thread_retries: int = Field(
        0,
        ge=0,
        le=10,
        description="predictive law only: a step that ends with a thread stretched that started "
        "it slack without a row is taken again from the same state with that row, up to this many times (0: off; "
        "netsim/laws/tendon_limit.py, 'Retry')",
    )
    thread_retry_energy: float = Field(
        0.0,
        ge=0,
        description="with thread_retries: the step stands if the springs of the threads it carried taut "
        "without a row hold no more than this, sum of K x^2 / 2 [J] (0: any miss beyond 1 µm is taken again)",
    )
    thread_turning_stretch: bool = Field(
        False,
        description="predictive law only: add a turning chord's lengthening within the step, h^2 |w_perp|^2 "
        "/ (2 l), to the stretch each thread row is built for (MuJoCo's row is the length linearised at the step's "
        "start; a taut chord that turns ends every step longer than its row assumed, which pumps energy into short, "
        "fast-turning threads such as the cable net's sections; netsim/laws/tendon_limit.py, 'Turning')",
    )
    integrator: Literal["euler", "implicitfast"] = Field("euler", description="MuJoCo integrator")
    solver: Literal["cg", "newton", "pgs"] = Field(
        "newton",
        description="MuJoCo constraint solver (defaults from docs/notes/solver_study.md: newton converges in "
        "~2 iterations at 1e-3 s; see the configs for cg at 2e-5 s and pgs on the 533-node net)",
    )
    solver_iterations: int = Field(20, ge=1, description="maximum constraint-solver iterations [-]")
    solver_tolerance: float = Field(1e-10, gt=0, description="constraint-solver tolerance [-]")
    gravity: tuple[float, float, float] = Field((0.0, 0.0, 0.0), description="gravity vector [m/s^2]")
    arena_memory_mb: float | None = Field(
        None,
        gt=0,
        description="MuJoCo's arena for a step's contacts and constraint rows [MB]; default: MuJoCo's own "
        "estimate from the model (37 MB for the skinned headline). A step that fills it ends the run with "
        "mjWARN_CNSTRFULL, which names this field",
    )
    seed: int = Field(0, ge=0, description="random seed recorded with the run (stochastic inputs draw from it)")
    threads: int | None = Field(
        None,
        ge=1,
        le=64,
        description="MuJoCo's worker threads for one run (mju_threadpool: collision detection and "
        "the constraint solve across islands, which MuJoCo builds for newton and cg, not for pgs); default: the cores this process may use, at most "
        "netsim.sim.engine.THREADS_THAT_PAY, divided between a sweep's workers. A run is bit-identical at any count "
        "on MuJoCo 4.2 (tests/test_engine_threads.py); not part of a sweep point's key [-]",
    )
    divergence: DivergenceConfig = Field(default_factory=DivergenceConfig)

    @model_validator(mode="after")
    def _law_options_need_their_law(self) -> SimConfig:
        # the reach and the retries are the predictive law's: any other law would ignore them without a word
        if self.thread_law != "predictive":
            for key in ("thread_reach_speed", "thread_retries", "thread_retry_energy", "thread_turning_stretch"):
                if getattr(self, key) > 0:
                    raise ValueError(
                        f"sim.{key} is an option of sim.thread_law 'predictive', not of "
                        f"'{self.thread_law}': set it to 0 or use the predictive law"
                    )
        if self.thread_retry_energy > 0 and self.thread_retries == 0:
            raise ValueError(
                "sim.thread_retry_energy needs sim.thread_retries > 0: without retries no step is taken again"
            )
        return self


def _check_phases_in_order(schedule) -> None:
    """A schedule (winch or propulsion) starts at 0 and runs in increasing time order, or a one-line error."""
    starts = [p.start for p in schedule]
    if not starts or starts[0] != 0.0 or any(b <= a for a, b in zip(starts, starts[1:])):
        raise ValueError("schedule: phases must start at 0 and be in increasing time order")


class ThrustPhase(_Model):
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


class PropulsionConfig(_Model):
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
        _check_phases_in_order(self.schedule)
        for p in self.schedule:
            if p.mode == "burn" and abs(float(np.linalg.norm(p.direction)) - 1.0) > 1e-9:
                raise ValueError(f"schedule: the burn at {p.start:g} s has a direction that is not a unit vector")
        return self


class ChaserConfig(_Model):
    """The chaser spacecraft (docs/models/chaser_tether_winch.md#chaser): a free-floating cube above the stowed net."""

    side: float = Field(1.5, gt=0, description="L_ch, cube side [m]")
    mass: float = Field(1600.0, gt=0, description="m_ch [kg]")
    standoff: float = Field(0.1, ge=0, description="d_ch, distance from the chaser's bottom face to the stowed net [m]")
    velocity: tuple[float, float, float] = Field((0.0, 0.0, 0.0), description="initial velocity [m/s]")
    fixed: bool = Field(False, description="fix the chaser in the inertial frame (a test stand, cable benchmarks)")
    propulsion: PropulsionConfig = Field(default_factory=PropulsionConfig)


class WinchPhase(_Model):
    """One window of the winch schedule: from ``start`` on, the winch runs in ``mode``."""

    start: float = Field(0.0, ge=0, description="start of this phase [s]")
    mode: Literal["free", "locked", "rate", "pd"] = Field(..., description="winch mode in this phase")
    rate: float = Field(0.0, description="dL_t/dt for mode 'rate': > 0 pays out, < 0 reels in [m/s]")


class WinchConfig(_Model):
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
    spool: Literal["static", "drum"] = Field(
        "static",
        description="where the stored cable is (netsim/tether/spool.py): 'static', the source's model, a "
        "non-rotating spool (the line sees the drum's own inertia m_w / 2 and picks the cable up, a force rho_l v^2 "
        "against pay-out with half its power lost), or 'drum', the cable wound on the turning drum (its inertia "
        "and radius grow with the layers)",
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
        _check_phases_in_order(self.schedule)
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


class WinchLaw(_Model):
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
    pkg = Path(__file__).resolve().parent
    for candidate in (pkg.parent / "configs" / "data" / name, pkg / "_data" / name):
        if candidate.is_file():
            return candidate
    raise ConfigError(f"{name}: the shipped data file is not installed")


@cache
def named_winch_controls() -> dict:
    """The named deployment (D1-D6) and capture (C1-C6) controls of docs/models/chaser_tether_winch.md#chaser, read once."""
    return yaml.safe_load(_data_file("winch_controls.yaml").read_text())


class TetherConfig(_Model):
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
    segment_length: float = Field(0.5, gt=0, description="length of one paid-out segment [m]")
    max_length: float = Field(60.0, ge=0, description="tether on the drum: deployable length [m] (0: a massless cord)")
    attach_node: int | None = Field(
        None, ge=1, description="thesis number of the net node it is tied to; default the central knot"
    )


class DecompositionConfig(_Model):
    """CoACD parameters of a mesh target's convex decomposition (netsim/targets/decompose.py). Unset
    fields take the asset's values (its target.yaml), then CoACD's defaults."""

    threshold: float | None = Field(
        None, gt=0, le=1, description="concavity threshold: smaller gives more, tighter hulls [-]"
    )
    max_convex_hull: int | None = Field(None, description="largest number of hulls (-1: no limit) [-]")
    preprocess_mode: Literal["auto", "on", "off"] | None = Field(None, description="manifold pre-processing")
    preprocess_resolution: int | None = Field(None, ge=10, description="pre-processing voxel resolution [-]")
    resolution: int | None = Field(None, ge=100, description="sampling resolution of the concavity metric [-]")
    mcts_nodes: int | None = Field(None, ge=1, description="tree-search nodes [-]")
    mcts_iterations: int | None = Field(None, ge=1, description="tree-search iterations [-]")
    mcts_max_depth: int | None = Field(None, ge=1, description="tree-search depth [-]")
    decimate: bool | None = Field(None, description="decimate each hull to max_ch_vertex vertices")
    max_ch_vertex: int | None = Field(
        None,
        ge=4,
        le=1000,
        description="largest vertex count of one hull (also MuJoCo's maxhullvert): bounds the narrow-phase cost [-]",
    )
    seed: int | None = Field(None, ge=0, description="CoACD's random seed (the result is deterministic for a seed) [-]")
    solid: Literal["reachable", "mesh"] | None = Field(
        None,
        description="what is decomposed: 'reachable' (default), the solid a net can reach, the mesh with its "
        "enclosed cavities filled and its openings kept (netsim/targets/reachable.py), or 'mesh', the mesh as drawn "
        "(a thin-walled stage comes out as slabs of its wall, with a seam between every two)",
    )
    probe_radius: float | None = Field(
        None,
        gt=0,
        description="solid 'reachable': the radius of the probe that explores the outside; openings "
        "narrower than about twice it are closed, concave corners rounded to it (default 0.05) [m]",
    )
    voxel_size: float | None = Field(
        None,
        gt=0,
        description="solid 'reachable': the voxel grid's spacing (default: "
        "the spacing that fills the mesh's bounding box with 6 million voxels) [m]",
    )
    refit_band: float | None = Field(
        None,
        gt=0,
        description="solid 'reachable': how far outside a part the mesh's "
        "points still refit its hull (default two voxels) [m]",
    )
    slab_threshold: float | None = Field(
        None,
        gt=0,
        le=1,
        description="solid 'reachable': CoACD's concavity threshold for the slabs that are not convex "
        "(an open rim, an engine in its skirt); default the threshold above [-]",
    )
    convex_tolerance: float | None = Field(
        None,
        gt=0,
        description="solid 'reachable': how deep a slab's hull may reach into the space a net can reach "
        "and still be one convex hull (default two voxels) [m]",
    )


class TargetConfig(_Model):
    """The capture target (docs/models/targets.md#target-bodies).

    ``cylinder``: a fixed, infinitely massive cylinder with its axis along z (scenario S4); its top,
    lateral and bottom faces (and rims) are contact surfaces; both engines.
    ``rigid``: a rigid body from a mesh, free (tumbling) or fixed, colliding through the convex hulls of
    its CoACD decomposition (MuJoCo engine): a shipped asset (``asset``, a folder of scenes/) or the
    user's mesh (``mesh``). Mass properties: the asset's published values, or ``mass``/``inertia``/
    ``centre_of_mass`` given here, or the true mesh and ``density``. Pose and velocities are those of
    the centre of mass, in the net frame (stowed net centred at the origin in z = 0, ejected to -z)."""

    kind: Literal["none", "cylinder", "rigid"] = Field("none", description="target type: 'none', 'cylinder' or 'rigid'")
    radius: float = Field(1.0, gt=0, description="R, cylinder radius [m] (cylinder)")
    height: float = Field(2.0, gt=0, description="H, cylinder height [m] (cylinder)")
    centre: tuple[float, float, float] = Field(
        (0.0, 0.0, -2.0),
        description="centre of the cylinder in the net frame (stowed net centred at the "
        "origin in z = 0, ejected towards -z) [m] (cylinder)",
    )
    asset: str | None = Field(
        None,
        description="rigid: a shipped target (a folder of scenes/: zenit2, apollo_stage, "
        "envisat, asteroid_bennu_like) or the path of a folder holding a target.yaml",
    )
    mesh: str | None = Field(
        None,
        description="rigid: the user's mesh (OBJ, STL or PLY, metres, body frame), "
        "instead of an asset; relative paths are relative to the config file",
    )
    mass: float | None = Field(
        None, gt=0, description="rigid: mass [kg]; default the asset's, else density x mesh volume"
    )
    centre_of_mass: tuple[float, float, float] | None = Field(
        None, description="rigid: centre of mass in the body (mesh) frame [m]; default the asset's, else the mesh's"
    )
    inertia: tuple[float, float, float, float, float, float] | None = Field(
        None,
        description="rigid: inertia about the centre of mass in body axes (Ixx, Iyy, Izz, Ixy, Ixz, Iyz) "
        "[kg m^2]; default the asset's, else the mesh's at the given mass",
    )
    density: float | None = Field(
        None, gt=0, description="rigid: density of a mesh without published mass properties [kg/m^3]"
    )
    material: Literal["aluminium", "rock"] | None = Field(
        None,
        description="target material: E, nu, and the friction and restitution of its pairs "
        "(netsim/contact/materials.py); default the asset's, else aluminium",
    )
    position: tuple[float, float, float] = Field(
        (0.0, 0.0, -10.0), description="rigid: centre of mass in the net frame at t = 0 [m]"
    )
    orientation_deg: tuple[float, float, float] = Field(
        (0.0, 0.0, 0.0),
        description="rigid: body attitude at t = 0 as Euler angles, rotations about the body's "
        "x, then new y, then new z (MuJoCo's 'xyz') [deg]",
    )
    velocity: tuple[float, float, float] = Field((0.0, 0.0, 0.0), description="rigid: centre-of-mass velocity [m/s]")
    angular_velocity_deg_s: tuple[float, float, float] = Field(
        (0.0, 0.0, 0.0), description="rigid: angular velocity at t = 0, net (world) frame [deg/s]"
    )
    fixed: bool = Field(False, description="rigid: fix the body in space (validation cases)")
    seam_overlap: float = Field(
        0.0,
        ge=0,
        le=0.1,
        description="rigid: extrude every hull across each face it shares with a neighbour (a cut "
        "plane of the decomposition) by up to this much, staying inside the original hulls, so that neighbours "
        "overlap and a node or thread pressed into a seam is pushed out of the surface, not squeezed sideways "
        "between two hulls (netsim/targets/seams.py; 0: the hulls as decomposed) [m]",
    )
    decomposition: DecompositionConfig = Field(default_factory=DecompositionConfig)
    young_modulus: float | None = Field(
        None, gt=0, description="E_T, target Young's modulus [Pa]; default the material's (aluminium 69 GPa)"
    )
    poisson_ratio: float | None = Field(
        None, ge=0, lt=0.5, description="nu_T, target Poisson ratio [-]; default the material's"
    )

    @model_validator(mode="after")
    def _rigid_has_a_shape(self) -> TargetConfig:
        if self.kind == "rigid":
            if (self.asset is None) == (self.mesh is None):
                raise ValueError("a rigid target needs exactly one of target.asset or target.mesh")
            if self.mesh is not None and self.mass is None and self.density is None:
                raise ValueError("target.mesh needs target.mass (with inertia) or target.density")
        return self


class ClosingConfig(_Model):
    """Closing mechanism (docs/models/closing.md#cords-and-rings; netsim/components/closing.py). Cords are tension-only elastic
    lines through frictionless rings on net nodes (spatial tendons through sites).

    - ``corner``: a cord from each corner mass to the next, reeled by a winch in the corner mass;
    - ``perimeter``: the same cords interlaced with the perimeter through two attachment nodes per
      side (positions floor((Ns-1)/3) and Ns - floor((Ns-1)/3) along the side), or every side node
      (``rings: every_node``);
    - ``tether``: cords on the chaser's winch (the main tether's), each from the port through a ring at
      the net's central knot, a ring at a net corner and a ring at the side's middle knot (``rings:
      published``) or every side knot (``every_node``), fixed at the next net corner."""

    kind: Literal["none", "corner", "perimeter", "tether"] = Field("none", description="closing mechanism")
    model: Literal["cords", "source"] = Field(
        "cords",
        description="standard closures (corner, perimeter): 'cords', reeled cords through rings (netsim's "
        "model of the hardware), or 'source', the source's model: from activation a constant force source_force "
        "pulls each pair of adjacent nodes along the closing path together, and a pair that comes within "
        "source_latch_distance is latched (it never separates again)",
    )
    source_force: float = Field(
        1.0,
        gt=0,
        description="closing.model 'source': the constant pull between adjacent closing-path nodes [N]; "
        "the source does not publish it. 1 N draws a 0.5 kg corner mass with its share of the 22 m net "
        "(about 1 kg) the 11 m to the mouth's centre in about 5 s, the time the cords' 0.5 m/s reel needs for "
        "a few metres: a pull of the cords' order, well below their 50 N limit; the outcome's sensitivity to it "
        "(0.3, 1 and 3 N) is the S8/S10 table (configs/sweeps/closures.yaml, docs/notes/validation.md)",
    )
    source_latch_distance: float = Field(
        1.0,
        gt=0,
        description="closing.model 'source': adjacent closing-path nodes this close are latched: a "
        "distance constraint holds them at most as far apart as they have come since [m]",
    )
    rings: Literal["published", "every_node"] = Field(
        "published", description="ring layout along each side: the published one, or a ring at every side node"
    )
    activation: Literal["time", "contact"] = Field(
        "time", description="start reeling at activation_time, or at the first net-target contact plus activation_delay"
    )
    activation_time: float = Field(
        15.0,
        ge=0,
        description="reel-in start (activation 'time') [s]; the "
        "tether-actuated closure switches the chaser's winch to its PD law then",
    )
    activation_delay: float = Field(0.0, ge=0, description="delay after first contact (activation 'contact') [s]")
    reel_rate: float = Field(0.5, gt=0, description="standard closures: the corner winches' reel-in speed [m/s]")
    tension_limit: float = Field(
        50.0, gt=0, description="standard closures: the corner winches' motor force limit (they slip above it) [N]"
    )
    cord_radius: float = Field(1.0e-3, gt=0, description="closing cord radius [m] (EA = E pi r^2)")
    cord_young_modulus: float = Field(70e9, gt=0, description="closing cord Young's modulus [Pa]")
    cord_tensile_strength: float = Field(
        3.4e9,
        gt=0,
        description="the closing cords' tensile strength [Pa]: the breaking load is strength x pi r^2 "
        "(netsim.laws.strength). The source gives none; netsim's default is a para-aramid fibre's (Technora, "
        "whose 70 GPa and 1390 kg/m^3 are the published inputs); a knot or splice weakens a line, which the "
        "towing assessment's strength factor (capture.tow_strength_factor) covers",
    )
    cord_damping_ratio: float = Field(0.5, ge=0, description="damping ratio of a cord's axial mode [-]")
    slack: float = Field(1.0, ge=1.0, description="cord rest length over its path in the flat deployed net [-]")
    tether_line: Literal["cords", "beads"] = Field(
        "cords",
        description="tether-actuated closure: 'cords' - the closing cords are the line from the winch (the "
        "source's design: the tether runs through the central ring), no bead tether; 'beads' - the bead tether to the "
        "central knot as well, tether_slack longer than the cords over the port-centre stretch",
    )
    tether_slack: float = Field(
        0.5,
        ge=0,
        description="tether_line 'beads': how much longer the bead tether is than the cords' stretch from "
        "the port to the central knot [m] (at most the port-centre distance at t = 0)",
    )
    winch_mass: float = Field(0.1, gt=0, description="standard closures: drum mass of a corner winch [kg]")
    winch_radius: float = Field(0.02, gt=0, description="standard closures: drum radius of a corner winch [m]")


class CaptureConfig(_Model):
    """Thresholds of the capture assessment (docs/models/metrics.md "Capture"; netsim/metrics/capture.py)."""

    closure_time_required: float = Field(
        10.0, gt=0, description="an envelopment at least this long is 'sufficient for closure' [s]"
    )
    contact_loss_time: float = Field(
        1.0,
        gt=0,
        description="slip-off: after envelopment, no net-target contact and the target outside the net "
        "for at least this long [s]",
    )
    fly_away_distance: float = Field(
        2.0,
        gt=0,
        description="fly-away: after slip-off, the net's centre of mass recedes from the target's by "
        "more than this, and is still receding at the end [m]",
    )
    closed_mouth_radius: float = Field(
        1.0,
        gt=0,
        description="the mouth counts as closed when the RMS distance of the perimeter knots from their "
        "centroid is below this multiple of the target's bounding radius (its farthest point from its CoM) [-]",
    )
    envelopment: Literal["com_in_hull", "quality_index"] = Field(
        "quality_index",
        description="envelopment criterion (with the net in contact): 'quality_index', the share "
        "of the target's surface inside the nodes' convex hull and on the bag's side of the mouth is at least "
        "envelopment_threshold (the source's 'the net goes around the whole debris'); 'com_in_hull', the target's "
        "centre of mass inside the nodes' convex hull (netsim's earlier criterion, docs/models/metrics.md's example)",
    )
    envelopment_threshold: float = Field(
        0.8,
        gt=0,
        le=1,
        description="'quality_index' envelopment: the smallest share of the target's surface "
        "(area-weighted) inside the net [-]. From the 26 S5 logs re-classified at 0.5-0.95 (docs/notes/validation.md): "
        "0.5 classifies every case as the CoM criterion does; 0.75, 0.8 and 0.9 change the same 5 (a plateau: the "
        "net holds too little of the stage in them); 0.95 changes 9. 0.8 lies inside the plateau",
    )
    quality_period: float = Field(
        0.1,
        gt=0,
        description="the capture-quality index is computed this often, and held between (its event "
        "times resolve to this) [s]: it tests every target surface sample against every facet of the net's hull, "
        "the capture metrics' largest cost (BENCHMARKS.md); the CoM criterion is evaluated at every sample",
    )
    tow_strength_factor: float = Field(
        3.0,
        ge=1,
        description="towing (a scheduled burn after capture, netsim.metrics.tow): a tow is safe only if every "
        "line's breaking load is at least this multiple of its peak tension [-] (netsim's choice: a usual design "
        "factor for ropes and tethers, which also covers a knot's loss of strength)",
    )
    tow_keep_out_distance: float = Field(
        2.5,
        gt=0,
        description="towing: a tow is safe only if the chaser's centre stays at least this far from the "
        "target's hulls, through the burn and after cut-off [m] (netsim's choice: the 1.5 m chaser's 1.3 m "
        "half-diagonal and a 1.2 m margin)",
    )


class ContactConfig(_Model):
    """Compliant contact and friction (docs/models/contact.md#normal-force), used when a target is present. Materials: the
    net threads (E_net of ``net``, ``net_poisson_ratio``), the aluminium corner masses and the target."""

    normal_model: Literal[
        "kelvin_voigt", "hunt_crossley", "herbert_mcwhannell", "lee_wang", "lankarani_nikravesh", "zhang_sharf"
    ] = Field("hunt_crossley", description="normal-force model (the MuJoCo engine runs kelvin_voigt only)")
    friction: Literal["none", "bristle", "bristle_undamped", "johnson"] = Field(
        "bristle",
        description="node-target friction: none, damped bristle, undamped bristle (c_br = 0) or "
        "Johnson micro-slip (the MuJoCo engine: Coulomb with mu_s for any of them but none)",
    )
    node_node: bool = Field(False, description="frictionless sphere contacts between all pairs of nodes")
    hertz_divisor: float = Field(
        10.0, ge=1, description="divide Hertz stiffnesses by this, the source's lumping correction (1: pure Hertz) [-]"
    )
    net_poisson_ratio: float = Field(0.36, ge=0, lt=0.5, description="nu_net [-]")
    corner_mass_young_modulus: float = Field(69e9, gt=0, description="E_CM, corner-mass (aluminium) modulus [Pa]")
    corner_mass_poisson_ratio: float = Field(0.33, ge=0, lt=0.5, description="nu_CM [-]")
    restitution_slope_al_al: float = Field(
        0.25, ge=0, description="alpha_c of corner mass-target and corner-corner contacts (e = 1 - alpha_c v0) [s/m]"
    )
    restitution_slope_al_net: float = Field(
        0.05, ge=0, description="alpha_c of net knot-target and knot-corner contacts [s/m]"
    )
    restitution_slope_net_net: float = Field(0.05, ge=0, description="alpha_c of knot-knot contacts [s/m]")
    static_friction_al_al: float = Field(0.42, ge=0, description="mu_s, corner mass on an aluminium target [-]")
    static_friction_al_net: float = Field(0.19, ge=0, description="mu_s, net knot on an aluminium target [-]")
    static_friction_rock: float = Field(
        0.2,
        ge=0,
        description="mu_s of a rock target against knots and corner masses "
        "(docs/models/targets.md#target-bodies: rock-net = rock-Al = 0.2) [-]",
    )
    restitution_slope_rock_net: float = Field(
        0.05,
        ge=0,
        description="alpha_c of knot-rock contacts; netsim's choice (the spec gives none): the knot's "
        "value against aluminium [s/m]",
    )
    restitution_slope_rock_al: float = Field(
        0.25, ge=0, description="alpha_c of corner mass-rock contacts; netsim's choice: the Al-Al value [s/m]"
    )
    static_to_kinetic: float = Field(1.25, ge=1, description="mu_s / mu_k [-]")
    bristle_stiffness: float = Field(1.05e8, gt=0, description="k_br [N/m]")
    bristle_damping: float = Field(206.0, ge=0, description="c_br of the damped bristle [N s/m]")
    stick_velocity: float = Field(1e-3, gt=0, description="v_d, stick/slip velocity threshold [m/s]")
    mujoco_law: Literal["resolved", "implicit"] = Field(
        "resolved",
        description="how the MuJoCo engine realises the linear contact law at its step "
        "(netsim/contact/pairs.py, pair_solver_parameters): 'resolved' caps the stiffness so an impact spans "
        "several steps and keeps the restitution (right at any step; penetration ~ v0 h / resolved_omega_h), "
        "'implicit' keeps k_c as a backward-Euler row (exact as h -> 0, close to inelastic when "
        "sqrt(k_c/m) h >> 1)",
    )
    skin_law: Literal["resolved", "implicit"] = Field(
        "implicit",
        description="the threads' collision skin's contact law (net.thread_contact 'skin'): 'implicit', the "
        "material's k_c as a backward-Euler row (a taut thread sinks ~2T/k_c: 0.5 mm on S9b's panel; the restitution "
        "of a thread's impact is the step's), or 'resolved' as the knots' (its stiffness capped for a knot's impact, "
        "221 N/m on S9b: its 60 N threads cut through the 0.12 m panel) [-]",
    )
    skin_reach_speed: float = Field(
        0.0,
        ge=0,
        description="the threads' skin (net.thread_contact 'skin', contact.skin_law 'implicit'): a skin-hull "
        "contact is found up to this speed times the step before it touches (MuJoCo's flex margin), and its row "
        "is the implicit law's at the true separation, so it pushes only in a step that would carry the thread "
        "in, and then stops it at the surface. 0: a contact is found once the thread has sunk in, up to its "
        "approach speed times the step, and the next step's stiff row throws it back out: a taut thread across "
        "a curved hull rattles on it, up to 2.5 mm deep on the headline (docs/notes/cable_net.md, 'Speculative skin "
        "contacts') [m/s]",
    )
    section_point_law: Literal["skin", "knots"] = Field(
        "skin",
        description="the contact law of a cable net's section points' spheres (net.model 'cable' with the "
        "skin): 'skin', the threads' own (contact.skin_law): a section point is a point of its thread, and with the "
        "knots' soft row its sphere sinks under a load until the skin's single capsule-mesh contact takes the load and "
        "rocks along the section, feeding it energy (docs/notes/cable_net.md, 'The skin at a seam, re-measured'); "
        "'knots', the knots' (contact.mujoco_law), netsim's before 2026-12-23 [-]",
    )
    resolved_omega_h: float = Field(
        0.3,
        gt=0,
        le=0.6,
        description="'resolved' law: largest sqrt(k/m) h of a contact [-] (0.3: an impact lasts >= 10 steps)",
    )
    linear_reference_speed: float = Field(
        2.0,
        gt=0,
        description="impact speed v_ref that sizes the linear model: delta_max of an undamped Hertz "
        "impact at v_ref, and xi giving e = 1 - alpha_c v_ref [m/s]",
    )


class OrbitConfig(_Model):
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


class TakeoverConfig(_Model):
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


class ReferenceConfig(_Model):
    """The independent reference integrator (``engine: reference``; netsim/reference)."""

    method: Literal["DOP853", "RK45", "RK23", "Radau", "BDF", "LSODA"] = Field(
        "DOP853", description="scipy ODE method (adaptive step)"
    )
    rtol: float = Field(1e-9, gt=0, lt=1, description="relative tolerance [-]")
    atol: float = Field(1e-12, gt=0, description="absolute tolerance [m, m/s, J]")
    hook_interval: float | None = Field(
        None, gt=0, description="interval of controller hooks and divergence checks [s]; default output.period"
    )
    compiled: bool = Field(
        True,
        description="run DOP853 in the compiled stepper (numba; same steps as scipy's) where it applies: "
        "no target; false: scipy's DOP853 class",
    )


class OutputConfig(_Model):
    """What is logged and how often."""

    period: float = Field(0.01, gt=0, description="output period of node states and scalars [s]")
    progress: Literal["auto"] | bool = Field(
        "auto",
        description="progress on stderr: auto or true (a bar on a terminal, "
        "elsewhere a line every 30 s of wall time with the time left) or false",
    )
    checkpoints: list[float] = Field(
        default_factory=list,
        description="simulated times [s] at which the run writes its whole state to "
        "OUT/checkpoints/ (each rounded to a sample time); `netsim run CONFIG --from OUT@t` continues from one",
    )
    checkpoint_at_end: bool = Field(
        True,
        description="write a checkpoint when the run ends (completed, or stopped by SIGTERM: a killed long run "
        "leaves a resumable state)",
    )

    @field_validator("checkpoints")
    @classmethod
    def _checkpoints_in_run(cls, v: list[float]) -> list[float]:
        if any(t < 0 for t in v):
            raise ValueError("checkpoint times must be >= 0")
        return sorted(v)


class Config(_Model):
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
