"""The circular reference orbit's relative-motion field (netsim.laws.orbit, netsim.components.orbit)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from netsim.config import ConfigError
from netsim.config_io import load_config
from netsim.laws import orbit as law
from netsim.verify.orbit import cw_drift, gg_libration, jacobi

ROOT = Path(__file__).resolve().parents[1]


CW_POSITION_TOL = 1e-6  # of each point's largest distance: free points against the CW closed form over one orbit
JACOBI_POINTS_TOL = 1e-8  # of the points' energy scale: the change of their Jacobi integral over one orbit
LIBRATION_PERIOD_TOL = 1e-4  # relative: the dumbbell's pitch period against the pendulum's


def test_orbit_cw_drift_case():
    """Free points over one 800 km orbit match the CW closed form to CW_POSITION_TOL (1.7e-8 measured)."""
    r = cw_drift()
    err = {c.quantity: c.measured for c in r.checks}["position_error_rel"]
    assert err <= CW_POSITION_TOL, f"free points are {err:.3g} of their range off the CW closed form after one orbit"
    n = np.sqrt(3.986004418e14 / (6378137.0 + 800e3) ** 3)  # Kepler: sqrt(mu / a^3)
    assert abs(r.extra["orbit_period_s"] - 2 * np.pi / n) <= 1e-9 * 2 * np.pi / n, r.extra
    assert r.passed, "\n".join(c.line() for c in r.checks if not c.passed)


def test_orbit_jacobi_case():
    """The Jacobi integral (the energy in the rotating frame) of free points holds to JACOBI_POINTS_TOL of their
    energy scale over one orbit; a slowly tumbling box's to 10 h |w| (its Euler step's drift: h = 0.1 s,
    |w| = 3.7e-3 rad/s)."""
    r = jacobi()
    c = {k.quantity: k.measured for k in r.checks}
    assert c["points_jacobi_change_per_energy_scale"] <= JACOBI_POINTS_TOL, (
        f"the points' Jacobi integral changed by {c['points_jacobi_change_per_energy_scale']:.3g} of their energy scale"
    )
    box_tol = 10 * 0.1 * float(np.linalg.norm([0.002, -0.001, 0.003]))
    assert c["tumbling_box_jacobi_change_rel"] <= box_tol, (
        f"the tumbling box's Jacobi integral changed by {c['tumbling_box_jacobi_change_rel']:.3g} of itself "
        f"(tolerance {box_tol:.3g})"
    )
    assert r.passed, "\n".join(c.line() for c in r.checks if not c.passed)


def test_orbit_gg_libration_case():
    """A dumbbell (two 50 kg spheres of 0.1 m radius, 10 m apart) pitched 2 deg in the orbit plane at 800 km
    librates with the pendulum's period for w0 = sqrt(3 (I_t - I_a) / I_t) n and amplitude 4 deg,
    T = 4 K(sin^2 2 deg) / w0 = 3495.7 s, to LIBRATION_PERIOD_TOL."""
    from scipy.special import ellipk

    r = gg_libration()
    n = np.sqrt(3.986004418e14 / (6378137.0 + 800e3) ** 3)
    I_axial = 2 * 0.4 * 50.0 * 0.1**2  # the spheres about the long axis
    I_transverse = 2 * (50.0 * 5.0**2 + 0.4 * 50.0 * 0.1**2)  # about a transverse axis through the centre
    w0 = np.sqrt(3 * (I_transverse - I_axial) / I_transverse) * n
    expected = 4 / w0 * ellipk(np.sin(np.radians(2.0)) ** 2)
    T = {c.quantity: c.measured for c in r.checks}["libration_period_s"]
    err = abs(T - expected) / expected
    assert err <= LIBRATION_PERIOD_TOL, f"libration period {T:.6g} s vs the pendulum's {expected:.6g} s ({err:.2e})"
    assert r.passed, "\n".join(c.line() for c in r.checks if not c.passed)


def test_compiled_rigid_kernel_equals_the_numpy_law():
    """rigid_forces (compiled, on qpos/qvel) gives rigid_force_torque's force, torque and potential to 1e-12."""
    import mujoco

    rng = np.random.default_rng(3)
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    iq = rng.normal(size=4)
    iq /= np.linalg.norm(iq)
    qpos = np.concatenate([rng.normal(size=3) * 5, q])
    qvel = rng.normal(size=6) * 0.01
    ipos, inertia, m, n, h = rng.normal(size=3) * 0.3, np.array([3.0, 5.0, 7.0]), 40.0, 1.1e-3, 0.01
    radial, normal = np.array([0.0, 0.0, 1.0]), np.array([0.0, 1.0, 0.0])
    qfrc = np.zeros(6)
    U = law.rigid_forces(
        qpos,
        qvel,
        np.array([0]),
        np.array([0]),
        np.array([0]),
        ipos[None],
        iq[None],
        inertia[None],
        np.array([m]),
        n,
        radial,
        normal,
        h,
        qfrc,
    )
    R, Ri = np.empty(9), np.empty(9)
    mujoco.mju_quat2Mat(R, q)
    mujoco.mju_quat2Mat(Ri, iq)
    R, Ri = R.reshape(3, 3), Ri.reshape(3, 3)
    lever, omega = R @ ipos, R @ qvel[3:]
    I = (R @ Ri) @ np.diag(inertia) @ (R @ Ri).T
    F, tau, U_ref = law.rigid_force_torque(
        qpos[:3] + lever, qvel[:3] + np.cross(omega, lever), omega, I, m, n, radial, normal, h
    )
    assert np.allclose(qfrc[:3], F, rtol=1e-12, atol=1e-18)
    assert np.allclose(qfrc[3:], R.T @ (tau + np.cross(lever, F)), rtol=1e-12, atol=1e-18)
    assert U == pytest.approx(U_ref, rel=1e-12)


def test_orbit_in_a_tethered_scene_books_the_jacobi_integral(tmp_path):
    """The S3 chaser, tether and a 6 m net in an 800 km orbit frame: the run is clean, its books close (the
    orbit's potential is declared, so the mechanical energy is the Jacobi integral) and the orbit's
    potential is in the log."""
    from netsim.sim.simulate import simulate

    cfg = load_config(
        ROOT / "configs/deploy_tether_22m.yaml",
        ["net.nodes_per_side=7", "winch.control=D6", "sim.duration=1.0", "orbit.enabled=true", "output.progress=false"],
    )
    out = simulate(cfg, tmp_path / "orbit")
    assert out.result.status == "completed", out.result.message
    assert out.metrics["energy_balance_rel_error"] <= 1e-8, out.metrics["energy_balance_rel_error"]
    from netsim.log.reader import read_log

    log = read_log(tmp_path / "orbit/run.mcap")
    assert "orbit" in log.parts and np.all(np.isfinite(log.channel("orbit")["potential_J"]))


def test_orbit_config_refusals():
    with pytest.raises(ConfigError, match="sim.gravity"):
        load_config(ROOT / "configs/deploy_5m.yaml", ["orbit.enabled=true", "sim.gravity=[0,0,-9.81]"])
    with pytest.raises(ConfigError, match="perpendicular"):
        load_config(ROOT / "configs/deploy_5m.yaml", ["orbit.enabled=true", "orbit.normal_axis=[0,0,1]"])
