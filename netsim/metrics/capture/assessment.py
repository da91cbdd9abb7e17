"""The capture assessment of a run: every verdict of the package's modules over one log (capture_metrics)."""

from __future__ import annotations

import numpy as np

from netsim.log.reader import RunLog
from netsim.metrics.capture.closure import _closure, _cylinder_face_distance
from netsim.metrics.capture.crossings import thread_crossings
from netsim.metrics.capture.envelopment import envelopment_series
from netsim.metrics.capture.mouth import _closing_loads, mouth_radius_ratio
from netsim.metrics.capture.outcome import (
    SUFFIXED,
    _classification,
    _enclosure_verdict,
    _first,
    _intervals,
    in_contact_window,
)
from netsim.metrics.capture.thresholds import thresholds
from netsim.metrics.capture.track import TargetTrack

REPORTED_NODES = (15, 9)  # thesis numbers (S4)


def net_centre_of_mass(log: RunLog) -> np.ndarray:
    """[T, 3] the net's centre of mass (its nodes') [m]."""
    m = log.masses
    return np.einsum("n,tni->ti", m, log.pos) / m.sum()


def capture_metrics(log: RunLog, ejection_direction=(0.0, 0.0, -1.0)) -> dict:
    d = np.asarray(ejection_direction, float)
    d = d / np.linalg.norm(d)
    track = TargetTrack(log)
    contact = log.channel("target")
    T = min(track.n, len(log.t), len(contact["t_s"]))
    t = log.t[:T]
    c = {k: contact[k][:T] for k in ("target_contacts", "node_contacts", "normal_force_N", "friction_force_N")}
    pos = log.pos[:T]
    th = thresholds(log)
    corners = np.flatnonzero(np.asarray(log.topology["is_corner_mass"], bool))
    pc = pos[:, corners]  # [T, 4, 3]
    in_contact = c["target_contacts"] > 0
    # "in contact": touched within the last contact_loss_time (a running window over the samples)
    held = in_contact_window(t, in_contact, th["contact_loss_time"])

    # beyond the distal plane: a cylinder-like stage's far face where its axis is along the shot (the
    # source's "distal face"; an engine bell beyond it does not count), else the support plane
    distal = track.support_distance(d)[:T]
    distal_plane = "support plane"
    face = _cylinder_face_distance(track, t, d)
    if face is not None:
        distal = np.where(np.isfinite(face), face, distal)
        distal_plane = "cylinder face" if np.isfinite(face).all() else "cylinder face where aligned, else support plane"
    beyond = (pc @ d > distal[:, None]).all(axis=1)

    # envelopment, with the net in contact: the capture-quality index at or above the threshold (the
    # source's "the net goes around the whole debris"), or the target's centre of mass inside the nodes'
    # convex hull ('com_in_hull'); both are computed (one hull per sample), the config picks the verdict
    ratio = mouth_radius_ratio(log, track, T)
    closed = ratio < th["closed_mouth_radius"] if ratio is not None else None
    quality, com_inside = envelopment_series(log, track, pos, held, th["quality_period"], closed)
    dist = np.linalg.norm(net_centre_of_mass(log)[:T] - track.c[:T], axis=1)
    verdicts = {"com_in_hull": com_inside, "quality_index": held & (quality >= th["envelopment_threshold"] - 1e-12)}
    first_contact = _first(t, in_contact)
    out: dict = {}
    # the chosen criterion's verdicts unsuffixed; both criteria's, suffixed, so one run shows both
    for name, enveloped in verdicts.items():
        v = _classification(t, enveloped, in_contact, dist, th, first_contact)
        if closed is not None:
            v.update(_enclosure_verdict(t, enveloped & closed, th))
        out.update({f"{k}_{name}": x for k, x in v.items() if k in SUFFIXED})
        if name == th["envelopment"]:
            out.update(v)
    out.update(
        {
            "first_contact_s": first_contact,
            "envelopment_criterion": th["envelopment"],
            "max_capture_quality": float(quality.max(initial=0.0)),
            "capture_quality_at_first_contact": float(quality[int(np.argmax(in_contact))])
            if in_contact.any()
            else None,
            "beyond_distal_s": _intervals(t, beyond),
            "beyond_distal_total_s": float(sum(b - a for a, b in _intervals(t, beyond))),
            "distal_plane": distal_plane,
            "final_net_target_distance_m": float(dist[-1]) if T else None,
            "max_target_contacts": int(c["target_contacts"].max(initial=0)),
            "max_node_contacts": int(c["node_contacts"].max(initial=0)),
            "contact_samples": int(np.count_nonzero(in_contact)),
        }
    )
    out.update(_closure(track, pc, t, d))
    out.update(_closing_loads(log, ratio))
    if track.hull_planes is not None and log.topology.get("links"):
        out.update(thread_crossings(log, track, T))
    n = c["normal_force_N"].shape[1]
    for node in REPORTED_NODES:
        if node <= n:
            out[f"node_{node}_max_normal_force_N"] = float(c["normal_force_N"][:, node - 1].max(initial=0.0))
            out[f"node_{node}_max_friction_force_N"] = float(c["friction_force_N"][:, node - 1].max(initial=0.0))
    if log.part("chaser") is not None and track.hull_planes is not None:
        chaser = log.channel("chaser")["pose"][:T, :3]
        clearance = track.clearance(chaser)
        out["min_chaser_target_clearance_m"] = float(clearance.min())
        out["min_chaser_target_clearance_at_s"] = float(t[int(clearance.argmin())])
    return out
