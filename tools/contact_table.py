"""Usage:

    python tools/contact_table.py CONFIG [--set KEY=VALUE ...]     # e.g. configs/apollo_tumbling.yaml

The contact-pair table of a scenario (issue #10): per pair type, the material law's numbers and the
MuJoCo rows they become at the config's step (netsim/contact/pairs.py owns every formula used here).
Prints one line (the step, v_ref, the Hertz divisor, the MuJoCo law) and a Markdown table; writes nothing.

Pair types: the target against a net knot and against a corner mass (from the target's material), and
knot-knot / corner-corner for node-node contacts. Columns: Hertz k_bar (after the source's divisor),
alpha_c, the linear model's k_c and c_c sized at contact.linear_reference_speed, its restitution there
(= 1 - alpha_c v_ref), and under contact.mujoco_law the stiffness and damping the rows apply, with
omega h = sqrt(k/m_c) h and the largest penetration at v_ref (v_ref / omega, undamped estimate).
"""

from __future__ import annotations

import argparse

import numpy as np

from netsim.config_io import load_config
from netsim.contact.materials import target_surface
from netsim.contact.pairs import pair_solver_parameters, target_pairs, twin_pairs
from netsim.net.model import build_square_net


def rows(cfg) -> list[dict]:
    net = build_square_net(cfg)
    c = cfg.contact
    material = cfg.target.material
    if material is None and cfg.target.kind == "rigid" and cfg.target.asset:
        from netsim.targets.assets import load_asset

        material = load_asset(cfg.target.asset).material
    surface = target_surface(c, cfg.target, default_material=material or "aluminium")
    corner = np.asarray(net.is_corner_mass, bool)
    knot = int(np.flatnonzero(~corner)[len(np.flatnonzero(~corner)) // 2])  # a central knot
    cm = int(np.flatnonzero(corner)[0])
    tp = target_pairs(net, c, surface, cfg.net.young_modulus)
    tw = twin_pairs(net, c, cfg.net.young_modulus)
    h = cfg.sim.timestep
    out = []
    for label, ps, i, w_scale in (
        (f"{surface.material} target - knot", tp, knot, 1.0),
        (f"{surface.material} target - corner mass", tp, cm, 1.0),
        ("knot - knot", tw, knot, 2.0),
        ("corner mass - corner mass", tw, cm, 2.0),
    ):
        m_c = float(ps.m_c[i])
        w = np.array([w_scale / float(net.masses[i])])  # a rigid target's own invweight is negligible
        sub = type(ps)(**{f: np.asarray(getattr(ps, f))[[i]] for f in ps.__dataclass_fields__})
        _, _, k_eff, c_eff = pair_solver_parameters(sub, w, h, c.mujoco_law, c.resolved_omega_h)
        omega = np.sqrt(k_eff[0] / m_c)
        out.append(
            {
                "pair": label,
                "R_eq_m": float(ps.R_eq[i]),
                "m_c_kg": m_c,
                "k_bar_N_m1.5": float(ps.k_bar[i]),
                "alpha_c_s_m": float(ps.alpha_c[i]),
                "mu_s": float(ps.mu_s[i]),
                "mu_k": float(ps.mu_k[i]),
                "k_c_N_m": float(ps.k_lin[i]),
                "c_c_Ns_m": float(ps.c_lin[i]),
                "e_at_v_ref": float(1 - ps.alpha_c[i] * c.linear_reference_speed),
                "k_row_N_m": float(k_eff[0]),
                "c_row_Ns_m": float(c_eff[0]),
                "omega_h": float(omega * h),
                "penetration_at_v_ref_mm": float(1e3 * c.linear_reference_speed / omega),
            }
        )
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("config")
    ap.add_argument("--set", action="append", default=[], help="a config override, KEY=VALUE (repeatable)")
    args = ap.parse_args()
    cfg = load_config(args.config, args.set)
    c = cfg.contact
    print(
        f"{cfg.name}: h = {cfg.sim.timestep:g} s, v_ref = {c.linear_reference_speed:g} m/s, hertz divisor "
        f"{c.hertz_divisor:g}, MuJoCo law '{c.mujoco_law}'"
        + (f" (omega h <= {c.resolved_omega_h:g})" if c.mujoco_law == "resolved" else "")
    )
    print()
    print(
        "| pair | R_eq [mm] | m_c [kg] | k̄ [N/m^1.5] | α_c [s/m] | μ_s / μ_k | k_c [N/m] | c_c [N s/m] | e(v_ref) "
        "| row k [N/m] | row c [N s/m] | ω h | penetration at v_ref [mm] |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows(cfg):
        print(
            f"| {r['pair']} | {1e3 * r['R_eq_m']:.2f} | {r['m_c_kg']:.4g} | {r['k_bar_N_m1.5']:.3e} | {r['alpha_c_s_m']:g} "
            f"| {r['mu_s']:.3g} / {r['mu_k']:.3g} | {r['k_c_N_m']:.3e} | {r['c_c_Ns_m']:.3g} | {r['e_at_v_ref']:.3f} "
            f"| {r['k_row_N_m']:.3e} | {r['c_row_Ns_m']:.3g} | {r['omega_h']:.3g} | {r['penetration_at_v_ref_mm']:.2f} |"
        )


if __name__ == "__main__":
    main()
