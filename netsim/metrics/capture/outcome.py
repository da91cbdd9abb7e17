"""The outcome's state machine over the samples: event times, contact windows, envelopment, slip-off,
fly-away and the capture outcome, and the enclosure verdict (closure, escape, captured)."""

from __future__ import annotations

import numpy as np


def _first(t: np.ndarray, mask: np.ndarray):
    idx = np.flatnonzero(mask)
    return float(t[idx[0]]) if idx.size else None


def _intervals(t: np.ndarray, mask: np.ndarray) -> list[list[float]]:
    out, start, prev = [], None, None
    for ti, m in zip(t, mask):
        if m and start is None:
            start = float(ti)
        elif not m and start is not None:
            assert prev is not None, "set in the sample that set start"
            out.append([start, float(prev)])
            start = None
        prev = ti
    if start is not None:
        out.append([start, float(t[-1])])
    return out


#: the verdicts reported for both envelopment criteria (suffixed _com_in_hull and _quality_index)
SUFFIXED = (
    "envelopment_s",
    "envelopment_duration_s",
    "sufficient_for_closure",
    "slip_off_s",
    "fly_away",
    "capture_outcome",
    "closure_time_s",
    "enclosed_duration_s",
    "captured",
    "escape_s",
)


def _classification(
    t: np.ndarray, enveloped: np.ndarray, in_contact: np.ndarray, dist: np.ndarray, th: dict, first_contact
) -> dict:
    """docs/models/scenarios.md S5's classification of one envelopment verdict series: envelopment, its longest
    interval and whether it suffices for closure, slip-off, fly-away and the outcome."""
    env_iv = _intervals(t, enveloped)
    longest = max((b - a for a, b in env_iv), default=0.0)
    envelopment = _first(t, enveloped)
    # slip-off: after envelopment began, a window >= contact_loss_time without contact or envelopment
    slip_off = None
    if envelopment is not None:
        free = ~in_contact & ~enveloped & (t > envelopment)  # windows of no contact at all, net not around
        for a, b in _intervals(t, free):
            if b - a >= th["contact_loss_time"] - 1e-9:
                slip_off = a
                break
    fly_away = False
    if slip_off is not None:
        k0 = int(np.searchsorted(t, slip_off))
        k_last = int(np.searchsorted(t, t[-1] - 1.0))
        fly_away = bool(dist[-1] - dist[k0] > th["fly_away_distance"] and dist[-1] > dist[min(k_last, len(t) - 1)])
    sufficient = bool(longest >= th["closure_time_required"] - 1e-9)
    outcome = (
        "fly_away"
        if fly_away
        else "slip_off"
        if slip_off is not None
        else "enveloped_sufficient"
        if sufficient
        else "enveloped"
        if envelopment is not None
        else "contact"
        if first_contact is not None
        else "no_contact"
    )
    return {
        "envelopment_s": envelopment,
        "envelopment_duration_s": float(longest),
        "envelopment_intervals_s": env_iv,
        "sufficient_for_closure": sufficient,
        "slip_off": slip_off is not None,
        "slip_off_s": slip_off,
        "fly_away": fly_away,
        "capture_outcome": outcome,
    }


def in_contact_window(t: np.ndarray, in_contact: np.ndarray, loss_time: float) -> np.ndarray:
    """[T] "in contact": the net touched the target within the last ``loss_time`` seconds (a running
    window over the samples: knots bounce, a wrapped net's contacts come and go from step to step)."""
    last_touch = np.maximum.accumulate(np.where(in_contact, t, -np.inf))
    return t - last_touch < loss_time - 1e-9


def _enclosure_verdict(t: np.ndarray, enclosed: np.ndarray, th: dict) -> dict:
    """Closure (the first enclosed sample), how long the target stays enclosed, and whether it is
    captured (enclosed from closure to the end, gaps shorter than contact_loss_time forgiven)."""
    closure = _first(t, enclosed)
    duration, captured, escape = 0.0, False, None
    if closure is not None:
        after = (t >= closure) & ~enclosed
        for a, b in _intervals(t, after):
            if b - a >= th["contact_loss_time"] - 1e-9 or b >= t[-1]:
                escape = a
                break
        captured = escape is None
        duration = float((escape if escape is not None else t[-1]) - closure)
    return {"closure_time_s": closure, "enclosed_duration_s": duration, "captured": bool(captured), "escape_s": escape}
