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
