"""Material formulas of the lumped net (docs/models/net.md#lumped-masses). The one place that owns them.

All inputs and outputs are SI. Pure numpy/scipy: no MuJoCo here.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg
from threadpoolctl import threadpool_limits

from netsim.slender.section import axial_rigidity


def thread_mass(density: float, radius: float | np.ndarray, rest_length: float | np.ndarray) -> np.ndarray:
    """m_k = rho pi r_k^2 l_k0 [kg] of each thread (density [kg/m^3], radius [m], rest_length [m]; scalars
    or arrays)."""
    return density * np.pi * np.asarray(radius) ** 2 * np.asarray(rest_length)


def axial_stiffness(young_modulus: float, radius: np.ndarray, rest_length: np.ndarray) -> np.ndarray:
    """k_k = E pi r_k^2 / l_k0 [N/m]: EA/L of each thread (EA: netsim.slender.section)."""
    return axial_rigidity(young_modulus, radius) / np.asarray(rest_length)


def axial_damping(stiffness: np.ndarray, damping_ratio: float, omega_n1: float) -> np.ndarray:
    """c_k = 2 xi_a k_k / omega_n1 [N s/m] (docs/models/net.md#thread-tension)."""
    return 2.0 * damping_ratio * np.asarray(stiffness) / omega_n1


def node_masses(n_nodes: int, links: np.ndarray, thread_masses: np.ndarray, extra_mass: np.ndarray) -> np.ndarray:
    """Lumped node masses [kg]: half of each thread's mass to each end, plus a per-node extra
    (knot mass for net knots, the bullet for corner masses)."""
    m = np.array(extra_mass, dtype=float, copy=True)
    np.add.at(m, links[:, 0], 0.5 * thread_masses)
    np.add.at(m, links[:, 1], 0.5 * thread_masses)
    assert m.shape == (n_nodes,)
    return m


def sphere_radius(mass: np.ndarray, density: float) -> np.ndarray:
    """Radius [m] of a solid sphere of the given mass [kg] and density [kg/m^3]."""
    return np.cbrt(3.0 * np.asarray(mass) / (4.0 * np.pi * density))


def stiffness_matrix(positions: np.ndarray, links: np.ndarray, stiffness: np.ndarray) -> np.ndarray:
    """[3N, 3N] linear stiffness of axial springs at the given (taut, unstressed) configuration."""
    n = positions.shape[0]
    K = np.zeros((3 * n, 3 * n))
    d = positions[links[:, 1]] - positions[links[:, 0]]
    e = d / np.linalg.norm(d, axis=1, keepdims=True)
    for (i, j), ek, kk in zip(links, e, stiffness):
        block = kk * np.outer(ek, ek)
        si, sj = slice(3 * i, 3 * i + 3), slice(3 * j, 3 * j + 3)
        K[si, si] += block
        K[sj, sj] += block
        K[si, sj] -= block
        K[sj, si] -= block
    return K


def lowest_elastic_frequency(
    positions: np.ndarray, links: np.ndarray, stiffness: np.ndarray, masses: np.ndarray, zero_tol: float = 1e-9
) -> float:
    """Smallest non-zero omega [rad/s] of K x = omega^2 M x (free-free, axial springs only).

    Eigenvalues below ``zero_tol`` times the largest are rigid-body or mechanism modes
    (a flat net with no pre-tension has no out-of-plane stiffness, and a square grid has shear
    mechanisms) and are not natural frequencies of the structure.
    """
    K = stiffness_matrix(positions, links, stiffness)
    minv_sqrt = 1.0 / np.sqrt(np.repeat(masses, 3))
    A = K * minv_sqrt[:, None] * minv_sqrt[None, :]
    # one BLAS thread: a threaded LAPACK splits its reductions by the thread count, and the lowest
    # positive eigenvalue (next to the near-zero mechanism modes) then moves by ~1e-12 relative; this
    # omega sets every thread's damping, and a chaotic deployment amplifies that into visible
    # differences, so the same config would give different runs on machines with different cores
    # (measured: OPENBLAS_NUM_THREADS 1 vs 2 moved an S2 point's effective period by 0.5 %)
    with threadpool_limits(limits=1, user_api="blas"):
        lam = scipy.linalg.eigvalsh(A)
    positive = lam[lam > zero_tol * lam.max()]
    return float(np.sqrt(positive.min()))
