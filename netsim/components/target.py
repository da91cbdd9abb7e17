"""The capture target as a component: a fixed cylinder and one explicit contact pair per node.

Contact law (the MuJoCo engine runs the linear model of docs/models/contact.md#normal-force only). Each node-target contact
is an explicit ``<pair>`` (so its stiffness, damping and friction are exactly the pair's, not a mix
of two geoms' values) with condim 3, an elliptic friction cone and mu = mu_k (MuJoCo has one
Coulomb coefficient; the nodes slide for most of a capture). The normal row is a linear
spring-damper F = k_c delta + c_c d delta/dt with the pair's k_c, c_c (netsim.contact.pairs), mapped to
solver parameters by netsim.contact.pairs.pair_solver_parameters (``contact.mujoco_law``; w = the node
body's invweight0). Two
differences from the reference engine's linear model follow from MuJoCo's constraint formulation:
the normal force cannot pull (f >= 0), and a contact exists from the step after it starts.

Node-node contacts (``contact.node_node``) go through contype/conaffinity, frictionless, with the
knot-knot (or bullet) parameters of each geom mixed by MuJoCo (an approximation: the reference
engine has exact per-pair parameters).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, cast

import mujoco
import numpy as np

from netsim.contact.observables import contact_observables
from netsim.contact.pairs import pair_solver_parameters
from netsim.laws.tendon_limit import elastic_energy, spring_energy_at_force
from netsim.lifecycle import Component, SceneParts
from netsim.scene import collision, names

if TYPE_CHECKING:  # pragma: no cover
    from netsim.net.readout import NetReadout

TARGET_GEOM = "target"
TARGET_RGBA = (0.55, 0.6, 0.7, 1.0)


def pair_name(index0: int) -> str:
    return f"target_node_{index0 + 1}"


def add_target(spec: mujoco.MjSpec, cylinder, net, node_node: bool, frictional: bool = True) -> None:
    """Add the fixed cylinder, enable contacts, and add a node-target pair for every node (condim 3
    with friction, 1 without)."""
    spec.option.disableflags &= ~int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
    spec.option.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
    spec.worldbody.add_geom(
        name=TARGET_GEOM,
        type=mujoco.mjtGeom.mjGEOM_CYLINDER,
        size=[cylinder.radius, 0.5 * cylinder.height, 0],
        pos=np.asarray(cylinder.centre, float),
        contype=0,
        conaffinity=0,
        rgba=TARGET_RGBA,
    )
    for g in collision.node_geoms(spec):
        g.contype = 1 if node_node else 0
        g.conaffinity = 1 if node_node else 0
        g.condim = 1
        g.friction = [0.0, 0.0, 0.0]
    for i in range(net.n_nodes):
        spec.add_pair(name=pair_name(i), geomname1=TARGET_GEOM, geomname2=_node_geom(i), condim=3 if frictional else 1)


def _node_geom(i: int) -> str:
    return f"node_{i + 1}"


def set_contact_parameters(
    model: mujoco.MjModel,
    pairs,
    twin_pairs,
    node_body_ids: np.ndarray,
    timestep: float,
    law: str = "implicit",
    omega_h: float = 0.3,
) -> ContactStiffness:
    """Write the pair solref/solimp/friction from the physical k_c, c_c, mu_k (after compiling), by
    netsim.contact.pairs.pair_solver_parameters; returns the rows' stiffnesses."""
    w = model.body_invweight0[node_body_ids, 0]
    solref, solimp, k_target, _ = pair_solver_parameters(pairs, w, timestep, law, omega_h)
    k_twin = None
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
        geom_ids = np.array(
            [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, _node_geom(i)) for i in range(node_body_ids.size)]
        )
        sr, si, k_twin, _ = pair_solver_parameters(twin_pairs, 2.0 * w, timestep, law, omega_h)
        model.geom_solref[geom_ids] = sr
        model.geom_solimp[geom_ids] = si
    return ContactStiffness(target=k_target, twin=k_twin, implicit_knots=law == "implicit")


@dataclass(frozen=True)
class ContactStiffness:
    """The normal rows' spring stiffnesses [N/m], for the contacts' elastic energy: ``target`` [N] each
    node's against the target, ``twin`` [N] each node's against an identical node (None without
    node-node contacts; MuJoCo mixes the two geoms' solref, so a pair's is taken as the mean of the
    two), ``skin`` a thread's against the target (one value for the whole skin, or None)."""

    target: np.ndarray
    twin: np.ndarray | None = None
    skin: float | None = None
    implicit_knots: bool = False  # the nodes' rows follow the 'implicit' law (contact.mujoco_law)
    implicit_skin: bool = False  # the skin's rows do (contact.skin_law)
    #: [N] each node's row against the target follows the 'implicit' law (a cable net's section points may take
    #: the skin's, contact.section_point_law); None: every node's is the knots' (``implicit_knots``)
    implicit_nodes: np.ndarray | None = None

    def node_is_implicit(self, i: int) -> bool:
        return bool(self.implicit_nodes[i]) if self.implicit_nodes is not None else self.implicit_knots

    @property
    def any_implicit(self) -> bool:
        nodes = bool(np.any(self.implicit_nodes)) if self.implicit_nodes is not None else self.implicit_knots
        return nodes or self.implicit_knots or self.implicit_skin


def node_geom_table(model: mujoco.MjModel, n_nodes: int) -> np.ndarray:
    """[ngeom] the 0-based node of each node sphere (either of a node's two spheres), -1 elsewhere."""
    table = np.full(model.ngeom, -1, dtype=np.int64)
    for i in range(n_nodes):
        for name in (names.node_body(i), names.node_node_geom(i)):
            gid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, name)
            if gid >= 0:
                table[gid] = i
    return table


def contact_kind(c, is_target: np.ndarray, geom_to_node: np.ndarray) -> tuple[str | None, int, int]:
    """What a MuJoCo contact ``c`` is to the net, the one classification the readout and the books share:
    ('threads', -1, -1) two threads of the skin (net.thread_self_contact); ('thread', elem, -1) a thread
    of the skin against the target; ('node', node, -1) a node against the target; ('nodes', i, j) two
    nodes; (None, -1, -1) anything else (a flex or a geom against neither)."""
    g1, g2 = c.geom
    if c.flex[0] >= 0 and c.flex[1] >= 0:
        return "threads", -1, -1
    if c.flex[0] >= 0 or c.flex[1] >= 0:  # one side is the skin: its geom index is -1
        if is_target[g1] if g1 >= 0 else is_target[g2]:
            return "thread", int(c.elem[0] if c.flex[0] >= 0 else c.elem[1]), -1
        return None, -1, -1
    if is_target[g1] or is_target[g2]:
        i = int(geom_to_node[g2 if is_target[g1] else g1])
        return ("node", i, -1) if i >= 0 else (None, -1, -1)
    if geom_to_node[g1] >= 0 and geom_to_node[g2] >= 0:
        return "nodes", int(geom_to_node[g1]), int(geom_to_node[g2])
    return None, -1, -1


def contact_readout(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    is_target: np.ndarray,
    geom_to_node: np.ndarray,
    n_nodes: int,
    f6: np.ndarray,
    skin=None,
) -> dict:
    """The contacts of the last step: node-target contacts pressing (f_n > 0) and node-node ones, and
    per node the normal force and the friction magnitude against the target [N] (summed over its
    contact points). ``skin``: (links [K, 2], node positions [N, 3]) of the threads' collision skin
    (net.thread_contact 'skin'): a thread's contact counts as a target contact, and its force goes to
    the thread's two knots in proportion to where along the thread it presses."""
    F_n, F_t = np.zeros(n_nodes), np.zeros(n_nodes)
    n_target = n_node = 0
    for k in range(data.ncon):
        c = data.contact[k]
        if c.efc_address < 0:
            continue
        kind, a, _ = contact_kind(c, is_target, geom_to_node)
        if kind is None:
            continue
        mujoco.mj_contactForce(model, data, k, f6)
        if kind in ("threads", "nodes"):  # thread-thread (net.thread_self_contact) or node-node
            n_node += int(f6[0] > 0.0)
        elif kind == "thread":  # a thread of the skin against a target hull
            if skin is not None and f6[0] > 0.0:
                links, pos = skin
                i, j = links[a]
                d = pos[j] - pos[i]
                s = float(np.clip(np.dot(c.pos - pos[i], d) / max(float(d @ d), 1e-300), 0.0, 1.0))
                n_target += 1
                ft = float(np.hypot(f6[1], f6[2]))
                F_n[i] += (1.0 - s) * f6[0]
                F_n[j] += s * f6[0]
                F_t[i] += (1.0 - s) * ft
                F_t[j] += s * ft
        elif f6[0] > 0.0:  # a node against the target
            n_target += 1
            F_n[a] += f6[0]
            F_t[a] += float(np.hypot(f6[1], f6[2]))
    return {"target_contacts": n_target, "node_contacts": n_node, "normal_force_N": F_n, "friction_force_N": F_t}


def contact_elastic_energy(
    model: mujoco.MjModel,
    contacts: mujoco.MjData,
    data: mujoco.MjData,
    is_target: np.ndarray,
    geom_to_node: np.ndarray,
    stiffness: ContactStiffness,
    f6: np.ndarray,
) -> float:
    """The contact springs' stored energy [J]: node-target, thread-target (the skin) and node-node
    contacts, each by its row's law (``stiffness.implicit_knots``, ``stiffness.implicit_skin``):

    - an explicit row (the 'resolved' law) pushes with k delta at the delta it finds, so its spring holds
      k delta^2 / 2 at the geometric depth of the current state: ``contacts``, data whose collision ran
      at the positions now (netsim.sim.engine.MujocoEngine.contacts_now; the main data's contacts are
      a step behind the positions whose kinetic energy the books add);
    - an implicit row (backward Euler) solves for the force at the end of the step, f = k delta+: its
      spring holds f^2 / (2 k) with f the row's force in the last step (``data``). A contact the collision
      finds at the new positions has not been solved yet; its geometric depth (up to v h) is not
      stored energy, and booking it read as a rise of 57 E0 on the headline with the implicit skin."""
    energy = 0.0

    def classify(c):
        """(stiffness, implicit) of a contact's spring, or None when it has none of the net's."""
        kind, i, j = contact_kind(c, is_target, geom_to_node)
        if kind in ("threads", "thread"):  # the skin meets itself with its own spring
            return (stiffness.skin, stiffness.implicit_skin) if stiffness.skin is not None else None
        if kind == "node":
            return float(stiffness.target[i]), stiffness.node_is_implicit(i)
        if kind == "nodes" and stiffness.twin is not None:
            return 0.5 * float(stiffness.twin[i] + stiffness.twin[j]), stiffness.implicit_knots
        return None

    for k in range(contacts.ncon):
        c = contacts.contact[k]
        depth = c.includemargin - c.dist  # > 0: the spring is compressed
        if depth > 0.0:
            law = classify(c)
            if law is not None and not law[1]:
                energy += elastic_energy(law[0], depth)
    if stiffness.any_implicit:
        for k in range(data.ncon):
            c = data.contact[k]
            if c.efc_address < 0:
                continue
            law = classify(c)
            if law is not None and law[1]:
                mujoco.mj_contactForce(model, data, k, f6)
                energy += spring_energy_at_force(law[0], float(f6[0]))
    return energy


def target_contact_observables(target) -> list:
    """A MuJoCo target's contact observables: contact_readout once a sample, the threads' skin included
    (``target.skin``: the net component when its threads carry one, else None)."""
    skin = target.skin

    def read(engine):
        threads = (skin.net.links, skin.positions()) if skin is not None else None
        out = contact_readout(
            target.model, target.data, target._is_target, target._geom_to_node, target.net.n_nodes, target._f6, threads
        )
        out["contact_elastic_energy_J"] = contact_elastic_energy(
            target.model,
            engine.contacts_now(),
            target.data,
            target._is_target,
            target._geom_to_node,
            target.contact_stiffness,
            target._f6,
        )
        return out

    return contact_observables(read, elastic=True)


class CylinderTarget(Component):
    """A fixed cylinder (scenario S4) with per-node contact pairs.

    Args: cylinder: netsim.contact.geometry.Cylinder; pairs: node-target PairSet; twin_pairs: per-node
    node-node parameters or None (no node-node contacts); timestep h [s]."""

    kind = "target"

    def __init__(self, cylinder, pairs, twin_pairs, timestep: float, law: str = "implicit", omega_h: float = 0.3):
        self.cylinder, self.pairs, self.twin_pairs, self.h = cylinder, pairs, twin_pairs, timestep
        self.law, self.omega_h = law, omega_h

    def add_to_spec(self, spec: mujoco.MjSpec, parts: SceneParts) -> None:
        self.net = cast("NetReadout", parts.require("net", "the target")).net  # the kind "net" reads out a LumpedNet
        add_target(
            spec,
            self.cylinder,
            self.net,
            node_node=self.twin_pairs is not None,
            frictional=bool(np.any(self.pairs.mu_k > 0)),
        )

    def after_compile(self, model: mujoco.MjModel) -> None:
        body_ids = np.array([model.body(names.node_body(i)).id for i in range(self.net.n_nodes)])
        self.contact_stiffness = set_contact_parameters(
            model, self.pairs, self.twin_pairs, body_ids, self.h, self.law, self.omega_h
        )

    def bind(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        self.model, self.data = model, data
        self._is_target = np.zeros(model.ngeom, bool)
        self._is_target[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, TARGET_GEOM)] = True
        self._geom_to_node = node_geom_table(model, self.net.n_nodes)
        self._f6 = np.zeros(6)

    anchored = True  # the cylinder is fixed in the world
    skin = None  # its contacts are explicit node pairs: the threads' skin never meets it

    def observables(self) -> list:
        return target_contact_observables(self)

    def topology(self) -> dict:
        c = self.cylinder
        return {"kind": "cylinder", "centre_m": list(c.centre), "radius_m": c.radius, "height_m": c.height}
