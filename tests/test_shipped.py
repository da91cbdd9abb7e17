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
    r = subprocess.run(
        [sys.executable, "-m", "netsim.cli", "scene", str(ROOT / "configs/deploy_5m.yaml"), "-o", str(out)],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert r.returncode == 0, r.stderr
    m = mujoco.MjModel.from_xml_path(str(out))
    assert (m.nbody - 1, m.ntendon, m.nv) == (40, 64, 120)
    assert m.tendon(0).name == "thread_1" and m.body(1).name == "node_1"


def test_verify_json():
    r = subprocess.run(
        [sys.executable, "-m", "netsim.cli", "verify", "--json", "thread_hanging_mass"],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert r.returncode == 0, r.stdout + r.stderr
    data = json.loads(r.stdout)
    hanging = data["thread_hanging_mass"]["checks"]["elongation_m"]
    assert abs(hanging["measured"] - 0.0981) / 0.0981 < 0.01, f"elongation {hanging['measured']} m, not 0.0981 m"
    assert hanging["expected"] == 0.0981 and hanging["passed"], hanging
    tension = data["thread_hanging_mass"]["checks"]["tension_N"]
    assert abs(tension["measured"] - 9.81) / 9.81 < 0.01 and tension["rel_tol"] == 0.01, tension
    assert data["thread_hanging_mass"]["passed"] and list(data) == ["thread_hanging_mass"]


# packages that must not depend on the physics engine, and the one-way import order: every forbidden direction
# is named here. The layers, bottom up: observe, jit, laws, net, metrics, log | lifecycle (the components' hooks),
# contact, slender, tether, targets | scene | components | sim | reference | replay, sweep, verify | optimize | cli
FORBIDDEN = {
    # the schema is data: it imports no engine and no part of the simulation
    "netsim/config": {"mujoco", "netsim.sim", "netsim.components", "netsim.scene", "netsim.reference"},
    "netsim/laws": {"mujoco", "netsim.scene", "netsim.sim", "netsim.reference", "netsim.components", "netsim.log"},
    # the engine loop and the runner are generic: they call the hooks of whatever components a scene has
    "netsim/sim/engine.py": {"netsim.components", "netsim.tether", "netsim.contact"},
    "netsim/sim/runner.py": {"netsim.components", "netsim.tether", "netsim.contact"},
    # the scene builder sees components only through the lifecycle (netsim.lifecycle), never a component module
    "netsim/scene": {"netsim.components", "netsim.sim", "netsim.reference"},
    "netsim/lifecycle.py": {"netsim.components", "netsim.scene", "netsim.sim", "netsim.reference"},
    "netsim/net": {"mujoco", "netsim.scene", "netsim.sim", "netsim.log", "netsim.components"},
    "netsim/contact": {"mujoco", "netsim.scene", "netsim.sim", "netsim.reference", "netsim.components"},
    "netsim/tether": {"netsim.components", "netsim.sim", "netsim.reference"},
    "netsim/slender": {"netsim.components", "netsim.sim", "netsim.reference", "netsim.scene"},
    "netsim/targets": {"netsim.components", "netsim.sim", "netsim.reference", "netsim.scene"},
    "netsim/metrics": {"mujoco", "netsim.scene", "netsim.sim", "netsim.components"},
    "netsim/log": {"mujoco", "netsim.sim", "netsim.scene", "netsim.components"},
    "netsim/observe": {"mujoco", "netsim.components", "netsim.scene", "netsim.sim", "netsim.reference"},
    # the reference integrator is independent of MuJoCo's scene and of its components
    "netsim/reference": {"mujoco", "netsim.scene", "netsim.components"},
    "netsim/replay": {"mujoco", "netsim.sim", "netsim.scene", "netsim.components"},
    # the optimiser asks the sweep for points and reads their files: it runs nothing of the physics itself
    "netsim/optimize": {"mujoco", "netsim.sim", "netsim.scene", "netsim.components", "netsim.reference"},
    "netsim/sweep": {"netsim.optimize"},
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
    root = ROOT / package
    for path in sorted(root.rglob("*.py") if root.is_dir() else [root]):
        for name in _imports(path):
            for bad in FORBIDDEN[package]:
                assert not (name == bad or name.startswith(bad + ".")), f"{path.relative_to(ROOT)} imports {name}"


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _runtime_nodes(tree: ast.AST):
    """Every node of ``tree`` except those under ``if TYPE_CHECKING:``: imports for annotations only, which
    never run (the import-direction test still reads them: a type may not name an upper layer either)."""
    stack = [tree]
    while stack:
        node = stack.pop()
        yield node
        for child in ast.iter_child_nodes(node):
            if isinstance(child, ast.If) and isinstance(child.test, ast.Name) and child.test.id == "TYPE_CHECKING":
                stack.extend(child.orelse)
                continue
            stack.append(child)


def _import_graph() -> dict[str, set[str]]:
    """netsim module -> the netsim modules it imports when it runs (at module level or inside functions: a
    lazy import is still a dependency; an annotation-only import under TYPE_CHECKING is not). ``from pkg
    import name`` counts as importing pkg.name when that is a module. The package ``netsim`` itself (its
    __init__ re-exports) is left out."""
    modules = {_module_name(p): p for p in (ROOT / "netsim").rglob("*.py")}
    graph: dict[str, set[str]] = {}
    for mod, path in modules.items():
        deps = set()
        for node in _runtime_nodes(ast.parse(path.read_text())):
            targets = []
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                targets = [
                    f"{node.module}.{a.name}" if f"{node.module}.{a.name}" in modules else node.module
                    for a in node.names
                ]
            for t in targets:
                while t and t not in modules:
                    t = t.rpartition(".")[0]
                if t and t != "netsim" and t != mod:
                    deps.add(t)
        graph[mod] = deps
    return graph


def test_no_import_cycle():
    """No module reaches itself through imports (Tarjan's strongly connected components)."""
    graph = _import_graph()
    index, low, stack, on_stack, cycles = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                cycles.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    assert not cycles, f"import cycles: {cycles}"


def test_the_engine_imports_no_component():
    """The engine loop calls the hooks components implement; it never names one (not even lazily)."""
    graph = _import_graph()
    for mod in ("netsim.sim.engine", "netsim.sim.runner"):
        bad = {d for d in graph[mod] if d.startswith(("netsim.components", "netsim.tether", "netsim.contact"))}
        assert not bad, f"{mod} imports components: {sorted(bad)}"


def test_the_configuration_page_is_the_generated_reference():
    """docs/configuration.md is generated: its table is `netsim config-reference` of the schema as it is."""
    from netsim.config_io import CONFIG_REFERENCE_MARKER as marker
    from netsim.config_io import config_reference

    page = (ROOT / "docs" / "configuration.md").read_text()
    assert marker in page, "docs/configuration.md lost its marker line"
    assert page.split(marker, 1)[1].rstrip("\n") == config_reference().rstrip("\n"), (
        "docs/configuration.md is out of date: run `netsim config-reference --into docs/configuration.md`"
    )


def test_the_physics_is_cited_inside_the_repository():
    """A clone has no ../shared: no code, config or page may send a reader there."""
    hits = []
    for folder in ("netsim", "configs", "docs", "tools", "tests"):
        for path in (ROOT / folder).rglob("*"):
            if path.suffix in (".py", ".md", ".yaml", ".yml") and path.name != "test_shipped.py":
                text = path.read_text(encoding="utf-8", errors="replace")
                hits += [f"{path.relative_to(ROOT)}" for marker in ("shared/spec", "../shared/") if marker in text]
    readme = (ROOT / "README.md").read_text()
    assert "shared/spec" not in readme and not hits, f"cites a folder outside the repository: {sorted(set(hits))[:5]}"


def test_the_readme_is_short_and_its_cells_are_sentences():
    lines = (ROOT / "README.md").read_text().splitlines()
    assert len(lines) <= 200, f"README.md has {len(lines)} lines (at most 200: the details live in docs/)"
    long_cells = [
        cell.strip()[:60]
        for line in lines
        if line.startswith("|")
        for cell in line.strip().strip("|").split("|")
        if len(cell.split()) > 40
    ]
    assert not long_cells, f"{len(long_cells)} README table cells over 40 words, e.g. {long_cells[0]!r}"


def test_tools_are_few_and_use_only_public_names():
    import re

    scripts = sorted((ROOT / "tools").glob("*.py"))
    assert len(scripts) <= 8, f"{len(scripts)} scripts in tools/: {[p.name for p in scripts]}"
    private = re.compile(r"\b(?:engine|net|target|capture|cfg|self\.engine)\._[a-z]\w*|from netsim[\w.]* import _\w+")
    offenders = [
        f"{p.name}:{i + 1}"
        for p in scripts
        for i, line in enumerate(p.read_text().splitlines())
        if private.search(line)
    ]
    assert not offenders, f"tools reach into netsim's private names: {offenders[:5]}"


#: the net that cannot cut through, as the headline runs it (configs/zenit.yaml's defaults)
SKIN_MODEL_SET = (
    "net.thread_contact",
    "contact.skin_law",
    "contact.skin_reach_speed",
    "sim.thread_law",
    "sim.thread_reach_speed",
    "sim.thread_retries",
    "sim.thread_retry_energy",
)


def _at(cfg, path: str):
    value = cfg
    for part in path.split("."):
        value = getattr(value, part)
    return value


@pytest.mark.parametrize("name", ["zenit_standard_closure", "envisat", "asteroid", "apollo_tumbling"])
def test_every_capture_configs_skin_variant_is_the_headlines_model_set(name):
    """-V skin on the configs that keep the source's knots-only net is the headline's net, field by field, so
    a table's "skin" rows mean one model set."""
    root = ROOT / "configs"
    headline = load_config(root / "zenit.yaml")
    skin = load_config(root / f"{name}.yaml", variants=["skin"])
    knots = load_config(root / f"{name}.yaml")
    assert knots.net.thread_contact == "knots", f"{name} ships the source's net"
    for path in SKIN_MODEL_SET:
        assert _at(skin, path) == _at(headline, path), (
            f"{name} -V skin: {path} = {_at(skin, path)!r}, the headline's {_at(headline, path)!r}"
        )
