"""The target, its convex decomposition, the contact laws and the capture assessment (docs/models/targets.md, contact.md, capture.md)."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from netsim.config.base import ConfigModel


class DecompositionConfig(ConfigModel):
    """CoACD parameters of a mesh target's convex decomposition (netsim/targets/decompose.py). Unset
    fields take the asset's values (its target.yaml), then CoACD's defaults."""

    threshold: float | None = Field(
        None, gt=0, le=1, description="concavity threshold: smaller gives more, tighter hulls [-]"
    )
    max_convex_hull: int | None = Field(None, description="largest number of hulls (-1: no limit) [-]")
    preprocess_mode: Literal["auto", "on", "off"] | None = Field(None, description="manifold pre-processing")
    preprocess_resolution: int | None = Field(None, ge=10, description="pre-processing voxel resolution [-]")
    resolution: int | None = Field(None, ge=100, description="sampling resolution of the concavity metric [-]")
    mcts_nodes: int | None = Field(None, ge=1, description="tree-search nodes [-]")
    mcts_iterations: int | None = Field(None, ge=1, description="tree-search iterations [-]")
    mcts_max_depth: int | None = Field(None, ge=1, description="tree-search depth [-]")
    decimate: bool | None = Field(None, description="decimate each hull to max_ch_vertex vertices")
    max_ch_vertex: int | None = Field(
        None,
        ge=4,
        le=1000,
        description="largest vertex count of one hull (also MuJoCo's maxhullvert): bounds the narrow-phase cost [-]",
    )
    seed: int | None = Field(None, ge=0, description="CoACD's random seed (the result is deterministic for a seed) [-]")
    solid: Literal["reachable", "mesh"] | None = Field(
        None,
        description="what is decomposed: 'reachable' (default), the solid a net can reach, the mesh with its "
        "enclosed cavities filled and its openings kept (netsim/targets/reachable.py), or 'mesh', the mesh as drawn "
        "(a thin-walled stage comes out as slabs of its wall, with a seam between every two)",
    )
    probe_radius: float | None = Field(
        None,
        gt=0,
        description="solid 'reachable': the radius of the probe that explores the outside; openings "
        "narrower than about twice it are closed, concave corners rounded to it (default 0.05) [m]",
    )
    voxel_size: float | None = Field(
        None,
        gt=0,
        description="solid 'reachable': the voxel grid's spacing (default: "
        "the spacing that fills the mesh's bounding box with 6 million voxels) [m]",
    )
    refit_band: float | None = Field(
        None,
        gt=0,
        description="solid 'reachable': how far outside a part the mesh's "
        "points still refit its hull (default two voxels) [m]",
    )
    slab_threshold: float | None = Field(
        None,
        gt=0,
        le=1,
        description="solid 'reachable': CoACD's concavity threshold for the slabs that are not convex "
        "(an open rim, an engine in its skirt); default the threshold above [-]",
    )
    convex_tolerance: float | None = Field(
        None,
        gt=0,
        description="solid 'reachable': how deep a slab's hull may reach into the space a net can reach "
        "and still be one convex hull (default two voxels) [m]",
    )


class TargetConfig(ConfigModel):
    """The capture target (docs/models/targets.md#target-bodies).

    ``cylinder``: a fixed, infinitely massive cylinder with its axis along z (scenario S4); its top,
    lateral and bottom faces (and rims) are contact surfaces; both engines.
    ``rigid``: a rigid body from a mesh, free (tumbling) or fixed, colliding through the convex hulls of
    its CoACD decomposition (MuJoCo engine): a shipped asset (``asset``, a folder of scenes/) or the
    user's mesh (``mesh``). Mass properties: the asset's published values, or ``mass``/``inertia``/
    ``centre_of_mass`` given here, or the true mesh and ``density``. Pose and velocities are those of
    the centre of mass, in the net frame (stowed net centred at the origin in z = 0, ejected to -z)."""

    kind: Literal["none", "cylinder", "rigid"] = Field("none", description="target type: 'none', 'cylinder' or 'rigid'")
    radius: float = Field(1.0, gt=0, description="R, cylinder radius [m] (cylinder)")
    height: float = Field(2.0, gt=0, description="H, cylinder height [m] (cylinder)")
    centre: tuple[float, float, float] = Field(
        (0.0, 0.0, -2.0),
        description="centre of the cylinder in the net frame (stowed net centred at the "
        "origin in z = 0, ejected towards -z) [m] (cylinder)",
    )
    asset: str | None = Field(
        None,
        description="rigid: a shipped target (a folder of scenes/: zenit2, apollo_stage, "
        "envisat, asteroid_bennu_like) or the path of a folder holding a target.yaml",
    )
    mesh: str | None = Field(
        None,
        description="rigid: the user's mesh (OBJ, STL or PLY, metres, body frame), "
        "instead of an asset; relative paths are relative to the config file",
    )
    mass: float | None = Field(
        None, gt=0, description="rigid: mass [kg]; default the asset's, else density x mesh volume"
    )
    centre_of_mass: tuple[float, float, float] | None = Field(
        None, description="rigid: centre of mass in the body (mesh) frame [m]; default the asset's, else the mesh's"
    )
    inertia: tuple[float, float, float, float, float, float] | None = Field(
        None,
        description="rigid: inertia about the centre of mass in body axes (Ixx, Iyy, Izz, Ixy, Ixz, Iyz) "
        "[kg m^2]; default the asset's, else the mesh's at the given mass",
    )
    density: float | None = Field(
        None, gt=0, description="rigid: density of a mesh without published mass properties [kg/m^3]"
    )
    material: Literal["aluminium", "rock"] | None = Field(
        None,
        description="target material: E, nu, and the friction and restitution of its pairs "
        "(netsim/contact/materials.py); default the asset's, else aluminium",
    )
    position: tuple[float, float, float] = Field(
        (0.0, 0.0, -10.0), description="rigid: centre of mass in the net frame at t = 0 [m]"
    )
    orientation_deg: tuple[float, float, float] = Field(
        (0.0, 0.0, 0.0),
        description="rigid: body attitude at t = 0 as Euler angles, rotations about the body's "
        "x, then new y, then new z (MuJoCo's 'xyz') [deg]",
    )
    velocity: tuple[float, float, float] = Field((0.0, 0.0, 0.0), description="rigid: centre-of-mass velocity [m/s]")
    angular_velocity_deg_s: tuple[float, float, float] = Field(
        (0.0, 0.0, 0.0), description="rigid: angular velocity at t = 0, net (world) frame [deg/s]"
    )
    fixed: bool = Field(False, description="rigid: fix the body in space (validation cases)")
    seam_overlap: float = Field(
        0.0,
        ge=0,
        le=0.1,
        description="rigid: extrude every hull across each face it shares with a neighbour (a cut "
        "plane of the decomposition) by up to this much, staying inside the original hulls, so that neighbours "
        "overlap and a node or thread pressed into a seam is pushed out of the surface, not squeezed sideways "
        "between two hulls (netsim/targets/seams.py; 0: the hulls as decomposed) [m]",
    )
    decomposition: DecompositionConfig = Field(default_factory=DecompositionConfig)
    young_modulus: float | None = Field(
        None, gt=0, description="E_T, target Young's modulus [Pa]; default the material's (aluminium 69 GPa)"
    )
    poisson_ratio: float | None = Field(
        None, ge=0, lt=0.5, description="nu_T, target Poisson ratio [-]; default the material's"
    )

    @model_validator(mode="after")
    def _rigid_has_a_shape(self) -> TargetConfig:
        if self.kind == "rigid":
            if (self.asset is None) == (self.mesh is None):
                raise ValueError("a rigid target needs exactly one of target.asset or target.mesh")
            if self.mesh is not None and self.mass is None and self.density is None:
                raise ValueError("target.mesh needs target.mass (with inertia) or target.density")
        return self


class CaptureConfig(ConfigModel):
    """Thresholds of the capture assessment (docs/models/metrics.md "Capture"; netsim/metrics/capture/)."""

    closure_time_required: float = Field(
        10.0, gt=0, description="an envelopment at least this long is 'sufficient for closure' [s]"
    )
    contact_loss_time: float = Field(
        1.0,
        gt=0,
        description="slip-off: after envelopment, no net-target contact and the target outside the net "
        "for at least this long [s]",
    )
    fly_away_distance: float = Field(
        2.0,
        gt=0,
        description="fly-away: after slip-off, the net's centre of mass recedes from the target's by "
        "more than this, and is still receding at the end [m]",
    )
    closed_mouth_radius: float = Field(
        1.0,
        gt=0,
        description="the mouth counts as closed when the RMS distance of the perimeter knots from their "
        "centroid is below this multiple of the target's bounding radius (its farthest point from its CoM) [-]",
    )
    envelopment: Literal["com_in_hull", "quality_index"] = Field(
        "quality_index",
        description="envelopment criterion (with the net in contact): 'quality_index', the share "
        "of the target's surface inside the nodes' convex hull and on the bag's side of the mouth is at least "
        "envelopment_threshold (the source's 'the net goes around the whole debris'); 'com_in_hull', the target's "
        "centre of mass inside the nodes' convex hull (the reference metrics' example, docs/models/capture.md)",
    )
    envelopment_threshold: float = Field(
        0.8,
        gt=0,
        le=1,
        description="'quality_index' envelopment: the smallest share of the target's surface "
        "(area-weighted) inside the net [-]. From the 26 S5 logs re-classified at 0.5-0.95 (docs/notes/validation.md): "
        "0.5 classifies every case as the CoM criterion does; 0.75, 0.8 and 0.9 change the same 5 (a plateau: the "
        "net holds too little of the stage in them); 0.95 changes 9. 0.8 lies inside the plateau",
    )
    quality_period: float = Field(
        0.1,
        gt=0,
        description="the capture-quality index is computed this often, and held between (its event "
        "times resolve to this) [s]: it tests every target surface sample against every facet of the net's hull, "
        "the capture metrics' largest cost (BENCHMARKS.md); the CoM criterion is evaluated at every sample",
    )
    tow_strength_factor: float = Field(
        3.0,
        ge=1,
        description="towing (a scheduled burn after capture, netsim.metrics.tow): a tow is safe only if every "
        "line's breaking load is at least this multiple of its peak tension [-] (netsim's choice: a usual design "
        "factor for ropes and tethers, which also covers a knot's loss of strength)",
    )
    tow_keep_out_distance: float = Field(
        2.5,
        gt=0,
        description="towing: a tow is safe only if the chaser's centre stays at least this far from the "
        "target's hulls, through the burn and after cut-off [m] (netsim's choice: the 1.5 m chaser's 1.3 m "
        "half-diagonal and a 1.2 m margin)",
    )


class ContactConfig(ConfigModel):
    """Compliant contact and friction (docs/models/contact.md#normal-force), used when a target is present. Materials: the
    net threads (E_net of ``net``, ``net_poisson_ratio``), the aluminium corner masses and the target."""

    normal_model: Literal[
        "kelvin_voigt", "hunt_crossley", "herbert_mcwhannell", "lee_wang", "lankarani_nikravesh", "zhang_sharf"
    ] = Field("hunt_crossley", description="normal-force model (the MuJoCo engine runs kelvin_voigt only)")
    friction: Literal["none", "bristle", "bristle_undamped", "johnson"] = Field(
        "bristle",
        description="node-target friction: none, damped bristle, undamped bristle (c_br = 0) or "
        "Johnson micro-slip (the MuJoCo engine: Coulomb with the kinetic mu_k = mu_s / static_to_kinetic "
        "for any of them but none; the reference engine resolves each law)",
    )
    node_node: bool = Field(False, description="frictionless sphere contacts between all pairs of nodes")
    hertz_divisor: float = Field(
        10.0, ge=1, description="divide Hertz stiffnesses by this, the source's lumping correction (1: pure Hertz) [-]"
    )
    net_poisson_ratio: float = Field(0.36, ge=0, lt=0.5, description="nu_net [-]")
    net_shear_modulus: float = Field(
        2.9e9,
        gt=0,
        description="G_net, the knots' shear modulus in Johnson's micro-slip (the published material value; a "
        "braid is not isotropic, and E_net / (2 (1 + nu_net)) would give 25.7 GPa) [Pa]",
    )
    corner_mass_young_modulus: float = Field(69e9, gt=0, description="E_CM, corner-mass (aluminium) modulus [Pa]")
    corner_mass_poisson_ratio: float = Field(0.33, ge=0, lt=0.5, description="nu_CM [-]")
    restitution_slope_al_al: float = Field(
        0.25, ge=0, description="alpha_c of corner mass-target and corner-corner contacts (e = 1 - alpha_c v0) [s/m]"
    )
    restitution_slope_al_net: float = Field(
        0.05, ge=0, description="alpha_c of net knot-target and knot-corner contacts [s/m]"
    )
    restitution_slope_net_net: float = Field(0.05, ge=0, description="alpha_c of knot-knot contacts [s/m]")
    static_friction_al_al: float = Field(0.42, ge=0, description="mu_s, corner mass on an aluminium target [-]")
    static_friction_al_net: float = Field(0.19, ge=0, description="mu_s, net knot on an aluminium target [-]")
    static_friction_rock: float = Field(
        0.2,
        ge=0,
        description="mu_s of a rock target against knots and corner masses "
        "(docs/models/targets.md#target-bodies: rock-net = rock-Al = 0.2) [-]",
    )
    restitution_slope_rock_net: float = Field(
        0.05,
        ge=0,
        description="alpha_c of knot-rock contacts; netsim's choice (the spec gives none): the knot's "
        "value against aluminium [s/m]",
    )
    restitution_slope_rock_al: float = Field(
        0.25, ge=0, description="alpha_c of corner mass-rock contacts; netsim's choice: the Al-Al value [s/m]"
    )
    static_to_kinetic: float = Field(1.25, ge=1, description="mu_s / mu_k [-]")
    bristle_stiffness: float = Field(1.05e8, gt=0, description="k_br [N/m]")
    bristle_damping: float = Field(206.0, ge=0, description="c_br of the damped bristle [N s/m]")
    stick_velocity: float = Field(1e-3, gt=0, description="v_d, stick/slip velocity threshold [m/s]")
    mujoco_law: Literal["resolved", "implicit"] = Field(
        "resolved",
        description="how the MuJoCo engine realises the linear contact law at its step "
        "(netsim/contact/pairs.py, pair_solver_parameters): 'resolved' caps the stiffness so an impact spans "
        "several steps and keeps the restitution (right at any step; penetration ~ v0 h / resolved_omega_h), "
        "'implicit' keeps k_c as a backward-Euler row (exact as h -> 0, close to inelastic when "
        "sqrt(k_c/m) h >> 1)",
    )
    skin_law: Literal["resolved", "implicit"] = Field(
        "implicit",
        description="the threads' collision skin's contact law (net.thread_contact 'skin'): 'implicit', the "
        "material's k_c as a backward-Euler row (a taut thread sinks ~2T/k_c: 0.5 mm on S9b's panel; the restitution "
        "of a thread's impact is the step's), or 'resolved' as the knots' (its stiffness capped for a knot's impact, "
        "221 N/m on S9b: its 60 N threads cut through the 0.12 m panel) [-]",
    )
    skin_reach_speed: float = Field(
        0.0,
        ge=0,
        description="the threads' skin (net.thread_contact 'skin', contact.skin_law 'implicit'): a skin-hull "
        "contact is found up to this speed times the step before it touches (MuJoCo's flex margin), and its row "
        "is the implicit law's at the true separation, so it pushes only in a step that would carry the thread "
        "in, and then stops it at the surface. 0: a contact is found once the thread has sunk in, up to its "
        "approach speed times the step, and the next step's stiff row throws it back out: a taut thread across "
        "a curved hull rattles on it, up to 2.5 mm deep on the headline (docs/notes/cable_net.md, 'Speculative skin "
        "contacts') [m/s]",
    )
    section_point_law: Literal["skin", "knots"] = Field(
        "skin",
        description="the contact law of a cable net's section points' spheres (net.model 'cable' with the "
        "skin): 'skin', the threads' own (contact.skin_law): a section point is a point of its thread, and with the "
        "knots' soft row its sphere sinks under a load until the skin's single capsule-mesh contact takes the load and "
        "rocks along the section, feeding it energy (docs/notes/cable_net.md, 'The skin at a seam, re-measured'); "
        "'knots', the knots' (contact.mujoco_law) [-]",
    )
    resolved_omega_h: float = Field(
        0.3,
        gt=0,
        le=0.6,
        description="'resolved' law: largest sqrt(k/m) h of a contact [-] (0.3: an impact lasts >= 10 steps)",
    )
    linear_reference_speed: float = Field(
        2.0,
        gt=0,
        description="impact speed v_ref that sizes the linear model: delta_max of an undamped Hertz "
        "impact at v_ref, and xi giving e = 1 - alpha_c v_ref [m/s]",
    )
