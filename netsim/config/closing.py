"""The closing mechanisms (docs/models/closing.md)."""

from __future__ import annotations

from typing import Literal

from pydantic import Field

from netsim.config.base import ConfigModel


class ClosingConfig(ConfigModel):
    """Closing mechanism (docs/models/closing.md#cords-and-rings; netsim/components/closing.py). Cords are tension-only elastic
    lines through frictionless rings on net nodes (spatial tendons through sites).

    - ``corner``: a cord from each corner mass to the next, reeled by a winch in the corner mass;
    - ``perimeter``: the same cords interlaced with the perimeter through two attachment nodes per
      side (positions floor((Ns-1)/3) and Ns - floor((Ns-1)/3) along the side), or every side node
      (``rings: every_node``);
    - ``tether``: cords on the chaser's winch (the main tether's), each from the port through a ring at
      the net's central knot, a ring at a net corner and a ring at the side's middle knot (``rings:
      published``) or every side knot (``every_node``), fixed at the next net corner."""

    kind: Literal["none", "corner", "perimeter", "tether"] = Field("none", description="closing mechanism")
    model: Literal["cords", "source"] = Field(
        "cords",
        description="standard closures (corner, perimeter): 'cords', reeled cords through rings (netsim's "
        "model of the hardware), or 'source', the source's model: from activation a constant force source_force "
        "pulls each pair of adjacent nodes along the closing path together, and a pair that comes within "
        "source_latch_distance is latched (it never separates again)",
    )
    source_force: float = Field(
        1.0,
        gt=0,
        description="closing.model 'source': the constant pull between adjacent closing-path nodes [N]; "
        "the source does not publish it. 1 N draws a 0.5 kg corner mass with its share of the 22 m net "
        "(about 1 kg) the 11 m to the mouth's centre in about 5 s, the time the cords' 0.5 m/s reel needs for "
        "a few metres: a pull of the cords' order, well below their 50 N limit; the outcome's sensitivity to it "
        "(0.3, 1 and 3 N) is the S8/S10 table (configs/sweeps/closures.yaml, docs/notes/validation.md)",
    )
    source_latch_distance: float = Field(
        1.0,
        gt=0,
        description="closing.model 'source': adjacent closing-path nodes this close are latched: a "
        "distance constraint holds them at most as far apart as they have come since [m]",
    )
    rings: Literal["published", "every_node"] = Field(
        "published", description="ring layout along each side: the published one, or a ring at every side node"
    )
    activation: Literal["time", "contact"] = Field(
        "time", description="start reeling at activation_time, or at the first net-target contact plus activation_delay"
    )
    activation_time: float = Field(
        15.0,
        ge=0,
        description="reel-in start (activation 'time') [s]; the "
        "tether-actuated closure switches the chaser's winch to its PD law then",
    )
    activation_delay: float = Field(0.0, ge=0, description="delay after first contact (activation 'contact') [s]")
    reel_rate: float = Field(0.5, gt=0, description="standard closures: the corner winches' reel-in speed [m/s]")
    tension_limit: float = Field(
        50.0, gt=0, description="standard closures: the corner winches' motor force limit (they slip above it) [N]"
    )
    cord_radius: float = Field(1.0e-3, gt=0, description="closing cord radius [m] (EA = E pi r^2)")
    cord_young_modulus: float = Field(70e9, gt=0, description="closing cord Young's modulus [Pa]")
    cord_tensile_strength: float = Field(
        3.4e9,
        gt=0,
        description="the closing cords' tensile strength [Pa]: the breaking load is strength x pi r^2 "
        "(netsim.laws.strength). The source gives none; netsim's default is a para-aramid fibre's (Technora, "
        "whose 70 GPa and 1390 kg/m^3 are the published inputs); a knot or splice weakens a line, which the "
        "towing assessment's strength factor (capture.tow_strength_factor) covers",
    )
    cord_damping_ratio: float = Field(0.5, ge=0, description="damping ratio of a cord's axial mode [-]")
    slack: float = Field(1.0, ge=1.0, description="cord rest length over its path in the flat deployed net [-]")
    tether_line: Literal["cords", "beads"] = Field(
        "cords",
        description="tether-actuated closure: 'cords' - the closing cords are the line from the winch (the "
        "source's design: the tether runs through the central ring), no bead tether; 'beads' - the bead tether to the "
        "central knot as well, tether_slack longer than the cords over the port-centre stretch",
    )
    tether_slack: float = Field(
        0.5,
        ge=0,
        description="tether_line 'beads': how much longer the bead tether is than the cords' stretch from "
        "the port to the central knot [m] (at most the port-centre distance at t = 0)",
    )
    winch_mass: float = Field(0.1, gt=0, description="standard closures: drum mass of a corner winch [kg]")
    winch_radius: float = Field(0.02, gt=0, description="standard closures: drum radius of a corner winch [m]")
