"""Vectorised equations of motion of a :class:`~netsim.net.model.LumpedNet` (docs/models/net.md#thread-tension), pure numpy.

State vector ``y`` (length ``6 F + 2 + n_extra``, F = number of free nodes)::

    y = [x_free (F x 3, row-major), v_free (F x 3), W_thread, W_ext, extra (n_extra)]

(the extra states belong to the contact model, netsim.reference.contacts; this module leaves
their derivatives at zero)

``W_thread`` integrates the power of the thread tensions on the nodes, ``-sum_k T_k v_rk``, and
``W_ext`` the power of gravity, ``sum_i m_i g . v_i``, so both works come out of the ODE solver
accurate to its tolerance.

The tension law is evaluated in a *mode*: a boolean mask of the threads that carry tension. In a
fixed mode the right-hand side is smooth (``T_k = k_k (l_k - l_k0) + c_k v_rk`` on active threads,
zero on the others); :meth:`NetDynamics.switching` gives the functions whose sign changes mark the
instants where the physical law switches a thread (see netsim.reference.engine). With
``mode=None`` the right-hand side applies the physical law directly (active iff ``l > l0`` and
``T > 0``), which is what :meth:`NetDynamics.tensions` reports.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from netsim.net.model import LumpedNet


class NetDynamics:
    """Right-hand side, Jacobian, tensions and switching functions of a lumped net.

    Args:
        net: the lumped net (masses, links, rest lengths, stiffness, damping, fixed nodes).
        gravity: [3] gravitational acceleration [m/s^2] acting on every free node.
        n_extra: number of extra states after the two works (contact model states).
    """

    def __init__(self, net: LumpedNet, gravity=(0.0, 0.0, 0.0), n_extra: int = 0):
        self.net = net
        self.gravity = np.asarray(gravity, dtype=float).reshape(3)
        fixed = np.asarray(net.fixed, dtype=bool)
        self.free = np.flatnonzero(~fixed)
        self.fixed_nodes = np.flatnonzero(fixed)
        n_free = self.free.size
        self.n_free = n_free
        self.n3 = 3 * n_free
        self.i_thread_work = 6 * n_free
        self.i_external_work = 6 * n_free + 1
        self.n_extra = int(n_extra)
        self.n_state = 6 * n_free + 2 + self.n_extra
        self.has_fixed = self.fixed_nodes.size > 0
        # rows of the "extended" position array [x_free; x_fixed] for every node
        row = np.empty(net.n_nodes, dtype=np.int64)
        row[self.free] = np.arange(n_free)
        row[self.fixed_nodes] = n_free + np.arange(self.fixed_nodes.size)
        self.node_row = row
        links = np.asarray(net.links, dtype=np.int64)
        self.ri = row[links[:, 0]]
        self.rj = row[links[:, 1]]
        self.x_fixed = np.asarray(net.positions, float)[self.fixed_nodes].copy()
        self.v_fixed = np.zeros_like(self.x_fixed)
        self._ext = np.zeros((2, n_free + self.fixed_nodes.size, 3))  # [x; v] of free + fixed nodes
        self._ext[0, n_free:] = self.x_fixed
        self.L0 = np.asarray(net.rest_length, float)
        self.k = np.asarray(net.stiffness, float)
        self.c = np.asarray(net.damping, float)
        self.k_l0 = self.k * self.L0
        self.m_free = np.asarray(net.masses, float)[self.free]
        # scatter of the thread forces T e onto the free nodes' accelerations: one bincount over the
        # flattened [F x 3] array (fixed-node entries land in a dump row past the end and are cut)
        n_ext = n_free + self.fixed_nodes.size
        ax = np.arange(3)
        self._scatter_idx = np.concatenate([(3 * self.ri[:, None] + ax).ravel(), (3 * self.rj[:, None] + ax).ravel()])
        self._scatter_len = 3 * n_ext
        self._inv_m3 = np.repeat(1.0 / self.m_free, 3)
        self._g_acc = np.tile(self.gravity, n_free)
        self._mg = self.m_free[:, None] * self.gravity[None, :]
        self.has_gravity = bool(np.any(self.gravity != 0.0))
        self.evaluations = 0

    # ------------------------------------------------------------------ state packing
    def pack(self, positions: np.ndarray, velocities: np.ndarray, w_thread=0.0, w_ext=0.0) -> np.ndarray:
        """State vector from [N, 3] node positions/velocities (fixed nodes dropped) and the works."""
        return np.concatenate(
            [
                np.asarray(positions, float)[self.free].ravel(),
                np.asarray(velocities, float)[self.free].ravel(),
                [w_thread, w_ext],
                np.zeros(self.n_extra),
            ]
        )

    def positions(self, y: np.ndarray) -> np.ndarray:
        """[N, 3] positions of all nodes from the state (a new array)."""
        out = np.empty((self.net.n_nodes, 3))
        out[self.free] = y[: self.n3].reshape(-1, 3)
        out[self.fixed_nodes] = self.x_fixed
        return out

    def velocities(self, y: np.ndarray) -> np.ndarray:
        """[N, 3] velocities of all nodes from the state (fixed nodes at rest; a new array)."""
        out = np.zeros((self.net.n_nodes, 3))
        out[self.free] = y[self.n3 : 2 * self.n3].reshape(-1, 3)
        return out

    def node_states(self, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(x [..., n_ext, 3], v [..., n_ext, 3]): positions and velocities of the free nodes, then the
        fixed ones (at rest), for a state or a stack of states y [..., n_state]; rows are ``node_row``."""
        n3 = self.n3
        lead = y.shape[:-1]
        x = y[..., :n3].reshape(*lead, -1, 3)
        v = y[..., n3 : 2 * n3].reshape(*lead, -1, 3)
        if not self.has_fixed:
            return x, v
        return (
            np.concatenate((x, np.broadcast_to(self.x_fixed, (*lead, *self.x_fixed.shape))), axis=-2),
            np.concatenate((v, np.zeros((*lead, *self.x_fixed.shape))), axis=-2),
        )

    # ------------------------------------------------------------------ thread kinematics
    def _kinematics(self, y: np.ndarray):
        """(d [..., K, 3] = r_j - r_i, l [..., K], v_r [..., K]) for a state or a stack of states
        y [..., n_state]."""
        n3 = self.n3
        if y.ndim == 1:  # fast path: one gather for positions and velocities together
            xv = y[: 2 * n3].reshape(2, -1, 3)
            if self.has_fixed:
                self._ext[:, : self.n_free] = xv
                xv = self._ext
            dd = xv.take(self.rj, axis=1) - xv.take(self.ri, axis=1)
            d, dv = dd[0], dd[1]
            l = np.sqrt(np.einsum("ij,ij->i", d, d))
            vr = np.einsum("ij,ij->i", dv, d) / l
            return d, l, vr
        xe, ve = self.node_states(y)
        d = xe.take(self.rj, axis=-2) - xe.take(self.ri, axis=-2)
        l = np.sqrt(np.einsum("...j,...j->...", d, d))
        vr = np.einsum("...j,...j->...", ve.take(self.rj, axis=-2) - ve.take(self.ri, axis=-2), d) / l
        return d, l, vr

    def raw_tension(self, y: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(T = k (l - l0) + c v_r unclipped [K], d, l, v_r)."""
        d, l, vr = self._kinematics(y)
        return self.k * l - self.k_l0 + self.c * vr, d, l, vr

    def tensions(self, y: np.ndarray) -> np.ndarray:
        """[K] physical tensions at the state: T_k where l_k > l_k0 and T_k > 0, else 0."""
        T, _, l, _ = self.raw_tension(y)
        return np.where((l > self.L0) & (T > 0.0), T, 0.0)

    def switching_and_tensions(self, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(:meth:`switching`, :meth:`tensions`) from one evaluation of the thread kinematics."""
        _, l, vr = self._kinematics(y)
        elastic = self.k * l - self.k_l0
        cv = self.c * vr
        T = elastic + cv
        return elastic + np.minimum(cv, 0.0), np.where((l > self.L0) & (T > 0.0), T, 0.0)

    def switching(self, y: np.ndarray) -> np.ndarray:
        """[..., K] g_k = k_k (l_k - l_k0) + min(0, c_k v_rk) [N], continuous along a trajectory:
        the physical law makes thread k carry tension iff g_k > 0 (that is l > l0 and T > 0)."""
        d, l, vr = self._kinematics(y)
        return self.k * l - self.k_l0 + np.minimum(self.c * vr, 0.0)

    def active_set(self, y: np.ndarray) -> np.ndarray:
        return self.switching(y) > 0.0

    # ------------------------------------------------------------------ right-hand side
    def rhs(self, y: np.ndarray, mode: np.ndarray | None) -> np.ndarray:
        """dy/dt with the tension law frozen in ``mode`` ([K] bool), or the physical law if None."""
        self.evaluations += 1
        n3 = self.n3
        d, l, vr = self._kinematics(y)
        T = self.k * l - self.k_l0 + self.c * vr
        if mode is None:
            T = np.where((l > self.L0) & (T > 0.0), T, 0.0)
        else:
            T = T * mode
        f = d * (T / l)[:, None]  # T e, the force on node i
        fr = f.ravel()
        acc = np.bincount(self._scatter_idx, np.concatenate((fr, -fr)), self._scatter_len)[:n3]
        acc *= self._inv_m3
        out = np.empty(self.n_state)
        out[:n3] = y[n3 : 2 * n3]
        iw = self.i_external_work
        if self.has_gravity:
            acc += self._g_acc
            out[iw] = np.einsum("ij,ij->", self._mg, y[n3 : 2 * n3].reshape(-1, 3))
        else:
            out[iw] = 0.0
        out[n3 : 2 * n3] = acc
        out[self.i_thread_work] = -(T @ vr)
        if self.n_extra:
            out[iw + 1 :] = 0.0
        return out

    def jacobian(self, y: np.ndarray, mode: np.ndarray) -> sp.csc_matrix:
        """Analytic sparse Jacobian of :meth:`rhs` in a fixed mode (the two work rows are left out:
        they feed nothing back, so Newton iterations converge without them; no contact terms)."""
        n3, F = self.n3, self.n_free
        d, l, vr = self._kinematics(y)
        act = np.flatnonzero(mode)
        rows = [np.arange(n3)]
        cols = [n3 + np.arange(n3)]
        vals = [np.ones(n3)]
        if act.size:
            d, l, vr = d[act], l[act], vr[act]
            k, c = self.k[act], self.c[act]
            T = k * (l - self.L0[act]) + c * vr
            e = d / l[:, None]
            n3x = self.n3
            xe_v = y[n3x : 2 * n3x].reshape(-1, 3)
            ve = np.concatenate((xe_v, self.v_fixed)) if self.has_fixed else xe_v
            dv = ve[self.rj[act]] - ve[self.ri[act]]
            eye = np.eye(3)
            P = eye[None] - e[:, :, None] * e[:, None, :]
            dvP = dv - vr[:, None] * e  # dv^T P
            # d(T e)/d(d) = e (k e^T + c dv^T P / l) + T P / l ;  d(T e)/d(dv) = c e e^T
            A = e[:, :, None] * (k[:, None] * e + (c / l)[:, None] * dvP)[:, None, :] + (T / l)[:, None, None] * P
            Bv = c[:, None, None] * e[:, :, None] * e[:, None, :]
            ri, rj = self.ri[act], self.rj[act]
            ax = np.arange(3)
            inv_m = np.concatenate((1.0 / self.m_free, np.zeros(self.fixed_nodes.size)))

            def block(rn, cn, M, col_off):
                ok = (rn < F) & (cn < F)
                if not ok.any():
                    return
                rn, cn, M = rn[ok], cn[ok], M[ok]
                r = np.broadcast_to(n3 + 3 * rn[:, None, None] + ax[None, :, None], M.shape)
                cc = np.broadcast_to(col_off + 3 * cn[:, None, None] + ax[None, None, :], M.shape)
                rows.append(r.ravel())
                cols.append(cc.ravel())
                vals.append(M.ravel())

            mi = inv_m[ri][:, None, None]
            mj = inv_m[rj][:, None, None]
            for M, off in ((A, 0), (Bv, n3)):
                block(ri, rj, M * mi, off)
                block(ri, ri, -M * mi, off)
                block(rj, rj, -M * mj, off)
                block(rj, ri, M * mj, off)
        n = self.n_state
        return sp.csc_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n, n))
