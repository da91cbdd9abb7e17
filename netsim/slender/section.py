"""Section and segment formulas of slender elements (model.md §6, §8): the tether's cable, the net's
threads and, later, the cable net's sections. One place for them. SI units, pure numpy."""
from __future__ import annotations

import numpy as np

def linear_density(density: float, radius: float) -> float:
    """rho_l = rho pi r^2 [kg/m]."""
    return density * np.pi * radius**2


def axial_rigidity(young_modulus, radius):
    """EA [N] of a solid circular section (scalars or arrays)."""
    return young_modulus * np.pi * np.asarray(radius) ** 2


def bending_rigidity(young_modulus: float, radius: float) -> float:
    """EI [N m^2] of a solid circular section (I = pi r^4 / 4)."""
    return young_modulus * np.pi * radius**4 / 4.0


def segment_axial_damping(EA: float, segment_length: float, bead_mass: float, damping_ratio: float) -> float:
    """c [N s/m] giving one segment (two beads of ``bead_mass`` on a spring EA/l) the damping ratio.

    The segment's own mode is omega = sqrt(2 k / m); c = 2 xi k / omega = xi sqrt(2 k m)."""
    k = EA / segment_length
    return damping_ratio * np.sqrt(2.0 * k * bead_mass)


def joint_bending_stiffness(EI: float, segment_length: float) -> float:
    """k_b = EI / l [N m/rad] of a rotational spring whose share of the cable is l: the mean of the
    two segments at an interior joint, half the first segment at a clamped root.

    With these lengths the bead chain reproduces the Euler-Bernoulli tip deflection of a cantilever
    within 0.3 % for 10 and 20 segments (netsim verify cable_B3, tests/test_tether.py)."""
    return EI / segment_length
