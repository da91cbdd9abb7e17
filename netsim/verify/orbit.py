"""Orbit verification cases (netsim.laws.orbit, netsim.components.orbit): free bodies in the frame of a
circular 800 km orbit, stepped by MuJoCo with the orbit component's forces, against closed forms.

- cw_drift: free points (radial offset, along-track and radial velocities, out of plane) follow the
  Clohessy-Wiltshire closed form over one orbit;
- jacobi: a free, undamped set (points and a tumbling rigid body) keeps its Jacobi integral KE + U;
- gg_libration: a rigid dumbbell pitching in the orbital plane librates with the pendulum period of
  omega_0 = sqrt(3 (I_y - I_x) / I_z) n (2 pi / (sqrt(3) n) for the ideal dumbbell).

MuJoCo's qvel is a half step behind its qpos (semi-implicit Euler is the leapfrog, netsim.laws.orbit),
so each case starts qvel at v(-h/2) of the closed form and measures kinetic energy with the step's
synchronised velocity (v_{n-1/2} + v_{n+1/2}) / 2.
"""

from __future__ import annotations

import mujoco
import numpy as np

from netsim.config import OrbitConfig
from netsim.laws.orbit import cw_state, mean_motion
from netsim.verify.checks import CaseResult, Check

ALTITUDE_M = 800e3
RADIAL, ALONG, NORMAL = np.eye(3)  # the cases' scene axes are the CW axes (radial, along-track, normal)


def _scene(points: list[float], rigid: list[dict], h: float):
    """A zero-gravity scene: point bodies on three world slides (masses ``points``) and free rigid bodies
    (``rigid``: dicts of geoms), with the orbit component bound to it."""
    from netsim.components.orbit import OrbitComponent

    spec = mujoco.MjSpec()
    spec.option.timestep = h
    spec.option.gravity = [0.0, 0.0, 0.0]
    spec.option.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
    for k, m in enumerate(points):
        b = spec.worldbody.add_body(name=f"p{k}")
        for axis in np.eye(3):
            b.add_joint(type=mujoco.mjtJoint.mjJNT_SLIDE, axis=list(axis))
        b.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[0.05, 0, 0], mass=m)
    for k, r in enumerate(rigid):
        b = spec.worldbody.add_body(name=f"r{k}")
        b.add_freejoint()
        for g in r["geoms"]:
            b.add_geom(**g)
    model = spec.compile()
    data = mujoco.MjData(model)
    orbit = OrbitComponent(
        OrbitConfig(enabled=True, altitude=ALTITUDE_M, radial_axis=tuple(RADIAL), normal_axis=tuple(NORMAL)), h
    )
    orbit.bind(model, data)
    return model, data, orbit


def _step(model, data, orbit) -> None:
    data.qfrc_applied[:] = 0.0
    orbit.before_step(None)
    mujoco.mj_step(model, data)


def _kinetic_energy(model, data, qvel) -> float:
    Mv = np.empty(model.nv)
    mujoco.mj_mulM(model, data, Mv, qvel)
    return 0.5 * float(qvel @ Mv)


def cw_drift(timestep: float = 0.1) -> CaseResult:
    """Three free points over one orbit against the CW closed form: the largest position error relative
    to each point's largest distance from the origin (<= 1e-6)."""
    n = mean_motion(ALTITUDE_M)
    T = 2 * np.pi / n
    h = timestep
    starts = [
        (np.array([10.0, 0.0, 0.0]), np.array([0.0, -2 * n * 10.0 * 0.9, 0.0])),  # near the drift-free ellipse
        (np.array([0.0, 5.0, 0.0]), np.array([0.01, 0.0, 0.0])),
        (np.array([2.0, -3.0, 4.0]), np.array([0.0, 0.0, 0.005])),
    ]
    model, data, orbit = _scene([1.0, 2.0, 5.0], [], h)
    for k, (x0, v0) in enumerate(starts):
        data.qpos[3 * k : 3 * k + 3] = x0
        data.qvel[3 * k : 3 * k + 3] = cw_state(-0.5 * h, x0, v0, n)[1]  # qvel is v_{-1/2}
    steps = int(round(T / h))
    for _ in range(steps):
        _step(model, data, orbit)
    worst = 0.0
    for k, (x0, v0) in enumerate(starts):
        exact = cw_state(steps * h, x0, v0, n)[0]
        ts = np.linspace(0.0, T, 400)
        scale = max(np.linalg.norm(cw_state(t, x0, v0, n)[0]) for t in ts)
        worst = max(worst, float(np.linalg.norm(data.qpos[3 * k : 3 * k + 3] - exact) / scale))
    return CaseResult(
        description=f"free points over one orbit (800 km, n = {n:.4e} rad/s, {steps} steps of {h:g} s) vs the CW closed form",
        checks=[Check("position_error_rel", worst, None, abs_tol=1e-6)],
        extra={"mean_motion_rad_s": n, "orbit_period_s": T},
    )


def _jacobi_drift(points, rigid, init, h: float, steps: int) -> tuple[float, float, float]:
    """(largest |J - J0|, J0, the energy scale max KE + max |U|) [J] of a free set over ``steps``, sampled
    every 50 steps: J at the start of a step, with its synchronised velocity, its potential and its mass
    matrix (mj_step's forward pass leaves M(q_n) in the data)."""
    model, data, orbit = _scene(points, rigid, h)
    init(data)
    J_list, KE, U = [], [], []
    for k in range(steps):
        sample = k % 50 == 0
        if sample:
            U0, prev = orbit.potential_now(), data.qvel.copy()
        _step(model, data, orbit)
        if sample:
            KE.append(_kinetic_energy(model, data, 0.5 * (prev + data.qvel)))
            U.append(U0)
            J_list.append(KE[-1] + U0)
    J = np.array(J_list)
    return float(np.abs(J - J[0]).max()), float(J[0]), float(max(KE) + np.abs(U).max())


def jacobi(timestep: float = 0.1) -> CaseResult:
    """Over one orbit, free and undamped: three points (the net's bodies are points) keep their Jacobi
    integral KE + U (U the orbit component's potential) to 1e-8 of its energy scale, the largest KE plus
    the largest |U| (J itself is a difference of the two: for these points J0 is 1/75 of either, and any
    J0 can be made as small as one likes by the choice of start); the error is second order, (h n)^2
    (0.2 s: 4.3e-9, 0.1 s: 1.1e-9). A slowly tumbling rigid box keeps its own to 10 h |w| of J0, the bound
    of MuJoCo's explicit gyroscopic term (its Euler step is first order in h |w| for a rotating rigid
    body, with or without the orbit)."""
    n = mean_motion(ALTITUDE_M)
    h = timestep
    steps = int(round(2 * np.pi / n / h))

    def points(data):
        data.qpos[0:9] = [8.0, 1.0, -2.0, -4.0, 6.0, 3.0, 0.5, -7.0, 2.0]
        data.qvel[0:9] = [0.002, -0.01, 0.001, -0.003, 0.008, -0.002, 0.0, 0.004, -0.003]

    omega = np.array([0.002, -0.001, 0.003])  # rad/s in the body frame: a slow tumble

    def tumbling_box(data):
        data.qpos[0:3] = [3.0, -5.0, 1.0]
        q = np.array([np.cos(0.3), np.sin(0.3) * 0.6, np.sin(0.3) * 0.8, 0.0])
        data.qpos[3:7] = q / np.linalg.norm(q)
        data.qvel[0:6] = [0.001, 0.004, -0.002, *omega]

    box = {"geoms": [{"type": mujoco.mjtGeom.mjGEOM_BOX, "size": [1.5, 0.6, 0.3], "mass": 200.0}]}
    drift_points, J_points, scale_points = _jacobi_drift([1.0, 3.0, 0.5], [], points, h, steps)
    drift_box, J_box, _ = _jacobi_drift([], [box], tumbling_box, h, steps)
    return CaseResult(
        description=f"free, undamped bodies over one orbit ({steps} steps of {h:g} s)",
        checks=[
            Check("points_jacobi_change_per_energy_scale", drift_points / scale_points, None, abs_tol=1e-8),
            Check(
                "tumbling_box_jacobi_change_rel",
                drift_box / abs(J_box),
                None,
                abs_tol=10 * h * float(np.linalg.norm(omega)),
            ),
        ],
        extra={
            "points_jacobi_J": J_points,
            "points_energy_scale_J": scale_points,
            "points_jacobi_change_rel_J0": drift_points / abs(J_points),
            "box_jacobi_J": J_box,
        },
    )


def gg_libration(timestep: float = 0.5, pitch_deg: float = 2.0) -> CaseResult:
    """A rigid dumbbell (two 50 kg spheres 10 m apart) pitched ``pitch_deg`` from the radial in the orbital
    plane, released at rest in the frame: its pitch period against the pendulum's, phi'' = -w0^2 sin(phi),
    phi = 2 pitch, w0 = sqrt(3 (I_y - I_x) / I_z) n (the ideal dumbbell: sqrt(3) n), to 1e-4."""
    from scipy.special import ellipk

    n = mean_motion(ALTITUDE_M)
    h = timestep
    sphere = {"type": mujoco.mjtGeom.mjGEOM_SPHERE, "size": [0.1, 0, 0], "mass": 50.0}
    dumbbell = {"geoms": [{**sphere, "pos": [5.0, 0, 0]}, {**sphere, "pos": [-5.0, 0, 0]}]}
    model, data, orbit = _scene([], [dumbbell], h)
    th0 = np.radians(pitch_deg)
    data.qpos[3:7] = [np.cos(th0 / 2), 0.0, 0.0, np.sin(th0 / 2)]  # about the normal (z)
    mujoco.mj_forward(model, data)
    Ixx, Iyy, Izz = sorted(model.body_inertia[1])  # the long axis has the least
    w0 = np.sqrt(3.0 * (Izz - Ixx) / Iyy) * n
    expected = 4.0 / w0 * ellipk(np.sin(th0) ** 2)  # pendulum of amplitude phi0 = 2 th0: T = 4 K(sin^2(phi0/2)) / w0
    R = np.empty(9)
    pitch_list, time_list = [], []
    for k in range(int(3.2 * expected / h)):
        _step(model, data, orbit)
        mujoco.mju_quat2Mat(R, data.qpos[3:7])
        axis = R.reshape(3, 3)[:, 0]
        pitch_list.append(np.arctan2(axis @ ALONG, axis @ RADIAL))
        time_list.append((k + 1) * h)
    pitch, times = np.array(pitch_list), np.array(time_list)
    down = np.flatnonzero((pitch[:-1] > 0) & (pitch[1:] <= 0))
    crossings = times[down] + h * pitch[down] / (pitch[down] - pitch[down + 1])
    period = float(np.diff(crossings).mean()) if crossings.size >= 2 else float("nan")
    return CaseResult(
        description=f"rigid dumbbell pitching {pitch_deg:g} deg in the orbital plane (800 km, {h:g} s steps)",
        checks=[Check("libration_period_s", period, float(expected), rel_tol=1e-4, unit="s")],
        extra={
            "ideal_dumbbell_period_s": float(2 * np.pi / (np.sqrt(3) * n)),
            "periods_measured": int(crossings.size - 1),
        },
    )
