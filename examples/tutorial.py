"""netsim's Python API in one script: run a scenario, change it, compare the two runs, plot them.

    python examples/tutorial.py            # about 10 s; writes runs/tutorial/ and runs/tutorial/mouth_area.png

docs/tutorial.md walks through it. Everything here is public API: netsim.load_config, netsim.simulate,
netsim.read_log, netsim.metrics_from_log and the metric functions of netsim.metrics.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only: the script runs on a machine without a display too
import matplotlib.pyplot as plt

import netsim
from netsim.metrics.compare import compare_runs
from netsim.metrics.deployment import mouth_area
from netsim.net.topology import SquareNetTopology

REPO = Path(__file__).resolve().parent.parent
OUT = REPO / "runs" / "tutorial"

# 1. A scenario is a YAML file, validated into a frozen Config. Overrides use the CLI's --set syntax.
cfg = netsim.load_config(REPO / "configs" / "deploy_5m.yaml", ["output.progress=false"])
print(f"{cfg.name}: {cfg.net.nodes_per_side}^2 + 4 nodes, {cfg.sim.duration} s at h = {cfg.sim.timestep} s")

# 2. Run it. Without a folder the log stays in memory; with one, run.mcap and metrics.json are written too.
nominal = netsim.simulate(cfg, OUT / "nominal")
print(nominal.log)  # one line: samples, span, sizes, parts, how the run ended
m = nominal.metrics
print(
    f"A_max = {m['mouth_area_max_ratio']:.3f} L^2 at {m['time_of_max_area_s']:.2f} s; "
    f"momentum drift {m['momentum_drift_rel']:.1e}, work-energy balance {m['energy_balance_rel_error']:.1e}"
)

# 3. Change one thing: the corner masses shot 20 % faster.
faster_cfg = netsim.load_config(
    REPO / "configs" / "deploy_5m.yaml",
    ["output.progress=false", f"ejection.corner_speed={1.2 * cfg.ejection.corner_speed}"],
)
faster = netsim.simulate(faster_cfg)  # in memory only

# 4. Compare: RMSE of every node's position at the output times the runs share, and the mouth side by side.
diff = compare_runs(nominal.log, faster.log)
print(
    f"position RMSE: {diff['max_rmse_pos_m']:.3f} m (worst node), {diff['mean_rmse_pos_m']:.3f} m (mean); "
    f"A_max {diff['mouth_area_max_ratio_a']:.3f} vs {diff['mouth_area_max_ratio_b']:.3f} L^2"
)

# 5. Plot the mouth area A(t) / L^2 of both runs from their logged node positions.
topo = SquareNetTopology(cfg.net.nodes_per_side)
side = (cfg.net.nodes_per_side - 1) * cfg.net.mesh_length
fig, ax = plt.subplots(figsize=(6, 3.5))
for label, run in (("nominal", nominal), ("corner speed x 1.2", faster)):
    ax.plot(run.log.t, mouth_area(run.log.pos, topo) / side**2, label=label)
ax.axhline(0.8, color="grey", lw=0.8, ls="--")
ax.set_xlabel("t [s]")
ax.set_ylabel("mouth area / L$^2$")
ax.legend()
fig.tight_layout()
fig.savefig(OUT / "mouth_area.png", dpi=120)
print(f"wrote {OUT / 'mouth_area.png'}")

# 6. A log written earlier (by `netsim run` or a sweep) reads back the same way, metrics included.
again = netsim.read_log(OUT / "nominal" / "run.mcap")
assert netsim.metrics_from_log(again)["mouth_area_max_ratio"] == m["mouth_area_max_ratio"]
