"""Closure and re-opening about a cylinder-like target's axis, and the cylinder's far face (the distal plane)."""

from __future__ import annotations

import numpy as np

from netsim.metrics.capture.outcome import _first
from netsim.metrics.capture.track import TargetTrack

AXIS_ALIGNMENT_DEG = 10.0  # closure is defined for a cylinder whose axis is this close to the ejection direction


def _cylinder_axes(track: TargetTrack, T: int, d: np.ndarray):
    """(unit axis pointing along the shot [T, 3], centre [T, 3], aligned [T]) of the bounding cylinder."""
    cyl = track.cylinder
    assert cyl is not None, "the callers check for a cylinder"
    axis = np.einsum("tij,j->ti", track.R[:T], np.asarray(cyl["axis"], float))
    axis /= np.linalg.norm(axis, axis=1, keepdims=True)
    centre = np.einsum("tij,j->ti", track.R[:T], np.asarray(cyl["centre_m"], float)) + track.c[:T]
    along = axis @ d
    aligned = np.abs(along) >= np.cos(np.deg2rad(AXIS_ALIGNMENT_DEG))
    return axis * np.where(along < 0, -1.0, 1.0)[:, None], centre, aligned


def _cylinder_face_distance(track: TargetTrack, t: np.ndarray, d: np.ndarray):
    """[T] the offset along d of the cylinder's far face (its farthest rim point), NaN where the axis is
    not along the shot; None without a cylinder."""
    if track.cylinder is None:
        return None
    T = len(t)
    axis, centre, aligned = _cylinder_axes(track, T, d)
    cos = np.clip(axis @ d, -1.0, 1.0)
    far = (
        centre @ d
        + 0.5 * float(track.cylinder["length_m"]) * cos
        + float(track.cylinder["radius_m"]) * np.sqrt(1 - cos**2)
    )
    return np.where(aligned, far, np.nan)


def _closure(track: TargetTrack, pc: np.ndarray, t: np.ndarray, d: np.ndarray) -> dict:
    """Closure and re-opening about a cylinder-like target's axis (None where it does not apply)."""
    cyl = track.cylinder
    if cyl is None:
        return {"closure_s": None, "reopening_s": None, "closure_applicable": False}
    T = len(t)
    axis, centre, aligned = _cylinder_axes(track, T, d)
    rel = pc - centre[:, None, :]  # [T, 4, 3]
    h = np.einsum("tci,ti->tc", rel, axis)
    rho = np.linalg.norm(rel - h[..., None] * axis[:, None, :], axis=2)
    R = float(cyl["radius_m"])
    beyond_face = (h > 0.5 * float(cyl["length_m"])).all(axis=1)
    closed = aligned & beyond_face & (rho < 0.5 * R).all(axis=1)
    closure = _first(t, closed)
    reopening = None
    if closure is not None:
        reopening = _first(t, (t > closure) & aligned & (rho > R).all(axis=1))
    return {"closure_s": closure, "reopening_s": reopening, "closure_applicable": bool(aligned.all())}
