"""The circular reference orbit's relative-motion field (netsim.laws.orbit), a component.

It adds, before every step, the Clohessy-Wiltshire force to every body with mass and the gravity-
gradient, centrifugal and gyroscopic torques of the rotating frame to every rigid (free-joint) body,
into ``qfrc_applied``. It reads the state from qpos and qvel directly (the data's kinematics describe
the start of the last step): point bodies (three world slides: knots, corner masses, tether beads) and
the few rigid bodies (chaser, target) in two compiled kernels (netsim.laws.orbit). Its potential (tidal plus the rigid
bodies' orientation energy) is declared, so the energy books' mechanical energy is the Jacobi integral;
its forces are external to the system, so it declares the system anchored (no momentum check).

Bodies it does not cover: one with mass and other joints (a slider inside the chaser) is refused unless
its mass is negligible (the winch's spool body, 1e-6 kg: its mass is the chaser's).
"""

from __future__ import annotations

import mujoco
import numpy as np

from netsim.config import OrbitConfig
from netsim.laws import orbit as law
from netsim.lifecycle import Component

_NEGLIGIBLE_KG = 1e-3  # a body lighter than this may be left out of the field (the winch's slider)


class OrbitComponent(Component):
    """Args: cfg: the ``orbit`` section; timestep h [s] (the Coriolis midpoint)."""

    kind = "orbit"
    applies_forces = True
    anchored = True  # the field is external: momentum is not conserved

    def __init__(self, cfg: OrbitConfig, timestep: float):
        self.cfg = cfg
        self.h = float(timestep)
        self.n = cfg.resolved_mean_motion()
        self.radial = np.ascontiguousarray(cfg.radial_axis, dtype=float)
        self.normal = np.ascontiguousarray(cfg.normal_axis, dtype=float)

    def bind(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        self.model, self.data = model, data
        slide, free = int(mujoco.mjtJoint.mjJNT_SLIDE), int(mujoco.mjtJoint.mjJNT_FREE)
        points, rigid = [], []
        for b in range(1, model.nbody):
            j0, nj = int(model.body_jntadr[b]), int(model.body_jntnum[b])
            types = [int(model.jnt_type[j]) for j in range(j0, j0 + nj)]
            axes = [tuple(model.jnt_axis[j]) for j in range(j0, j0 + nj)]
            world_child = int(model.body_parentid[b]) == 0
            if nj == 0:
                continue  # welded: fixed in the frame (a fixed target), or moving with its parent
            if world_child and types == [slide] * 3 and axes == [(1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)]:
                points.append(b)
            elif world_child and types == [free]:
                rigid.append(b)
            elif model.body_mass[b] > _NEGLIGIBLE_KG:
                raise ValueError(
                    f"orbit: body {model.body(b).name!r} ({model.body_mass[b]:.3g} kg) has joints the "
                    "orbit field does not cover (only point bodies on three world slides and free bodies)"
                )
        pts = np.array(points, dtype=np.int64)
        self.point_bodies = pts
        self.point_qadr = np.ascontiguousarray(model.jnt_qposadr[model.body_jntadr[pts]], dtype=np.int64)
        self.point_dadr = np.ascontiguousarray(model.jnt_dofadr[model.body_jntadr[pts]], dtype=np.int64)
        self.point_pos0 = np.ascontiguousarray(model.body_pos[pts], dtype=float)
        rb = np.array(rigid, dtype=np.int64)
        self.rigid_bodies = rb
        self.rigid_qadr = np.ascontiguousarray(model.jnt_qposadr[model.body_jntadr[rb]], dtype=np.int64)
        self.rigid_dadr = np.ascontiguousarray(model.jnt_dofadr[model.body_jntadr[rb]], dtype=np.int64)

    def _rigid_args(self):
        """The rigid bodies' addresses and the model's inertial fields, read as they are now (a component may
        edit a mass at run time)."""
        m = self.model
        return (
            self.rigid_qadr,
            self.rigid_dadr,
            self.rigid_bodies,
            m.body_ipos,
            m.body_iquat,
            m.body_inertia,
            m.body_mass,
        )

    def before_step(self, engine) -> None:
        d = self.data
        law.point_forces(
            d.qpos,
            d.qvel,
            self.point_qadr,
            self.point_dadr,
            self.point_pos0,
            self.point_bodies,
            self.model.body_mass,
            self.n,
            self.radial,
            self.normal,
            self.h,
            d.qfrc_applied,
        )
        if self.rigid_bodies.size:
            law.rigid_forces(
                d.qpos, d.qvel, *self._rigid_args(), self.n, self.radial, self.normal, self.h, d.qfrc_applied
            )

    def potential_now(self) -> float:
        """The orbit field's potential at the current state [J] (tidal and centrifugal, the rigid bodies'
        orientation energy): with the kinetic energy, the Jacobi integral."""
        d = self.data
        x = self.point_pos0 + np.stack([d.qpos[self.point_qadr + k] for k in range(3)], axis=1)
        U = law.point_potential(x, self.model.body_mass[self.point_bodies], self.n, self.radial, self.normal)
        if self.rigid_bodies.size:  # the kernel's potential, its forces into a scratch array
            U += law.rigid_forces(
                d.qpos, d.qvel, *self._rigid_args(), self.n, self.radial, self.normal, self.h, np.zeros(self.model.nv)
            )
        return U

    def observables(self) -> list:
        from netsim.observe import Role, scalar

        return [
            scalar(
                "potential_J",
                "J",
                lambda e: self.potential_now(),
                Role.POTENTIAL_ENERGY,
                "the orbit field's potential: KE + this is the Jacobi integral",
            ),
            scalar("mean_motion_rad_s", "rad/s", lambda e: self.n),
        ]

    def topology(self) -> dict:
        return {"mean_motion_rad_s": self.n, "radial_axis": list(self.radial), "normal_axis": list(self.normal)}
