"""The constraint solver's diagnostics (MujocoEngine.diagnostics: solver_iterations_mean / _max,
solver_capped_steps): a converged run never stops at the cap, and a cap below what the solve needs is
reached and counted."""

from __future__ import annotations

from netsim.config_io import load_config
from netsim.sim.engine import MujocoEngine
from netsim.sim.simulate import build


def _run(sets: list[str], steps: int) -> tuple[dict, int]:
    cfg = load_config(
        "configs/capture_cylinder.yaml",
        ["engine=mujoco", "sim.timestep=1e-3", "sim.threads=1", "ejection.corner_speed=2.0", *sets],
    )
    _, scene = build(cfg)
    engine = MujocoEngine(scene)
    with_rows = 0
    for _ in range(steps):
        engine.advance(1)
        with_rows += engine.data.nefc > 0
    return engine.diagnostics(), with_rows


def test_the_solvers_iterations_and_capped_steps_are_counted():
    """S4's net on the cylinder for 3 s (taut threads' rows throughout, contacts from 2.3 s): at the
    shipped 200-iteration cap no step stops at it and some step needs more than CAP iterations; capped
    at CAP, the solve reaches it, and the steps that stop there are counted (among those with rows)."""
    CAP = 2
    free, rows = _run([], 3000)
    assert rows > 1000, f"only {rows} of 3000 steps had constraint rows: the case tests nothing"
    assert free["solver_capped_steps"] == 0, free
    assert CAP < free["solver_iterations_max"] < 200 and free["solver_iterations_mean"] >= 1.0, free
    capped, rows_capped = _run([f"sim.solver_iterations={CAP}"], 3000)
    assert capped["solver_iterations_max"] == CAP, capped
    assert 0 < capped["solver_capped_steps"] <= rows_capped, (capped, rows_capped)


def test_a_primal_solvers_residual_is_booked_and_closes_the_balance():
    """S4's net on the cylinder for 3 s under newton stopped far from convergence (tolerance 1e-3, at most 3
    iterations): the unconverged residual M a - f_smooth - J'f does work, and with it booked the work-energy
    balance still closes to round-off. Without the book the balance would be off by that work (RESIDUAL_MIN
    guards that the case exercises it); under pgs the residual is not computed and its book stays 0."""
    from netsim import simulate

    BALANCE_MAX, RESIDUAL_MIN = 1e-9, 1e-6  # relative to E0
    sets = ["engine=mujoco", "sim.timestep=1e-3", "sim.threads=1", "sim.duration=3.0", "output.progress=false"]
    loose = simulate(
        load_config(
            "configs/capture_cylinder.yaml",
            [*sets, "sim.solver=newton", "sim.solver_tolerance=1e-3", "sim.solver_iterations=3"],
        )
    ).metrics
    assert loose["solver_residual_work_rel"] >= RESIDUAL_MIN, (
        f"newton at 1e-3: the residual did {loose['solver_residual_work_rel']:.2e} E0 of work: the case does not "
        "exercise the book"
    )
    assert loose["energy_balance_rel_error"] <= BALANCE_MAX, (
        f"newton at 1e-3: balance {loose['energy_balance_rel_error']:.2e} E0 with the residual's "
        f"{loose['solver_residual_work_rel']:.2e} E0 booked (at most {BALANCE_MAX:g})"
    )
    dual = simulate(load_config("configs/capture_cylinder.yaml", [*sets, "sim.solver=pgs"])).metrics
    assert dual["solver_residual_work_rel"] == 0.0, f"pgs booked {dual['solver_residual_work_rel']:.2e} E0 of residual"
