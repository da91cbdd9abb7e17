"""The net section (docs/models/net.md) and the ejection that opens it."""

from __future__ import annotations

import math
from typing import Literal

from pydantic import Field, field_validator, model_validator

from netsim.config.base import ConfigModel


class NetConfig(ConfigModel):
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


class PerturbationConfig(ConfigModel):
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


class EjectionConfig(ConfigModel):
    """Stowed state and ejection velocities (docs/models/net.md#stowed-state-and-ejection)."""

    stowing_ratio: float = Field(0.25, gt=0, le=1, description="alpha_net, stowed pitch / mesh length [-]")
    corner_speed: float = Field(2.5, ge=0, description="v_e, corner-mass ejection speed [m/s]")
    shooting_angle_deg: float = Field(
        36.87, ge=0, lt=90, description="theta, angle between a corner mass's velocity and -z [deg]"
    )
    net_speed: float = Field(0.0, ge=0, description="v_e,net, ejection speed of the net-proper knots along -z [m/s]")
    perturbation: PerturbationConfig = Field(default_factory=PerturbationConfig)
