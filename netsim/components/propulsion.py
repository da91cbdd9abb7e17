"""The chaser's thrusters and reaction wheels (``chaser.propulsion``), a component.

Thrusters. One pair per chaser axis (body frame), each of thrust ``max_thrust``, fired by pulse-width
modulation: at the start of every control period the mode's force command F is resolved on the body
axes and turned into an impulse per axis, F_a T_c; an impulse below the minimum impulse bit fires
nothing, a larger one fires the axis' thruster at full thrust for the whole steps that give it (at
least the bit, at most the period). So the chaser gets only what real thrusters give: full-thrust pulses
no shorter than the bit, a dead band around zero, and a force limit.

Modes (``schedule``): ``free`` (off), ``station_keeping`` (hold the position where the phase starts:
F = -m (w^2 e + 2 w e'), critically damped at ``station_frequency`` on the chaser's own mass), ``burn``
(``thrust`` along ``direction``, ramped up over ``ramp``). Phase times are the run's own (a run resumed
at 120 s with a burn at 150 s burns 30 s after the resume). In every mode but ``free`` the reaction
wheels hold the attitude the phase starts with: tau = -I (w_a^2 theta + 2 w_a omega), clipped to
``max_torque`` per axis. The wheels are not bodies: their torque acts on the chaser as an external
torque (the wheels' stored angular momentum is not modelled).

Books. The thrust and the wheel torque are external: the component declares the system anchored (no
momentum check) and books the work of both, h F.(v + v+)/2 per step, as supplied work. It logs the
delta-v (the thrusters' impulse over the chaser's mass), the total impulse and the propellant, impulse
/ (Isp g0).
"""

from __future__ import annotations

import mujoco
import numpy as np

from netsim.config import PropulsionConfig
from netsim.lifecycle import Component

G0_M_S2 = 9.80665  # standard gravity, the specific impulse's unit [m/s^2]


class PropulsionComponent(Component):
    """Args: cfg: the ``chaser.propulsion`` section; timestep h [s]."""

    kind = "propulsion"
    applies_forces = True
    anchored = True  # thrust is external: the system's momentum changes by its impulse

    def __init__(self, cfg: PropulsionConfig, timestep: float):
        self.cfg = cfg
        self.h = float(timestep)
        self.period_steps = int(round(cfg.control_period / self.h))
        if self.period_steps < 1 or abs(self.period_steps * self.h - cfg.control_period) > 1e-9 * cfg.control_period:
            raise ValueError(
                f"chaser.propulsion.control_period: {cfg.control_period:g} s is not a whole number of "
                f"{self.h:g} s steps"
            )
        self.phases = cfg.schedule
        self._phase_index = -1
        self._step = 0  # steps since t = 0
        self._on_steps = np.zeros(3, dtype=np.int64)  # steps each axis fires in this period
        self._sign = np.zeros(3)  # each axis' thrust direction in this period
        self.thrust_world = np.zeros(3)  # N in the last step
        self.thrust_mean = np.zeros(3)  # N, world: the mean over the last complete control period
        self._period_impulse = np.zeros(3)  # N s, world: summed over the current control period
        self.wheel_torque = np.zeros(3)  # N m (body frame) in the last step
        self.impulse = 0.0  # N s, the thrusters' total since t = 0
        self.delta_v = 0.0  # m/s, impulse / mass summed step by step
        self.thrust_work = 0.0  # J
        self.wheel_work = 0.0  # J
        self._hold_pos = np.zeros(3)
        self._hold_quat = np.array([1.0, 0.0, 0.0, 0.0])
        self._v_before = np.zeros(6)

    def add_to_spec(self, spec: mujoco.MjSpec, parts) -> None:
        self.parts = parts  # the chaser it flies

    def bind(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        self.model, self.data = model, data
        chaser = self.parts.get("chaser")
        if chaser is None or chaser.fixed:
            raise ValueError("chaser.propulsion: needs a free-flying chaser (chaser.fixed: false)")
        self.chaser = chaser
        self.dadr = chaser.dadr  # the chaser's free joint: force on its first three dofs, torque on the rest

    def join_at(self, engine) -> None:
        """Added on a resume: the schedule's times are the run's, so its clock starts at the checkpoint's."""
        self._step = int(round(engine.time / self.h))

    def _state(self):
        """The chaser's (position, quaternion, attitude matrix, velocity, body angular velocity) now."""
        pos, quat, v, omega = self.chaser.state()
        R = np.empty(9)
        mujoco.mju_quat2Mat(R, quat)
        return pos, quat, R.reshape(3, 3), v, omega

    def _mass(self) -> float:
        """What the thrusters move [kg]: the chaser with the cable on its drum and the bodies it carries."""
        return self.chaser.mass + self.chaser.carried_mass()

    def _enter(self, index: int) -> None:
        self._phase_index = index
        pos, quat, *_ = self._state()
        self._hold_pos, self._hold_quat = pos, quat

    def _command(self, phase, pos, v, t: float) -> np.ndarray:
        """The force command [N, world] of the mode."""
        m, cfg = self._mass(), self.cfg
        if phase.mode == "station_keeping":
            w = cfg.station_frequency
            return -m * (w * w * (pos - self._hold_pos) + 2.0 * w * v)
        if phase.mode == "burn":
            ramp = 1.0 if phase.ramp <= 0 else min(1.0, (t - phase.start) / phase.ramp)
            return phase.thrust * ramp * np.asarray(phase.direction, float)
        return np.zeros(3)

    def before_step(self, engine) -> None:
        d, cfg, h = self.data, self.cfg, self.h
        t = self._step * h
        index = self._phase_index
        while index + 1 < len(self.phases) and t + 1e-12 >= self.phases[index + 1].start:
            index += 1
        if index != self._phase_index:
            self._enter(index)
        phase = self.phases[index]
        pos, quat, R, v, omega = self._state()
        self._v_before[:3], self._v_before[3:] = v, omega
        k = self._step % self.period_steps
        if k == 0:  # a new control period: turn the command into pulses per body axis
            F_body = R.T @ self._command(phase, pos, v, t)
            impulse = np.abs(F_body) * cfg.control_period
            steps = np.minimum(np.round(impulse / (cfg.max_thrust * h)), self.period_steps).astype(np.int64)
            fires = impulse >= max(cfg.min_impulse_bit, 1e-300)
            # a pulse is never shorter than the bit (whole steps)
            bit_steps = int(np.ceil(cfg.min_impulse_bit / (cfg.max_thrust * h) - 1e-12))
            self._on_steps = np.where(fires, np.maximum(steps, bit_steps), 0)
            self._sign = np.sign(F_body)
        firing = (k < self._on_steps).astype(float)
        thrust_body = cfg.max_thrust * firing * self._sign
        self.thrust_world = R @ thrust_body
        d.qfrc_applied[self.dadr : self.dadr + 3] += self.thrust_world
        if phase.mode != "free":
            self.wheel_torque = self._attitude_torque(quat, omega)
            d.qfrc_applied[self.dadr + 3 : self.dadr + 6] += self.wheel_torque
        else:
            self.wheel_torque = np.zeros(3)

    def _attitude_torque(self, quat, omega) -> np.ndarray:
        """Reaction-wheel torque [N m, body frame] holding the phase's starting attitude."""
        err = np.empty(4)
        inv = np.array([self._hold_quat[0], *(-self._hold_quat[1:])])
        mujoco.mju_mulQuat(err, inv, quat)
        theta = 2.0 * np.sign(err[0] if err[0] != 0 else 1.0) * err[1:]  # small-angle rotation vector
        inertia = self.model.body_inertia[self.chaser.body]
        w = self.cfg.attitude_frequency
        tau = -inertia * (w * w * theta + 2.0 * w * omega)
        return np.clip(tau, -self.cfg.max_torque, self.cfg.max_torque)

    def after_step(self, engine) -> None:
        d, h = self.data, self.h
        v_after = d.qvel[self.dadr : self.dadr + 6]
        v_sum = self._v_before + v_after
        self.thrust_work += 0.5 * h * float(self.thrust_world @ v_sum[:3])
        self.wheel_work += 0.5 * h * float(self.wheel_torque @ v_sum[3:])
        self._period_impulse += self.thrust_world * h
        if (self._step + 1) % self.period_steps == 0:  # the period's last step: its mean thrust is known
            self.thrust_mean = self._period_impulse / self.cfg.control_period
            self._period_impulse = np.zeros(3)
        dI = float(np.linalg.norm(self.thrust_world)) * h
        self.impulse += dI
        self.delta_v += dI / self._mass()
        self._step += 1

    @property
    def propellant(self) -> float:
        """Propellant used since t = 0 [kg]: impulse / (Isp g0)."""
        return self.impulse / (self.cfg.isp * G0_M_S2)

    def observables(self) -> list:
        from netsim.observe import Observable, Role, scalar

        return [
            Observable(
                "thrust_N",
                "N",
                lambda e: self.thrust_world.copy(),
                shape=(3,),
                doc="the thrusters' force in the last step, scene frame",
            ),
            Observable(
                "thrust_mean_N",
                "N",
                lambda e: self.thrust_mean.copy(),
                shape=(3,),
                doc="the thrusters' mean force over the last complete control period, scene frame "
                "(the pulses' average: what a sample of thrust_N aliases)",
            ),
            Observable(
                "wheel_torque_Nm",
                "N m",
                lambda e: self.wheel_torque.copy(),
                shape=(3,),
                doc="the reaction wheels' torque in the last step, chaser frame",
            ),
            scalar("delta_v_m_s", "m/s", lambda e: self.delta_v, doc="the thrusters' impulse over the mass, summed"),
            scalar("impulse_Ns", "N s", lambda e: self.impulse, doc="the thrusters' total impulse"),
            scalar("propellant_kg", "kg", lambda e: self.propellant, doc="impulse / (Isp g0)"),
            scalar("thrust_work_J", "J", lambda e: self.thrust_work, Role.SUPPLIED_WORK),
            scalar("wheel_work_J", "J", lambda e: self.wheel_work, Role.SUPPLIED_WORK),
        ]

    def topology(self) -> dict:
        return {
            "max_thrust_N": self.cfg.max_thrust,
            "min_impulse_bit_Ns": self.cfg.min_impulse_bit,
            "isp_s": self.cfg.isp,
        }
