"""Named verification cases (``netsim verify``): each returns measured against expected values."""

from __future__ import annotations

from collections.abc import Callable

from netsim.verify.bending import bending_zero_equivalence, cantilever
from netsim.verify.cable import (
    cable_B1,
    cable_B2,
    cable_B3,
    damped_cantilever,
    spool_pickup,
    spool_split,
    winch_B4,
    winch_drum,
)
from netsim.verify.chaser import station_keeping
from netsim.verify.checks import CaseResult, Check
from netsim.verify.cords import closing_winch, cord_ring
from netsim.verify.crossverify import crossverify_S1c
from netsim.verify.friction import friction_F1, friction_F1_johnson, friction_F2, friction_F2_johnson
from netsim.verify.orbit import cw_drift, gg_libration, jacobi
from netsim.verify.threads import hanging_mass, thread_pair

CASES: dict[str, Callable[[], CaseResult]] = {
    "thread_hanging_mass": hanging_mass,
    "thread_pair": thread_pair,
    "cable_B1": cable_B1,
    "cable_B2": cable_B2,
    "cable_B3": cable_B3,
    "winch_B4": winch_B4,
    "winch_drum": winch_drum,
    "spool_pickup": spool_pickup,
    "spool_split": spool_split,
    "damped_cantilever": damped_cantilever,
    "cord_ring": cord_ring,
    "closing_winch": closing_winch,
    "friction_F1": friction_F1,
    "friction_F2": friction_F2,
    "friction_F1_johnson": friction_F1_johnson,
    "friction_F2_johnson": friction_F2_johnson,
    "cantilever": cantilever,
    "bending_zero_equivalence": bending_zero_equivalence,
    "cw_drift": cw_drift,
    "jacobi": jacobi,
    "gg_libration": gg_libration,
    "station_keeping": station_keeping,
    "crossverify_S1c": crossverify_S1c,  # several minutes
}


def run_cases(names: list[str]) -> dict[str, CaseResult]:
    return {name: CASES[name]() for name in names}


__all__ = ["CASES", "CaseResult", "Check", "run_cases"]
