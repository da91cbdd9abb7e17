"""Section and segment formulas of slender elements (docs/models/bending.md#augmented-model, §8): the tether's cable, the net's
threads and, later, the cable net's sections. One place for them. SI units, pure numpy."""

from __future__ import annotations

from typing import TypeVar

import numpy as np

_FloatOrArray = TypeVar("_FloatOrArray", float, np.ndarray)


def linear_density(density: float, radius: _FloatOrArray) -> _FloatOrArray:
    """rho_l = rho pi r^2 [kg/m]."""
    return density * np.pi * radius**2


def axial_rigidity(young_modulus, radius):
    """EA [N] of a solid circular section (scalars or arrays)."""
    return young_modulus * np.pi * np.asarray(radius) ** 2


def bending_rigidity(young_modulus, radius):
    """EI [N m^2] of a solid circular section (I = pi r^4 / 4; scalars or arrays)."""
    return young_modulus * np.pi * np.asarray(radius) ** 4 / 4.0


def segment_axial_damping(EA: float, segment_length: float, bead_mass: float, damping_ratio: float) -> float:
    """c [N s/m] giving one segment (two beads of ``bead_mass`` on a spring EA/l) the damping ratio.

    The segment's own mode is omega = sqrt(2 k / m); c = 2 xi k / omega = xi sqrt(2 k m)."""
    k = EA / segment_length
    return damping_ratio * np.sqrt(2.0 * k * bead_mass)


def joint_bending_stiffness(EI: float | np.ndarray, segment_length: float | np.ndarray) -> float | np.ndarray:
    """k_b = EI / l [N m/rad] of a rotational spring whose share of the cable is l: the mean of the
    two segments at an interior joint, half the first segment at a clamped root.

    With these lengths the bead chain reproduces the Euler-Bernoulli tip deflection of a cantilever
    within 0.3 % for 10 and 20 segments (netsim verify cable_B3, tests/test_tether.py)."""
    return EI / segment_length


def braid_bending_rigidity(
    model: str,
    radius,
    fibre_modulus: float,
    packing: float,
    fibre_radius: float,
    given_EI: float,
    reference_radius: float,
):
    """EI [N m^2] of braided threads of ``radius`` (scalar or array) under a bending model (docs/models/bending.md#augmented-model):

    - 'solid_rod': the braid as one rod, E_f pi r^4 / 4;
    - 'independent_fibres': fibres bending on their own, beta E_f pi r^2 r_f^2 / 4;
    - 'given': ``given_EI`` for a thread of ``reference_radius``, scaled by (r / r_ref)^2 (the fibre count);
    - 'none': 0."""
    r = np.asarray(radius, float)
    if model == "none":
        return np.zeros_like(r)
    if model == "solid_rod":
        return bending_rigidity(fibre_modulus, r)
    if model == "independent_fibres":
        return packing * fibre_modulus * np.pi * r**2 * fibre_radius**2 / 4.0
    if model == "given":
        return given_EI * (r / reference_radius) ** 2
    raise ValueError(f"net.bending: unknown model {model!r}")
