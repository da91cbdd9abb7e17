"""The reference engine of a config: its contact model and its solver settings (the MuJoCo scene's
counterpart is netsim.scene.builder with the components)."""

from __future__ import annotations

from netsim.config import Config
from netsim.net.model import LumpedNet


def target_geometry(cfg: Config):
    """The target's contact geometry for the reference engine, or None."""
    if cfg.target.kind == "cylinder":
        from netsim.contact.geometry import Cylinder

        return Cylinder(cfg.target.centre, cfg.target.radius, cfg.target.height)
    return None


def reference_contacts(cfg: Config, net: LumpedNet):
    """The reference engine's contact model of a config (None without a target)."""
    cyl = target_geometry(cfg)
    if cyl is None:
        return None
    from netsim.contact.materials import target_surface
    from netsim.contact.pairs import node_pairs, target_pairs
    from netsim.reference.contacts import NetContacts

    c = cfg.contact
    return NetContacts(
        cyl,
        target_pairs(net, c, target_surface(c, cfg.target), cfg.net.young_modulus),
        node_pairs(net, c, cfg.net.young_modulus) if c.node_node else None,
        c.normal_model,
        c.friction,
        c.bristle_stiffness,
        c.bristle_damping,
        c.stick_velocity,
    )


def reference_engine(cfg: Config, net: LumpedNet):
    """The ReferenceEngine of a config; ValueError (one line, naming the field) for what it cannot run."""
    from netsim.reference.engine import ReferenceEngine

    if cfg.tether.enabled:
        raise ValueError("engine: the reference engine has no tether model yet; use engine: mujoco")
    if cfg.net.bending != "none":
        raise ValueError("engine: the reference engine has no bending model yet (net.bending); use engine: mujoco")
    if cfg.target.kind == "rigid":
        raise ValueError(
            "engine: the reference engine knows only the analytic cylinder target; a rigid "
            "(mesh) target needs engine: mujoco"
        )
    r = cfg.reference
    contacts = reference_contacts(cfg, net)
    if contacts is not None and r.method in ("Radau", "BDF", "LSODA"):
        raise ValueError(
            f"reference.method: {r.method} has no contact Jacobian; use DOP853, RK45 or RK23 with a target"
        )
    return ReferenceEngine(
        net,
        timestep=r.hook_interval or cfg.output.period,
        rtol=r.rtol,
        atol=r.atol,
        method=r.method,
        gravity=cfg.sim.gravity,
        contacts=contacts,
        compiled=r.compiled,
    )
