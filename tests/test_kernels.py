"""The compiled per-step kernels against their readable numpy forms (the test oracles)."""
import numpy as np
import pytest

from netsim.laws.tendon_limit import (MJ_MAXIMP, activate_point_tendons, implicit_row, predictive_damping_gain,
                                      thread_solver_parameters)
from netsim.slender.chain_bending import bending_forces
from netsim.slender.chain_bending import bending_joint

KERNEL_REL_TOL = 1e-12  # same formulas in another order: round-off only


def test_bending_kernel_matches_numpy_form():
    rng = np.random.default_rng(3)
    n = 400
    pa, pb, pc = rng.normal(size=(3, n, 3))
    pc[:50] = pb[:50] + 1e-3 * rng.normal(size=(50, 3))  # short second pieces: inside the fade
    k_b = rng.uniform(0.1, 10.0, n)
    ref1, ref2 = rng.uniform(0.05, 2.0, (2, n))
    fa, fb, fc, energy = bending_forces(pa, pb, pc, k_b, ref1, ref2)
    out = np.zeros((3, 3))
    e_sum = 0.0
    worst = 0.0
    for j in range(n):
        e_sum += bending_joint(pa[j], pb[j], pc[j], k_b[j], ref1[j], ref2[j], out[0], out[1], out[2])
        ref = np.stack([fa[j], fb[j], fc[j]])
        worst = max(worst, float(np.abs(out - ref).max() / max(np.abs(ref).max(), 1e-300)))
    assert worst <= KERNEL_REL_TOL, f"compiled bending forces differ from the numpy form by {worst:.3g} (relative)"
    assert abs(e_sum - energy) <= KERNEL_REL_TOL * abs(energy), f"energy {e_sum!r} against {energy!r}"


@pytest.mark.parametrize("reach_speed", [0.0, 8.0])
def test_predictive_kernel_matches_the_law(reach_speed):
    """Rows the kernel activates are exactly those with x <= 0 < x + h v (and, with a reach v_r, the slack
    ones within h v_r of taut whose b >= 0), with b from predictive_damping_gain; a row predicted before
    and not now gets its normal row back."""
    rng = np.random.default_rng(5)
    K = 50
    h = 1e-3
    rest = rng.uniform(0.5, 1.5, K)
    pos0_a = np.zeros((K, 3))
    direction = rng.normal(size=(K, 3))
    direction /= np.linalg.norm(direction, axis=1, keepdims=True)
    length = rest * rng.uniform(0.98, 1.001, K)
    pos0_b = direction * length[:, None]
    qpos = np.zeros(3 * K)
    qvel = np.zeros(3 * K)
    rate = rng.uniform(-30.0, 30.0, K)
    qvel[:] = (direction * rate[:, None]).ravel()  # end b moves along the tendon at ``rate``
    qadr_a = np.full(K, -1)
    qadr_b = 3 * np.arange(K)
    stiffness = rng.uniform(1e4, 1e6, K)
    damping = rng.uniform(1.0, 100.0, K)
    impedance = rng.uniform(0.5, 0.99, K)
    normal_range = rest.copy()
    normal_solref = rng.normal(size=(K, 2))
    tendon_range = np.zeros((K, 2))
    tendon_solref = normal_solref.copy()
    predicted = np.zeros(K, bool)
    predicted[::7] = True  # some were predicted last step
    was = predicted.copy()
    activate_point_tendons(qpos, qvel, qadr_a, qadr_b, qadr_a, qadr_b, pos0_a, pos0_b, rest, stiffness, damping, h,
                           impedance, normal_range, normal_solref, np.ones(K, bool), predicted, np.arange(K),
                           tendon_range, tendon_solref, reach_speed)
    b = predictive_damping_gain(length - rest, rate, stiffness, damping, h, reach_speed)
    now = (length - rest <= 0) & ~np.isnan(b)
    assert np.array_equal(predicted, now)
    assert np.all(b[now] >= 0), "a row with negative damping gain (MuJoCo replaces a mixed solref)"
    x = length - rest
    reach_only = now & ~(x + h * rate > 0)
    if reach_speed > 0:
        assert reach_only.any() and np.all(x[reach_only] > -h * reach_speed)
        assert (reach_only & (rate < 0)).any()  # a thread going slacker: b > 1/h
    else:
        assert not reach_only.any()
    np.testing.assert_allclose(tendon_solref[now, 1], -b[now] * impedance[now], rtol=KERNEL_REL_TOL)
    np.testing.assert_allclose(tendon_range[now, 1], length[now] * (1 - 1e-13), rtol=KERNEL_REL_TOL)
    back = was & ~now
    assert back.any()
    np.testing.assert_array_equal(tendon_range[back, 1], normal_range[back])
    np.testing.assert_array_equal(tendon_solref[back], normal_solref[back])


def test_implicit_row_matches_thread_mapping():
    rng = np.random.default_rng(7)
    h = 1e-3
    for _ in range(200):
        K, C, w = rng.uniform(1e2, 1e6), rng.uniform(0.0, 200.0), rng.uniform(1.0, 100.0)
        solref, solimp = np.zeros(2), np.zeros(5)
        d = implicit_row(K, C, w, h, solref, solimp)
        if d > MJ_MAXIMP:
            continue
        ref_solref, ref_solimp = thread_solver_parameters("implicit", np.array([K]), np.array([C]), np.array([w]), h)
        np.testing.assert_allclose(solref, ref_solref[0], rtol=KERNEL_REL_TOL)
        np.testing.assert_allclose(solimp[:2], ref_solimp[0, :2], rtol=KERNEL_REL_TOL)


def test_implicit_row_caps_a_spring_too_stiff_for_the_step():
    """A spring whose row would need d > mjMAXIMP gets the stiffest representable row (d = mjMAXIMP)
    with a consistent effective stiffness, never an impedance MuJoCo would clamp silently."""
    solref, solimp = np.zeros(2), np.zeros(5)
    w, h = 100.0, 1e-3
    d = implicit_row(1e9, 0.0, w, h, solref, solimp)
    assert d == MJ_MAXIMP and solimp[0] == MJ_MAXIMP
    R = w * (1 - d) / d
    K_eff = 1.0 / (h * R) / h
    np.testing.assert_allclose(solref, [-K_eff * d * R, -d / h], rtol=KERNEL_REL_TOL)


def test_quaternion_helpers_match_mujoco():
    """netsim.laws.quaternion (the one helper) against MuJoCo's own conversions."""
    import mujoco

    from netsim.laws.quaternion import euler_xyz_to_quat, quat_mul, quat_to_matrix

    rng = np.random.default_rng(3)
    for _ in range(20):
        euler = rng.uniform(-180, 180, 3)
        q_ref = np.empty(4)
        mujoco.mju_euler2Quat(q_ref, np.deg2rad(euler), "xyz")
        q = euler_xyz_to_quat(euler)
        # the Euler conversion is bit-identical (a target's initial attitude comes from it)
        assert np.array_equal(q, q_ref), (euler, q, q_ref)
        R_ref = np.empty(9)
        mujoco.mju_quat2Mat(R_ref, q_ref)
        assert np.allclose(quat_to_matrix(q), R_ref.reshape(3, 3), rtol=0, atol=1e-15)
        b = rng.normal(size=4)
        b /= np.linalg.norm(b)
        ab_ref = np.empty(4)
        mujoco.mju_mulQuat(ab_ref, q_ref, b)
        assert np.allclose(quat_mul(q_ref, b), ab_ref, atol=1e-14)
