"""Unit quaternions (w, x, y, z), the one place for them: products, rotation matrices (compiled for
the per-step kernels, vectorised for the metrics), Euler angles. Pure numpy/numba."""

from __future__ import annotations

import numpy as np

from netsim.jit import njit


@njit(cache=True)
def quat_mul(a, b):
    """The Hamilton product a b."""
    return np.array(
        [
            a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
            a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
            a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
            a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
        ]
    )


@njit(cache=True)
def quat_to_mat_into(q, out):
    """Rotation matrix [3, 3] (body to world) of a unit quaternion, written into ``out`` (no allocation)."""
    w, x, y, z = q[0], q[1], q[2], q[3]
    out[0, 0] = 1 - 2 * (y * y + z * z)
    out[0, 1] = 2 * (x * y - w * z)
    out[0, 2] = 2 * (x * z + w * y)
    out[1, 0] = 2 * (x * y + w * z)
    out[1, 1] = 1 - 2 * (x * x + z * z)
    out[1, 2] = 2 * (y * z - w * x)
    out[2, 0] = 2 * (x * z - w * y)
    out[2, 1] = 2 * (y * z + w * x)
    out[2, 2] = 1 - 2 * (x * x + y * y)


def quat_to_matrices(q: np.ndarray) -> np.ndarray:
    """[T, 3, 3] rotation matrices of quaternions [T, 4] (normalised first)."""
    q = np.asarray(q, float)
    q = q / np.linalg.norm(q, axis=1, keepdims=True)
    w, x, y, z = q.T
    return np.stack(
        [
            np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], axis=1),
            np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], axis=1),
            np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], axis=1),
        ],
        axis=1,
    )


def quat_to_matrix(q) -> np.ndarray:
    """[3, 3] rotation matrix of one quaternion (normalised first).

    MuJoCo's mju_quat2Mat differs from this in the last bit (its compiled arithmetic); a component
    that writes state into MjData from a rotation (a target's initial spin) uses MuJoCo's, so that
    the state is the engine's own to the bit: a chaotic capture amplifies a last-bit difference."""
    return quat_to_matrices(np.asarray(q, float)[None, :])[0]


def euler_xyz_to_quat(euler_deg) -> np.ndarray:
    """Quaternion of intrinsic x-y-z Euler angles [deg] (MuJoCo's ``eulerseq="xyz"``): about x, then
    the new y, then the newest z: q = q_x q_y q_z."""
    out = np.array([1.0, 0.0, 0.0, 0.0])
    for axis, angle in enumerate(np.deg2rad(np.asarray(euler_deg, float))):
        q = np.zeros(4)
        q[0], q[1 + axis] = np.cos(0.5 * angle), np.sin(0.5 * angle)
        out = quat_mul(out, q)
    return out
