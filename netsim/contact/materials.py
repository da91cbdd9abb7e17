"""Materials of targets and the parameters of each contact-pair type (docs/models/contact.md#normal-force, §11).

One place owns the mapping from a target's material to the numbers the pair law needs
(netsim.contact.pairs): the target's E and nu, and per node type (net knot, aluminium corner mass) the
static friction coefficient and the restitution slope alpha_c. The pair values themselves are config
fields (``contact.*``), so a scenario can set the published value it uses (S4: Al-net 0.19, S5: 0.15).
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Material:
    """Elastic constants of a target material."""

    young_modulus: float  # [Pa]
    poisson_ratio: float  # [-]


#: docs/models/targets.md#target-bodies: aluminium E = 69 GPa, nu = 0.33; rock E = 50 GPa, nu = 0.25
MATERIALS: dict[str, Material] = {
    "aluminium": Material(69e9, 0.33),
    "rock": Material(50e9, 0.25),
}


@dataclass(frozen=True)
class TargetSurface:
    """What the pair law needs of a target: its elastic constants and, per node type, mu_s and alpha_c."""

    material: str
    young_modulus: float  # E_T [Pa]
    poisson_ratio: float  # nu_T [-]
    static_friction_knot: float  # mu_s, net knot on the target [-]
    static_friction_corner: float  # mu_s, aluminium corner mass on the target [-]
    restitution_slope_knot: float  # alpha_c [s/m]
    restitution_slope_corner: float  # alpha_c [s/m]


def target_surface(contact, target, default_material: str = "aluminium") -> TargetSurface:
    """The surface of a target (config ``target``) with the pair values of config ``contact``.
    ``default_material``: the asset's material when the config names none."""
    name = target.material or default_material
    mat = MATERIALS[name]
    E = target.young_modulus if target.young_modulus is not None else mat.young_modulus
    nu = target.poisson_ratio if target.poisson_ratio is not None else mat.poisson_ratio
    if name == "aluminium":
        mu_knot, mu_corner = contact.static_friction_al_net, contact.static_friction_al_al
        a_knot, a_corner = contact.restitution_slope_al_net, contact.restitution_slope_al_al
    elif name == "rock":
        mu_knot = mu_corner = contact.static_friction_rock
        a_knot, a_corner = contact.restitution_slope_rock_net, contact.restitution_slope_rock_al
    else:  # pragma: no cover - MATERIALS and this table are kept together
        raise KeyError(name)
    return TargetSurface(name, E, nu, mu_knot, mu_corner, a_knot, a_corner)
