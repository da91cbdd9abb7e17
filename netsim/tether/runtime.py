"""The tether at run time: bead release and stowing, the reel segment's law, bending forces.

Owned by the engine and run before every physics step (it is part of the tether's physics); the
winch *controller* (netsim.tether.winch) only decides the deployed length L_t(t).
"""
from __future__ import annotations

import mujoco
import numpy as np

from netsim.scene import names
from netsim.scene.threads import predictive_damping_gain, thread_solver_parameters
from netsim.tether import scene as ts
from netsim.tether.bending import bending_forces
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
        ids = lambda names: np.array([f(x).id for f, x in names], dtype=np.int64)  # noqa: E731
        self.bead_body = ids([(model.body, ts.bead(i)) for i in range(1, n + 1)])
        self.bead_dof = model.jnt_dofadr[model.body_jntadr[self.bead_body]]
        self.bead_qpos = model.jnt_qposadr[model.body_jntadr[self.bead_body]]
        self.bead_pos0 = model.body_pos[self.bead_body].copy()
        self.segment_ids = ids([(model.tendon, ts.segment(i)) for i in range(1, n + 1)])
        self.reel_ids = ids([(model.tendon, ts.reel(i)) for i in range(0, n + 1)])
        self.stow_ids = ids([(model.equality, ts.stow(i)) for i in range(1, n + 1)])
        self.chaser = model.body(ts.CHASER).id
        self.chaser_fixed = d.chaser_fixed
        cj = model.body_jntadr[self.chaser]
        self.chaser_qpos, self.chaser_dof = (model.jnt_qposadr[cj], model.jnt_dofadr[cj]) if cj >= 0 else (-1, -1)
        self.rings = np.asarray(d.rings, float).reshape(-1, 3)
        self.port = model.site(ts.PORT).id
        node_body = model.body(names.node_body(d.attach_node)).id
        self.node_dof = model.jnt_dofadr[model.body_jntadr[node_body]]
        self.node_qpos = model.jnt_qposadr[model.body_jntadr[node_body]]
        self.node_pos0 = model.body_pos[node_body].copy()
        # (the segments' tendon-limit law is set by the scene builder: it is part of the saved MJCF)
        self.rest = ts.segment_rest_lengths(d)  # [n] rest length of segment i (node->bead 1 is l_s/2)
        self.released_length = np.concatenate([[0.0], np.cumsum(self.rest)])  # [n+1] length held by k beads
        # rotational spring EI / l at each bead, l the mean of its two segments (joint k-1 sits at bead k)
        self.k_b = (joint_bending_stiffness(d.EI, 0.5 * (self.rest[:-1] + self.rest[1:]))
                    if d.bending else np.zeros(max(n - 1, 0)))
        self.predictor = None
        if law == "predictive":  # segments snap taut like threads: same predictive activation
            from netsim.sim.engine import ActivationPredictor

            self.predictor = ActivationPredictor(model, self.segment_ids, d.EA / self.rest,
                                                 np.full(n, d.segment_damping), self.rest, model.opt.timestep)
        self.released = 0
        path = np.vstack([d.port_position[None], np.asarray(d.rings, float).reshape(-1, 3), self.node_pos0[None]])
        self.reel_rest = float(np.sum(np.linalg.norm(np.diff(path, axis=0), axis=1)))
        self.free_spooling = False
        self.brake_force = 0.0
        self.commanded_rate = float("nan")  # set by the winch controller (NaN while free spooling)
        self.rest_length = self.reel_rest  # L_t [m] as the winch last set it
        self.bending_energy = 0.0
        self._forced_beads = 0
        self._reel_applied = -1
        self.data_eq_active = data.eq_active
        self.data_eq_active[self.stow_ids] = 1
        self.apply_reel()

    # ------------------------------------------------------------------ geometry
    def port_position(self) -> np.ndarray:
        """World position of the port [m] (from the chaser's current pose)."""
        d = self.d
        if self.chaser_fixed:
            return self.m.body_pos[self.chaser] + self.m.site_pos[self.port]
        q = d.qpos[self.chaser_qpos: self.chaser_qpos + 7]
        R = np.empty(9)
        mujoco.mju_quat2Mat(R, q[3:])
        return q[:3] + R.reshape(3, 3) @ self.m.site_pos[self.port]

    def port_up(self) -> np.ndarray:
        """Unit vector +z of the chaser in the world (the line leaves the port along -z)."""
        if self.chaser_fixed:
            return np.array([0.0, 0.0, 1.0])
        R = np.empty(9)
        mujoco.mju_quat2Mat(R, self.d.qpos[self.chaser_qpos + 3: self.chaser_qpos + 7])
        return R.reshape(3, 3)[:, 2].copy()

    def port_velocity(self) -> np.ndarray:
        d = self.d
        if self.chaser_fixed:
            return np.zeros(3)
        q = d.qpos[self.chaser_qpos: self.chaser_qpos + 7]
        R = np.empty(9)
        mujoco.mju_quat2Mat(R, q[3:])
        v = d.qvel[self.chaser_dof: self.chaser_dof + 6]
        # free joint: linear velocity in world, angular velocity in the body frame
        return v[:3] + R.reshape(3, 3) @ np.cross(v[3:], self.m.site_pos[self.port])

    def bead_positions(self) -> np.ndarray:
        """[k, 3] positions of the released beads (bead 1, nearest the net, first) [m]."""
        k = self.released
        q = self.d.qpos
        idx = self.bead_qpos[:k, None] + np.arange(3)
        return self.bead_pos0[:k] + q[idx]

    def bead_velocities(self) -> np.ndarray:
        k = self.released
        idx = self.bead_dof[:k, None] + np.arange(3)
        return self.d.qvel[idx]

    def node_position(self) -> np.ndarray:
        return self.node_pos0 + self.d.qpos[self.node_qpos: self.node_qpos + 3]

    def node_velocity(self) -> np.ndarray:
        return self.d.qvel[self.node_dof: self.node_dof + 3].copy()

    def shape(self) -> np.ndarray:
        """[k + 2, 3] tether polyline: attach node, released beads (net end first), port."""
        return np.vstack([self.node_position()[None], self.bead_positions(), self.port_position()[None]])

    def reel_length(self) -> float:
        """Current length of the reel segment (port to the last released bead) [m]."""
        if self.released:
            return float(np.linalg.norm(self.port_position() - self.bead_positions()[-1]))
        path = np.vstack([self.port_position()[None], self.rings, self.node_position()[None]])
        return float(np.sum(np.linalg.norm(np.diff(path, axis=0), axis=1)))

    def deployed_length(self) -> float:
        """Actual tether length from the port to the net [m] (released segments at their rest
        length plus the reel segment's current length)."""
        return float(self.released_length[self.released]) + self.reel_length()

    # ------------------------------------------------------------------ winch interface
    def set_length(self, length: float) -> float:
        """Pay out / reel in to the deployed rest length ``length`` [m]; returns the length achieved
        (reel-in stalls while the next bead is not yet at the port).

        Bead k+1 leaves the drum as soon as the line paid out beyond bead k exceeds segment k+1's
        rest length, so the reel segment is always in (0, l_s]; beads sit at the midpoints of the
        physical segments (node -> bead 1 is l_s/2), which makes the static elongation and the
        tension at the winch of a hanging cable exact for any segment count (tests/test_tether.py)."""
        n, held = self.design.n_beads, self.released_length
        length = max(0.0, length)
        while self.released < n and length - held[self.released + 1] > 1e-12 * self.design.segment_length:
            self._release()
        while self.released > 0 and length < held[self.released]:
            gap = float(np.linalg.norm(self.bead_positions()[-1] - self.port_position()))
            if gap > STOW_CAPTURE_FRACTION * self.design.segment_length:
                length = float(held[self.released])  # the bead has not arrived: hold
                break
            self._stow()
        self.reel_rest = length - float(held[self.released])
        return length

    def _release(self) -> None:
        """Release the next bead from the drum where its segment is exactly at rest length.

        Releases happen at step boundaries, when the reel segment has grown past the rest length by up
        to v h; placing the bead at the port would stretch its segment by that much at once (a spurious
        K (v h)^2 / 2 of energy), so it is placed on the reel segment at the rest length from the
        previous bead. It leaves with the velocity it had on the drum, so momentum is conserved, and
        is then picked up by the line: with a drum of no inertia that is an inelastic pick-up, a short
        tension spike in the segments next to the port (measured: the discrete solver shows it as a
        strain-energy spike at the sample after a release, dissipated within a few steps).
        (Releasing it at line speed instead, with the impulse taken from the chaser, fed back into
        faster pay-out and gained energy: measured and rejected.)"""
        i = self.released  # 0-based index of the bead to release
        rest = float(self.rest[i])
        self.data_eq_active[self.stow_ids[i]] = 0
        port = self.port_position()
        prev = self.bead_positions()[-1] if self.released else self.node_position()
        span = port - prev
        dist = float(np.linalg.norm(span))
        at = prev + span * (rest / dist) if dist > rest else port
        self.d.qpos[self.bead_qpos[i] + np.arange(3)] = at - self.bead_pos0[i]
        self.m.tendon_range[self.segment_ids[i], 1] = rest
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
        if self.predictor is not None and solimp[0, 0] > 0:
            # the limit moves: a line that ends the step longer than the new rest length must pull
            # in this step (the predictive law of netsim.scene.threads, here for the reel)
            length, rate = self._reel_length_and_rate()
            x = length - rest_next
            b = predictive_damping_gain(np.array([x]), np.array([rate]), np.array([K]), np.array([0.0]), self.h)[0]
            if x <= 0 and not np.isnan(b):
                m.tendon_range[tid, 1] = length * (1.0 - 1e-13)
                m.tendon_solref_lim[tid] = [0.0, -b * solimp[0, 0]]

    def _reel_length_and_rate(self) -> tuple[float, float]:
        """Length [m] and lengthening rate [m/s] of the reel segment now."""
        if self.released:
            end, v_end = self.bead_positions()[-1], self.bead_velocities()[-1]
        else:
            end, v_end = self.node_position(), self.node_velocity()
        before = self.rings[-1] if (len(self.rings) and not self.released) else self.port_position()
        v_before = np.zeros(3) if (len(self.rings) and not self.released) else self.port_velocity()
        u = end - before
        piece = float(np.linalg.norm(u))
        rate = float((v_end - v_before) @ u / piece) if piece > 0 else 0.0
        return self.reel_length(), rate

    # ------------------------------------------------------------------ per step physics
    def before_step(self) -> None:
        """Predictive activation of the segments, then the bending forces for the coming step
        (explicit), written to ``qfrc_applied``."""
        qfrc = self.d.qfrc_applied
        k = self.released
        # clear last step's bending forces on every bead that had one, including a bead stowed since
        # (a force left on a stowed bead would be an external force: momentum would drift)
        stale = max(k, self._forced_beads)
        qfrc[self.bead_dof[:stale, None] + np.arange(3)] = 0.0
        self._forced_beads = k
        if self.predictor is not None and k:
            n = self.design.n_beads
            pts = np.zeros((n + 1, 3))
            vel = np.zeros((n + 1, 3))
            pts[0], vel[0] = self.node_position(), self.node_velocity()
            pts[1: k + 1], vel[1: k + 1] = self.bead_positions(), self.bead_velocities()
            pts[k + 1:] = pts[k] + 1.0  # stowed: any non-degenerate geometry, never eligible
            eligible = np.arange(n) < k
            normal = np.where(eligible, self.rest, ts.UNREACHABLE_M)
            self.predictor.before_step(pts[:-1], pts[1:], vel[:-1], vel[1:], normal, eligible)
        dofs = self.bead_dof[:k, None] + np.arange(3)
        qfrc[self.node_dof: self.node_dof + 3] = 0.0
        if not self.chaser_fixed:
            qfrc[self.chaser_dof: self.chaser_dof + 6] = 0.0
        if not self.design.bending or k < 1:
            self.bending_energy = 0.0
            return
        # chain points: attach node, beads 1..k, port; a joint at each bead (the last one next to the reel)
        port = self.port_position()
        pts = np.vstack([self.node_position()[None], self.bead_positions(), port[None]])
        # fade references (netsim.tether.bending): half the rest length for the segments (only a slack
        # chain piling up reaches the fade), a quarter segment for the reel (it grows from 0 after a
        # release, so its joint starts at zero energy). A fade active in normal tension would be a
        # negative axial stiffness on tension-only segments: the chain then folds under a transverse
        # load (measured on B3 with the fade at the rest lengths).
        ref = np.concatenate([0.5 * self.rest[:k], [0.25 * self.design.segment_length]])
        # the joint next to the reel: EI over the mean of its segments (the reel counted at least l_s/2)
        l_s = self.design.segment_length
        reel_len = max(self.reel_rest, 0.5 * l_s)
        k_reel = (joint_bending_stiffness(self.design.EI, 0.5 * (self.rest[k - 1] + reel_len))
                  if self.design.bending else 0.0)
        k_b = np.concatenate([self.k_b[: k - 1], [k_reel]])
        fa, fb, fc, self.bending_energy = bending_forces(pts[:-2], pts[1:-1], pts[2:], k_b, ref[:-1], ref[1:])
        force = np.zeros((k + 2, 3))
        np.add.at(force, np.arange(k), fa)
        np.add.at(force, np.arange(1, k + 1), fb)
        np.add.at(force, np.arange(2, k + 2), fc)
        clamp_force = None
        if self.design.clamped:
            # clamped root: a joint at the port between the reel segment and the chaser's -z axis (a
            # virtual segment above the port); it carries half the reel segment: k = EI / (l_reel / 2)
            up = self.port_up()
            virtual = port + 0.5 * l_s * up
            fa2, fb2, fc2, e2 = bending_forces(pts[-2][None], port[None], virtual[None],
                                               joint_bending_stiffness(self.design.EI, 0.5 * reel_len),
                                               0.25 * l_s, 0.25 * l_s)
            force[-2] += fa2[0]
            force[-1] += fb2[0]
            clamp_force = (fc2[0], virtual)
            self.bending_energy += e2
        qfrc[self.node_dof: self.node_dof + 3] = force[0]
        qfrc[dofs] = force[1:-1]
        # the port's share acts on the chaser at the port
        if not self.chaser_fixed:
            mujoco.mj_applyFT(self.m, self.d, force[-1], np.zeros(3), port, self.chaser, qfrc)
            if clamp_force is not None:
                mujoco.mj_applyFT(self.m, self.d, clamp_force[0], np.zeros(3), clamp_force[1], self.chaser, qfrc)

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

    def strain_energy(self) -> float:
        """Elastic energy of the released segments and of a locked/driven reel segment [J]."""
        pts = self.shape()
        length = np.linalg.norm(np.diff(pts, axis=0), axis=1)
        k = self.released
        stretch = np.maximum(length[:k] - self.rest[:k], 0.0)
        energy = 0.5 * float(np.sum(self.design.EA / self.rest[:k] * stretch**2))
        if not self.free_spooling:
            r = max(self.reel_rest, MIN_REEL_FRACTION * self.design.segment_length)
            energy += 0.5 * self.design.EA / r * max(length[k] - self.reel_rest, 0.0) ** 2
        return energy

    def chaser_state(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(position [3] m, quaternion wxyz [4], linear velocity [3] m/s, angular velocity (body) [3] rad/s)."""
        if self.chaser_fixed:
            return self.m.body_pos[self.chaser].copy(), np.array([1.0, 0, 0, 0]), np.zeros(3), np.zeros(3)
        q = self.d.qpos[self.chaser_qpos: self.chaser_qpos + 7]
        v = self.d.qvel[self.chaser_dof: self.chaser_dof + 6]
        return q[:3].copy(), q[3:].copy(), v[:3].copy(), v[3:].copy()
