"""The capture target in the MuJoCo scene: a fixed cylinder and one explicit contact pair per node.

Contact law (the MuJoCo engine runs the linear model of model.md §9 only). Each node-target contact
is an explicit ``<pair>`` (so its stiffness, damping and friction are exactly the pair's, not a mix
of two geoms' values) with condim 3, an elliptic friction cone and mu = mu_k (MuJoCo has one
Coulomb coefficient; the nodes slide for most of a capture). The normal row is a linear
spring-damper F = k_c delta + c_c d delta/dt with the pair's k_c, c_c (netsim.contact.pairs), mapped to
solver parameters by the same backward-Euler derivation as the threads (netsim.scene.threads,
'implicit' law, with w = the node body's invweight0): stable at the thread timesteps. Two
differences from the reference engine's linear model follow from MuJoCo's constraint formulation:
the normal force cannot pull (f >= 0), and a contact exists from the step after it starts.

Node-node contacts (``contact.node_node``) go through contype/conaffinity, frictionless, with the
knot-knot (or bullet) parameters of each geom mixed by MuJoCo (an approximation: the reference
engine has exact per-pair parameters).
"""
from __future__ import annotations

import mujoco
import numpy as np

from netsim.scene.threads import thread_solver_parameters

TARGET_GEOM = "target"
TARGET_RGBA = (0.55, 0.6, 0.7, 1.0)


def pair_name(index0: int) -> str:
    return f"target_node_{index0 + 1}"


def add_target(spec: mujoco.MjSpec, cylinder, net, node_node: bool, frictional: bool = True) -> None:
    """Add the fixed cylinder, enable contacts, and add a node-target pair for every node (condim 3
    with friction, 1 without)."""
    spec.option.disableflags &= ~int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
    spec.option.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
    spec.worldbody.add_geom(name=TARGET_GEOM, type=mujoco.mjtGeom.mjGEOM_CYLINDER,
                            size=[cylinder.radius, 0.5 * cylinder.height, 0], pos=np.asarray(cylinder.centre, float),
                            contype=0, conaffinity=0, rgba=TARGET_RGBA)
    for g in spec.geoms:
        if g.name.startswith("node_"):
            g.contype = 1 if node_node else 0
            g.conaffinity = 1 if node_node else 0
            g.condim = 1
            g.friction = [0.0, 0.0, 0.0]
    for i in range(net.n_nodes):
        spec.add_pair(name=pair_name(i), geomname1=TARGET_GEOM, geomname2=_node_geom(i), condim=3 if frictional else 1)


def _node_geom(i: int) -> str:
    return f"node_{i + 1}"


def set_contact_parameters(model: mujoco.MjModel, pairs, twin_pairs, node_body_ids: np.ndarray, timestep: float) -> None:
    """Write the pair solref/solimp/friction from the physical k_c, c_c, mu_k (after compiling)."""
    w = model.body_invweight0[node_body_ids, 0]
    solref, solimp = thread_solver_parameters("implicit", pairs.k_lin, pairs.c_lin, w, timestep)
    ids = np.array([mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_PAIR, pair_name(i)) for i in range(pairs.size)])
    model.pair_solref[ids] = solref
    model.pair_solreffriction[ids] = 0.0  # friction rows use solref
    model.pair_solimp[ids] = solimp
    model.pair_friction[ids, 0] = pairs.mu_k
    model.pair_friction[ids, 1] = pairs.mu_k
    model.pair_friction[ids, 2:] = 0.0
    if twin_pairs is not None:
        # node-node: per-geom parameters of each node against its twin (netsim.contact.pairs.twin_pairs;
        # the w of two equal nodes is 2/m); MuJoCo mixes the two geoms' solrefs
        geom_ids = np.array([mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, _node_geom(i))
                             for i in range(node_body_ids.size)])
        sr, si = thread_solver_parameters("implicit", twin_pairs.k_lin, twin_pairs.c_lin, 2.0 * w, timestep)
        model.geom_solref[geom_ids] = sr
        model.geom_solimp[geom_ids] = si
