"""The MuJoCo engine: owns ``MjData`` for a compiled :class:`~netsim.scene.builder.Scene`, steps it, and
calls the components' per-step hooks. It imports no component: the scene's parts are duck-typed
(netsim.lifecycle), and the loop calls only the hooks a component implements.

Timing convention: after :meth:`MujocoEngine.advance`, ``time``, node positions and velocities are at
the end of the last step; thread tensions are the forces applied during that step (for the implicit
thread law these are the end-of-step tensions K x+ + C v+, see netsim.laws.tendon_limit).
"""

from __future__ import annotations

import copy
import os
from collections.abc import Sequence
from typing import TYPE_CHECKING, cast

import mujoco
import numpy as np

from netsim.jit import njit
from netsim.observe.system import SystemBooks
from netsim.scene.builder import Scene
from netsim.sim.protocol import Controller, EngineStopped

if TYPE_CHECKING:  # pragma: no cover
    from netsim.net.readout import NetReadout

#: the most worker threads a run gets by default: MuJoCo threads collision detection and the constraint
#: solve across islands; netsim solves without islands (netsim/scene/builder.py), so only the collision
#: splits, and more threads than this are expected to buy little (not yet benchmarked beyond 2: the skinned headline took
#: 106 s on 1 thread and 91 s on 2 on a 2-core machine)
THREADS_THAT_PAY = 2
#: set by a sweep's workers (netsim.sweep.run): the threads each of its runs gets, the cores divided
#: between the workers so that points do not oversubscribe the machine
THREADS_ENV = "NETSIM_THREADS"


def available_cores() -> int:
    """The cores this process may run on (its affinity where the OS tells it)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


def default_threads() -> int:
    """MuJoCo's worker threads for a run that does not set sim.threads: the sweep's share
    (``NETSIM_THREADS``), else the available cores up to THREADS_THAT_PAY."""
    env = os.environ.get(THREADS_ENV)
    if env:
        try:
            return max(1, int(env))
        except ValueError:
            pass
    return min(available_cores(), THREADS_THAT_PAY)


_FATAL_WARNINGS = (
    mujoco.mjtWarning.mjWARN_BADQACC,
    mujoco.mjtWarning.mjWARN_BADQPOS,
    mujoco.mjtWarning.mjWARN_BADQVEL,
    mujoco.mjtWarning.mjWARN_CNSTRFULL,
)


@njit(cache=True)
def step_work(qfrc_constraint, qfrc_smooth, dof_damping, v_before, v_after, track_external):
    """(sum of f_c (v + v+), sum of f_s (v + v+)) over the dofs for one step; times h/2 they are the
    work of the constraint and of the smooth forces. Semi-implicit Euler with a constant mass matrix
    has dKE = h F.(v + v+)/2 exactly, so these sums close the work-energy balance of the discrete
    trajectory. Euler integrates joint damping implicitly, so the damping force that acted is
    -D v+, not the -D v that qfrc_smooth holds: corrected here."""
    wc = 0.0
    we = 0.0
    for i in range(v_before.shape[0]):
        s = v_before[i] + v_after[i]
        wc += qfrc_constraint[i] * s
        if track_external:
            we += (qfrc_smooth[i] - dof_damping[i] * (v_after[i] - v_before[i])) * s
    return wc, we


class MujocoEngine:
    """Owns ``MjData`` for a :class:`Scene`; the runner owns the clock and calls :meth:`advance`."""

    name = "mujoco"
    #: a resumed run's own, not the checkpoint's (netsim.sim.checkpoint): the hook lists built from its components
    #: (an empty list is a value the checkpoint would carry: a run saved without the reach would resume without
    #: its mid-step hook) and the retries, set from resumable config keys
    kept_on_restore = ("max_retries", "_before", "_mid", "_retry", "_after", "threads")

    def __init__(self, scene: Scene):
        self.scene = scene
        self.model = m = scene.model
        self.data = d = mujoco.MjData(m)
        self.threads = scene.settings.threads or default_threads()
        if self.threads > 1:
            mujoco.mju_threadpool(d, self.threads)
        self.parts = scene.parts
        net_part = self.parts.get("net")
        if net_part is None:
            raise ValueError("a scene needs a net component")
        self.net_part = cast("NetReadout", net_part)  # the kind "net" reads out a LumpedNet (netsim.net.readout)
        self.n_nodes = scene.net.n_nodes
        self.n_threads = scene.net.n_threads
        self.thread_work = 0.0  # J, work of all constraint forces since t = 0 (threads, tether, winch servo, brake)
        self.external_work = 0.0  # J, work of the smooth forces (gravity, bending, motor at its limit) since t = 0
        self.tracks_external_work = False  # set per advance(): whether the smooth forces' work is booked
        # J since t = 0: the work of a primal solver's residual. cg and newton iterate on the accelerations a and
        # derive the constraint forces f from them, so M a - f_smooth - J'f is what the solve left unconverged:
        # a force that moved the bodies and that no component books. pgs iterates on f and sets a from it: its
        # residual is round-off, and it is not computed.
        self.residual_work = 0.0
        self.step_residual = np.zeros(m.nv)  # [N] per dof, the last step's: for a component that re-integrates dofs
        self.steps = 0
        # the model as compiled, before the components edit it: MuJoCo serialises a data with its model,
        # and refuses one whose run-time edits (netsim.scene.inertia) no longer match its sparsity
        self.compiled_model = copy.deepcopy(m)
        self._probe = mujoco.MjData(m)  # diagnostics at the current state, without touching ``data``
        self._probe_steps, self._probe_contacts = -1, False  # the state the probe holds (see _probe_state)
        for c in self.parts:
            c.bind(m, d)
        for c in self.parts:
            c.initialize(self)
        self._before = self.parts.with_hook("before_step")
        self._mid = [c.mid_step for c in self.parts if c.overrides("mid_step") and c.needs_mid_step]
        # components that check a step and may ask for it again (the predictive law's retry): the state to
        # take it again from is MuJoCo's integration state, saved before each step
        checked = [c for c in self.parts if c.overrides("missed_rows") and c.retries > 0]
        self._retry = [c.missed_rows for c in checked]
        self.max_retries = max((c.retries for c in checked), default=0)
        self.retried_steps = 0  # steps taken again since t = 0
        # the constraint solver's iterations a step (the largest over the islands; a step taken again counts
        # once, as taken): how hard the solve is, and how often it stopped at sim.solver_iterations unconverged
        self.solver_iterations_total = 0
        self.solver_steps = 0
        self.solver_iterations_max = 0
        self.solver_capped_steps = 0
        self._state_spec = mujoco.mjtState.mjSTATE_INTEGRATION
        self._saved_state = np.empty(mujoco.mj_stateSize(m, self._state_spec))
        self._after = self.parts.with_hook("after_step")
        # the smooth forces do work only with gravity, passive damping, actuators or a component's
        # applied forces: otherwise their sum is skipped (controllers may add forces: checked per advance)
        self._smooth_forces_act = (
            bool(np.any(m.opt.gravity))
            or bool(np.any(m.dof_damping))
            or m.nu > 0
            or any(c.applies_forces for c in self.parts)
        )
        self._books = SystemBooks(self, anchored=any(c.anchored for c in self.parts))
        self._qvel_prev = np.empty(m.nv)
        self._m_dv = np.empty(m.nv)
        mujoco.mj_forward(m, d)

    def after_restore(self) -> None:
        """After netsim.sim.checkpoint.restore: the probe's cached state belongs to the run that built it."""
        self._probe_steps, self._probe_contacts = -1, False

    @property
    def time(self) -> float:
        return float(self.data.time)

    @property
    def timestep(self) -> float:
        return float(self.model.opt.timestep)

    def component(self, kind: str):
        return self.parts.get(kind)

    def advance(self, n_steps: int, controllers: Sequence[Controller] = ()) -> None:
        """Take ``n_steps`` physics steps, calling the components' and controllers' hooks around each."""
        m, d = self.model, self.data
        half_h = 0.5 * m.opt.timestep
        prev, qvel = self._qvel_prev, d.qvel
        qfrc_constraint, qfrc_smooth, damping = d.qfrc_constraint, d.qfrc_smooth, m.dof_damping
        track_external = bool(controllers) or self._smooth_forces_act
        self.tracks_external_work = track_external  # a component correcting the books needs to know
        copyto, retry = np.copyto, self._retry
        get_state, set_state, saved, spec = mujoco.mj_getState, mujoco.mj_setState, self._saved_state, self._state_spec
        before = self._before + [c.before_step for c in controllers]
        after = self._after + [c.after_step for c in controllers]
        w_c = w_e = w_r = 0.0
        applied = d.qfrc_applied
        # checked per advance: a checkpoint restores its run's solver options
        primal = m.opt.solver != mujoco.mjtSolver.mjSOL_PGS
        residual, m_dv, inv_h = self.step_residual, self._m_dv, 1.0 / m.opt.timestep
        cap = m.opt.iterations
        for _ in range(n_steps):
            # qfrc_applied is rebuilt every step: each component adds its forces (several may act on one
            # body, e.g. two tethers on the chaser); user forces go through xfrc_applied
            applied[:] = 0.0
            for hook in before:
                hook(self)
            copyto(prev, qvel)
            try:
                if retry:
                    get_state(m, d, saved, spec)
                self._one_step()
                for _attempt in range(self.max_retries):
                    if not any([check(self) for check in retry]):  # every check runs: each offers its rows
                        break
                    set_state(m, d, saved, spec)
                    self._one_step()
                    self.retried_steps += 1
            except mujoco.FatalError as err:  # MuJoCo aborts a step whose stack outgrows the arena
                raise EngineStopped(self._fatal_message(err)) from None
            niter = int(d.solver_niter[: min(max(d.nisland, 1), mujoco.mjNISLAND)].max())
            self.solver_iterations_total += niter
            self.solver_steps += 1
            if niter > self.solver_iterations_max:
                self.solver_iterations_max = niter
            if niter >= cap:
                self.solver_capped_steps += 1
            a, b = step_work(qfrc_constraint, qfrc_smooth, damping, prev, qvel, track_external)
            w_c += a
            w_e += b
            if primal:
                # the force that acted, M (v+ - v) / h (qM is the step's: it is computed before the integration),
                # less the smooth force that acted (damping at v+, as step_work) and J'f
                dv = qvel - prev
                mujoco.mj_mulM(m, d, m_dv, dv)
                np.subtract(m_dv * inv_h - qfrc_smooth + damping * dv, qfrc_constraint, out=residual)
                w_r += float(residual @ (prev + qvel))
            for hook in after:
                hook(self)
        self.thread_work += half_h * w_c
        self.external_work += half_h * w_e
        self.residual_work += half_h * w_r
        self.steps += n_steps

    def _one_step(self) -> None:
        """One MuJoCo step; split where a component writes rows between the half-steps (``mid_step``)."""
        m, d = self.model, self.data
        if self._mid:
            mujoco.mj_step1(m, d)  # rows and references built: a component may write its rows' references
            for hook in self._mid:
                hook(self)
            mujoco.mj_step2(m, d)
        else:
            mujoco.mj_step(m, d)

    # ------------------------------------------------------------------ whole-system books
    def _probe_state(self) -> mujoco.MjData:
        """The probe data at the current state with kinematics and com-based velocities computed (the
        main data's derived fields describe the start of the last step); once per state (the step
        count, which changes every advance, and the state itself, which a component's initialize sets)."""
        m, p, d = self.model, self._probe, self.data
        if not (self._probe_steps == self.steps and np.array_equal(p.qpos, d.qpos) and np.array_equal(p.qvel, d.qvel)):
            p.qpos[:] = d.qpos
            p.qvel[:] = d.qvel
            mujoco.mj_kinematics(m, p)
            mujoco.mj_comPos(m, p)
            mujoco.mj_comVel(m, p)
            self._probe_steps, self._probe_contacts = self.steps, False
        return p

    def kinematics_now(self) -> mujoco.MjData:
        """The probe data with the kinematics of the current state (positions of bodies and sites now; the
        main data's describe the start of the last step). Read it, never write it."""
        return self._probe_state()

    def contacts_now(self) -> mujoco.MjData:
        """The probe data with the contacts of the current state (mj_collision at the positions now;
        the main data's contacts describe the start of the last step): the contacts' elastic energy
        belongs in the books with the kinetic energy of the same state."""
        p = self._probe_state()
        if not self._probe_contacts:
            mujoco.mj_flex(self.model, p)
            mujoco.mj_collision(self.model, p)
            self._probe_contacts = True
        return p

    def system_momentum(self) -> np.ndarray:
        """[3] linear momentum of every body in the model now [N s]: sum of m v_com over the bodies,
        with the run-time masses (cable on the drum belongs to the chaser)."""
        return self._momentum(self._probe_state())

    def system_kinetic_energy(self) -> float:
        """Kinetic energy of every body and the drum's armature, qvel^T M qvel / 2 [J], at the current state."""
        return self._kinetic_energy(self._probe_state())

    def system_books(self) -> tuple[float, np.ndarray, float]:
        """(kinetic energy [J], linear momentum [3] [N s], gravity's potential -sum_b m_b g . x_b [J]) of
        every body now, with the run-time masses, from one kinematics pass."""
        m = self.model
        p = self._probe_state()
        g = m.opt.gravity
        potential = -float(m.body_mass @ (p.xipos @ g)) if np.any(g) else 0.0
        return self._kinetic_energy(p), self._momentum(p), potential

    def _momentum(self, p: mujoco.MjData) -> np.ndarray:
        m = self.model
        root = p.subtree_com[m.body_rootid]
        v = p.cvel[:, 3:] + np.cross(p.cvel[:, :3], p.xipos - root)
        return m.body_mass @ v

    def _kinetic_energy(self, p: mujoco.MjData) -> float:
        m = self.model
        mujoco.mj_crb(m, p)
        out = np.empty(m.nv)
        mujoco.mj_mulM(m, p, out, p.qvel)
        return 0.5 * float(p.qvel @ out)

    # ------------------------------------------------------------------ readout
    def publishers(self) -> list:
        """The scene's components, then the whole system's books (netsim.observe.system.SystemBooks)."""
        return [*self.parts, self._books]

    def diagnostics(self) -> dict:
        out = {
            "mujoco_warnings": self.warning_count(),
            # over the steps since t = 0 (the counters travel in a checkpoint, as retried_steps does)
            "solver_iterations_mean": self.solver_iterations_total / max(self.solver_steps, 1),
            "solver_iterations_max": self.solver_iterations_max,
            "solver_capped_steps": self.solver_capped_steps,
        }
        if self._retry:  # the predictive law's retries (netsim.laws.tendon_limit, "Retry")
            out["retried_steps"] = self.retried_steps
        return out

    def positions(self) -> np.ndarray:
        """[N, 3] node positions [m] (a new array)."""
        return self.net_part.positions()

    def velocities(self) -> np.ndarray:
        """[N, 3] node velocities [m/s] (a new array)."""
        return self.net_part.velocities()

    def tensions(self) -> np.ndarray:
        """[K] thread tensions [N] applied in the last step (0 for slack threads)."""
        return self.net_part.tensions()

    def take_peak_tension(self) -> float:
        """Largest thread tension since the last call [N]; resets the tracker."""
        return self.net_part.take_peak_tension()

    def problems(self) -> str | None:
        """A description of any numerical failure MuJoCo flagged or a component reports, or None."""
        d = self.data
        for w in _FATAL_WARNINGS:
            info = d.warning[w]
            if info.number:
                if w == mujoco.mjtWarning.mjWARN_CNSTRFULL:  # a resource, not the physics: say which knob
                    return (
                        f"MuJoCo's arena is full (mjWARN_CNSTRFULL: the contacts and constraint rows of a step) at "
                        f"t = {d.time:.6g} s{self._arena_hint()}"
                    )
                return f"MuJoCo warning {mujoco.mjtWarning(w).name} (index {info.lastinfo}) at t = {d.time:.6g} s"
        for c in self.parts:
            problem = c.problems(self)
            if problem:
                return problem
        return None

    def _arena_hint(self) -> str:
        """The setting to change when MuJoCo's arena runs out, with its size now."""
        return f": raise sim.arena_memory_mb (now {self.model.narena / 2**20:.3g} MB)"

    def _fatal_message(self, err: Exception) -> str:
        first = str(err).strip().splitlines()[0]
        hint = self._arena_hint() if "out of memory" in first else ""
        return f"MuJoCo stopped the step at t = {self.data.time:.6g} s ({first}){hint}"

    def warning_count(self) -> int:
        return int(sum(w.number for w in self.data.warning))
