"""Capture metrics of a run with a target (metrics.md "Capture"; model.md §12), from its log.

Event times are sample times (resolution: ``output.period``):
- ``first_contact_s``: the first sample with a node touching the target;
- ``closure_s``: the first sample with all four corner masses within R/2 of the cylinder's axis and
  beyond its distal face (the face the net reaches last);
- ``reopening_s``: after closure, the first sample with all four corner masses farther than R from
  the axis;
- ``beyond_distal_s``: the intervals [start, end] with all four corner masses beyond the distal plane.
None where the event does not happen. Also: the largest number of simultaneous node-target and
node-node contacts, and the peak normal and friction forces on the chosen nodes (thesis numbers;
model.md S4: node 15 on the top face, node 9 on the lateral one).
"""
from __future__ import annotations

import numpy as np

from netsim.contact.geometry import Cylinder
from netsim.log.reader import RunLog

REPORTED_NODES = (15, 9)  # thesis numbers (S4)


def _first(t: np.ndarray, mask: np.ndarray):
    idx = np.flatnonzero(mask)
    return float(t[idx[0]]) if idx.size else None


def _intervals(t: np.ndarray, mask: np.ndarray) -> list[list[float]]:
    out, start = [], None
    for ti, m in zip(t, mask):
        if m and start is None:
            start = float(ti)
        elif not m and start is not None:
            out.append([start, float(prev)])
            start = None
        prev = ti
    if start is not None:
        out.append([start, float(t[-1])])
    return out


def capture_metrics(log: RunLog, ejection_direction=(0.0, 0.0, -1.0)) -> dict:
    tg = log.topology["target"]
    cyl = Cylinder(tuple(tg["centre_m"]), float(tg["radius_m"]), float(tg["height_m"]))
    c = log.contact
    t = log.t
    corners = np.flatnonzero(np.asarray(log.topology["is_corner_mass"], bool))
    pc = log.pos[:, corners]
    rho = cyl.axial_radius(pc)                                     # [T, 4]
    beyond = cyl.beyond_distal_face(pc, ejection_direction).all(axis=1)
    closed = beyond & (rho < 0.5 * cyl.radius).all(axis=1)
    closure = _first(t, closed)
    reopening = None
    if closure is not None:
        reopening = _first(t, (t > closure) & (rho > cyl.radius).all(axis=1))
    n = c["normal_force_N"].shape[1]
    out = {
        "first_contact_s": _first(c["t"], c["target_contacts"] > 0),
        "closure_s": closure,
        "reopening_s": reopening,
        "beyond_distal_s": _intervals(t, beyond),
        "max_target_contacts": int(c["target_contacts"].max(initial=0)),
        "max_node_contacts": int(c["node_contacts"].max(initial=0)),
        "contact_samples": int(np.count_nonzero(c["target_contacts"] > 0)),
    }
    for node in REPORTED_NODES:
        if node <= n:
            out[f"node_{node}_max_normal_force_N"] = float(c["normal_force_N"][:, node - 1].max(initial=0.0))
            out[f"node_{node}_max_friction_force_N"] = float(c["friction_force_N"][:, node - 1].max(initial=0.0))
    return out
