"""The MuJoCo engine: steps a compiled scene and reads node states and thread tensions out of it.

Timing convention: after :meth:`MujocoEngine.advance`, ``time``, node positions and velocities are at
the end of the last step; thread tensions are the forces applied during that step (for the implicit
thread law these are the end-of-step tensions K x+ + C v+, see netsim.scene.threads).
"""
from __future__ import annotations

from typing import Protocol, Sequence

import mujoco
import numpy as np

from netsim.scene import names
from netsim.scene.builder import Scene
from netsim.scene.threads import predictive_damping_gain

_LIMIT_TENDON = mujoco.mjtConstraint.mjCNSTR_LIMIT_TENDON
_FATAL_WARNINGS = (mujoco.mjtWarning.mjWARN_BADQACC, mujoco.mjtWarning.mjWARN_BADQPOS,
                   mujoco.mjtWarning.mjWARN_BADQVEL, mujoco.mjtWarning.mjWARN_CNSTRFULL)


class Controller(Protocol):
    """Plug-in acting at the runner's hook points. Controllers read state and write controls or model
    fields; they never step or forward the physics themselves."""

    def before_step(self, engine: "MujocoEngine") -> None: ...

    def after_step(self, engine: "MujocoEngine") -> None: ...


class MujocoEngine:
    """Owns ``MjData`` for a :class:`Scene`; the runner owns the clock and calls :meth:`advance`."""

    name = "mujoco"

    def __init__(self, scene: Scene):
        self.scene = scene
        self.model = m = scene.model
        self.data = d = mujoco.MjData(m)
        net = scene.net
        self._free = np.flatnonzero(~net.fixed)
        self._pos0 = net.positions.copy()
        self.n_nodes = net.n_nodes
        self.n_threads = net.n_threads
        body_ids = np.array([m.body(names.node_body(i)).id for i in range(net.n_nodes)])
        # slide joints x, y, z per free node in node order -> qpos/qvel rows are [n_free, 3]
        first_dof = m.jnt_dofadr[m.body_jntadr[body_ids[self._free]]]
        if not np.array_equal(first_dof, 3 * np.arange(self._free.size)):
            raise RuntimeError("node joints are not laid out as 3 consecutive slides per free node")
        self._qpos = d.qpos[: 3 * self._free.size].reshape(-1, 3)
        self._qvel = d.qvel[: 3 * self._free.size].reshape(-1, 3)
        self._qvel[:] = net.velocities[self._free]
        tendon_ids = np.array([m.tendon(names.thread_tendon(k)).id for k in range(net.n_threads)], dtype=np.int64)
        self._tendon_to_thread = np.full(m.ntendon, -1, dtype=np.int64)
        self._tendon_to_thread[tendon_ids] = np.arange(net.n_threads)
        self._qvel_prev = np.empty(m.nv)
        self._predictor = (_ThreadActivationPredictor(self, tendon_ids)
                           if scene.settings.thread_law == "predictive" else None)
        self._has_contacts = not (m.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_CONTACT)
        self._geom_to_node = np.full(m.ngeom, -1, dtype=np.int64)
        for i in range(net.n_nodes):
            gid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, names.node_body(i))
            if gid >= 0:
                self._geom_to_node[gid] = i
        self._target_geom = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "target")
        self.tether = None
        if scene.tether is not None:
            from netsim.tether.runtime import TetherRuntime

            self.tether = TetherRuntime(m, d, scene.tether, scene.settings.thread_law)
        self.thread_work = 0.0  # J, work of all constraint forces since t = 0 (the threads; with a tether
        #                         also its segments, reel and drum equalities)
        self.external_work = 0.0  # J, work of gravity and applied forces since t = 0
        self.peak_tension = 0.0  # N, largest thread tension in any step since the last reset
        self.steps = 0
        if self.tether is not None:
            self._set_chaser_velocity(net)
        mujoco.mj_forward(m, d)

    @property
    def time(self) -> float:
        return float(self.data.time)

    @property
    def timestep(self) -> float:
        return float(self.model.opt.timestep)

    def advance(self, n_steps: int, controllers: Sequence[Controller] = ()) -> None:
        """Take ``n_steps`` physics steps, calling the controllers' hooks around each one."""
        m, d = self.model, self.data
        half_h = 0.5 * m.opt.timestep
        prev, qvel = self._qvel_prev, d.qvel
        qfrc_constraint, qfrc_smooth = d.qfrc_constraint, d.qfrc_smooth
        # Without gravity or controllers nothing but the threads does work; skip that bookkeeping.
        track_external = bool(controllers) or bool(np.any(m.opt.gravity))
        step, copyto, dot = mujoco.mj_step, np.copyto, np.dot
        w_thread = w_ext = 0.0
        peak = self.peak_tension
        predictor, tether = self._predictor, self.tether
        only_threads, n_thread = tether is None and not self._has_contacts, self.n_threads
        for _ in range(n_steps):
            for c in controllers:
                c.before_step(self)
            if predictor is not None:
                predictor.before_step()
            if tether is not None:
                tether.before_step()
            copyto(prev, qvel)
            step(m, d)
            # Semi-implicit Euler with a constant mass matrix: dKE = h F.(v + v+)/2 exactly, so these
            # sums close the work-energy balance of the discrete trajectory.
            w_thread += dot(qfrc_constraint, prev) + dot(qfrc_constraint, qvel)
            if track_external:
                w_ext += dot(qfrc_smooth, prev) + dot(qfrc_smooth, qvel)
            if d.nefc:
                if only_threads:  # every constraint row is a net thread
                    f = d.efc_force.max()
                else:  # tether, stow equalities: keep the rows of net threads (built first: tendon ids < K)
                    n = d.nefc
                    f = d.efc_force[(d.efc_type[:n] == _LIMIT_TENDON) & (d.efc_id[:n] < n_thread)].max(initial=0.0)
                if f > peak:
                    peak = f
            for c in controllers:
                c.after_step(self)
        self.thread_work += half_h * w_thread
        self.external_work += half_h * w_ext
        self.peak_tension = peak
        self.steps += n_steps

    def _set_chaser_velocity(self, net) -> None:
        """The chaser and the tether on its drum start with the configured chaser velocity."""
        rt = self.tether
        v = np.asarray(rt.design.chaser_velocity, float)
        if not rt.chaser_fixed:
            self.data.qvel[rt.chaser_dof: rt.chaser_dof + 3] = v
        self.data.qvel[rt.bead_dof[:, None] + np.arange(3)] = v

    def system_momentum(self) -> np.ndarray:
        """[3] linear momentum of every body in the model now [N s]: sum of m v over the bodies, with v
        the translational dofs (3 slides, or a free joint whose body frame sits at its centre of mass;
        checked at start-up)."""
        if not hasattr(self, "_momentum_dofs"):
            m = self.model
            bodies = [b for b in range(1, m.nbody) if m.body_jntnum[b]]
            for b in bodies:
                if m.jnt_type[m.body_jntadr[b]] == mujoco.mjtJoint.mjJNT_FREE and np.any(m.body_ipos[b]):
                    raise RuntimeError(f"body {m.body(b).name}: free body with an offset centre of mass")
            self._momentum_mass = m.body_mass[bodies]
            self._momentum_dofs = m.jnt_dofadr[m.body_jntadr[bodies]][:, None] + np.arange(3)
        return self._momentum_mass @ self.data.qvel[self._momentum_dofs]

    def system_kinetic_energy(self) -> float:
        """Kinetic energy of every body in the model, qvel^T M qvel / 2 [J]."""
        out = np.empty(self.model.nv)
        mujoco.mj_mulM(self.model, self.data, out, self.data.qvel)
        return 0.5 * float(self.data.qvel @ out)

    def extra_sample(self) -> dict:
        """Tether and chaser state for the log (empty without a tether)."""
        rt = self.tether
        if rt is None:
            return {}
        at_winch, max_t = rt.tensions()
        pos, quat, vel, omega = rt.chaser_state()
        p = self.system_momentum()
        scalars = {
            "tether_length_m": rt.rest_length, "tether_span_m": rt.deployed_length(),
            "winch_rate_cmd_m_s": rt.commanded_rate, "winch_tension_N": at_winch, "tether_max_tension_N": max_t,
            "released_beads": float(rt.released), "bending_energy_J": rt.bending_energy,
            "tether_strain_energy_J": rt.strain_energy(),
            "system_kinetic_energy_J": self.system_kinetic_energy(),
            "system_momentum_x_Ns": float(p[0]), "system_momentum_y_Ns": float(p[1]), "system_momentum_z_Ns": float(p[2]),
            "chaser_vx_m_s": float(vel[0]), "chaser_vy_m_s": float(vel[1]), "chaser_vz_m_s": float(vel[2]),
        }
        return {"tether_scalars": scalars, "tether_shape": rt.shape(),
                "chaser_pose": np.concatenate([pos, quat]), "chaser_twist": np.concatenate([vel, omega])}

    def contact_state(self) -> dict | None:
        """Contacts of the last step: node-target and node-node counts, per-node normal force and
        friction magnitude against the target [N]; None without a target."""
        if self._target_geom < 0:
            return None
        m, d = self.model, self.data
        F_n = np.zeros(self.n_nodes)
        F_t = np.zeros(self.n_nodes)
        n_target = n_node = 0
        f6 = np.zeros(6)
        for k in range(d.ncon):
            c = d.contact[k]
            if c.efc_address < 0:
                continue
            g1, g2 = c.geom
            if self._target_geom in (g1, g2):
                i = self._geom_to_node[g2 if g1 == self._target_geom else g1]
                mujoco.mj_contactForce(m, d, k, f6)
                if f6[0] > 0.0:
                    n_target += 1
                    F_n[i] += f6[0]
                    F_t[i] += float(np.hypot(f6[1], f6[2]))
            else:
                mujoco.mj_contactForce(m, d, k, f6)
                n_node += int(f6[0] > 0.0)
        return {"target_contacts": n_target, "node_contacts": n_node, "normal_force_N": F_n, "friction_force_N": F_t}

    def positions(self) -> np.ndarray:
        """[N, 3] node positions [m] (a new array)."""
        pos = self._pos0.copy()
        pos[self._free] += self._qpos
        return pos

    def velocities(self) -> np.ndarray:
        """[N, 3] node velocities [m/s] (a new array)."""
        vel = np.zeros_like(self._pos0)
        vel[self._free] = self._qvel
        return vel

    def tensions(self) -> np.ndarray:
        """[K] thread tensions [N] applied in the last step (0 for slack threads)."""
        out = np.zeros(self.n_threads)
        d = self.data
        n = d.nefc
        sel = d.efc_type[:n] == _LIMIT_TENDON
        thread = self._tendon_to_thread[d.efc_id[:n][sel]]
        ok = thread >= 0
        out[thread[ok]] = d.efc_force[:n][sel][ok]
        return out

    def take_peak_tension(self) -> float:
        """Largest constraint force since the last call [N]; resets the tracker."""
        peak, self.peak_tension = self.peak_tension, 0.0
        return peak

    def problems(self) -> str | None:
        """A description of any numerical failure MuJoCo flagged, or None."""
        d = self.data
        for w in _FATAL_WARNINGS:
            info = d.warning[w]
            if info.number:
                return f"MuJoCo warning {mujoco.mjtWarning(w).name} (index {info.lastinfo}) at t = {d.time:.6g} s"
        return None

    def warning_count(self) -> int:
        return int(sum(w.number for w in self.data.warning))


class ActivationPredictor:
    """The per-step part of the 'predictive' thread law (derivation: netsim.scene.threads) for a set
    of tension-only tendons: before each step, slack ones whose ends approach fast enough to be taut
    by the end of the step get an active row with k = 0 and the damping gain that reproduces the
    implicit law from a slack start; all others keep (or get back) their normal row.

    Args: tendon ids [K], stiffness K [K] N/m, damping C [K] N s/m, rest lengths [K] m, timestep h s.
    """

    def __init__(self, model: mujoco.MjModel, tendon_ids: np.ndarray, stiffness, damping, rest_length, h: float):
        self.m, self.ids = model, np.asarray(tendon_ids)
        self.K, self.C, self.L0 = np.asarray(stiffness, float), np.asarray(damping, float), np.asarray(rest_length, float)
        self.h = h
        self.normal_solref = model.tendon_solref_lim[self.ids].copy()
        self.d = model.tendon_solimp_lim[self.ids, 0].copy()
        self.predicted = np.zeros(len(self.ids), dtype=bool)

    def before_step(self, pi, pj, vi, vj, normal_range: np.ndarray, eligible=None) -> None:
        """pi, pj, vi, vj: [K, 3] end positions/velocities; normal_range: [K] the range each tendon has
        when not predicted; eligible: [K] bool, tendons that may be predicted (default all)."""
        dr = pj - pi
        length = np.sqrt(np.einsum("kd,kd->k", dr, dr))
        with np.errstate(divide="ignore", invalid="ignore"):  # coincident ends (beads on the drum)
            rate = np.einsum("kd,kd->k", vj - vi, dr) / length
        self.apply(length, rate, normal_range, eligible)

    def apply(self, length: np.ndarray, rate: np.ndarray, normal_range, eligible=None) -> None:
        """Set up the rows for the coming step from the tendons' current length [m] and rate [m/s]."""
        m = self.m
        x = length - self.L0
        now = (x <= 0) & (x + self.h * rate > 0)  # slack now, taut by the end of the step
        if eligible is not None:
            now &= eligible
        if not now.any() and not self.predicted.any():
            return
        undo = self.predicted & ~now
        if undo.any():
            ids = self.ids[undo]
            m.tendon_range[ids, 1] = normal_range[undo]
            m.tendon_solref_lim[ids] = self.normal_solref[undo]
        if now.any():
            ids = self.ids[now]
            b = predictive_damping_gain(x[now], rate[now], self.K[now], self.C[now], self.h)
            # range a hair below the current length: the row exists (MuJoCo needs l > range strictly)
            m.tendon_range[ids, 1] = length[now] * (1.0 - 1e-13)
            m.tendon_solref_lim[ids, 0] = 0.0
            m.tendon_solref_lim[ids, 1] = -b * self.d[now]
        self.predicted = now


class _ThreadActivationPredictor:
    """The predictive law for the net's threads (ends are net nodes). Runs every step, so it works on
    views of qpos/qvel with precomputed indices (no per-step allocation of node arrays)."""

    def __init__(self, engine: MujocoEngine, tendon_ids: np.ndarray):
        net = engine.scene.net
        self.engine = engine
        self.rest = net.rest_length
        self.core = ActivationPredictor(engine.model, tendon_ids, net.stiffness, net.damping, net.rest_length,
                                        engine.model.opt.timestep)
        # rows of the [n_free + 1, 3] "extended" displacement arrays; fixed nodes read the zero row
        free = np.flatnonzero(~net.fixed)
        row = np.full(net.n_nodes, free.size)
        row[free] = np.arange(free.size)
        self.ri, self.rj = row[net.links[:, 0]], row[net.links[:, 1]]
        self.dpos0 = net.positions[net.links[:, 1]] - net.positions[net.links[:, 0]]
        self.q = np.zeros((free.size + 1, 3))
        self.v = np.zeros((free.size + 1, 3))
        self.n_free = free.size

    def before_step(self) -> None:
        e = self.engine
        q, v, n = self.q, self.v, self.n_free
        q[:n] = e._qpos
        v[:n] = e._qvel
        dr = q[self.rj] - q[self.ri]
        dr += self.dpos0
        length = np.sqrt(np.einsum("kd,kd->k", dr, dr))
        rate = np.einsum("kd,kd->k", v[self.rj] - v[self.ri], dr) / length
        self.core.apply(length, rate, self.rest)
