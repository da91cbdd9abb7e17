"""MjSpec scene generation for a lumped net: nodes as sphere bodies on three slide joints, threads as
tension-only spatial tendons whose solver parameters come from :mod:`netsim.scene.threads`."""
from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from netsim.net.model import LumpedNet
from netsim.scene import names
from netsim.scene import target as target_scene
from netsim.scene.threads import thread_solver_parameters

_INTEGRATORS = {"euler": mujoco.mjtIntegrator.mjINT_EULER,
                "implicitfast": mujoco.mjtIntegrator.mjINT_IMPLICITFAST}
_SOLVERS = {"cg": mujoco.mjtSolver.mjSOL_CG, "newton": mujoco.mjtSolver.mjSOL_NEWTON,
            "pgs": mujoco.mjtSolver.mjSOL_PGS}
_AXES = {"x": (1.0, 0.0, 0.0), "y": (0.0, 1.0, 0.0), "z": (0.0, 0.0, 1.0)}
NET_RGBA = (0.9, 0.75, 0.2, 1.0)
CORNER_RGBA = (0.7, 0.7, 0.75, 1.0)


@dataclass(frozen=True)
class SceneSettings:
    """Engine settings that shape the generated model."""

    timestep: float
    thread_law: str = "implicit"
    integrator: str = "euler"
    solver: str = "cg"
    solver_iterations: int = 200
    solver_tolerance: float = 1e-12
    gravity: tuple[float, float, float] = (0.0, 0.0, 0.0)

    @classmethod
    def from_config(cls, sim) -> "SceneSettings":
        return cls(timestep=sim.timestep, thread_law=sim.thread_law, integrator=sim.integrator,
                   solver=sim.solver, solver_iterations=sim.solver_iterations,
                   solver_tolerance=sim.solver_tolerance, gravity=tuple(sim.gravity))


@dataclass
class Scene:
    """A compiled scene and the spec it came from (with the physical solrefs copied back)."""

    spec: mujoco.MjSpec
    model: mujoco.MjModel
    net: LumpedNet
    settings: SceneSettings
    tether: object = None  # netsim.tether.scene.TetherDesign when the chaser and tether are modelled

    def to_xml(self) -> str:
        """Exact MJCF of the compiled model (no 6-digit rounding: ``savecompiled=False``)."""
        self.spec.compiler.savecompiled = False
        return self.spec.to_xml()


def build_spec(net: LumpedNet, settings: SceneSettings, model_name: str = "netsim") -> mujoco.MjSpec:
    spec = mujoco.MjSpec()
    spec.modelname = model_name
    spec.compiler.autolimits = True
    opt = spec.option
    opt.timestep = settings.timestep
    opt.integrator = _INTEGRATORS[settings.integrator]
    opt.solver = _SOLVERS[settings.solver]
    opt.iterations = settings.solver_iterations
    opt.tolerance = settings.solver_tolerance
    opt.gravity = np.asarray(settings.gravity, float)
    # Contacts only with a target (netsim.scene.target enables them); a NaN must surface as divergence instead of a silent reset of the state.
    # Islands off: with constraint islands (MuJoCo 4 default) the solution of a chaser held to its
    # stowed tether beads was not M qacc = f to the solver tolerance, and the system momentum drifted
    # by 1e-4 N s in 3 s (measured); without them it is conserved to 1e-15.
    opt.disableflags |= (mujoco.mjtDisableBit.mjDSBL_CONTACT | mujoco.mjtDisableBit.mjDSBL_AUTORESET
                         | mujoco.mjtDisableBit.mjDSBL_ISLAND)

    for i in range(net.n_nodes):
        body = spec.worldbody.add_body(name=names.node_body(i), pos=net.positions[i])
        if not net.fixed[i]:
            for axis, vec in _AXES.items():
                body.add_joint(name=names.node_joint(i, axis), type=mujoco.mjtJoint.mjJNT_SLIDE, axis=vec)
        body.add_geom(name=names.node_body(i), type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[net.radii[i], 0, 0],
                      mass=float(net.masses[i]), contype=0, conaffinity=0,
                      rgba=CORNER_RGBA if net.is_corner_mass[i] else NET_RGBA)
        body.add_site(name=names.node_site(i))

    for k, (i, j) in enumerate(net.links):
        tendon = spec.add_tendon(name=names.thread_tendon(k), limited=mujoco.mjtLimited.mjLIMITED_TRUE,
                                 range=[0.0, float(net.rest_length[k])], width=0.002,
                                 rgba=(0.95, 0.95, 0.95, 1.0))
        tendon.wrap_site(names.node_site(int(i)))
        tendon.wrap_site(names.node_site(int(j)))
    return spec


def build_scene(net: LumpedNet, settings: SceneSettings, model_name: str = "netsim",
                tether=None, chaser=None, target=None) -> Scene:
    """Build, compile, set the physical thread parameters, and copy them back into the spec.

    ``tether`` (a netsim.tether.scene.TetherDesign) and ``chaser`` (ChaserConfig) add the chaser,
    tether and winch parts; ``target`` = (cylinder, target pairs, twin pairs or None) adds the capture
    target (netsim.scene.target)."""
    spec = build_spec(net, settings, model_name)
    if target is not None:
        target_scene.add_target(spec, target[0], net, node_node=target[2] is not None,
                                frictional=bool(np.any(target[1].mu_k > 0)))
    if tether is not None:
        from netsim.tether import scene as tether_scene

        tether_scene.add_tether(spec, tether, chaser, settings.timestep)
    model = spec.compile()
    if tether is not None:
        seg = np.array([model.tendon(tether_scene.segment(i)).id for i in range(1, tether.n_beads + 1)], dtype=np.int64)
        rest = tether_scene.segment_rest_lengths(tether)
        solref, solimp = thread_solver_parameters(
            "implicit" if settings.thread_law == "predictive" else settings.thread_law,
            tether.EA / rest, np.full(seg.size, tether.segment_damping),
            model.tendon_invweight0[seg], settings.timestep)
        model.tendon_solref_lim[seg] = solref
        model.tendon_solimp_lim[seg] = solimp
    tendon_ids = np.array([model.tendon(names.thread_tendon(k)).id for k in range(net.n_threads)], dtype=np.int64)
    solref, solimp = thread_solver_parameters(settings.thread_law, net.stiffness, net.damping,
                                              model.tendon_invweight0[tendon_ids], settings.timestep)
    model.tendon_solref_lim[tendon_ids] = solref
    model.tendon_solimp_lim[tendon_ids] = solimp
    if target is not None:
        body_ids = np.array([model.body(names.node_body(i)).id for i in range(net.n_nodes)])
        target_scene.set_contact_parameters(model, target[1], target[2], body_ids, settings.timestep)
    # The initial velocities are state, not model; they are set by the engine. Copy the solrefs
    # into the spec so that the saved MJCF is the model that runs.
    spec.copy_back(model)
    return Scene(spec=spec, model=model, net=net, settings=settings, tether=tether)
