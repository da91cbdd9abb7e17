"""A cord through rings (docs/models/closing.md#cords-and-rings), a component: a tension-only elastic line through an ordered list
of ring points on bodies, ending on a winch's drum site or a fixed point.

Design. A MuJoCo spatial tendon routed through sites is exactly a frictionless cord through eyelets:
it has one length, the sum of its segments, and one tension; at each intermediate site it pulls the
site's body along both adjacent segments, so a ring feels the resultant T (u_prev + u_next) and the
cord slides through it freely (netsim.verify.cords.cord_ring checks all three). The cord is
tension-only through the tendon's upper length limit: the row acts when the length exceeds the rest
length and follows the same tendon-limit law as the threads (netsim.laws.tendon_limit), with the
stiffness EA / L_rest of the whole cord and its damping.

The length the winch sets: a cord whose route starts at a winch's drum site (a site on the winch's
slider, the slide axis through the winch's port) has the segment drum -> port of length D - L_w, so
the limit l <= D + L_rest - L_w(0) holds the rest of the cord to L_rest + (L_w - L_w(0)): reeling
the drum in shortens the cord by the same length. Without a winch, :meth:`CordComponent.set_rest_length`
moves the limit directly (a programmed reel, for stands and tests).
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from netsim.components.rows import LIMIT_TENDON as _LIMIT_TENDON
from netsim.components.rows import peak_limit_force, polyline_length, row_force, tendon_length_and_rate
from netsim.laws.tendon_limit import elastic_energy, spring_energy_at_force, thread_solver_parameters
from netsim.lifecycle import Component, SceneParts


@dataclass(frozen=True)
class CordDesign:
    """A cord: ``route`` the site names in order (start, rings..., end); ``rest_length`` [m] the cord's
    unstretched length between its ends (plus ``length_offset`` [m], the drum segment's length
    allowance when the route starts on a winch's drum site); ``axial_stiffness`` EA [N];
    ``damping_ratio`` of the cord's axial mode on the ring masses [-]."""

    route: tuple[str, ...]
    rest_length: float
    axial_stiffness: float
    damping_ratio: float = 0.5
    length_offset: float = 0.0
    width: float = 0.003  # drawing width [m]
    perimeter_from: int = 0  # route index where the part along the mouth begins (the PD law's d)


class CordComponent(Component):
    """A cord through rings. Args: design: :class:`CordDesign`; law: the thread law ('implicit',
    'predictive' or 'explicit'; a cord is never predicted: 'predictive' maps like 'implicit');
    timestep h [s]; prefix: MJCF namespace (``<prefix>cord``)."""

    kind = "cord"

    def __init__(self, design: CordDesign, law: str, timestep: float, prefix: str = "", winch=None):
        self.design, self.law, self.h, self.prefix = design, law, timestep, prefix
        self.winch = winch  # a WinchComponent whose drum reels this cord, or None (fixed ends)
        if len(design.route) < (1 if winch is not None else 2):
            raise ValueError("a cord needs two ends: a winch or a fixed point, and its end point")
        self.rest_length = float(design.rest_length)
        self.peak_tension = 0.0  # N since the last sample

    @property
    def route(self) -> tuple[str, ...]:
        """Every site of the tendon: on a winch, its drum site and its exit site first."""
        if self.winch is None:
            return self.design.route
        from netsim.components.winch import DRUM_SITE

        return (self.winch.name(DRUM_SITE), self.winch.exit_site, *self.design.route)

    @property
    def _offset(self) -> float:
        """Tendon length minus the cord's own length, at L_w(0): the drum segment D - L_w(0)."""
        if self.winch is None:
            return self.design.length_offset
        return self.winch.drum_offset - self.winch.initial_length

    @property
    def tendon_name(self) -> str:
        return f"{self.prefix}cord"

    # ------------------------------------------------------------------ build
    def add_to_spec(self, spec: mujoco.MjSpec, parts: SceneParts) -> None:
        d = self.design
        t = spec.add_tendon(
            name=self.tendon_name,
            limited=mujoco.mjtLimited.mjLIMITED_TRUE,
            range=[0.0, d.rest_length + self._offset],
            width=d.width,
            rgba=(0.85, 0.2, 0.2, 1.0),
        )
        for site in self.route:
            t.wrap_site(site)

    def after_compile(self, model: mujoco.MjModel) -> None:
        self._map(model)

    def _map(self, model: mujoco.MjModel, rest_length: float | None = None) -> None:
        k = model.tendon(self.tendon_name).id
        w = model.tendon_invweight0[k]
        K = self.design.axial_stiffness / (rest_length or self.rest_length)
        C = 2.0 * self.design.damping_ratio * np.sqrt(K / w)  # critical-damping scale on the cord's own inertia 1/w
        law = "implicit" if self.law == "predictive" else self.law
        solref, solimp = thread_solver_parameters(law, np.array([K]), np.array([C]), np.array([w]), self.h)
        model.tendon_solref_lim[k] = solref[0]
        model.tendon_solimp_lim[k] = solimp[0]
        # a soft row (impedance clamped to 0) follows the explicit law even when the implicit one is asked
        self.row_is_implicit = law == "implicit" and solimp[0, 0] > 0.0

    def bind(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        self.model, self.data = model, data
        self.tendon = model.tendon(self.tendon_name).id
        # the cord's own points: from its exit (a winch's exit site) to its end
        own = self.route[1:] if self.winch is not None else self.route
        self.site_ids = np.array([model.site(s).id for s in own])

    # ------------------------------------------------------------------ state
    def length(self) -> float:
        """The cord's length now from its exit to its end, the sum of its segments [m] (MuJoCo's
        tendon length at the last mj_forward or step, less the drum segment)."""
        drum = self.winch.drum_offset - self.winch.length if self.winch is not None else self.design.length_offset
        return float(self.data.ten_length[self.tendon]) - drum

    def current_rest_length(self) -> float:
        """The rest length the winch (or a programmed reel) sets now [m]."""
        if self.winch is None:
            return self.rest_length
        return self.design.rest_length + (self.winch.length - self.winch.initial_length)

    def perimeter_length(self) -> float:
        """The cord's length along the mouth, from route point ``perimeter_from`` to its end [m]."""
        return polyline_length(self.data.site_xpos, self.site_ids, self.design.perimeter_from)

    def segment_lengths(self) -> np.ndarray:
        """[S] the lengths of the route's segments [m], from the sites' current positions."""
        p = self.data.site_xpos[self.site_ids]
        return np.linalg.norm(np.diff(p, axis=0), axis=1)

    def tension(self) -> float:
        """The cord's tension in the last step [N] (0 when slack)."""
        d = self.data  # one limit row per cord
        return row_force(d.efc_force, d.efc_type, d.efc_id, _LIMIT_TENDON, self.tendon)

    def take_up_to(self, tension: float) -> float:
        """How far the drum can reel in over the coming step before this cord's elastic tension reaches
        ``tension`` [m] (negative: the cord is stretched beyond it already): the tendon's limit plus the
        stretch tension / (EA / L), less its length at the end of the step if the drum stood still (the
        rings keep their speed). A cord on a winch only (the drum segment is in the tendon: reeling in
        by dL lengthens it by dL)."""
        m, d = self.model, self.data
        length, own_rate = tendon_length_and_rate(
            d.ten_length,
            d.ten_J,
            m.ten_J_rowadr,
            m.ten_J_rownnz,
            m.ten_J_colind,
            self.tendon,
            d.qvel,
            self.h,
            self.winch.dadr,
        )
        stiffness = self.design.axial_stiffness / self.current_rest_length()
        return float(m.tendon_range[self.tendon, 1]) + tension / stiffness - (length + self.h * own_rate)

    def set_rest_length(self, rest_length: float) -> None:
        """Reel the cord to ``rest_length`` [m] directly (a programmed reel; a winch does it through its
        drum instead). The stiffness EA / L follows."""
        self.rest_length = float(rest_length)
        self.model.tendon_range[self.tendon, 1] = self.rest_length + self.design.length_offset
        self._map(self.model)

    def after_step(self, engine) -> None:
        d = self.data  # one limit row per cord: its force is the tension (the net's compiled peak kernel)
        self.peak_tension = peak_limit_force(
            d.efc_force, d.efc_type, d.efc_id, _LIMIT_TENDON, self.tendon, self.tendon + 1, self.peak_tension
        )

    def before_sample(self, engine) -> None:
        if self.winch is not None:  # the cord's stiffness EA / L follows the reeled length (once a sample)
            self._map(self.model, self.current_rest_length())

    def length_now(self, engine) -> float:
        """The cord's length from its exit to its end at the current state [m]: the polyline through its
        sites' positions now (a spatial tendon through sites is that polyline), where :meth:`length` reads
        the tendon's length at the start of the last step."""
        return polyline_length(engine.kinematics_now().site_xpos, self.site_ids, 0)

    def strain_energy(self, engine=None) -> float:
        """The cord's elastic energy [J], K = EA / L0 with L0 the current rest length, as the spring its
        row is (netsim.laws.tendon_limit):

        - an implicit row (backward Euler) holds the force f of the last step: f^2 / (2 K)
          (netsim.laws.tendon_limit.spring_energy_at_force). Neither the geometric stretch of the state
          now nor the row's stretch linearised over the step is what it stores where two ring sites
          nearly coincide (a cinched mouth): the tendon's length has a kink there, and a ring chattering
          across it read 1.7 mm of stretch at 1 N on the headline's cords (0.08 J, 1.3e-2 E0 of the books'
          rise, from nothing and gone one sample later; the linearised stretch read 1.5 mm at 1 N);
        - an explicit row pulls with K delta at the delta it finds, so it stores K delta^2 / 2 at the
          geometric stretch of the state now, with the engine (:meth:`length_now`). (The step-old length
          read a stretch of 2.6 cm on a 2.1 m cord, K 1.05e5 N/m: 35 J, while the cord's row held 3 N: a
          ring node that a contact throws across centimetres within a step, the S12 run.)"""
        rest = self.current_rest_length()
        stiffness = self.design.axial_stiffness / rest
        if self.row_is_implicit:
            return spring_energy_at_force(stiffness, self.tension())
        length = self.length() if engine is None else self.length_now(engine)
        return elastic_energy(stiffness, length - rest)

    def take_peak_tension(self) -> float:
        peak, self.peak_tension = self.peak_tension, 0.0
        return peak

    def observables(self) -> list:
        from netsim.observe import Observable, Role, scalar

        return [
            scalar("length_m", "m", lambda e: self.length(), doc="from its exit to its end"),
            scalar("rest_length_m", "m", lambda e: self.current_rest_length()),
            scalar("tension_N", "N", lambda e: self.tension()),
            scalar("peak_tension_N", "N", lambda e: self.take_peak_tension(), doc="largest since the last sample"),
            scalar("strain_energy_J", "J", lambda e: self.strain_energy(e), Role.POTENTIAL_ENERGY),
            Observable(
                "points",
                "m",
                lambda e: self.data.site_xpos[self.site_ids].copy(),
                shape=("points", 3),
                encoding="points",
                doc="the cord's route points, exit to end",
            ),
        ]

    def topology(self) -> dict:
        return {
            "route": list(self.design.route),
            "rest_length_m": self.design.rest_length,
            "axial_stiffness_N": self.design.axial_stiffness,
            "winch": self.winch.prefix if self.winch is not None else None,
        }
