"""Where the tether is stored (docs/models/chaser_tether_winch.md#chaser): the formulas of the three spool models, in one place. SI.

``static`` (the source's model, and how space-tether deployers are built): the stored cable lies still
in the chaser and comes off the end of a non-rotating spool. The winch's inertia is the drum's own,
I_w / r_w^2 = m_w / 2; the line brings each piece of cable it picks up to its own speed. In the
continuum limit that is a momentum flux: a force rho_l v^2 on the line at the port (against pay-out),
so that a line of mass rho_l L pulled by F obeys (m + m_d + rho_l L) dv/dt = F - rho_l v^2; of the
power rho_l v^3 that force takes, half becomes the picked-up cable's kinetic energy and half is lost
(the pick-up is a perfectly inelastic capture of cable at rest, spread over the pay-out).

``split``: the same non-rotating drum, but the cable is not picked up from rest. A piece paid out at the
port is split off the line there and keeps the line's speed, as an engine that adds parts to the cable at
its end does. The line feels no pick-up force, (m + m_d + rho_l L) dv/dt = F, and the kinetic energy the
new cable brings, rho_l v^3 / 2 per unit time, enters the system with it: the tether books it as the
release transfer (``release_energy_J``), so the energy books still close.

``drum``: the cable is wound on a drum that turns with it. Its layers grow the radius,
r^2 = r_w^2 + V_stored / (pi h_w p) (p the packing fraction of the windings), and the inertia seen by
the line is I / r^2 with I = m_w r_w^2 / 2 + m_c (r_w^2 + r^2) / 2 (a solid drum plus an annulus of
wound cable). Cable leaves the rim at the rim's speed; the drum keeps its angular velocity when it
does (the piece takes its own angular momentum away), so the line's speed at the port, omega r,
falls with the radius.
"""

from __future__ import annotations

import numpy as np

SQUARE_PACKING = np.pi / 4.0  # round cable wound in square layers: the fraction of the winding volume it fills


def pickup_force(linear_density: float, payout_speed: float) -> float:
    """Force [N] on the line at the port of a static spool (> 0 pays out): -rho_l v^2 while paying out.

    Reeling in, the store stops the arriving cable itself (its momentum goes to the chaser when the
    bead is stowed); the line feels no pick-up force then."""
    return -linear_density * payout_speed * payout_speed if payout_speed > 0.0 else 0.0


def pickup_loss_rate(linear_density: float, payout_speed: float) -> float:
    """Power [W] lost in picking up cable at rest at speed v: rho_l v^3 / 2 (v > 0)."""
    return 0.5 * linear_density * max(payout_speed, 0.0) ** 3


def drum_radius(core_radius: float, height: float, packing: float, stored_volume: float) -> float:
    """Outer radius [m] of a drum of core radius r_w and height h_w holding ``stored_volume`` [m^3] of
    cable wound at packing fraction p: r^2 = r_w^2 + V / (pi h_w p)."""
    return float(np.sqrt(core_radius**2 + max(stored_volume, 0.0) / (np.pi * height * packing)))


def drum_moment_of_inertia(drum_mass: float, core_radius: float, cable_mass: float, radius: float) -> float:
    """I [kg m^2] of a solid drum (m_w r_w^2 / 2) with an annulus of wound cable from r_w to r."""
    return 0.5 * drum_mass * core_radius**2 + 0.5 * cable_mass * (core_radius**2 + radius**2)


def static_spool_inertia(drum_mass: float) -> float:
    """I_w / r_w^2 [kg] of the static spool's drum (a solid cylinder): the only inertia the line sees."""
    return 0.5 * drum_mass
