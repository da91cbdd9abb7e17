"""Topology, lumped masses and the damping frequency against model.md §1-3."""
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
        assert tuple(links1[k - 1]) == pair, f"link {k} is {tuple(links1[k - 1])}, model.md §1 says {pair}"
    assert topo.n_inner_threads == 2 * 6 * 5


@pytest.mark.parametrize("ns", [2, 3, 6, 11, 23])
def test_inner_links_follow_the_scan_rule(ns):
    topo = SquareNetTopology(ns)
    expected = [(i, j) for i in range(1, ns * ns + 1) for j in range(i + 1, ns * ns + 1)
                if (j == i + 1 and i % ns != 0) or j == i + ns]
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


def test_damping_frequency_is_the_lowest_elastic_mode(configs_dir):
    """model.md §3: ~382 rad/s for the 1 m mesh, ~399 rad/s for the 0.5 m mesh."""
    for name, expected in (("deploy_5m.yaml", 382.0), ("deploy_5m_fine.yaml", 399.0)):
        net = build_square_net(load_config(configs_dir / name))
        assert abs(net.damping_frequency - expected) / expected < 0.005, (
            f"{name}: omega_n1 = {net.damping_frequency:.1f} rad/s, spec ~{expected} rad/s")
        k = net.stiffness[0]
        assert np.isclose(net.damping[0], 2 * 0.106 * k / net.damping_frequency, rtol=1e-12)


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
    # model.md §4: v_x0 = v_y0 = v_e sin(theta)/sqrt(2) = 1.0607 m/s, v_z0 = v_e cos(theta) = 2.000 m/s
    # (scenarios.md's parenthetical "v_x0 = v_y0 = 1" is not consistent with v_e = 2.5, theta = 36.87 deg)
    assert np.allclose(np.abs(v[:, :2]), 2.5 * 0.6 / np.sqrt(2), atol=1e-4), f"in-plane velocity {v[:, :2]}"
    assert np.allclose(v[:, 2], -2.0, atol=1e-4), f"v_z0 = {v[:, 2]}, expected -2 m/s"
    assert np.all(np.sign(v[:, :2]) == np.sign(d[:, :2])), "corner masses fly outward along their diagonal"


def test_failed_corner_perturbation(configs_dir):
    net = build_square_net(load_config(configs_dir / "deploy_5m.yaml", ["ejection.perturbation.failed_corner=3"]))
    speeds = np.linalg.norm(net.velocities[net.topology.corner_mass_nodes], axis=1)
    assert np.allclose(speeds, [2.5, 2.5, 1.25, 2.5])
