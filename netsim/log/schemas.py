"""Message schemas of a netsim log (protobuf, built at run time: no protoc needed).

Topics:
- ``/net/nodes``: ``foxglove.PointCloud`` with packed float64 fields x y z vx vy vz per node, in the
  thesis order (net knots row by row, then the four corner masses). Rerun and Foxglove open it as is.
- ``/net/scalars``: ``netsim.RunScalars``, one per output sample (energies, work, tensions, momentum).
- ``/net/tensions``: ``netsim.ThreadTensions``, the tension of every thread in thesis order.
- with a target: ``/contact/state`` (``netsim.ContactState``: contact counts, and per node the normal
  force and the friction force magnitude against the target).
- with a rigid target: ``/target/state`` (``netsim.TargetState``: centre of mass, attitude quaternion,
  velocity, world angular velocity and angular momentum).
- with closing cords: ``/cords/state`` (``netsim.CordsState``: per cord length, rest length, tension,
  peak tension since the last sample), ``/cords/points`` (``foxglove.PointCloud``, float64 x y z: every
  cord's points, in route order, cord after cord), and for the corner-mass winches ``/winches/state``
  (``netsim.WinchesState``).
- with a tether: ``/tether/shape`` (``foxglove.PointCloud``, float64 x y z: attach node, released
  beads, port), ``/tether/scalars`` (``netsim.TetherScalars``), ``/chaser/pose``
  (``foxglove.PoseInFrame``).
"""
from __future__ import annotations

from functools import lru_cache

from google.protobuf import descriptor_pb2, descriptor_pool, message_factory

NODES_TOPIC = "/net/nodes"
SCALARS_TOPIC = "/net/scalars"
TENSIONS_TOPIC = "/net/tensions"
TETHER_SHAPE_TOPIC = "/tether/shape"
TETHER_SCALARS_TOPIC = "/tether/scalars"
CHASER_POSE_TOPIC = "/chaser/pose"
CONTACT_TOPIC = "/contact/state"
TARGET_STATE_TOPIC = "/target/state"
CORDS_TOPIC = "/cords/state"
CORD_POINTS_TOPIC = "/cords/points"
WINCHES_TOPIC = "/winches/state"
#: per-cord fields (repeated, one value per cord in topology["cords"] order) and per closing winch
CORD_FIELDS = ("length_m", "rest_length_m", "tension_N", "peak_tension_N")
WINCH_FIELDS = ("length_m", "speed_m_s", "rate_cmd_m_s", "motor_force_N", "motor_work_J", "slipping")
FRAME_ID = "world"
NODE_FIELDS = ("x", "y", "z", "vx", "vy", "vz")

#: Per-sample scalars, SI units in the names. Order is the protobuf field order (append only).
SCALAR_FIELDS = (
    "t_s",
    "kinetic_energy_J",
    "strain_energy_J",
    "mechanical_energy_J",
    "thread_work_J",
    "external_work_J",
    "max_tension_N",
    "peak_tension_since_last_N",
    "taut_threads",
    "momentum_x_Ns",
    "momentum_y_Ns",
    "momentum_z_Ns",
)


#: Tether/winch/chaser scalars (only in runs with a tether), SI units in the names.
TETHER_SCALAR_FIELDS = (
    "t_s",
    "tether_length_m",
    "tether_span_m",
    "winch_rate_cmd_m_s",
    "winch_tension_N",
    "tether_max_tension_N",
    "released_beads",
    "bending_energy_J",
    "system_kinetic_energy_J",
    "system_momentum_x_Ns",
    "system_momentum_y_Ns",
    "system_momentum_z_Ns",
    "chaser_vx_m_s",
    "chaser_vy_m_s",
    "chaser_vz_m_s",
    "tether_strain_energy_J",
    "winch_speed_m_s",
    "motor_force_N",
    "motor_work_J",
    "winch_slipping",
    "release_energy_J",
    "release_energy_gained_J",
    "pickup_work_J",
    "drum_radius_m",
    "closing_pull_work_J",
    "closing_latched_pairs",
)


#: Rigid-target state fields, SI units in the names (netsim.components.rigid_target.RigidTarget.state).
TARGET_STATE_FIELDS = ("t_s", "x_m", "y_m", "z_m", "qw", "qx", "qy", "qz", "vx_m_s", "vy_m_s", "vz_m_s",
                       "wx_rad_s", "wy_rad_s", "wz_rad_s", "Lx_Nms", "Ly_Nms", "Lz_Nms")


def target_state_message(t: float, state: dict) -> dict:
    """The TargetState fields of a RigidTarget.state() at time t."""
    vals = [t, *state["position_m"], *state["quat"], *state["velocity_m_s"], *state["angular_velocity_rad_s"],
            *state["angular_momentum_Nms"]]
    return {name: float(v) for name, v in zip(TARGET_STATE_FIELDS, vals)}


@lru_cache(maxsize=None)
def _netsim_pool() -> descriptor_pool.DescriptorPool:
    f = descriptor_pb2.FieldDescriptorProto
    fdp = descriptor_pb2.FileDescriptorProto(name="netsim/log.proto", package="netsim", syntax="proto3")
    scal = fdp.message_type.add(name="RunScalars")
    for number, name in enumerate(SCALAR_FIELDS, start=1):
        scal.field.add(name=name, number=number, type=f.TYPE_DOUBLE, label=f.LABEL_OPTIONAL)
    tet = fdp.message_type.add(name="TetherScalars")
    for number, name in enumerate(TETHER_SCALAR_FIELDS, start=1):
        tet.field.add(name=name, number=number, type=f.TYPE_DOUBLE, label=f.LABEL_OPTIONAL)
    con = fdp.message_type.add(name="ContactState")
    con.field.add(name="t_s", number=1, type=f.TYPE_DOUBLE, label=f.LABEL_OPTIONAL)
    con.field.add(name="target_contacts", number=2, type=f.TYPE_DOUBLE, label=f.LABEL_OPTIONAL)
    con.field.add(name="node_contacts", number=3, type=f.TYPE_DOUBLE, label=f.LABEL_OPTIONAL)
    con.field.add(name="normal_force_N", number=4, type=f.TYPE_DOUBLE, label=f.LABEL_REPEATED)
    con.field.add(name="friction_force_N", number=5, type=f.TYPE_DOUBLE, label=f.LABEL_REPEATED)
    tgt = fdp.message_type.add(name="TargetState")
    for number, name in enumerate(TARGET_STATE_FIELDS, start=1):
        tgt.field.add(name=name, number=number, type=f.TYPE_DOUBLE, label=f.LABEL_OPTIONAL)
    for msg_name, fields in (("CordsState", CORD_FIELDS), ("WinchesState", WINCH_FIELDS)):
        m = fdp.message_type.add(name=msg_name)
        m.field.add(name="t_s", number=1, type=f.TYPE_DOUBLE, label=f.LABEL_OPTIONAL)
        for number, name in enumerate(fields, start=2):
            m.field.add(name=name, number=number, type=f.TYPE_DOUBLE, label=f.LABEL_REPEATED)
    ten = fdp.message_type.add(name="ThreadTensions")
    ten.field.add(name="t_s", number=1, type=f.TYPE_DOUBLE, label=f.LABEL_OPTIONAL)
    ten.field.add(name="tension_N", number=2, type=f.TYPE_DOUBLE, label=f.LABEL_REPEATED)
    pool = descriptor_pool.DescriptorPool()
    pool.Add(fdp)
    return pool


def message_class(full_name: str):
    """The generated class of a netsim message, e.g. ``netsim.RunScalars``."""
    return message_factory.GetMessageClass(_netsim_pool().FindMessageTypeByName(full_name))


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
