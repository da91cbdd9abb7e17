"""The winch as a slider actuator with a drum (docs/models/chaser_tether_winch.md#chaser), a component.

Design. The paid-out length L_t is a MuJoCo degree of freedom: a slide joint ``winch/drum`` in the
chaser, along the chaser's -z axis through the port. Its inertia, put on the joint as *armature*
(rotor inertia reflected through the drum radius, which carries no linear momentum: the drum spins,
it does not translate relative to the chaser; its reaction torque on the chaser is neglected, as for
any armature), depends on where the stored cable is (``spool``, formulas in netsim.tether.spool):

- ``static`` (the source's model): the cable lies still in the chaser; the armature is the drum's own
  I_w / r_w^2 = m_w / 2, and while paying out the line picks the cable up: a force -rho_l v^2 on the
  drum's dof (``qfrc_applied``, an internal force between the chaser and the slider, so momentum is
  untouched), whose work is booked (``pickup_work_J``). A bead then leaves at the line's speed and
  the chaser takes its recoil: over one segment the line has paid the bead's momentum.
- ``split``: the static spool's drum, without the pick-up force: a bead leaves at the line's speed as
  before, but the line has not paid for it; the kinetic energy it brings is the tether's booked release
  transfer (``release_energy_J``).
- ``drum``: the cable is wound on the turning drum; the armature is I(r) / r^2 of the drum with its
  windings, the radius r growing with the stored volume. The tether component moves a bead's mass
  between the drum and the bead when it leaves or returns (:meth:`WinchComponent.unwind`,
  :meth:`WinchComponent.wind`), keeping the drum's angular momentum.

The slider's body (``winch/spool``) carries a negligible mass. The stored cable's mass is part of
the chaser's body mass in both models.

The tether's *reel* tendon runs from a site on the slider, along the axis to the chaser's port, and
on to the last released bead (netsim.components.tether): its length is (D - L_t) + the paid-out
piece, so the line's tension pulls the slider towards the port, and the same tension acts on the
chaser at the port. The winch reaction on the chaser comes out of the constraint solver, and the
system's linear momentum stays exact.

The motor. Modes of the schedule (config ``winch``):

- ``free``: no motor; a dry-friction brake (``brake_force``, the joint's frictionloss, a constraint
  row): the drum pays out only while the line tension exceeds it.
- ``locked``, ``rate``, ``pd``: a velocity servo with a force limit. The servo tracks the integrated
  command, L_ref(t + h) = L_ref(t) + h v_cmd (MuJoCo's intvelocity semantics), through a joint
  equality L_t = L_ref: a constraint row, so the solver integrates it implicitly and it is stiff at
  1 ms without tuning a gain. ``locked`` is v_cmd = 0, ``rate`` the phase's rate, ``pd`` writes
  v_cmd = K_P e + K_D de/dt (locked while a tether tension exceeds ``tension_limit``). The row is a
  spring-damper of stiffness ``servo_stiffness``, critically damped on the drum's inertia, mapped by
  the tendon-limit law's backward-Euler derivation (netsim.laws.tendon_limit): a static load F offsets
  the drum by F / K_s, a ramp lags by C v / K_s, and the rate is tracked exactly. When the servo
  force exceeds ``motor_force_limit`` the motor slips: the equality lets go and the motor pushes its
  limit force (an actuator) towards the commanded speed; once the drum's speed reaches the command
  it takes hold again where the drum is. Against a load above the limit it never does: the drum
  pays out (or reels in) at the acceleration the net force gives it.

The motor's work, h f (v + v+)/2 per step, is logged (``motor_work_J``), so the energy books close:
the drum's kinetic energy is part of the system's (the armature is in the mass matrix).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, cast

import mujoco
import numpy as np

from netsim.components.chaser import CHASER, ChaserComponent
from netsim.components.rows import EQUALITY as _EQUALITY
from netsim.components.rows import row_force
from netsim.config import WinchConfig
from netsim.laws.tendon_limit import thread_solver_parameters
from netsim.lifecycle import Component, SceneParts
from netsim.scene.inertia import make_inertia_editable
from netsim.tether import spool as spool_law

if TYPE_CHECKING:  # pragma: no cover
    from netsim.components.closing import CordLine
    from netsim.components.cord import CordComponent
    from netsim.components.net import NetComponent
    from netsim.components.tether import TetherComponent

SPOOL, DRUM_JOINT, DRUM_SITE, SERVO, MOTOR = "winch/spool", "winch/drum", "winch/drum", "winch/servo", "winch/motor"
SPOOL_MASS_KG = 1e-6  # the slider body: negligible (the drum's inertia is the joint's armature)
DRUM_MARGIN_M = 0.5  # the slider's site never comes closer than this to the port (no degenerate tendon piece)


def drum_inertia(cfg: WinchConfig) -> float:
    """I_w / r_w^2 [kg] of a solid cylindrical drum (I_w = m_w r_w^2 / 2): its own inertia seen by the line."""
    return spool_law.static_spool_inertia(cfg.mass)


class WinchComponent(Component):
    """Args: cfg: the winch section; capacity: the largest paid-out length the drum allows [m];
    initial_length: L_t at t = 0 [m] (the line from the port to the stowed net); timestep h [s];
    min_length: the end stop of reel-in [m]. The line's end must not reach the port: a spatial tendon
    through coincident sites has no direction (its length has a kink at zero), and a net node winched
    onto the port chatters about it (measured on S3 D3: spurious strain energy of 4 E0)."""

    kind = "winch"
    applies_forces = True  # the pick-up force and the motor

    def __init__(
        self,
        cfg: WinchConfig,
        capacity: float,
        initial_length: float,
        timestep: float,
        min_length: float = 0.0,
        prefix: str = "",
        host_node: int | None = None,
    ):
        self.prefix = prefix  # MJCF names: "<prefix>winch/drum" etc., so that a scene can hold several
        # where the winch sits: the chaser (its port is the line's exit), or a net node's body (a corner
        # mass: the node's site is the exit); the slider runs along the host's -z through the exit
        self.host_node = host_node
        self.cfg = cfg
        self.phases = cfg.phases()
        self.law = cfg.law()  # the control law of modes rate and pd (a take-over replaces it: take_over)
        self.capacity = float(max(capacity, initial_length))
        self.initial_length = float(initial_length)
        self.min_length = float(min(min_length, initial_length))
        self.drum_offset = self.capacity + DRUM_MARGIN_M  # D: slider site -> port distance at L_t = 0
        self.h = timestep
        self.stored_cable_mass = 0.0  # kg, set by the tether component
        self.cable_linear_density = 0.0  # kg/m of the stored cable (set by the tether component)
        self.cable_area = 0.0  # m^2, its cross-section (the drum's windings)
        self.drum_radius = cfg.radius  # m, the radius the line leaves the drum at (spool 'drum')
        self.pickup_work = 0.0  # J since t = 0: the static spool's pick-up force on the line (<= 0)
        self._pickup_force = 0.0
        self.commanded_rate = float("nan")  # m/s (NaN while free spooling)
        self.motor_work = 0.0  # J since t = 0
        self.motor_force = 0.0  # N on the drum in the last step (> 0 pays out)
        self.slipping = False
        self._slip_sign = 0.0  # direction of the motor's limit force while slipping
        self.locked_by_tension = False
        self._phase_index = 0
        self._servo_on = False
        self._ref = 0.0
        self._err_prev: float | None = None
        self._v_before = 0.0

    def name(self, element: str) -> str:
        """The MJCF name of one of this winch's elements (SPOOL, DRUM_JOINT, DRUM_SITE, SERVO, MOTOR)."""
        return f"{self.prefix}{element}"

    # ------------------------------------------------------------------ build
    @property
    def exit_site(self) -> str:
        """The site where the line leaves the winch (the chaser's port, or the host node's site)."""
        from netsim.components.chaser import PORT
        from netsim.scene import names

        return PORT if self.host_node is None else names.node_site(self.host_node)

    def add_to_spec(self, spec: mujoco.MjSpec, parts: SceneParts) -> None:
        self.parts = parts
        if self.host_node is None:
            chaser = cast(ChaserComponent, parts.require("chaser", "the winch"))  # the kind "chaser" is this class
            host, exit_local = spec.body(CHASER), chaser.port_local
        else:
            from netsim.scene import names

            host, exit_local = spec.body(names.node_body(self.host_node)), np.zeros(3)
        body = host.add_body(name=self.name(SPOOL), pos=exit_local + np.array([0.0, 0.0, self.drum_offset]))
        body.add_joint(
            name=self.name(DRUM_JOINT),
            type=mujoco.mjtJoint.mjJNT_SLIDE,
            axis=[0.0, 0.0, -1.0],
            range=[self.min_length, self.capacity],
            limited=mujoco.mjtLimited.mjLIMITED_TRUE,
        )
        # compiled with the drum's inertia as the slider's mass, so that the compiler's invweight0 of
        # the dof and of the reel tendons are those of the drum; at bind the inertia moves to the
        # armature and the body keeps a negligible mass
        body.add_geom(
            type=mujoco.mjtGeom.mjGEOM_SPHERE,
            size=[0.01, 0, 0],
            mass=drum_inertia(self.cfg),
            contype=0,
            conaffinity=0,
            group=3,
        )
        body.add_site(name=self.name(DRUM_SITE))
        # the motor at its force limit while slipping (ctrl = force on the drum [N], > 0 pays out)
        spec.add_actuator(name=self.name(MOTOR), trntype=mujoco.mjtTrn.mjTRN_JOINT, target=self.name(DRUM_JOINT))
        # the servo: L_t = L_ref (eq_data[0]), a spring-damper (servo_stiffness, critically damped on the
        # drum's inertia) realised by the tendon-limit law's backward-Euler row (set at bind)
        spec.add_equality(
            name=self.name(SERVO),
            type=mujoco.mjtEq.mjEQ_JOINT,
            name1=self.name(DRUM_JOINT),
            active=False,
            data=np.zeros(12),
        )

    def bind(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        self.model, self.data = model, data
        j = model.joint(self.name(DRUM_JOINT)).id
        self.qadr, self.dadr = int(model.jnt_qposadr[j]), int(model.jnt_dofadr[j])
        self.eq = model.equality(self.name(SERVO)).id
        self.actuator = model.actuator(self.name(MOTOR)).id
        self.spool_body = model.body(self.name(SPOOL)).id
        self._drum_armature = drum_inertia(self.cfg)
        make_inertia_editable(model, [self.spool_body])  # the armature changes with the stored cable
        model.body_mass[self.spool_body] = SPOOL_MASS_KG
        self.set_stored_cable_mass(0.0)
        # the line it reels and watches: the bead tether, or the closing cords standing in for it
        # (the kinds "tether", "cord_line", "net" and "cord" are these classes: netsim.components)
        self.tether = cast(
            "TetherComponent | CordLine | None",
            (self.parts.get("tether", self.prefix) or self.parts.get("cord_line", self.prefix))
            if self.host_node is None
            else None,
        )
        self.net = cast("NetComponent | None", self.parts.get("net"))
        # the lines this winch reels (cords on its drum): their tensions feed the tension lock
        self.lines = cast(
            "list[CordComponent]",
            [c for c in self.parts.components if c.kind == "cord" and getattr(c, "winch", None) is self],
        )

    def initialize(self, engine) -> None:
        self.data.qpos[self.qadr] = self.initial_length
        self._ref = self.initial_length
        self._apply_free()

    # ------------------------------------------------------------------ state
    @property
    def length(self) -> float:
        """Paid-out length L_t [m] (the slider's position)."""
        return float(self.data.qpos[self.qadr])

    @property
    def speed(self) -> float:
        """dL_t/dt [m/s] (> 0 pays out)."""
        return float(self.data.qvel[self.dadr])

    def set_cable(self, linear_density: float, area: float, stored_mass: float) -> None:
        """The cable this winch stores: rho_l [kg/m], cross-section [m^2], and the mass stored at t = 0 [kg]."""
        self.cable_linear_density, self.cable_area = float(linear_density), float(area)
        self.set_stored_cable_mass(stored_mass)

    @property
    def _turning_drum(self) -> bool:
        """Cable wound on a turning drum (spool 'drum' holding a cable with mass), whose radius and
        inertia change as it winds; otherwise the line sees the drum's own, constant inertia."""
        return self.cfg.spool == "drum" and self.cable_linear_density > 0.0

    def _drum_state(self, stored_mass: float) -> tuple[float, float]:
        """(radius [m], inertia seen by the line I / r^2 [kg]) with ``stored_mass`` of cable stored."""
        cfg = self.cfg
        if not self._turning_drum:
            return cfg.radius, self._drum_armature
        volume = stored_mass / self.cable_linear_density * self.cable_area
        r = spool_law.drum_radius(cfg.radius, cfg.height, cfg.cable_packing, volume)
        return r, spool_law.drum_moment_of_inertia(cfg.mass, cfg.radius, stored_mass, r) / r**2

    def exit_speed(self, mass: float) -> float:
        """Speed [m/s] along the line, relative to the chaser, at which the next piece of ``mass`` [kg]
        leaves the store while paying out: the line's speed (static spool), or on a drum w r_m with
        r_m^2 = (r^2 + r'^2) / 2 the piece's own radius of gyration in the outer layer (r' the radius
        without it), so that a release moves exactly its share of the drum's spin energy."""
        v = max(self.speed, 0.0)
        if not self._turning_drum:
            return v
        r_after, _ = self._drum_state(self.stored_cable_mass - mass)
        return v * float(np.sqrt(0.5 * (self.drum_radius**2 + r_after**2))) / self.drum_radius

    def unwind(self, mass: float) -> None:
        """A piece of cable of ``mass`` [kg] has left the store (its bead now carries it). On a turning
        drum the rest keeps its angular velocity: the line speed omega r falls with the radius."""
        r_old = self.drum_radius
        self.set_stored_cable_mass(self.stored_cable_mass - mass)
        if self._turning_drum:
            self._set_drum_speed(float(self.data.qvel[self.dadr]) * self.drum_radius / r_old)

    def _set_drum_speed(self, v: float) -> None:
        """Set dL_t/dt [m/s] at an event. The slider's body has a (negligible) mass of its own: the chaser
        takes the change of its momentum, so the system's linear momentum stays exact."""
        d = self.data
        dv = v - float(d.qvel[self.dadr])
        d.qvel[self.dadr] = v
        chaser = cast("ChaserComponent | None", self.parts.get("chaser") if self.host_node is None else None)
        if chaser is None or chaser.fixed or dv == 0.0:
            return
        axis = -chaser.up()  # the slider runs along the chaser's -z
        total = chaser.mass + chaser.carried_mass()
        d.qvel[chaser.dadr : chaser.dadr + 3] -= self.model.body_mass[self.spool_body] * dv * axis / total

    def wind(self, mass: float, outward_speed: float) -> None:
        """A piece of ``mass`` [kg] at the port, moving along the line at ``outward_speed`` [m/s] relative to
        the chaser (< 0 while reeling in), is stored. Static: the store stops it (its momentum goes to the
        chaser, done by the tether). Drum: it is caught on the rim; the drum's angular momentum
        I w + m r u is kept (an inelastic catch)."""
        if not self._turning_drum:
            self.set_stored_cable_mass(self.stored_cable_mass + mass)
            return
        L_before = self._inertia * self.drum_radius * float(self.data.qvel[self.dadr])  # (I / r^2) r v = I w
        self.set_stored_cable_mass(self.stored_cable_mass + mass)
        r = self.drum_radius
        # the caught piece's angular momentum about the drum's axis, in the pay-out sense: m r u
        self._set_drum_speed((L_before + mass * r * outward_speed) / (self._inertia * r))

    def set_stored_cable_mass(self, mass: float) -> None:
        """The cable stored [kg]: on a turning drum it adds to the inertia seen by the line and grows the radius."""
        self.stored_cable_mass = max(mass, 0.0)
        self.drum_radius, inertia = self._drum_state(self.stored_cable_mass)
        self._inertia = inertia
        self.model.dof_armature[self.dadr] = inertia
        # the solver sizes the servo's and the drum limit's softness from invweight0 (compile-time):
        # keep it the drum's actual inverse inertia
        w = 1.0 / (inertia + SPOOL_MASS_KG)
        self.model.dof_invweight0[self.dadr] = w
        # the servo row: stiffness K_s, critical damping on the drum's inertia, backward Euler over a step
        K = self.cfg.servo_stiffness
        C = 2.0 * np.sqrt(K * inertia)
        solref, solimp = thread_solver_parameters("implicit", np.array([K]), np.array([C]), np.array([w]), self.h)
        self.model.eq_solref[self.eq] = solref[0]
        self.model.eq_solimp[self.eq] = solimp[0]

    # ------------------------------------------------------------------ per step
    def phase(self, t: float):
        while self._phase_index + 1 < len(self.phases) and t + 1e-12 >= self.phases[self._phase_index + 1].start:
            self._phase_index += 1
        return self.phases[self._phase_index]

    def take_over(self, mode: str, rate: float, law, later=()) -> None:
        """A new controller from now on (a resumed run's ``takeover.winch``): ``mode`` (at ``rate`` [m/s] in
        mode 'rate'), then the ``later`` WinchPhases at the run's times, with the control law ``law`` (a
        WinchLaw). A closing activation that has not fired yet would switch the winch to its closing law again."""
        from netsim.config import WinchPhase

        self.phases = (WinchPhase(start=0.0, mode=mode, rate=rate), *later)
        self._phase_index = 0
        self.law = law
        self._err_prev = None  # the PD's error rate starts afresh with its new quantity
        self.locked_by_tension = False

    def _apply_free(self) -> None:
        m, d = self.model, self.data
        d.eq_active[self.eq] = 0
        d.ctrl[self.actuator] = 0.0
        m.dof_frictionloss[self.dadr] = self.cfg.brake_force
        self._servo_on = False

    def before_step(self, engine) -> None:
        phase = self.phase(engine.time)
        d, cfg, law = self.data, self.cfg, self.law
        self._v_before = float(d.qvel[self.dadr])
        # the static spool's pick-up: the line brings the cable it takes from the store to its speed
        self._pickup_force = (
            spool_law.pickup_force(self.cable_linear_density, self._v_before)
            if cfg.spool == "static" and self.stored_cable_mass > 0.0
            else 0.0
        )
        if self._pickup_force:
            d.qfrc_applied[self.dadr] += self._pickup_force
        if phase.mode == "free":
            if self._servo_on or self.slipping:
                self.slipping = False
                self._apply_free()
            self.commanded_rate = float("nan")
            return
        if phase.mode == "locked":
            rate = 0.0
        elif phase.mode == "rate":
            rate = min(max(float(phase.rate), -law.max_rate), law.max_rate)
        else:  # pd on the measured quantity, with the tension lock
            err = self._measure() - law.pd_setpoint
            derr = 0.0 if self._err_prev is None else (err - self._err_prev) / self.h
            self._err_prev = err
            rate = min(max(law.pd_kp * err + law.pd_kd * derr, -law.max_rate), law.max_rate)  # per step: no numpy
            self.locked_by_tension = law.tension_limit is not None and self.max_line_tension() > law.tension_limit
            if self.locked_by_tension:
                rate = 0.0
            elif rate < 0.0 and law.tension_lock == "take_up" and law.tension_limit is not None and self.lines:
                # the relay's sliding mode: reel no further this step than brings a cord to the limit, so
                # the lock does not trip on an overshoot of the step's own making and release a step later
                take = min(c.take_up_to(law.tension_limit) for c in self.lines)
                rate = max(rate, -max(take, 0.0) / self.h)
        self.commanded_rate = rate
        if not self._servo_on and not self.slipping:  # take hold where the drum is
            self._ref = float(d.qpos[self.qadr])
            self.model.dof_frictionloss[self.dadr] = 0.0
            d.eq_active[self.eq] = 1
            self._servo_on = True
        if self.slipping:
            # the motor pushes its limit force towards the commanded speed; it takes hold again
            # where the drum is once the drum's speed reaches the command (the error changes sign)
            error = rate - float(d.qvel[self.dadr])
            if error == 0.0 or np.sign(error) != self._slip_sign:
                self.slipping = False
                self._ref = float(d.qpos[self.qadr])
                d.ctrl[self.actuator] = 0.0
                d.eq_active[self.eq] = 1
            else:
                d.ctrl[self.actuator] = self._slip_sign * cfg.motor_force_limit
                self._ref = float(d.qpos[self.qadr])
                return
        self._ref += rate * self.h  # the end-of-step reference: the row is set up for it
        self._ref = min(max(self._ref, self.min_length), self.capacity)
        self.model.eq_data[self.eq, 0] = self._ref

    def after_step(self, engine) -> None:
        d = self.data
        if self._servo_on and not self.slipping:
            # a joint equality's row has Jacobian +1 on its joint: the row force is the force on the drum
            f = row_force(d.efc_force, d.efc_type, d.efc_id, _EQUALITY, self.eq) if d.nefc else 0.0
            if abs(f) > self.cfg.motor_force_limit:
                self.slipping = True
                self._slip_sign = float(np.sign(f))
                d.eq_active[self.eq] = 0
                d.ctrl[self.actuator] = self._slip_sign * self.cfg.motor_force_limit
        else:
            f = float(d.ctrl[self.actuator]) if self.slipping else 0.0
        self.motor_force = f
        v_sum = self._v_before + float(d.qvel[self.dadr])
        self.motor_work += 0.5 * self.h * f * v_sum
        self.pickup_work += 0.5 * self.h * self._pickup_force * v_sum

    def max_line_tension(self) -> float:
        """The tension the lock watches [N]: the largest closing cord's on this drum if it reels any
        (docs/models/closing.md#cords-and-rings: "whenever any cord tension exceeds" the limit), else the tether's."""
        if self.lines:
            return max(c.tension() for c in self.lines)
        return self.tether.max_tension() if self.tether is not None else 0.0

    def _measure(self) -> float:
        if self.law.pd_quantity == "tether_tension":
            return self.tether.winch_tension() if self.tether is not None else 0.0
        if (
            self.law.pd_quantity == "cord_perimeter"
        ):  # docs/models/closing.md#cords-and-rings: the cords' length along the mouth
            return sum(c.perimeter_length() for c in self.lines) / len(self.lines) if self.lines else 0.0
        chaser = cast("ChaserComponent | None", self.parts.get("chaser"))
        assert chaser is not None and self.net is not None, "pd_quantity 'net_distance' reads the chaser and the net"
        pos = self.net.positions()
        n = self.net.net.topology.n_net_nodes if self.net.net.topology is not None else pos.shape[0]
        return float(np.linalg.norm(pos[:n].mean(axis=0) - chaser.state()[0]))

    def observables(self) -> list:
        from netsim.observe import Role, scalar

        return [
            scalar("length_m", "m", lambda e: self.length, doc="line paid out"),
            scalar("speed_m_s", "m/s", lambda e: self.speed, doc="pay-out speed (< 0: reeling in)"),
            scalar("rate_cmd_m_s", "m/s", lambda e: self.commanded_rate, doc="commanded rate (NaN: free or braked)"),
            scalar("motor_force_N", "N", lambda e: self.motor_force),
            scalar("motor_work_J", "J", lambda e: self.motor_work, Role.SUPPLIED_WORK, "the motor's work since t = 0"),
            scalar("slipping", "1", lambda e: float(self.slipping), doc="1 while the slip lock is open"),
            scalar(
                "pickup_work_J",
                "J",
                lambda e: self.pickup_work,
                Role.LOSS_WORK,
                "the static spool's pick-up force's work on the line since t = 0 (<= 0)",
            ),
            scalar("drum_radius_m", "m", lambda e: self.drum_radius, doc="where the line leaves the drum"),
        ]

    def topology(self) -> dict:
        return {
            "winch_drum_inertia_kg": drum_inertia(self.cfg),
            "winch_capacity_m": self.capacity,
            "winch_spool": self.cfg.spool,
            # when the schedule first leaves its opening phase (t_w of D2-D5) [s]; None for one phase
            "winch_first_switch_s": self.phases[1].start if len(self.phases) > 1 else None,
        }
