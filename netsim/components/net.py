"""The net as a component: nodes as sphere bodies on three slide joints, threads as tension-only
spatial tendons whose solver parameters come from the tendon-limit law (netsim.laws.tendon_limit).

Per step it runs the predictive law's activation (compiled, :class:`PointTendonPredictor`) and tracks
the peak thread tension (compiled); everything else it reads out once per output sample.
"""

from __future__ import annotations

import mujoco
import numpy as np

from netsim.components.rows import LIMIT_TENDON as _LIMIT_TENDON
from netsim.components.rows import peak_limit_force
from netsim.components.thread_rows import PointTendonPredictor
from netsim.laws.tendon_limit import thread_solver_parameters
from netsim.lifecycle import Component, SceneParts
from netsim.metrics.energy import kinetic_energy
from netsim.net.model import LumpedNet
from netsim.net.readout import NetReadout
from netsim.scene import collision, names
from netsim.slender import beam, chain_bending, section
from netsim.slender.point_body import add_point_body, add_rotor

NET_RGBA = (0.9, 0.75, 0.2, 1.0)
CORNER_RGBA = (0.7, 0.7, 0.75, 1.0)


def rotor_name(index0: int | np.integer) -> str:
    """The rotor body and ball joint of node ``index0`` (bending threads only)."""
    return f"{names.node_body(index0)}/rotor"


class NetComponent(NetReadout, Component):
    """The lumped net (netsim.net.model.LumpedNet) in the scene.

    Args: net: the lumped net; thread_law: 'implicit', 'predictive' or 'explicit'; timestep: h [s];
    config: the config's ``net`` section (the threads' further physics reads it; None: the defaults);
    reach_speed: the predictive law's reach v_r [m/s] (``sim.thread_reach_speed``; 0: none); retries: how many
    times a step that carried a thread taut without its row is taken again (``sim.thread_retries``; 0: none);
    retry_energy: the missed springs' energy [J] a step may leave (``sim.thread_retry_energy``); turning: the
    turning chord's lengthening in the rows (``sim.thread_turning_stretch``)."""

    kind = "net"
    #: set from resumable config keys: a resumed run's own, not the checkpoint's (netsim.sim.checkpoint)
    kept_on_restore = ("reach_speed", "retries", "retry_energy", "turning")

    def __init__(
        self,
        net: LumpedNet,
        thread_law: str,
        timestep: float,
        config=None,
        reach_speed: float = 0.0,
        retries: int = 0,
        retry_energy: float = 0.0,
        turning: bool = False,
    ):
        from netsim.config import NetConfig

        self.net, self.law, self.h = net, thread_law, timestep
        self.reach_speed = reach_speed  # the predictive law's reach v_r [m/s] (netsim.laws.tendon_limit)
        self.retries = retries  # the predictive law's retries per step (netsim.laws.tendon_limit, "Retry")
        self.retry_energy = retry_energy  # J: the missed springs a step may leave (``sim.thread_retry_energy``)
        self.turning = turning  # the turning chord's lengthening in the rows (``sim.thread_turning_stretch``)
        self.config = config if config is not None else NetConfig()
        self.peak_tension = 0.0  # N, largest thread tension in any step since the last take
        self._predictor: PointTendonPredictor | None = None
        self._bending_design()

    # ------------------------------------------------------------------ bending (docs/models/bending.md#augmented-model)
    def _bending_design(self) -> None:
        """Per thread 2 EI / l0 and the damping factor 2 xi_b / omega_b (netsim.slender.beam); the knots
        that carry a rotor (an end of a bending thread that is not pinned)."""
        cfg, net = self.config, self.net
        self.chain_bending = self.chain_damping = False
        if net.model == "cable":
            self._cable_bending_design()
            return
        radius, EI = self._thread_section(net.is_corner_mass[net.links].any(axis=1))
        self.bending = bool(np.any(EI > 0))
        self.applies_forces = self.bending  # the engine then books the beam forces' work
        self._k2 = 2.0 * EI / net.rest_length
        mu = section.linear_density(cfg.density, radius)
        omega_b = np.array(
            [beam.cantilever_frequency(ei, m, l) if ei > 0 else 1.0 for ei, m, l in zip(EI, mu, net.rest_length)]
        )
        self._beta = 2.0 * cfg.bending_damping_ratio / omega_b
        self._fade = cfg.bending_fade_ratio * net.rest_length
        ends = np.zeros(net.n_nodes, bool)
        ends[net.links[EI > 0].ravel()] = True
        self.rotor_nodes = np.flatnonzero(ends & ~net.fixed)
        # spin inertia: the knot sphere's, plus (rotor_inertia 'threads') each bending thread's rotary
        # inertia at its two ends, mu l^3 / 78 (the HRZ lumping of the Hermite beam's mass matrix)
        self.spin_inertia = 0.4 * net.masses * net.radii**2
        if cfg.rotor_inertia == "threads":
            share = np.where(EI > 0, mu * net.rest_length**3 / 78.0, 0.0)
            np.add.at(self.spin_inertia, net.links[:, 0], share)
            np.add.at(self.spin_inertia, net.links[:, 1], share)

    def _thread_section(self, corner: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(radius [m], EI [N m^2]) of each thread, ``corner`` [K] flagging the corner threads: net.bending's
        model of the braid, and none for the corner threads unless net.corner_thread_bending."""
        cfg = self.config
        radius = np.where(corner, cfg.corner_thread_radius, cfg.thread_radius)
        EI = section.braid_bending_rigidity(
            cfg.bending,
            radius,
            cfg.fibre_modulus,
            cfg.packing,
            cfg.fibre_radius,
            cfg.bending_rigidity,
            cfg.thread_radius,
        )
        if not cfg.corner_thread_bending:
            EI = np.where(corner, 0.0, EI)
        return radius, EI

    def _cable_bending_design(self) -> None:
        """The cable net's bending (net.bending with net.model 'cable'): the chain law of the bead tether
        (netsim.slender.chain_bending) at every section point, k_b = EI / l_s with the thread's EI and
        its section length l_s, straight at rest; none across a knot (a knot is a free pivot between
        threads) and no rotors. So the stowed zig-zag stores bending energy (docs/notes/cable_net.md). The
        joints' damping (netsim.slender.chain_bending) has the lumped net's beta = 2 xi_b / omega_b, omega_b
        the whole thread's first cantilever mode: beta is the thread material's (a Kelvin-Voigt
        eta / E), the same in both net models and for any number of sections."""
        cfg, net = self.config, self.net
        self.bending = False
        n = int(net.extra["sections_per_thread"])
        chains = net.links.reshape(-1, n, 2)
        ends = np.stack([chains[:, 0, 0], chains[:, -1, 1]], axis=1)
        radius, EI = self._thread_section(net.is_corner_mass[ends].any(axis=1))
        nodes = np.concatenate([chains[:, :, 0], chains[:, -1:, 1]], axis=1)  # [K0, n + 1] along each thread
        joints = np.stack([nodes[:, :-2], nodes[:, 1:-1], nodes[:, 2:]], axis=2).reshape(-1, 3)
        l_s = np.asarray(net.thread_rest_length, float) / n
        self._chain_joints = np.ascontiguousarray(joints, dtype=np.int64)
        self._chain_k = np.repeat(section.joint_bending_stiffness(EI, l_s), n - 1)
        self._chain_ref = np.repeat(0.5 * l_s, n - 1)  # the tether's fade: half a segment
        mu = section.linear_density(cfg.density, radius)
        l0 = np.asarray(net.thread_rest_length, float)
        omega_b = np.array([beam.cantilever_frequency(ei, m, l) if ei > 0 else 1.0 for ei, m, l in zip(EI, mu, l0)])
        self._chain_beta = np.repeat(2.0 * cfg.bending_damping_ratio / omega_b, n - 1)
        self.chain_damping = bool(np.any(self._chain_beta * self._chain_k > 0))
        self.bending_damping_work = 0.0  # J since t = 0 (<= 0): the joints' damping forces' work
        self.chain_bending = bool(np.any(self._chain_k > 0))
        self.applies_forces = self.chain_bending
        if self.chain_bending:
            # the law is straight at rest, so the stowed zig-zag holds bending energy; a stiff section
            # folded ~150 deg holds far more than the shot (a solid rod on S1c: 684 J against 6.3 J), which
            # the explicit law releases within a few steps and the books show created (1155 J at 0.01 s)
            x = net.positions
            stowed = chain_bending.bending_forces(
                x[joints[:, 0]], x[joints[:, 1]], x[joints[:, 2]], self._chain_k, self._chain_ref, self._chain_ref
            )[3]
            shot = float(kinetic_energy(net.masses, net.velocities))
            if stowed > shot:
                raise ValueError(
                    f"net.bending = {cfg.bending!r}: the cable net's stowed zig-zag holds {stowed:.4g} J of bending "
                    f"energy, more than the shot's {shot:.4g} J of kinetic energy (the chain law is straight at rest); "
                    "use a braid's bending ('given' or 'independent_fibres') or the lumped net"
                )
        self.rotor_nodes = np.zeros(0, dtype=np.int64)

    # ------------------------------------------------------------------ build
    def add_to_spec(self, spec: mujoco.MjSpec, parts: SceneParts) -> None:
        net = self.net
        node = collision.node_class(spec)
        for i in range(net.n_nodes):
            body = add_point_body(
                spec.worldbody,
                names.node_body(i),
                net.positions[i],
                lambda axis, i=i: names.node_joint(i, axis),
                fixed=bool(net.fixed[i]),
            )
            body.add_geom(
                name=names.node_body(i),
                type=mujoco.mjtGeom.mjGEOM_SPHERE,
                size=[net.radii[i], 0, 0],
                mass=float(net.masses[i]),
                contype=0,
                conaffinity=0,
                default=node,
                rgba=CORNER_RGBA if net.is_corner_mass[i] else NET_RGBA,
            )
            body.add_site(name=names.node_site(i))
        for r in self.rotor_nodes:  # after every node body: the nodes' qpos rows stay their dof rows
            add_rotor(
                spec.worldbody, rotor_name(r), net.positions[r], float(self.spin_inertia[r]), float(net.masses[r])
            )
        if self.config.thread_contact == "skin":
            self._add_skin(spec)
        for k, (i, j) in enumerate(net.links):
            tendon = spec.add_tendon(
                name=names.thread_tendon(k),
                limited=mujoco.mjtLimited.mjLIMITED_TRUE,
                range=[0.0, float(net.rest_length[k])],
                width=0.002,
                rgba=(0.95, 0.95, 0.95, 1.0),
            )
            tendon.wrap_site(names.node_site(int(i)))
            tendon.wrap_site(names.node_site(int(j)))

    def _add_skin(self, spec: mujoco.MjSpec) -> None:
        """The threads' collision skin (docs/notes/cable_net.md): a 1D flex whose vertices are the knots'
        bodies and whose edges are the threads, capsules of the inner threads' radius. No elasticity:
        the tendon limits stay the threads' law. It meets the targets' hulls (collision class NET)."""
        net = self.net
        flex = spec.add_flex()
        flex.name = "net/threads"
        flex.dim = 1
        flex.radius = float(self.config.thread_radius)
        flex.vertbody = [names.node_body(i) for i in range(net.n_nodes)]
        flex.vert = [0.0] * (3 * net.n_nodes)
        flex.elem = [int(v) for v in net.links.ravel()]
        self_contact = collision.THREAD_SELF if self.config.thread_self_contact else 0
        flex.contype, flex.conaffinity = collision.NET | self_contact, self_contact
        flex.condim = 3
        # thread-thread contact (net.thread_self_contact): MuJoCo's sweep-and-prune midphase for a 1D flex
        flex.selfcollide = (
            mujoco.mjtFlexSelf.mjFLEXSELF_AUTO
            if self.config.thread_self_contact
            else mujoco.mjtFlexSelf.mjFLEXSELF_NONE
        )
        flex.priority = collision.NODE_PRIORITY
        flex.rgba = [0.95, 0.95, 0.95, 0.3]
        if self.config.thread_self_contact:
            # the scene enables contacts only with a target (netsim.scene.builder); the skin meeting itself
            # needs them without one too (a deployment): before, a target-less scene ignored the option
            spec.option.disableflags &= ~int(mujoco.mjtDisableBit.mjDSBL_CONTACT)

    def after_compile(self, model: mujoco.MjModel) -> None:
        ids = self._tendon_ids(model)
        solref, solimp = thread_solver_parameters(
            self.law, self.net.stiffness, self.net.damping, model.tendon_invweight0[ids], self.h
        )
        model.tendon_solref_lim[ids] = solref
        model.tendon_solimp_lim[ids] = solimp

    def _tendon_ids(self, model) -> np.ndarray:
        return np.array([model.tendon(names.thread_tendon(k)).id for k in range(self.net.n_threads)], dtype=np.int64)

    # ------------------------------------------------------------------ bind
    def bind(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        net = self.net
        self.model, self.data = model, data
        self._free = np.flatnonzero(~net.fixed)
        self._pos0 = net.positions.copy()
        body_ids = np.array([model.body(names.node_body(i)).id for i in range(net.n_nodes)])
        self.body_ids = body_ids
        # qpos address of each node's x slide (-1: fixed node); slides are qpos = qvel rows
        self.qadr = np.full(net.n_nodes, -1, dtype=np.int64)
        self.qadr[self._free] = model.jnt_qposadr[model.body_jntadr[body_ids[self._free]]]
        if not np.array_equal(model.jnt_dofadr[model.body_jntadr[body_ids[self._free]]], self.qadr[self._free]):
            raise RuntimeError("node joints are not laid out as 3 slides with qpos rows = dof rows")
        self._rows = self.qadr[self._free][:, None] + np.arange(3)
        tendon_ids = self._tendon_ids(model)
        if tendon_ids.size and not np.array_equal(tendon_ids, np.arange(net.n_threads)):
            raise RuntimeError("net threads must be the first tendons (peak tracking reads ids 0..K-1)")
        self._tendon_to_thread = np.full(model.ntendon, -1, dtype=np.int64)
        self._tendon_to_thread[tendon_ids] = np.arange(net.n_threads)
        self._qpos, self._qvel = data.qpos, data.qvel
        self._qfrc = data.qfrc_applied
        if self.bending:
            self._rot_qadr = np.full(net.n_nodes, -1, dtype=np.int64)
            self._rot_dadr = np.full(net.n_nodes, -1, dtype=np.int64)
            for i in self.rotor_nodes:
                j = model.joint(rotor_name(i))
                self._rot_qadr[i], self._rot_dadr[i] = int(j.qposadr[0]), int(j.dofadr[0])
            d = net.positions[net.links[:, 1]] - net.positions[net.links[:, 0]]
            # stress-free at t = 0: each thread leaves its knots in its initial chord's direction (the
            # stowed grid is the deployed one scaled: the threads' directions are the deployed net's)
            self._tangent = np.ascontiguousarray(d / np.linalg.norm(d, axis=1, keepdims=True))
        if self.bending or self.chain_bending:
            self._scratch = np.zeros(model.nv)  # the bending energy's force sink (bending_energy_now)
        if self.chain_damping:
            self._qfrc_damping = np.zeros(model.nv)  # this step's damping forces alone (their work is booked)
            self._damping_power_before = 0.0
        if self.law == "predictive":
            links = net.links
            self._predictor = PointTendonPredictor(
                model,
                tendon_ids,
                self.qadr[links[:, 0]],
                self.qadr[links[:, 1]],
                self.qadr[links[:, 0]],
                self.qadr[links[:, 1]],
                net.positions[links[:, 0]],
                net.positions[links[:, 1]],
                net.rest_length,
                net.stiffness,
                net.damping,
                self.h,
                reach_speed=self.reach_speed,
                retries=self.retries,
                retry_energy=self.retry_energy,
                turning=self.turning,
            )

    def initialize(self, engine) -> None:
        self._qvel[self._rows] = self.net.velocities[self._free]

    # ------------------------------------------------------------------ per step
    def before_step(self, engine) -> None:
        if self._predictor is not None:
            self._predictor.before_step(self._qpos, self._qvel)
        if self.bending:
            self._beam(self._qfrc, self._beta)
        elif self.chain_bending:
            self._chain(self._qfrc)
            if self.chain_damping:
                self._qfrc_damping[:] = 0.0
                self._damping_power_before = chain_bending.point_chain_damping(
                    self._qpos,
                    self._qvel,
                    self._qfrc,
                    self._qfrc_damping,
                    self._pos0,
                    self.qadr,
                    self._chain_joints,
                    self._chain_k,
                    self._chain_beta,
                    self._chain_ref,
                )

    @property
    def needs_mid_step(self) -> bool:
        """Whether the predictive law offers rows a solref cannot express (reach or retry): the step is split."""
        return self._predictor is not None and self._predictor.writes_references

    def mid_step(self, engine) -> None:
        assert self._predictor is not None, "the engine calls mid_step only if needs_mid_step (a predictor)"
        self._predictor.mid_step(engine.data)

    def missed_rows(self, engine) -> int:
        """After the step: rows offered to threads it carried taut without one (0: it stands)."""
        return self._predictor.offer_missed(self._qpos) if self._predictor is not None else 0

    def _chain(self, qfrc: np.ndarray) -> float:
        """Add the cable net's bending forces at the current state to ``qfrc``; the energy [J]."""
        return chain_bending.point_chain_bending(
            self._qpos, qfrc, self._pos0, self.qadr, self._chain_joints, self._chain_k, self._chain_ref
        )

    def _beam(self, qfrc: np.ndarray, beta: np.ndarray) -> float:
        """Add the beam forces at the current state to ``qfrc``; the elastic energy [J]."""
        return beam.beam_forces(
            self._qpos,
            self._qvel,
            qfrc,
            self.net.links,
            self.qadr,
            self.qadr,
            self._pos0,
            self._rot_qadr,
            self._rot_dadr,
            self._tangent,
            self._tangent,
            self._k2,
            beta,
            self._fade,
        )

    def bending_energy_now(self) -> float:
        """The threads' bending energy at the current state [J] (0 without bending)."""
        if not (self.bending or self.chain_bending):
            return 0.0
        self._scratch[:] = 0.0
        return self._beam(self._scratch, self._beta) if self.bending else self._chain(self._scratch)

    def observables(self) -> list:
        out = super().observables()
        if self.bending or self.chain_bending:
            from netsim.observe import Role, scalar

            out.append(
                scalar(
                    "bending_energy_J",
                    "J",
                    lambda e: self.bending_energy_now(),
                    Role.POTENTIAL_ENERGY,
                    "the threads' bending energy (netsim.slender.beam)",
                )
            )
        if self.chain_damping:
            from netsim.observe import Role, scalar

            out.append(
                scalar(
                    "bending_damping_work_J",
                    "J",
                    lambda e: self.bending_damping_work,
                    Role.LOSS_WORK,
                    "the cable net's bending dampers' work since t = 0 (<= 0; netsim.slender.chain_bending)",
                )
            )
        return out

    def after_step(self, engine) -> None:
        d = self.data
        if self.chain_damping:
            # the forces were constant over the step: their work is h F . (v + v+) / 2, as the engine books it
            after = float(self._qfrc_damping @ self._qvel)
            self.bending_damping_work += 0.5 * self.h * (self._damping_power_before + after)
        if d.nefc:
            self.peak_tension = peak_limit_force(
                d.efc_force, d.efc_type, d.efc_id, _LIMIT_TENDON, 0, self.net.n_threads, self.peak_tension
            )

    # ------------------------------------------------------------------ readout
    @property
    def n_nodes(self) -> int:
        return self.net.n_nodes

    def positions(self) -> np.ndarray:
        """[N, 3] node positions [m] (a new array)."""
        pos = self._pos0.copy()
        pos[self._free] += self._qpos[self._rows]
        return pos

    def velocities(self) -> np.ndarray:
        """[N, 3] node velocities [m/s] (a new array)."""
        vel = np.zeros_like(self._pos0)
        vel[self._free] = self._qvel[self._rows]
        return vel

    def tensions(self) -> np.ndarray:
        """[K] thread tensions [N] applied in the last step (0 for slack threads)."""
        out = np.zeros(self.net.n_threads)
        d = self.data
        n = d.nefc
        sel = d.efc_type[:n] == _LIMIT_TENDON
        thread = self._tendon_to_thread[d.efc_id[:n][sel]]
        ok = thread >= 0
        out[thread[ok]] = d.efc_force[:n][sel][ok]
        return out

    def take_peak_tension(self) -> float:
        """Largest thread tension since the last call [N]; resets the tracker."""
        peak, self.peak_tension = self.peak_tension, 0.0
        return peak

    def node_point(self, index0: int) -> tuple[int, int, np.ndarray]:
        """(qpos and qvel address of node ``index0``'s x slide or -1, its body position at qpos = 0 [3] m);
        the net's nodes come first in the model, so the two addresses are equal."""
        return int(self.qadr[index0]), int(self.qadr[index0]), self._pos0[index0].copy()
