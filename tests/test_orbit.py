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


@pytest.mark.parametrize("case", [cw_drift, jacobi, gg_libration], ids=["cw_drift", "jacobi", "gg_libration"])
def test_orbit_verify_case(case):
    """cw_drift: free points match the CW closed form over one orbit to 1e-6 (1.7e-8 measured); jacobi: the
    Jacobi integral of free points holds to 1e-8 of its energy scale over one orbit; gg_libration: a rigid
    dumbbell's pitch period is the pendulum's of sqrt(3) n to 1e-4."""
    r = case()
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
    U = law.rigid_forces(qpos, qvel, np.array([0]), np.array([0]), np.array([0]), ipos[None], iq[None], inertia[None],
                         np.array([m]), n, radial, normal, h, qfrc)
    R, Ri = np.empty(9), np.empty(9)
    mujoco.mju_quat2Mat(R, q)
    mujoco.mju_quat2Mat(Ri, iq)
    R, Ri = R.reshape(3, 3), Ri.reshape(3, 3)
    lever, omega = R @ ipos, R @ qvel[3:]
    I = (R @ Ri) @ np.diag(inertia) @ (R @ Ri).T
    F, tau, U_ref = law.rigid_force_torque(qpos[:3] + lever, qvel[:3] + np.cross(omega, lever), omega, I, m, n,
                                           radial, normal, h)
    assert np.allclose(qfrc[:3], F, rtol=1e-12, atol=1e-18)
    assert np.allclose(qfrc[3:], R.T @ (tau + np.cross(lever, F)), rtol=1e-12, atol=1e-18)
    assert U == pytest.approx(U_ref, rel=1e-12)


def test_orbit_in_a_tethered_scene_books_the_jacobi_integral(tmp_path):
    """The S3 chaser, tether and a 6 m net in an 800 km orbit frame: the run is clean, its books close (the
    orbit's potential is declared, so the mechanical energy is the Jacobi integral) and the orbit's
    potential is in the log."""
    from netsim.sim.simulate import simulate

    cfg = load_config(ROOT / "configs/deploy_tether_22m.yaml", [
        "net.nodes_per_side=7", "winch.control=D6", "sim.duration=1.0", "orbit.enabled=true",
        "output.progress=false"])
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
