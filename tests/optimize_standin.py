"""An analytic stand-in for a point's run (netsim.optimize tests only): the metrics are known functions of
the design and the draw, so a study's optimum is known. It has run_point's signature and writes its files.

- ``score`` = -((v - 2.2) / 1)^2 - ((theta - 40) / 20)^2 + 0.01 (f - 1) / 0.001: a paraboloid with its
  maximum at corner speed v = 2.2 m/s and shooting angle 40 deg, plus a small draw-dependent term (f the
  first corner's speed factor, drawn normal(1, 0.001));
- ``tension_N`` = 100 v: a constraint tension_N <= 150 keeps v <= 1.5;
- ``captured``: true when v (1 + 100 (f - 1)) lies within 0.6 of 2.2, so its probability over the draws is
  largest at v = 2.2.

Each call appends its folder's name to ``calls.log`` beside the points (the resume test counts them) and
sleeps ``NETSIM_STANDIN_SLEEP_S`` (default 0) so a test can kill a study mid-trial.
"""

from __future__ import annotations

import json
import os
import time
from pathlib import Path

BASE_CORNER_SPEED_M_S = 2.5  # deploy_5m.yaml's v_e: a design without overrides (--validate's "base" row)


def _values(overrides) -> dict:
    out = {}
    for o in overrides:
        key, _, value = o.partition("=")
        out[key] = json.loads(value)
    return out


def evaluate_point(base, variants, overrides, folder, keep_log, resume_from=None) -> dict:
    out = Path(folder)
    out.mkdir(parents=True, exist_ok=True)
    with (out.parent.parent / "calls.log").open("a") as f:
        f.write(out.name + "\n")
    time.sleep(float(os.environ.get("NETSIM_STANDIN_SLEEP_S", "0")))
    vals = _values(overrides)
    v = float(vals.get("ejection.corner_speed", BASE_CORNER_SPEED_M_S))
    theta = float(vals.get("ejection.shooting_angle_deg", 40.0))
    factors = vals.get("ejection.perturbation.corner_speed_factors", [1.0, 1.0, 1.0, 1.0])
    f = float(factors[0])
    metrics = {
        "score": -((v - 2.2) ** 2) - ((theta - 40.0) / 20.0) ** 2 + 0.01 * (f - 1.0) / 0.001,
        "tension_N": 100.0 * v,
        "captured": abs(v * (1.0 + 100.0 * (f - 1.0)) - 2.2) < 0.6,
    }
    result = {"status": "completed", "message": "", "seed": 0, "metrics": metrics, "wall_time_s": 0.0}
    (out / "result.json").write_text(json.dumps(result))
    return result
