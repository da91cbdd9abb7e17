"""The main tether as a component (docs/models/chaser_tether_winch.md#chaser): a bead chain paid out from the winch's drum.

Design (why a bead chain and not a 1D flexcomp): the net needs Euler with tension-only tendon limits;
a flexcomp's rod elasticity needs the `discrete` integrator, and one model has one integrator. The
tether is therefore a chain of beads (point masses on three slide joints, like the net's knots)
joined by tension-only segments that use the same tendon-limit law as the threads
(netsim.laws.tendon_limit): each segment is a spring EA/l_s, so the chain's axial stiffness is EA/L
for any segment count (springs in series). Bending is a rotational spring EI/l between consecutive
segments (netsim.slender.chain_bending; compiled in netsim.tether.kernels).

Pay-out. The winch (netsim.components.winch) is a slider whose position is the paid-out length
L_t. Between the port and the last released bead runs the *reel* segment: a tendon from the
slider's site along the axis to the port and on to the bead, with the upper limit D - (length held
by the released beads), so that its paid-out piece has rest length L_t - held. When that exceeds
the next segment's rest length the next bead leaves the drum; when it falls to zero and the bead is
at the port, the bead is stowed again.

The cable on the drum. A stowed bead carries a negligible mass (its body stays in the model, with no
rows); its real mass is part of the chaser's body mass and of the drum's inertia (the slider's
armature), where the cable on a drum is. On release the bead's mass moves from the chaser and drum
to the bead, which leaves the port with the port's velocity *plus the reel speed* along the line
(the cable leaves a spinning drum with the drum's surface speed); the chaser takes the recoil, so
the system's linear momentum is exact, and the bead's share of the drum's spin energy becomes its
kinetic energy. Stowing does the reverse. Elements (names are data):

- ``tether/bead_i`` (i = 1..n, bead 1 is nearest the net), starting at the port;
- ``tether/segment_i``: tendon (attach node or bead i-1) -> bead i, rest length l_s (l_s/2 for i = 1:
  each bead carries the mass of the physical segment it is the midpoint of);
- ``tether/reel_i``: tendon drum site -> port -> bead i (reel_0: -> rings -> attach node); one is
  active at a time; inactive segments and reels get an unreachable range (no constraint row).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, cast

import mujoco
import numpy as np

from netsim.components.chaser import PORT, ChaserComponent
from netsim.components.rows import LIMIT_TENDON as _LIMIT_TENDON
from netsim.components.rows import peak_limit_force
from netsim.components.thread_rows import PointTendonPredictor
from netsim.components.winch import DRUM_SITE, WinchComponent
from netsim.config import ChaserConfig, TetherConfig
from netsim.laws.tendon_limit import thread_solver_parameters
from netsim.lifecycle import Component, SceneParts
from netsim.scene import names
from netsim.scene.inertia import make_inertia_editable
from netsim.slender import section as tp
from netsim.slender.beam import cantilever_frequency
from netsim.slender.point_body import add_point_body
from netsim.tether.kernels import line_piece, reel_row, tether_bending, tether_bending_damping

if TYPE_CHECKING:  # pragma: no cover
    from netsim.components.net import NetComponent

UNREACHABLE_M = 1e6  # a tendon range no length reaches: the limit row never appears
TETHER_RGBA = (0.3, 0.8, 1.0, 1.0)
MIN_REEL_FRACTION = 0.05  # the reel piece's stiffness uses at least this fraction of l_s (EA/l finite)
STOW_CAPTURE_FRACTION = 0.25  # a bead is stowed when it is this close (in l_s) to the port
STOWED_BEAD_MASS_KG = 1e-9  # a bead on the drum: its real mass is in the chaser and the drum


def bead(i: int, prefix: str = "") -> str:
    return f"{prefix}tether/bead_{i}"


def segment(i: int, prefix: str = "") -> str:
    return f"{prefix}tether/segment_{i}"


def reel(i: int, prefix: str = "") -> str:
    return f"{prefix}tether/reel_{i}"


@dataclass(frozen=True)
class TetherDesign:
    """Numbers of the discretised tether (SI)."""

    n_beads: int
    segment_length: float
    bead_mass: float
    EA: float
    EI: float
    segment_damping: float
    attach_node: int  # 0-based net node index
    bending: bool
    clamped: bool = False  # the line leaves the port along -z of the chaser with a bending moment (cantilever)
    rings: tuple = ()  # world points the massless reel cord passes through while no bead is out
    area: float = 0.0  # m^2, the cable's cross-section (its windings' volume on a drum)
    bending_beta: float = 0.0  # s, the joints' damping factor 2 xi_b / omega_b (netsim.slender.chain_bending)

    @property
    def rest_lengths(self) -> np.ndarray:
        """[n] rest lengths: l_s/2 from the attach node to bead 1, then l_s (beads at segment midpoints)."""
        rest = np.full(self.n_beads, self.segment_length)
        rest[:1] = 0.5 * self.segment_length
        return rest

    @property
    def held_lengths(self) -> np.ndarray:
        """[n + 1] line length held by the first k released beads [m]."""
        return np.concatenate([[0.0], np.cumsum(self.rest_lengths)])

    @property
    def capacity(self) -> float:
        """Largest paid-out length [m]: every bead out and a full reel piece after the last one."""
        return float(self.held_lengths[-1] + self.segment_length) if self.n_beads else 0.0


def design(tether: TetherConfig, net) -> TetherDesign:
    if tether.attach_node is None and net.topology is None:
        raise ValueError("tether.attach_node: required for a net without square topology")
    attach = (tether.attach_node - 1) if tether.attach_node is not None else net.topology.central_node
    if not 0 <= attach < net.n_nodes:
        raise ValueError(f"tether.attach_node {tether.attach_node} is not a node of this net (1..{net.n_nodes})")
    l_s = tether.segment_length
    m_bead = tp.linear_density(tether.density, tether.radius) * l_s
    EA = tp.axial_rigidity(tether.young_modulus, tether.radius)
    EI = tp.bending_rigidity(tether.young_modulus, tether.radius)
    omega_b = cantilever_frequency(EI, tp.linear_density(tether.density, tether.radius), l_s)
    return TetherDesign(
        n_beads=int(np.ceil(tether.max_length / l_s - 1e-9)),
        segment_length=l_s,
        bead_mass=m_bead,
        EA=EA,
        EI=EI,
        segment_damping=tp.segment_axial_damping(EA, l_s, m_bead, tether.axial_damping_ratio),
        attach_node=int(attach),
        bending=tether.bending,
        area=float(np.pi * tether.radius**2),
        bending_beta=2.0 * tether.bending_damping_ratio / omega_b if tether.bending else 0.0,
    )


def chaser_centre(chaser: ChaserConfig, net) -> np.ndarray:
    """World position of the chaser's centre at t = 0: above the stowed net's centre by the standoff."""
    centre = np.array([0.0, 0.0, chaser.standoff + chaser.side / 2.0])
    if net.topology is not None:
        centre[:2] = net.positions[: net.topology.n_net_nodes, :2].mean(axis=0)
    return centre


def initial_line_length(d: TetherDesign, port, node_position) -> float:
    """The line from the port (through the rings) to the attach node at t = 0 [m]: L_t(0)."""
    path = np.vstack(
        [
            np.asarray(port, float)[None],
            np.asarray(d.rings, float).reshape(-1, 3),
            np.asarray(node_position, float)[None],
        ]
    )
    return float(np.sum(np.linalg.norm(np.diff(path, axis=0), axis=1)))


class TetherComponent(Component):
    """Args: design: the discretised tether; law: the thread law ('predictive' also predicts the
    segments and the reel); timestep h [s]."""

    kind = "tether"
    applies_forces = True  # bending and the pick-up, through qfrc_applied
    chaser: ChaserComponent  # set at bind (add_to_spec has required both)
    winch: WinchComponent

    def __init__(self, design: TetherDesign, law: str, timestep: float, prefix: str = ""):
        self.prefix = prefix  # MJCF names "<prefix>tether/...", and the winch with the same prefix reels it
        self.design, self.law, self.h = design, law, timestep
        self.row_law = "implicit" if law == "predictive" else law
        self.rest = design.rest_lengths
        self.held = design.held_lengths
        self.released = 0
        self.bending_energy = 0.0
        self.bending_damping_work = 0.0  # J since t = 0 (<= 0): the joints' dampers' work
        self._damping_power_before = 0.0  # W: their power at the start of the step
        self.event_energy = 0.0  # J, kinetic-energy change made by releases and stows since t = 0
        # J, the gains among them: a release is energy-neutral to first order; a stow can only lose
        # (a bead that reaches the port faster than the drum winds is caught inelastically)
        self.event_energy_gained = 0.0
        # rotational spring EI / l at each bead, l the mean of its two segments (joint k-1 sits at bead k)
        n = design.n_beads
        self.k_b = (
            tp.joint_bending_stiffness(design.EI, 0.5 * (self.rest[:-1] + self.rest[1:]))
            if design.bending and n > 1
            else np.zeros(max(n - 1, 1))
        )
        # the segments' material: damping = relaxation time x stiffness, shared by the reel piece
        self.relaxation_time = design.segment_damping / (design.EA / design.segment_length)

    # ------------------------------------------------------------------ build
    def add_to_spec(self, spec: mujoco.MjSpec, parts: SceneParts) -> None:
        self.parts = parts
        # the kinds "chaser" and "winch" are these classes (netsim.components)
        chaser = cast(ChaserComponent, parts.require("chaser", "the tether"))
        winch = cast("WinchComponent | None", parts.get("winch", self.prefix))
        if winch is None:
            raise ValueError(f"the tether {self.prefix!r} needs a winch with the same prefix")
        d = self.design
        port0 = chaser.port_position0
        for i in range(1, d.n_beads + 1):
            b = add_point_body(
                spec.worldbody, bead(i, self.prefix), port0, lambda axis, i=i: f"{bead(i, self.prefix)}_{axis}"
            )
            # compiled with the real mass (the rows' invweight0 are those of a released bead); a
            # stowed bead's mass is set negligible at run time
            b.add_geom(
                type=mujoco.mjtGeom.mjGEOM_SPHERE,
                size=[0.01, 0, 0],
                mass=d.bead_mass,
                contype=0,
                conaffinity=0,
                rgba=TETHER_RGBA,
            )
            b.add_site(name=bead(i, self.prefix))
        ends = [names.node_site(d.attach_node)] + [bead(i, self.prefix) for i in range(1, d.n_beads + 1)]
        for i in range(1, d.n_beads + 1):
            t = spec.add_tendon(
                name=segment(i, self.prefix),
                limited=mujoco.mjtLimited.mjLIMITED_TRUE,
                range=[0.0, UNREACHABLE_M],
                width=0.003,
                rgba=TETHER_RGBA,
            )
            t.wrap_site(ends[i - 1])
            t.wrap_site(ends[i])
        for k, ring in enumerate(d.rings):
            spec.worldbody.add_site(name=f"{self.prefix}tether/ring_{k + 1}", pos=np.asarray(ring, float))
        for i in range(0, d.n_beads + 1):
            t = spec.add_tendon(
                name=reel(i, self.prefix),
                limited=mujoco.mjtLimited.mjLIMITED_TRUE,
                range=[0.0, UNREACHABLE_M],
                width=0.003,
                rgba=TETHER_RGBA,
            )
            t.wrap_site(winch.name(DRUM_SITE))
            t.wrap_site(PORT)
            if i == 0:  # a frictionless cord through rings: its length is the sum of the pieces
                for k in range(len(d.rings)):
                    t.wrap_site(f"{self.prefix}tether/ring_{k + 1}")
            t.wrap_site(ends[i])

    def after_compile(self, model: mujoco.MjModel) -> None:
        d = self.design
        if not d.n_beads:
            return
        seg = np.array([model.tendon(segment(i, self.prefix)).id for i in range(1, d.n_beads + 1)], dtype=np.int64)
        solref, solimp = thread_solver_parameters(
            self.row_law, d.EA / self.rest, np.full(seg.size, d.segment_damping), model.tendon_invweight0[seg], self.h
        )
        model.tendon_solref_lim[seg] = solref
        model.tendon_solimp_lim[seg] = solimp

    # ------------------------------------------------------------------ bind
    def bind(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        self.model, self.data = model, data
        d = self.design
        # both found at add_to_spec (it raises without them), of these classes (netsim.components)
        self.chaser = cast(ChaserComponent, self.parts.get("chaser"))
        self.winch = cast(WinchComponent, self.parts.get("winch", self.prefix))
        net = cast("NetComponent", self.parts.require("net", "the tether"))
        n = d.n_beads
        self.bead_body = np.array([model.body(bead(i, self.prefix)).id for i in range(1, n + 1)], dtype=np.int64)
        make_inertia_editable(model, self.bead_body)  # a bead's mass moves between the store and the bead
        self.bead_qadr = np.ascontiguousarray(model.jnt_qposadr[model.body_jntadr[self.bead_body]], dtype=np.int64)
        self.bead_dadr = np.ascontiguousarray(model.jnt_dofadr[model.body_jntadr[self.bead_body]], dtype=np.int64)
        self.bead_pos0 = np.ascontiguousarray(model.body_pos[self.bead_body], dtype=float)
        self.segment_ids = np.array([model.tendon(segment(i, self.prefix)).id for i in range(1, n + 1)], dtype=np.int64)
        self.reel_ids = np.array([model.tendon(reel(i, self.prefix)).id for i in range(0, n + 1)], dtype=np.int64)
        self.node_qadr, self.node_dadr, self.node_pos0 = net.node_point(d.attach_node)
        self.rings = np.asarray(d.rings, float).reshape(-1, 3)
        self._pts = np.zeros((n + 2, 3))
        self._tendon_range, self._solref, self._solimp = (
            model.tendon_range,
            model.tendon_solref_lim,
            model.tendon_solimp_lim,
        )
        self.reel_invweight = model.tendon_invweight0[self.reel_ids].copy()
        self._qpos, self._qvel, self._qfrc = data.qpos, data.qvel, data.qfrc_applied
        self._qfrc_damping = np.zeros(model.nv)  # this step's bending damping forces alone (their work is booked)
        self._predictor = None
        if self.law == "predictive" and n:
            qadr_a = np.concatenate([[self.node_qadr], self.bead_qadr[:-1]])
            dadr_a = np.concatenate([[self.node_dadr], self.bead_dadr[:-1]])
            pos_a = np.vstack([self.node_pos0[None], self.bead_pos0[:-1]])
            self._predictor = PointTendonPredictor(
                model,
                self.segment_ids,
                qadr_a,
                self.bead_qadr,
                dadr_a,
                self.bead_dadr,
                pos_a,
                self.bead_pos0,
                self.rest,
                d.EA / self.rest,
                np.full(n, d.segment_damping),
                self.h,
            )
            self._predictor.eligible[:] = False
            self._predictor.normal_range[:] = UNREACHABLE_M

    def initialize(self, engine) -> None:
        """Every bead on the drum: its mass goes to the chaser and the drum's inertia."""
        m, d = self.model, self.design
        m.body_mass[self.bead_body] = STOWED_BEAD_MASS_KG
        v_port = self.chaser.port_state()[1]
        for i in range(d.n_beads):
            self._qvel[self.bead_dadr[i] : self.bead_dadr[i] + 3] = v_port
        m.body_mass[self.chaser.body] += d.n_beads * d.bead_mass  # (each tether on the chaser adds its own)
        self.winch.set_cable(d.bead_mass / d.segment_length, d.area, d.n_beads * d.bead_mass)
        self._set_reel_range(0)
        self.before_step(engine)  # beads already paid out at t = 0 leave now: part of the initial state
        self.event_energy = self.event_energy_gained = 0.0

    # ------------------------------------------------------------------ geometry
    def _bead_position(self, i: int) -> np.ndarray:
        a = self.bead_qadr[i]
        return self.bead_pos0[i] + self._qpos[a : a + 3]

    def _bead_velocity(self, i: int) -> np.ndarray:
        a = self.bead_dadr[i]
        return self._qvel[a : a + 3].copy()

    def node_position(self) -> np.ndarray:
        a = self.node_qadr
        return self.node_pos0 + (self._qpos[a : a + 3] if a >= 0 else 0.0)

    def node_velocity(self) -> np.ndarray:
        a = self.node_dadr
        return self._qvel[a : a + 3].copy() if a >= 0 else np.zeros(3)

    def bead_positions(self) -> np.ndarray:
        """[k, 3] positions of the released beads (bead 1, nearest the net, first) [m]."""
        k = self.released
        return self.bead_pos0[:k] + self._qpos[self.bead_qadr[:k, None] + np.arange(3)]

    def shape(self) -> np.ndarray:
        """[k + 2, 3] tether polyline: attach node, released beads (net end first), port."""
        return np.vstack([self.node_position()[None], self.bead_positions(), self.chaser.port_position()[None]])

    def _end(self) -> tuple[np.ndarray, np.ndarray]:
        """Position and velocity of the line's last released point (the last bead, or the node)."""
        if self.released:
            return self._bead_position(self.released - 1), self._bead_velocity(self.released - 1)
        return self.node_position(), self.node_velocity()

    def _reel_piece(self, port, v_port) -> tuple[float, float]:
        """Length [m] and lengthening rate [m/s] of the paid-out piece: port (-> rings) -> line end."""
        end, v_end = self._end()
        if self.released == 0 and len(self.rings):
            path = np.vstack([port[None], self.rings, end[None]])
            length = float(np.sum(np.linalg.norm(np.diff(path, axis=0), axis=1)))
            u0 = self.rings[0] - port
            u1 = end - self.rings[-1]
            rate = float(-v_port @ u0 / np.linalg.norm(u0) + v_end @ u1 / np.linalg.norm(u1))
            return length, rate
        u = end - port
        piece = float(np.linalg.norm(u))
        return piece, (float((v_end - v_port) @ u / piece) if piece > 0 else 0.0)

    def reel_length(self) -> float:
        """Current length of the paid-out piece (port to the last released bead) [m]."""
        port, v_port = self.chaser.port_state()
        return self._reel_piece(port, v_port)[0]

    def deployed_length(self) -> float:
        """Actual tether length from the port to the net [m] (released segments at their rest
        length plus the paid-out piece's current length)."""
        return float(self.held[self.released]) + self.reel_length()

    @property
    def reel_rest(self) -> float:
        """Rest length of the paid-out piece, L_t - held [m]."""
        return self.winch.length - float(self.held[self.released])

    # ------------------------------------------------------------------ release and stow
    def _set_reel_range(self, k: int) -> None:
        """Make reel k the active one: its upper limit is D - held(k) (the drum site -> port piece is
        D - L_t, so the paid-out piece's rest length is L_t - held(k))."""
        self._reel_upper = self.winch.drum_offset - float(self.held[k])
        self._tendon_range[self.reel_ids[k], 1] = self._reel_upper

    def _move_mass(self, bead_index: int, to_bead: bool, v_bead: np.ndarray) -> None:
        """Move one bead's mass between the drum (chaser body + drum inertia) and the bead, giving the
        bead ``v_bead`` and the chaser the velocity change that keeps the bodies' momentum exact."""
        m, d = self.model, self.design
        ch = self.chaser
        mb, eps = d.bead_mass, STOWED_BEAD_MASS_KG
        a = self.bead_dadr[bead_index]
        v_old = self._qvel[a : a + 3].copy()
        m_spool = ch.carried_mass()  # every slider in the chaser (several winches) moves with its velocity change
        if ch.fixed:
            v_c = np.zeros(3)
        else:
            v_c = self._qvel[ch.dadr : ch.dadr + 3].copy()
        M_c = float(m.body_mass[ch.body])
        if to_bead:  # momentum before: (M_c + m_s) v_c + eps v_old; after: (M_c - mb + m_s) v_c' + mb v_bead
            M_new = M_c - mb
            p_before = (M_c + m_spool) * v_c + eps * v_old
            v_c_new = (p_before - mb * v_bead) / (M_new + m_spool)
            m.body_mass[self.bead_body[bead_index]] = mb
            winch_event = lambda: self.winch.unwind(mb)  # noqa: E731 (after the chaser's velocity is set)
        else:  # the bead's momentum goes into the chaser; the bead parks at the chaser's velocity
            u = self._outward_speed(bead_index, v_old, v_c)
            winch_event = lambda: self.winch.wind(mb, u)  # noqa: E731
            M_new = M_c + mb
            p_before = (M_c + m_spool) * v_c + mb * v_old
            v_c_new = p_before / (M_new + m_spool + eps)
            v_bead = v_c_new
            m.body_mass[self.bead_body[bead_index]] = eps
        m.body_mass[ch.body] = M_new
        if not ch.fixed:
            self._qvel[ch.dadr : ch.dadr + 3] = v_c_new
        self._qvel[a : a + 3] = v_bead
        winch_event()  # the store's own change (a drum's spin), momentum-neutral by itself

    def _line_out(self, bead_index: int, port: np.ndarray) -> tuple[np.ndarray, np.ndarray, float, np.ndarray]:
        """The line beyond bead ``bead_index`` at the port: (the next point towards the net [3], the span
        port -> it [3], its length [m], the unit direction out of the port [3]; -z of the chaser if zero)."""
        nxt = self._bead_position(bead_index - 1) if bead_index else self.node_position()
        span = nxt - port
        dist = float(np.linalg.norm(span))
        return nxt, span, dist, (span / dist if dist > 0 else -self.chaser.up())

    def _outward_speed(self, bead_index: int, v_bead: np.ndarray, v_chaser: np.ndarray) -> float:
        """Speed [m/s] of a bead at the port along the line, away from the port, relative to the chaser."""
        return float((v_bead - v_chaser) @ self._line_out(bead_index, self.chaser.port_position())[3])

    def _event_energy(self, engine, change) -> None:
        """Run ``change`` (a release or a stow) and book the system's kinetic-energy change it makes:
        an instantaneous mass transfer between drum and bead, energy-neutral to first order (the
        bead's share of the drum's spin energy becomes its own), measured here exactly."""
        before = engine.system_kinetic_energy()
        change()
        delta = engine.system_kinetic_energy() - before
        self.event_energy += delta
        self.event_energy_gained += max(delta, 0.0)

    def _release(self) -> None:
        """Release the next bead from the drum where its segment is exactly at rest length.

        Releases happen at step boundaries, when the paid-out piece has grown past the rest length by
        up to v h; placing the bead at the port would stretch its segment by that much at once (a
        spurious K (v h)^2 / 2), so it is placed on the line at the rest length from the previous bead.
        It leaves with the port's velocity plus the line's speed (the winch's ``exit_speed``) along the line."""
        i = self.released
        rest = float(self.rest[i])
        port, v_port = self.chaser.port_state()
        prev, span, dist, e = self._line_out(i, port)
        at = prev - span * (rest / dist) if dist > rest else port
        a = self.bead_qadr[i]
        self._qpos[a : a + 3] = at - self.bead_pos0[i]
        self._move_mass(i, True, v_port + self.winch.exit_speed(self.design.bead_mass) * e)
        self._tendon_range[self.segment_ids[i], 1] = rest
        self._tendon_range[self.reel_ids[i], 1] = UNREACHABLE_M
        if self._predictor is not None:
            self._predictor.eligible[i] = True
            self._predictor.normal_range[i] = rest
        self.released += 1
        self._set_reel_range(self.released)

    def _stow(self) -> None:
        i = self.released - 1
        self._tendon_range[self.segment_ids[i], 1] = UNREACHABLE_M
        self._tendon_range[self.reel_ids[i + 1], 1] = UNREACHABLE_M
        if self._predictor is not None:
            self._predictor.eligible[i] = False
            self._predictor.normal_range[i] = UNREACHABLE_M
        self._move_mass(i, False, np.zeros(3))
        a = self.bead_qadr[i]
        self._qpos[a : a + 3] = self.chaser.port_position() - self.bead_pos0[i]
        self.released -= 1
        self._set_reel_range(self.released)

    # ------------------------------------------------------------------ per step
    def before_step(self, engine) -> None:
        d = self.design
        w = self.winch
        L = float(self._qpos[w.qadr])
        while self.released < d.n_beads and L - self.held[self.released + 1] > 1e-12 * d.segment_length:
            self._event_energy(engine, self._release)
        if self.released and L < self.held[self.released]:
            gap = float(np.linalg.norm(self._bead_position(self.released - 1) - self.chaser.port_position()))
            if gap <= STOW_CAPTURE_FRACTION * d.segment_length:
                self._event_energy(engine, self._stow)
        ch = self.chaser
        k = self.released
        reel_rest = L - float(self.held[k])
        port, v_port = ch._p, ch._v  # written by line_piece (no per-step allocation)
        if k == 0 and len(self.rings):  # the massless cord through rings (test stands): not per-step critical
            port[:], v_port[:] = ch.port_state()
            piece, piece_rate = self._reel_piece(port, v_port)
        else:
            end = k - 1
            qa, da, p0 = (
                (self.bead_qadr[end], self.bead_dadr[end], self.bead_pos0[end])
                if k
                else (self.node_qadr, self.node_dadr, self.node_pos0)
            )
            piece, piece_rate = line_piece(
                self._qpos, self._qvel, ch.qadr, ch.dadr, ch.centre, ch.port_local, ch._R, port, v_port, qa, da, p0
            )
        tid = self.reel_ids[k]
        # the reel tendon's length is (D - L_t) + piece: its rate subtracts the drum speed
        self._reel_stiffness = reel_row(
            tid,
            self._reel_upper,
            max(reel_rest, 0.0),
            w.drum_offset - L + piece,
            piece_rate - float(self._qvel[w.dadr]),
            MIN_REEL_FRACTION * d.segment_length,
            d.EA,
            self.relaxation_time,
            float(self.reel_invweight[k]),
            self.h,
            self._predictor is not None,
            self._tendon_range,
            self._solref,
            self._solimp,
        )
        if self._predictor is not None and k:
            self._predictor.before_step(self._qpos, self._qvel)
        if d.bending and k:
            l_s = d.segment_length
            k_reel = (
                tp.joint_bending_stiffness(d.EI, 0.5 * (self.rest[k - 1] + max(reel_rest, 0.5 * l_s))) if k else 0.0
            )
            k_clamp = tp.joint_bending_stiffness(d.EI, 0.5 * max(reel_rest, 0.5 * l_s)) if d.clamped else 0.0
            self.bending_energy = tether_bending(
                self._qpos,
                self._qfrc,
                self.node_qadr,
                self.node_dadr,
                self.node_pos0,
                self.bead_qadr,
                self.bead_dadr,
                self.bead_pos0,
                k,
                port,
                ch._R,
                ch.qadr,
                ch.dadr,
                ch.centre,
                self.k_b,
                k_reel,
                self.rest,
                l_s,
                d.clamped,
                k_clamp,
                self._pts,
            )
            if d.bending_beta > 0.0:
                self._qfrc_damping[:] = 0.0
                self._damping_power_before = tether_bending_damping(
                    self._qpos,
                    self._qvel,
                    self._qfrc,
                    self._qfrc_damping,
                    self.node_dadr,
                    self.bead_dadr,
                    k,
                    v_port,
                    ch._R,
                    ch.qadr,
                    ch.dadr,
                    ch.centre,
                    self.k_b,
                    k_reel,
                    d.bending_beta,
                    self.rest,
                    l_s,
                    d.clamped,
                    k_clamp,
                    self._pts,
                )
            else:
                self._damping_power_before = 0.0
        else:
            self.bending_energy = 0.0
            self._damping_power_before = 0.0

    def after_step(self, engine) -> None:
        if self._damping_power_before:
            # the dampers' forces were constant over the step: their work is h F . (v + v+) / 2, as the
            # engine books every smooth force's
            after = float(self._qfrc_damping @ self._qvel)
            self.bending_damping_work += 0.5 * self.h * (self._damping_power_before + after)

    _reel_stiffness = 0.0

    # ------------------------------------------------------------------ readout
    def winch_tension(self) -> float:
        """Tension of the line at the winch in the last step [N] (the reel piece's row)."""
        d = self.data
        if not d.nefc:
            return 0.0
        return peak_limit_force(
            d.efc_force,
            d.efc_type,
            d.efc_id,
            _LIMIT_TENDON,
            int(self.reel_ids[self.released]),
            int(self.reel_ids[self.released]) + 1,
            0.0,
        )

    def max_tension(self) -> float:
        """Largest tension of any released segment and of the reel piece in the last step [N]."""
        d = self.data
        if not d.nefc:
            return 0.0
        first = int(self.segment_ids[0]) if self.design.n_beads else int(self.reel_ids[0])
        return peak_limit_force(
            d.efc_force, d.efc_type, d.efc_id, _LIMIT_TENDON, first, int(self.reel_ids[-1]) + 1, 0.0
        )

    def strain_energy(self) -> float:
        """Elastic energy of the released segments and of the paid-out piece [J]."""
        pts = self.shape()
        length = np.linalg.norm(np.diff(pts, axis=0), axis=1)
        k = self.released
        stretch = np.maximum(length[:k] - self.rest[:k], 0.0)
        energy = 0.5 * float(np.sum(self.design.EA / self.rest[:k] * stretch**2))
        if k == 0 and len(self.rings):
            piece = self.reel_length()
        else:
            piece = float(length[k])
        # the row's own stretch: piece - (L_t - held), with the rest length unclamped. Its energy is that
        # of the spring the row was in the last step, F delta / 2: where the piece is a few mm long (a bead
        # about to be stowed or just released) EA / l is tens of MN/m, more than the step's solve
        # delivers, and K delta^2 / 2 read a spike of 137 J at a row force of 102 N (S3 D3, drum)
        stretch = max(piece - self.reel_rest, 0.0)
        force = min(self._reel_stiffness * stretch, self.winch_tension())
        return energy + 0.5 * force * stretch

    def observables(self) -> list:
        from netsim.components.lines import line_observables
        from netsim.observe import Role, scalar

        return line_observables(self) + [
            scalar("released_beads", "1", lambda e: float(self.released)),
            scalar("bending_energy_J", "J", lambda e: self.bending_energy, Role.POTENTIAL_ENERGY),
            scalar(
                "bending_damping_work_J",
                "J",
                lambda e: self.bending_damping_work,
                Role.LOSS_WORK,
                "the bending dampers' work since t = 0 (<= 0; netsim.slender.chain_bending)",
            ),
            scalar(
                "strain_energy_J",
                "J",
                lambda e: self.strain_energy(),
                Role.POTENTIAL_ENERGY,
                "the released segments' and the reel piece's elastic energy",
            ),
            scalar(
                "release_energy_J",
                "J",
                lambda e: self.event_energy,
                Role.TRANSFER_ENERGY,
                "kinetic energy the bead releases and stows made since t = 0",
            ),
            scalar(
                "release_energy_gained_J",
                "J",
                lambda e: self.event_energy_gained,
                doc="the gains alone among release_energy_J",
            ),
        ]

    def problems(self, engine) -> str | None:
        if self.released and not np.all(np.isfinite(self.bead_positions())):
            return f"non-finite tether state at t = {engine.time:.6g} s"
        return None

    def topology(self) -> dict:
        d = self.design
        return {
            "n_beads": d.n_beads,
            "segment_length_m": d.segment_length,
            "bead_mass_kg": d.bead_mass,
            "EA_N": d.EA,
            "EI_Nm2": d.EI,
            "attach_node": d.attach_node,
        }
