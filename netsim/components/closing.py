"""Closing mechanisms (docs/models/closing.md#cords-and-rings): cords through rings on net nodes, reeled by winches.

:func:`closing_system` builds, from the config's ``closing`` section, the cords (netsim.components.cord)
and, for the standard closures, one winch per corner mass (netsim.components.winch, hosted in the
corner mass's body), plus a :class:`ClosingActivation` that starts the reel-in at a time or at the
first net-target contact plus a delay.

Geometry (netsim.net.topology): the mouth's perimeter runs bottom-left, bottom-right, top-right,
top-left; side k joins perimeter corner k to k+1; corner masses sit beyond the net corners. Each
cord's rest length is its route's length in the flat, fully deployed net (times ``closing.slack``),
so the cords are slack while the net is stowed and opening.
"""

from __future__ import annotations

import numpy as np

from netsim.components.cord import CordComponent, CordDesign
from netsim.config import WinchConfig, WinchPhase
from netsim.lifecycle import Component
from netsim.scene import names

#: corner-mass order (topology.corner_mass_nodes) of the perimeter's corners, in perimeter order
PERIMETER_CORNERS = (0, 1, 3, 2)


def side_nodes(topology) -> list[np.ndarray]:
    """The four sides of the mouth: [Ns] 0-based knots each, from perimeter corner k to corner k+1."""
    ns = topology.nodes_per_side
    per = topology.perimeter
    sides = []
    for k in range(4):
        idx = [(k * (ns - 1) + j) % len(per) for j in range(ns)]
        sides.append(per[idx])
    return sides


def attachment_positions(ns: int, rings: str) -> list[int]:
    """0-based positions along a side (0 and ns-1 are the corners) of the rings between the corners:
    docs/models/closing.md#cords-and-rings's two attachment nodes i = floor((Ns-1)/3), j = Ns - i (1-based), or every node."""
    if rings == "every_node":
        return list(range(1, ns - 1))
    i = (ns - 1) // 3
    j = ns - i
    return sorted({i - 1, j - 1} - {0, ns - 1})


def deployed_positions(net) -> np.ndarray:
    """[N, 3] the nodes in the flat, fully deployed net (knots on the l0 grid centred at the origin,
    corner masses l_CT0 out along the diagonals), z = 0."""
    topo = net.topology
    ns = topo.nodes_per_side
    l0 = float(net.thread_rest_length[0])
    cr = topo.grid_col_row.astype(float)
    pos = np.zeros((topo.n_nodes, 3))
    pos[: topo.n_net_nodes, :2] = (cr - 0.5 * (ns - 1)) * l0
    l_ct = float(net.thread_rest_length[-1])
    for corner_knot, cm in zip(topo.corner_net_nodes, topo.corner_mass_nodes):
        d = pos[corner_knot, :2] / np.linalg.norm(pos[corner_knot, :2])
        pos[cm, :2] = pos[corner_knot, :2] + l_ct * d
    return pos


def _path_length(points: np.ndarray) -> float:
    return float(np.linalg.norm(np.diff(points, axis=0), axis=1).sum())


def tether_cord_routes(cfg, net) -> list[list[int]]:
    """The node routes of the tether-actuated closure's cords: central knot, net corner, the side's
    rings, the next net corner."""
    topo = net.topology
    ns = topo.nodes_per_side
    mid = [(ns - 1) // 2] if cfg.closing.rings == "published" else list(range(1, ns - 1))
    return [[topo.central_node, int(side[0]), *[int(side[p]) for p in mid], int(side[-1])] for side in side_nodes(topo)]


def tether_cord_perimeter(cfg, net) -> float:
    """The longest rest length of the tether-actuated cords beyond the central knot [m]: what the
    winch holds paid out, beyond the port-centre stretch, at t = 0 when the cords are the line."""
    flat = deployed_positions(net)
    return max(cfg.closing.slack * _path_length(flat[route]) for route in tether_cord_routes(cfg, net))


class ClosingActivation(Component):
    """Starts the closing winches' reel-in at ``closing.activation_time``, or at the first contact
    (any MuJoCo contact: node-target) plus ``closing.activation_delay``. Until then the winches hold
    (standard closures) or follow their own schedule (tether-actuated: the config's winch schedule)."""

    kind = "closing"

    def __init__(self, cfg, winches: list, cords: list, reel_phases):
        self.cfg, self.winches, self.cords = cfg, winches, cords
        self.reel_phases = reel_phases  # callable start_time -> the winch phases from then on
        self.activated_at: float | None = None
        self.first_contact: float | None = None

    def bind(self, model, data) -> None:
        self.data = data

    def before_step(self, engine) -> None:
        if self.activated_at is not None:
            return
        t = engine.time
        if self.cfg.activation == "contact":
            if self.first_contact is None and self.data.ncon > 0:
                self.first_contact = t
            if self.first_contact is None or t + 1e-12 < self.first_contact + self.cfg.activation_delay:
                return
        elif t + 1e-12 < self.cfg.activation_time:
            return
        self.activated_at = t
        for w in self.winches:
            w.phases = self.reel_phases(t)
            w._phase_index = 0

    def observables(self) -> list:
        from netsim.observe import scalar

        return [
            scalar(
                "activated_s",
                "s",
                lambda e: float("nan") if self.activated_at is None else self.activated_at,
                doc="when the closure was activated (NaN: not yet)",
            )
        ]

    def topology(self) -> dict:
        return {"kind": self.cfg.kind, "rings": self.cfg.rings, "activation": self.cfg.activation}


def closing_system(cfg, net, law: str, timestep: float, chaser_winch=None) -> list[Component]:
    """The closing mechanism of config ``cfg`` (the whole Config) for ``net``: winches, cords, activation.
    ``chaser_winch``: the main tether's winch (the tether-actuated closure reels its cords)."""
    from netsim.components.winch import WinchComponent

    c = cfg.closing
    if c.kind == "none":
        return []
    topo = net.topology
    if topo is None:
        raise ValueError("closing: a closing mechanism needs the square net's topology")
    ns = topo.nodes_per_side
    EA = c.cord_young_modulus * np.pi * c.cord_radius**2
    flat = deployed_positions(net)
    sides = side_nodes(topo)
    rings = attachment_positions(ns, c.rings)
    out: list[Component] = []
    if c.kind in ("corner", "perimeter") and c.model == "source":
        loop = []
        for k in range(4):
            loop.append(int(topo.corner_mass_nodes[PERIMETER_CORNERS[k]]))
            if c.kind == "perimeter":
                loop += [int(sides[k][p]) for p in rings]
        pairs = [(loop[i], loop[(i + 1) % len(loop)]) for i in range(len(loop))]
        return [SourceClosure(c, pairs, EA, timestep)]
    if c.kind in ("corner", "perimeter"):
        winches, cords = [], []
        for k in range(4):
            cm_from = int(topo.corner_mass_nodes[PERIMETER_CORNERS[k]])
            cm_to = int(topo.corner_mass_nodes[PERIMETER_CORNERS[(k + 1) % 4]])
            via = [int(sides[k][p]) for p in rings] if c.kind == "perimeter" else []
            route_nodes = [cm_from, *via, cm_to]
            rest = c.slack * _path_length(flat[route_nodes])
            wcfg = WinchConfig(
                schedule=(WinchPhase(start=0.0, mode="locked"),),
                mass=c.winch_mass,
                radius=c.winch_radius,
                motor_force_limit=c.tension_limit,
                max_rate=max(c.reel_rate, 0.1),
            )
            w = WinchComponent(
                wcfg,
                capacity=rest,
                initial_length=rest,
                timestep=timestep,
                min_length=0.05 * rest,
                prefix=f"closing_{k + 1}/",
                host_node=cm_from,
            )
            cord = CordComponent(
                CordDesign(
                    route=tuple(names.node_site(i) for i in route_nodes[1:]),
                    rest_length=rest,
                    axial_stiffness=EA,
                    damping_ratio=c.cord_damping_ratio,
                ),
                law,
                timestep,
                prefix=f"closing_{k + 1}/",
                winch=w,
            )
            # the winch's exit is the host corner mass's site: the cord's own route starts after it
            winches.append(w)
            cords.append(cord)
        out += winches + cords

        def reel(t0):
            return (WinchPhase(start=0.0, mode="locked"), WinchPhase(start=t0, mode="rate", rate=-c.reel_rate))

        out.append(ClosingActivation(c, winches, cords, reel))
        return out
    # tether-actuated: cords on the chaser's winch, through the central knot, a net corner, the side's
    # rings, fixed at the next net corner. The cords are closing.tether_slack shorter than the bead
    # tether from the port to the central knot: reeling in pulls on the cords (through the central
    # ring, so the mouth cinches), not on the tether (which would pull the net off the target)
    if chaser_winch is None:
        raise ValueError("closing.kind: 'tether' needs the main tether (tether.enabled: true)")
    centre = topo.central_node
    cords = []
    L_w0 = chaser_winch.initial_length
    # with the cords as the line, the drum holds their stretch beyond the central knot paid out at
    # t = 0 (it lies folded in the stowed net), so reeling in can take it all: L_w0 = L_port-centre + P
    P = tether_cord_perimeter(cfg, net) if c.tether_line == "cords" else 0.0
    for k, route_nodes in enumerate(tether_cord_routes(cfg, net)):
        slack = min(c.tether_slack, L_w0) if c.tether_line == "beads" else 0.0
        rest = L_w0 - P - slack + c.slack * _path_length(flat[route_nodes])
        cords.append(
            CordComponent(
                CordDesign(
                    route=tuple(names.node_site(i) for i in route_nodes),
                    rest_length=rest,
                    axial_stiffness=EA,
                    damping_ratio=c.cord_damping_ratio,
                    perimeter_from=1,
                ),
                law,
                timestep,
                prefix=f"closing_{k + 1}/",
                winch=chaser_winch,
            )
        )

    # the reel-in starts by the closing activation: the chaser's winch switches to its PD law (the
    # config's winch.pd_* fields) at activation_time or at first contact + activation_delay
    def reel_pd(t0):
        return (WinchPhase(start=0.0, mode="free"), WinchPhase(start=t0, mode="pd"))

    out += cords + [ClosingActivation(c, [chaser_winch], cords, reel_pd)]
    if c.tether_line == "cords":
        out.append(CordLine(cords, centre, EA))
    return out


class CordLine(Component):
    """The line from the chaser's winch when the closing cords are it (no bead tether): the winch reels
    and watches it as it would a tether (winch_tension, max_tension), and it declares the observables
    every line has (netsim.observe.line_observables: span port -> central knot,
    tensions, shape)."""

    kind = "cord_line"

    def __init__(self, cords: list, centre_node: int, EA: float):
        self.cords, self.centre, self.EA = cords, centre_node, EA

    def bind(self, model, data) -> None:
        self.data = data
        self._port = model.site(self.cords[0].winch.exit_site).id
        self._centre = model.site(names.node_site(self.centre)).id

    def max_tension(self) -> float:
        return max(c.tension() for c in self.cords)

    def winch_tension(self) -> float:
        """The line's pull on the drum: the cords' tensions summed [N]."""
        return float(sum(c.tension() for c in self.cords))

    def shape(self) -> np.ndarray:
        return np.stack([self.data.site_xpos[self._centre], self.data.site_xpos[self._port]])

    def deployed_length(self) -> float:
        p = self.shape()
        return float(np.linalg.norm(p[1] - p[0]))

    def observables(self) -> list:
        from netsim.components.lines import line_observables

        return line_observables(self)

    def topology(self) -> dict:
        return {
            "n_beads": 0,
            "segment_length_m": 0.0,
            "bead_mass_kg": 0.0,
            "EA_N": self.EA,
            "EI_Nm2": 0.0,
            "attach_node": self.centre,
            "line": "closing cords",
        }


class SourceClosure(ClosingActivation):
    """The source's standard closure (``closing.model: source``, docs/models/closing.md#cords-and-rings): from activation a constant
    force F pulls each pair of adjacent nodes along the closing path (the corner masses, and for the
    perimeter closure the attachment knots between them) towards each other, equal and opposite, so
    momentum is untouched; its work is booked (``closing_pull_work_J``). A pair that comes within the
    latch distance is latched for the rest of the run: the source's distance joints, "defined with a
    maximum distance of zero and disabled", enabled at 1 m. netsim reads that as a joint that lets the
    pair come closer but never separate: a tension-only tendon limit between the two nodes whose
    maximum length ratchets down to the pair's distance each step (a maximum of zero at once would
    snap the pair shut in one step). The latch rows are stiff cords: EA of ``closing.cord_radius`` over
    the latch distance, with the cords' damping ratio.

    Near contact the pull fades: within PULL_FADE_FRACTION of the latch distance it is F |d| / d_fade
    (a soft spring, F / d_fade = 10 N/m at the defaults), and a latch never ratchets below d_fade. A
    constant pull whose direction flips as a pair crosses zero separation pumps energy under time
    stepping: without the fade the S8 perimeter closure's latched knots reached 81 m/s by 20 s and the
    run diverged at 58 s (1 N) and 67 s (0.3 N). Two nodes the source's joint holds "together" are, in
    a lumped net, two knots of finite size: 0.1 m apart is together."""

    applies_forces = True  # the constant pull, through qfrc_applied

    PULL_FADE_FRACTION = 0.1  # of closing.source_latch_distance: the pull's fade and the latch's floor

    def __init__(self, cfg, pairs: list[tuple[int, int]], EA: float, timestep: float):
        super().__init__(cfg, [], [], None)
        self.pairs = pairs
        self.EA, self.h = EA, timestep
        self.pull_work = 0.0  # J since t = 0
        self.latched = np.zeros(len(pairs), bool)
        self._force = np.zeros((len(pairs), 3))

    @staticmethod
    def latch_name(k: int) -> str:
        return f"closing/latch_{k + 1}"

    def add_to_spec(self, spec, parts) -> None:
        self.parts = parts
        for k, (a, b) in enumerate(self.pairs):
            t = spec.add_tendon(
                name=self.latch_name(k), limited=1, range=[0.0, 1e6], width=0.004, rgba=(1.0, 0.6, 0.1, 1.0)
            )
            t.wrap_site(names.node_site(a))
            t.wrap_site(names.node_site(b))

    def after_compile(self, model) -> None:
        from netsim.laws.tendon_limit import thread_solver_parameters

        self.ids = ids = np.array([model.tendon(self.latch_name(k)).id for k in range(len(self.pairs))])
        w = model.tendon_invweight0[ids]
        K = np.full(len(ids), self.EA / self.cfg.source_latch_distance)
        # the pair's axial mode: reduced mass 1 / w (w = 1/m_a + 1/m_b), damped at the cords' ratio
        C = 2.0 * self.cfg.cord_damping_ratio * np.sqrt(K / w)
        solref, solimp = thread_solver_parameters("implicit", K, C, w, self.h)
        model.tendon_solref_lim[ids] = solref
        model.tendon_solimp_lim[ids] = solimp

    def bind(self, model, data) -> None:
        super().bind(model, data)
        self.model = model
        net = self.parts.require("net", "the source closure")
        self._dadr = np.array([[net.node_point(a)[1], net.node_point(b)[1]] for a, b in self.pairs])
        self._v_before = np.zeros((len(self.pairs), 2, 3))

    def _pair_vectors(self) -> tuple[np.ndarray, np.ndarray]:
        p = self.parts.get("net").positions()  # from qpos: the state the step starts from
        d = p[[j for _, j in self.pairs]] - p[[i for i, _ in self.pairs]]
        return d, np.linalg.norm(d, axis=1)

    def before_step(self, engine) -> None:
        super().before_step(engine)
        self._force[:] = 0.0
        if self.activated_at is None:
            return
        d, dist = self._pair_vectors()
        # latch: pairs within the latch distance; a latched pair's maximum length ratchets down (an
        # unlatched row's maximum is unreachable, so the first ratchet sets it to the pair's distance)
        fade = self.PULL_FADE_FRACTION * self.cfg.source_latch_distance
        self.latched |= dist <= self.cfg.source_latch_distance
        upper = self.model.tendon_range[:, 1]
        latched_ids = self.ids[self.latched]
        upper[latched_ids] = np.minimum(upper[latched_ids], np.maximum(dist[self.latched], fade))
        # on the pair's first node, towards the second: F along d, fading to 0 at d = 0 (a spring F/fade)
        self._force = self.cfg.source_force * d / np.maximum(dist, fade)[:, None]
        qfrc, qvel = self.data.qfrc_applied, self.data.qvel
        for k, (da, db) in enumerate(self._dadr):
            qfrc[da : da + 3] += self._force[k]
            qfrc[db : db + 3] -= self._force[k]
            self._v_before[k, 0] = qvel[da : da + 3]
            self._v_before[k, 1] = qvel[db : db + 3]

    def after_step(self, engine) -> None:
        if self.activated_at is None:
            return
        qvel = self.data.qvel
        w = 0.0
        for k, (da, db) in enumerate(self._dadr):
            f = self._force[k]
            w += f @ (self._v_before[k, 0] + qvel[da : da + 3]) - f @ (self._v_before[k, 1] + qvel[db : db + 3])
        self.pull_work += 0.5 * self.h * w

    def observables(self) -> list:
        from netsim.observe import Role, scalar

        return super().observables() + [
            scalar(
                "pull_work_J", "J", lambda e: self.pull_work, Role.SUPPLIED_WORK, "the constant pull's work since t = 0"
            ),
            scalar("latched_pairs", "1", lambda e: float(self.latched.sum())),
        ]

    def topology(self) -> dict:
        return {
            "kind": self.cfg.kind,
            "rings": self.cfg.rings,
            "activation": self.cfg.activation,
            "model": "source",
            "source_force_N": self.cfg.source_force,
            "pairs": [[int(a), int(b)] for a, b in self.pairs],
        }
