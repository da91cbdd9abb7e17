"""The compiled per-step kernels against their readable numpy forms (the test oracles)."""

import numpy as np
import pytest

from netsim.components.thread_rows import (
    LIMIT_TENDON,
    MISSED_STRETCH_TOL_M,
    activate_point_tendons,
    offer_missed_rows,
    write_reach_references,
)
from netsim.laws.tendon_limit import (
    MJ_MAXIMP,
    implicit_row,
    predictive_reference,
    predictive_rows,
    thread_solver_parameters,
    turning_stretch,
)
from netsim.slender.chain_bending import bending_forces, bending_joint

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


@pytest.mark.parametrize("reach_speed,turning", [(0.0, False), (8.0, False), (8.0, True)])
def test_predictive_kernel_matches_the_law(reach_speed, turning):
    """Rows the kernel activates are exactly those with x <= 0 < x + h v (and, with a reach v_r, every
    slack one with x + h (v + v_r) > 0, still ones included), with b from predictive_rows where b >= 0 and no
    damping term where none expresses the law; a row predicted before and not now gets its normal row
    back. The references written between the half-steps are predictive_reference's. With turning, x is
    x + q everywhere (q = turning_stretch: the ends also move across the chord), and every row not offered
    has its range lowered by q."""
    rng = np.random.default_rng(5)
    K = 60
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
    rate[::5] = 0.0  # still threads (the knots of a cinched mouth)
    w = direction * rate[:, None]  # end b moves along the tendon at ``rate``
    if turning:  # every third also across it, up to 150 m/s: q up to ~1e-2 m, as large as the slacks (2e-2 m)
        side = np.random.default_rng(6)  # its own stream: the other draws stay those of the cases above
        across = np.cross(direction, side.normal(size=(K, 3)))
        across /= np.linalg.norm(across, axis=1, keepdims=True)
        w[1::3] += across[1::3] * side.uniform(0.0, 150.0, K)[1::3, None]
    qvel[:] = w.ravel()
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
    x0, v0, turn = np.zeros(K), np.zeros(K), np.full(K, -1.0)
    activate_point_tendons(
        qpos,
        qvel,
        qadr_a,
        qadr_b,
        qadr_a,
        qadr_b,
        pos0_a,
        pos0_b,
        rest,
        stiffness,
        damping,
        h,
        impedance,
        normal_range,
        normal_solref,
        np.ones(K, bool),
        predicted,
        np.arange(K),
        tendon_range,
        tendon_solref,
        reach_speed,
        x0,
        v0,
        turning,
        turn,
    )
    q = turning_stretch(pos0_b, w, h) if turning else np.zeros(K)
    np.testing.assert_allclose(turn, q, rtol=KERNEL_REL_TOL, atol=1e-18)
    if turning:
        assert q.max() > 1e-4, "the turning term is too small here to tell anything"
    x = length - rest + q
    now, b = predictive_rows(x, rate, stiffness, damping, h, reach_speed)
    assert np.array_equal(predicted, now)
    folded = now & ~np.isnan(b)
    assert np.all(b[folded] >= 0), "a row with negative damping gain (MuJoCo replaces a mixed solref)"
    reach_only = now & ~(x + h * rate > 0)
    if reach_speed > 0:
        assert reach_only.any() and np.all(x[reach_only] + h * (rate[reach_only] + reach_speed) > 0)
    if reach_speed > 0 and not turning:  # each kind of reach row is drawn (the turning case redraws a third)
        assert (reach_only & (rate < 0)).any()  # a thread going slacker: b > 1/h
        assert (reach_only & (rate == 0)).any() and np.all(np.isnan(b[now & (rate == 0)]))  # still ones
        assert (now & np.isnan(b) & (rate > 0)).any()  # approaching too slowly for b >= 0
    elif reach_speed == 0:
        assert not reach_only.any() and np.array_equal(folded, now)
    np.testing.assert_allclose(tendon_solref[folded, 1], -b[folded] * impedance[folded], rtol=KERNEL_REL_TOL)
    np.testing.assert_array_equal(tendon_solref[now & ~folded], 0.0)
    np.testing.assert_allclose(tendon_range[now, 1], length[now] * (1 - 1e-13), rtol=KERNEL_REL_TOL)
    np.testing.assert_allclose(x0[now], x[now], rtol=KERNEL_REL_TOL, atol=1e-15)
    np.testing.assert_allclose(v0[now], rate[now], rtol=KERNEL_REL_TOL, atol=1e-12)
    back = was & ~now
    assert back.any()
    np.testing.assert_allclose(tendon_range[back, 1], (normal_range - q)[back], rtol=KERNEL_REL_TOL)
    np.testing.assert_array_equal(tendon_solref[back], normal_solref[back])
    if turning:  # every row not offered reads x + q: its range is lowered by q
        np.testing.assert_allclose(tendon_range[~now, 1], (normal_range - q)[~now], rtol=KERNEL_REL_TOL)
        assert (now & (length - rest + h * (rate + reach_speed) <= 0)).any(), "no row that only q offers"

    # the references: one limit row per offered tendon among other rows, in scrambled order
    ids = np.concatenate([np.nonzero(now)[0], np.arange(K)])
    types = np.concatenate([np.full(now.sum(), LIMIT_TENDON), np.full(K, LIMIT_TENDON + 1)])
    order = rng.permutation(ids.size)
    ids, types = ids[order], types[order]
    aref = np.full(ids.size, -7.0)
    written = write_reach_references(
        ids.size, types, ids, aref, LIMIT_TENDON, np.arange(K), predicted, x0, v0, stiffness, damping, h
    )
    assert written == now.sum()
    rows = types == LIMIT_TENDON
    np.testing.assert_allclose(
        aref[rows], predictive_reference(x, rate, stiffness, damping, h)[ids[rows]], rtol=KERNEL_REL_TOL
    )
    assert np.all(aref[~rows] == -7.0), "a row of another kind was written"
    # where b >= 0 the reference is the one the row's own solref gives: a_ref = b v
    np.testing.assert_allclose(
        predictive_reference(x, rate, stiffness, damping, h)[folded], (b * rate)[folded], rtol=1e-9, atol=1e-9
    )


def test_limit_tendon_row_type_is_mujocos():
    import mujoco

    assert LIMIT_TENDON == int(mujoco.mjtConstraint.mjCNSTR_LIMIT_TENDON)


def test_elliptic_cone_value_is_mujocos():
    import mujoco

    from netsim.contact.speculative import ELLIPTIC_CONE

    assert ELLIPTIC_CONE == int(mujoco.mjtCone.mjCONE_ELLIPTIC)


def test_missed_rows_are_the_slack_started_unrowed_threads_ending_taut():
    """offer_missed_rows offers a row exactly to the eligible threads that started the step slack, had no
    row and end it stretched beyond the tolerance, with the range of their start length (a hair below)
    and no solref term, once their springs hold more than the energy tolerance; every other thread's fields
    are left as they were."""
    rng = np.random.default_rng(11)
    K = 80
    rest = rng.uniform(0.5, 1.5, K)
    direction = rng.normal(size=(K, 3))
    direction /= np.linalg.norm(direction, axis=1, keepdims=True)
    end_stretch = rng.uniform(-1e-3, 1e-3, K)
    end_stretch[:4] = 0.5 * MISSED_STRETCH_TOL_M  # within the tolerance: not a miss
    qpos = (direction * (rest + end_stretch)[:, None]).ravel()
    qadr_a, qadr_b = np.full(K, -1), 3 * np.arange(K)
    start_stretch = rng.uniform(-1e-3, 1e-3, K)  # the predicted stretch x + q of the step's start
    start_turn = rng.uniform(0.0, 1e-4, K)  # its turning part q (the start length is rest + x)
    eligible = rng.random(K) > 0.1
    predicted = rng.random(K) > 0.7
    tendon_range = np.full((K, 2), 7.0)
    tendon_solref = np.full((K, 2), -3.0)
    miss = eligible & ~predicted & (start_stretch <= 0) & (end_stretch > MISSED_STRETCH_TOL_M)
    was = predicted.copy()
    stiffness = rng.uniform(1e4, 1e5, K)
    missed_energy = float((0.5 * stiffness * end_stretch**2)[miss].sum())
    args = (qpos, qadr_a, qadr_b, np.zeros((K, 3)), np.zeros((K, 3)), rest, stiffness, eligible)
    fields = (np.arange(K), tendon_range, tendon_solref, np.zeros(K))
    # springs holding no more than the energy tolerance let the step stand: nothing is offered or written
    n = offer_missed_rows(
        *args, predicted, start_stretch, start_turn, MISSED_STRETCH_TOL_M, 1.001 * missed_energy, *fields
    )
    assert n == 0 and np.array_equal(predicted, was)
    assert np.all(tendon_range == 7.0) and np.all(tendon_solref == -3.0)
    n = offer_missed_rows(
        *args, predicted, start_stretch, start_turn, MISSED_STRETCH_TOL_M, 0.999 * missed_energy, *fields
    )
    assert n == miss.sum() and n > 0
    np.testing.assert_array_equal(predicted, was | miss)
    np.testing.assert_allclose(
        tendon_range[miss, 1], (rest + start_stretch - start_turn)[miss] * (1 - 1e-13), rtol=KERNEL_REL_TOL
    )
    np.testing.assert_array_equal(tendon_solref[miss], 0.0)
    np.testing.assert_array_equal(tendon_range[~miss], 7.0)
    np.testing.assert_array_equal(tendon_solref[~miss], -3.0)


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


CAPPED_ROW_TOL = 1e-6  # relative, on the stretch one MuJoCo step leaves (solver round-off: 3e-10 measured)


def test_implicit_row_caps_a_spring_too_stiff_for_the_step():
    """A spring whose row would need d > mjMAXIMP gets the stiffest representable row (d = mjMAXIMP = 0.9999)
    with a consistent effective stiffness, never an impedance MuJoCo would clamp silently: in MuJoCo, a
    0.01 kg body on a 1e9 N/m undamped tendon limit (h = 1 ms, so h^2 K / m = 1e5 wants d = 0.99999) ends
    the step with the stretch backward Euler leaves for the stiffness that d = 0.9999 represents,
    (1 - 0.9999) (x + h v): it is rigid to 1e-4. (The uncapped stiffness with d = 0.9999 would overshoot to
    -9 (x + h v).)"""
    import mujoco

    h, mass, x0, v0 = 1e-3, 0.01, 1e-3, 0.05
    m = mujoco.MjModel.from_xml_string(f"""<mujoco><option timestep="{h}" gravity="0 0 0" integrator="Euler"/>
      <worldbody><site name="a"/><body name="b" pos="1 0 0"><joint type="slide" axis="1 0 0"/>
        <inertial pos="0 0 0" mass="{mass}" diaginertia="1e-6 1e-6 1e-6"/><site name="b"/></body></worldbody>
      <tendon><spatial limited="true" range="0 1"><site site="a"/><site site="b"/></spatial></tendon></mujoco>""")
    w = float(m.tendon_invweight0[0])
    assert abs(w - 1.0 / mass) <= 1e-12 / mass, w
    solref, solimp = np.zeros(2), np.array([0.0, 0.0, 1e-3, 0.5, 2.0])
    d = implicit_row(1e9, 0.0, w, h, solref, solimp)
    assert d == MJ_MAXIMP == 0.9999 and solimp[0] == solimp[1] == MJ_MAXIMP, (d, solimp)
    m.tendon_solref_lim[0], m.tendon_solimp_lim[0] = solref, solimp
    data = mujoco.MjData(m)
    data.qpos[0], data.qvel[0] = x0, v0  # the tendon 1 m + x0 long, opening at v0
    mujoco.mj_step(m, data)
    mujoco.mj_forward(m, data)
    stretch, expected = data.ten_length[0] - 1.0, (1 - 0.9999) * (x0 + h * v0)
    assert abs(stretch - expected) <= CAPPED_ROW_TOL * expected, (
        f"the capped row leaves a stretch of {stretch:.6g} m, backward Euler at d = 0.9999 leaves {expected:.6g} m"
    )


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
