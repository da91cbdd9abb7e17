"""Tangential contact friction of docs/models/contact.md#normal-force, pure numpy (no MuJoCo).

SI units throughout: forces [N], velocities [m/s], bristle deflection ``s`` [m], stiffness [N/m],
damping [N s/m], moduli [Pa], lengths [m]. Tangent vectors have their components on the last axis
(2 for a plane, 3 for a contact tangent plane embedded in 3-D); leading axes index contacts and
broadcast against ``F_n`` (shape ``s.shape[:-1]``) and against array-valued parameters.
``F_n`` is the normal force as the caller's normal law gives it, used as given (not clipped at 0):
a law that pulls (the linear Kelvin-Voigt one near separation, F_n < 0) gives a negative stick
limit and a sliding force along +v_t; netsim.reference.contacts passes that force on as it is.

``v_t`` is the tangential velocity of the body (node) relative to the surface it touches; the
friction force returned acts on that body (the surface gets the opposite).

Models
------
* Coulomb limits: mu = mu_k if |v_t| > v_d else mu_s (:func:`friction_coefficient`); ideal sliding
  friction ``-mu_k F_n v_hat_t`` (:func:`coulomb_sliding_force`).
* Bristle (damped, or undamped with c_br = 0): a tangential spring-dashpot ``s`` between the body and
  an anchor on the surface, ``F_t = -k_br s - c_br s_dot``, with the corrected sticking/sliding switch
  of docs/models/contact.md#normal-force (:func:`bristle_law`):

  - trial (sticking) force ``F* = -k_br s - c_br v_t``; mu from |v_t| as above;
  - |F*| <= mu F_n: sticking, ``F_t = F*``, ``s_dot = v_t`` (the bristle integrates the slip velocity);
  - otherwise sliding: ``s = (mu F_n / k_br) v_hat_t``, ``s_dot = 0``, hence ``F_t = -mu F_n v_hat_t``:
    sliding friction lies exactly along -v_t with magnitude mu F_n (mu_k once |v_t| > v_d).

  The reset of ``s`` while sliding is what makes the switch "corrected": when the body slows below
  v_d the bristle is already deflected along the current slip direction (by mu_k F_n / k_br), so the
  re-stick force is continuous in direction. Without it, ``s`` keeps the deflection it had when
  sliding began, and a curved sliding path re-sticks with a force in a stale direction.
* Johnson micro-slip (Mindlin no-slip tangential stiffness of a Hertz contact):
  ``F_t = k_t delta_t``, ``k_t = 8 sqrt(R_eq delta) G*``, ``G* = [(2 - nu1)/G1 + (2 - nu2)/G2]^-1``,
  capped by the same Coulomb switch. It is the undamped bristle with k_br = k_t(delta) (the
  tangential displacement delta_t plays the role of s; the force opposes it): :func:`johnson_params`.

Embedding in an ODE right-hand side (state ``s`` per contact as ODE states)
---------------------------------------------------------------------------
Two interfaces, both pure functions of (state, inputs):

1. Fixed-step / explicit use: :func:`bristle_law` returns ``(force, s_dot, s, sticking)`` where
   ``s`` is the consistent (projected) state; write it back into the state vector after each
   evaluation used to advance the step, then advance ``s`` with ``s_dot``.
2. Adaptive, event-driven use (as netsim.reference.engine does for the thread law): freeze a *mode*
   per contact, ``sticking`` and ``fast`` (|v_t| > v_d) booleans; in a frozen mode
   :func:`bristle_mode_force` is smooth (sticking: ``-k s - c v_t``, ``s_dot = v_t``; sliding:
   ``-mu F_n v_hat_t``, ``s_dot = 0``). :func:`bristle_switching` gives two functions per contact
   whose sign change (in the direction given by :func:`bristle_switching_directions`) ends the
   mode; at that instant call :func:`bristle_decide`, which applies the physical law, returns the
   new mode and resets ``s`` to its consistent value. :func:`bristle_initial_state` gives the state
   at contact start. A tie of the stick test (|F*| = mu F_n to rounding: the stick limit reached
   from inside, or an undamped bristle re-checked while sliding, where |k s| = mu F_n exactly) must
   be broken by the trend of |F*| (stick only if it is not growing); that needs the body's
   acceleration, so the integrator does it (netsim.verify.friction.simulate_planar_contact).
   With interface 1 and c_br = 0 the same tie makes a sliding contact alternate between the two
   branches step by step; the force stays mu F_n in magnitude, its direction lags one step.

Both integrators of the law use this module: netsim.verify.friction (cases F1, F2 and their Johnson
variants) drives interface 2 as it stands, and netsim.reference.contacts.NetContacts (S4, the net on
a target) takes :func:`bristle_initial_state`, :func:`bristle_mode_force` (with its own slip
direction), :func:`bristle_stick_margin` as the stick-limit switching function, and the stick test,
trial force and sliding deflection (:func:`bristle_sticks`, :func:`bristle_trial_force`,
:func:`bristle_slide_deflection`) in its own mode decisions, which add a slip-stop function, slow
"creep" starts and a chatter regularisation to the switching of this module (see that module).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

_TINY = 1e-300


@dataclass(frozen=True)
class BristleParams:
    """k_br [N/m] bristle stiffness; c_br [N s/m] bristle damping (0: undamped bristle / Johnson);
    mu_s, mu_k [-] static and kinetic friction coefficients; v_d [m/s] stick/slip velocity threshold.
    Fields may be arrays broadcasting against the contact axes."""

    k_br: float | np.ndarray
    c_br: float | np.ndarray
    mu_s: float | np.ndarray
    mu_k: float | np.ndarray
    v_d: float | np.ndarray


class BristleOutput(NamedTuple):
    force: np.ndarray  # [..., d] friction force on the body [N]
    s_dot: np.ndarray  # [..., d] bristle deflection rate [m/s]
    s: np.ndarray  # [..., d] consistent bristle state [m] (projected while sliding)
    sticking: np.ndarray  # [...] bool


# ----------------------------------------------------------------------------- Coulomb


def regime_coefficient(fast, mu_s, mu_k):
    """mu [-] of a mu regime: mu_k where ``fast`` (|v_t| > v_d), else mu_s."""
    return np.where(np.asarray(fast, bool), mu_k, mu_s)


def friction_coefficient(speed, mu_s, mu_k, v_d):
    """mu [-]: mu_k where the tangential slip speed |v_t| [m/s] exceeds v_d [m/s], else mu_s."""
    return regime_coefficient(np.asarray(speed, float) > v_d, mu_s, mu_k)


def _norm(a):
    a = np.asarray(a, float)
    return np.sqrt(np.add.reduce(a * a, axis=-1))  # = np.linalg.norm(a, axis=-1), bit for bit


def _unit(a, fallback=None):
    """a / |a| along the last axis; where |a| == 0 use ``fallback``'s direction (or zero)."""
    a = np.asarray(a, float)
    n = _norm(a)[..., None]
    u = np.divide(a, n, out=np.zeros_like(a), where=n > _TINY)
    if fallback is not None:
        fb = np.asarray(fallback, float)
        nf = _norm(fb)[..., None]
        ufb = np.divide(fb, nf, out=np.zeros_like(fb), where=nf > _TINY)
        u = np.where(n > _TINY, u, ufb)
    return u


def _per_contact(a):
    """A parameter against [..., d] tangent vectors: an array gets a trailing axis, a scalar stays."""
    return np.asarray(a, float)[..., None] if np.ndim(a) else a


def coulomb_sliding_force(v_t, F_n, mu_k):
    """Ideal Coulomb sliding friction -mu_k F_n v_hat_t [N] (zero where v_t = 0).

    A second, independent form of the bristle's sliding branch, kept as a test oracle
    (tests/test_contact_friction.py checks :func:`bristle_law` against it); no engine uses it."""
    return -(np.asarray(mu_k, float) * np.asarray(F_n, float))[..., None] * _unit(v_t)


# ----------------------------------------------------------------------------- Johnson micro-slip


def johnson_tangential_stiffness(R_eq, delta, G_star):
    """Mindlin/Johnson tangential stiffness k_t = 8 sqrt(R_eq delta) G* [N/m] of a Hertz contact with
    equivalent radius R_eq [m], normal penetration delta [m] (>= 0) and effective shear modulus
    G* [Pa] (netsim.laws.contact.effective_shear_modulus)."""
    return (
        8.0 * np.sqrt(np.asarray(R_eq, float) * np.maximum(np.asarray(delta, float), 0.0)) * np.asarray(G_star, float)
    )


def johnson_params(R_eq, delta, G_star, mu_s, mu_k, v_d, c_t=0.0) -> BristleParams:
    """Bristle parameters of the Johnson micro-slip model: k_br = k_t(delta), c_br = c_t (default 0:
    F_t = k_t delta_t exactly while sticking), with the Coulomb cap and switch of the bristle model.
    Recompute when delta changes (k_t depends on the current normal penetration)."""
    return BristleParams(
        k_br=johnson_tangential_stiffness(R_eq, delta, G_star), c_br=c_t, mu_s=mu_s, mu_k=mu_k, v_d=v_d
    )


# ----------------------------------------------------------------------------- bristle: the law's pieces


def bristle_trial_force(s, v_t, p: BristleParams):
    """[..., d] trial (sticking) force F* = -k_br s - c_br v_t [N]."""
    return -_per_contact(p.k_br) * np.asarray(s, float) - _per_contact(p.c_br) * np.asarray(v_t, float)


def _bristle_load(s, v_t, p: BristleParams):
    """[...] |k_br s + c_br v_t| = |F*| [N]."""
    return _norm(_per_contact(p.k_br) * np.asarray(s, float) + _per_contact(p.c_br) * np.asarray(v_t, float))


def bristle_sticks(s, v_t, F_n, mu, p: BristleParams):
    """[...] bool, the stick test |k_br s + c_br v_t| <= mu F_n."""
    return _bristle_load(s, v_t, p) <= mu * np.asarray(F_n, float)


def bristle_stick_margin(s, v_t, F_n, mu, p: BristleParams):
    """[...] mu F_n - |k_br s + c_br v_t| [N]: the stick limit's switching function (a sticking mode
    ends when it falls through 0)."""
    return mu * np.asarray(F_n, float) - _bristle_load(s, v_t, p)


def bristle_slide_deflection(mu, F_n, k_br, direction):
    """[..., d] deflection s = (mu F_n / k_br) d [m] of a bristle sliding along the unit slip
    direction d (so that -k_br s is the sliding force -mu F_n d)."""
    limit = np.asarray(mu, float) * np.asarray(F_n, float)
    return _per_contact(limit) / _per_contact(k_br) * np.asarray(direction, float)


# ----------------------------------------------------------------------------- bristle: physical law


def _slip_direction(v_t, s):
    """v_hat_t, or where v_t = 0 the direction of the deflection s (the bristle keeps its direction)."""
    return _unit(v_t, fallback=s)


def bristle_law(s, v_t, F_n, p: BristleParams) -> BristleOutput:
    """The bristle friction law with the corrected sticking/sliding switch (module docstring).

    s: [..., d] bristle deflection state [m]; v_t: [..., d] tangential slip velocity [m/s];
    F_n: [...] normal force [N] (0 gives zero friction and a relaxed bristle).
    Returns BristleOutput(force [N], s_dot [m/s], consistent s [m], sticking [bool]).
    """
    s = np.asarray(s, float)
    v_t = np.asarray(v_t, float)
    F_n = np.asarray(F_n, float)
    mu = friction_coefficient(_norm(v_t), p.mu_s, p.mu_k, p.v_d)
    trial = bristle_trial_force(s, v_t, p)
    sticking = bristle_sticks(s, v_t, F_n, mu, p)
    st = sticking[..., None]
    direction = _slip_direction(v_t, s)
    force = np.where(st, trial, -(mu * F_n)[..., None] * direction)
    s_dot = np.where(st, v_t, 0.0)
    return BristleOutput(force, s_dot, np.where(st, s, bristle_slide_deflection(mu, F_n, p.k_br, direction)), sticking)


def bristle_initial_state(v_t, F_n, p: BristleParams, direction=None):
    """(s0 [m], s_dot0 [m/s], sticking) at contact start (docs/models/contact.md#normal-force): sliding where |v_t| > v_d or
    where the trial force of an unloaded bristle, c_br |v_t|, exceeds the static limit mu_s F_n, with
    s0 = (mu F_n / k_br) d (mu = mu_k if |v_t| > v_d, else mu_s), s_dot0 = 0 (the friction force is the
    Coulomb one from the first instant); sticking otherwise, with s0 = 0, s_dot0 = v_t (an unloaded
    bristle; force -c_br v_t). d: the slip direction, ``direction`` [..., d] if given (a unit vector,
    for the caller's choice where v_t = 0), else v_hat_t."""
    v_t = np.asarray(v_t, float)
    F_n = np.asarray(F_n, float)
    speed = _norm(v_t)
    fast = speed > p.v_d
    sliding = fast | (p.c_br * speed > p.mu_s * F_n)
    d = _unit(v_t) if direction is None else direction
    mu = regime_coefficient(fast, p.mu_s, p.mu_k)
    s0 = np.where(sliding[..., None], bristle_slide_deflection(mu, F_n, p.k_br, d), 0.0)
    s_dot0 = np.where(sliding[..., None], 0.0, v_t)
    return s0, s_dot0, ~sliding


# ----------------------------------------------------------------------------- bristle: frozen modes


def bristle_mode_force(s, v_t, F_n, sticking, fast, p: BristleParams, direction=None):
    """(force [N], s_dot [m/s]) in a frozen mode: smooth in (s, v_t, F_n) while the mode holds.

    sticking: [...] bool; fast: [...] bool (selects mu_k, else mu_s, for the sliding force).
    Sticking: the trial force -k_br s - c_br v_t, s_dot = v_t. Sliding: -mu F_n d, s_dot = 0 (s is
    kept at its value from the last mode decision); d is ``direction`` [..., d] (unit vectors, the
    integrator's choice) if given, else v_hat_t (the direction of s where v_t = 0).
    """
    s = np.asarray(s, float)
    v_t = np.asarray(v_t, float)
    F_n = np.asarray(F_n, float)
    st = np.asarray(sticking, bool)[..., None]
    mu = regime_coefficient(fast, p.mu_s, p.mu_k)
    if direction is None:
        direction = _slip_direction(v_t, s)
    slide_force = -(mu * F_n)[..., None] * direction
    return np.where(st, bristle_trial_force(s, v_t, p), slide_force), np.where(st, v_t, 0.0)


def bristle_switching(s, v_t, F_n, sticking, fast, p: BristleParams):
    """[..., 2] switching functions of a frozen mode (continuous along a trajectory in that mode):

    0: |v_t| - v_d  (the mu regime; it ends the mode when it changes sign against ``fast``);
    1: sticking: mu F_n - |k_br s + c_br v_t| (the stick limit, :func:`bristle_stick_margin`; the
       mode ends when it turns negative);
       sliding: v_t . s (the slip velocity turns more than 90 deg away from the bristle direction,
       e.g. a reversal; the mode is then re-decided, which re-aligns s or re-sticks).
    """
    s = np.asarray(s, float)
    v_t = np.asarray(v_t, float)
    F_n = np.asarray(F_n, float)
    speed = _norm(v_t)
    mu = regime_coefficient(fast, p.mu_s, p.mu_k)
    g_stick = bristle_stick_margin(s, v_t, F_n, mu, p)
    g_slide = np.sum(v_t * s, axis=-1)
    return np.stack([speed - p.v_d, np.where(np.asarray(sticking, bool), g_stick, g_slide)], axis=-1)


def bristle_switching_directions(sticking, fast):
    """[..., 2] the crossing direction (+1 rising, -1 falling) of each switching function that ends
    the mode: regime: falling when fast, rising when slow; limit: always falling."""
    fast = np.asarray(fast, bool)
    return np.stack([np.where(fast, -1.0, 1.0), -np.ones(np.shape(sticking))], axis=-1)


def bristle_decide(s, v_t, F_n, p: BristleParams, sticking_before=None, fast_before=None, fast=None):
    """Apply the physical law at one instant (a mode boundary): returns (s_new, sticking, fast).

    ``s`` is first made consistent with the mode that ended (a sliding bristle is re-aligned with
    the slip, ``mu_before F_n / k_br v_hat_t``). ``fast`` (the new mu regime) defaults to
    |v_t| > v_d; at a regime crossing pass it explicitly (the crossing direction decides, since
    |v_t| = v_d there). Then the stick test |k s + c v_t| <= mu F_n decides the new mode; a sliding
    contact gets s = mu F_n / k_br v_hat_t.
    """
    s = np.asarray(s, float)
    v_t = np.asarray(v_t, float)
    F_n = np.asarray(F_n, float)
    direction = _slip_direction(v_t, s)
    if sticking_before is not None:
        mu_before = regime_coefficient(fast_before if fast_before is not None else _norm(v_t) > p.v_d, p.mu_s, p.mu_k)
        s = np.where(
            np.asarray(sticking_before, bool)[..., None], s, bristle_slide_deflection(mu_before, F_n, p.k_br, direction)
        )
    fast = _norm(v_t) > p.v_d if fast is None else np.asarray(fast, bool)
    mu = regime_coefficient(fast, p.mu_s, p.mu_k)
    sticking = bristle_sticks(s, v_t, F_n, mu, p)
    s_new = np.where(sticking[..., None], s, bristle_slide_deflection(mu, F_n, p.k_br, direction))
    return s_new, sticking, fast
