"""Net contacts in the reference engine: every node against a fixed cylinder (with friction) and,
optionally, node against node (frictionless), with the laws of docs/models/contact.md#normal-force.

Like the thread law (netsim.reference.engine), contact is integrated as a *switched system*: a
:class:`ContactMode` is frozen during a solver step, so that the right-hand side is smooth there,
and the instants where the physical law changes the mode are located by the engine from the
switching functions of :meth:`NetContacts.switching` (a sign change to the "post" side of
:meth:`NetContacts.expected`). At such an instant :meth:`NetContacts.decide` applies the law:

- contact onset (penetration delta rises through 0): the pair enters contact; its impact speed
  v0 = d delta/dt there is kept, and with it the hysteresis factor lambda(v0) of the
  Hunt-Crossley-family models for the whole impact; the bristle starts as docs/models/contact.md#normal-force says
  (sliding if |v_t| > v_d or if the trial force c_br |v_t| exceeds mu F_n, else sticking, s0 = 0);
- separation (delta falls through 0): the pair leaves contact (the linear model's pull, c_c d delta/dt
  < 0 near separation, acts up to that instant: it is not clipped);
- friction regime (|v_t| crosses v_d): mu changes between mu_s and mu_k and the stick test is redone;
- stick limit (sticking, mu F_n - |k_br s + c_br v_t| falls through 0): sliding starts,
  s = mu F_n / k_br v_hat_t;
- slip stop/reversal (sliding, v_t . d crosses 0, d the slip direction at the start of the slide, or
  |v_t| falls below 1e-3 v_d, just before the sliding force's direction becomes singular at v_t = 0):
  a slow slide sticks with the bristle still deflected against the old motion (so the force is
  continuous; if the load exceeds the stick limit the stick limit ends it again at once), a fast
  slide is re-aligned with the new slip direction.

Chatter. Near v_t = 0 with the load at the stick limit while F_n changes (a bouncing knot), the
stick/slip switch can flip without time advancing (Zeno behaviour of the discontinuous law): the
measured S4 runs met it on the linear model. A contact that flips 8 times within 1e-9 s each is
switched to a *regularised slow slip*, F_t = -mu_s F_n v_t / v_d (a stiff viscous ramp that reaches
the static limit at v_d), until its slip exceeds v_d or the contact ends; ``regularised`` counts
those switches and the engine reports it.

Node-target kinematics: the closest feature of the cylinder (netsim.contact.geometry) gives the
outward normal n and the distance d of the node centre; delta = r_i - d, d delta/dt = -v . n, the
tangential slip velocity v_t = v - (v . n) n. The normal force acts along +n on the node, friction
in the tangent plane (the bristle state s, 3 ODE states per node, is projected on it in the force;
it only integrates while sticking). Node-node: n = unit(x_j - x_i), delta = r_i + r_j - |x_j - x_i|.

Johnson micro-slip is the undamped bristle with k_br = k_t(delta) = 8 sqrt(R_eq delta) G*.
The friction law itself (the onset state, the force in a frozen mode, the stick test and limit, the
sliding deflection, Johnson's k_t) is netsim.laws.friction's, the code the friction verify cases
(netsim.verify.friction, F1/F2) integrate; this module adds the mode decisions above (slip stop,
creep, the re-stick just inside the limit, the chatter regularisation) and the 3-D tangent plane.
Extra ODE states: [W_contact, s (3 per node)] — the work of all contact forces on the nodes, so the
work-energy balance closes to the solver tolerance with contacts too.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING

import numpy as np

from netsim.contact.geometry import Cylinder
from netsim.contact.pairs import PairSet
from netsim.laws.contact import hysteresis_factor
from netsim.laws.friction import (
    BristleParams,
    bristle_initial_state,
    bristle_mode_force,
    bristle_slide_deflection,
    bristle_stick_margin,
    bristle_sticks,
    bristle_trial_force,
    johnson_tangential_stiffness,
    regime_coefficient,
)

if TYPE_CHECKING:  # pragma: no cover
    from netsim.reference.dynamics import NetDynamics

#: friction models of ``contact.friction``
FRICTION_MODELS = ("none", "bristle", "bristle_undamped", "johnson")
_STICK_MARGIN = 1.0 - 1e-9  # a re-stuck bristle starts just inside its limit (see module docstring)
_TINY = 1e-300
_STOP_FRACTION = 1e-3  # a slide whose slip speed falls below this fraction of v_d sticks
_CHATTER_WINDOW = 1e-9  # [s] stick/slip flips of one contact closer than this count as chatter...
_CHATTER_FLIPS = 8  # ...and this many in a row switch it to the regularised slow slip


@dataclass
class ContactMode:
    """Frozen contact state between switching instants (arrays copied on every decision)."""

    t_in: np.ndarray  # [N] node i touches the target
    t_v0: np.ndarray  # [N] impact speed at onset [m/s]
    t_lam: np.ndarray  # [N] hysteresis factor of the current impact [N s/m^2.5]
    stick: np.ndarray  # [N] bristle sticking
    fast: np.ndarray  # [N] |v_t| > v_d at the last decision (mu = mu_k)
    slip_dir: np.ndarray  # [N, 3] slip direction at the start of the slide
    creep: np.ndarray = field(default_factory=lambda: np.zeros(0, bool))  # [N] slide starting from rest
    ramp: np.ndarray = field(default_factory=lambda: np.zeros(0, bool))  # [N] regularised slow slip (chatter)
    flips: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))  # [N] quick stick/slip flips in a row
    last_flip_t: np.ndarray = field(default_factory=lambda: np.zeros(0))  # [N] time of the last flip [s]
    nn_in: np.ndarray = field(default_factory=lambda: np.zeros(0, bool))  # [P]
    nn_lam: np.ndarray = field(default_factory=lambda: np.zeros(0))  # [P]
    nn_active: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))  # indices of nn_in

    def copy(self) -> ContactMode:
        return replace(
            self,
            **{
                k: getattr(self, k).copy()
                for k in (
                    "t_in",
                    "t_v0",
                    "t_lam",
                    "stick",
                    "fast",
                    "slip_dir",
                    "creep",
                    "ramp",
                    "flips",
                    "last_flip_t",
                    "nn_in",
                    "nn_lam",
                    "nn_active",
                )
            },
        )


def _unit(a, fallback):
    n = np.linalg.norm(a, axis=-1, keepdims=True)
    return np.where(n > 0.0, a / np.where(n > 0.0, n, 1.0), fallback)


class NetContacts:
    """Contact forces, switching functions and mode decisions for the reference engine.

    Args:
        cylinder: the fixed target.
        target_pairs: every node against the target (netsim.contact.pairs.target_pairs).
        node_pairs: node-node pairs, or None.
        normal_model: a name of netsim.laws.contact.NORMAL_FORCE_MODELS.
        friction: one of FRICTION_MODELS.
        bristle_stiffness, bristle_damping: k_br [N/m], c_br [N s/m] (c_br is 0 for the undamped bristle
            and Johnson).
        stick_velocity: v_d [m/s].
    """

    def __init__(
        self,
        cylinder: Cylinder,
        target_pairs: PairSet,
        node_pairs: PairSet | None,
        normal_model: str,
        friction: str,
        bristle_stiffness: float,
        bristle_damping: float,
        stick_velocity: float,
    ):
        if friction not in FRICTION_MODELS:
            raise ValueError(f"unknown friction model {friction!r}; choose from {FRICTION_MODELS}")
        self.cyl = cylinder
        self.tp = target_pairs
        self.np_ = node_pairs if node_pairs is not None and node_pairs.size else None
        self.normal_model = normal_model
        self.linear = normal_model == "kelvin_voigt"
        self.friction = friction
        self.has_friction = friction != "none"
        self.johnson = friction == "johnson"
        self.k_br = float(bristle_stiffness)
        self.c_br = 0.0 if friction in ("bristle_undamped", "johnson") else float(bristle_damping)
        self.v_d = float(stick_velocity)
        n = target_pairs.size
        self.n_target = n
        self.n_extra = 1 + (3 * n if self.has_friction else 0)
        self.n_switch = n * (3 if self.has_friction else 1) + (self.np_.size if self.np_ is not None else 0)
        self.dyn: NetDynamics | None = None  # set by bind
        self.regularised = 0  # how many times a chattering contact was regularised

    # ------------------------------------------------------------------ binding to the state layout
    def bind(self, dyn) -> None:
        """Attach to a NetDynamics built with ``n_extra = self.n_extra``."""
        if dyn.n_extra != self.n_extra:
            raise ValueError("NetDynamics was built for another contact state size")
        self.dyn = dyn
        self.i_work = dyn.i_external_work + 1
        self.s_slice = slice(self.i_work + 1, self.i_work + 1 + 3 * self.n_target) if self.has_friction else None
        self.t_rows = dyn.node_row[self.tp.i]
        self.t_free = self.t_rows < dyn.n_free
        if self.np_ is not None:
            self.nn_ri = dyn.node_row[self.np_.i]
            self.nn_rj = dyn.node_row[self.np_.j]
        self.n_ext = dyn.n_free + dyn.fixed_nodes.size

    # ------------------------------------------------------------------ kinematics and laws
    def _target_kinematics(self, x, v):
        xt = x[..., self.t_rows, :]
        vt_full = v[..., self.t_rows, :]
        dist, n, _ = self.cyl.closest(xt)
        delta = self.tp.radius_sum - dist
        vn = np.einsum("...j,...j->...", vt_full, n)
        v_t = vt_full - vn[..., None] * n
        return delta, -vn, n, v_t

    def _normal(self, delta, ddot, in_contact, lam, pairs: PairSet, idx=slice(None)):
        """Normal force [N] in a frozen mode (0 out of contact; the linear law unclipped) of the pairs
        ``idx`` of ``pairs`` (all by default)."""
        if self.linear:
            f = pairs.k_lin[idx] * delta + pairs.c_lin[idx] * ddot
        else:
            dn = np.maximum(delta, 0.0) ** 1.5
            f = np.maximum(0.0, dn * (pairs.k_bar[idx] + lam * ddot))
        return np.where(in_contact, f, 0.0)

    def _bristle_k(self, delta):
        if self.johnson:
            return johnson_tangential_stiffness(self.tp.R_eq, delta, self.tp.G_star)
        return np.full(np.shape(delta), self.k_br)

    def _bristle(self, k) -> BristleParams:
        """The friction law's parameters of the target pairs, bristle stiffness k [N/m] ([..., N])."""
        return BristleParams(k_br=k, c_br=self.c_br, mu_s=self.tp.mu_s, mu_k=self.tp.mu_k, v_d=self.v_d)

    def _mu(self, fast):
        return regime_coefficient(fast, self.tp.mu_s, self.tp.mu_k)

    def _friction(self, s, v_t, n, F_n, delta, mode: ContactMode):
        """(friction force on the nodes [..., N, 3], s_dot [..., N, 3]) in a frozen mode."""
        direction = np.where(mode.creep[:, None], mode.slip_dir, _unit(v_t, mode.slip_dir))
        stick = mode.stick & mode.t_in
        f, s_dot = bristle_mode_force(
            s, v_t, F_n, stick, mode.fast, self._bristle(self._bristle_k(delta)), direction=direction
        )
        # a chattering contact's regularised slow slip replaces the sliding force
        f = np.where((mode.ramp & ~stick)[:, None], -(self.tp.mu_s * F_n / self.v_d)[..., None] * v_t, f)
        f = np.where(mode.t_in[:, None], f, 0.0)
        f = f - np.einsum("...j,...j->...", f, n)[..., None] * n  # in the tangent plane
        return f, s_dot

    # ------------------------------------------------------------------ right-hand side
    def add_rhs(self, y: np.ndarray, mode: ContactMode, out: np.ndarray) -> None:
        """Add the contact accelerations, the contact power and ds/dt to ``out`` = dy/dt (1-D y)."""
        d = self.dyn
        assert d is not None, "bind() first"
        x, v = d.node_states(y)
        F = np.zeros((self.n_ext, 3))
        if mode.t_in.any():
            delta, ddot, n, v_t = self._target_kinematics(x, v)
            F_n = self._normal(delta, ddot, mode.t_in, mode.t_lam, self.tp)
            f = F_n[:, None] * n
            if self.has_friction:
                s = y[self.s_slice].reshape(-1, 3)
                ft, s_dot = self._friction(s, v_t, n, F_n, delta, mode)
                f = f + ft
                out[self.s_slice] = s_dot.ravel()
            np.add.at(F, self.t_rows, f)
        elif self.has_friction:
            out[self.s_slice] = 0.0
        if mode.nn_active.size:
            a = mode.nn_active
            p = self.np_
            assert p is not None, "node-node pairs are active only where there are some"
            ri, rj = self.nn_ri[a], self.nn_rj[a]
            dx = x[rj] - x[ri]
            dist = np.linalg.norm(dx, axis=-1)
            e = dx / dist[:, None]
            delta = p.radius_sum[a] - dist
            ddot = -np.einsum("ij,ij->i", v[rj] - v[ri], e)
            F_n = self._normal(delta, ddot, True, mode.nn_lam[a], p, a)
            fij = F_n[:, None] * e
            np.add.at(F, rj, fij)
            np.add.at(F, ri, -fij)
        Ff = F[: d.n_free]
        out[d.n3 : 2 * d.n3] += (Ff / d.m_free[:, None]).ravel()
        out[self.i_work] = float(np.einsum("ij,ij->", Ff, v[: d.n_free]))

    # ------------------------------------------------------------------ switching
    def switching(self, y: np.ndarray, mode: ContactMode) -> np.ndarray:
        """[..., M] switching functions (see :meth:`expected`) for a state or a stack of states."""
        assert self.dyn is not None, "bind() first"
        x, v = self.dyn.node_states(y)
        delta, ddot, n, v_t = self._target_kinematics(x, v)
        parts = [delta]
        if self.has_friction:
            one = np.ones(delta.shape)
            F_n = self._normal(delta, ddot, mode.t_in, mode.t_lam, self.tp)
            s = y[..., self.s_slice].reshape(*y.shape[:-1], -1, 3)
            speed = np.linalg.norm(v_t, axis=-1)
            g_reg = np.where(mode.t_in, speed - np.where(mode.creep, 2.0 * _STOP_FRACTION * self.v_d, self.v_d), one)
            g_stick = bristle_stick_margin(s, v_t, F_n, self._mu(mode.fast), self._bristle(self._bristle_k(delta)))
            # the slide ends when the slip reverses or (nearly) stops: Coulomb friction brings |v_t| to 0 in
            # finite time, where the sliding force's direction is singular, so stop just before
            along = np.einsum("...j,...j->...", v_t, mode.slip_dir)
            g_slide = np.where(
                mode.creep, along + _STOP_FRACTION * self.v_d, np.minimum(along, speed - _STOP_FRACTION * self.v_d)
            )
            g_lim = np.where(mode.t_in & ~mode.ramp, np.where(mode.stick, g_stick, g_slide), one)
            parts += [g_reg, g_lim]
        if self.np_ is not None:
            dx = x[..., self.nn_rj, :] - x[..., self.nn_ri, :]
            parts.append(self.np_.radius_sum - np.linalg.norm(dx, axis=-1))
        return np.concatenate(parts, axis=-1)

    def expected(self, mode: ContactMode) -> np.ndarray:
        """[M] the sign each switching function keeps while the mode holds (True: > 0, False: < 0);
        a strict crossing to the other side ends the mode (a function at exactly 0 does not)."""
        parts = [mode.t_in]
        if self.has_friction:
            parts += [np.where(mode.t_in, mode.fast, True), np.ones(self.n_target, bool)]
        if self.np_ is not None:
            parts.append(mode.nn_in)
        return np.concatenate(parts)

    # ------------------------------------------------------------------ decisions
    def initial_mode(self, y: np.ndarray) -> tuple[ContactMode, np.ndarray]:
        n = self.n_target
        p = self.np_.size if self.np_ is not None else 0
        empty = ContactMode(
            t_in=np.zeros(n, bool),
            t_v0=np.zeros(n),
            t_lam=np.zeros(n),
            stick=np.zeros(n, bool),
            fast=np.zeros(n, bool),
            slip_dir=np.zeros((n, 3)),
            creep=np.zeros(n, bool),
            ramp=np.zeros(n, bool),
            flips=np.zeros(n, np.int64),
            last_flip_t=np.full(n, -np.inf),
            nn_in=np.zeros(p, bool),
            nn_lam=np.zeros(p),
            nn_active=np.zeros(0, np.int64),
        )
        return self.decide(y, empty, t=0.0, initial=True)

    def _lam(self, pairs: PairSet, idx, v0):
        if self.linear or idx.size == 0:
            return np.zeros(idx.size)
        alpha = pairs.alpha_c[idx]
        if self.normal_model == "zhang_sharf" and np.any(alpha * v0 >= 1.0):
            bad = int(np.argmax(alpha * v0 >= 1.0))
            raise ContactError(
                f"zhang_sharf: impact at {v0[bad]:.4g} m/s gives alpha_c v0 = "
                f"{alpha[bad] * v0[bad]:.3g} >= 1 (no restitution); lower alpha_c"
            )
        return np.asarray(hysteresis_factor(self.normal_model, pairs.k_bar[idx], alpha, v0), float).reshape(-1)

    def decide(
        self, y: np.ndarray, mode: ContactMode, t: float = 0.0, initial: bool = False
    ) -> tuple[ContactMode, np.ndarray]:
        """Apply the physical law at a mode boundary: (new mode, state with the bristles reset)."""
        new = mode.copy()
        y = y.copy()
        assert self.dyn is not None, "bind() first"
        x, v = self.dyn.node_states(y)
        delta, ddot, n, v_t = self._target_kinematics(x, v)
        G_old = None if initial else self.switching(y, mode)
        now_in = delta > 0.0
        onset = now_in & ~mode.t_in
        off = ~now_in & mode.t_in
        idx = np.flatnonzero(onset)
        v0 = np.maximum(ddot[idx], 0.0)
        new.t_in = now_in
        new.t_v0[idx] = v0
        new.t_lam[idx] = self._lam(self.tp, idx, v0)
        if self.has_friction:
            s = y[self.s_slice].reshape(-1, 3)
            F_n = self._normal(delta, ddot, new.t_in, new.t_lam, self.tp)
            k = np.maximum(self._bristle_k(delta), _TINY)
            speed = np.linalg.norm(v_t, axis=-1)
            vhat = _unit(v_t, mode.slip_dir)
            mu_k = self.tp.mu_k
            # onset: sliding if fast, or if the trial force exceeds the stick limit
            s0, _, stick0 = bristle_initial_state(v_t, F_n, self._bristle(k), direction=vhat)
            s[onset] = s0[onset]
            new.stick[onset] = stick0[onset]
            new.fast[onset] = (speed > self.v_d)[onset]
            new.slip_dir[onset] = vhat[onset]
            s[off] = 0.0
            new.stick[off] = False
            new.fast[off] = False
            new.creep[onset | off] = False
            new.ramp[onset | off] = False
            new.flips[onset | off] = 0
            if G_old is not None:
                cont = now_in & mode.t_in
                n_t = self.n_target
                g_reg, g_lim = G_old[n_t : 2 * n_t], G_old[2 * n_t : 3 * n_t]
                reg_x = cont & np.where(mode.fast, g_reg < 0.0, g_reg > 0.0)
                lim_x = cont & (g_lim < 0.0)
                ch = np.flatnonzero(reg_x | lim_x)
                for i in ch:  # few at a time; scalar logic reads plainly
                    if mode.ramp[i]:  # leaves the regularised slip only by speeding up past v_d
                        new.ramp[i], new.fast[i], new.stick[i], new.flips[i] = False, True, False, 0
                        s[i] = bristle_slide_deflection(mu_k[i], F_n[i], k[i], vhat[i])
                        new.slip_dir[i] = vhat[i]
                        continue
                    self._decide_friction(
                        i, s, v_t[i], speed[i], vhat[i], F_n[i], k[i], mode, new, bool(reg_x[i]), bool(lim_x[i])
                    )
                    if new.stick[i] != mode.stick[i]:
                        quick = t - mode.last_flip_t[i] < _CHATTER_WINDOW
                        new.flips[i] = mode.flips[i] + 1 if quick else 0
                        new.last_flip_t[i] = t
                        if new.flips[i] >= _CHATTER_FLIPS:
                            # Zeno chatter between sticking and slipping at v_t ~ 0 (the load at the stick
                            # limit while F_n changes): regularise this contact's slow slip
                            new.ramp[i], new.stick[i], new.creep[i], new.fast[i] = True, False, False, False
                            self.regularised += 1
            y[self.s_slice] = s.ravel()
        if self.np_ is not None:
            dx = x[self.nn_rj] - x[self.nn_ri]
            dist = np.linalg.norm(dx, axis=-1)
            d_nn = self.np_.radius_sum - dist
            now = d_nn > 0.0
            on = np.flatnonzero(now & ~mode.nn_in)
            if on.size:
                e = dx[on] / dist[on, None]
                v0n = np.maximum(-np.einsum("ij,ij->i", v[self.nn_rj[on]] - v[self.nn_ri[on]], e), 0.0)
                new.nn_lam[on] = self._lam(self.np_, on, v0n)
            new.nn_in = now
            new.nn_active = np.flatnonzero(now)
        return new, y

    def _decide_friction(self, i, s, v_t, speed, vhat, F_n, k, mode, new, reg_x, lim_x):
        mu_s, mu_k = self.tp.mu_s[i], self.tp.mu_k[i]
        p = BristleParams(k_br=k, c_br=self.c_br, mu_s=mu_s, mu_k=mu_k, v_d=self.v_d)
        stick_old, fast_old, creep_old = bool(mode.stick[i]), bool(mode.fast[i]), bool(mode.creep[i])
        v_stop = _STOP_FRACTION * self.v_d
        if creep_old:
            new.creep[i] = False
            if reg_x:  # the slip has picked up speed along the load: an ordinary slow slide
                s[i] = bristle_slide_deflection(mu_s, F_n, k, vhat)
                new.slip_dir[i] = vhat
            else:  # the node moves back against the load: it sticks
                s[i] = (_STICK_MARGIN * mu_s * F_n * mode.slip_dir[i] - self.c_br * v_t) / k
                new.stick[i] = True
            return
        fast = (not fast_old) if reg_x else fast_old
        mu = mu_k if fast else mu_s
        if stick_old:
            trial = bristle_trial_force(s[i], v_t, p)
            if lim_x or bristle_stick_margin(s[i], v_t, F_n, mu, p) < 0.0:
                # the stick limit is exceeded: slide along the slip; from (nearly) rest the slip starts
                # along the load (opposite the trial friction force), and the friction keeps that
                # direction until the slip speed exceeds 2 v_stop ("creep")
                creep = speed <= 2.0 * v_stop
                d = _unit(-trial, mode.slip_dir[i]) if creep else vhat
                s[i] = bristle_slide_deflection(mu, F_n, k, d)
                new.stick[i] = False
                new.slip_dir[i] = d
                new.creep[i] = creep
        else:
            mu_old = mu_k if fast_old else mu_s
            if lim_x and not fast:
                # a slow slide stops or reverses: stick, the bristle still deflected against the old motion,
                # its trial force -k s - c v_t just inside the stick limit
                s[i] = (_STICK_MARGIN * mu * F_n * vhat - self.c_br * v_t) / k
                new.stick[i] = True
            else:
                s_al = bristle_slide_deflection(mu_old, F_n, k, vhat)
                if bristle_sticks(s_al, v_t, F_n, mu, p) and not fast:
                    s[i] = s_al  # slowed below v_d with mu_k F_n < mu_s F_n: sticks
                    new.stick[i] = True
                else:
                    s[i] = bristle_slide_deflection(mu, F_n, k, vhat)
                    new.stick[i] = False
                    new.slip_dir[i] = vhat
        new.fast[i] = fast

    # ------------------------------------------------------------------ readout
    def readout(self, y: np.ndarray, mode: ContactMode) -> dict:
        """Current contact state: counts, per-node normal force and friction magnitude [N]."""
        assert self.dyn is not None, "bind() first"
        x, v = self.dyn.node_states(y)
        delta, ddot, n, v_t = self._target_kinematics(x, v)
        F_n = self._normal(delta, ddot, mode.t_in, mode.t_lam, self.tp)
        if self.has_friction:
            ft, _ = self._friction(y[self.s_slice].reshape(-1, 3), v_t, n, F_n, delta, mode)
            f_mag = np.linalg.norm(ft, axis=-1)
        else:
            f_mag = np.zeros(self.n_target)
        return {
            "target_contacts": int(mode.t_in.sum()),
            "node_contacts": int(mode.nn_in.sum()),
            "normal_force_N": F_n,
            "friction_force_N": f_mag,
            "contact_work_J": float(y[self.i_work]),
        }


class ContactError(ValueError):
    """A contact law cannot be applied (e.g. Zhang-Sharf beyond alpha_c v0 < 1)."""
