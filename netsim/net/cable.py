"""The cable-based net (docs/models/cable_net.md#cable-model): every thread a chain of ``sections`` slender sections, with the
thread's mass distributed along it, so that contact is found along the threads (with the collision
skin, ``net.thread_contact: skin``, docs/notes/cable_net.md).

:func:`subdivide` turns a lumped net into its cable net, the same scene for every engine:

- **Nodes.** The knots and corner masses keep their indices (thesis order); each thread adds
  ``sections - 1`` section points after them, thread after thread in thread order. A section point's
  sphere has the thread's radius. The thread's mass rho pi r^2 l_k0 is placed by ``mass``
  (``net.cable_mass``), and the net's total mass is the lumped net's either way:

  - ``'source'`` (docs/models/cable_net.md#cable-model): the knots carry only their own mass, m_knot and m_CM, and each section
    point 1 / (n - 1) of its thread's. A knot of l_knot = 5 mm weighs 22 mg against a section's
    ~10^6 N/m: its axial mode needs steps of ~1e-5 s (the implicit thread law's impedance limit);
  - ``'lumped_chain'`` (netsim's default): each section's mass at its two ends, as the lumped net does
    with whole threads and the tether with its beads: a section point carries 1 / n of its thread's
    mass, a knot its own plus half a section of every thread it ties. The mass a knot sees is then a
    section's, and 4 sections per thread run at 5e-4 s.
- **Threads.** Each thread becomes ``sections`` tension-only Kelvin-Voigt sections of rest length
  l_k0 / n, in order from the thread's first node to its second. The axial law per unit length is the
  thread's: a section's stiffness is n k_k (EA over its length) and its damping n c_k, so the n sections
  in series stretch and damp as the lumped thread did (c_k = 2 xi k_k / omega_n1 with the lumped
  net's omega_n1: the net's first mode is the same net).
- **Stowing.** A thread whose knots are stowed closer than its rest length zig-zags between them
  (docs/models/cable_net.md#cable-model: "a zig-zag through way points so that knots sit where the lumped model puts them"):
  the section points alternate between the straight line and a way point offset along +z (behind the
  net, away from the shot), so each section has exactly its rest length. An odd section count leaves
  the last section on the line, slack by the zig-zag's projection. A thread at or beyond its rest
  length is stowed straight.
- **Ejection.** A section point starts with the velocity interpolated linearly along the thread
  between its two ends' (a corner thread's points move between the knot's and the bullet's).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

#: direction of the zig-zag's way points: +z, behind the stowed net (the shot goes to -z, docs/models/net.md#stowed-state-and-ejection)
ZIGZAG_DIRECTION = np.array([0.0, 0.0, 1.0])


def subdivide(
    net, sections: int, thread_radius: np.ndarray, own_mass: np.ndarray, density: float, mass: str = "lumped_chain"
):
    """The cable net of lumped net ``net`` (a netsim.net.model.LumpedNet): ``sections`` >= 2 per thread;
    ``thread_radius`` [K] each thread's radius [m]; ``own_mass`` [N] each node's own mass without
    thread (m_knot, or m_CM for a bullet) [kg]; ``density`` the threads' rho [kg/m^3]; ``mass`` where
    the threads' mass goes, 'source' or 'lumped_chain' (module docstring)."""
    if sections < 2:
        raise ValueError(f"net.cable_sections must be at least 2 (got {sections}): one section is the lumped net")
    n, K, N = int(sections), net.n_threads, net.n_nodes
    links, rest = net.links, net.rest_length
    thread_mass = density * np.pi * np.asarray(thread_radius, float) ** 2 * rest  # [K]
    inner = n - 1  # section points per thread
    S = K * inner
    point_thread = np.repeat(np.arange(K), inner)  # [S] the thread each point lies on
    point_rank = np.tile(np.arange(1, n), K)  # [S] 1..n-1 along its thread
    first = N + np.arange(K) * inner  # [K] index of each thread's first point

    # chains: node i -> p1 -> ... -> p_{n-1} -> node j, section after section
    chain = np.empty((K, n + 1), dtype=np.int64)
    chain[:, 0], chain[:, -1] = links[:, 0], links[:, 1]
    chain[:, 1:-1] = first[:, None] + np.arange(inner)[None, :]
    new_links = np.stack([chain[:, :-1].ravel(), chain[:, 1:].ravel()], axis=1)
    link_thread = np.repeat(np.arange(K), n)  # [K n] the thread each section belongs to

    knots = np.asarray(own_mass, float).copy()
    if mass == "source":
        points = thread_mass[point_thread] / inner
    elif mass == "lumped_chain":
        points = thread_mass[point_thread] / n
        np.add.at(knots, links[:, 0], thread_mass / (2 * n))
        np.add.at(knots, links[:, 1], thread_mass / (2 * n))
    else:
        raise ValueError(f"unknown cable mass model {mass!r}")
    masses = np.concatenate([knots, points])
    radii = np.concatenate([net.radii, np.asarray(thread_radius, float)[point_thread]])
    positions = np.concatenate([net.positions, zigzag_points(net.positions, links, rest, n)])
    frac = (point_rank / n)[:, None]
    v_i, v_j = net.velocities[links[point_thread, 0]], net.velocities[links[point_thread, 1]]
    velocities = np.concatenate([net.velocities, (1 - frac) * v_i + frac * v_j])

    extra = dict(net.extra)
    extra.update(
        {
            "model": "cable",
            "sections_per_thread": n,
            "cable_mass": mass,
            "n_knots": N,
            "link_thread": link_thread,
            "point_thread": point_thread,
            "thread_rest_length": np.asarray(rest, float).copy(),
        }
    )
    return replace(
        net,
        positions=positions,
        velocities=velocities,
        masses=masses,
        radii=radii,
        fixed=np.concatenate([net.fixed, np.zeros(S, bool)]),
        links=new_links,
        rest_length=np.repeat(rest / n, n),
        stiffness=np.repeat(net.stiffness * n, n),
        damping=np.repeat(net.damping * n, n),
        is_corner_mass=np.concatenate([net.is_corner_mass, np.zeros(S, bool)]),
        extra=extra,
    )


def zigzag_points(positions: np.ndarray, links: np.ndarray, rest_length: np.ndarray, sections: int) -> np.ndarray:
    """[K (n - 1), 3] the stowed section points (module docstring): along each thread from its first
    node, on the line at even ranks and at the way point offset along ZIGZAG_DIRECTION (or, for a
    thread along z, along x) at odd ranks, with the offset that gives each section its rest length."""
    n = sections
    a, b = positions[links[:, 0]], positions[links[:, 1]]
    d = b - a
    span = np.linalg.norm(d, axis=1)  # [K]
    step = span / n  # each section's projection on the line
    seg = rest_length / n
    offset = np.sqrt(np.maximum(seg**2 - step**2, 0.0))  # way point's distance from the line
    # the offset direction: ZIGZAG_DIRECTION less its part along the thread
    u = d / np.maximum(span, 1e-300)[:, None]
    w = ZIGZAG_DIRECTION - (u @ ZIGZAG_DIRECTION)[:, None] * u
    along_z = np.linalg.norm(w, axis=1) < 1e-9
    w[along_z] = np.array([1.0, 0.0, 0.0]) - u[along_z, 0:1] * u[along_z]
    w /= np.linalg.norm(w, axis=1)[:, None]
    ranks = np.arange(1, n)
    odd = (ranks % 2 == 1).astype(float)
    pts = (
        a[:, None, :]
        + (ranks / n)[None, :, None] * d[:, None, :]
        + (offset[:, None, None] * odd[None, :, None]) * w[:, None, :]
    )
    return pts.reshape(-1, 3)


def net_proper_nodes(n_knots_and_bullets: int, n_net_knots: int, n_nodes: int) -> np.ndarray:
    """The net proper's node indices: its knots (0 .. n_net_knots-1) and, in a cable net, the
    section points after the knots and bullets (n_knots_and_bullets .. n_nodes-1); the corner
    bullets are not the net proper (docs/models/net.md#lumped-masses)."""
    return np.concatenate([np.arange(n_net_knots), np.arange(n_knots_and_bullets, n_nodes)])
