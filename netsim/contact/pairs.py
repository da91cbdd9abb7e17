"""Per-pair contact parameters from the materials of docs/models/contact.md#normal-force and a scenario's config.

One place owns these numbers; both engines read them. Materials: net knots (E_net of ``net``,
``contact.net_poisson_ratio``), aluminium corner masses (``contact.corner_mass_*``) and the target
(its material, netsim.contact.materials). Every node is a sphere of the radius the lumped net gives it (from its mass and
its material density). Pair quantities:

- Hertz stiffness ``k_bar = 4/3 sqrt(R_eq) E* / hertz_divisor`` [N/m^1.5], sphere-plane R_eq = r_i
  against every face of the target (the target's curvature, 1/R = 1 m^-1, is 1-2 % of a node's and
  is neglected), R_eq = r_i r_j / (r_i + r_j) for node-node;
- restitution slope alpha_c [s/m] by material pair (target-knot, target-corner mass from the target's
  material, netsim.contact.materials; net-net);
- static/kinetic friction mu_s, mu_k (node-target only; node-node contacts are frictionless);
- Johnson's G* [Pa] (node-target);
- the linear model's k_c [N/m] and c_c [N s/m]: k_c = k_bar (2 delta_max / 3)^(1/2) with delta_max the
  maximum penetration of an undamped Hertz impact at ``contact.linear_reference_speed`` v_ref
  (docs/models/contact.md#normal-force leaves delta_max open), and c_c = 2 xi sqrt(m_c k_c) with xi the damping ratio whose
  half-cycle restitution is e = 1 - alpha_c v_ref (netsim's choice, so that the linear model and the
  Hunt-Crossley family dissipate alike at the reference speed).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from netsim.laws.contact import (
    damping_ratio_for_restitution,
    effective_modulus,
    effective_shear_modulus,
    equivalent_radius,
    hertz_max_penetration,
    hertz_stiffness,
)
from netsim.laws.tendon_limit import thread_solver_parameters


@dataclass(frozen=True)
class PairSet:
    """Contact pairs ``i[p]`` (and ``j[p]``, -1 for the target) with their parameters [P]."""

    i: np.ndarray
    j: np.ndarray
    radius_sum: np.ndarray  # r_i (+ r_j) [m]: the surfaces touch when the centre distance equals it
    R_eq: np.ndarray  # [m]
    k_bar: np.ndarray  # [N/m^1.5]
    alpha_c: np.ndarray  # [s/m]
    m_c: np.ndarray  # [kg]: m_i (node-target) or the reduced mass
    k_lin: np.ndarray  # [N/m]
    c_lin: np.ndarray  # [N s/m]
    mu_s: np.ndarray  # [-] (zero for node-node)
    mu_k: np.ndarray  # [-]
    G_star: np.ndarray  # [Pa]

    @property
    def size(self) -> int:
        return int(self.i.size)

    def subset(self, index) -> PairSet:
        """The pairs at ``index`` (an index array or a slice), every parameter with them."""
        return dataclasses.replace(self, **{f.name: getattr(self, f.name)[index] for f in dataclasses.fields(self)})


def _linear(k_bar, m_c, alpha_c, v_ref):
    delta_max = hertz_max_penetration(k_bar, m_c, v_ref)
    k_lin = k_bar * np.sqrt(2.0 * delta_max / 3.0)
    e = np.clip(1.0 - alpha_c * v_ref, 1e-6, 1.0)
    return k_lin, 2.0 * damping_ratio_for_restitution(e) * np.sqrt(m_c * k_lin)


def target_pairs(net, contact, surface, young_modulus_net: float) -> PairSet:
    """Every node against the target, whose material is ``surface`` (netsim.contact.materials.TargetSurface)."""
    corner = np.asarray(net.is_corner_mass, bool)
    E = np.where(corner, contact.corner_mass_young_modulus, young_modulus_net)
    nu = np.where(corner, contact.corner_mass_poisson_ratio, contact.net_poisson_ratio)
    r = np.asarray(net.radii, float)
    m = np.asarray(net.masses, float)
    E_T, nu_T = surface.young_modulus, surface.poisson_ratio
    E_star = effective_modulus(E, nu, E_T, nu_T)
    # the knots' shear modulus is the braid's measured one; the corner masses and the target are isotropic
    G = np.where(corner, E / (2 * (1 + nu)), contact.net_shear_modulus)
    G_star = effective_shear_modulus(G, nu, E_T / (2 * (1 + nu_T)), nu_T)
    k_bar = hertz_stiffness(r, E_star, contact.hertz_divisor)
    alpha = np.where(corner, surface.restitution_slope_corner, surface.restitution_slope_knot)
    mu_s = np.where(corner, surface.static_friction_corner, surface.static_friction_knot)
    k_lin, c_lin = _linear(k_bar, m, alpha, contact.linear_reference_speed)
    n = net.n_nodes
    return PairSet(
        i=np.arange(n),
        j=np.full(n, -1),
        radius_sum=r,
        R_eq=r,
        k_bar=k_bar,
        alpha_c=alpha,
        m_c=m,
        k_lin=k_lin,
        c_lin=c_lin,
        mu_s=mu_s,
        mu_k=mu_s / contact.static_to_kinetic,
        G_star=G_star,
    )


def node_pairs(net, contact, young_modulus_net: float) -> PairSet:
    """All pairs of nodes (i < j), frictionless."""
    corner = np.asarray(net.is_corner_mass, bool)
    E = np.where(corner, contact.corner_mass_young_modulus, young_modulus_net)
    nu = np.where(corner, contact.corner_mass_poisson_ratio, contact.net_poisson_ratio)
    r = np.asarray(net.radii, float)
    m = np.asarray(net.masses, float)
    i, j = np.triu_indices(net.n_nodes, k=1)
    R_eq = equivalent_radius(r[i], r[j])
    k_bar = hertz_stiffness(R_eq, effective_modulus(E[i], nu[i], E[j], nu[j]), contact.hertz_divisor)
    n_corner = corner[i].astype(int) + corner[j].astype(int)
    alpha = np.choose(
        n_corner, [contact.restitution_slope_net_net, contact.restitution_slope_al_net, contact.restitution_slope_al_al]
    )
    m_c = m[i] * m[j] / (m[i] + m[j])
    k_lin, c_lin = _linear(k_bar, m_c, alpha, contact.linear_reference_speed)
    zero = np.zeros(i.size)
    return PairSet(
        i=i,
        j=j,
        radius_sum=r[i] + r[j],
        R_eq=R_eq,
        k_bar=k_bar,
        alpha_c=alpha,
        m_c=m_c,
        k_lin=k_lin,
        c_lin=c_lin,
        mu_s=zero,
        mu_k=zero,
        G_star=zero,
    )


def twin_pairs(net, contact, young_modulus_net: float) -> PairSet:
    """Each node against an identical node (R_eq = r/2, m_c = m/2): per-node node-node parameters for
    engines that mix two geoms' values (MuJoCo)."""
    corner = np.asarray(net.is_corner_mass, bool)
    E = np.where(corner, contact.corner_mass_young_modulus, young_modulus_net)
    nu = np.where(corner, contact.corner_mass_poisson_ratio, contact.net_poisson_ratio)
    r = np.asarray(net.radii, float)
    m_c = 0.5 * np.asarray(net.masses, float)
    k_bar = hertz_stiffness(0.5 * r, effective_modulus(E, nu, E, nu), contact.hertz_divisor)
    alpha = np.where(corner, contact.restitution_slope_al_al, contact.restitution_slope_net_net)
    k_lin, c_lin = _linear(k_bar, m_c, alpha, contact.linear_reference_speed)
    idx = np.arange(net.n_nodes)
    zero = np.zeros(idx.size)
    return PairSet(
        i=idx,
        j=idx,
        radius_sum=2 * r,
        R_eq=0.5 * r,
        k_bar=k_bar,
        alpha_c=alpha,
        m_c=m_c,
        k_lin=k_lin,
        c_lin=c_lin,
        mu_s=zero,
        mu_k=zero,
        G_star=zero,
    )


def pair_solver_parameters(
    pairs: PairSet, invweight: np.ndarray, timestep: float, law: str, omega_h: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(solref [P, 2], solimp [P, 5], k [P] N/m, c [P] N s/m) of MuJoCo contact rows for ``pairs``.

    The one place that turns the linear contact law (k_c, c_c) into MuJoCo's solver parameters.
    ``invweight`` [P]: the row's inverse mass (the two bodies' invweight0 summed) [1/kg].

    - 'implicit': k_c, c_c as a backward-Euler spring-damper row (netsim.laws.tendon_limit, the thread
      law). Exact as h -> 0, stable at any step, but a contact with omega h >> 1 (omega = sqrt(k_c/m_c))
      ends within one step and its restitution is set by the step, not the material: a knot on
      aluminium at 2 m/s rebounds with e = 0.10 at h = 1 ms, 0.55 at 2 ms, 0.14 at 1e-4 s and 0.71 at
      1e-5 s, against the material's 0.9 (measured, tests/test_targets.py).
    - 'resolved': the stiffness is capped at m_c (omega_h / h)^2 so that an impact lasts at least
      pi / omega_h steps, the damping keeps the pair's damping ratio (c = 2 xi sqrt(m_c k), the xi
      whose restitution is e = 1 - alpha_c v_ref), and the row applies that force explicitly (MuJoCo's
      direct solref): the restitution is the material's to ~1 % at any step, the normal force never
      pulls, and the penetration grows to about v0 h / omega_h (13 mm at 2 m/s, 2 ms, 0.3).
      Pairs already soft enough keep k_c, c_c exactly.
    """
    k, c = np.asarray(pairs.k_lin, float), np.asarray(pairs.c_lin, float)
    w = np.asarray(invweight, float)
    if law == "implicit":
        solref, solimp = thread_solver_parameters("implicit", k, c, w, timestep)
        return solref, solimp, k, c
    if law != "resolved":
        raise ValueError(f"unknown contact law {law!r}")
    k_cap = np.asarray(pairs.m_c, float) * (omega_h / timestep) ** 2
    k_eff = np.minimum(k, k_cap)
    c_eff = c * np.sqrt(k_eff / k)  # same damping ratio
    solref, solimp = thread_solver_parameters("explicit", k_eff, c_eff, w, timestep)
    return solref, solimp, k_eff, c_eff
