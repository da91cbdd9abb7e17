"""The predictive thread law (netsim.laws.tendon_limit, "predictive", "Reach", "Retry", "Turning") bound to
MuJoCo's rows: compiled kernels that write the threads' tendon ranges and solver parameters before a step
(:func:`activate_point_tendons`), the reach rows' references between the half-steps
(:func:`write_reach_references`) and the rows a step showed missing (:func:`offer_missed_rows`), and
:class:`PointTendonPredictor`, which binds them to a set of tendons once. The law itself, and its
derivation, is netsim.laws.tendon_limit, which imports no engine.
"""

from __future__ import annotations

import numpy as np

from netsim.components.rows import LIMIT_TENDON
from netsim.jit import njit
from netsim.laws.tendon_limit import RATE_FLOOR

__all__ = [
    "LIMIT_TENDON",
    "MISSED_STRETCH_TOL_M",
    "PointTendonPredictor",
    "activate_point_tendons",
    "offer_missed_rows",
    "write_reach_references",
]

# m: a thread ending a step stretched by more than this without a row is a missed activation ("Retry"); its
# spring's ½ K x^2 at 1 µm is 3e-8 J for the headline's 5.5e4 N/m threads, 5e-9 of its E0
MISSED_STRETCH_TOL_M = 1e-6


@njit(cache=True)
def _chord(qpos, qadr_a, qadr_b, pos0_a, pos0_b, k):
    """(dx, dy, dz) [m]: tendon k's vector from end a to end b, each end a point on a 3-slide body
    (qadr -1: a fixed end at pos0)."""
    ia, ib = qadr_a[k], qadr_b[k]
    pax, pay, paz = pos0_a[k, 0], pos0_a[k, 1], pos0_a[k, 2]
    pbx, pby, pbz = pos0_b[k, 0], pos0_b[k, 1], pos0_b[k, 2]
    if ia >= 0:
        pax += qpos[ia]
        pay += qpos[ia + 1]
        paz += qpos[ia + 2]
    if ib >= 0:
        pbx += qpos[ib]
        pby += qpos[ib + 1]
        pbz += qpos[ib + 2]
    return pbx - pax, pby - pay, pbz - paz


@njit(cache=True)
def activate_point_tendons(
    qpos,
    qvel,
    qadr_a,
    qadr_b,
    dadr_a,
    dadr_b,
    pos0_a,
    pos0_b,
    rest,
    stiffness,
    damping,
    h,
    impedance,
    normal_range,
    normal_solref,
    eligible,
    predicted,
    tendon_ids,
    tendon_range,
    tendon_solref,
    reach_speed,
    start_stretch,
    start_rate,
    turning,
    start_turn,
):
    """The per-step part of the predictive law for tendons between two points on 3-slide bodies.

    Before each step, a slack tendon whose ends approach fast enough to be taut by the end of the step
    (x <= 0 < x + h v), or with reach x + h (v + v_r) > 0, gets an active row with k = 0 and the damping
    gain of :func:`predictive_rows` (0 where none expresses the law: its reference is written between the
    half-steps); a tendon predicted in the last step but not now gets its normal row back. Writes ``tendon_range`` [ntendon, 2] and ``tendon_solref`` [ntendon, 2] of the model in
    place; ``predicted`` [K] is the state between calls.

    Args: qpos, qvel: the model's state; qadr_a/b, dadr_a/b [K]: qpos and qvel address of the x slide
    of each end, -1 for a fixed end; pos0_a/b [K, 3]: the ends' body positions at qpos = 0 [m];
    rest [K] m, stiffness [K] N/m, damping [K] N s/m, h s; impedance [K] the rows' d; normal_range [K]
    m and normal_solref [K, 2]: what an unpredicted row has; eligible [K]: tendons that may be predicted;
    reach_speed v_r [m/s]: also offer the row to slack tendons that a rate change of up to v_r within the
    step carries taut, x + h (v + v_r) > 0 (module docstring, 0: off);
    start_stretch, start_rate [K] m, m/s: written for every eligible tendon, the x and v that
    :func:`write_reach_references` and :func:`offer_missed_rows` need; turning: add the turning chord's
    lengthening q = h^2 |w_perp|^2 / (2 l) to the step's predicted stretch (module docstring, "Turning"):
    x in every criterion, gain and reference above is then x + q, ``start_stretch`` holds x + q, q goes into
    ``start_turn`` [K] m, and a row that is not offered has its range lowered by q (its solref reads x + q).
    """
    for k in range(rest.shape[0]):
        ja, jb = dadr_a[k], dadr_b[k]
        vax = vay = vaz = vbx = vby = vbz = 0.0
        if qadr_a[k] >= 0:
            vax, vay, vaz = qvel[ja], qvel[ja + 1], qvel[ja + 2]
        if qadr_b[k] >= 0:
            vbx, vby, vbz = qvel[jb], qvel[jb + 1], qvel[jb + 2]
        dx, dy, dz = _chord(qpos, qadr_a, qadr_b, pos0_a, pos0_b, k)
        length = np.sqrt(dx * dx + dy * dy + dz * dz)
        now = False
        q = 0.0
        if eligible[k] and length > 0.0:
            wx, wy, wz = vbx - vax, vby - vay, vbz - vaz
            rate = (wx * dx + wy * dy + wz * dz) / length
            if turning:  # the chord turning at w_perp lengthens by h^2 |w_perp|^2 / (2 l) within the step
                q = 0.5 * h * h * max(wx * wx + wy * wy + wz * wz - rate * rate, 0.0) / length
            start_turn[k] = q
            x = length - rest[k] + q
            start_stretch[k] = x
            start_rate[k] = rate
            now = x <= 0.0 and x + h * rate > 0.0
            if not now and reach_speed > 0.0 and x <= 0.0 and x + h * (rate + reach_speed) > 0.0:
                now = True  # a kick of up to v_r along the thread within the step carries it taut
        tid = tendon_ids[k]
        if now:
            K = stiffness[k]
            # range a hair below the current length: the row exists (MuJoCo needs l > range strictly)
            tendon_range[tid, 1] = length * (1.0 - 1e-13)
            tendon_solref[tid, 0] = 0.0
            b = -1.0
            if x + h * rate > 0.0 or abs(rate) > RATE_FLOOR:  # predicted: rate > 0, b > 0
                b = (1.0 / h) * (1.0 + K * x / ((K * h + damping[k]) * rate))
            # b >= 0: the row's own damping term is the law (a predicted row always, a reach row going
            # slacker or approaching fast enough); else (a still thread, a slow one) its reference is
            # written between the half-steps (write_reach_references), and the row here has none
            tendon_solref[tid, 1] = -b * impedance[k] if b >= 0.0 else 0.0
            predicted[k] = True
        else:
            was_predicted = predicted[k]
            if was_predicted:
                tendon_solref[tid, 0] = normal_solref[k, 0]
                tendon_solref[tid, 1] = normal_solref[k, 1]
                predicted[k] = False
            # the row's r = range - l reads the stretch x + q; without turning a range left lowered (a run
            # resumed with the term switched off) goes back to the normal one
            if was_predicted or turning or tendon_range[tid, 1] != normal_range[k]:
                tendon_range[tid, 1] = normal_range[k] - q


@njit(cache=True)
def write_reach_references(
    nefc,
    efc_type,
    efc_id,
    efc_aref,
    limit_tendon_type,
    tendon_slot,
    predicted,
    start_stretch,
    start_rate,
    stiffness,
    damping,
    h,
):
    """The predictive law's reference for every offered row, written into MuJoCo's ``efc_aref`` after
    ``mj_step1`` (rows built, references computed) and before ``mj_step2`` (solved):

        a_ref = v/h + K x / (h (K h + C)),

    the backward-Euler row of a slack start (module docstring), for any v, the still threads' included,
    which no (k, b) >= 0 expresses. Where b >= 0 it equals what the row's own solref gave (to rounding).

    Args: nefc and MuJoCo's efc_type, efc_id, efc_aref [nefc]; limit_tendon_type: mjCNSTR_LIMIT_TENDON;
    tendon_slot [ntendon]: each tendon's index k in this set, -1 for others; predicted [K]: the rows
    offered this step; start_stretch, start_rate [K]: their x [m] and v [m/s] at the step's start;
    stiffness [K] N/m, damping [K] N s/m; h [s]. Returns how many references were written."""
    written = 0
    for i in range(nefc):
        if efc_type[i] != limit_tendon_type:
            continue
        k = tendon_slot[efc_id[i]]
        if k < 0 or not predicted[k]:
            continue
        K = stiffness[k]
        efc_aref[i] = start_rate[k] / h + K * start_stretch[k] / (h * (K * h + damping[k]))
        written += 1
    return written


@njit(cache=True)
def offer_missed_rows(
    qpos,
    qadr_a,
    qadr_b,
    pos0_a,
    pos0_b,
    rest,
    stiffness,
    eligible,
    predicted,
    start_stretch,
    start_turn,
    tolerance,
    energy_tolerance,
    tendon_ids,
    tendon_range,
    tendon_solref,
    end_stretch,
):
    """After a step: every eligible tendon that started it slack, had no row, and ends it stretched by more
    than ``tolerance`` [m] (a missed activation: module docstring, "Retry") gets the predictive row for the
    step's start (range a hair below its start length, no solref term: its reference is written between the
    half-steps) and is marked ``predicted``, so the step can be taken again, if the springs the missed
    threads end with, sum of ½ K x^2, hold more than ``energy_tolerance`` [J] (0: any miss). Returns how
    many were offered (0: the step stands).

    Args: qpos: the state at the end of the step; qadr_a/b [K], pos0_a/b [K, 3], rest [K], stiffness [K]
    N/m, eligible [K], predicted [K], start_stretch and start_turn [K] (from :func:`activate_point_tendons` at
    the step's start: the predicted stretch x + q and the turning part q), the tendon ids [K] and the model's
    tendon_range / tendon_solref_lim, written in place; end_stretch [K]: scratch."""
    missed_energy = 0.0
    n_missed = 0
    for k in range(rest.shape[0]):
        end_stretch[k] = 0.0
        if not eligible[k] or predicted[k] or start_stretch[k] > 0.0:
            continue
        dx, dy, dz = _chord(qpos, qadr_a, qadr_b, pos0_a, pos0_b, k)
        x = np.sqrt(dx * dx + dy * dy + dz * dz) - rest[k]
        if x > tolerance:
            end_stretch[k] = x
            missed_energy += 0.5 * stiffness[k] * x * x
            n_missed += 1
    if n_missed == 0 or missed_energy <= energy_tolerance:
        return 0
    for k in range(rest.shape[0]):
        if end_stretch[k] > 0.0:
            tid = tendon_ids[k]
            tendon_range[tid, 1] = (rest[k] + start_stretch[k] - start_turn[k]) * (1.0 - 1e-13)  # start length
            tendon_solref[tid, 0] = 0.0
            tendon_solref[tid, 1] = 0.0
            predicted[k] = True
    return n_missed


class PointTendonPredictor:
    """The predictive law bound to a set of tension-only tendons whose ends are points on 3-slide
    bodies (net threads, tether segments): index tables are built once, and :meth:`before_step` is one
    compiled call over preallocated buffers.

    Args: model: the compiled MjModel (its tendon_range / tendon_solref_lim are written in place);
    tendon_ids [K]; qadr_a, qadr_b, dadr_a, dadr_b [K] qpos and qvel address of each end's x slide
    (-1: fixed end);
    pos0_a, pos0_b [K, 3] the ends' body positions at qpos = 0 [m]; rest [K] m; stiffness [K] N/m;
    damping [K] N s/m; h: the step [s]; reach_speed: v_r [m/s] of the reach rows (module docstring; 0: none);
    retries: how many times a step that missed an activation may be taken again ("Retry"; 0: none);
    retry_energy: the missed springs' energy [J] up to which the step stands (0: any miss is taken again);
    turning: the turning chord's lengthening in every row's predicted stretch (module docstring, "Turning").
    """

    #: set from resumable config keys (netsim.sim.simulate.RESUMABLE_CHANGES): a resumed run's own, not the
    #: checkpoint's (netsim.sim.checkpoint)
    kept_on_restore = ("reach_speed", "retries", "retry_energy", "turning")

    def __init__(
        self,
        model,
        tendon_ids,
        qadr_a,
        qadr_b,
        dadr_a,
        dadr_b,
        pos0_a,
        pos0_b,
        rest,
        stiffness,
        damping,
        h: float,
        reach_speed: float = 0.0,
        retries: int = 0,
        retry_energy: float = 0.0,
        turning: bool = False,
    ):
        self.ids = np.ascontiguousarray(tendon_ids, dtype=np.int64)
        self.qadr_a = np.ascontiguousarray(qadr_a, dtype=np.int64)
        self.qadr_b = np.ascontiguousarray(qadr_b, dtype=np.int64)
        self.dadr_a = np.ascontiguousarray(dadr_a, dtype=np.int64)
        self.dadr_b = np.ascontiguousarray(dadr_b, dtype=np.int64)
        self.pos0_a = np.ascontiguousarray(pos0_a, dtype=float)
        self.pos0_b = np.ascontiguousarray(pos0_b, dtype=float)
        self.rest = np.ascontiguousarray(rest, dtype=float)
        self.K = np.ascontiguousarray(stiffness, dtype=float)
        self.C = np.ascontiguousarray(damping, dtype=float)
        self.h = float(h)
        self.reach_speed = float(reach_speed)
        self.retries = int(retries)  # the most times a step is taken again (module docstring, "Retry")
        self.retry_energy = float(retry_energy)  # J: missed springs up to this let the step stand
        self.turning = bool(turning)  # the turning chord's lengthening in the predicted stretch ("Turning")
        self.start_turn = np.zeros(self.ids.size)
        self.impedance = model.tendon_solimp_lim[self.ids, 0].copy()
        self.normal_solref = model.tendon_solref_lim[self.ids].copy()
        self.normal_range = model.tendon_range[self.ids, 1].copy()
        self.eligible = np.ones(self.ids.size, dtype=np.bool_)
        self.predicted = np.zeros(self.ids.size, dtype=np.bool_)
        self.start_stretch = np.zeros(self.ids.size)
        self.start_rate = np.zeros(self.ids.size)
        self._end_stretch = np.zeros(self.ids.size)
        self.tendon_slot = np.full(model.ntendon, -1, dtype=np.int64)
        self.tendon_slot[self.ids] = np.arange(self.ids.size)
        self._range, self._solref = model.tendon_range, model.tendon_solref_lim

    def before_step(self, qpos, qvel) -> None:
        activate_point_tendons(
            qpos,
            qvel,
            self.qadr_a,
            self.qadr_b,
            self.dadr_a,
            self.dadr_b,
            self.pos0_a,
            self.pos0_b,
            self.rest,
            self.K,
            self.C,
            self.h,
            self.impedance,
            self.normal_range,
            self.normal_solref,
            self.eligible,
            self.predicted,
            self.ids,
            self._range,
            self._solref,
            self.reach_speed,
            self.start_stretch,
            self.start_rate,
            self.turning,
            self.start_turn,
        )

    @property
    def writes_references(self) -> bool:
        """Whether rows a solref cannot express are offered (reach or retry): the step must then be split."""
        return self.reach_speed > 0.0 or self.retries > 0

    def mid_step(self, data) -> int:
        """Between ``mj_step1`` and ``mj_step2``: the offered rows' references (:func:`write_reach_references`).
        Only reach and retry rows can need it (a predicted row's own damping gain is exact), so without
        them it is skipped. Returns how many references were written."""
        if not self.writes_references:
            return 0
        return write_reach_references(
            data.nefc,
            data.efc_type,
            data.efc_id,
            data.efc_aref,
            LIMIT_TENDON,
            self.tendon_slot,
            self.predicted,
            self.start_stretch,
            self.start_rate,
            self.K,
            self.C,
            self.h,
        )

    def offer_missed(self, qpos) -> int:
        """After a step, with retries on: offer rows to the threads it carried taut without one
        (:func:`offer_missed_rows`); how many (0: the step stands)."""
        if self.retries <= 0:
            return 0
        return offer_missed_rows(
            qpos,
            self.qadr_a,
            self.qadr_b,
            self.pos0_a,
            self.pos0_b,
            self.rest,
            self.K,
            self.eligible,
            self.predicted,
            self.start_stretch,
            self.start_turn,
            MISSED_STRETCH_TOL_M,
            self.retry_energy,
            self.ids,
            self._range,
            self._solref,
            self._end_stretch,
        )
