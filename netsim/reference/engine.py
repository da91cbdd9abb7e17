"""Reference engine: an independent adaptive integrator of the LumpedNet equations (docs/models/net.md#thread-tension).

No MuJoCo anywhere here. It integrates, for every free node i,

    m_i a_i = sum_k (+/-) T_k e_k + m_i g,   T_k = k_k (l_k - l_k0) + c_k v_rk  if l_k > l_k0 and T_k > 0, else 0,

with a scipy ``OdeSolver`` (DOP853 by default) stepped one accepted step at a time, plus two extra
ODE states for the work of the thread tensions (``-sum_k T_k v_rk``) and of gravity, so the
work-energy balance closes to the solver tolerance. ``timestep`` is only the hook / sampling
interval: the integrator chooses its own steps in between.

Switching (why the law is integrated in "modes"). The tension law is not smooth: when a slack thread
becomes taut (l crosses l0 with v_r > 0) the force *jumps* from 0 to c v_r, and it has a kink when T
crosses 0 on a stretched thread. An adaptive RK step over such a point sees a discontinuous
derivative: the step-size controller shrinks the step until h * jump ~ tol, and at rtol = 1e-9 with
jumps of ~4e4 m/s^2 on a 6.5 g knot that needs h ~ 1e-14 s. Measured on S1 (configs/deploy_5m.yaml):
one plain solve_ivp(DOP853) over 6 s on the physical law stalls at t ~ 1 s with "Required step
size is less than spacing between numbers" (numbers below). So this engine does event handling of a
switched system:

1. The set of tension-carrying threads (the *mode*) is frozen during a step; in a frozen mode the
   right-hand side is smooth, so the RK error estimate and dense output are valid over the step.
2. After each accepted step, each thread's switching function
   ``g_k = k_k (l_k - l_k0) + min(0, c_k v_rk)`` (continuous; the law makes the thread carry tension
   iff g_k > 0) is checked at the step end, and at interior points (the solver's dense output where
   it is free, i.e. for RK45/RK23/Radau/BDF/LSODA; a cubic Hermite interpolant of the positions
   from the end states for DOP853, whose dense output costs 3 extra RHS evaluations, computed only
   when a sign change is suspected) so that a thread that goes taut and slack inside one step is not
   missed.
3. A sign change against the mode is located with the dense output by a vectorised Illinois
   (regula falsi) search to a few ulp of t, the state is taken from the dense output at the first
   switching instant, the mode is recomputed from the signs of g there, and the solver is restarted
   at that instant (first step = the step size it was using).

Measured on S1, 0-1.5 s, rtol 1e-9 (positions compared with an independent Radau run with events):
with events DOP853 needs 85.8k RHS evaluations and agrees to 1.1e-8 m; without (``events=False``,
solver restarted every 0.01 s) 102k evaluations (+19 %) and 4.7e-8 m; one uninterrupted solve_ivp
over 6 s without events stalls at t ~ 1 s ("Required step size is less than spacing between
numbers"). Event handling is therefore on by default.

Solver choice (measured on S1 at rtol 1e-9): the threads are stiff (k ~ 2.2e5-6.2e5 N/m,
c ~ 120-350 N s/m, knots of ~6.5-8.7 g; in the fully taut net the Jacobian has real eigenvalues down
to ~ -6e4 1/s and no oscillatory mode), so DOP853 is stability-limited to steps of ~1.6e-5-3e-5 s
while the net is taut, independent of rtol (same step count at 1e-7 and 1e-9). The implicit
methods, with the analytic sparse Jacobian (:meth:`NetDynamics.jacobian`), do not do better here:
on a 0.05 s window of the taut net DOP853 took 0.44 s wall (1725 steps, 20.8k evaluations), Radau
9.6 s (3038 steps, 15.9k LU factorisations; its Newton iterations keep failing and shrinking the
step), BDF 4.7 s (and 2.5e-10 m less accurate); on 0-1.5 s Radau 3.8 s vs DOP853 4.1 s, LSODA
(dense Jacobian) 31 s, BDF 6.3 s, RK45 5.3 s; the full 6 s with Radau did not finish in 5 min where
DOP853 took ~90-120 s. Default: DOP853. Its cost is ~12 RHS evaluations of ~20-30 us per ~2e-5 s
step: S1 (6 s) ~2.8e6 evaluations, S1c more; see `python tools/bench.py --case reference`.

Compiled stepper (default for DOP853 without contacts): netsim.reference.kernels runs the same DOP853
steps in numba and locates thread switches on the step's exact dense output there; only the
mode decision and the restart come back to Python. Measured side by side: BENCHMARKS.md.

Contacts (``contacts=``, netsim.reference.contacts): their switching functions (onset, separation,
friction regime, stick limit, slip stop) join the threads' in the same location machinery; at a
located instant the contact model decides the new mode and may reset its bristle states. Contacts run
on scipy's stepper.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from netsim.lifecycle import Component
from netsim.metrics.energy import kinetic_energy, linear_momentum
from netsim.net.model import LumpedNet
from netsim.reference import kernels
from netsim.reference.dynamics import NetDynamics
from netsim.reference.parts import ReferenceContacts, ReferenceNet
from netsim.reference.stepper import _DENSE_THETA, _HERMITE_THETA, _METHODS, _initial_step, _StepDense


class ReferenceEngine:
    """Adaptive-step reference integrator implementing netsim.sim.protocol.Engine.

    Args:
        net: the lumped net (initial state included).
        timestep: hook / sampling interval [s]; ``advance(n)`` advances ``n * timestep``.
        rtol, atol: solver tolerances (atol in m, m/s and J: all states share it).
        method: a scipy.integrate OdeSolver name: DOP853, RK45, RK23, Radau, BDF or LSODA.
        gravity: [3] gravitational acceleration [m/s^2].
        events: locate thread switching instants and restart there (True; see the module
            docstring). False integrates the physical law directly (for the comparison only).
        max_step: largest solver step [s].
        contacts: a netsim.reference.contacts.NetContacts, or None.
        compiled: run DOP853 in the compiled stepper (netsim.reference.kernels) where it applies
            (DOP853, events on, no contacts): the same steps as scipy's, ~20-50x faster.
    """

    name = "reference"

    def __init__(
        self,
        net: LumpedNet,
        timestep: float,
        rtol: float = 1e-9,
        atol: float = 1e-12,
        method: str = "DOP853",
        gravity=(0.0, 0.0, 0.0),
        events: bool = True,
        max_step: float = np.inf,
        contacts=None,
        compiled: bool = True,
    ):
        if method not in _METHODS:
            raise ValueError(f"unknown method {method!r}; choose one of {sorted(_METHODS)}")
        if not timestep > 0:
            raise ValueError(f"timestep must be > 0, got {timestep!r}")
        if contacts is not None and not events:
            raise ValueError("contacts need event handling (events=True): the impact speed is taken at onset")
        if contacts is not None and method in ("Radau", "BDF", "LSODA"):
            raise ValueError(f"contacts: method {method} needs a Jacobian with contact terms; use DOP853, RK45 or RK23")
        self.net = net
        self._gravity = np.asarray(gravity, float)
        self.n_nodes = net.n_nodes
        self.n_threads = net.n_threads
        self.method = method
        self.rtol, self.atol = float(rtol), float(atol)
        self.max_step = float(max_step)
        self.events = bool(events)
        self._h = float(timestep)
        self.contacts = contacts
        self.compiled = bool(compiled) and method == "DOP853" and self.events and contacts is None
        self.dyn = dyn = NetDynamics(net, gravity, n_extra=contacts.n_extra if contacts is not None else 0)
        self._n_threads_switch = net.n_threads
        self._t = 0.0
        self._y = dyn.pack(net.positions, net.velocities)
        self._cmode = None
        if contacts is not None:
            contacts.bind(dyn)
            self._cmode, self._y = contacts.initial_mode(self._y)
        g, ten = dyn.switching_and_tensions(self._y)
        self._mode = g > 0.0
        self._tension = ten
        self.peak_tension = float(ten.max(initial=0.0))
        self.steps = 0
        self._problem: str | None = None
        self._first_step: float | None = None
        # statistics
        self.accepted_steps = 0
        self.switch_events = 0
        self.restarts = 0
        self._stalls = 0

    # ------------------------------------------------------------------ Runner interface
    @property
    def time(self) -> float:
        return self._t

    @property
    def timestep(self) -> float:
        return self._h

    @property
    def thread_work(self) -> float:
        """Work of the constraint forces on the nodes since t = 0 [J]: the thread tensions and, with a
        target, the contact forces (as the MuJoCo engine's, which sums every constraint row)."""
        w = float(self._y[self.dyn.i_thread_work])
        return w + self.contact_work if self.contacts is not None else w

    @property
    def external_work(self) -> float:
        """Work of gravity on the nodes since t = 0 [J]."""
        return float(self._y[self.dyn.i_external_work])

    @property
    def residual_work(self) -> float:
        """0 [J]: the reference engine integrates the forces themselves; it has no constraint solver to leave a
        residual."""
        return 0.0

    @property
    def contact_work(self) -> float:
        """Work of the contact forces on the nodes since t = 0 [J] (0 without contacts)."""
        return float(self._y[self.contacts.i_work]) if self.contacts is not None else 0.0

    def contact_state(self) -> dict | None:
        """Contact counts and per-node normal/friction force magnitudes [N] now, or None."""
        return self.contacts.readout(self._y, self._cmode) if self.contacts is not None else None

    def publishers(self) -> list:
        """The net (and the cylinder target's contacts), then the system's books (netsim.observe.system)."""
        from netsim.observe.system import SystemBooks

        out: list[Component] = [ReferenceNet(self)]
        if self.contacts is not None:
            out.append(ReferenceContacts(self))
        return out + [SystemBooks(self, anchored=self.contacts is not None or bool(self.net.fixed.any()))]

    def system_kinetic_energy(self) -> float:
        """The nodes' kinetic energy [J] (the nodes are the whole system)."""
        free = ~self.net.fixed
        return float(kinetic_energy(self.net.masses[free], self.velocities()[free]))

    def system_momentum(self) -> np.ndarray:
        free = ~self.net.fixed
        return linear_momentum(self.net.masses[free], self.velocities()[free])

    def system_books(self) -> tuple[float, np.ndarray, float]:
        """(kinetic energy [J], momentum [3] [N s], gravity's potential [J]) of the nodes now."""
        free = ~self.net.fixed
        m, v = self.net.masses[free], self.velocities()[free]
        return (
            float(kinetic_energy(m, v)),
            linear_momentum(m, v),
            -float(m @ (self.positions()[free] @ self._gravity)),
        )

    def diagnostics(self) -> dict:
        out = {
            "mujoco_warnings": 0,
            "reference_accepted_steps": self.accepted_steps,
            "reference_switch_events": self.switch_events,
        }
        if self.contacts is not None:
            # contacts whose Zeno stick/slip chatter was regularised (netsim.reference.contacts)
            out["friction_regularised"] = self.contacts.regularised
        return out

    @property
    def rhs_evaluations(self) -> int:
        return self.dyn.evaluations

    def advance(self, n_steps: int, controllers: Sequence = ()) -> None:
        """Advance ``n_steps * timestep``, calling the controllers' hooks around each timestep."""
        if self._problem:
            return
        if controllers:
            for _ in range(n_steps):
                for c in controllers:
                    c.before_step(self)
                if not self._integrate_to((self.steps + 1) * self._h):
                    return
                self.steps += 1
                for c in controllers:
                    c.after_step(self)
        else:
            if self._integrate_to((self.steps + n_steps) * self._h):
                self.steps += n_steps

    def positions(self) -> np.ndarray:
        """[N, 3] node positions [m] (a new array)."""
        return self.dyn.positions(self._y)

    def velocities(self) -> np.ndarray:
        """[N, 3] node velocities [m/s] (a new array)."""
        return self.dyn.velocities(self._y)

    def tensions(self) -> np.ndarray:
        """[K] thread tensions at the current state [N] (0 for slack threads; a new array)."""
        return self._tension.copy()

    def take_peak_tension(self) -> float:
        """Largest thread tension since the last call [N] (checked at every accepted solver step and
        every switching instant); resets the tracker."""
        peak, self.peak_tension = self.peak_tension, 0.0
        return peak

    def problems(self) -> str | None:
        return self._problem

    def warning_count(self) -> int:
        return 0

    # ------------------------------------------------------------------ integration
    def _rhs_fn(self, mode, cmode):
        dyn, con = self.dyn, self.contacts
        if con is None:
            return lambda t, y: dyn.rhs(y, mode)

        def f(t, y):
            out = dyn.rhs(y, mode)
            con.add_rhs(y, cmode, out)
            return out

        return f

    def _switching(self, Y, cmode):
        """[..., M] all switching functions: the threads', then the contacts'."""
        G = self.dyn.switching(Y)
        if self.contacts is None:
            return G
        return np.concatenate((G, self.contacts.switching(Y, cmode)), axis=-1)

    def _post(self, G, mode, cmode):
        """[..., M] True where a switching function is on the far side of the current mode."""
        K = self._n_threads_switch
        if self.contacts is None:
            return (G > 0.0) != mode
        exp = self.contacts.expected(cmode)
        Gc = G[..., K:]
        return np.concatenate(((G[..., :K] > 0.0) != mode, np.where(exp, Gc < 0.0, Gc > 0.0)), axis=-1)

    def _new_solver(self, t_bound: float):
        mode = self._mode.copy() if self.events else None
        cmode = self._cmode
        kw: dict[str, Any] = dict(rtol=self.rtol, atol=self.atol, max_step=self.max_step)
        if self._first_step is not None:
            kw["first_step"] = min(self._first_step, t_bound - self._t)
        if self.method in ("Radau", "BDF"):
            m = mode if mode is not None else None
            kw["jac"] = (
                (lambda t, y: self.dyn.jacobian(y, m))
                if m is not None
                else (lambda t, y: self.dyn.jacobian(y, self.dyn.active_set(y)))
            )
        elif self.method == "LSODA":
            m = mode
            kw["jac"] = lambda t, y: self.dyn.jacobian(y, m if m is not None else self.dyn.active_set(y)).toarray()
        self.restarts += 1
        return _METHODS[self.method](self._rhs_fn(mode, cmode), self._t, self._y.copy(), t_bound, **kw), mode

    def _integrate_to(self, t_end: float) -> bool:
        """Integrate from the current state to ``t_end``; False (and a problem set) on failure."""
        if t_end <= self._t:
            return True
        if self.compiled:
            return self._integrate_to_compiled(t_end)
        solver, mode = self._new_solver(t_end)
        while True:
            t0, y0 = solver.t, solver.y
            message = solver.step()
            if solver.status == "failed":
                self._problem = f"reference {self.method} failed at t = {solver.t:.9g} s: {message}"
                return False
            self.accepted_steps += 1
            t1, y1 = solver.t, solver.y
            h_next = getattr(solver, "h_abs", None) or solver.step_size
            if mode is not None:
                g1 = self._switching(y1, self._cmode)
                event = self._locate_switch(solver, mode, t0, y0, t1, y1, g1)
                if event is not None:
                    t_s, y_s = event
                    self.switch_events += 1
                    if not self._accept(t_s, y_s, switched=True):
                        return False
                    self._first_step = h_next
                    if t_end - t_s <= 4.0 * np.spacing(t_end):
                        self._t = t_end  # the switch is at the interval end
                        return True
                    solver, mode = self._new_solver(t_end)
                    continue
            if not self._accept(t1, y1, switched=False):
                return False
            if not np.all(np.isfinite(y1)):
                self._problem = f"reference {self.method}: non-finite state at t = {t1:.9g} s"
                return False
            if solver.status == "finished":
                self._t = t_end
                self._first_step = h_next
                return True

    def _compiled_args(self):
        d = self.dyn
        if getattr(self, "_kargs", None) is None:
            self._kargs = (
                d.n_free,
                d.ri,
                d.rj,
                d.k,
                d.k_l0,
                d.c,
                d.L0,
                1.0 / d.m_free,
                d.gravity,
                d.m_free,
                np.ascontiguousarray(d.x_fixed.reshape(-1, 3)),
                d.i_thread_work,
                d.i_external_work,
            )
            n = d.n_state
            self._K = np.empty((kernels.N_STAGES + 1, n))
            self._g = np.empty(d.ri.size)
            self._y_old = np.empty(n)
            self._all_idx = np.arange(n)
            self._g_accept = np.empty(d.ri.size)
        return self._kargs

    def _rhs_compiled(self, y: np.ndarray, mode) -> np.ndarray:
        out = np.empty_like(y)
        a = self._compiled_args()
        kernels.thread_rhs(y, out, a[0], a[1], a[2], a[3], a[4], a[5], a[6], mode, False, *a[7:])
        return out

    def _integrate_to_compiled(self, t_end: float) -> bool:
        """As :meth:`_integrate_to`, with the compiled DOP853 stepper (netsim.reference.kernels): it runs
        steps until t_end or a step that may contain a switch; that one is located here from scipy's
        DOP853 dense output of the step."""
        args = self._compiled_args()
        K, g, y_old = self._K, self._g, self._y_old
        mode = self._mode.copy()
        y = self._y.copy()
        f = self._rhs_compiled(y, mode)
        h_abs = self._first_step or _initial_step(self._rhs_compiled, self._t, y, f, mode, self.rtol, self.atol)
        t = self._t
        while True:
            code, t, h_abs, t_old, steps = kernels.dop853_run(
                t, y, f, t_end, h_abs, self.rtol, self.atol, self.max_step, 100000, mode, *args, K, g, y_old
            )
            self.accepted_steps += steps
            self.dyn.evaluations += 12 * steps
            if code == kernels.TOO_SMALL:
                self._problem = f"reference DOP853 failed at t = {t:.9g} s: required step size is too small"
                return False
            if code == kernels.SUSPECT:
                dense = _StepDense(self, t_old, y_old.copy(), t, y.copy(), K, mode)
                F = dense.coefficients()
                g0 = self.dyn.switching(dense.y0)
                t_s = kernels.locate_thread_switch(F, t_old, t, dense.y0, g0, g, mode, *args[:6], args[10])
                if t_s < np.inf:
                    if t_s >= t:
                        y_s = y.copy()
                    else:
                        y_s = np.empty_like(y)
                        kernels.dense_eval(F, t_old, t - t_old, dense.y0, t_s, self._all_idx, y_s)
                    self.switch_events += 1
                    self.restarts += 1
                    if not self._accept(t_s, y_s, switched=True):
                        return False
                    if t_end - t_s <= 4.0 * np.spacing(t_end):
                        self._t = t_end
                        self._first_step = h_abs
                        return True
                    t, y = self._t, self._y.copy()
                    mode = self._mode.copy()
                    f = self._rhs_compiled(y, mode)
                    continue
            if not np.all(np.isfinite(y)):
                self._problem = f"reference DOP853: non-finite state at t = {t:.9g} s"
                return False
            if code == kernels.REACHED_END or code == kernels.SUSPECT or code == kernels.MAX_STEPS:
                # a suspected step without a switch is a normal accepted step
                self._accept(t, y, switched=False)
                if code == kernels.REACHED_END:
                    self._t = t_end
                    self._first_step = h_abs
                    return True

    def _accept(self, t: float, y: np.ndarray, switched: bool) -> bool:
        """Take the state at t; at a switching instant re-decide the modes. False on a problem."""
        t_prev = self._t
        self._t = float(t)
        self._y = np.array(y, dtype=float)
        g, ten = self.dyn.switching_and_tensions(self._y)
        self._tension = ten
        peak = float(ten.max(initial=0.0))
        if peak > self.peak_tension:
            self.peak_tension = peak
        if self.compiled:
            # the mode from the compiled switching functions: the same rounding as the stepper's checks,
            # so that a located switch is seen on its far side (numpy's sums round differently)
            a = self._compiled_args()
            kernels.thread_switching(self._y, self._g_accept, a[0], a[1], a[2], a[3], a[4], a[5], a[10])
            self._mode = self._g_accept > 0.0
        elif self.events:
            self._mode = g > 0.0
        if switched and self.contacts is not None:
            from netsim.reference.contacts import ContactError

            try:
                self._cmode, self._y = self.contacts.decide(self._y, self._cmode, t=self._t)
            except ContactError as exc:
                self._problem = f"reference contact at t = {t:.9g} s: {exc}"
                return False
        if switched:
            # switches that keep coming without time advancing (a mode the law cannot leave)
            self._stalls = self._stalls + 1 if self._t - t_prev <= 1e-12 * max(1.0, abs(t)) else 0
            if self._stalls > 200:
                self._problem = (
                    f"reference: mode switching stalls at t = {t:.9g} s (200 switches without time advancing)"
                )
                return False
        return True

    def _locate_switch(self, solver, mode, t0, y0, t1, y1, g1):
        """First instant in (t0, t1] where a thread's switching function leaves its mode, as
        (t, y) from the dense output, or None."""
        dyn = self.dyn
        cm = self._cmode
        h = t1 - t0
        suspect = self._post(g1, mode, cm)
        free_dense = self.method != "DOP853"
        sol = None
        if free_dense:
            sol = solver.dense_output()
            ts = t0 + h * _DENSE_THETA
            Y = sol(ts).T  # [m, ny]
            G = self._switching(Y, cm)
            suspect |= self._post(G, mode, cm).any(axis=0)
        else:
            # cubic Hermite of the positions (and its derivative for the velocities)
            n3 = dyn.n3
            x0, v0, x1, v1 = y0[:n3], y0[n3 : 2 * n3], y1[:n3], y1[n3 : 2 * n3]
            th = _HERMITE_THETA[:, None]
            h00, h10, h01, h11, d00, d10, d01, d11 = kernels.hermite_weights(th, h)
            Yh = (1.0 - th) * y0 + th * y1  # works and contact states: linear
            Yh[:, :n3] = h00 * x0 + h10 * h * v0 + h01 * x1 + h11 * h * v1
            Yh[:, n3 : 2 * n3] = d00 * x0 + d10 * v0 + d01 * x1 + d11 * v1
            suspect |= self._post(self._switching(Yh, cm), mode, cm).any(axis=0)
        if not suspect.any():
            return None
        cand = np.flatnonzero(suspect)
        if sol is None:
            sol = solver.dense_output()
            ts = t0 + h * _DENSE_THETA
            Y = sol(ts).T
            G = self._switching(Y, cm)
        # samples: t0 (exact state), interior (dense output), t1 (exact state)
        tt = np.concatenate(([t0], ts, [t1]))
        GG_all = np.vstack((self._switching(y0, cm)[None], G, g1[None]))
        post = self._post(GG_all, mode, cm)[:, cand]
        GG = GG_all[:, cand]  # [m+2, nc]
        has = post.any(axis=0)
        if not has.any():
            return None
        cand, GG, post = cand[has], GG[:, has], post[:, has]
        first = post.argmax(axis=0)  # first sample index on the post side (>= 1)
        first = np.maximum(first, 1)
        cols = np.arange(cand.size)
        lo, hi = tt[first - 1], tt[first]
        glo, ghi = GG[first - 1, cols], GG[first, cols]
        # only the earliest brackets matter: drop candidates whose bracket starts after the first hi
        keep = lo < hi.min()
        cand, lo, hi, glo, ghi = cand[keep], lo[keep], hi[keep], glo[keep], ghi[keep]
        tol = 4.0 * np.spacing(max(abs(t1), h))
        side_lo = np.zeros(cand.size, dtype=int)
        side_hi = np.zeros(cand.size, dtype=int)
        for _ in range(200):
            open_ = (hi - lo) > tol
            if not open_.any():
                break
            denom = ghi - glo
            with np.errstate(divide="ignore", invalid="ignore"):
                tm = (lo * ghi - hi * glo) / denom
            mid = 0.5 * (lo + hi)
            bad = ~np.isfinite(tm) | (tm <= lo) | (tm >= hi)
            tm = np.where(bad, mid, tm)
            # guard against slow one-sided convergence: bisect every few stalls
            stall = (side_lo >= 3) | (side_hi >= 3)
            tm = np.where(stall, mid, tm)
            gm_all = self._switching(sol(tm).T, cm)  # [nc, M]
            is_post = self._post(gm_all, mode, cm)[np.arange(cand.size), cand]
            gm = gm_all[np.arange(cand.size), cand]
            upd_hi = open_ & is_post
            upd_lo = open_ & ~is_post
            # Illinois: halve the value at the endpoint that stays
            glo = np.where(upd_hi & (side_hi >= 1), 0.5 * glo, glo)
            ghi = np.where(upd_lo & (side_lo >= 1), 0.5 * ghi, ghi)
            hi = np.where(upd_hi, tm, hi)
            ghi = np.where(upd_hi, gm, ghi)
            lo = np.where(upd_lo, tm, lo)
            glo = np.where(upd_lo, gm, glo)
            side_hi = np.where(upd_hi, side_hi + 1, np.where(upd_lo, 0, side_hi))
            side_lo = np.where(upd_lo, side_lo + 1, np.where(upd_hi, 0, side_lo))
        t_s = float(hi.min())
        if t_s >= t1:
            return t1, y1
        return t_s, sol(t_s)
