"""MjSpec parts of the chaser, the tether and the winch (model.md §8).

Design (why a bead chain and not a 1D flexcomp): the net needs Euler with tension-only tendon limits;
a flexcomp's rod elasticity needs the `discrete` integrator, and one model has one integrator. The
tether is therefore a chain of beads (point masses on three slide joints, like the net's knots)
joined by tension-only segments that use the same tendon-limit law as the threads: each segment is
a spring EA/l_s, so the chain's axial stiffness is EA/L for any segment count (springs in series, no
(n-1)/n correction). Bending is a rotational spring EI/l_s between consecutive segments
(netsim.tether.bending).

Pay-out: the tether is stored on the drum as beads held at the chaser's port by `connect`
equalities. Between the port and the last released bead runs the *reel* segment, a tendon whose
rest length is what the winch has paid out beyond the released beads. When it exceeds one segment
length the next bead is released at the port (with the port's velocity: momentum is conserved); on
reel-in, a bead that reaches the port is stowed again. Elements (names are data):

- ``chaser`` body (free joint), site ``chaser/port`` at the centre of its bottom face;
- ``tether/bead_i`` (i = 1..n, bead 1 is nearest the net), stowed at the port;
- ``tether/segment_i``: tendon (attach node or bead i-1) -> bead i, rest length l_s (l_s/2 for i = 1:
  each bead carries the mass of the physical segment it is the midpoint of);
- ``tether/reel_i``: tendon port -> bead i (reel_0: port -> attach node); one is active at a time;
- ``tether/stow_i``: connect equality holding bead i at the port while it is on the drum.
Inactive segments and reels get an unreachable range, so they never create a constraint row.
"""
from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from netsim.config import ChaserConfig, TetherConfig, WinchConfig
from netsim.scene import names
from netsim.tether import properties as tp

UNREACHABLE_M = 1e6  # a tendon range no length reaches: the limit row never appears
TETHER_RGBA = (0.3, 0.8, 1.0, 1.0)


def bead(i: int) -> str:
    return f"tether/bead_{i}"


def segment(i: int) -> str:
    return f"tether/segment_{i}"


def reel(i: int) -> str:
    return f"tether/reel_{i}"


def stow(i: int) -> str:
    return f"tether/stow_{i}"


CHASER, PORT = "chaser", "chaser/port"


@dataclass(frozen=True)
class TetherDesign:
    """Numbers of the discretised tether (SI)."""

    n_beads: int
    segment_length: float
    bead_mass: float
    EA: float
    EI: float
    segment_damping: float
    attach_node: int  # 0-based net node index
    port_position: np.ndarray  # [3] world position of the port at t = 0
    chaser_position: np.ndarray  # [3] world position of the chaser's centre at t = 0
    chaser_mass: float
    chaser_velocity: tuple[float, float, float]
    bending: bool
    chaser_fixed: bool = False
    clamped: bool = False  # the line leaves the port along -z of the chaser with a bending moment (cantilever)
    rings: tuple = ()  # world points the massless reel cord passes through while no bead is out


def design(tether: TetherConfig, chaser: ChaserConfig, winch: WinchConfig, net) -> TetherDesign:
    if tether.attach_node is None and net.topology is None:
        raise ValueError("tether.attach_node: required for a net without square topology")
    attach = (tether.attach_node - 1) if tether.attach_node is not None else net.topology.central_node
    if not 0 <= attach < net.n_nodes:
        raise ValueError(f"tether.attach_node {tether.attach_node} is not a node of this net (1..{net.n_nodes})")
    l_s = tether.segment_length
    rho_l = tp.linear_density(tether.density, tether.radius)
    m_bead = rho_l * l_s
    EA = tp.axial_rigidity(tether.young_modulus, tether.radius)
    centre = np.array([0.0, 0.0, chaser.standoff + chaser.side / 2.0])
    if net.topology is not None:
        centre[:2] = net.positions[: net.topology.n_net_nodes, :2].mean(axis=0)
    port = centre - np.array([0.0, 0.0, chaser.side / 2.0])
    return TetherDesign(
        n_beads=int(np.ceil(tether.max_length / l_s - 1e-9)), segment_length=l_s, bead_mass=m_bead, EA=EA,
        EI=tp.bending_rigidity(tether.young_modulus, tether.radius),
        segment_damping=tp.segment_axial_damping(EA, l_s, m_bead, tether.axial_damping_ratio),
        attach_node=int(attach), port_position=port, chaser_position=centre,
        chaser_mass=chaser.mass + winch.mass, chaser_velocity=tuple(chaser.velocity), bending=tether.bending,
        chaser_fixed=chaser.fixed)


def segment_rest_lengths(d: "TetherDesign") -> np.ndarray:
    """[n] rest lengths: l_s/2 from the attach node to bead 1, then l_s (beads at segment midpoints)."""
    rest = np.full(d.n_beads, d.segment_length)
    rest[:1] = 0.5 * d.segment_length
    return rest


def add_tether(spec: mujoco.MjSpec, d: TetherDesign, chaser: ChaserConfig, timestep: float) -> None:
    """Add the chaser, the stowed beads, the segment/reel tendons and the stow equalities."""
    body = spec.worldbody.add_body(name=CHASER, pos=d.chaser_position)
    if not d.chaser_fixed:
        body.add_freejoint(name=CHASER)
    half = chaser.side / 2.0
    body.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=[half, half, half], mass=d.chaser_mass,
                  contype=0, conaffinity=0, rgba=(0.55, 0.55, 0.6, 1.0))
    body.add_site(name=PORT, pos=[0.0, 0.0, -half])
    for i in range(1, d.n_beads + 1):
        b = spec.worldbody.add_body(name=bead(i), pos=d.port_position)
        for axis, vec in (("x", (1.0, 0, 0)), ("y", (0, 1.0, 0)), ("z", (0, 0, 1.0))):
            b.add_joint(name=f"{bead(i)}_{axis}", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=vec)
        b.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[0.01, 0, 0], mass=d.bead_mass,
                   contype=0, conaffinity=0, rgba=TETHER_RGBA)
        b.add_site(name=bead(i))
        # stiff holding constraint (time constant 2 h, critically damped): the drum carries the bead
        spec.add_equality(name=stow(i), type=mujoco.mjtEq.mjEQ_CONNECT, name1=bead(i), name2=CHASER,
                          objtype=mujoco.mjtObj.mjOBJ_BODY, data=np.zeros(12),
                          solref=[2 * timestep, 1.0])
    ends = [names.node_site(d.attach_node)] + [bead(i) for i in range(1, d.n_beads + 1)]
    for i in range(1, d.n_beads + 1):
        t = spec.add_tendon(name=segment(i), limited=mujoco.mjtLimited.mjLIMITED_TRUE,
                            range=[0.0, UNREACHABLE_M], width=0.003, rgba=TETHER_RGBA)
        t.wrap_site(ends[i - 1])
        t.wrap_site(ends[i])
    for k, ring in enumerate(d.rings):
        spec.worldbody.add_site(name=f"tether/ring_{k + 1}", pos=np.asarray(ring, float))
    for i in range(0, d.n_beads + 1):
        t = spec.add_tendon(name=reel(i), limited=mujoco.mjtLimited.mjLIMITED_TRUE,
                            range=[0.0, UNREACHABLE_M], width=0.003, rgba=TETHER_RGBA)
        t.wrap_site(PORT)
        if i == 0:  # a frictionless cord through rings: its length is the sum of the pieces
            for k in range(len(d.rings)):
                t.wrap_site(f"tether/ring_{k + 1}")
        t.wrap_site(ends[i])
