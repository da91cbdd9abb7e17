"""Every shipped config runs; the CLI's scene/verify commands work; the layout keeps its import rules."""
import ast
import json
import subprocess
import sys
from pathlib import Path

import pytest

from netsim import load_config, simulate

ROOT = Path(__file__).resolve().parents[1]
SHIPPED = sorted((ROOT / "configs").glob("*.yaml"))


@pytest.mark.parametrize("path", SHIPPED, ids=[p.stem for p in SHIPPED])
def test_shipped_config_runs_without_warnings(path, tmp_path):
    cfg = load_config(path, ["sim.duration=0.05"])
    run = simulate(cfg, tmp_path, progress=False)
    assert run.result.status == "completed", run.result.message
    assert run.metrics["mujoco_warnings"] == 0, f"{path.name}: {run.metrics['mujoco_warnings']} MuJoCo warnings"


def test_scene_command(tmp_path):
    import mujoco

    out = tmp_path / "scene.xml"
    r = subprocess.run([sys.executable, "-m", "netsim.cli", "scene", str(ROOT / "configs/deploy_5m.yaml"), "-o", str(out)],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    m = mujoco.MjModel.from_xml_path(str(out))
    assert (m.nbody - 1, m.ntendon, m.nv) == (40, 64, 120)
    assert m.tendon(0).name == "thread_1" and m.body(1).name == "node_1"


def test_verify_json():
    r = subprocess.run([sys.executable, "-m", "netsim.cli", "verify", "--json", "thread_hanging_mass", "thread_pair"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    data = json.loads(r.stdout)
    assert abs(data["thread_hanging_mass"]["elongation_m"] - 0.0981) / 0.0981 < 0.01
    assert data["thread_pair"]["tension_law_max_rel_error"] < 0.02


# packages that must not depend on the physics engine, and the one-way import order
FORBIDDEN = {
    "netsim/net": {"mujoco", "netsim.scene", "netsim.sim", "netsim.log"},
    "netsim/metrics": {"mujoco", "netsim.scene", "netsim.sim"},
    "netsim/log": {"mujoco", "netsim.sim", "netsim.scene"},
    "netsim/reference": {"mujoco", "netsim.scene"},
    "netsim/replay": {"mujoco", "netsim.sim", "netsim.scene"},
}


def _imports(path: Path) -> set[str]:
    names = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module:
            names.add(node.module)
    return names


@pytest.mark.parametrize("package", sorted(FORBIDDEN))
def test_import_direction(package):
    for path in sorted((ROOT / package).rglob("*.py")):
        for name in _imports(path):
            for bad in FORBIDDEN[package]:
                assert not (name == bad or name.startswith(bad + ".")), f"{path.relative_to(ROOT)} imports {name}"
