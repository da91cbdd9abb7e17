"""Relative motion in the frame of a circular reference orbit (Hill / Clohessy-Wiltshire), one place.

The scene frame is the local-vertical local-horizontal frame of a circular orbit of mean motion n,
rotating at Omega = n h_hat about the orbit normal h_hat, with r_hat the radial (outward) direction and
t_hat = h_hat x r_hat the along-track one. Linearised about the frame origin, a point mass feels

    a = 3 n^2 (r_hat . x) r_hat - n^2 (h_hat . x) h_hat - 2 Omega x v

(tidal and centrifugal radially, the out-of-plane restoring term, and Coriolis), which in the axes
(r_hat, t_hat, h_hat) are the CW equations x'' = 3n^2 x + 2n y', y'' = -2n x', z'' = -n^2 z. The first two
terms derive from the potential U = m (-3/2 n^2 (r_hat . x)^2 + 1/2 n^2 (h_hat . x)^2); Coriolis does no
work, so KE + U (the Jacobi integral) is conserved.

A rigid body feels the same force at its centre of mass and, about it, the torque of the same field over
its mass (U_rot = 3/2 n^2 r_hat . I r_hat - 1/2 n^2 h_hat . I h_hat + const, I the inertia in the scene
frame): tau = 3 n^2 r_hat x I r_hat - n^2 h_hat x I h_hat (gravity gradient and centrifugal), and the
rotating frame's work-free gyroscopic terms tau_c = -Omega x I w - w x I Omega + I (w x Omega), w the
angular velocity relative to the frame (MuJoCo integrates d(I w)/dt = tau as if the frame were inertial).

Integration. MuJoCo's semi-implicit Euler is the leapfrog with its qvel a half step behind: a kick
evaluated with v_{n-1/2} makes Coriolis first order and gives its rotation a growing norm. The force
applied uses instead the midpoint velocity of the step, w = (I + h [Omega x])^-1 (v + h a_tidal / 2) (the
implicit midpoint of the Coriolis term, solved in closed form): the Coriolis kick is then a Cayley
rotation, norm-preserving, and the whole scheme second order and time-reversible for free bodies
(netsim.verify.orbit: cw_drift, jacobi).
"""

from __future__ import annotations

import numpy as np

from netsim.jit import njit
from netsim.laws.quaternion import quat_to_mat_into

EARTH_MU_M3_S2 = 3.986004418e14  # GM of the Earth [m^3/s^2]
EARTH_RADIUS_M = 6378137.0  # equatorial radius [m]


def mean_motion(altitude_m: float, mu: float = EARTH_MU_M3_S2, body_radius_m: float = EARTH_RADIUS_M) -> float:
    """n = sqrt(mu / a^3) [rad/s] of a circular orbit at this altitude."""
    a = body_radius_m + altitude_m
    return float(np.sqrt(mu / a**3))


def cw_state(t: float, x0: np.ndarray, v0: np.ndarray, n: float) -> tuple[np.ndarray, np.ndarray]:
    """Closed-form CW solution in the axes (radial, along-track, normal): position [3] and velocity [3] at t."""
    x, y, z = x0
    vx, vy, vz = v0
    s, c = np.sin(n * t), np.cos(n * t)
    px = (4 - 3 * c) * x + s / n * vx + 2 / n * (1 - c) * vy
    py = 6 * (s - n * t) * x + y - 2 / n * (1 - c) * vx + (4 * s - 3 * n * t) / n * vy
    pz = c * z + s / n * vz
    qx = 3 * n * s * x + c * vx + 2 * s * vy
    qy = -6 * n * (1 - c) * x - 2 * s * vx + (4 * c - 3) * vy
    qz = -n * s * z + c * vz
    return np.array([px, py, pz]), np.array([qx, qy, qz])


@njit(cache=True)
def _midpoint_velocity(vx, vy, vz, ax, ay, az, ox, oy, oz):
    """(I + [o x])^-1 u for u = v + a, o = h Omega: (u - o x u + (o . u) o) / (1 + |o|^2)."""
    ux, uy, uz = vx + ax, vy + ay, vz + az
    cx, cy, cz = oy * uz - oz * uy, oz * ux - ox * uz, ox * uy - oy * ux
    d = ox * ux + oy * uy + oz * uz
    k = 1.0 / (1.0 + ox * ox + oy * oy + oz * oz)
    return (ux - cx + d * ox) * k, (uy - cy + d * oy) * k, (uz - cz + d * oz) * k


@njit(cache=True)
def point_forces(qpos, qvel, qadr, dadr, pos0, body, body_mass, n, radial, normal, h, qfrc):
    """Adds the orbit force on point bodies (three world slides) to ``qfrc``; returns their potential U [J].

    qadr, dadr [P]: the x slide's qpos and qvel address; pos0 [P, 3] the body position at qpos = 0 [m];
    body [P] their body ids in the model's ``body_mass`` [kg] (read as it is now: a component may change a
    mass); n rad/s; radial, normal [3] unit vectors; h the step [s]."""
    n2 = n * n
    ox, oy, oz = h * n * normal[0], h * n * normal[1], h * n * normal[2]
    energy = 0.0
    for p in range(qadr.shape[0]):
        i, j, m = qadr[p], dadr[p], body_mass[body[p]]
        x0, x1, x2 = pos0[p, 0] + qpos[i], pos0[p, 1] + qpos[i + 1], pos0[p, 2] + qpos[i + 2]
        xr = radial[0] * x0 + radial[1] * x1 + radial[2] * x2
        xn = normal[0] * x0 + normal[1] * x1 + normal[2] * x2
        # the tidal acceleration
        tx = 3.0 * n2 * xr * radial[0] - n2 * xn * normal[0]
        ty = 3.0 * n2 * xr * radial[1] - n2 * xn * normal[1]
        tz = 3.0 * n2 * xr * radial[2] - n2 * xn * normal[2]
        wx, wy, wz = _midpoint_velocity(
            qvel[j], qvel[j + 1], qvel[j + 2], 0.5 * h * tx, 0.5 * h * ty, 0.5 * h * tz, ox, oy, oz
        )
        # Coriolis -2 Omega x w
        cx = -2.0 * n * (normal[1] * wz - normal[2] * wy)
        cy = -2.0 * n * (normal[2] * wx - normal[0] * wz)
        cz = -2.0 * n * (normal[0] * wy - normal[1] * wx)
        qfrc[j] += m * (tx + cx)
        qfrc[j + 1] += m * (ty + cy)
        qfrc[j + 2] += m * (tz + cz)
        energy += m * (-1.5 * n2 * xr * xr + 0.5 * n2 * xn * xn)
    return energy


def point_potential(x: np.ndarray, mass: np.ndarray, n: float, radial: np.ndarray, normal: np.ndarray) -> float:
    """U [J] of point masses at x [P, 3] (numpy form of point_forces' potential)."""
    xr, xn = x @ radial, x @ normal
    return float(mass @ (-1.5 * n**2 * xr**2 + 0.5 * n**2 * xn**2))


def rigid_force_torque(x_com, v_com, omega, inertia_world, m, n, radial, normal, h):
    """(force [3] at the CoM, torque [3] about it, potential U [J]) of the orbit field on a rigid body, all
    in the scene frame: x_com [m], v_com [m/s], omega [rad/s] relative to the frame, inertia_world [3, 3]
    about the CoM [kg m^2], m kg. The force uses the step's midpoint velocity (module docstring)."""
    Om = n * normal
    tidal = 3 * n**2 * (radial @ x_com) * radial - n**2 * (normal @ x_com) * normal
    o = h * Om
    u = v_com + 0.5 * h * tidal
    w = (u - np.cross(o, u) + (o @ u) * o) / (1.0 + o @ o)
    force = m * (tidal - 2.0 * np.cross(Om, w))
    I = inertia_world
    torque = (
        3 * n**2 * np.cross(radial, I @ radial)
        - n**2 * np.cross(normal, I @ normal)
        - np.cross(Om, I @ omega)
        - np.cross(omega, I @ Om)
        + I @ np.cross(omega, Om)
    )
    U = (
        m * (-1.5 * n**2 * (radial @ x_com) ** 2 + 0.5 * n**2 * (normal @ x_com) ** 2)
        + 1.5 * n**2 * radial @ I @ radial
        - 0.5 * n**2 * normal @ I @ normal
    )
    return force, torque, float(U)


@njit(cache=True)
def _cross(a, b):
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


@njit(cache=True)
def rigid_forces(
    qpos, qvel, qadr, dadr, body, body_ipos, body_iquat, body_inertia, body_mass, n, radial, normal, h, qfrc
):
    """Adds the orbit force and torques on free-joint bodies to ``qfrc``; returns their potential U [J]
    (the compiled form of :func:`rigid_force_torque`, per body: qadr, dadr its free joint's addresses, body
    its id in the model's inertial fields: body_ipos and body_iquat its inertia frame in the body frame,
    body_inertia principal [kg m^2], body_mass kg)."""
    energy = 0.0
    Om = n * normal
    for k in range(qadr.shape[0]):
        qa, da, b = qadr[k], dadr[k], body[k]
        q = qpos[qa + 3 : qa + 7]
        R = np.empty((3, 3))
        quat_to_mat_into(q / np.sqrt(q @ q), R)
        Ri = np.empty((3, 3))
        quat_to_mat_into(body_iquat[b], Ri)
        lever = R @ body_ipos[b]
        omega = R @ qvel[da + 3 : da + 6]
        x_com = qpos[qa : qa + 3] + lever
        v_com = qvel[da : da + 3] + _cross(omega, lever)
        RR = R @ Ri
        I = RR @ np.diag(body_inertia[b]) @ RR.T
        m = body_mass[b]
        xr = radial @ x_com
        xn = normal @ x_com
        tidal = 3 * n * n * xr * radial - n * n * xn * normal
        o = h * Om
        u = v_com + 0.5 * h * tidal
        w = (u - _cross(o, u) + (o @ u) * o) / (1.0 + o @ o)
        F = m * (tidal - 2.0 * _cross(Om, w))
        tau = (
            3 * n * n * _cross(radial, I @ radial)
            - n * n * _cross(normal, I @ normal)
            - _cross(Om, I @ omega)
            - _cross(omega, I @ Om)
            + I @ _cross(omega, Om)
        )
        M = R.T @ (tau + _cross(lever, F))  # the free joint's angular dofs are in the body frame
        for c in range(3):
            qfrc[da + c] += F[c]
            qfrc[da + 3 + c] += M[c]
        energy += (
            m * (-1.5 * n * n * xr * xr + 0.5 * n * n * xn * xn)
            + 1.5 * n * n * (radial @ (I @ radial))
            - 0.5 * n * n * (normal @ (I @ normal))
        )
    return energy
