"""A rigid target from a mesh (docs/models/targets.md#target-bodies): a free (tumbling) or fixed body whose collision geometry
is the convex decomposition of its mesh (netsim.targets.decompose), with the published mass
properties (netsim.targets.assets), and the contact of every net node with every hull.

- Body frame = the centre-of-mass frame with the mesh's axes: the free joint's translation is the
  centre of mass and the mass matrix is block-diagonal (m, I_body), which the exact torque-free
  rotation (netsim.laws.rigid_body) relies on. Mesh vertices are shifted by -com.
- Mass, centre of mass and full inertia are explicit; the visual mesh and the hulls carry no mass.
- Contact: geom classes, not pairs (netsim.scene.collision). Each node sphere carries the parameters
  of its pair with this target, from the materials (netsim.contact.pairs.target_pairs: the linear
  spring-damper k_c, c_c and mu_k), mapped to solver parameters by
  netsim.contact.pairs.pair_solver_parameters (``contact.mujoco_law``) with w = the node's and the
  target's invweight0; the node sphere's priority makes MuJoCo use them. Node-node contacts (``contact.node_node``) go through a second sphere per node with
  the knot-knot parameters (netsim.contact.pairs.twin_pairs).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, cast

import mujoco
import numpy as np

from netsim.components.target import ContactStiffness, node_geom_table
from netsim.contact.pairs import pair_solver_parameters
from netsim.contact.speculative import rows_at_true_separation
from netsim.laws.quaternion import euler_xyz_to_quat
from netsim.laws.rigid_body import torque_free_step
from netsim.lifecycle import Component, SceneParts
from netsim.scene import collision, names

if TYPE_CHECKING:  # pragma: no cover
    from netsim.components.net import NetComponent

VISUAL_RGBA = (0.62, 0.66, 0.74, 1.0)
HULL_RGBA = (0.3, 0.7, 0.9, 0.35)
VISUAL_GROUP, HULL_GROUP = 1, 3
ROTATION_SUBSTEPS = 2


def _mj_quat_to_mat(q) -> np.ndarray:
    """MuJoCo's own rotation matrix of q: the state written into MjData must be the engine's to the
    bit (netsim.laws.quaternion.quat_to_matrix explains why)."""
    R = np.empty(9)
    mujoco.mju_quat2Mat(R, np.asarray(q, float))
    return R.reshape(3, 3)


class RigidTarget(Component):
    """A rigid target body with convex-hull collision.

    Args: asset: netsim.targets.assets.TargetAsset; hulls: netsim.targets.decompose.HullSet;
    target_cfg: the config's ``target`` section (pose, velocities, fixed); pairs: node-target PairSet;
    twin_pairs: per-node node-node parameters or None; timestep h [s]."""

    kind = "target"
    skin = None  # set at build: the net component, when its threads carry a collision skin

    def __init__(
        self,
        asset,
        hulls,
        target_cfg,
        pairs,
        twin_pairs,
        timestep: float,
        law: str = "resolved",
        omega_h: float = 0.3,
        skin_law: str = "resolved",
        section_point_law: str = "knots",
        skin_reach_speed: float = 0.0,
    ):
        self.asset, self.hulls, self.cfg = asset, hulls, target_cfg
        self.pairs, self.twin_pairs, self.h = pairs, twin_pairs, timestep
        self.law, self.omega_h, self.skin_law = law, omega_h, skin_law
        self.section_point_law = section_point_law  # 'skin' or 'knots': whose law a cable net's section points take
        # m: the skin's contacts are found this far before they touch (contact.skin_reach_speed x h; see mid_step)
        self.skin_margin = float(skin_reach_speed) * timestep
        self.fixed = bool(target_cfg.fixed)
        self.quat0 = euler_xyz_to_quat(target_cfg.orientation_deg)
        self.max_hull_vertices = int(asset.decomposition.get("max_ch_vertex", 48))

    # ------------------------------------------------------------------ build
    def add_to_spec(self, spec: mujoco.MjSpec, parts: SceneParts) -> None:
        net_part = cast("NetComponent", parts.require("net", "the target"))  # the kind "net" is this class
        self.net = net = net_part.net
        # the threads' collision skin, if the net has one: the contact readout shares its forces
        self.skin = net_part if net_part.config.thread_contact == "skin" else None
        spec.option.disableflags &= ~int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
        spec.option.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
        a = self.asset
        body = spec.worldbody.add_body(
            name=names.TARGET_BODY, pos=np.asarray(self.cfg.position, float), quat=self.quat0
        )
        if not self.fixed:
            body.add_freejoint(name=names.TARGET_JOINT)
        I = a.inertia
        body.explicitinertial = True
        body.mass = float(a.mass)
        body.ipos = np.zeros(3)
        body.fullinertia = [I[0, 0], I[1, 1], I[2, 2], I[0, 1], I[0, 2], I[1, 2]]
        mesh = a.load_mesh()
        spec.add_mesh(
            name=names.TARGET_VISUAL,
            uservert=(np.asarray(mesh.vertices) - a.com).ravel().tolist(),
            userface=np.asarray(mesh.faces).ravel().tolist(),
        )
        body.add_geom(
            name=names.TARGET_VISUAL,
            type=mujoco.mjtGeom.mjGEOM_MESH,
            meshname=names.TARGET_VISUAL,
            contype=0,
            conaffinity=0,
            group=VISUAL_GROUP,
            rgba=VISUAL_RGBA,
            mass=0.0,
        )
        for k, (v, f) in enumerate(self.hulls.hulls):
            spec.add_mesh(
                name=names.target_hull(k),
                uservert=(v - a.com).ravel().tolist(),
                userface=np.asarray(f).ravel().tolist(),
                # a hull overlapped across its seams may hold more vertices than CoACD's cap
                maxhullvert=max(self.max_hull_vertices, len(v)),
                inertia=mujoco.mjtMeshInertia.mjMESH_INERTIA_CONVEX,
            )
            body.add_geom(
                name=names.target_hull(k),
                type=mujoco.mjtGeom.mjGEOM_MESH,
                meshname=names.target_hull(k),
                contype=collision.TARGET,
                conaffinity=collision.NET,
                condim=3,
                priority=collision.TARGET_PRIORITY,
                group=HULL_GROUP,
                rgba=HULL_RGBA,
                mass=0.0,
            )
        frictional = bool(np.any(self.pairs.mu_k > 0))
        for g in collision.node_geoms(spec):
            g.contype, g.conaffinity = collision.NET, collision.TARGET
            g.condim = 3 if frictional else 1
            g.priority = collision.NODE_PRIORITY
        if self.twin_pairs is not None:
            for i in range(net.n_nodes):
                nb = spec.body(names.node_body(i))
                nb.add_geom(
                    name=names.node_node_geom(i),
                    type=mujoco.mjtGeom.mjGEOM_SPHERE,
                    size=[float(net.radii[i]), 0, 0],
                    mass=0.0,
                    contype=collision.NODE_NODE,
                    conaffinity=collision.NODE_NODE,
                    condim=1,
                    group=4,
                )

    def after_compile(self, model: mujoco.MjModel) -> None:
        n = self.net.n_nodes
        node_bodies = np.array([model.body(names.node_body(i)).id for i in range(n)])
        target_body = model.body(names.TARGET_BODY).id
        w = model.body_invweight0[node_bodies, 0] + model.body_invweight0[target_body, 0]
        solref, solimp, self.k_eff, self.c_eff = pair_solver_parameters(self.pairs, w, self.h, self.law, self.omega_h)
        knots_solref = solref.copy()  # every node at the knots' law: what the skin's median knot is chosen by
        # a cable net's section points, with the skin on, take the threads' own law when contact.section_point_law
        # is 'skin' (they are points of a thread); the knots keep theirs (contact.mujoco_law)
        self._implicit_nodes = np.full(n, self.law == "implicit")
        if self.skin is not None and self.section_point_law == "skin" and self.skin_law != self.law:
            points = np.arange(self.net.n_knots, n)
            solref[points], solimp[points], self.k_eff[points], self.c_eff[points] = pair_solver_parameters(
                self.pairs.subset(points), w[points], self.h, self.skin_law, self.omega_h
            )
            self._implicit_nodes[points] = self.skin_law == "implicit"
        gids = np.array([model.geom(names.node_body(i)).id for i in range(n)])
        model.geom_solref[gids] = solref
        model.geom_solimp[gids] = solimp
        model.geom_friction[gids, 0] = self.pairs.mu_k
        model.geom_friction[gids, 1:] = 0.0
        k_skin = k_twin = None
        if self.skin is not None:
            # the threads' skin meets the hulls with an inner knot's contact law (one solref for the whole
            # flex: the knots' own differ only where their masses do, and the corner masses never touch by
            # their threads alone); the median knot's, to stay clear of the corner masses' values
            knots = np.flatnonzero(~self.net.is_corner_mass)
            mid = knots[np.argsort(knots_solref[knots, 0])[len(knots) // 2]]
            fid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_FLEX, "net/threads")
            sr, si, k = solref[mid], solimp[mid], float(self.k_eff[mid])
            if self.skin_law != self.law:  # contact.skin_law: the skin's own mapping of the same k_c, c_c
                s1, i1, k1, _ = pair_solver_parameters(
                    self.pairs.subset(slice(mid, mid + 1)), w[mid : mid + 1], self.h, self.skin_law, self.omega_h
                )
                sr, si, k = s1[0], i1[0], float(k1[0])
            model.flex_solref[fid] = sr
            k_skin = k
            # a flex-geom pair's margin is the larger of the two: the hulls keep 0, so only the skin's contacts
            # are found early (mid_step takes the margin back out of their rows)
            model.flex_margin[fid] = self.skin_margin
            model.flex_solimp[fid] = si
            model.flex_friction[fid] = [float(np.median(self.pairs.mu_k[knots])), 0.0, 0.0]
        if self.twin_pairs is not None:
            nn = np.array([model.geom(names.node_node_geom(i)).id for i in range(n)])
            sr, si, k_twin, _ = pair_solver_parameters(
                self.twin_pairs, 2.0 * model.body_invweight0[node_bodies, 0], self.h, self.law, self.omega_h
            )
            model.geom_solref[nn] = sr
            model.geom_solimp[nn] = si
            model.geom_friction[nn] = 0.0
        self.contact_stiffness = ContactStiffness(
            target=self.k_eff,
            twin=k_twin,
            skin=k_skin,
            implicit_knots=self.law == "implicit",
            implicit_nodes=self._implicit_nodes,
            implicit_skin=self.skin_law == "implicit",
        )

    @property
    def needs_mid_step(self) -> bool:
        """Whether the skin's contacts are found before they touch: their rows are then rewritten each step."""
        return self.skin is not None and self.skin_margin > 0.0

    def mid_step(self, engine) -> None:
        """Speculative skin contacts (contact.skin_reach_speed): the skin's contacts, found within the flex's
        margin, get the implicit law's rows at their true separation (netsim.contact.speculative)."""
        rows_at_true_separation(engine.model, engine.data)

    # ------------------------------------------------------------------ run
    def bind(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        self.model, self.data = model, data
        self.body_id = model.body(names.TARGET_BODY).id
        self._is_target = np.zeros(model.ngeom, bool)
        self._is_target[np.flatnonzero(model.geom_bodyid == self.body_id)] = True
        self._geom_to_node = node_geom_table(model, self.net.n_nodes)
        self._f6 = np.zeros(6)
        R = _mj_quat_to_mat(model.body_iquat[self.body_id])
        self.inertia_body = R @ np.diag(model.body_inertia[self.body_id]) @ R.T  # [kg m^2], the compiled one
        self._I_inv = np.linalg.inv(self.inertia_body)
        if not self.fixed:
            j = model.joint(names.TARGET_JOINT).id
            self._qadr, self._vadr = int(model.jnt_qposadr[j]), int(model.jnt_dofadr[j])
            self._q0 = np.empty(4)
            self._w0 = np.empty(3)

    def initialize(self, engine) -> None:
        if self.fixed:
            return
        d = self.data
        d.qvel[self._vadr : self._vadr + 3] = np.asarray(self.cfg.velocity, float)
        w_world = np.deg2rad(np.asarray(self.cfg.angular_velocity_deg_s, float))
        d.qvel[self._vadr + 3 : self._vadr + 6] = _mj_quat_to_mat(d.qpos[self._qadr + 3 : self._qadr + 7]).T @ w_world

    def spin_about_com(self, omega_body_rad_s) -> None:
        """Set the body's angular velocity [rad/s, body frame] about its centre of mass, its CoM velocity kept
        (a resumed run's take-over edit; the body frame's origin need not be the CoM)."""
        if self.fixed:
            raise ValueError("the target is fixed: it cannot be spun")
        m, d = self.model, self.data
        qa, va = self._qadr, self._vadr
        R = _mj_quat_to_mat(d.qpos[qa + 3 : qa + 7])
        lever = R @ m.body_ipos[self.body_id]  # body origin -> CoM, world
        v_com = d.qvel[va : va + 3] + np.cross(R @ d.qvel[va + 3 : va + 6], lever)
        w = np.asarray(omega_body_rad_s, float)
        d.qvel[va + 3 : va + 6] = w  # a free joint's angular velocity is in the body frame
        d.qvel[va : va + 3] = v_com - np.cross(R @ w, lever)

    def before_step(self, engine) -> None:
        if not self.fixed:
            d = self.data
            self._q0[:] = d.qpos[self._qadr + 3 : self._qadr + 7]
            self._w0[:] = d.qvel[self._vadr + 3 : self._vadr + 6]

    def after_step(self, engine) -> None:
        if not self.fixed:
            d = self.data
            rot = slice(self._vadr + 3, self._vadr + 6)
            w_plus = d.qvel[rot].copy()
            q, w, w_start = torque_free_step(
                self._q0, self._w0, w_plus, self.inertia_body, self._I_inv, self.h, ROTATION_SUBSTEPS
            )
            self._correct_books(engine, w_plus, w_start, d.qfrc_constraint[rot], d.qfrc_smooth[rot])
            d.qpos[self._qadr + 3 : self._qadr + 7] = q
            d.qvel[rot] = w

    def _correct_books(self, engine, w_plus, w_start, torque_constraint, torque_smooth) -> None:
        """Make the engine's work books describe the rotation that happened, not MuJoCo's Euler one.

        The engine books h/2 f.(v + v+) per dof with MuJoCo's v+ (netsim.sim.engine.step_work). For
        the rotational dofs that counts the gyroscopic bias, -w x I w, as work (its discrete work is the
        Euler step's energy error) and the constraint torque against MuJoCo's w+. The exact rotation
        (netsim.laws.rigid_body) instead takes the angular momentum Pi = I w0 + h tau_c and drifts
        torque-free, keeping Pi's energy. So its kinetic energy changes by exactly
        h/2 tau_c.(w0 + I^-1 Pi): book that, with no bias work. Without this, a target tumbling about
        a non-principal axis (S5 rotated about x) showed a balance error of up to 3.7e-3 that was the
        book's, not the motion's. (No applied torque acts on the target: its smooth force is the bias.)"""
        half_h = 0.5 * self.h  # w_start = I^-1 Pi, from torque_free_step (the law owns Pi)
        engine.thread_work += half_h * float(torque_constraint @ (w_start - w_plus))
        # Pi takes tau_c = J'f alone: a primal solver's residual on these dofs never acted, so its work is taken out
        # of the engine's book (zero under pgs)
        rot = slice(self._vadr + 3, self._vadr + 6)
        engine.residual_work -= half_h * float(engine.step_residual[rot] @ (self._w0 + w_plus))
        if engine.tracks_external_work:
            engine.external_work -= half_h * float(torque_smooth @ (self._w0 + w_plus))

    # ------------------------------------------------------------------ readout
    def state(self) -> dict:
        """Centre of mass [m], attitude quaternion, velocity [m/s], world angular velocity [rad/s] and
        world angular momentum [N m s] now."""
        d = self.data
        if self.fixed:
            pos, quat = np.asarray(self.cfg.position, float), self.quat0.copy()
            vel, w_body = np.zeros(3), np.zeros(3)
        else:
            pos = d.qpos[self._qadr : self._qadr + 3].copy()
            quat = d.qpos[self._qadr + 3 : self._qadr + 7].copy()
            vel = d.qvel[self._vadr : self._vadr + 3].copy()
            w_body = d.qvel[self._vadr + 3 : self._vadr + 6].copy()
        R = _mj_quat_to_mat(quat)
        return {
            "position_m": pos,
            "quat": quat / np.linalg.norm(quat),
            "velocity_m_s": vel,
            "angular_velocity_rad_s": R @ w_body,
            "angular_momentum_Nms": R @ (self.inertia_body @ w_body),
        }

    @property
    def anchored(self) -> bool:
        return self.fixed

    def observables(self) -> list:
        from netsim.components.target import target_contact_observables
        from netsim.observe import Observable, PerSample

        now = PerSample(lambda engine: self.state())
        return target_contact_observables(self) + [
            Observable(
                "pose",
                "m, 1",
                lambda e: np.concatenate([now(e)["position_m"], now(e)["quat"]]),
                shape=(7,),
                encoding="pose",
                doc="centre of mass and attitude [x y z qw qx qy qz]",
            ),
            Observable("position_m", "m", lambda e: now(e)["position_m"], shape=(3,), doc="centre of mass"),
            Observable("quat", "1", lambda e: now(e)["quat"], shape=(4,), doc="attitude, qw qx qy qz"),
            Observable("velocity_m_s", "m/s", lambda e: now(e)["velocity_m_s"], shape=(3,)),
            Observable(
                "angular_velocity_rad_s",
                "rad/s",
                lambda e: now(e)["angular_velocity_rad_s"],
                shape=(3,),
                doc="world frame",
            ),
            Observable(
                "angular_momentum_Nms",
                "N m s",
                lambda e: now(e)["angular_momentum_Nms"],
                shape=(3,),
                doc="about the centre of mass, world frame",
            ),
        ]

    def topology(self) -> dict:
        """What the log keeps of the target: mass properties, the visual mesh and the hulls' vertices in
        the centre-of-mass frame (replay, capture metrics), and the bounding cylinder if any."""
        a = self.asset
        mesh = a.load_mesh()
        out = {
            "kind": "rigid",
            "name": a.name,
            "material": a.material,
            "fixed": self.fixed,
            "mass_kg": a.mass,
            "com_body_m": a.com.tolist(),
            "inertia_kg_m2": a.inertia.tolist(),
            "mesh_vertices_m": np.round(np.asarray(mesh.vertices) - a.com, 6).tolist(),
            "mesh_faces": np.asarray(mesh.faces).tolist(),
            "hull_vertices_m": [np.round(v - a.com, 6).tolist() for v, _ in self.hulls.hulls],
            "hull_count": len(self.hulls.hulls),
            "seam_overlap": self.hulls.manifest.get("seam_overlap"),
            "skin_stiffness_N_per_m": self.contact_stiffness.skin,
        }
        if a.cylinder:
            c = a.cylinder
            out["cylinder"] = {
                "axis": list(map(float, c["axis"])),
                "centre_m": (np.asarray(c["centre_m"], float) - a.com).tolist(),
                "radius_m": float(c["radius_m"]),
                "length_m": float(c["length_m"]),
            }
        return out
