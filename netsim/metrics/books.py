"""The whole system's momentum and energy books, from what the components declared (one place).

Every run logs the engine's books (component ``system``: kinetic energy of every body, linear
momentum, gravity's potential, the work of the constraint and of the smooth forces) and each
component's energies with their roles (netsim.observe.Role). From them:

- work-energy balance: KE - KE0 = W_constraint + W_smooth + W_residual + sum(transfer_energy), W_residual the
  work of a primal solver's unconverged residual (netsim.sim.engine; 0 under pgs). Semi-implicit Euler
  satisfies it exactly step by step (netsim.sim.engine.step_work), so its error is round-off plus what
  a component failed to book;
- mechanical energy: E = KE + sum(potential_energy) - sum(supplied_work) - sum(loss_work)
  - sum(transfer_energy). Damping only takes energy out, so E never rises: its largest rise measures
  energy created by the numerics (the contacts' springs are a potential: docs/notes/validation.md);
- momentum: p(t) - p(0), when nothing anchors the system to the world and there is no gravity.
"""

from __future__ import annotations

import numpy as np

from netsim.log.reader import RunLog
from netsim.observe import Role


def _sum_role(log: RunLog, role: Role, n: int) -> np.ndarray:
    total = np.zeros(n)
    for key, name in log.declared(role.value):
        total += log.channel(key)[name][:n]
    return total


def mechanical_energy(log: RunLog) -> np.ndarray:
    """[T] KE + potentials - supplied work - loss work - transfer energy [J] (see the module)."""
    sysb = log.channel("system")
    n = len(sysb["kinetic_energy_J"])
    return (
        sysb["kinetic_energy_J"]
        + _sum_role(log, Role.POTENTIAL_ENERGY, n)
        - _sum_role(log, Role.SUPPLIED_WORK, n)
        - _sum_role(log, Role.LOSS_WORK, n)
        - _sum_role(log, Role.TRANSFER_ENERGY, n)
    )


def momentum_conserved(log: RunLog, gravity_free: bool) -> bool:
    """Whether the system's momentum should stay constant: no gravity and nothing anchored."""
    return gravity_free and not any(r.get("anchored") for r in log.parts.values())


def energy_books(log: RunLog, gravity_free: bool = True) -> dict:
    """Balance error, largest mechanical-energy rise and energy dissipated, relative to the net's initial
    kinetic energy E0 (its largest, for a net that starts at rest; ``energy_scale_J``); the momentum drift
    relative to the net's momentum scale max(|p0|, sum m |v0|)."""
    sysb = log.channel("system")
    ke = sysb["kinetic_energy_J"]
    n = len(ke)
    out: dict = {}
    if n < 2:
        return out
    # the net's own initial kinetic energy is the scale: a tumbling target's or the chaser's would
    # dilute an error the net makes (a 2 t stage spinning holds far more than the shot net)
    net_ke = log.channel("net")["kinetic_energy_J"]
    E0 = float(net_ke[0])
    if "resumed_at_s" in log.metadata:
        # a run resumed after a capture: the net's kinetic energy at that instant is arbitrary (a net at
        # rest on the stage); the whole system's largest is the phase's own scale
        E0 = float(ke.max())
    elif E0 <= 0:  # a net dropped from rest (S9b): its largest kinetic energy is the scale
        E0 = float(net_ke[:n].max())
    out["energy_scale_J"] = E0
    transfer = _sum_role(log, Role.TRANSFER_ENERGY, n)
    if E0 > 0:
        # works since the first sample (a resumed run's log starts with the works of its first part)
        # a primal solver's residual (cg, newton) is a force that acted; logs from before it was booked have none
        residual = sysb.get("solver_residual_work_J")
        residual = np.zeros(n) if residual is None else residual[:n] - residual[0]
        work = sysb["constraint_work_J"] + sysb["smooth_work_J"] + transfer
        work = work - work[0] + residual
        out["solver_residual_work_rel"] = float(np.abs(residual).max() / E0)
        mech = mechanical_energy(log)
        out["energy_balance_rel_error"] = float(np.abs(ke - ke[0] - work).max() / E0)
        out["mechanical_energy_max_rise_rel"] = float((mech - np.minimum.accumulate(mech)).max() / E0)
        out["energy_dissipated_rel"] = float((mech[0] - mech[-1]) / E0)
        supplied = _sum_role(log, Role.SUPPLIED_WORK, n)
        out["supplied_work_J"] = float(supplied[-1] - supplied[0])
    if momentum_conserved(log, gravity_free):
        p = sysb["momentum_Ns"]
        scale = max(float(np.linalg.norm(p[0])), float(np.sum(log.masses * np.linalg.norm(log.vel[0], axis=1))))
        out["momentum_drift_rel"] = float(np.linalg.norm(p - p[0], axis=1).max() / scale) if scale > 0 else 0.0
    else:
        out["momentum_drift_rel"] = None
    return out
