"""Energy and momentum of a lumped net from node states (one place for these formulas).

Arrays may carry leading sample axes: vel [..., N, 3], pos [..., N, 3].
"""

from __future__ import annotations

import numpy as np


def kinetic_energy(masses: np.ndarray, vel: np.ndarray) -> np.ndarray:
    """T = sum_i m_i |v_i|^2 / 2 [J]."""
    return 0.5 * np.einsum("n,...nk,...nk->...", masses, vel, vel)


def linear_momentum(masses: np.ndarray, vel: np.ndarray) -> np.ndarray:
    """p = sum_i m_i v_i [N s], shape [..., 3]."""
    return np.einsum("n,...nk->...k", masses, vel)


def thread_lengths(pos: np.ndarray, links: np.ndarray) -> np.ndarray:
    """l_k = |r_j - r_i| [m], shape [..., K]."""
    return np.linalg.norm(pos[..., links[:, 1], :] - pos[..., links[:, 0], :], axis=-1)


def strain_energy(pos: np.ndarray, links: np.ndarray, rest_length: np.ndarray, stiffness: np.ndarray) -> np.ndarray:
    """Elastic energy of the tension-only springs, sum_k k_k max(0, l_k - l_k0)^2 / 2 [J]."""
    stretch = np.maximum(thread_lengths(pos, links) - rest_length, 0.0)
    return 0.5 * np.sum(stiffness * stretch**2, axis=-1)
