"""The tether at run time: bead release and stowing, the reel segment's law, bending forces.

Owned by the engine and run before every physics step (it is part of the tether's physics); the
winch *controller* (netsim.tether.winch) only decides the deployed length L_t(t).
"""
from __future__ import annotations

import mujoco
import numpy as np

from netsim.scene import names
from netsim.scene.threads import thread_solver_parameters
from netsim.tether import scene as ts
from netsim.tether.bending import bending_forces, reel_joint_forces
from netsim.tether.properties import joint_bending_stiffness

_LIMIT_TENDON = mujoco.mjtConstraint.mjCNSTR_LIMIT_TENDON
_FRICTION_TENDON = mujoco.mjtConstraint.mjCNSTR_FRICTION_TENDON
MIN_REEL_FRACTION = 0.05  # the reel segment's stiffness uses at least this fraction of l_s (EA/l finite)
STOW_CAPTURE_FRACTION = 0.25  # a bead is stowed when it is this close (in l_s) to the port


class TetherRuntime:
    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData, d: ts.TetherDesign, law: str):
        self.m, self.d, self.design = model, data, d
        self.law = "implicit" if law == "predictive" else law
        n = d.n_beads
        self.h = model.opt.timestep
        self.bead_body = np.array([model.body(ts.bead(i)).id for i in range(1, n + 1)])
        self.bead_dof = np.array([model.jnt_dofadr[model.body_jntadr[b]] for b in self.bead_body])
        self.bead_qpos = np.array([model.jnt_qposadr[model.body_jntadr[b]] for b in self.bead_body])
        self.bead_pos0 = model.body_pos[self.bead_body].copy()
        self.segment_ids = np.array([model.tendon(ts.segment(i)).id for i in range(1, n + 1)])
        self.reel_ids = np.array([model.tendon(ts.reel(i)).id for i in range(0, n + 1)])
        self.stow_ids = np.array([model.equality(ts.stow(i)).id for i in range(1, n + 1)])
        self.chaser = model.body(ts.CHASER).id
        cj = model.body_jntadr[self.chaser]
        self.chaser_qpos, self.chaser_dof = model.jnt_qposadr[cj], model.jnt_dofadr[cj]
        self.port = model.site(ts.PORT).id
        node_body = model.body(names.node_body(d.attach_node)).id
        self.node_dof = model.jnt_dofadr[model.body_jntadr[node_body]]
        self.node_qpos = model.jnt_qposadr[model.body_jntadr[node_body]]
        self.node_pos0 = model.body_pos[node_body].copy()
        # (the segments' tendon-limit law is set by the scene builder: it is part of the saved MJCF)
        self.k_b = joint_bending_stiffness(d.EI, d.segment_length) if d.bending else 0.0
        self.released = 0
        self.reel_rest = float(np.linalg.norm(d.port_position - self.node_pos0))
        self.free_spooling = False
        self.brake_force = 0.0
        self.commanded_rate = float("nan")  # set by the winch controller (NaN while free spooling)
        self.rest_length = self.reel_rest  # L_t [m] as the winch last set it
        self.bending_energy = 0.0
        self._reel_applied = -1
        self.data_eq_active = data.eq_active
        self.data_eq_active[self.stow_ids] = 1
        self.apply_reel()

    # ------------------------------------------------------------------ geometry
    def port_position(self) -> np.ndarray:
        """World position of the port [m] (from the chaser's current pose)."""
        d = self.d
        q = d.qpos[self.chaser_qpos: self.chaser_qpos + 7]
        R = np.empty(9)
        mujoco.mju_quat2Mat(R, q[3:])
        return q[:3] + R.reshape(3, 3) @ self.m.site_pos[self.port]

    def port_velocity(self) -> np.ndarray:
        d = self.d
        q = d.qpos[self.chaser_qpos: self.chaser_qpos + 7]
        R = np.empty(9)
        mujoco.mju_quat2Mat(R, q[3:])
        v = d.qvel[self.chaser_dof: self.chaser_dof + 6]
        # free joint: linear velocity in world, angular velocity in the body frame
        return v[:3] + R.reshape(3, 3) @ np.cross(v[3:], self.m.site_pos[self.port])

    def bead_positions(self, count: int | None = None) -> np.ndarray:
        k = self.released if count is None else count
        q = self.d.qpos
        idx = self.bead_qpos[:k, None] + np.arange(3)
        return self.bead_pos0[:k] + q[idx]

    def bead_velocities(self, count: int | None = None) -> np.ndarray:
        k = self.released if count is None else count
        idx = self.bead_dof[:k, None] + np.arange(3)
        return self.d.qvel[idx]

    def node_position(self) -> np.ndarray:
        return self.node_pos0 + self.d.qpos[self.node_qpos: self.node_qpos + 3]

    def shape(self) -> np.ndarray:
        """[k + 2, 3] tether polyline: attach node, released beads (net end first), port."""
        return np.vstack([self.node_position()[None], self.bead_positions(), self.port_position()[None]])

    def reel_length(self) -> float:
        """Current length of the reel segment (port to the last released bead) [m]."""
        last = self.bead_positions()[-1] if self.released else self.node_position()
        return float(np.linalg.norm(self.port_position() - last))

    def deployed_length(self) -> float:
        """Actual tether length from the port to the net [m] (released segments at their rest
        length plus the reel segment's current length)."""
        return self.released * self.design.segment_length + self.reel_length()

    # ------------------------------------------------------------------ winch interface
    def set_length(self, length: float) -> float:
        """Pay out / reel in to the deployed rest length ``length`` [m]; returns the length achieved
        (reel-in stalls while the next bead is not yet at the port)."""
        l_s, n = self.design.segment_length, self.design.n_beads
        length = max(0.0, length)
        while length - self.released * l_s >= l_s and self.released < n:
            self._release()
        while length < self.released * l_s and self.released > 0:
            gap = float(np.linalg.norm(self.bead_positions()[-1] - self.port_position()))
            if gap > STOW_CAPTURE_FRACTION * l_s:
                length = self.released * l_s  # the bead has not arrived: hold
                break
            self._stow()
        self.reel_rest = length - self.released * l_s
        return self.released * l_s + self.reel_rest

    def _release(self) -> None:
        """Release the next bead from the drum where the paid-out line is exactly one segment long.

        Releases happen at step boundaries, when the reel segment has grown past l_s by up to v h;
        placing the bead at the port would stretch its segment by that much at once (a spurious
        K (v h)^2 / 2 of energy), so it is placed on the reel segment at l_s from the previous bead.
        It leaves with the velocity it had on the drum: momentum is conserved."""
        i = self.released  # 0-based index of the bead to release
        self.data_eq_active[self.stow_ids[i]] = 0
        port = self.port_position()
        prev = self.bead_positions()[-1] if self.released else self.node_position()
        span = port - prev
        dist = float(np.linalg.norm(span))
        at = prev + span * (self.design.segment_length / dist) if dist > self.design.segment_length else port
        self.d.qpos[self.bead_qpos[i] + np.arange(3)] = at - self.bead_pos0[i]
        # its velocity stays what it had on the drum (the port's, up to the holding constraint's
        # compliance): overwriting it would change the system's momentum
        self.m.tendon_range[self.segment_ids[i], 1] = self.design.segment_length
        self.m.tendon_range[self.reel_ids[i], 1] = ts.UNREACHABLE_M
        self.released += 1

    def _stow(self) -> None:
        i = self.released - 1
        self.m.tendon_range[self.segment_ids[i], 1] = ts.UNREACHABLE_M
        self.m.tendon_range[self.reel_ids[i + 1], 1] = ts.UNREACHABLE_M
        self.data_eq_active[self.stow_ids[i]] = 1
        self.released -= 1

    def apply_reel(self) -> None:
        """Give the active reel tendon its law for the coming step.

        Locked or driven: a tension-only spring EA/L_reel at the rest length the winch asked for, which
        the winch sets to its *end-of-step* value: with the implicit law that is the backward-Euler
        spring of a moving limit. No damper: a limit's damper acts on the absolute tendon velocity, so
        it would resist a steady pay-out. Free spooling: no limit at all, and a dry friction
        ``brake_force`` on the reel tendon while it pays out.
        """
        m = self.m
        tid = self.reel_ids[self.released]
        if self._reel_applied != tid and self._reel_applied >= 0:
            m.tendon_range[self._reel_applied, 1] = ts.UNREACHABLE_M
            m.tendon_frictionloss[self._reel_applied] = 0.0
        self._reel_applied = tid
        if self.free_spooling:
            m.tendon_range[tid, 1] = ts.UNREACHABLE_M
            m.tendon_frictionloss[tid] = self.brake_force
            return
        m.tendon_frictionloss[tid] = 0.0
        l_s = self.design.segment_length
        rest_next = max(self.reel_rest, 0.0)
        K = self.design.EA / max(rest_next, MIN_REEL_FRACTION * l_s)
        solref, solimp = thread_solver_parameters(self.law, np.array([K]), np.array([0.0]),
                                                  m.tendon_invweight0[tid: tid + 1], self.h)
        m.tendon_range[tid, 1] = rest_next
        m.tendon_solref_lim[tid] = solref[0]
        m.tendon_solimp_lim[tid] = solimp[0]

    # ------------------------------------------------------------------ per step physics
    def before_step(self) -> None:
        """Bending forces for the coming step (explicit), written to ``qfrc_applied``."""
        qfrc = self.d.qfrc_applied
        k = self.released
        dofs = self.bead_dof[:k, None] + np.arange(3)
        qfrc[self.node_dof: self.node_dof + 3] = 0.0
        qfrc[dofs] = 0.0
        qfrc[self.chaser_dof: self.chaser_dof + 6] = 0.0
        if self.k_b == 0.0 or k < 1:
            self.bending_energy = 0.0
            return
        # chain points: attach node, beads 1..k, port; joints at beads 1..k (the last one next to the reel)
        port = self.port_position()
        pts = np.vstack([self.node_position()[None], self.bead_positions(), port[None]])
        force = np.zeros((k + 2, 3))
        energy = 0.0
        if k >= 2:
            fa, fb, fc, energy = bending_forces(pts[:-3], pts[1:-2], pts[2:-1], self.k_b)
            np.add.at(force, np.arange(k - 1), fa)
            np.add.at(force, np.arange(1, k), fb)
            np.add.at(force, np.arange(2, k + 1), fc)
        fa, fb, fc, e_reel = reel_joint_forces(pts[-3], pts[-2], pts[-1], self.k_b, self.design.segment_length)
        force[-3] += fa
        force[-2] += fb
        force[-1] += fc
        self.bending_energy = energy + e_reel
        qfrc[self.node_dof: self.node_dof + 3] = force[0]
        qfrc[dofs] = force[1:-1]
        # the port's share acts on the chaser at the port
        mujoco.mj_applyFT(self.m, self.d, force[-1], np.zeros(3), port, self.chaser, qfrc)

    # ------------------------------------------------------------------ readout
    def tensions(self) -> tuple[float, float]:
        """(tension at the winch [N], largest segment tension [N]) in the last step."""
        d = self.d
        n = d.nefc
        typ, ids, f = d.efc_type[:n], d.efc_id[:n], d.efc_force[:n]
        reel = self.reel_ids[self.released]
        at_winch = float(f[(typ == _LIMIT_TENDON) & (ids == reel)].sum()
                         + np.abs(f[(typ == _FRICTION_TENDON) & (ids == reel)]).sum())
        seg = (typ == _LIMIT_TENDON) & np.isin(ids, self.segment_ids[: self.released])
        return at_winch, float(max(f[seg].max(initial=0.0), at_winch))

    def chaser_state(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(position [3] m, quaternion wxyz [4], linear velocity [3] m/s, angular velocity (body) [3] rad/s)."""
        q = self.d.qpos[self.chaser_qpos: self.chaser_qpos + 7]
        v = self.d.qvel[self.chaser_dof: self.chaser_dof + 6]
        return q[:3].copy(), q[3:].copy(), v[:3].copy(), v[3:].copy()
