"""The threads' collision skin (net.thread_contact: skin, docs/cable_net.md): a lumped net shot at a thin
blade that lies between two columns of knots. With the knots alone the threads cut through it; with the
skin they are caught, no deeper than the contact law lets a knot in, and the books stay closed."""
from __future__ import annotations

import pytest

BLADE_M = (0.02, 6.0, 0.6)  # x, y, z: 2 cm thick, across the whole net, between the columns at x = -/+0.5 m
SKIN_DEPTH_TOL_M = 0.02     # the deepest point of a thread inside the blade, with the skin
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
        cfg = load_config(None, ["target.kind=rigid", f"target.mesh={mesh}", "target.fixed=true", "target.density=2700",
                                 "target.position=[0,0,-2.3]", "sim.duration=4", "sim.timestep=1e-3",
                                 "output.period=0.01", f"net.thread_contact={contact}"])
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
        f"a thread went {m['thread_penetration_max_m']:.3f} m into the blade (tolerance {SKIN_DEPTH_TOL_M} m)")
    assert m["energy_balance_rel_error"] <= ENERGY_BALANCE_TOL, m["energy_balance_rel_error"]


# The headline's skin row (`python tools/skin_edge_probe.py` prints them from configs/zenit.yaml -V skin -V seams):
# the implicit law's solref and impedance for its median 2.18 g knot at 2 ms, the skin's 0.5 mm radius
HEADLINE_SKIN_SOLREF = (-249669.06517492, -499.90939744)
HEADLINE_SKIN_IMPEDANCE = 0.999818795
#: KE + m g z of a thread pressed at 100 g and slid 0.9 m may rise by this share of its slide energy: the solver's
#: residual (measured 2e-13 on one face)
PRESSED_SLIDE_ENERGY_TOL = 1e-6


def _pressed_slide_energy_gain(boxes) -> float:
    """Largest rise of KE + m g z over the slide energy (netsim.verify.skin_edge): a 1 m thread of the headline's
    skin row between two 2.18 g knots, pressed onto the box tops at 100 g (a load like the cords' cinch) and slid
    at 1 m/s along x for 0.9 s from 0.6 m before x = -0.1."""
    from netsim.verify.skin_edge import SkinRow, slide_energy_gain

    d = HEADLINE_SKIN_IMPEDANCE
    skin = SkinRow(solref=HEADLINE_SKIN_SOLREF, solimp=(d, d, 0.001, 0.5, 2.0), knot_mass=2.183e-3, radius=5e-4)
    rise, _ = slide_energy_gain(skin, boxes, timestep=2e-3, gravity=-981.0, slide_s=0.9, shift_x=-0.7)
    return rise


def test_a_pressed_thread_sliding_on_one_face_keeps_its_energy():
    """The skin's row on one face is a passive spring-damper: pressed at 100 g and slid, the thread gains nothing."""
    gain = _pressed_slide_energy_gain(((3.0, 3.0, 0.5, 0.0, 0.0, -0.5),))
    assert gain <= PRESSED_SLIDE_ENERGY_TOL, f"the pressed slide on one face gained {gain:.3g} of its energy"


@pytest.mark.xfail(strict=True, reason="a pressed thread crossing two hulls' seam gains 17 % of its slide energy: near "
                   "the buried face the contact's normal jumps to sideways (docs/cable_net.md, the skinned headline); "
                   "target.seam_overlap moves the buried face but does not remove it. Not fixed yet (issue #19)")
@pytest.mark.parametrize("overlap_m", [0.0, 0.02], ids=["abutting", "overlapped-2cm"])
def test_a_pressed_thread_crossing_a_seam_keeps_its_energy(overlap_m):
    # the first box wholly under the thread ([-2.1, -0.1] m), the second from -0.1 m (less the overlap) on
    gain = _pressed_slide_energy_gain(((1.0, 2.0, 0.5, -1.1, 0.0, -0.5), (0.5, 2.0, 0.5, 0.4 - overlap_m, 0.0, -0.5)))
    assert gain <= PRESSED_SLIDE_ENERGY_TOL, f"crossing the seam the pressed thread gained {gain:.3g} of its energy"
