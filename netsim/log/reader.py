"""Read a netsim MCAP log back into numpy, also when the file was cut short by a killed run."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from foxglove_schemas_protobuf.PointCloud_pb2 import PointCloud
from foxglove_schemas_protobuf.PoseInFrame_pb2 import PoseInFrame
from mcap.records import Attachment, Channel, Message, Metadata
from mcap.stream_reader import StreamReader

from netsim.log import schemas


class LogError(Exception):
    """The file is not a readable netsim log (one-line message)."""


#: the kinds of line the chaser's winch can reel (netsim.components.winch): the bead tether, or the
#: closing cords standing in for it (netsim.components.closing.CordLine)
LINE_KINDS = ("tether", "cord_line")


@dataclass
class RunLog:
    """A run as logged. Shapes: T samples, N nodes, K threads.

    Attributes:
        t: [T] [s]; pos, vel: [T, N, 3] [m], [m/s]; tension: [T, K] [N] (the net's, for convenience).
        parts: component key -> its record (kind, prefix, anchored, its own topology, ``observables``:
            the declarations, netsim.observe).
        channels: component key -> observable name -> values: [T] for a scalar, [T, *shape] for an
            array, a list of [P, F] arrays for 'points', [T, 7] for 'pose'; plus ``t_s`` [T].
        config_yaml, scene_xml: the attachments; metadata: versions, seed; status: how the run ended
        (empty if the file was truncated); truncated: True when the file ended before its footer.
    """

    t: np.ndarray
    pos: np.ndarray
    vel: np.ndarray
    tension: np.ndarray
    parts: dict
    channels: dict
    config_yaml: str = ""
    scene_xml: str = ""
    metadata: dict[str, str] = field(default_factory=dict)
    status: dict[str, str] = field(default_factory=dict)
    truncated: bool = False

    def __repr__(self) -> str:
        """One line (the arrays would fill a notebook cell): samples, span, sizes, parts and how it ended."""
        span = f"{self.t[0]:g}..{self.t[-1]:g} s" if len(self.t) else "no samples"
        ended = self.status.get("status", "truncated" if self.truncated else "unknown")
        return (
            f"RunLog({len(self.t)} samples, {span}, {self.pos.shape[1] if self.pos.ndim == 3 else 0} nodes, "
            f"{self.tension.shape[1] if self.tension.ndim == 2 else 0} threads, parts={sorted(self.parts)}, "
            f"status={ended!r})"
        )

    # ------------------------------------------------------------------ by component
    def part(self, key: str) -> dict | None:
        """The record of component ``key`` (``net``, ``winch``, ``target``, ``cord/closing_1``), or None."""
        return self.parts.get(key)

    def channel(self, key: str) -> dict:
        """The observables of component ``key`` over the samples ({} if the run has none)."""
        return self.channels.get(key, {})

    def reeled_line(self) -> tuple[str | None, dict]:
        """(key, observables) of the line the chaser's winch reels (:data:`LINE_KINDS`), or (None, {})."""
        for key in LINE_KINDS:
            if self.part(key) is not None:
                return key, self.channel(key)
        return None, {}

    def instances(self, kind: str) -> list[str]:
        """The keys of every component of ``kind``, in build order."""
        return [k for k, r in self.parts.items() if r["kind"] == kind]

    def declared(self, role: str) -> list[tuple[str, str]]:
        """(component key, observable name) of every observable with ``role`` (netsim.observe.Role)."""
        return [(k, d["name"]) for k, r in self.parts.items() for d in r["observables"] if d["role"] == role]

    # ------------------------------------------------------------------ the net
    @property
    def topology(self) -> dict:
        """The net's record (masses, links, rest lengths, ...)."""
        return self.parts["net"]

    @property
    def scalars(self) -> dict[str, np.ndarray]:
        """The net's scalar observables [T] by name, with ``t_s``."""
        return {k: v for k, v in self.channel("net").items() if isinstance(v, np.ndarray) and v.ndim == 1}

    @property
    def masses(self) -> np.ndarray:
        return np.asarray(self.topology["mass_kg"])

    @property
    def links(self) -> np.ndarray:
        return np.asarray(self.topology["links"], dtype=np.int64).reshape(-1, 2)

    @property
    def rest_length(self) -> np.ndarray:
        return np.asarray(self.topology["rest_length_m"])

    @property
    def stiffness(self) -> np.ndarray:
        return np.asarray(self.topology["stiffness_N_per_m"])

    @property
    def nodes_per_side(self) -> int | None:
        return self.topology.get("nodes_per_side")

    @property
    def mesh_length(self) -> float:
        """l0, an inner thread's rest length knot to knot [m] (logs before the cable net: thread 1's)."""
        l0 = self.topology.get("mesh_length_m")
        return float(self.rest_length[0] if l0 is None else l0)

    @property
    def n_knots(self) -> int:
        """The knots and corner bullets; a cable net's section points follow them."""
        return int(self.topology.get("n_knots", len(self.masses)))


def _decode_points(data: bytes, n_fields: int) -> np.ndarray:
    """[P, F] rows of a float64 PointCloud."""
    pc = PointCloud()
    pc.ParseFromString(data)
    if pc.point_stride != 8 * n_fields:
        raise LogError(f"unexpected point-cloud layout {[f.name for f in pc.fields]} (stride {pc.point_stride})")
    return np.frombuffer(pc.data, dtype="<f8").reshape(-1, n_fields)


def _decode_pose(data: bytes) -> np.ndarray:
    """[7] position and orientation (x y z, qw qx qy qz) of a PoseInFrame."""
    pm = PoseInFrame()
    pm.ParseFromString(data)
    p, o = pm.pose.position, pm.pose.orientation
    return np.array([p.x, p.y, p.z, o.w, o.x, o.y, o.z])


def _decoders(parts: dict) -> dict[str, tuple]:
    """topic -> (component key, observable name or None for the state message, decode) from the declarations."""
    out: dict[str, tuple] = {}
    for key, record in parts.items():
        decls = record["observables"]
        cls = schemas.state_message_class(schemas.file_descriptor(key, decls))

        def decode_state(data: bytes, cls=cls):
            msg = cls()
            msg.ParseFromString(data)
            return msg

        out[schemas.state_topic(key)] = (key, None, decode_state)
        for d in decls:
            topic = schemas.observable_topic(key, d["name"])
            if d["encoding"] == "points":
                out[topic] = (key, d["name"], lambda data, n=len(d["fields"]): _decode_points(data, n))  # noqa: B008 (binds n now)
            elif d["encoding"] == "pose":
                out[topic] = (key, d["name"], _decode_pose)
    return out


def read_log(path: str | Path) -> RunLog:
    """Read every sample of a log. A truncated file yields the samples written before the cut."""
    path = Path(path)
    if not path.is_file():
        raise LogError(f"{path}: no such log file")
    topics: dict[int, str] = {}
    attachments: dict[str, bytes] = {}
    metadata: dict[str, dict[str, str]] = {}
    raw: dict[str, dict[int, bytes]] = {}  # topic -> log time [ns] -> message (decoded once the declarations are known)
    truncated = False
    with open(path, "rb") as f:
        try:
            for rec in StreamReader(f, skip_magic=False).records:
                if isinstance(rec, Channel):
                    topics[rec.id] = rec.topic
                    raw.setdefault(rec.topic, {})
                elif isinstance(rec, Message):
                    topic = topics.get(rec.channel_id)
                    if topic is not None:
                        raw[topic][rec.log_time] = rec.data
                elif isinstance(rec, Attachment):
                    attachments[rec.name] = rec.data
                elif isinstance(rec, Metadata):
                    metadata[rec.name] = dict(rec.metadata)
        except Exception as exc:  # a cut file ends mid-record: decoder errors of any kind
            if not attachments:
                raise LogError(f"{path}: not a readable netsim log ({exc.__class__.__name__}: {exc})") from None
            truncated = True
    if "topology.json" not in attachments:
        raise LogError(f"{path}: no topology attachment (not a netsim log)")
    topology = json.loads(attachments["topology.json"])
    if topology.get("layout") != schemas.LAYOUT_VERSION:
        raise LogError(
            f"{path}: written with log layout {topology.get('layout', 1)} (hand-wired topics of an "
            f"older netsim); this netsim reads layout {schemas.LAYOUT_VERSION}: re-run the scenario "
            "or read it with the netsim that wrote it (its git_sha is in the log's metadata)"
        )
    parts = topology["parts"]
    decoders = _decoders(parts)
    # topic -> sample time [ns] -> its decoded message
    decoded: dict[str, dict[int, Any]] = {
        topic: {ns: decoders[topic][2](data) for ns, data in msgs.items()}
        for topic, msgs in raw.items()
        if topic in decoders
    }
    # keep only the sample times every topic has (a cut can split a sample)
    times_sets = [set(v) for v in decoded.values()]
    times = sorted(set.intersection(*times_sets)) if times_sets else []
    channels: dict[str, dict] = {}
    for key, record in parts.items():
        msgs = decoded.get(schemas.state_topic(key), {})
        ch: dict = {"t_s": np.array([msgs[ns].t_s for ns in times])}
        for d in record["observables"]:
            name, shape = d["name"], tuple(d["shape"])
            if d["encoding"] == "value":
                if shape:
                    ch[name] = np.array([list(getattr(msgs[ns], name)) for ns in times]).reshape(len(times), *shape)
                else:
                    ch[name] = np.array([getattr(msgs[ns], name) for ns in times])
            else:
                per = decoded.get(schemas.observable_topic(key, name), {})
                values = [per[ns] for ns in times]
                ch[name] = np.array(values).reshape(len(times), 7) if d["encoding"] == "pose" else values
        channels[key] = ch
    net = channels["net"]
    n, k = parts["net"]["n_nodes"], parts["net"]["n_threads"]
    states = np.array(net["nodes"]).reshape(len(times), n, 6)
    return RunLog(
        t=net["t_s"],
        pos=states[..., :3].copy(),
        vel=states[..., 3:].copy(),
        tension=np.asarray(net["tension_N"]).reshape(len(times), k),
        parts=parts,
        channels=channels,
        config_yaml=attachments.get("config.yaml", b"").decode(),
        scene_xml=attachments.get("scene.xml", b"").decode(),
        metadata=metadata.get("netsim", {}),
        status=metadata.get("status", {}),
        truncated=truncated,
    )


def export_npz(log: RunLog, out: str | Path) -> None:
    """The export contract: t [T], pos [T,N,3], vel [T,N,3], mass [N], links [K,2] (0-based, thesis
    order), rest_length [K], tension [T,K]; plus every other component's observables as
    ``<key>__<name>`` (key with '/' as '_'): [T] or [T, *shape]; 'points' NaN-padded to [T, P_max, F]."""
    arrays: dict[str, Any] = dict(
        t=log.t,
        pos=log.pos,
        vel=log.vel,
        mass=log.masses,
        links=log.links,
        rest_length=log.rest_length,
        tension=log.tension,
    )
    for key, ch in log.channels.items():
        prefix = key.replace("/", "_")
        for name, values in ch.items():
            if key == "net" and name in ("nodes", "tension_N", "t_s"):
                continue
            if key != "net" and name == "t_s":
                continue
            if isinstance(values, list):  # points
                p = max((len(v) for v in values), default=0)
                f = values[0].shape[1] if values else 3
                padded = np.full((len(values), p, f), np.nan)
                for i, v in enumerate(values):
                    padded[i, : len(v)] = v
                values = padded
            arrays[f"{prefix}__{name}"] = values
    np.savez_compressed(out, **arrays)
