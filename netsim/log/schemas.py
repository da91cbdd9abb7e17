"""Message schemas of a netsim log, built from what the components declare (no protoc needed).

Each component (netsim.observe) gets, under its key (``net``, ``winch``,
``cord/closing_1``, ``system``):

- ``/<key>/state``: one protobuf message ``netsim.<Key>State`` with ``t_s`` and one field per declared
  'value' observable (double for a scalar, repeated double for an array, flattened row-major);
- ``/<key>/<name>``: a ``foxglove.PointCloud`` (float64 columns) per 'points' observable, and a
  ``foxglove.PoseInFrame`` per 'pose' observable. Rerun and Foxglove open those as they are.

The net's node states are ``/net/nodes`` (x y z vx vy vz per node, thesis order). The log carries each
schema (MCAP schema records) and the declarations (the topology attachment), so the reader decodes a
log without knowing which components wrote it.
"""

from __future__ import annotations

import re

from google.protobuf import descriptor_pb2, descriptor_pool, message_factory

LAYOUT_VERSION = 2  # 1: the hand-wired topics of netsim <= 0.x (RunScalars, TetherScalars, ...)
FRAME_ID = "world"


def state_topic(key: str) -> str:
    return f"/{key}/state"


def observable_topic(key: str, name: str) -> str:
    return f"/{key}/{name}"


def message_name(key: str) -> str:
    """``cord/closing_1`` -> ``CordClosing1State`` (a protobuf identifier)."""
    return "".join(part.capitalize() for part in re.split(r"[^0-9A-Za-z]+", key) if part) + "State"


def state_fields(declarations: list[dict]) -> list[dict]:
    """The declared 'value' observables, which form the component's state message."""
    return [d for d in declarations if d["encoding"] == "value"]


def file_descriptor(key: str, declarations: list[dict]) -> descriptor_pb2.FileDescriptorProto:
    """A proto3 file with the component's state message: t_s, then one field per 'value' observable."""
    f = descriptor_pb2.FieldDescriptorProto
    fdp = descriptor_pb2.FileDescriptorProto(name=f"netsim/{key}.proto", package="netsim", syntax="proto3")
    msg = fdp.message_type.add(name=message_name(key))
    msg.field.add(name="t_s", number=1, type=f.TYPE_DOUBLE, label=f.LABEL_OPTIONAL)
    for number, d in enumerate(state_fields(declarations), start=2):
        label = f.LABEL_REPEATED if d["shape"] else f.LABEL_OPTIONAL
        msg.field.add(name=d["name"], number=number, type=f.TYPE_DOUBLE, label=label)
    return fdp


def state_message_class(fdp: descriptor_pb2.FileDescriptorProto):
    """The generated class of a state message, in a pool of its own (each log brings its schemas)."""
    pool = descriptor_pool.DescriptorPool()
    pool.Add(fdp)
    return message_factory.GetMessageClass(pool.FindMessageTypeByName(f"netsim.{fdp.message_type[0].name}"))


def file_descriptor_set(descriptor) -> bytes:
    """Serialized FileDescriptorSet of a message type and its dependencies (MCAP protobuf schema data)."""
    fds = descriptor_pb2.FileDescriptorSet()
    seen: set[str] = set()

    def add(fd) -> None:
        if fd.name in seen:
            return
        seen.add(fd.name)
        for dep in fd.dependencies:
            add(dep)
        proto = descriptor_pb2.FileDescriptorProto()
        fd.CopyToProto(proto)
        fds.file.append(proto)

    add(descriptor.file)
    return fds.SerializeToString()
