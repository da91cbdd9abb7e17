"""Contact of net nodes in both engines (docs/models/contact.md#normal-force, scenario S4): geometry, impacts against the
cylinder and between nodes, friction on a face, and the capture metrics of the shipped S4 config.

Each test asserts a physical fact against an independent expectation with a named tolerance.
"""

from __future__ import annotations

import numpy as np
import pytest

from netsim.config import ContactConfig, TargetConfig
from netsim.config_io import load_config
from netsim.contact.geometry import BOTTOM, LATERAL, RIM, TOP, Cylinder
from netsim.contact.materials import target_surface
from netsim.contact.pairs import node_pairs, target_pairs
from netsim.laws.contact import restitution_of_lambda, zhang_sharf_z
from netsim.net.model import LumpedNet
from netsim.reference import ReferenceEngine
from netsim.reference.contacts import NetContacts

MODELS = ("kelvin_voigt", "hunt_crossley", "herbert_mcwhannell", "lee_wang", "lankarani_nikravesh", "zhang_sharf")
CYL = Cylinder((0.0, 0.0, -2.0), 1.0, 2.0)
E_NET = 70e9


def test_cylinder_closest_feature():
    pts = np.array([[0.2, 0.1, -0.9], [1.3, 0.0, -2.0], [0.0, -0.5, -3.2], [1.3, 0.0, -0.6], [0.1, 0.0, -1.5]])
    d, n, face = CYL.closest(pts)
    tol = 1e-12  # [m], exact arithmetic
    expect_d = [0.1, 0.3, 0.2, np.hypot(0.3, 0.4), -0.5]
    assert np.max(np.abs(d - expect_d)) < tol, f"distances {d} vs {expect_d}"
    assert list(face) == [TOP, LATERAL, BOTTOM, RIM, TOP], f"faces {face}"
    assert np.allclose(n[3], [0.6, 0.0, 0.8], atol=tol), f"rim normal {n[3]}"
    # the signed distance is continuous across the lateral/rim boundary
    eps = 1e-9
    d2, _, _ = CYL.closest(np.array([[1.3, 0.0, -1.0 - eps], [1.3, 0.0, -1.0 + eps]]))
    assert abs(d2[0] - d2[1]) < 1e-8, f"jump {d2[1] - d2[0]} m at the rim"


def _pair_net(positions, velocities, mass, radius, slack=10.0) -> LumpedNet:
    """Two nodes joined by a very slack thread (it never goes taut): two free spheres."""
    p = np.asarray(positions, float)
    return LumpedNet(
        positions=p,
        velocities=np.asarray(velocities, float),
        masses=np.full(2, mass),
        radii=np.full(2, radius),
        fixed=np.zeros(2, bool),
        links=np.array([[0, 1]]),
        rest_length=np.array([np.linalg.norm(p[1] - p[0]) + slack]),
        stiffness=np.array([1e5]),
        damping=np.array([10.0]),
        is_corner_mass=np.zeros(2, bool),
    )


def _engine(net, model, friction="none", node_node=False, gravity=(0, 0, 0), h=1e-4, **contact):
    c = ContactConfig(normal_model=model, friction=friction, node_node=node_node, **contact)
    con = NetContacts(
        CYL,
        target_pairs(net, c, target_surface(c, TargetConfig(kind="cylinder")), E_NET),
        node_pairs(net, c, E_NET) if node_node else None,
        model,
        friction,
        c.bristle_stiffness,
        c.bristle_damping,
        c.stick_velocity,
    )
    return ReferenceEngine(net, timestep=h, rtol=1e-10, atol=1e-13, gravity=gravity, contacts=con), con


@pytest.mark.parametrize("model", MODELS)
def test_impact_on_top_face_restitution(model):
    """Two separate spheres drop head-on onto the top face at v0: each rebounds with the restitution its
    law predicts (Zhang-Sharf exactly e = 1 - alpha_c v0; the Hunt-Crossley family the exact e of its
    constant lambda, netsim.laws.contact.restitution_of_lambda; the linear model e of its damping
    ratio at the reference speed), and the net (here: two free nodes) loses exactly the contact work."""
    v0, m, r = 1.5, 0.02, 0.015
    net = _pair_net([[0.3, 0.0, -1.0 + r + 0.01], [-0.3, 0.2, -1.0 + r + 0.01]], [[0, 0, -v0], [0, 0, -v0]], m, r)
    eng, con = _engine(net, model)
    eng.advance(200)  # 0.02 s: contact at 6.7 ms, lasts well under 1 ms
    v_end = eng.velocities()[:, 2]
    alpha = con.tp.alpha_c[0]
    k_bar = con.tp.k_bar[0]
    if model == "kelvin_voigt":
        # xi is sized for e = 1 - alpha v_ref at v_ref = 2 m/s; the unclipped linear half cycle has that
        # restitution at any impact speed
        e_expect = 1.0 - alpha * 2.0
        tol = 1e-6
    elif model == "zhang_sharf":
        e_expect = 1.0 - alpha * v0
        tol = 1e-6
    else:
        lam = {
            "hunt_crossley": 1.5 * alpha * k_bar,
            "herbert_mcwhannell": 1.5 * alpha * k_bar / (1 - alpha * v0 + (alpha * v0) ** 2),
            "lee_wang": 0.75 * alpha * k_bar,
            "lankarani_nikravesh": 1.5 * alpha * k_bar * (1 - alpha * v0 / 2),
        }[model]
        e_expect = restitution_of_lambda(lam, k_bar, v0)
        tol = 1e-6
    e = v_end / v0
    assert np.all(np.abs(e - e_expect) < tol), f"{model}: restitution {e} vs {e_expect:.6f} (tol {tol})"
    ke0 = 0.5 * m * 2 * v0**2
    ke1 = 0.5 * m * float(np.sum(eng.velocities() ** 2))
    err = abs(ke1 - ke0 - eng.contact_work) / ke0
    assert err < 1e-7, f"{model}: work-energy balance off by {err:.2e} of KE0"


def test_linear_model_pulls_and_hunt_crossley_never_does():
    """Sampled finely through one impact: the linear model's normal force turns negative before
    separation (its known artefact), the Hunt-Crossley family's never does."""
    v0, m, r = 1.5, 0.02, 0.015
    mins = {}
    for model in ("kelvin_voigt", "hunt_crossley"):
        net = _pair_net([[0.3, 0.0, -1.0 + r + 0.01], [-0.3, 0.2, -1.0 + r + 0.01]], [[0, 0, -v0], [0, 0, -v0]], m, r)
        eng, _ = _engine(net, model, h=2e-6)
        eng.advance(3000)  # to the start of the contact (6.7 ms)
        forces = []
        for _ in range(1500):
            eng.advance(1)
            forces.append(eng.contact_state()["normal_force_N"][0])
        mins[model] = min(forces)
        assert max(forces) > 10.0, f"{model}: no impact sampled (max force {max(forces):.3g} N)"
    assert mins["kelvin_voigt"] < -0.01, f"linear model: min force {mins['kelvin_voigt']:.3g} N, expected a pull"
    assert mins["hunt_crossley"] >= 0.0, f"Hunt-Crossley pulled: {mins['hunt_crossley']:.3g} N"


def test_node_node_impact_conserves_momentum_and_restitution():
    """Two knots collide head-on (Zhang-Sharf, frictionless): momentum is conserved to round-off and
    the relative speed comes back with e = 1 - alpha_c v_rel exactly; the target is far away."""
    v, m, r = 0.8, 0.02, 0.015
    net = _pair_net([[-0.05, 3.0, 5.0], [0.05, 3.0, 5.0]], [[v, 0, 0], [-v, 0, 0]], m, r)
    eng, con = _engine(net, "zhang_sharf", node_node=True)
    p0 = m * net.velocities.sum(axis=0)
    eng.advance(1000)
    vel = eng.velocities()
    dp = float(np.linalg.norm(m * vel.sum(axis=0) - p0))
    assert dp < 1e-15, f"momentum drift {dp:.2e} N s"
    v_rel0 = 2 * v
    e = (vel[1, 0] - vel[0, 0]) / v_rel0
    e_expect = 1.0 - con.np_.alpha_c[0] * v_rel0
    assert abs(e - e_expect) < 1e-6, f"node-node restitution {e:.8f} vs {e_expect:.8f}"
    assert zhang_sharf_z(e_expect) > 0


@pytest.mark.parametrize(
    "friction",
    [
        pytest.param("bristle", marks=pytest.mark.slow),
        pytest.param("bristle_undamped", marks=pytest.mark.slow),
        pytest.param("johnson", marks=pytest.mark.slow),
    ],
)
def test_friction_on_top_face_stops_a_sliding_node(friction):
    """A node pressed on the top face by gravity slides at v0 and stops after v0^2 / (2 mu_k g) (Coulomb
    sliding friction of each bristle-type law), then sticks. Started at the static Hertz penetration."""
    g, v0, m, r = 9.81, 0.3, 0.5, 0.035
    c = ContactConfig(normal_model="hunt_crossley", friction="bristle")
    probe = _pair_net([[0.0, 0.0, 0.0], [0.5, 0.5, 0.0]], np.zeros((2, 3)), m, r)
    k_bar = target_pairs(probe, c, target_surface(c, TargetConfig(kind="cylinder")), E_NET).k_bar[0]
    delta = (m * g / k_bar) ** (1 / 1.5)
    z = -1.0 + r - delta
    net = _pair_net([[0.0, -0.4, z], [0.0, 0.4, z]], [[v0, 0, 0], [v0, 0, 0]], m, r)
    eng, con = _engine(net, "hunt_crossley", friction=friction, gravity=(0, 0, -g), h=1e-3)
    mu_k = con.tp.mu_k[0]
    t_stop = v0 / (mu_k * g)
    eng.advance(int(round(1.5 * t_stop / 1e-3)))
    x = eng.positions()[:, 0]
    d_expect = v0**2 / (2 * mu_k * g)
    tol = 1e-6  # [m]: the sticking bristle's deflection (mu F_n / k_br ~ 2e-8 m) and the slip that is left
    #             when a slide stops at 1e-3 v_d; measured 0.8e-7 (bristle) and 1.6e-7 m (Johnson)
    assert np.all(np.abs(x - d_expect) < tol), f"{friction}: stopping distance {x} vs {d_expect:.6f} m (tol {tol} m)"
    assert np.all(np.abs(eng.velocities()[:, 0]) < 1e-3), f"{friction}: not stopped: v = {eng.velocities()[:, 0]}"
    assert bool(eng._cmode.stick.all()), f"{friction}: the nodes should stick after stopping"


@pytest.mark.slow  # a scenario-length run or a process-kill regression: the slow tier
def test_shipped_s4_config_loads_and_mujoco_runs_a_capture(tmp_path):
    """configs/capture_cylinder.yaml on the MuJoCo engine (linear contact, Coulomb friction): the net
    touches the cylinder, the metrics carry the S4 keys, and no node sinks into the target."""
    from netsim.sim.simulate import simulate

    cfg = load_config("configs/capture_cylinder.yaml", ["engine=mujoco", "contact.normal_model=kelvin_voigt"])
    out = simulate(cfg, tmp_path, progress=False)
    m = out.metrics
    assert m["status"] == "completed", m["message"]
    for key in ("first_contact_s", "closure_s", "reopening_s"):
        assert key in m, f"metrics.json lacks {key}"
    # the top face is 1 m below the stowed net; the net centre travels slower than the 2 m/s corners
    assert m["first_contact_s"] is not None and 0.5 < m["first_contact_s"] < 3.0, (
        f"first contact {m['first_contact_s']}"
    )
    from netsim.log.reader import read_log

    log = read_log(tmp_path / "run.mcap")
    d, _, _ = CYL.closest(log.pos.reshape(-1, 3))
    r = np.tile(np.asarray(log.topology["radius_m"]), log.pos.shape[0])
    worst = float((r - d).max())
    assert worst < 0.5 * r.min(), f"a node penetrates the target by {worst:.4g} m (radius {r.min():.4g} m)"
