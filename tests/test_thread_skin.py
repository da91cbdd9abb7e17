"""The threads' collision skin (net.thread_contact: skin, docs/notes/cable_net.md): a lumped net shot at a thin
blade that lies between two columns of knots. With the knots alone the threads cut through it; with the
skin they are caught, no deeper than the contact law lets a knot in, and the books stay closed."""

from __future__ import annotations

import pytest

BLADE_M = (0.02, 6.0, 0.6)  # x, y, z: 2 cm thick, across the whole net, between the columns at x = -/+0.5 m
SKIN_DEPTH_TOL_M = 0.02  # the deepest point of a thread inside the blade, with the skin
#: the exact work-energy balance closes to the constraint solver's residual: 2e-11 of E0 with the skin at the
#: knots' capped stiffness, 1.5e-9 with its implicit rows (stiff: the default cg stops at 20 iterations), measured
ENERGY_BALANCE_TOL = 1e-8


@pytest.fixture(scope="module")
def blade_runs(tmp_path_factory):
    import trimesh

    from netsim import simulate
    from netsim.config_io import load_config

    root = tmp_path_factory.mktemp("blade")
    mesh = root / "blade.stl"
    trimesh.creation.box(BLADE_M).export(str(mesh))
    out = {}
    for contact in ("knots", "skin"):
        cfg = load_config(
            None,
            [
                "target.kind=rigid",
                f"target.mesh={mesh}",
                "target.fixed=true",
                "target.density=2700",
                "target.position=[0,0,-2.3]",
                "sim.duration=4",
                "sim.timestep=1e-3",
                "output.period=0.01",
                f"net.thread_contact={contact}",
            ],
        )
        from netsim.log.reader import read_log

        run = simulate(cfg, root / contact, progress=False).metrics
        log = read_log(root / contact / "run.mcap")
        knots = [not c for c in log.topology["is_corner_mass"]]
        run["net_top_z_final_m"] = float(log.pos[-1][knots, 2].max())
        out[contact] = run
    return out


BLADE_TOP_M, BLADE_BOTTOM_M = -2.3 + BLADE_M[2] / 2, -2.3 - BLADE_M[2] / 2


def test_knots_alone_let_the_threads_through(blade_runs):
    """No knot meets the blade (it lies between two columns), so the whole net passes it: every knot
    ends below the blade's bottom."""
    m = blade_runs["knots"]
    assert m["status"] == "completed", m["message"]
    assert m["max_target_contacts"] == 0 and m["threads_through_target_max"] >= 1, m
    assert m["net_top_z_final_m"] < BLADE_BOTTOM_M, m["net_top_z_final_m"]


def test_the_skin_catches_the_threads(blade_runs):
    m = blade_runs["skin"]
    assert m["status"] == "completed", m["message"]
    assert m["max_target_contacts"] > 0, "no thread touched the blade"
    # the net hangs on the blade, draped over it: its highest knot stays above the blade's bottom (the
    # sides hang lower: the knots' centroid ends below it)
    assert m["net_top_z_final_m"] > BLADE_BOTTOM_M, m["net_top_z_final_m"]
    assert m["thread_penetration_max_m"] <= SKIN_DEPTH_TOL_M, (
        f"a thread went {m['thread_penetration_max_m']:.3f} m into the blade (tolerance {SKIN_DEPTH_TOL_M} m)"
    )
    assert m["energy_balance_rel_error"] <= ENERGY_BALANCE_TOL, m["energy_balance_rel_error"]


# The headline's skin row (`python tools/contact_table.py configs/zenit.yaml -V skin -V seams` prints them):
# the implicit law's solref and impedance for its median 2.18 g knot at 2 ms, the skin's 0.5 mm radius; its knots'
# spheres (7.21 mm) with the knots' 'resolved' row
HEADLINE_SKIN_SOLREF = (-249669.06517492, -499.90939744)
HEADLINE_SKIN_IMPEDANCE = 0.999818795
HEADLINE_KNOT_ROW = ((-22500.0055, -12.739809), (0.0, 0.0, 0.001, 0.5, 2.0))
HEADLINE_KNOT_RADIUS_M = 7.21e-3
#: KE + m g z of a thread whose knots hold its skin off the face, pressed at 100 g and slid 0.9 m, may rise by this
#: share of its slide energy: the solver's residual (measured 4e-12 on mesh hulls)
PRESSED_SLIDE_ENERGY_TOL = 1e-6

#: the thread ends as netsim builds them: a lumped net's knots (their own spheres and row), a cable net's section
#: points (spheres of the skin's radius with the skin's row, contact.section_point_law 'skin')
ENDS = {"lumped-knots": (HEADLINE_KNOT_RADIUS_M, HEADLINE_KNOT_ROW), "cable-section-points": (5e-4, None)}
ONE_FACE = ((3.0, 3.0, 0.5, 0.0, 0.0, -0.5),)


def _skin():
    from netsim.verify.skin_edge import SkinRow

    d = HEADLINE_SKIN_IMPEDANCE
    return SkinRow(solref=HEADLINE_SKIN_SOLREF, solimp=(d, d, 0.001, 0.5, 2.0), knot_mass=2.183e-3, radius=5e-4)


def _pressed_slide_energy_gain(boxes, load_g: float, ends: str) -> float:
    """Largest rise of KE + m g z over the slide energy (netsim.verify.skin_edge): a 1 m thread of the headline's
    skin row between two 2.18 g knots with the given ends, on mesh hulls, pressed onto the box tops at ``load_g``
    and slid at 1 m/s along x for 0.9 s from 0.6 m before x = -0.1."""
    from netsim.verify.skin_edge import slide_energy_gain

    radius, row = ENDS[ends]
    rise, _ = slide_energy_gain(
        _skin(),
        boxes,
        timestep=2e-3,
        gravity=-9.81 * load_g,
        slide_s=0.9,
        shift_x=-0.7,
        end_sphere_radius=radius,
        end_row=row,
    )
    return rise


def test_a_pressed_thread_sliding_on_one_face_keeps_its_energy():
    """Pressed at 1 g the knots' spheres hold the skin off the face (their row lets them sink 4.4 mm of their
    7.2 mm radius): the slide is the knots' spring-dampers on one face, passive."""
    gain = _pressed_slide_energy_gain(ONE_FACE, 1.0, "lumped-knots")
    assert gain <= PRESSED_SLIDE_ENERGY_TOL, f"the pressed slide on one face gained {gain:.3g} of its energy"


@pytest.mark.parametrize("ends", sorted(ENDS))
@pytest.mark.parametrize("load_g", [10.0, 100.0])
@pytest.mark.parametrize("overlap_m", [None, 0.0, 0.02], ids=["one-face", "abutting", "overlapped-2cm"])
def test_a_pressed_thread_releases_no_more_than_its_contacts_hold(overlap_m, load_g, ends):
    """Where a contact takes over a load at full depth (a second hull at a seam, or the one contact MuJoCo makes
    for a capsule on a mesh face moving along it), a point contact releases part of the elastic energy its row
    held: a half when two equal springs come to share a load (kx^2/2 -> 2 k(x/2)^2/2). Passive contacts cannot
    release more than they hold; the gain is bounded by that elastic energy, measured on one face at rest."""
    from netsim.verify.skin_edge import pressed_elastic_energy

    boxes = (
        ONE_FACE
        if overlap_m is None
        else ((1.0, 2.0, 0.5, -1.1, 0.0, -0.5), (0.5, 2.0, 0.5, 0.4 - overlap_m, 0.0, -0.5))
    )
    radius, row = ENDS[ends]
    held = pressed_elastic_energy(_skin(), 2e-3, -9.81 * load_g, end_sphere_radius=radius, end_row=row)
    gain = _pressed_slide_energy_gain(boxes, load_g, ends)
    assert gain <= held, (
        f"the pressed slide gained {gain:.3g} of its slide energy, more than the {held:.3g} its contacts hold at rest"
    )


def test_a_bare_skin_on_a_mesh_face_gets_one_contact():
    """Why a thread's ends must carry the load on a face: MuJoCo collides a flex capsule with a mesh through its
    general convex collider, one contact per pair, at one end of a capsule lying flat (a box primitive's
    collider gives two). A bare skin pressed on a mesh face then rocks from end to end; netsim's threads always
    end in spheres (knots, section points). If MuJoCo starts making more contacts, docs/notes/cable_net.md's account
    of the skin's seam energy needs re-reading."""
    import mujoco

    from netsim.verify.skin_edge import thread_on_boxes

    for hull, contacts in (("mesh", 1), ("box", 2)):
        model, data = thread_on_boxes(_skin(), ONE_FACE, 2e-3, 0.0, hull=hull)
        data.qpos[2] = data.qpos[5] = -1e-4  # both ends 0.1 mm into the face
        mujoco.mj_forward(model, data)
        assert data.ncon == contacts, f"a flat capsule on a {hull}: {data.ncon} contacts, expected {contacts}"


#: the sink of a thread met within a step by a contact found before it touches: the implicit row's own, a
#: backward-Euler spring of the skin's k stopping the thread's momentum within the step (about m v / (k h), well
#: under a micron); measured at most 0.6 um at 1 m/s. 10 um is 2 % of the skin's radius
SPECULATIVE_SINK_TOL_M = 1e-5
#: the rebound of the same: the implicit row is nearly inelastic at this step (measured e <= 3e-4)
SPECULATIVE_REBOUND_TOL = 1e-2


@pytest.mark.parametrize("speed", [0.3, 1.0])
@pytest.mark.parametrize("start_gap", [0.1e-3, 0.7e-3, 1.3e-3])
def test_a_thread_met_within_a_step_is_stopped_at_the_surface(speed, start_gap):
    """contact.skin_reach_speed (netsim.contact.speculative): a thread dropped across a hull's ridge (one contact
    at its middle, as a taut chord meets the stage) is found before it touches and stopped at the surface within
    the step, at the headline's 2 ms; without the margin the contact is found only once the thread has sunk in by
    up to v h, and the next step's stiff row throws it back out at up to the approach speed (the headline's threads
    rattled on the stage so, up to 2.5 mm deep)."""
    from netsim.verify.skin_edge import drop_on_ridge

    h = 2e-3
    reach_speed = 1.0
    sink, rebound = drop_on_ridge(_skin(), h, speed, margin=reach_speed * h, start_gap=start_gap)
    assert sink <= SPECULATIVE_SINK_TOL_M, (
        f"at {speed} m/s from {start_gap * 1e3:.1f} mm the skin sank "
        f"{sink * 1e3:.4f} mm (tolerance {SPECULATIVE_SINK_TOL_M * 1e3} mm)"
    )
    assert rebound <= SPECULATIVE_REBOUND_TOL, f"it rebounded at {rebound:.3g} of its approach speed"
    late_sink, late_rebound = drop_on_ridge(_skin(), h, speed, margin=0.0, start_gap=start_gap)
    # the step that carries it in ends this deep, before any row exists
    expected = speed * h - (start_gap % (speed * h))
    assert late_sink >= 0.99 * expected, (
        f"without the margin the skin sank only {late_sink * 1e3:.3f} mm, "
        f"not the {expected * 1e3:.3f} mm of a contact found a step late"
    )
    assert late_rebound >= 0.3, f"without the margin it rebounded at only {late_rebound:.3g} of its approach speed"


def test_the_headline_finds_its_skin_contacts_before_they_touch():
    """The wiring of contact.skin_reach_speed on the headline: the skin's flex carries the margin v_r h and the
    target rewrites the rows between MuJoCo's half-steps; the knots' spheres and the hulls keep no margin."""
    import numpy as np

    from netsim.config_io import load_config
    from netsim.scene import names
    from netsim.sim.simulate import make_engine

    cfg = load_config("configs/zenit.yaml", ["sim.duration=0.01"])
    assert cfg.net.thread_contact == "skin" and cfg.contact.skin_reach_speed > 0, (
        "the headline's skin is not speculative"
    )
    net, engine, _ = make_engine(cfg)
    m = engine.model
    margin = cfg.contact.skin_reach_speed * cfg.sim.timestep
    assert m.flex_margin[0] == pytest.approx(margin), f"skin margin {m.flex_margin[0]} m, expected {margin} m"
    target = engine.component("target")
    assert target.needs_mid_step, "the target does not rewrite the skin's rows"
    knots = [m.geom(names.node_body(i)).id for i in range(net.n_nodes)]
    hulls = np.flatnonzero(m.geom_bodyid == m.body(names.TARGET_BODY).id)
    assert not np.any(m.geom_margin[knots]) and not np.any(m.geom_margin[hulls]), "a geom carries a margin"


PYRAMIDAL_SKIN_XML = """
<mujoco>
  <option timestep="0.002" cone="pyramidal"/>
  <worldbody>
    <geom name="floor" type="box" size="1 1 0.1" pos="0 0 -0.1" condim="3"/>
    <body name="a" pos="-0.2 0 0.0015"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/>
      <joint type="slide" axis="0 0 1"/><geom type="sphere" size="0.0005" mass="0.01" contype="0" conaffinity="0"/></body>
    <body name="b" pos="0.2 0 0.0015"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/>
      <joint type="slide" axis="0 0 1"/><geom type="sphere" size="0.0005" mass="0.01" contype="0" conaffinity="0"/></body>
    <body name="ball" pos="0.5 0.5 0.0095"><freejoint/><geom type="sphere" size="0.01" condim="3"/></body>
  </worldbody>
  <deformable>
    <flex name="skin" dim="1" body="a b" vertex="0 0 0 0 0 0" element="0 1" radius="0.001">
      <contact condim="3" margin="0.002" selfcollide="none"/>
    </flex>
  </deformable>
</mujoco>"""


def test_pyramidal_flex_contacts_have_every_edge_rewritten_to_the_true_separation():
    """netsim.contact.speculative on a pyramidal cone with friction (condim 3): a skin edge lying 0.5 mm above a
    box, within its 2 mm margin, has two contacts of 2 (dim - 1) = 4 rows each; every one of those rows, and no
    row of a ball's geom-geom contact, is rewritten, to MuJoCo's reference at the true separation,
    a_ref = -B v - K I pos (not pos - margin), to round-off."""
    import mujoco
    import numpy as np

    from netsim.contact.speculative import flex_contact_rows, rows_at_true_separation

    m = mujoco.MjModel.from_xml_string(PYRAMIDAL_SKIN_XML)
    d = mujoco.MjData(m)
    mujoco.mj_step1(m, d)
    n = d.nefc
    contacts = d.contact[: d.ncon]
    flexed = [i for i in range(d.ncon) if (contacts.flex[i] >= 0).any()]
    assert len(flexed) == 2 and all(contacts.dim[i] == 3 for i in flexed)
    expected = sorted(r for r in range(n) if d.efc_id[r] in flexed)
    rows = flex_contact_rows(m, d)
    assert sorted(rows.tolist()) == expected and len(expected) == 8, (rows, d.efc_id[:n])
    before = d.efc_aref[:n].copy()
    assert rows_at_true_separation(m, d) == 8
    K, B, imp = d.efc_KBIP[rows, 0], d.efc_KBIP[rows, 1], d.efc_KBIP[rows, 2]
    true_law = -B * d.efc_vel[rows] - K * imp * d.efc_pos[rows]
    np.testing.assert_allclose(d.efc_aref[rows], true_law, rtol=1e-12, atol=1e-12)
    others = np.setdiff1d(np.arange(n), rows)
    np.testing.assert_array_equal(d.efc_aref[others], before[others])
