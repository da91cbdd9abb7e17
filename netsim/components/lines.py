"""What every line a winch reels declares (the bead tether, the closing cords standing in for it)."""

from __future__ import annotations

from netsim.observe import Observable, scalar


def line_observables(line) -> list[Observable]:
    """The observables of any line a winch reels (the bead tether, the closing cords standing in for
    it): its span from the port, the tension at the drum, its largest tension, its shape."""
    return [
        scalar("span_m", "m", lambda e: line.deployed_length(), doc="straight distance port -> attach point"),
        scalar("winch_tension_N", "N", lambda e: line.winch_tension(), doc="the line's pull on the drum"),
        scalar("max_tension_N", "N", lambda e: line.max_tension(), doc="the line's largest tension"),
        Observable(
            "shape",
            "m",
            lambda e: line.shape(),
            shape=("points", 3),
            encoding="points",
            doc="attach point, released beads, port",
        ),
    ]
