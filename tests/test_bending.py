"""Threads that bend (docs/models/bending.md#augmented-model, netsim/slender/beam.py): the beam element's forces against its
energy, its damping against the second law, the spec's cantilever, the zero-bending equivalence and
S1c's books with bending on."""

from __future__ import annotations

import numpy as np
import pytest

from netsim.laws.quaternion import quat_mul, quat_to_matrix
from netsim.slender.beam import beam_forces

FD_TOL = 1e-8  # |f - (-grad U)| by central differences at eps 1e-6, relative to max |f|
ROUND_OFF = 1e-12  # net force and moment of an internal force system, N and N m
RIGIDITY_REL_TOL = 1e-12  # a beam element's 2 EI / l0 against the hand-computed value: round-off


def _chain(rng, n=3):
    """Three knots on the x axis, each with slides (qpos 7k..7k+2) and a rotor (quaternion 7k+3..7k+6),
    at a random bent, spinning state."""
    links = np.array([[k, k + 1] for k in range(n - 1)])
    pos0 = np.array([[float(k), 0.0, 0.0] for k in range(n)])
    qadr, dadr = 7 * np.arange(n), 6 * np.arange(n)
    qpos, qvel = np.zeros(7 * n), rng.normal(size=6 * n)
    for k in range(n):
        qpos[7 * k : 7 * k + 3] = rng.normal(scale=0.1, size=3)
        q = np.r_[1.0, rng.normal(scale=0.2, size=3)]
        qpos[7 * k + 3 : 7 * k + 7] = q / np.linalg.norm(q)
    tangent = np.tile([1.0, 0.0, 0.0], (n - 1, 1))
    return (
        dict(
            links=links,
            node_qadr=qadr,
            node_dadr=dadr,
            node_pos0=pos0,
            rot_qadr=qadr + 3,
            rot_dadr=dadr + 3,
            tan_i=tangent,
            tan_j=tangent.copy(),
        ),
        qpos,
        qvel,
    )


def _forces(layout, qpos, qvel, k2, beta, fade):
    f = np.zeros(len(qvel))
    U = beam_forces(
        qpos,
        qvel,
        f,
        layout["links"],
        layout["node_qadr"],
        layout["node_dadr"],
        layout["node_pos0"],
        layout["rot_qadr"],
        layout["rot_dadr"],
        layout["tan_i"],
        layout["tan_j"],
        k2,
        beta,
        fade,
    )
    return U, f


@pytest.mark.parametrize("fade", [0.0, 1.2])  # no fade; every chord inside the fade (its own gradient term)
def test_beam_forces_are_the_energy_gradient(fade):
    rng = np.random.default_rng(0)
    layout, qpos, _ = _chain(rng)
    k2, beta, fades = np.array([2.0, 3.0]), np.zeros(2), np.full(2, fade)
    U, f = _forces(layout, qpos, np.zeros(18), k2, beta, fades)
    num = np.zeros(18)
    eps = 1e-6
    for k in range(3):
        for c in range(3):
            qp, qm = qpos.copy(), qpos.copy()
            qp[7 * k + c] += eps
            qm[7 * k + c] -= eps
            num[6 * k + c] = -(
                _forces(layout, qp, np.zeros(18), k2, beta, fades)[0]
                - _forces(layout, qm, np.zeros(18), k2, beta, fades)[0]
            ) / (2 * eps)
            # a rotor turned about its own axis c (MuJoCo's ball dofs are body-frame)
            dq = np.zeros(4)
            dq[0], dq[1 + c] = np.cos(eps / 2), np.sin(eps / 2)
            dqm = dq * [1, -1, -1, -1]
            qp, qm = qpos.copy(), qpos.copy()
            qp[7 * k + 3 : 7 * k + 7] = quat_mul(qpos[7 * k + 3 : 7 * k + 7], dq)
            qm[7 * k + 3 : 7 * k + 7] = quat_mul(qpos[7 * k + 3 : 7 * k + 7], dqm)
            num[6 * k + 3 + c] = -(
                _forces(layout, qp, np.zeros(18), k2, beta, fades)[0]
                - _forces(layout, qm, np.zeros(18), k2, beta, fades)[0]
            ) / (2 * eps)
    err = np.abs(f - num).max() / np.abs(f).max()
    assert U > 0 and err <= FD_TOL, f"forces differ from -grad U by {err:.2e} of max |f| (U = {U:.4g} J)"


def test_beam_damping_dissipates_and_spares_rigid_motion():
    """The damping forces are -D qvel with D symmetric positive semi-definite (power <= 0 for any
    motion), they vanish for a rigid motion of the bent chain, and with the elastic forces they have
    no net force or moment (momentum and angular momentum are kept)."""
    rng = np.random.default_rng(1)
    layout, qpos, qvel = _chain(rng)
    k2, beta, fade = np.array([2.0, 3.0]), np.array([0.1, 0.2]), np.full(2, 0.5)
    _, f_el = _forces(layout, qpos, np.zeros(18), k2, beta, fade)
    D = np.zeros((18, 18))
    for c in range(18):
        unit = np.zeros(18)
        unit[c] = 1.0
        D[:, c] = -(_forces(layout, qpos, unit, k2, beta, fade)[1] - f_el)
    assert np.abs(D - D.T).max() <= 1e-12 * np.abs(D).max(), "the damping matrix is not symmetric"
    assert np.linalg.eigvalsh(0.5 * (D + D.T)).min() >= -1e-12 * np.abs(D).max(), "damping can do positive work"
    V, Om = rng.normal(size=3), rng.normal(size=3)
    rigid = np.zeros(18)
    for k in range(3):
        rigid[6 * k : 6 * k + 3] = V + np.cross(Om, layout["node_pos0"][k] + qpos[7 * k : 7 * k + 3])
        rigid[6 * k + 3 : 6 * k + 6] = quat_to_matrix(qpos[7 * k + 3 : 7 * k + 7]).T @ Om
    assert np.abs(D @ rigid).max() <= 1e-12 * np.abs(D).max(), "a rigid motion of the bent chain is damped"
    total = f_el - D @ qvel
    F = sum(total[6 * k : 6 * k + 3] for k in range(3))
    M = sum(
        np.cross(layout["node_pos0"][k] + qpos[7 * k : 7 * k + 3], total[6 * k : 6 * k + 3])
        + quat_to_matrix(qpos[7 * k + 3 : 7 * k + 7]) @ total[6 * k + 3 : 6 * k + 6]
        for k in range(3)
    )
    assert np.abs(F).max() <= ROUND_OFF and np.abs(M).max() <= ROUND_OFF, (F, M)


CANTILEVER_TOL = 0.01  # relative: the lumped cantilever's tip deflection against Euler-Bernoulli
EQUIVALENCE_TOL_M = 1e-9  # position RMSE of the augmented model at EI = 0 against the standard one (round-off)


def test_cantilever_within_one_percent_of_euler_bernoulli():
    """A 0.5 m aluminium rod (r = 1 cm, E = 69 GPa, 2700 kg/m^3) clamped at one end, under its own weight and
    262 N at the tip: delta = P L^3 / (3 EI) + w L^4 / (8 EI) = 0.020264 m (EI = E pi r^4 / 4 = 541.9 N m^2)."""
    from netsim.verify.bending import cantilever

    case = cantilever()
    EI = 69e9 * np.pi * 0.01**4 / 4
    w = 2700.0 * np.pi * 0.01**2 * 9.81  # N/m
    expected = 262.0 * 0.5**3 / (3 * EI) + w * 0.5**4 / (8 * EI)
    delta = {c.quantity: c.measured for c in case.checks}["tip_deflection_m"]
    err = abs(delta - expected) / expected
    assert err <= CANTILEVER_TOL, (
        f"tip deflection {delta:.6g} m vs Euler-Bernoulli {expected:.6g} m ({100 * err:.3g} %)"
    )
    assert case.passed, "; ".join(c.line() for c in case.checks)


def test_zero_bending_is_the_standard_model():
    from netsim.verify.bending import bending_zero_equivalence

    case = bending_zero_equivalence()
    rmse = {c.quantity: c.measured for c in case.checks}["max_rmse_pos_m"]
    assert rmse <= EQUIVALENCE_TOL_M, (
        f"at EI = 0 the augmented model departs from the standard one by {rmse:.3g} m RMSE"
    )
    assert case.passed, "; ".join(c.line() for c in case.checks)
    assert case.extra["dofs_augmented"] == 2 * case.extra["dofs_standard"], case.extra  # the rotors are there


@pytest.fixture(scope="module")
def s1c_runs(tmp_path_factory):
    from netsim import simulate
    from netsim.config_io import load_config

    out = {}
    for model in ("none", "solid_rod"):
        cfg = load_config(
            None,
            [
                "net.nodes_per_side=11",
                "net.mesh_length=0.5",
                "net.corner_thread_length=0.7071",
                "sim.duration=3",
                "sim.timestep=1e-3",
                "sim.thread_law=predictive",
                "output.period=0.01",
                f"net.bending={model}",
            ],
        )
        out[model] = simulate(cfg, tmp_path_factory.mktemp(model), progress=False).metrics
    return out


def test_s1c_books_close_with_bending(s1c_runs):
    """docs/models/bending.md#augmented-model on S1c at 1e-3 s: with solid-rod threads the work-energy balance closes to <= 1e-5
    E0, the mechanical energy (the bending energy included) never rises by more than 1e-3 E0, and
    momentum is kept to round-off."""
    m = s1c_runs["solid_rod"]
    assert m["status"] == "completed", m["message"]
    assert m["energy_balance_rel_error"] <= 1e-5, f"balance {m['energy_balance_rel_error']:.2e} E0"
    assert m["mechanical_energy_max_rise_rel"] <= 1e-3, (
        f"mechanical energy rose {m['mechanical_energy_max_rise_rel']:.2e} E0"
    )
    assert m["momentum_drift_rel"] <= 1e-12, f"momentum drift {m['momentum_drift_rel']:.2e}"


def test_bending_opens_the_mouth_faster(s1c_runs):
    """The source's finding (docs/models/bending.md#augmented-model): with bending the mouth stays convex and the area grows
    faster. S1c at 1e-3 s, measured: A_max / L^2 0.991 at 2.56 s with solid-rod threads, 0.942 at
    3.0 s (the end) without."""
    a, b = s1c_runs["none"], s1c_runs["solid_rod"]
    assert b["mouth_area_max_ratio"] > a["mouth_area_max_ratio"] + 0.02, (
        a["mouth_area_max_ratio"],
        b["mouth_area_max_ratio"],
    )
    assert b["time_of_max_area_s"] < a["time_of_max_area_s"] - 0.2, (a["time_of_max_area_s"], b["time_of_max_area_s"])


def test_bending_model_names_are_checked_and_given_rigidity_reaches_the_threads():
    """An unknown net.bending is refused; 'given' puts net.bending_rigidity into the beam elements: the
    default S1 net's inner threads (r = 1 mm, l0 = 1 m) get 2 EI / l0 = 4e-6 N m, its corner threads
    (r = 2 mm, l0 = sqrt(2) m) EI (2 mm / 1 mm)^2 (their fibre count), 2 * 8e-6 / sqrt(2) = 1.1314e-5 N m,
    and every free knot a rotor; 'none' leaves the net without bending."""
    from netsim.components.net import NetComponent
    from netsim.config import ConfigError
    from netsim.config_io import load_config
    from netsim.net.model import build_square_net

    with pytest.raises(ConfigError, match="net.bending"):
        load_config(None, ["net.bending=rubber"])

    def component(*over):
        cfg = load_config(None, list(over))
        net = build_square_net(cfg)
        return net, NetComponent(net, cfg.sim.thread_law, cfg.sim.timestep, config=cfg.net)

    net, given = component("net.bending=given", "net.bending_rigidity=2e-6")
    corner = net.is_corner_mass[net.links].any(axis=1)
    expected = np.where(corner, 2 * 2e-6 * 2.0**2 / np.sqrt(2.0), 2 * 2e-6 / 1.0)  # 2 EI / l0 [N m]
    err = np.abs(given._k2 - expected).max() / expected.max()
    assert err <= RIGIDITY_REL_TOL, f"the beam elements' 2 EI / l0 depart from net.bending_rigidity's by {err:.3g}"
    assert given.bending and len(given.rotor_nodes) == net.n_nodes, (given.bending, len(given.rotor_nodes))
    _, none = component("net.bending=none")
    assert not none.bending and none._k2.max() == 0.0 and len(none.rotor_nodes) == 0
