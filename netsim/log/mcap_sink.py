"""MCAP log writer: every component's declared observables (netsim.log.schemas: a state message per
component, point clouds and poses on their own topics), the resolved config, the MJCF and the parts'
records (with their declarations) as attachments, versions/seed as metadata.

Header records go first so that a killed run still leaves a log whose start is readable; chunks are
kept small and flushed so that little is lost (netsim.log.reader reads truncated files).
"""

from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np
from foxglove_schemas_protobuf.PackedElementField_pb2 import PackedElementField
from foxglove_schemas_protobuf.PointCloud_pb2 import PointCloud
from foxglove_schemas_protobuf.PoseInFrame_pb2 import PoseInFrame
from mcap.writer import CompressionType, Writer

from netsim.log import schemas
from netsim.log.sinks import RunHeader, Sample

CHUNK_BYTES = 64 * 1024  # uncompressed; a kill loses at most one chunk of samples


def _stamp(msg, t: float) -> None:
    sec = int(np.floor(t))
    msg.timestamp.seconds, msg.timestamp.nanos = sec, min(int(round((t - sec) * 1e9)), 999_999_999)


def encode_points(t: float, columns: np.ndarray, fields) -> bytes:
    """A foxglove.PointCloud of float64 columns [P, len(fields)] (identity pose)."""
    msg = PointCloud(frame_id=schemas.FRAME_ID, point_stride=8 * len(fields))
    _stamp(msg, t)
    msg.pose.position.x = msg.pose.position.y = msg.pose.position.z = 0.0
    msg.pose.orientation.w = 1.0  # Rerun needs an explicit pose (notes/ecosystem.md)
    msg.fields.extend(
        PackedElementField(name=n, offset=8 * i, type=PackedElementField.FLOAT64) for i, n in enumerate(fields)
    )
    msg.data = np.ascontiguousarray(columns, dtype="<f8").tobytes()
    return msg.SerializeToString()


def encode_pose(t: float, pose: np.ndarray) -> bytes:
    """foxglove.PoseInFrame from [x y z qw qx qy qz]."""
    msg = PoseInFrame(frame_id=schemas.FRAME_ID)
    _stamp(msg, t)
    msg.pose.position.x, msg.pose.position.y, msg.pose.position.z = (float(v) for v in pose[:3])
    o = msg.pose.orientation
    o.w, o.x, o.y, o.z = (float(v) for v in pose[3:7])
    return msg.SerializeToString()


class McapSink:
    """Writes ``run.mcap``. Use as a sink of :class:`netsim.sim.runner.Runner`.

    It iterates over the declarations in the header's topology (``parts`` -> ``observables``): one
    state message per component and one topic per 'points' or 'pose' observable
    (netsim.log.schemas); it names no component."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        self._file = open(self.path, "wb")
        self._writer = Writer(self._file, chunk_size=CHUNK_BYTES, compression=CompressionType.ZSTD)
        # per component: (key, state channel, state class, its 'value' names, [(name, channel, encoding, fields)])
        self._plan: list[tuple] = []
        self._open = False

    def _register(self, topic: str, descriptor) -> int:
        sid = self._writer.register_schema(
            name=descriptor.full_name, encoding="protobuf", data=schemas.file_descriptor_set(descriptor)
        )
        return self._writer.register_channel(topic=topic, message_encoding="protobuf", schema_id=sid)

    def begin(self, header: RunHeader) -> None:
        w = self._writer
        w.start(profile="", library="netsim")
        now = time.time_ns()
        w.add_metadata("netsim", header.metadata)
        w.add_attachment(now, 0, "config.yaml", "application/yaml", header.config_yaml.encode())
        w.add_attachment(now, 0, "scene.xml", "application/xml", header.scene_xml.encode())
        w.add_attachment(now, 0, "topology.json", "application/json", json.dumps(header.topology).encode())
        for key, record in header.topology["parts"].items():
            decls = record["observables"]
            cls = schemas.state_message_class(schemas.file_descriptor(key, decls))
            state_channel = self._register(schemas.state_topic(key), cls.DESCRIPTOR)
            values = [d["name"] for d in schemas.state_fields(decls)]
            others = []
            for d in decls:
                if d["encoding"] == "points":
                    others.append(
                        (
                            d["name"],
                            self._register(schemas.observable_topic(key, d["name"]), PointCloud.DESCRIPTOR),
                            "points",
                            tuple(d["fields"]),
                        )
                    )
                elif d["encoding"] == "pose":
                    others.append(
                        (
                            d["name"],
                            self._register(schemas.observable_topic(key, d["name"]), PoseInFrame.DESCRIPTOR),
                            "pose",
                            (),
                        )
                    )
            self._plan.append((key, state_channel, cls, values, others))
        self._file.flush()
        self._open = True

    def write(self, sample: Sample) -> None:
        ns = int(round(sample.t * 1e9))
        w = self._writer
        for key, state_channel, cls, values, others in self._plan:
            obs = sample.values[key]
            msg = cls(t_s=sample.t)
            for name in values:
                v = obs[name]
                if np.ndim(v) == 0:
                    setattr(msg, name, float(v))
                else:
                    getattr(msg, name).extend(np.asarray(v, float).ravel().tolist())
            w.add_message(state_channel, ns, msg.SerializeToString(), ns)
            for name, channel, encoding, fields in others:
                data = (
                    encode_points(sample.t, obs[name], fields)
                    if encoding == "points"
                    else encode_pose(sample.t, obs[name])
                )
                w.add_message(channel, ns, data, ns)

    def end(self, status: dict[str, str]) -> None:
        if not self._open:
            return
        self._writer.add_metadata("status", status)
        self._writer.finish()
        self._file.close()
        self._open = False
