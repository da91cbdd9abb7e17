"""Cross-verification of the MuJoCo engine against the reference integrator on S1c (issue #3).

Runs configs/deploy_5m_fine.yaml with its default (recommended) MuJoCo settings and with the
reference engine at rtol 1e-10 (a converged yardstick: it agrees with rtol 1e-12 to 0.65 mm), and
compares node positions at the common output times. Takes several minutes (the reference).
The targets are the published two-engine cross-check on this case: max 6.84 mm, mean 2.94 mm.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

from netsim.config_io import load_config
from netsim.log.reader import read_log
from netsim.metrics.compare import compare_runs
from netsim.verify.checks import CaseResult, Check

CONFIG = Path(__file__).resolve().parents[2] / "configs" / "deploy_5m_fine.yaml"
PUBLISHED_MAX_RMSE_POS_M = 6.84e-3
PUBLISHED_MEAN_RMSE_POS_M = 2.94e-3


def crossverify_S1c() -> CaseResult:
    from netsim.sim.simulate import simulate

    with tempfile.TemporaryDirectory() as tmp:
        logs, walls = [], []
        for name, overrides in (("mujoco", []), ("reference", ["engine=reference", "reference.rtol=1e-10"])):
            run = simulate(load_config(CONFIG, overrides + ["output.progress=false"]), Path(tmp) / name, progress=False)
            logs.append(read_log(Path(tmp) / name / "run.mcap"))
            walls.append(run.result.wall_time_s)
    c = compare_runs(*logs)
    return CaseResult(
        description="S1c: MuJoCo (configs/deploy_5m_fine.yaml) against the reference at rtol 1e-10",
        checks=[
            Check("max_rmse_pos_m", c["max_rmse_pos_m"], None, abs_tol=PUBLISHED_MAX_RMSE_POS_M, unit="m"),
            Check("mean_rmse_pos_m", c["mean_rmse_pos_m"], None, abs_tol=PUBLISHED_MEAN_RMSE_POS_M, unit="m"),
        ],
        extra={
            "max_rmse_vel_m_s": c["max_rmse_vel_m_s"],
            "mean_rmse_vel_m_s": c["mean_rmse_vel_m_s"],
            "mujoco_wall_s": walls[0],
            "reference_wall_s": walls[1],
        },
    )
