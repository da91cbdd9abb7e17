"""Collision filtering bits (MuJoCo ``contype``/``conaffinity``), owned here for every component.

MuJoCo tests two geoms when ``contype1 & conaffinity2`` or ``contype2 & conaffinity1`` is non-zero, so
a net node meets a target hull through NET/TARGET without one explicit pair per node and hull (a
445-node net against 40 hulls would need 17 800 pairs). Node-node contacts use a second sphere per node
in their own class, so that each class carries its own contact parameters (MuJoCo takes a contact's
parameters from the geom of higher ``priority``: the node's sphere, for node-target contacts).
"""

NET = 1  # net nodes' spheres: meet targets
TARGET = 2  # target hulls: meet net nodes
NODE_NODE = 4  # the nodes' second spheres: meet each other
THREAD_SELF = 8  # the threads' skin meeting itself (net.thread_self_contact): a flex collides with itself only
# where its own contype and conaffinity share a bit

NODE_PRIORITY = 1  # node-target contacts take the node sphere's solref, solimp, friction
TARGET_PRIORITY = 0

#: the MJCF default class of the net's node spheres: targets find the node geoms by it (not by name)
NODE_CLASS = "net_node"


def node_class(spec):
    """The node spheres' default class in ``spec`` (created on first use; it sets nothing itself)."""
    return spec.find_default(NODE_CLASS) or spec.add_default(NODE_CLASS, spec.default)


def node_geoms(spec) -> list:
    """The net's node spheres in ``spec``: the geoms of the node class."""
    return [g for g in spec.geoms if g.classname.name == NODE_CLASS]
