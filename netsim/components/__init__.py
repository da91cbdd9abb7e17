"""The components of a scene and the one registry that builds them from a config.

Each entry of :data:`REGISTRY` reads its config section(s) and returns the components it stands for
(or none). Adding a physical part means: its module here, its config section, and one entry below.
The scene builder and the engine only see :class:`~netsim.lifecycle.Component` objects.
"""

from __future__ import annotations

from collections.abc import Callable

from netsim.config import Config
from netsim.lifecycle import Component, SceneParts
from netsim.net.model import LumpedNet


def _net(cfg: Config, net: LumpedNet) -> list[Component]:
    from netsim.components.net import NetComponent

    return [
        NetComponent(
            net,
            cfg.sim.thread_law,
            cfg.sim.timestep,
            config=cfg.net,
            reach_speed=cfg.sim.thread_reach_speed,
            retries=cfg.sim.thread_retries,
            retry_energy=cfg.sim.thread_retry_energy,
            turning=cfg.sim.thread_turning_stretch,
        )
    ]


def _target(cfg: Config, net: LumpedNet) -> list[Component]:
    if cfg.target.kind == "none":
        return []
    import dataclasses

    from netsim.contact.materials import target_surface
    from netsim.contact.pairs import target_pairs, twin_pairs

    asset = None
    material = "aluminium"
    if cfg.target.kind == "rigid":
        from netsim.targets.assets import resolve_target

        asset = resolve_target(cfg.target)
        material = asset.material
    surface = target_surface(cfg.contact, cfg.target, default_material=material)
    pairs = target_pairs(net, cfg.contact, surface, cfg.net.young_modulus)
    if cfg.contact.friction == "none":
        pairs = dataclasses.replace(pairs, mu_s=0.0 * pairs.mu_s, mu_k=0.0 * pairs.mu_k)
    twins = twin_pairs(net, cfg.contact, cfg.net.young_modulus) if cfg.contact.node_node else None
    if asset is not None:
        from netsim.components.rigid_target import RigidTarget
        from netsim.targets.decompose import asset_hulls

        hulls = asset_hulls(asset)
        if cfg.target.seam_overlap > 0:  # the hulls overlap across their seams (netsim.targets.seams)
            from netsim.targets.seams import overlap_seams

            extruded, report = overlap_seams(hulls.hulls, cfg.target.seam_overlap)
            hulls = dataclasses.replace(hulls, hulls=extruded, manifest={**hulls.manifest, "seam_overlap": report})
        return [
            RigidTarget(
                asset,
                hulls,
                cfg.target,
                pairs,
                twins,
                cfg.sim.timestep,
                cfg.contact.mujoco_law,
                cfg.contact.resolved_omega_h,
                cfg.contact.skin_law,
                cfg.contact.section_point_law,
                cfg.contact.skin_reach_speed,
            )
        ]
    from netsim.components.target import CylinderTarget
    from netsim.contact.geometry import Cylinder

    cyl = Cylinder(cfg.target.centre, cfg.target.radius, cfg.target.height)
    return [CylinderTarget(cyl, pairs, twins, cfg.sim.timestep, cfg.contact.mujoco_law, cfg.contact.resolved_omega_h)]


def _tethered(cfg: Config, net: LumpedNet) -> list[Component]:
    if not cfg.tether.enabled:
        if cfg.closing.kind == "tether":
            raise ValueError("closing.kind: 'tether' needs the main tether (tether.enabled: true)")
        return []
    cords_are_the_line = cfg.closing.kind == "tether" and cfg.closing.tether_line == "cords"
    extra = 0.0
    if cords_are_the_line:
        from netsim.components.closing import tether_cord_perimeter

        extra = tether_cord_perimeter(cfg, net)
    parts = tethered_system(
        cfg.chaser,
        cfg.winch,
        cfg.tether,
        net,
        cfg.sim.thread_law,
        cfg.sim.timestep,
        with_tether=not cords_are_the_line,
        extra_line=extra,
    )
    if cfg.chaser.propulsion.enabled:
        from netsim.components.propulsion import PropulsionComponent

        parts.append(PropulsionComponent(cfg.chaser.propulsion, cfg.sim.timestep))
    if cfg.closing.kind == "tether":  # the closing cords run on the main tether's winch
        from netsim.components.closing import closing_system

        parts += closing_system(cfg, net, cfg.sim.thread_law, cfg.sim.timestep, chaser_winch=parts[1])
    return parts


def _closing(cfg: Config, net: LumpedNet) -> list[Component]:
    if cfg.closing.kind not in ("corner", "perimeter"):
        return []
    from netsim.components.closing import closing_system

    return closing_system(cfg, net, cfg.sim.thread_law, cfg.sim.timestep)


def _orbit(cfg: Config, net: LumpedNet) -> list[Component]:
    if not cfg.orbit.enabled:
        return []
    from netsim.components.orbit import OrbitComponent

    return [OrbitComponent(cfg.orbit, cfg.sim.timestep)]


def tethered_system(
    chaser_cfg,
    winch_cfg,
    tether_cfg,
    net: LumpedNet,
    law: str,
    timestep: float,
    rings=(),
    clamped: bool = False,
    with_tether: bool = True,
    extra_line: float = 0.0,
) -> list[Component]:
    """Chaser, winch and tether (docs/models/chaser_tether_winch.md#chaser), in build order. ``rings``: world points the massless
    reel cord passes through while no bead is out; ``clamped``: a cantilever root at the port;
    ``with_tether``: False leaves the bead tether out (the closing cords are the line);
    ``extra_line``: line paid out at t = 0 beyond the port-net stretch (the cords folded in the net) [m]."""
    import dataclasses

    from netsim.components.chaser import ChaserComponent
    from netsim.components.tether import TetherComponent, chaser_centre, design, initial_line_length
    from netsim.components.winch import WinchComponent

    d = dataclasses.replace(design(tether_cfg, net), rings=tuple(map(tuple, rings)), clamped=clamped)
    chaser = ChaserComponent(chaser_cfg, chaser_centre(chaser_cfg, net), extra_mass=winch_cfg.mass)
    L0 = initial_line_length(d, chaser.port_position0, net.positions[d.attach_node])
    # reel-in stops with the attach node half a segment from the port (or where it started, if closer)
    winch = WinchComponent(
        winch_cfg,
        capacity=max(d.capacity, L0 + d.segment_length) + extra_line,
        initial_length=L0 + extra_line,
        timestep=timestep,
        min_length=min(L0, 0.5 * d.segment_length),
    )
    return [chaser, winch, TetherComponent(d, law, timestep)] if with_tether else [chaser, winch]


#: config section(s) -> the components they stand for, in build order (the net first: its threads are
#: the first tendons)
REGISTRY: list[tuple[str, Callable[[Config, LumpedNet], list[Component]]]] = [
    ("net", _net),
    ("target", _target),
    ("chaser, winch, tether (and a tether-actuated closure)", _tethered),
    ("closing (standard: corner-mass winches and cords)", _closing),
    ("orbit (the circular reference orbit's relative-motion field)", _orbit),
]


def components_for(cfg: Config, net: LumpedNet) -> list[Component]:
    """Every component of a scenario, in build order."""
    out: list[Component] = []
    for _, factory in REGISTRY:
        out.extend(factory(cfg, net))
    return out


__all__ = ["Component", "SceneParts", "REGISTRY", "components_for", "tethered_system"]
