"""The cable-based net (docs/models/cable_net.md#cable-model, netsim/net/cable.py): threads as chains of sections with their mass
along them. Its construction (mass, stowing, axial law per unit length), MuJoCo against the reference
integrator on the same cable net, and the config's refusals."""

from __future__ import annotations

import numpy as np
import pytest

from netsim.config import ConfigError
from netsim.config_io import load_config
from netsim.metrics.compare import compare_runs
from netsim.net.model import build_square_net

S1C = "configs/deploy_5m_fine.yaml"
MASS_RTOL = 1e-12
#: MuJoCo (2e-4 s, pgs 1e-10) against the reference engine on the same 4 x 4 cable net, 2 sections, 1 s:
#: measured 0.66 mm; the lumped S1c net's own MuJoCo-vs-reference RMSE at 2e-4 s is ~16 mm (docs/notes/solver_study.md)
CABLE_REFERENCE_RMSE_M = 2e-3


@pytest.mark.parametrize("sections", [2, 3, 4])
@pytest.mark.parametrize("mass", ["lumped_chain", "source"])
def test_cable_net_is_the_lumped_net_cut_into_sections(sections, mass):
    """The same total mass as the lumped net, placed as ``mass`` says; the knots and bullets where the
    lumped net stows them; every section at most its rest length when stowed (exactly, but for the last
    section of an odd count); n sections of n k in series are the lumped thread's k, with n c its c."""
    over = ["net.knot_length=0.005"]
    lumped = build_square_net(load_config(S1C, over))
    cable = build_square_net(
        load_config(S1C, over + ["net.model=cable", f"net.cable_sections={sections}", f"net.cable_mass={mass}"])
    )
    K, N = lumped.n_threads, lumped.n_nodes
    assert cable.n_threads == sections * K and cable.n_nodes == N + (sections - 1) * K
    assert cable.n_knots == N
    assert abs(cable.masses.sum() - lumped.masses.sum()) <= MASS_RTOL * lumped.masses.sum(), (
        f"cable net {cable.masses.sum()} kg against the lumped {lumped.masses.sum()} kg"
    )
    own = np.where(lumped.is_corner_mass, load_config(S1C, over).net.corner_mass, 0.0)
    own[: lumped.topology.n_net_nodes] = 1390.0 * np.pi * 1e-3**2 * 0.005
    if mass == "source":  # docs/models/cable_net.md#cable-model: the knots carry only m_knot, the bullets only m_CM
        np.testing.assert_allclose(cable.masses[:N], own, rtol=1e-12)
    else:
        assert np.all(cable.masses[:N] > own), "a lumped chain's knot carries half a section of each thread"
    np.testing.assert_array_equal(cable.positions[:N], lumped.positions)
    np.testing.assert_array_equal(cable.velocities[:N], lumped.velocities)
    span = np.linalg.norm(cable.positions[cable.links[:, 1]] - cable.positions[cable.links[:, 0]], axis=1)
    ratio = (span / cable.rest_length).reshape(K, sections)
    assert ratio.max() <= 1 + 1e-12, f"a stowed section is stretched {ratio.max() - 1:.2e}"
    full = ratio[:, :-1] if sections % 2 else ratio
    np.testing.assert_allclose(full, 1.0, atol=1e-12)
    # the chain ends on the thread's two nodes and runs through its own points in order
    chains = cable.links.reshape(K, sections, 2)
    np.testing.assert_array_equal(chains[:, 0, 0], lumped.links[:, 0])
    np.testing.assert_array_equal(chains[:, -1, 1], lumped.links[:, 1])
    np.testing.assert_array_equal(chains[:, 1:, 0], chains[:, :-1, 1])
    series = 1.0 / (1.0 / cable.stiffness.reshape(K, sections)).sum(axis=1)
    np.testing.assert_allclose(series, lumped.stiffness, rtol=1e-12)
    np.testing.assert_allclose(
        cable.damping.reshape(K, sections) / sections, np.repeat(lumped.damping[:, None], sections, axis=1), rtol=1e-12
    )
    np.testing.assert_allclose(cable.rest_length.reshape(K, sections).sum(axis=1), lumped.rest_length, rtol=1e-12)


@pytest.mark.slow  # a scenario-length run or a process-kill regression: the slow tier
def test_cable_net_in_mujoco_follows_the_reference_integrator(tmp_path):
    """The same 4 x 4 cable net (2 sections, lumped-chain mass), 1 s of the S1c shot, in MuJoCo (2e-4 s,
    pgs 1e-10) and in the reference engine (adaptive, rtol 1e-10): every node, section points included,
    within CABLE_REFERENCE_RMSE_M."""
    from netsim import simulate
    from netsim.log.reader import read_log

    over = [
        "net.nodes_per_side=4",
        "net.model=cable",
        "net.cable_sections=2",
        "net.knot_length=0.005",
        "sim.duration=1.0",
        "output.progress=false",
    ]
    runs = {}
    for engine, extra in (
        ("reference", []),
        ("mujoco", ["sim.timestep=2e-4", "sim.solver=pgs", "sim.solver_tolerance=1e-10"]),
    ):
        out = simulate(load_config(S1C, over + [f"engine={engine}"] + extra), tmp_path / engine, progress=False)
        assert out.metrics["status"] == "completed", out.metrics["message"]
        runs[engine] = read_log(tmp_path / engine / "run.mcap")
    c = compare_runs(runs["reference"], runs["mujoco"])
    assert c["compared_nodes"] == runs["mujoco"].pos.shape[1] > runs["mujoco"].n_knots
    assert c["max_rmse_pos_m"] <= CABLE_REFERENCE_RMSE_M, (
        f"MuJoCo's cable net is {1e3 * c['max_rmse_pos_m']:.2f} mm from the reference (tol {1e3 * CABLE_REFERENCE_RMSE_M} mm)"
    )


@pytest.mark.parametrize(
    "overrides, words",
    [
        (["net.model=cable", "net.cable_mass=source", "net.knot_length=0"], "net.knot_length"),
        (["net.model=cable", "net.cable_sections=1"], "cable_sections"),
        (["net.thread_self_contact=true"], "net.thread_self_contact"),
    ],
)
def test_cable_net_refusals_are_one_line(overrides, words):
    with pytest.raises(ConfigError) as err:
        load_config(S1C, overrides)
    message = str(err.value)
    assert words in message and "\n" not in message.strip(), message


@pytest.fixture(scope="module")
def panel_runs(tmp_path_factory):
    """S9b (configs/solar_panel.yaml) for its first 2 s: the net dropped flat on the 0.12 m panel."""
    from netsim import simulate

    root = tmp_path_factory.mktemp("panel")
    out = {}
    for variant in ("", "lumped_skin", "resolved_skin", "cable_net"):
        cfg = load_config(
            "configs/solar_panel.yaml", ["sim.duration=2.0", "output.progress=false"], [variant] if variant else None
        )
        out[variant or "lumped"] = simulate(cfg, root / (variant or "lumped"), progress=False)
    return out


PANEL_HALF_THICKNESS_M = 0.06


def _allowed_depth(run) -> float:
    """How deep the skin's contact law lets a thread into the panel: the impact, found a step late and
    stopped within a step by the implicit row, v0 h (v0 the net's speed after its 0.94 m fall), plus a
    taut thread wrapped over an edge, pressing with at most twice its tension against the skin's
    spring k (netsim.contact.pairs): 2 T / k."""
    cfg = run.metrics
    v0 = np.sqrt(2 * 9.81 * 0.94)
    k = cfg["skin_contact_stiffness_N_per_m"]
    return v0 * run_timestep(run) + 2.0 * cfg["max_tension_N"] / k


def run_timestep(run) -> float:
    import yaml

    return float(yaml.safe_load((run.out_dir / "config.yaml").read_text())["sim"]["timestep"])


@pytest.mark.slow  # a scenario-length run or a process-kill regression: the slow tier
def test_s9b_lumped_threads_pass_through_the_panel(panel_runs):
    m = panel_runs["lumped"].metrics
    assert m["status"] == "completed", m["message"]
    assert m["threads_through_target_max"] > 0 and m["thread_penetration_max_m"] >= 0.9 * PANEL_HALF_THICKNESS_M, m


@pytest.mark.slow  # the S9b panel runs: scenario-length
@pytest.mark.parametrize("variant", ["lumped_skin", "cable_net"])
def test_s9b_skin_wraps_the_panel_edges_within_the_contact_law(panel_runs, variant):
    """With the threads' skin (contact.skin_law implicit), lumped or cable net, no thread sinks deeper
    than the contact law allows; at the knots' capped stiffness (resolved) the threads cut through."""
    run = panel_runs[variant]
    m = run.metrics
    assert m["status"] == "completed", m["message"]
    assert m["max_target_contacts"] > 0
    allowed = _allowed_depth(run)
    assert allowed < 0.1 * PANEL_HALF_THICKNESS_M, f"the law allows {allowed:.3g} m"
    assert m["thread_penetration_max_m"] <= allowed, (
        f"{variant}: a thread sank {1e3 * m['thread_penetration_max_m']:.2f} mm, the contact law allows {1e3 * allowed:.2f} mm"
    )
    assert m["energy_balance_rel_error"] <= 1e-9, m["energy_balance_rel_error"]
    # at the knots' capped stiffness the law itself lets a taut thread through the panel: 2 T / k beyond its
    # half thickness, and the threads sink by centimetres
    soft = panel_runs["resolved_skin"].metrics
    assert 2.0 * soft["max_tension_N"] / soft["skin_contact_stiffness_N_per_m"] > PANEL_HALF_THICKNESS_M, soft
    assert soft["thread_penetration_max_m"] >= 0.02, soft["thread_penetration_max_m"]


def test_point_chain_bending_kernel_is_the_chain_law():
    """The cable net's compiled bending kernel gives the chain law's forces and energy (the numpy form,
    netsim.slender.chain_bending.bending_forces) on a random chain of free and fixed bodies."""
    from netsim.slender.chain_bending import bending_forces, point_chain_bending

    rng = np.random.default_rng(3)
    n = 7
    pos0 = rng.normal(size=(n, 3))
    qadr = np.array([0, 3, -1, 6, 9, 12, -1], dtype=np.int64)  # two bodies fixed at pos0
    qpos = 0.1 * rng.normal(size=15)
    joints = np.array([[0, 1, 2], [1, 2, 3], [3, 4, 5], [4, 5, 6]], dtype=np.int64)
    k_b, ref = rng.uniform(0.5, 2.0, 4), rng.uniform(0.2, 3.0, 4)
    qfrc = np.zeros(15)
    energy = point_chain_bending(qpos, qfrc, pos0, qadr, joints, k_b, ref)
    x = pos0.copy()
    for i in range(n):
        if qadr[i] >= 0:
            x[i] += qpos[qadr[i] : qadr[i] + 3]
    fa, fb, fc, e = bending_forces(x[joints[:, 0]], x[joints[:, 1]], x[joints[:, 2]], k_b, ref, ref)
    expected = np.zeros((n, 3))
    for j, (a, b, c) in enumerate(joints):
        expected[a] += fa[j]
        expected[b] += fb[j]
        expected[c] += fc[j]
    assert abs(energy - e) <= 1e-12 * max(1.0, e)
    for i in range(n):
        if qadr[i] >= 0:
            np.testing.assert_allclose(qfrc[qadr[i] : qadr[i] + 3], expected[i], rtol=1e-12, atol=1e-12)


def test_chain_bending_damper_is_objective_and_dissipative():
    """The chain law's damper (netsim.slender.chain_bending): on random joints its power is
    -beta k theta_dot^2 (theta_dot by central differences of the joints' angles along the velocities,
    to 1e-6), a rigid motion (any translation plus rotation) gives no force (1e-12 of a deforming
    motion's), the forces sum to zero force and zero moment, and the compiled cable-net kernel deposits
    exactly the numpy form's forces, in both sinks."""
    from netsim.slender.chain_bending import bending_damping_forces, point_chain_damping

    rng = np.random.default_rng(5)
    J = 6
    pa, pb, pc, va, vb, vc = (rng.normal(size=(J, 3)) for _ in range(6))
    k_b, beta = rng.uniform(0.5, 2.0, J), rng.uniform(0.01, 0.1, J)
    fa, fb, fc, power = bending_damping_forces(pa, pb, pc, va, vb, vc, k_b, beta, 1e-3, 1e-3)

    def angle(a, b, c):
        e1 = (b - a) / np.linalg.norm(b - a, axis=1, keepdims=True)
        e2 = (c - b) / np.linalg.norm(c - b, axis=1, keepdims=True)
        return np.arccos(np.clip(np.sum(e1 * e2, axis=1), -1.0, 1.0))

    eps = 1e-6
    theta_dot = (
        angle(pa + eps * va, pb + eps * vb, pc + eps * vc) - angle(pa - eps * va, pb - eps * vb, pc - eps * vc)
    ) / (2 * eps)
    expected = -float(np.sum(beta * k_b * theta_dot**2))
    assert power < 0 and abs(power - expected) <= 1e-6 * abs(expected), (power, expected)
    assert np.abs(fa + fb + fc).max() <= 1e-12
    moment = np.cross(pa, fa) + np.cross(pb, fb) + np.cross(pc, fc)
    assert np.abs(moment).max() <= 1e-12 * np.abs(fa).max()
    V, W = rng.normal(size=3), rng.normal(size=3)

    def rigid(p):
        return V + np.cross(W, p)

    ra, rb, rc, rigid_power = bending_damping_forces(pa, pb, pc, rigid(pa), rigid(pb), rigid(pc), k_b, beta, 1e-3, 1e-3)
    assert max(np.abs(ra).max(), np.abs(rb).max(), np.abs(rc).max()) <= 1e-12 * np.abs(fa).max()
    assert abs(rigid_power) <= 1e-12 * abs(power)
    # the compiled kernel on a chain of free and fixed bodies (fixed ones at rest)
    n = 7
    pos0 = rng.normal(size=(n, 3))
    qadr = np.array([0, 3, -1, 6, 9, 12, -1], dtype=np.int64)
    qpos, qvel = 0.1 * rng.normal(size=15), rng.normal(size=15)
    joints = np.array([[0, 1, 2], [1, 2, 3], [3, 4, 5], [4, 5, 6]], dtype=np.int64)
    kj, bj, ref = rng.uniform(0.5, 2.0, 4), rng.uniform(0.01, 0.1, 4), rng.uniform(0.2, 3.0, 4)
    qfrc, sink = np.zeros(15), np.zeros(15)
    kernel_power = point_chain_damping(qpos, qvel, qfrc, sink, pos0, qadr, joints, kj, bj, ref)
    x, v = pos0.copy(), np.zeros((n, 3))
    for i in range(n):
        if qadr[i] >= 0:
            x[i] += qpos[qadr[i] : qadr[i] + 3]
            v[i] = qvel[qadr[i] : qadr[i] + 3]
    a, b, c = joints[:, 0], joints[:, 1], joints[:, 2]
    ga, gb, gc, p = bending_damping_forces(x[a], x[b], x[c], v[a], v[b], v[c], kj, bj, ref, ref)
    assert abs(kernel_power - p) <= 1e-12 * abs(p)
    expected_f = np.zeros((n, 3))
    for j in range(len(joints)):
        expected_f[a[j]] += ga[j]
        expected_f[b[j]] += gb[j]
        expected_f[c[j]] += gc[j]
    for i in range(n):
        if qadr[i] >= 0:
            np.testing.assert_allclose(qfrc[qadr[i] : qadr[i] + 3], expected_f[i], rtol=1e-12, atol=1e-14)
    np.testing.assert_array_equal(qfrc, sink)


def test_cable_net_bending_is_booked_and_a_stiff_fold_refused(tmp_path):
    """A 4 x 4 cable net with the measured braid's bending (net.bending given): its bending energy is a
    declared potential, non-zero in the stowed zig-zag, and the work-energy balance closes; a solid rod's
    stowed folds hold more energy than the shot and the run is refused in one line."""
    from netsim import simulate
    from netsim.log.reader import read_log

    over = [
        "net.nodes_per_side=4",
        "net.model=cable",
        "net.cable_sections=2",
        "net.knot_length=0.005",
        "sim.duration=0.5",
        "sim.timestep=2e-4",
        "sim.solver=pgs",
        "sim.solver_tolerance=1e-10",
        "output.progress=false",
    ]
    out = simulate(load_config(S1C, over + ["net.bending=given"]), tmp_path / "braid", progress=False)
    m = out.metrics
    assert m["status"] == "completed", m["message"]
    log = read_log(tmp_path / "braid" / "run.mcap")
    assert ("net", "bending_energy_J") in log.declared("potential_energy")
    assert log.channel("net")["bending_energy_J"][0] > 0, "the stowed zig-zag is bent"
    assert m["energy_balance_rel_error"] <= 1e-9, m["energy_balance_rel_error"]
    with pytest.raises((ValueError, ConfigError)) as err:
        simulate(load_config(S1C, over + ["net.bending=solid_rod"]), tmp_path / "rod", progress=False)
    assert "net.bending" in str(err.value) and "\n" not in str(err.value)


def test_thread_self_contact_stops_a_thread_crossing_another():
    """Two skinned threads crossing at right angles, 1 cm apart, a light one falling on a heavy one (10^4 x its
    mass) at 5 cm/s (no knot shared, nothing else in the scene): with net.thread_self_contact the falling
    thread comes to rest on the other, its axis within the two skins' radii plus the contact's penetration;
    without, it passes through. (MuJoCo's default contact law here: the skin's law comes from a target's material, and this is
    a test of the thread-thread collision itself: its collision bits, the flex midphase, the readout.)"""

    from netsim.components.net import NetComponent
    from netsim.components.target import contact_kind
    from netsim.config import NetConfig
    from netsim.net.model import LumpedNet
    from netsim.scene.builder import SceneSettings, build_scene
    from netsim.sim.engine import MujocoEngine

    r, gap, speed, h = 1e-3, 0.01, 0.05, 1e-3
    positions = np.array([[-0.5, 0, 0], [0.5, 0, 0], [0, -0.5, gap], [0, 0.5, gap]], float)
    velocities = np.array([[0, 0, 0], [0, 0, 0], [0, 0, -speed], [0, 0, -speed]], float)
    lowest, self_contacts = {}, {}
    for on in (True, False):
        net = LumpedNet(
            positions=positions,
            velocities=velocities,
            masses=np.array([100.0, 100.0, 0.01, 0.01]),
            radii=np.full(4, 0.004),
            fixed=np.zeros(4, bool),
            links=np.array([[0, 1], [2, 3]]),
            rest_length=np.array([1.0, 1.0]),
            stiffness=np.full(2, 1e4),
            damping=np.full(2, 1.0),
            is_corner_mass=np.zeros(4, bool),
        )
        cfg = NetConfig(thread_contact="skin", thread_self_contact=on, thread_radius=r)
        engine = MujocoEngine(
            build_scene(
                net, SceneSettings(timestep=h, thread_law="implicit"), [NetComponent(net, "implicit", h, config=cfg)]
            )
        )
        is_target = np.zeros(engine.model.ngeom, bool)
        no_node = np.full(engine.model.ngeom, -1)
        z, seen = [], 0
        for _ in range(600):  # 0.6 s: the falling thread would travel 3 cm
            engine.advance(1)
            z.append(engine.positions()[2:, 2].min())
            d = engine.data
            seen = max(seen, sum(contact_kind(d.contact[k], is_target, no_node)[0] == "threads" for k in range(d.ncon)))
        lowest[on], self_contacts[on] = min(z), seen
    assert self_contacts[True] >= 1 and self_contacts[False] == 0, self_contacts
    allowance = 2 * r + 0.5e-3  # the skins touch at 2 r; MuJoCo's default soft contact sinks ~v tau / e = 0.4 mm
    assert lowest[True] >= 2 * r - 0.5e-3, (
        f"with thread-thread contact the falling thread sank to z = {lowest[True] * 1e3:.3f} mm (skins touch at {2e3 * r:.1f} mm)"
    )
    assert lowest[True] <= allowance, f"it did not reach the other thread: z = {lowest[True] * 1e3:.3f} mm"
    assert lowest[False] < -gap, f"without it the thread should pass through: z = {lowest[False] * 1e3:.3f} mm"


ROW_REL_TOL = 1e-9  # relative: a contact row's coefficients against the law's, hand-derived (round-off)


@pytest.mark.parametrize("law", ["skin", "knots"])
def test_section_points_take_the_threads_contact_law(law):
    """contact.section_point_law: a cable net's section points are points of their threads, so by default their
    spheres meet the target with the threads' law (contact.skin_law, implicit), which the books read as implicit
    rows; 'knots' gives them the knots' law (contact.mujoco_law, resolved). The knots keep theirs either way.

    Each node's row is read as MuJoCo applies it (with d = dmax, a = (1 - d) a0 + solref[1] v + solref[0] x for
    a penetration x < 0 closing at v) and held against the law's own physics:
    - implicit: backward Euler of the pair's k, c on the row's mass 1/w, m a = F - k (x + h v+) - c v+, i.e.
      d = w h (k h + c) / (1 + w h (k h + c)), -solref[0] = k w (1 - d), -solref[1] = w (k h + c) (1 - d);
    - resolved: the force -k_e x - c_e v applied explicitly (d at MuJoCo's floor, solimp 0), its frequency
      sqrt(k_e / m_c) at most omega_h / h (an impact of at least pi / omega_h steps: the cap binds here) and the
      pair's damping ratio c / (2 sqrt(m_c k)) kept."""
    from netsim.scene import names
    from netsim.sim.simulate import make_engine

    cfg = load_config(
        "configs/solar_panel.yaml", ["sim.duration=0.01", f"contact.section_point_law={law}"], ["cable_net"]
    )
    net, engine, _ = make_engine(cfg)
    m, target = engine.model, engine.parts.get("target")
    assert cfg.contact.skin_law == "implicit" and cfg.contact.mujoco_law == "resolved"
    n_knots, n = net.n_knots, net.n_nodes
    assert n > n_knots
    gids = np.array([m.geom(names.node_body(i)).id for i in range(n)])
    bodies = np.array([m.body(names.node_body(i)).id for i in range(n)])
    w = m.body_invweight0[bodies, 0] + m.body_invweight0[m.body(names.TARGET_BODY).id, 0]
    h, omega_h = cfg.sim.timestep, cfg.contact.resolved_omega_h
    point_law = "implicit" if law == "skin" else "resolved"

    def rel(a, b):
        return float(np.max(np.abs(a - b) / np.abs(b)))

    for nodes, expected in ((np.arange(n_knots), "resolved"), (np.arange(n_knots, n), point_law)):
        pairs = target.pairs.subset(nodes)
        assert np.array_equal(pairs.i, nodes), "one target pair per node, in node order"
        k, c, m_c, wn = pairs.k_lin, pairs.c_lin, pairs.m_c, w[nodes]
        solref, solimp = m.geom_solref[gids[nodes]], m.geom_solimp[gids[nodes]]
        k_row = target.contact_stiffness.target[nodes]
        if expected == "implicit":
            X = k * h + c
            d = wn * h * X / (1 + wn * h * X)
            assert np.all(d > 1e-4), "the rows are stiff enough for the implicit law (not its explicit fallback)"
            for name, got, want in (
                ("d", solimp[:, 0], d),
                ("dmax", solimp[:, 1], d),
                ("-solref[0]", -solref[:, 0], k * wn * (1 - d)),
                ("-solref[1]", -solref[:, 1], wn * X * (1 - d)),
                ("k", k_row, k),
            ):
                assert rel(got, want) <= ROW_REL_TOL, (
                    f"{law}: implicit rows' {name} off backward Euler's by {rel(got, want):.3g}"
                )
        else:
            assert np.all(solimp[:, :2] == 0.0), f"{law}: resolved rows must be explicit (solimp {solimp[:2, :2]})"
            k_e, c_e = -solref[:, 0] / wn, -solref[:, 1] / wn
            assert np.all(np.sqrt(k_e / m_c) * h <= omega_h * (1 + ROW_REL_TOL)), (
                f"{law}: a resolved impact is shorter than pi / omega_h steps"
            )
            assert np.all(k_e <= k * (1 + ROW_REL_TOL)), f"{law}: a resolved row is stiffer than the pair's law"
            capped = k_e < k * (1 - ROW_REL_TOL)
            assert capped.any() and rel(np.sqrt(k_e[capped] / m_c[capped]) * h, omega_h) <= ROW_REL_TOL, (
                f"{law}: a capped row's omega h is not omega_h = {omega_h}"
            )
            zeta_row, zeta_pair = c_e / (2 * np.sqrt(m_c * k_e)), c / (2 * np.sqrt(m_c * k))
            assert rel(zeta_row, zeta_pair) <= ROW_REL_TOL, (
                f"{law}: resolved rows' damping ratio off the pair's by {rel(zeta_row, zeta_pair):.3g}"
            )
            assert rel(k_row, k_e) <= ROW_REL_TOL, f"{law}: the books' contact stiffness is not the row's"
        assert np.all(target.contact_stiffness.implicit_nodes[nodes] == (expected == "implicit"))
