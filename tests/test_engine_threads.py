"""MuJoCo's worker threads (sim.threads, mju_threadpool): a run is bit-identical at 1 and 2 threads,
a restored run keeps its own thread count, and a sweep divides the cores between its workers."""

from __future__ import annotations

import numpy as np

from netsim.config_io import load_config
from netsim.sim.engine import THREADS_ENV, MujocoEngine, default_threads
from netsim.sim.simulate import build
from netsim.sweep.run import threads_per_worker


def _box(tmp_path):
    import trimesh

    path = tmp_path / "box.stl"
    trimesh.creation.box(extents=(3.0, 3.0, 1.0)).export(str(path))
    return path


def _states(cfg, steps: int) -> np.ndarray:
    _, scene = build(cfg)
    engine = MujocoEngine(scene)
    out, contacts = [], 0
    for _ in range(steps):
        engine.advance(1)
        contacts = max(contacts, int(engine.data.ncon))
        out.append(np.concatenate([engine.data.qpos, engine.data.qvel]))
    engine.max_contacts = contacts
    return engine, np.array(out)


def test_a_run_with_contacts_is_bit_identical_at_one_and_two_threads(tmp_path):
    """The S1 net thrown onto a free, spinning box (collisions, friction, threads going taut): every
    state of 1.2 s (600 steps, the net on the box from ~0.6 s) is the same to the bit with 1 and 2
    MuJoCo threads. If MuJoCo ever makes them differ, sim.threads' description must say so."""
    base = [
        "target.kind=rigid",
        f"target.mesh={_box(tmp_path)}",
        "target.density=100",
        "target.position=[0,0,-1.2]",
        "target.angular_velocity_deg_s=[0,0,5]",
        "sim.timestep=2e-3",
        "output.progress=false",
    ]
    one, a = _states(load_config(None, [*base, "sim.threads=1"]), 600)
    two, b = _states(load_config(None, [*base, "sim.threads=2"]), 600)
    assert one.threads == 1 and two.threads == 2
    assert one.max_contacts > 0, "the net never touched the box: the case tests nothing"
    diff = np.abs(a - b).max()
    assert diff == 0.0, f"1 and 2 threads differ by up to {diff:.3e} in qpos/qvel"


def test_default_threads_follow_the_sweeps_share(monkeypatch):
    """Without sim.threads a run takes the sweep's share (NETSIM_THREADS), else the cores up to the
    cap; a sweep of as many workers as cores gives each point one thread."""
    import os

    monkeypatch.setenv(THREADS_ENV, "1")
    assert default_threads() == 1
    monkeypatch.delenv(THREADS_ENV)
    assert 1 <= default_threads() <= 2
    cores = len(os.sched_getaffinity(0))
    assert threads_per_worker(cores) == 1
    assert threads_per_worker(1) == min(2, cores)
