"""Threads that bend (model.md §6, netsim/slender/beam.py): the beam element's forces against its
energy, its damping against the second law, the spec's cantilever, the zero-bending equivalence and
S1c's books with bending on."""
from __future__ import annotations

import numpy as np
import pytest

from netsim.laws.quaternion import quat_mul, quat_to_matrix
from netsim.slender.beam import beam_forces

FD_TOL = 1e-8           # |f - (-grad U)| by central differences at eps 1e-6, relative to max |f|
ROUND_OFF = 1e-12       # net force and moment of an internal force system, N and N m


def _chain(rng, n=3):
    """Three knots on the x axis, each with slides (qpos 7k..7k+2) and a rotor (quaternion 7k+3..7k+6),
    at a random bent, spinning state."""
    links = np.array([[k, k + 1] for k in range(n - 1)])
    pos0 = np.array([[float(k), 0.0, 0.0] for k in range(n)])
    qadr, dadr = 7 * np.arange(n), 6 * np.arange(n)
    qpos, qvel = np.zeros(7 * n), rng.normal(size=6 * n)
    for k in range(n):
        qpos[7 * k:7 * k + 3] = rng.normal(scale=0.1, size=3)
        q = np.r_[1.0, rng.normal(scale=0.2, size=3)]
        qpos[7 * k + 3:7 * k + 7] = q / np.linalg.norm(q)
    tangent = np.tile([1.0, 0.0, 0.0], (n - 1, 1))
    return dict(links=links, node_qadr=qadr, node_dadr=dadr, node_pos0=pos0, rot_qadr=qadr + 3,
                rot_dadr=dadr + 3, tan_i=tangent, tan_j=tangent.copy()), qpos, qvel


def _forces(layout, qpos, qvel, k2, beta, fade):
    f = np.zeros(len(qvel))
    U = beam_forces(qpos, qvel, f, layout["links"], layout["node_qadr"], layout["node_dadr"], layout["node_pos0"],
                    layout["rot_qadr"], layout["rot_dadr"], layout["tan_i"], layout["tan_j"], k2, beta, fade)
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
            num[6 * k + c] = -(_forces(layout, qp, np.zeros(18), k2, beta, fades)[0]
                               - _forces(layout, qm, np.zeros(18), k2, beta, fades)[0]) / (2 * eps)
            # a rotor turned about its own axis c (MuJoCo's ball dofs are body-frame)
            dq = np.zeros(4)
            dq[0], dq[1 + c] = np.cos(eps / 2), np.sin(eps / 2)
            dqm = dq * [1, -1, -1, -1]
            qp, qm = qpos.copy(), qpos.copy()
            qp[7 * k + 3:7 * k + 7] = quat_mul(qpos[7 * k + 3:7 * k + 7], dq)
            qm[7 * k + 3:7 * k + 7] = quat_mul(qpos[7 * k + 3:7 * k + 7], dqm)
            num[6 * k + 3 + c] = -(_forces(layout, qp, np.zeros(18), k2, beta, fades)[0]
                                   - _forces(layout, qm, np.zeros(18), k2, beta, fades)[0]) / (2 * eps)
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
        rigid[6 * k:6 * k + 3] = V + np.cross(Om, layout["node_pos0"][k] + qpos[7 * k:7 * k + 3])
        rigid[6 * k + 3:6 * k + 6] = quat_to_matrix(qpos[7 * k + 3:7 * k + 7]).T @ Om
    assert np.abs(D @ rigid).max() <= 1e-12 * np.abs(D).max(), "a rigid motion of the bent chain is damped"
    total = f_el - D @ qvel
    F = sum(total[6 * k:6 * k + 3] for k in range(3))
    M = sum(np.cross(layout["node_pos0"][k] + qpos[7 * k:7 * k + 3], total[6 * k:6 * k + 3])
            + quat_to_matrix(qpos[7 * k + 3:7 * k + 7]) @ total[6 * k + 3:6 * k + 6] for k in range(3))
    assert np.abs(F).max() <= ROUND_OFF and np.abs(M).max() <= ROUND_OFF, (F, M)


def test_cantilever_within_one_percent_of_euler_bernoulli():
    from netsim.verify.bending import cantilever

    case = cantilever()
    assert case.passed, "; ".join(c.line() for c in case.checks)


def test_zero_bending_is_the_standard_model():
    from netsim.verify.bending import bending_zero_equivalence

    case = bending_zero_equivalence()
    assert case.passed, "; ".join(c.line() for c in case.checks)
    assert case.extra["dofs_augmented"] == 2 * case.extra["dofs_standard"], case.extra  # the rotors are there


@pytest.fixture(scope="module")
def s1c_runs(tmp_path_factory):
    from netsim import simulate
    from netsim.config_io import load_config

    out = {}
    for model in ("none", "solid_rod"):
        cfg = load_config(None, ["net.nodes_per_side=11", "net.mesh_length=0.5", "net.corner_thread_length=0.7071",
                                 "sim.duration=3", "sim.timestep=1e-3", "sim.thread_law=predictive",
                                 "output.period=0.01", f"net.bending={model}"])
        out[model] = simulate(cfg, tmp_path_factory.mktemp(model), progress=False).metrics
    return out


def test_s1c_books_close_with_bending(s1c_runs):
    """model.md §6 on S1c at 1e-3 s: with solid-rod threads the work-energy balance closes to <= 1e-5
    E0, the mechanical energy (the bending energy included) never rises by more than 1e-3 E0, and
    momentum is kept to round-off."""
    m = s1c_runs["solid_rod"]
    assert m["status"] == "completed", m["message"]
    assert m["energy_balance_rel_error"] <= 1e-5, f"balance {m['energy_balance_rel_error']:.2e} E0"
    assert m["mechanical_energy_max_rise_rel"] <= 1e-3, f"mechanical energy rose {m['mechanical_energy_max_rise_rel']:.2e} E0"
    assert m["momentum_drift_rel"] <= 1e-12, f"momentum drift {m['momentum_drift_rel']:.2e}"


def test_bending_opens_the_mouth_faster(s1c_runs):
    """The source's finding (model.md §6): with bending the mouth stays convex and the area grows
    faster. S1c at 1e-3 s, measured: A_max / L^2 0.991 at 2.56 s with solid-rod threads, 0.942 at
    3.0 s (the end) without."""
    a, b = s1c_runs["none"], s1c_runs["solid_rod"]
    assert b["mouth_area_max_ratio"] > a["mouth_area_max_ratio"] + 0.02, (a["mouth_area_max_ratio"], b["mouth_area_max_ratio"])
    assert b["time_of_max_area_s"] < a["time_of_max_area_s"] - 0.2, (a["time_of_max_area_s"], b["time_of_max_area_s"])


def test_bending_model_names_are_checked():
    from netsim.config import ConfigError
    from netsim.config_io import load_config

    with pytest.raises(ConfigError, match="net.bending"):
        load_config(None, ["net.bending=rubber"])
    cfg = load_config(None, ["net.bending=given", "net.bending_rigidity=2e-6"])
    assert cfg.net.bending == "given" and cfg.net.bending_rigidity == 2e-6
