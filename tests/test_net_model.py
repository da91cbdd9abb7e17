"""Topology, lumped masses and the damping frequency against docs/models/net.md#topology."""

import numpy as np
import pytest

from netsim.config_io import load_config
from netsim.net import SquareNetTopology, build_square_net
from netsim.net.properties import lowest_elastic_frequency

MASS_TOL_KG = 1e-4  # the spec prints 4-5 significant digits


@pytest.fixture(scope="module")
def s1(configs_dir):
    return build_square_net(load_config(configs_dir / "deploy_5m.yaml"))


def test_s1_counts_and_numbering(s1):
    topo = s1.topology
    assert (s1.n_nodes, s1.n_threads) == (40, 64)
    links1 = s1.links + 1  # thesis numbering
    for k, pair in {1: (1, 2), 2: (1, 7), 61: (1, 37), 64: (36, 40)}.items():
        assert tuple(links1[k - 1]) == pair, (
            f"link {k} is {tuple(links1[k - 1])}, docs/models/net.md#topology says {pair}"
        )
    assert topo.n_inner_threads == 2 * 6 * 5


@pytest.mark.parametrize("ns", [2, 3, 6, 11, 23])
def test_inner_links_follow_the_scan_rule(ns):
    topo = SquareNetTopology(ns)
    expected = [
        (i, j)
        for i in range(1, ns * ns + 1)
        for j in range(i + 1, ns * ns + 1)
        if (j == i + 1 and i % ns != 0) or j == i + ns
    ]
    got = [tuple(p) for p in (topo.links[: topo.n_inner_threads] + 1)]
    assert got == expected
    assert topo.n_threads == 2 * ns * (ns - 1) + 4


def test_s1_masses(s1):
    cm = s1.topology.corner_mass_nodes
    M, Mc = s1.masses.sum(), s1.masses[cm].sum()
    assert abs(M - 2.3608) < MASS_TOL_KG, f"total mass {M:.5f} kg, spec 2.3608 kg"
    assert abs(Mc - 2.0494) < MASS_TOL_KG, f"corner mass {Mc:.5f} kg, spec 2.0494 kg"
    assert abs((M - Mc) - 0.3114) < MASS_TOL_KG, f"net proper {M - Mc:.5f} kg, spec 0.3114 kg"
    assert abs(Mc / M - 0.868) < 1e-3, f"M_c/M = {Mc / M:.4f}, spec 0.868"


SPEC_FREQUENCY_TOL = 0.005  # relative: the spec prints omega_n1 as "~382" / "~399" rad/s
MODAL_DAMPING_TOL = 1e-9  # the lowest mode's damping ratio against xi_a = 0.106: eigen-solver round-off


def _axial_matrix(positions, links, coefficients):
    """[3N, 3N] matrix of axial spring (or dashpot) coefficients along the links at the given positions."""
    n = len(positions)
    A = np.zeros((3 * n, 3 * n))
    for (i, j), kk in zip(links, coefficients, strict=True):
        e = positions[j] - positions[i]
        e /= np.linalg.norm(e)
        block = kk * np.outer(e, e)
        for a, b, sign in ((i, i, 1), (j, j, 1), (i, j, -1), (j, i, -1)):
            A[3 * a : 3 * a + 3, 3 * b : 3 * b + 3] += sign * block
    return A


def test_damping_frequency_is_the_lowest_elastic_mode(configs_dir):
    """docs/models/net.md#thread-tension: ~382 rad/s for the 1 m mesh, ~399 rad/s for the 0.5 m mesh; and the
    threads' dashpots damp the taut net's lowest elastic mode at the axial damping ratio xi_a = 0.106 (modal
    analysis of the taut net: zeta_1 = phi^T C phi / (2 omega_1 phi^T M phi))."""
    from netsim.net.model import taut_positions

    for name, expected in (("deploy_5m.yaml", 382.0), ("deploy_5m_fine.yaml", 399.0)):
        cfg = load_config(configs_dir / name)
        net = build_square_net(cfg)
        assert abs(net.damping_frequency - expected) / expected < SPEC_FREQUENCY_TOL, (
            f"{name}: omega_n1 = {net.damping_frequency:.1f} rad/s, spec ~{expected} rad/s"
        )
        x = taut_positions(net.topology, cfg.net)
        K, C = _axial_matrix(x, net.links, net.stiffness), _axial_matrix(x, net.links, net.damping)
        s = 1.0 / np.sqrt(np.repeat(net.masses, 3))
        lam, phi = np.linalg.eigh(K * s[:, None] * s[None, :])
        k1 = int(np.flatnonzero(lam > 1e-9 * lam.max())[0])  # the lowest elastic mode (rigid/mechanism ones below)
        omega1, u = np.sqrt(lam[k1]), phi[:, k1]
        zeta = float(u @ (C * s[:, None] * s[None, :]) @ u) / (2 * omega1)
        assert abs(zeta - 0.106) <= MODAL_DAMPING_TOL, (
            f"{name}: the lowest elastic mode ({omega1:.1f} rad/s) is damped at zeta = {zeta:.6g}, spec xi_a = 0.106"
        )


def test_modal_frequency_of_a_single_spring():
    """Two masses on one spring: omega = sqrt(k / mu)."""
    pos = np.array([[0.0, 0, 0], [1.0, 0, 0]])
    w = lowest_elastic_frequency(pos, np.array([[0, 1]]), np.array([100.0]), np.array([1.0, 2.0]))
    assert np.isclose(w, np.sqrt(100.0 / (2.0 / 3.0)), rtol=1e-10)


def test_stowed_state_and_ejection(s1):
    topo = s1.topology
    pitch = 0.25 * 1.0
    net_pos = s1.positions[: topo.n_net_nodes]
    assert np.allclose(net_pos[:, 2], 0) and np.allclose(net_pos.mean(axis=0), 0, atol=1e-12)
    assert np.isclose(np.linalg.norm(net_pos[1] - net_pos[0]), pitch)
    d = s1.positions[topo.corner_mass_nodes] - s1.positions[topo.corner_net_nodes]
    assert np.allclose(np.linalg.norm(d, axis=1), 0.25 * 1.4142)
    v = s1.velocities[topo.corner_mass_nodes]
    # docs/models/net.md#stowed-state-and-ejection: v_x0 = v_y0 = v_e sin(theta)/sqrt(2) = 1.0607 m/s, v_z0 = v_e cos(theta) = 2.000 m/s
    # (docs/models/scenarios.md's parenthetical "v_x0 = v_y0 = 1" is not consistent with v_e = 2.5, theta = 36.87 deg)
    assert np.allclose(np.abs(v[:, :2]), 2.5 * 0.6 / np.sqrt(2), atol=1e-4), f"in-plane velocity {v[:, :2]}"
    assert np.allclose(v[:, 2], -2.0, atol=1e-4), f"v_z0 = {v[:, 2]}, expected -2 m/s"
    assert np.all(np.sign(v[:, :2]) == np.sign(d[:, :2])), "corner masses fly outward along their diagonal"


def test_failed_corner_perturbation(configs_dir):
    net = build_square_net(load_config(configs_dir / "deploy_5m.yaml", ["ejection.perturbation.failed_corner=3"]))
    speeds = np.linalg.norm(net.velocities[net.topology.corner_mass_nodes], axis=1)
    assert np.allclose(speeds, [2.5, 2.5, 1.25, 2.5])


def test_the_net_height_is_measured_at_the_centre_knot():
    """Odd Ns: the one knot at the net's geometric centre; even Ns: the four knots around it (their mean is the
    centre). Checked on the flat stowed grid, where the centre is the grid's mean position."""
    from netsim.net.topology import SquareNetTopology

    for ns in (5, 6, 11, 23):
        topo = SquareNetTopology(ns)
        col, row = np.divmod(np.arange(ns * ns), ns)[::-1]  # knot i at column i mod Ns, row i div Ns
        xy = np.stack([col, row], axis=1).astype(float)
        centre = xy[topo.centre_nodes].mean(axis=0)
        assert np.allclose(centre, [(ns - 1) / 2, (ns - 1) / 2], atol=1e-12), (
            f"Ns = {ns}: the height's inner point sits at {centre}, not the centre {(ns - 1) / 2}"
        )
