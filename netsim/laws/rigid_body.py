"""Torque-free rotation of a free rigid body, exactly (to the integrator's round-off), within MuJoCo's step.

Why: MuJoCo's Euler integrator treats the gyroscopic term w x I w explicitly. For a tumbling body
(Apollo-like stage, 5 deg/s about a general axis, 1 ms steps) that drifts the angular momentum by
8.6e-5 relative in 120 s and the rotational energy by 1.5e-4 (measured), which would swamp the
energy books of a capture (the stage's 240 J against the net's few J).

How (a kick-drift split consistent with semi-implicit Euler): with the body frame at the centre of
mass, MuJoCo's velocity update of the rotational dofs is I (w+ - w) = h (tau - w x I w), tau the
constraint and applied torques (body frame). So the angular momentum after the kick is, in the body
frame at the start of the step, Pi = I w+ + h w x I w: every external torque, no gyroscopic error.
The drift is then the torque-free motion from the start attitude with that momentum over h, integrated
with RK4 sub-steps (|w| h ~ 1e-4 rad: local error ~1e-20), which conserves |L| and the energy.
The step's position update is replaced by that drift; the translation is untouched.
"""

from __future__ import annotations

import numpy as np

from netsim.jit import njit
from netsim.laws.quaternion import quat_mul


@njit(cache=True)
def _rates(q, Pi, I_inv):
    """d/dt of (attitude quaternion, body-frame angular momentum) of a torque-free body."""
    w = I_inv @ Pi
    dq = 0.5 * quat_mul(q, np.array([0.0, w[0], w[1], w[2]]))
    dPi = np.array([Pi[1] * w[2] - Pi[2] * w[1], Pi[2] * w[0] - Pi[0] * w[2], Pi[0] * w[1] - Pi[1] * w[0]])
    return dq, dPi


@njit(cache=True)
def torque_free_step(q0, w0, w_kicked, I, I_inv, h, substeps):
    """(attitude quaternion [4], body angular velocity [3], kicked angular velocity I^-1 Pi [3]) after
    one step of length h [s]. The third is the body angular velocity the drift starts from (after the
    kick, in the start frame): the kinetic energy changes over the step by h/2 tau.(w0 + I^-1 Pi).

    q0, w0: attitude and body angular velocity [rad/s] at the start of the step; w_kicked: MuJoCo's
    updated body angular velocity (kick with the explicit gyroscopic term); I, I_inv: body inertia
    about the centre of mass [kg m^2] and its inverse."""
    Iw0 = I @ w0
    gyro = np.array([w0[1] * Iw0[2] - w0[2] * Iw0[1], w0[2] * Iw0[0] - w0[0] * Iw0[2], w0[0] * Iw0[1] - w0[1] * Iw0[0]])
    Pi = I @ w_kicked + h * gyro
    w_start = I_inv @ Pi
    q = q0.copy()
    dt = h / substeps
    for _ in range(substeps):
        k1q, k1p = _rates(q, Pi, I_inv)
        k2q, k2p = _rates(q + 0.5 * dt * k1q, Pi + 0.5 * dt * k1p, I_inv)
        k3q, k3p = _rates(q + 0.5 * dt * k2q, Pi + 0.5 * dt * k2p, I_inv)
        k4q, k4p = _rates(q + dt * k3q, Pi + dt * k3p, I_inv)
        q = q + dt / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q)
        Pi = Pi + dt / 6.0 * (k1p + 2.0 * k2p + 2.0 * k3p + k4p)
        q = q / np.sqrt(q @ q)
    return q, I_inv @ Pi, w_start
