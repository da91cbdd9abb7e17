"""The closing mechanism's readouts: the mouth's radius (closed below ``capture.closed_mouth_radius``),
the cords' peak tensions and the chaser's attitude excursion."""

from __future__ import annotations

import numpy as np

from netsim.log.reader import RunLog
from netsim.metrics.capture.track import TargetTrack


def mouth_radius(pos: np.ndarray, perimeter: np.ndarray) -> np.ndarray:
    """[T] the RMS distance of the perimeter knots from their centroid [m]."""
    p = pos[:, perimeter]
    return np.sqrt(np.mean(np.sum((p - p.mean(axis=1, keepdims=True)) ** 2, axis=2), axis=1))


def mouth_radius_ratio(log: RunLog, track: TargetTrack, T: int) -> np.ndarray | None:
    """[T] the perimeter knots' RMS radius over the target's bounding radius (its farthest point from
    its centre of mass); the mouth is closed below ``capture.closed_mouth_radius``. None for a net
    without a perimeter."""
    from netsim.net.topology import SquareNetTopology

    if not log.nodes_per_side:
        return None
    bounding_radius = float(np.linalg.norm(track.support, axis=1).max())
    return mouth_radius(log.pos[:T], SquareNetTopology(log.nodes_per_side).perimeter) / bounding_radius


def _closing_loads(log: RunLog, ratio: np.ndarray | None) -> dict:
    """The mouth's smallest radius (``ratio``: mouth_radius_ratio), the cords' peak tensions and the
    chaser's attitude excursion."""
    out: dict = {}
    if ratio is not None:
        out["min_mouth_radius_ratio"] = float(ratio.min())
    cords = log.instances("cord")
    if cords:
        peaks = [float(np.max(log.channel(k)["peak_tension_N"], initial=0.0)) for k in cords]
        out["max_cord_tension_N"] = max(peaks)
        out["max_cord_tension_per_cord_N"] = peaks
    if log.part("chaser") is not None:
        q = log.channel("chaser")["pose"][:, 3:]
        q = q / np.linalg.norm(q, axis=1, keepdims=True)
        dot = np.clip(np.abs(q @ q[0]), 0.0, 1.0)
        out["chaser_attitude_excursion_deg"] = float(np.degrees(2 * np.arccos(dot)).max())
    return out
