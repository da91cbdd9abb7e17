"""Tension-only Kelvin-Voigt threads as MuJoCo tendon limits: solver parameters from physics.

A spatial tendon between two node sites with ``range = [0, L0]`` is a one-sided limit row that exists
only while its length exceeds L0 and can only pull: the shape of a thread. What remains is to make
the row's *force* the physical law T = K (l - L0) + C v (docs/models/net.md#thread-tension) with K = EA/L0, C = c_k.

MuJoCo's soft constraint (modeling.rst, "Solver parameters"; computation/index.rst) solves, per row,

    (A + R) f = a_ref - a_u,      R = (1 - d)/d * w,      a_ref = -b v - k r,

with ``A`` the row's inverse inertia (J M^-1 J^T), ``w = tendon_invweight0`` the compiler's diagonal
estimate of it (frozen at qpos0: it does not change as the net moves), ``a_u`` the unconstrained
acceleration, ``r = L0 - l`` (negative when stretched), ``d`` the impedance (solimp, constant when
d0 = d_width) and, for the direct solref format ``(-S, -D)``, ``k = S / d`` and ``b = D / d``
(MuJoCo's ``k = S d / d_w^2``, ``b = D / d_w`` with d = d_w). Two mappings follow.

**explicit** (exact force law evaluated at the start of the step). With d -> 0 (MuJoCo clamps to
1e-4), R -> inf dominates A and f -> (d/w)(-b v - k r) = (D v + S x)/w, so S = K w, D = C w gives
f = K x + C v exactly (plus a feed-forward d a_u / w that vanishes with d). It is an explicit spring:
stable only for omega h < ~0.6, omega = sqrt(4K/m), and its damping only for h < 2/(C w).

**implicit** (backward-Euler spring over one step). Semi-implicit Euler advances
v+ = v + h (a_u - A f) and x+ = x + h v+. Asking for the tension at the end of the step,
f = K x+ + C v+ = K x + (K h + C) v+, and eliminating v+ gives

    (A + 1/(h (K h + C))) f = K x / (h (K h + C)) + v / h + a_u,

which is MuJoCo's row with R = 1/(h (K h + C)), b = 1/h, k = K / (h (K h + C)). Hence the constant
impedance d = w / (w + R) and S = k d = K d / (h (K h + C)), D = b d = d / h. Because the solver
uses the exact coupled A, threads sharing a node are integrated implicitly together, so the net is
stable at millisecond steps; the row still appears only once a thread is stretched at the start of a
step (a thread that snaps taut mid-step is caught one step late).

**predictive** (implicit, plus activation of threads that go taut *during* the step). The implicit
row above exists only for threads stretched at the start of the step; a thread that snaps taut
mid-step is caught one step late, overshoots by ~v h and gives back a spurious ½ K (v h)^2. The same
backward-Euler law holds for a slack thread (x < 0): f = max(0, K x + (K h + C) v+). MuJoCo cannot
represent the negative K x through the row's stiffness term (the row must be active, so its own
r = range - l is <= 0), but over one step x is a known constant, so it can be folded into the damping
term: with range = l (the row is active), k = 0 and

    b = (1/h) (1 + K x / ((K h + C) v)),         (offered only when x + h v > 0, then b > 0)

the row reads (A + R) f = b v + a_u = K x / (h (K h + C)) + v/h + a_u, exactly the implicit law with a
slack start. The engine sets this, each step, for every slack thread whose start-of-step velocity
carries it taut by the end of the step, x + h v > 0 (:class:`netsim.components.thread_rows.PointTendonPredictor`): the law only holds for a
thread that *ends* the step taut, so the damper never acts on a thread that stays slack; f >= 0
(complementarity) takes care of predictions that do not come true. R and d are those of the implicit law.

**Reach** (``sim.thread_reach_speed`` v_r, predictive law only; 0 is the law above). The start-of-step
velocity does not know the impulses of the step itself: a knot that a contact (or a cord) kicks within
the step carries a thread taut that no row holds, which ends the step stretched by up to h dv with no
force, and the next step's row starts from that stretch: ½ K delta^2 from nothing (the headline's contact
phase: 6 such threads a step, 2.3 J over 2 s; E0 = 6.3 J). With v_r > 0, every slack thread that a
change of its rate by up to v_r within the step would carry taut, x + h (v + v_r) > 0, also gets the
row: a still one within h v_r of taut, an approaching one from further, a receding one only if close.
Its force is then decided in the
same solve as the contacts': f = max(0, K x + (K h + C) v+), zero for a thread that stays slack, except
where K x + (K h + C) v+ > 0 > x + h v+, a thread ending slack by less than (C/K) v+ whose damper then
pulls (at most C v+).

The folded damping gain b cannot express every such row: MuJoCo's direct solref needs b >= 0 (one with a
positive damping term is "mixed" and replaced by its default), and a still thread (v = 0, the knots of a
cinched mouth) has no v to fold K x into. So the engine splits MuJoCo's step where a component asks
(``mid_step``): ``mj_step1`` builds the rows and their references, :func:`netsim.components.thread_rows.write_reach_references` writes
each offered row's reference a_ref = v/h + K x / (h (K h + C)) into ``efc_aref``, and ``mj_step2`` solves
and integrates. For b >= 0 this is the value the solref gave; for the others it is the law no solref
can give. Written into the row, the force is backward Euler's to round-off (tests/test_threads.py).

**Retry** (``sim.thread_retries`` n, predictive law only; 0: off). No reach is large enough for every
kick, and a large one offers rows to many threads that stay slack: on the headline at 2 ms, 5 threads a
step end a step stretched without a row at v_r = 0 (in 80-98 % of the steps), none in 99 % of the steps at
v_r = 0.1 m/s with 50 rows offered, and 106 rows at v_r = 1 m/s. So the step is checked instead: after
``mj_step2``, every thread that started the step slack, had no row and ends it stretched by more than
MISSED_STRETCH_TOL_M is offered its row for the step's start (:func:`netsim.components.thread_rows.offer_missed_rows`), and the engine
takes the step again from the same state (MuJoCo's integration state, restored), up to n times. That
is an active-set iteration of the implicit step: it ends when the rows offered are all the threads the
step carries taut. Most misses are small (at v_r = 0 the missed springs hold more than 1e-4 J in 24 % of
the steps, more than 1e-3 J in 7.7 %, more than 1e-2 J in 1.5 %) and the next steps' implicit damping
takes them out, so ``sim.thread_retry_energy`` lets a step stand whose missed springs hold no more than
that in all.

**Turning** (``sim.thread_turning_stretch``, predictive law only; off by default). MuJoCo's row is the
thread's length linearised at the step's start, l + h u . w+ (u the chord's direction, w the ends'
relative velocity). A chord that turns lengthens at second order too: semi-implicit Euler moves the ends
by h w+, and |d + h w+| = l + h u . w+ + h^2 |w_perp|^2 / (2 l) + O(h^3). The row does not see that term,
so every step of a turning taut thread ends it longer than its row assumed, by q = h^2 |w_perp|^2 / (2 l),
and the next step's spring starts from a stretch no force paid for: a spinning section pumps energy into
itself (a free 0.125 m section of 4.4e5 N/m spinning at 16 rad/s gains 2.8 % of its energy a second at
1e-3 s, 0.18 % at 5e-4 s; the cable net's short sections in their transverse waves are such chords). With
the option on, q from the start-of-step velocity is added to the stretch the row is built for: in the
offer criteria, the folded gain, the written reference, and, for a row not offered, by lowering its range
by q. The end-of-step length then matches the row's to O(h^3).

All mappings need ``w`` from the compiled model, so they are applied after compiling.

This module is the one place of the law, and it imports no engine: net threads, tether segments, the
winch's reel segment and the closing cords all use it. The per-step mapping of a tendon whose stiffness
changes (the reel) is a compiled kernel (:func:`implicit_row`) that writes solver parameters in place.
The per-step part of the predictive law, which reads and writes MuJoCo's model and rows (the reach's
references in ``efc_aref``, the retry's missed rows), is netsim.components.thread_rows.
"""

from __future__ import annotations

import numpy as np

from netsim.jit import njit

RATE_FLOOR = 1e-6  # m/s: below it a row's damping gain b = (1/h)(1 + K x/((K h + C) v)) is a rounding
MJ_MINIMP = 1e-4  # MuJoCo clamps the impedance to [mjMINIMP, mjMAXIMP]
MJ_MAXIMP = 0.9999
SOLIMP_WIDTH = 1e-3  # irrelevant when d0 = d_width (constant impedance), kept at MuJoCo's default
SOLIMP_MID, SOLIMP_POWER = 0.5, 2.0


def elastic_energy(stiffness: float, stretch: float) -> float:
    """A linear row spring's stored energy k delta^2 / 2 [J] at stretch (or penetration) delta [m], 0 when
    it does not act (delta <= 0). The one place of the rows' potential for an explicit row, which pushes
    with k delta at the delta it finds: a contact's normal row (netsim.contact.pairs.pair_solver_parameters,
    delta the depth beyond the contact's margin) and an explicit cord."""
    return 0.5 * stiffness * stretch * stretch if stretch > 0.0 else 0.0


def spring_energy_at_force(stiffness: float, force: float) -> float:
    """The same spring's energy at the force it carries, f^2 / (2 k) [J] (0 when it does not act): an
    implicit row's, which solves for the force at the end of the step, f = k delta+ (+ its damper's share,
    which this counts as spring). The geometric delta of the state now is not what it stores: a contact the
    collision finds at the new positions has not been solved yet, and a tendon through nearly coincident
    sites has a kink that reads millimetres for a step (netsim.components.cord.CordComponent.strain_energy)."""
    return 0.5 * force * force / stiffness if force > 0.0 else 0.0


class ThreadMappingError(ValueError):
    """The requested thread law cannot be realised exactly with these parameters."""


def predictive_rows(
    stretch: np.ndarray,
    stretch_rate: np.ndarray,
    stiffness: np.ndarray,
    damping: np.ndarray,
    timestep: float,
    reach_speed: float = 0.0,
) -> tuple[np.ndarray, np.ndarray]:
    """(offered [K] bool, b [K] 1/s): which slack threads get a row this step under the predictive law
    (module docstring), and the damping gain that makes a row's own solref the law, NaN where none does
    (b < 0, or |v| <= RATE_FLOOR: the still threads), so the reference is written between the half-steps.

    Offered: the start-of-step velocity carries the thread taut by the end of the step (x + h v > 0),
    or, with ``reach_speed`` v_r [m/s] > 0, a change of its rate by up to v_r within the step would,
    x + h (v + v_r) > 0. The law
    f = K x + (K h + C) v+ holds only if the thread ends the step taut (x+ = x + h v+ > 0); the
    complementarity (f >= 0) decides in the same solve as the contacts'. The numpy form of the kernel
    :func:`activate_point_tendons`."""
    h = timestep
    with np.errstate(divide="ignore", invalid="ignore"):
        b = (1.0 / h) * (1.0 + stiffness * stretch / ((stiffness * h + damping) * stretch_rate))
    predicted = (stretch_rate > 0) & (stretch + h * stretch_rate > 0)
    reached = (stretch + h * (stretch_rate + reach_speed) > 0) if reach_speed > 0 else False
    offered = (stretch <= 0) & (predicted | reached)
    expressible = offered & (predicted | (np.abs(stretch_rate) > RATE_FLOOR)) & (b >= 0)
    return offered, np.where(expressible, b, np.nan)


def turning_stretch(chord: np.ndarray, relative_velocity: np.ndarray, timestep: float) -> np.ndarray:
    """q [K] m: how much a chord d [K, 3] lengthens within a step h at second order when its ends move apart
    at w [K, 3], h^2 |w_perp|^2 / (2 |d|) (module docstring, "Turning"): the numpy form of the kernel's term."""
    length = np.linalg.norm(chord, axis=1)
    rate = np.einsum("ij,ij->i", relative_velocity, chord) / length
    w_perp2 = np.maximum(np.einsum("ij,ij->i", relative_velocity, relative_velocity) - rate * rate, 0.0)
    return 0.5 * timestep * timestep * w_perp2 / length


def predictive_reference(
    stretch: np.ndarray, stretch_rate: np.ndarray, stiffness: np.ndarray, damping: np.ndarray, timestep: float
) -> np.ndarray:
    """a_ref [m/s^2] of an offered row, v/h + K x / (h (K h + C)) (module docstring): the numpy form of
    :func:`netsim.components.thread_rows.write_reach_references`."""
    h = timestep
    return stretch_rate / h + stiffness * stretch / (h * (stiffness * h + damping))


def thread_solver_parameters(
    law: str, stiffness: np.ndarray, damping: np.ndarray, invweight: np.ndarray, timestep: float
) -> tuple[np.ndarray, np.ndarray]:
    """solref [K, 2] and solimp [K, 5] for tendon-limit threads.

    Args:
        law: 'explicit' or 'implicit' (see the module docstring).
        stiffness: [K] K = EA/L0 [N/m].
        damping: [K] C [N s/m].
        invweight: [K] ``model.tendon_invweight0`` [1/kg].
        timestep: physics step h [s] (used by the implicit law only).
    """
    K = np.asarray(stiffness, float)
    C = np.asarray(damping, float)
    w = np.asarray(invweight, float)
    solimp = np.empty((K.size, 5))
    solimp[:, 2:] = (SOLIMP_WIDTH, SOLIMP_MID, SOLIMP_POWER)
    if law == "explicit":
        solref = np.stack([-K * w, -C * w], axis=1)
        solimp[:, :2] = 0.0  # clamps to MJ_MINIMP: the feed-forward d a_u / w becomes negligible
    elif law in ("implicit", "predictive"):
        h = timestep
        R = 1.0 / (h * (K * h + C))
        d = w / (w + R)
        if np.any(d > MJ_MAXIMP):
            k = int(np.argmax(d))
            raise ThreadMappingError(
                f"implicit thread law: impedance d = {d[k]:.6g} for thread {k + 1} is above MuJoCo's "
                f"{MJ_MAXIMP} (K = {K[k]:.4g} N/m, C = {C[k]:.4g} N s/m, h = {h:g} s); "
                f"reduce sim.timestep"
            )
        solref = np.stack([-K * d * R, -d / h], axis=1)
        solimp[:, 0] = d
        solimp[:, 1] = d
        # d < mjMINIMP means h (K h + C) w << 1: the spring is soft for this step, the explicit law is
        # stable there (omega h << 1) and exact, so those rows use it.
        soft = d < MJ_MINIMP
        if soft.any():
            solref[soft] = np.stack([-K[soft] * w[soft], -C[soft] * w[soft]], axis=1)
            solimp[soft, :2] = 0.0
    else:
        raise ValueError(f"unknown thread law {law!r}")
    return solref, solimp


@njit(cache=True)
def implicit_row(stiffness, damping, invweight, h, out_solref, out_solimp):
    """The implicit (backward-Euler) row of one tendon limit, written into ``out_solref`` [2] and
    ``out_solimp`` [5] (the scalar form of :func:`thread_solver_parameters`, for a tendon whose
    stiffness changes every step: the winch's reel segment). Returns the impedance d.

    A spring too stiff for MuJoCo's impedance range at this step (d > mjMAXIMP) is represented by the
    stiffest row there is, d = mjMAXIMP (its R fixes the effective K): it is then rigid for practical
    purposes, which is what such a spring is over one step. A soft one (d < mjMINIMP) uses the exact
    explicit law, as :func:`thread_solver_parameters` does."""
    R = 1.0 / (h * (stiffness * h + damping))
    d = invweight / (invweight + R)
    if d < MJ_MINIMP:
        out_solref[0] = -stiffness * invweight
        out_solref[1] = -damping * invweight
        out_solimp[0] = 0.0
        out_solimp[1] = 0.0
        return d
    if d > MJ_MAXIMP:
        d = MJ_MAXIMP
        R = invweight * (1.0 - d) / d
        stiffness = max((1.0 / (h * R) - damping) / h, 0.0)
    out_solref[0] = -stiffness * d * R
    out_solref[1] = -d / h
    out_solimp[0] = d
    out_solimp[1] = d
    return d
