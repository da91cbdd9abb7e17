"""MCAP log writer: node states as foxglove PointClouds, scalars and tensions as netsim protobufs,
the resolved config, the MJCF and the net topology as attachments, versions/seed as metadata.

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
    msg.fields.extend(PackedElementField(name=n, offset=8 * i, type=PackedElementField.FLOAT64)
                      for i, n in enumerate(fields))
    msg.data = np.ascontiguousarray(columns, dtype="<f8").tobytes()
    return msg.SerializeToString()


def encode_nodes(t: float, positions: np.ndarray, velocities: np.ndarray) -> bytes:
    """A foxglove.PointCloud of node states (float64 x y z vx vy vz)."""
    return encode_points(t, np.hstack([positions, velocities]), schemas.NODE_FIELDS)


def encode_pose(t: float, pose: np.ndarray) -> bytes:
    """foxglove.PoseInFrame from [x y z qw qx qy qz]."""
    msg = PoseInFrame(frame_id=schemas.FRAME_ID)
    _stamp(msg, t)
    msg.pose.position.x, msg.pose.position.y, msg.pose.position.z = (float(v) for v in pose[:3])
    o = msg.pose.orientation
    o.w, o.x, o.y, o.z = (float(v) for v in pose[3:7])
    return msg.SerializeToString()


class McapSink:
    """Writes ``run.mcap``. Use as a sink of :class:`netsim.sim.runner.Runner`."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        self._file = open(self.path, "wb")
        self._writer = Writer(self._file, chunk_size=CHUNK_BYTES, compression=CompressionType.ZSTD)
        self._scalars_cls = schemas.message_class("netsim.RunScalars")
        self._tensions_cls = schemas.message_class("netsim.ThreadTensions")
        self._tether_cls = schemas.message_class("netsim.TetherScalars")
        self._contact_cls = schemas.message_class("netsim.ContactState")
        self._target_cls = schemas.message_class("netsim.TargetState")
        self._cords_cls = schemas.message_class("netsim.CordsState")
        self._winches_cls = schemas.message_class("netsim.WinchesState")
        self._channels: dict[str, int] = {}
        self._open = False

    def _register(self, topic: str, descriptor) -> None:
        sid = self._writer.register_schema(name=descriptor.full_name, encoding="protobuf",
                                           data=schemas.file_descriptor_set(descriptor))
        self._channels[topic] = self._writer.register_channel(topic=topic, message_encoding="protobuf",
                                                              schema_id=sid)

    def begin(self, header: RunHeader) -> None:
        w = self._writer
        w.start(profile="", library="netsim")
        now = time.time_ns()
        w.add_metadata("netsim", header.metadata)
        w.add_attachment(now, 0, "config.yaml", "application/yaml", header.config_yaml.encode())
        w.add_attachment(now, 0, "scene.xml", "application/xml", header.scene_xml.encode())
        w.add_attachment(now, 0, "topology.json", "application/json", json.dumps(header.topology).encode())
        self._register(schemas.NODES_TOPIC, PointCloud.DESCRIPTOR)
        self._register(schemas.SCALARS_TOPIC, self._scalars_cls.DESCRIPTOR)
        self._register(schemas.TENSIONS_TOPIC, self._tensions_cls.DESCRIPTOR)
        if header.topology.get("tether"):
            self._register(schemas.TETHER_SHAPE_TOPIC, PointCloud.DESCRIPTOR)
            self._register(schemas.TETHER_SCALARS_TOPIC, self._tether_cls.DESCRIPTOR)
            self._register(schemas.CHASER_POSE_TOPIC, PoseInFrame.DESCRIPTOR)
        if header.topology.get("target"):
            self._register(schemas.CONTACT_TOPIC, self._contact_cls.DESCRIPTOR)
            if header.topology["target"].get("kind") == "rigid":
                self._register(schemas.TARGET_STATE_TOPIC, self._target_cls.DESCRIPTOR)
        self._cord_names = [c["name"] for c in header.topology.get("cords", [])]
        self._winch_names = list(header.topology.get("closing_winches", []))
        if self._cord_names:
            self._register(schemas.CORDS_TOPIC, self._cords_cls.DESCRIPTOR)
            self._register(schemas.CORD_POINTS_TOPIC, PointCloud.DESCRIPTOR)
        if self._winch_names:
            self._register(schemas.WINCHES_TOPIC, self._winches_cls.DESCRIPTOR)
        self._file.flush()
        self._open = True

    def write(self, sample: Sample) -> None:
        ns = int(round(sample.t * 1e9))
        w = self._writer
        w.add_message(self._channels[schemas.NODES_TOPIC], ns,
                      encode_nodes(sample.t, sample.positions, sample.velocities), ns)
        w.add_message(self._channels[schemas.SCALARS_TOPIC], ns,
                      self._scalars_cls(**sample.scalars).SerializeToString(), ns)
        ten = self._tensions_cls(t_s=sample.t)
        ten.tension_N.extend(sample.tensions.tolist())
        w.add_message(self._channels[schemas.TENSIONS_TOPIC], ns, ten.SerializeToString(), ns)
        extra = sample.extra
        if "contact" in extra and schemas.CONTACT_TOPIC in self._channels:
            c = extra["contact"]
            msg = self._contact_cls(t_s=sample.t, target_contacts=float(c["target_contacts"]),
                                    node_contacts=float(c["node_contacts"]))
            msg.normal_force_N.extend(np.asarray(c["normal_force_N"], float).tolist())
            msg.friction_force_N.extend(np.asarray(c["friction_force_N"], float).tolist())
            w.add_message(self._channels[schemas.CONTACT_TOPIC], ns, msg.SerializeToString(), ns)
        if "target_state" in extra and schemas.TARGET_STATE_TOPIC in self._channels:
            msg = self._target_cls(**schemas.target_state_message(sample.t, extra["target_state"]))
            w.add_message(self._channels[schemas.TARGET_STATE_TOPIC], ns, msg.SerializeToString(), ns)
        if "cords" in extra and schemas.CORDS_TOPIC in self._channels:
            cords = extra["cords"]
            msg = self._cords_cls(t_s=sample.t)
            for name in schemas.CORD_FIELDS:
                getattr(msg, name).extend([float(cords[c][name]) for c in self._cord_names])
            w.add_message(self._channels[schemas.CORDS_TOPIC], ns, msg.SerializeToString(), ns)
            pts = np.concatenate([np.asarray(cords[c]["points"], float) for c in self._cord_names])
            w.add_message(self._channels[schemas.CORD_POINTS_TOPIC], ns, encode_points(sample.t, pts, ("x", "y", "z")), ns)
        if "winches" in extra and schemas.WINCHES_TOPIC in self._channels:
            ws = extra["winches"]
            msg = self._winches_cls(t_s=sample.t)
            for name in schemas.WINCH_FIELDS:
                getattr(msg, name).extend([float(ws[c][name]) if ws[c][name] == ws[c][name] else float("nan")
                                           for c in self._winch_names])
            w.add_message(self._channels[schemas.WINCHES_TOPIC], ns, msg.SerializeToString(), ns)
        if "tether_scalars" in extra and schemas.TETHER_SCALARS_TOPIC in self._channels:
            w.add_message(self._channels[schemas.TETHER_SHAPE_TOPIC], ns,
                          encode_points(sample.t, extra["tether_shape"], ("x", "y", "z")), ns)
            w.add_message(self._channels[schemas.TETHER_SCALARS_TOPIC], ns,
                          self._tether_cls(**extra["tether_scalars"]).SerializeToString(), ns)
            w.add_message(self._channels[schemas.CHASER_POSE_TOPIC], ns, encode_pose(sample.t, extra["chaser_pose"]), ns)

    def end(self, status: dict[str, str]) -> None:
        if not self._open:
            return
        self._writer.add_metadata("status", status)
        self._writer.finish()
        self._file.close()
        self._open = False


def topology_record(net) -> dict:
    """JSON-able description of the lumped net (float64 round-trips exactly through repr)."""
    topo = net.topology
    return {
        "n_nodes": net.n_nodes,
        "n_threads": net.n_threads,
        "nodes_per_side": topo.nodes_per_side if topo is not None else None,
        "mass_kg": net.masses.tolist(),
        "radius_m": net.radii.tolist(),
        "is_corner_mass": net.is_corner_mass.tolist(),
        "fixed": net.fixed.tolist(),
        "links": net.links.tolist(),
        "rest_length_m": net.rest_length.tolist(),
        "stiffness_N_per_m": net.stiffness.tolist(),
        "damping_Ns_per_m": net.damping.tolist(),
        "damping_frequency_rad_s": net.damping_frequency,
    }
