"""A line's breaking load, the one place it is computed: a solid round line of radius r and tensile
strength sigma breaks at sigma pi r^2 (the same cross-section as its EA = E pi r^2)."""

from __future__ import annotations

import math


def breaking_load_N(radius_m: float, tensile_strength_Pa: float) -> float:
    """Axial force [N] at which a round line of ``radius_m`` breaks."""
    return float(tensile_strength_Pa) * math.pi * float(radius_m) ** 2
