"""Config validation and the CLI's one-line errors."""

import subprocess
import sys

import pytest
import yaml

from netsim.config import ConfigError
from netsim.config_io import dump_config, load_config

NETSIM = [sys.executable, "-m", "netsim.cli"]


def netsim(*args, cwd=None):
    return subprocess.run([*NETSIM, *args], capture_output=True, text=True, cwd=cwd, timeout=120)


def write(tmp_path, text, name="bad.yaml"):
    p = tmp_path / name
    p.write_text(text)
    return p


BAD = [
    ("unknown key", "net:\n  nodes_per_side: 6\n  mesh_lenght: 1.0\n", "bad.yaml:3: net.mesh_lenght: unknown key"),
    ("wrong type", "sim:\n  duration: six\n", "bad.yaml:2: sim.duration: Input should be a valid number"),
    (
        "out of range",
        "net:\n  nodes_per_side: 1\n",
        "bad.yaml:2: net.nodes_per_side: Input should be greater than or equal to 2",
    ),
    ("negative timestep", "sim:\n  timestep: -1e-3\n", "bad.yaml:2: sim.timestep: Input should be greater than 0"),
    ("invalid yaml", "sim:\n  duration: [1, 2\n", "bad.yaml:3: invalid YAML"),
    ("not a mapping", "- a\n- b\n", "bad.yaml:1: <root>: expected a mapping"),
    # YAML keeps the last of two equal keys without a word: three shipped configs once locked their
    # winch at 17 s instead of the 15 s / 22 s their first line said
    (
        "duplicate key",
        "winch:\n  switch_time: 22.0\n  switch_time: 17.0\n",
        "bad.yaml:3: winch.switch_time: duplicate key (first set on line 2",
    ),
    (
        "period not whole steps",
        "sim:\n  timestep: 3e-3\noutput:\n  period: 0.01\n",
        "output.period (0.01 s) must be a whole multiple of sim.timestep",
    ),
    # the predictive law's options on another law were ignored without a word
    (
        "reach without its law",
        "sim:\n  thread_law: implicit\n  thread_reach_speed: 1.0\n",
        "sim.thread_reach_speed is an option of sim.thread_law 'predictive', not of 'implicit'",
    ),
    (
        "retry energy without retries",
        "sim:\n  thread_law: predictive\n  thread_retry_energy: 1.0e-3\n",
        "sim.thread_retry_energy needs sim.thread_retries > 0",
    ),
    (
        "skin reach on the resolved skin",
        "contact:\n  skin_law: resolved\n  skin_reach_speed: 1.0\n",
        "contact.skin_reach_speed: a contact found before it touches needs the implicit skin law",
    ),
]


@pytest.mark.parametrize("label,text,expected", BAD, ids=[b[0] for b in BAD])
def test_bad_config_is_one_line_error(tmp_path, label, text, expected):
    path = write(tmp_path, text)
    with pytest.raises(ConfigError) as exc:
        load_config(path)
    assert expected in str(exc.value)
    assert "\n" not in str(exc.value)


@pytest.mark.parametrize("label,text,expected", BAD[:3], ids=[b[0] for b in BAD[:3]])
def test_cli_bad_config(tmp_path, label, text, expected):
    path = write(tmp_path, text)
    r = netsim("run", str(path), "--out", str(tmp_path / "out"))
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and expected in lines[0], r.stderr
    assert "Traceback" not in r.stderr + r.stdout


def test_cli_missing_file(tmp_path):
    r = netsim("run", str(tmp_path / "nope.yaml"))
    assert r.returncode == 2 and r.stderr.strip() == f"error: {tmp_path / 'nope.yaml'}: no such config file"


PNG_HEADER = b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR"


def _bad_inputs(tmp_path, configs_dir):
    """(label, argv, what the one line must say) for inputs that once gave a traceback or misled."""
    (tmp_path / "picture.png").write_bytes(PNG_HEADER)
    (tmp_path / "empty.yaml").write_text("")
    (tmp_path / "a_file").write_text("x")
    log = tmp_path / "no_log.mcap"
    return [
        ("config not text", ["run", str(tmp_path / "picture.png")], "not a YAML text file (it is not UTF-8 text)"),
        ("empty config", ["run", str(tmp_path / "empty.yaml")], "the config file is empty"),
        ("folder as config", ["run", str(tmp_path)], "is a folder, not a config file"),
        (
            "scenario as sweep",
            ["sweep", str(configs_dir / "zenit.yaml"), "--out", str(tmp_path / "sw")],
            "a scenario config, not a sweep file",
        ),
        (
            "sweep not text",
            ["sweep", str(tmp_path / "picture.png"), "--out", str(tmp_path / "sw")],
            "not a YAML text file",
        ),
        (
            "export into a missing folder",
            ["export", str(log), str(tmp_path / "nope" / "out.npz")],
            "the folder " + str(tmp_path / "nope") + " does not exist",
        ),
        (
            "scene into a missing folder",
            ["scene", str(configs_dir / "deploy_5m.yaml"), "-o", str(tmp_path / "nope" / "s.xml")],
            "does not exist",
        ),
        ("plot into a file", ["plot", str(log), "--out", str(tmp_path / "a_file" / "plots")], "no such log file"),
    ]


@pytest.mark.parametrize("case", range(8))
def test_cli_bad_input_is_one_line_exit_2(tmp_path, configs_dir, case):
    label, argv, expected = _bad_inputs(tmp_path, configs_dir)[case]
    r = netsim(*argv)
    lines = r.stderr.strip().splitlines()
    assert r.returncode == 2, f"{label}: exit {r.returncode}, stderr {r.stderr[-500:]}"
    assert "Traceback" not in r.stderr + r.stdout, f"{label}: {r.stderr[-500:]}"
    assert len(lines) == 1 and expected in lines[0], f"{label}: {r.stderr}"


def test_cli_plot_into_a_file_names_the_file(tmp_path, configs_dir):
    # the output folder is checked before the log is read: any existing file stands for the log here
    log = tmp_path / "run.mcap"
    log.write_bytes(b"")
    (tmp_path / "a_file").write_text("x")
    r = netsim("plot", str(log), "--out", str(tmp_path / "a_file" / "plots"))
    assert r.returncode == 2 and r.stderr.strip() == (
        f"error: --out {tmp_path / 'a_file' / 'plots'}: {tmp_path / 'a_file'} is a file, not a folder"
    ), r.stderr


def test_cli_replay_without_display_says_how(tmp_path, configs_dir):
    import os

    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    r = subprocess.run(
        [*NETSIM, "replay", str(tmp_path / "run.mcap")], capture_output=True, text=True, env=env, timeout=120
    )
    if sys.platform.startswith("linux"):
        assert r.returncode == 2 and r.stderr.strip().startswith("error: no display to open the Rerun viewer on"), (
            r.stderr
        )
        assert "--save" in r.stderr


def test_cli_reference_engine_warns_how_long(configs_dir, tmp_path):
    r = netsim(
        "run", str(configs_dir / "capture_cylinder.yaml"), "--set", "sim.duration=0.002", "--out", str(tmp_path / "ref")
    )
    assert r.returncode == 0, r.stderr
    assert "warning: engine: reference" in r.stderr and "--engine mujoco" in r.stderr, r.stderr


def test_cli_bad_override(configs_dir, tmp_path):
    r = netsim("run", str(configs_dir / "deploy_5m.yaml"), "--set", "sim.duratoin=1", "--out", str(tmp_path))
    assert r.returncode == 2 and r.stderr.strip() == "error: --set: sim.duratoin: unknown key", r.stderr
    r = netsim("run", str(configs_dir / "deploy_5m.yaml"), "--set", "sim.duration", "--out", str(tmp_path))
    assert r.returncode == 2 and "expected KEY=VALUE" in r.stderr


def test_overrides_and_resolved_config_round_trip(configs_dir, tmp_path):
    cfg = load_config(
        configs_dir / "deploy_5m.yaml", ["sim.timestep=1e-4", "net.nodes_per_side=7", "sim.gravity=[0, 0, -9.81]"]
    )
    assert cfg.sim.timestep == 1e-4 and cfg.net.nodes_per_side == 7 and cfg.sim.gravity == (0, 0, -9.81)
    resolved = write(tmp_path, dump_config(cfg), "resolved.yaml")
    assert load_config(resolved) == cfg
    assert yaml.safe_load(dump_config(cfg))["sim"]["duration"] == 6.0


def test_defaults_are_the_specs_S1_values():
    """A config with no file is the spec's S1 (docs/models/scenarios.md: Ns 6, l0 1 m, m_CM 0.5 kg, t_f 6 s)."""
    cfg = load_config(None)
    assert (cfg.net.nodes_per_side, cfg.net.mesh_length, cfg.net.corner_mass, cfg.sim.duration) == (6, 1.0, 0.5, 6.0), (
        cfg.net
    )


def test_named_winch_controls_are_model_md_section_8():
    """configs/data/winch_controls.yaml holds the named controls: D2-D5 switch at t_w, the capture controls at
    docs/models/chaser_tether_winch.md#chaser's absolute times; every name the schema accepts is there."""
    from typing import get_args

    from netsim.config import WinchConfig, named_winch_controls

    names = set(get_args(WinchConfig.model_fields["control"].annotation)) - {"custom"}
    assert names == set(named_winch_controls()), names ^ set(named_winch_controls())
    d3 = WinchConfig(control="D3", switch_time=12.5).phases()
    assert [(p.start, p.mode, p.rate) for p in d3] == [(0.0, "free", d3[0].rate), (12.5, "rate", -1.5)]
    c6 = WinchConfig(control="C6").phases()
    assert [(p.start, p.mode) for p in c6] == [(0.0, "free"), (18.0, "rate"), (19.0, "rate"), (30.0, "free")]
    assert [p.rate for p in c6[1:3]] == [-2.0, 0.5]
