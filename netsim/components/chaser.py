"""The chaser spacecraft as a component (docs/models/chaser_tether_winch.md#chaser): a free-floating cube above the stowed net, with
the tether port at the centre of its bottom face.

The chaser's body mass at run time includes the cable still on the winch drum (the tether component
moves a bead's mass between the chaser and the bead when it leaves or returns to the drum), so the
system's linear momentum is that of the bodies: sum of m v.
"""

from __future__ import annotations

import mujoco
import numpy as np

from netsim.config import ChaserConfig
from netsim.lifecycle import Component, SceneParts
from netsim.tether.kernels import body_point_state

CHASER, PORT = "chaser", "chaser/port"


class ChaserComponent(Component):
    """Args: cfg: the chaser section; centre: world position of the cube's centre at t = 0 [3] m;
    extra_mass: mass carried rigidly by the chaser besides m_ch (the winch drum m_w) [kg]."""

    kind = "chaser"

    def __init__(self, cfg: ChaserConfig, centre, extra_mass: float = 0.0):
        self.cfg = cfg
        self.centre = np.asarray(centre, float)
        self.dry_mass = cfg.mass + extra_mass  # kg, without cable on the drum
        self.fixed = cfg.fixed
        self.port_local = np.array([0.0, 0.0, -cfg.side / 2.0])

    @property
    def port_position0(self) -> np.ndarray:
        return self.centre + self.port_local

    def add_to_spec(self, spec: mujoco.MjSpec, parts: SceneParts) -> None:
        body = spec.worldbody.add_body(name=CHASER, pos=self.centre)
        if not self.fixed:
            body.add_freejoint(name=CHASER)
        half = self.cfg.side / 2.0
        body.add_geom(
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=[half, half, half],
            mass=self.dry_mass,
            contype=0,
            conaffinity=0,
            rgba=(0.55, 0.55, 0.6, 1.0),
        )
        body.add_site(name=PORT, pos=self.port_local)

    def bind(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        self.model, self.data = model, data
        self.body = model.body(CHASER).id
        self._children = np.flatnonzero(model.body_parentid == self.body)  # the winches' sliders
        j = model.body_jntadr[self.body]
        self.qadr, self.dadr = (int(model.jnt_qposadr[j]), int(model.jnt_dofadr[j])) if j >= 0 else (-1, -1)
        self._R = np.eye(3)
        self._p = np.zeros(3)
        self._v = np.zeros(3)

    def initialize(self, engine) -> None:
        if not self.fixed:
            self.data.qvel[self.dadr : self.dadr + 3] = self.cfg.velocity

    # ------------------------------------------------------------------ state
    @property
    def mass(self) -> float:
        """Current body mass [kg] (dry mass plus the cable on the drum)."""
        return float(self.model.body_mass[self.body])

    def carried_mass(self) -> float:
        """Mass of the bodies the chaser carries on joints of their own (the winch sliders) [kg]: a
        change of the chaser's velocity changes theirs too."""
        return float(self.model.body_mass[self._children].sum())

    def port_state(self) -> tuple[np.ndarray, np.ndarray]:
        """(world position [3] m, velocity [3] m/s) of the port now (new arrays)."""
        body_point_state(
            self.data.qpos,
            self.data.qvel,
            self.qadr,
            self.dadr,
            self.centre,
            self.port_local,
            self._R,
            self._p,
            self._v,
        )
        return self._p.copy(), self._v.copy()

    def port_position(self) -> np.ndarray:
        return self.port_state()[0]

    def up(self) -> np.ndarray:
        """Unit vector +z of the chaser in the world (the line leaves the port along -z)."""
        self.port_state()
        return self._R[:, 2].copy()

    def state(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(position [3] m, quaternion wxyz [4], linear velocity [3] m/s, angular velocity (body) [3] rad/s)."""
        if self.fixed:
            return self.centre.copy(), np.array([1.0, 0, 0, 0]), np.zeros(3), np.zeros(3)
        q, v = self.data.qpos[self.qadr : self.qadr + 7], self.data.qvel[self.dadr : self.dadr + 6]
        return q[:3].copy(), q[3:].copy(), v[:3].copy(), v[3:].copy()

    @property
    def anchored(self) -> bool:
        """A chaser fixed in space exchanges momentum with the world."""
        return bool(self.fixed)

    def observables(self) -> list:
        from netsim.observe import Observable, PerSample

        now = PerSample(lambda engine: self.state())
        return [
            Observable(
                "pose",
                "m, 1",
                lambda e: np.concatenate(now(e)[:2]),
                shape=(7,),
                encoding="pose",
                doc="centre of mass and attitude [x y z qw qx qy qz]",
            ),
            Observable("velocity_m_s", "m/s", lambda e: now(e)[2], shape=(3,)),
            Observable("angular_velocity_rad_s", "rad/s", lambda e: now(e)[3], shape=(3,), doc="world frame"),
        ]

    def topology(self) -> dict:
        return {"chaser_mass_kg": self.dry_mass, "chaser_side_m": self.cfg.side}
