"""The chaser's thrusters and reaction wheels (netsim.components.propulsion)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from netsim.config import ConfigError
from netsim.config_io import load_config
from netsim.verify.chaser import station_keeping

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.slow  # a scenario-length run or a process-kill regression: the slow tier
def test_station_keeping_case():
    """A free chaser holds station against a constant 0.5 N inside the box its PD law and smallest pulse
    allow, and its thrusters' delta-v over the settled window is the disturbance's impulse over its mass."""
    dv_tol = 0.02  # relative: the settled delta-v against the disturbance's impulse over the mass
    r = station_keeping()
    c = {k.quantity: k.measured for k in r.checks}
    # the PD law's box (default propulsion: 1600 kg, w = 0.05 rad/s, 20 N thrusters pulsing whole 0.01 s steps,
    # so the smallest pulse is 0.2 N s and its dead band 0.2 N s / 0.1 s = 2 N): (d + F_db) / (m w^2) along the
    # 0.5 N disturbance, F_db / (m w^2) across it
    m_w2 = 1600.0 * 0.05**2
    along, across = (0.5 + 2.0) / m_w2, 2.0 / m_w2
    assert c["offset_along_disturbance_m"] <= along, (
        f"offset along the disturbance {c['offset_along_disturbance_m']:.4g} m, the law allows {along:.4g} m"
    )
    assert c["offset_across_m"] <= across, f"offset across {c['offset_across_m']:.4g} m, the law allows {across:.4g} m"
    expected_dv = 0.5 * (600.0 - 200.0) / 1600.0  # F t / m over the settled 400 s
    err = abs(c["settled_delta_v_m_s"] - expected_dv) / expected_dv
    assert err <= dv_tol, (
        f"settled delta-v {c['settled_delta_v_m_s']:.6g} m/s vs F t / m = {expected_dv:.6g} m/s ({100 * err:.3g} %)"
    )
    assert abs(r.extra["impulse_Ns"] - 0.5 * 600.0) <= dv_tol * 0.5 * 600.0, (
        f"the thrusters' impulse {r.extra['impulse_Ns']:.6g} N s against the disturbance's 300 N s over 600 s"
    )
    assert r.passed, "\n".join(c.line() for c in r.checks if not c.passed)


def test_a_burn_gives_the_chaser_its_impulse_and_books_its_work(tmp_path):
    """A 10 N burn along +x for 2 s on the tethered chaser (D6 paying out, so the line is slack): the
    logged delta-v is F t / m to the pulse quantisation (one step), the propellant is the impulse over
    Isp g0, and the energy books close with the thrust's work supplied."""
    from netsim.log.reader import read_log
    from netsim.sim.simulate import simulate

    cfg = load_config(
        ROOT / "configs/deploy_tether_22m.yaml",
        [
            "net.nodes_per_side=7",
            "winch.control=D6",
            "sim.duration=3.0",
            "output.progress=false",
            "chaser.propulsion.enabled=true",
            "chaser.propulsion.schedule=[{start: 0, mode: free}, {start: 0.5, mode: burn, thrust: 10, direction: [1, 0, 0]},"
            " {start: 2.5, mode: free}]",
        ],
    )
    out = simulate(cfg, tmp_path / "burn")
    assert out.result.status == "completed", out.result.message
    log = read_log(tmp_path / "burn/run.mcap")
    p = log.channel("propulsion")
    m = float(log.parts["chaser"]["chaser_mass_kg"])
    impulse = float(p["impulse_Ns"][-1])
    assert impulse == pytest.approx(10.0 * 2.0, abs=10.0 * cfg.sim.timestep), impulse
    assert float(p["delta_v_m_s"][-1]) == pytest.approx(impulse / m, rel=1e-3)
    assert float(p["propellant_kg"][-1]) == pytest.approx(impulse / (220.0 * 9.80665), rel=1e-12)
    assert out.metrics["energy_balance_rel_error"] <= 1e-8
    assert out.metrics["mechanical_energy_max_rise_rel"] <= 1e-3, out.metrics["mechanical_energy_max_rise_rel"]


def test_propulsion_refusals():
    with pytest.raises(ConfigError, match="direction"):
        load_config(
            ROOT / "configs/deploy_tether_22m.yaml",
            [
                "chaser.propulsion.enabled=true",
                "chaser.propulsion.schedule=[{start: 0, mode: burn, direction: [1, 1, 0]}]",
            ],
        )
    with pytest.raises(ConfigError, match="schedule"):
        load_config(ROOT / "configs/deploy_tether_22m.yaml", ["chaser.propulsion.schedule=[{start: 1, mode: free}]"])


def test_a_resume_that_adds_propulsion_keeps_the_schedule_on_the_runs_clock(tmp_path):
    """A run resumed at 0.5 s with propulsion added burns from the schedule's 1.0 s on, not 1.0 s after the
    resume: the impulse before 1.0 s is zero, and by the end it is the burn's F (t_end - 1.0)."""
    from netsim.log.reader import read_log
    from netsim.sim.simulate import simulate

    base = ["net.nodes_per_side=7", "winch.control=D6", "sim.duration=1.6", "output.progress=false"]
    simulate(load_config(ROOT / "configs/deploy_tether_22m.yaml", base + ["output.checkpoints=[0.5]"]), tmp_path / "a")
    cfg = load_config(
        ROOT / "configs/deploy_tether_22m.yaml",
        base
        + [
            "chaser.propulsion.enabled=true",
            "chaser.propulsion.schedule=[{start: 0, mode: free}, {start: 1.0, mode: burn, thrust: 10, direction: [1, 0, 0]}]",
        ],
    )
    out = simulate(cfg, tmp_path / "b", resume_from=f"{tmp_path / 'a'}@0.5")
    assert out.result.status == "completed", out.result.message
    log = read_log(tmp_path / "b/run.mcap")
    impulse = np.asarray(log.channel("propulsion")["impulse_Ns"])
    before = impulse[log.t <= 1.0 - 1e-9]
    assert before.max() == 0.0, f"fired {before.max():.3g} N s before the burn's 1.0 s (the resume's clock)"
    assert impulse[-1] == pytest.approx(10.0 * 0.6, abs=10.0 * cfg.sim.timestep), impulse[-1]
