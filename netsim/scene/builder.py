"""MjSpec scene generation: global options, then every component adds itself (netsim.components),
compile, let the components set what needs the compiled model, and copy it back into the spec so the
saved MJCF is the model that runs."""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import mujoco
import numpy as np

from netsim.lifecycle import Component, SceneParts
from netsim.net.model import LumpedNet

# the threads' collision skin (net.thread_contact: skin) is a flex without elasticity on purpose: the tendon
# limits are the threads' law (docs/notes/cable_net.md); MuJoCo's warning about it says nothing to a user
_SKIN_WARNING = r".*is not rigid and has no equality constraints or passive forces"


def _quiet_skin(call):
    """``call()`` with MuJoCo's warning about an elasticity-free flex silenced (only there: no global filter)."""
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message=_SKIN_WARNING)
        return call()


_INTEGRATORS = {"euler": mujoco.mjtIntegrator.mjINT_EULER, "implicitfast": mujoco.mjtIntegrator.mjINT_IMPLICITFAST}
SOLVERS = {"cg": mujoco.mjtSolver.mjSOL_CG, "newton": mujoco.mjtSolver.mjSOL_NEWTON, "pgs": mujoco.mjtSolver.mjSOL_PGS}


@dataclass(frozen=True)
class SceneSettings:
    """Engine settings that shape the generated model."""

    timestep: float
    thread_law: str = "implicit"
    integrator: str = "euler"
    solver: str = "newton"
    solver_iterations: int = 20
    solver_tolerance: float = 1e-10
    gravity: tuple[float, float, float] = (0.0, 0.0, 0.0)
    arena_memory_mb: float | None = None  # None: MuJoCo's own estimate
    threads: int | None = None  # MuJoCo's worker threads (None: netsim.sim.engine.default_threads())

    @classmethod
    def from_config(cls, sim) -> SceneSettings:
        return cls(
            timestep=sim.timestep,
            thread_law=sim.thread_law,
            integrator=sim.integrator,
            solver=sim.solver,
            solver_iterations=sim.solver_iterations,
            solver_tolerance=sim.solver_tolerance,
            gravity=tuple(sim.gravity),
            arena_memory_mb=sim.arena_memory_mb,
            threads=sim.threads,
        )


@dataclass
class Scene:
    """A compiled scene, the spec it came from (with the physical solrefs copied back) and its parts."""

    spec: mujoco.MjSpec
    model: mujoco.MjModel
    net: LumpedNet
    settings: SceneSettings
    parts: SceneParts

    def to_xml(self) -> str:
        """Exact MJCF of the compiled model (no 6-digit rounding: ``savecompiled=False``)."""
        self.spec.compiler.savecompiled = False
        return _quiet_skin(self.spec.to_xml)


def new_spec(settings: SceneSettings, model_name: str = "netsim") -> mujoco.MjSpec:
    spec = mujoco.MjSpec()
    spec.modelname = model_name
    spec.compiler.autolimits = True
    opt = spec.option
    opt.timestep = settings.timestep
    opt.integrator = _INTEGRATORS[settings.integrator]
    opt.solver = SOLVERS[settings.solver]
    opt.iterations = settings.solver_iterations
    opt.tolerance = settings.solver_tolerance
    opt.gravity = np.asarray(settings.gravity, float)
    if settings.arena_memory_mb is not None:
        spec.memory = int(settings.arena_memory_mb * 2**20)
    # Contacts only with a target (its component enables them); a NaN must surface as divergence
    # instead of a silent reset of the state.
    # Islands off: with constraint islands (MuJoCo 4 default) the solution of a chaser held to its
    # stowed tether beads was not M qacc = f to the solver tolerance, and the system momentum drifted
    # by 1e-4 N s in 3 s (measured); without them it is conserved to 1e-15.
    opt.disableflags |= (
        mujoco.mjtDisableBit.mjDSBL_CONTACT | mujoco.mjtDisableBit.mjDSBL_AUTORESET | mujoco.mjtDisableBit.mjDSBL_ISLAND
    )
    return spec


def build_scene(
    net: LumpedNet, settings: SceneSettings, components: list[Component], model_name: str = "netsim"
) -> Scene:
    """Build every component into one spec, compile, let each set its compiled-model parameters, and
    copy those back into the spec. ``components`` come from netsim.components.components_for (or are
    assembled by hand for a verification stand); the first must be the net."""
    parts = SceneParts(components)
    spec = new_spec(settings, model_name)
    for c in parts:
        c.add_to_spec(spec, parts)
    model = _quiet_skin(spec.compile)
    for c in parts:
        c.after_compile(model)
    # The initial velocities are state, not model; they are set by the engine. Copy the solrefs
    # into the spec so that the saved MJCF is the model that runs.
    spec.copy_back(model)
    return Scene(spec=spec, model=model, net=net, settings=settings, parts=parts)
