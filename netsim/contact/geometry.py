"""Target geometry for node contacts: the signed distance of sphere centres to a fixed cylinder.

The cylinder's axis is along z. A node touches the *top* face (z = zc + H/2), the *lateral* face
(radius R) or the *bottom* face, or, outside both, the circular *rim* between them; the closest
feature gives the outward unit normal n and the distance d from the node centre to the surface
(negative inside). The penetration of a sphere of radius r is delta = r - d. Outside the cylinder d
is the exact Euclidean distance (continuous, with a continuous normal across face/rim boundaries).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: face labels of :meth:`Cylinder.closest`
TOP, LATERAL, BOTTOM, RIM = 0, 1, 2, 3
FACE_NAMES = ("top", "lateral", "bottom", "rim")


@dataclass(frozen=True)
class Cylinder:
    """Fixed cylinder: centre [3] [m], radius R [m], height H [m], axis along z."""

    centre: tuple[float, float, float]
    radius: float
    height: float

    def closest(self, x: np.ndarray):
        """(d [...], n [..., 3], face [...]) for points x [..., 3]: signed distance to the surface [m],
        outward unit normal of the closest feature, and its label (TOP, LATERAL, BOTTOM, RIM)."""
        x = np.asarray(x, float)
        c = np.asarray(self.centre, float)
        rel = x - c
        rho = np.hypot(rel[..., 0], rel[..., 1])
        with np.errstate(invalid="ignore", divide="ignore"):
            radial = np.where(
                rho[..., None] > 0.0,
                np.stack([rel[..., 0], rel[..., 1], np.zeros_like(rho)], -1) / rho[..., None],
                np.array([1.0, 0.0, 0.0]),
            )
        side = np.where(rel[..., 2] >= 0.0, 1.0, -1.0)
        dr = rho - self.radius
        dz = np.abs(rel[..., 2]) - 0.5 * self.height
        ez = np.zeros_like(radial)
        ez[..., 2] = side
        rim = (dr > 0.0) & (dz > 0.0)
        d_rim = np.hypot(dr, dz)
        with np.errstate(invalid="ignore", divide="ignore"):
            n_rim = (dr[..., None] * radial + dz[..., None] * ez) / np.where(rim, d_rim, 1.0)[..., None]
        lateral = ~rim & (dr >= dz)
        d = np.where(rim, d_rim, np.maximum(dr, dz))
        n = np.where(rim[..., None], n_rim, np.where(lateral[..., None], radial, ez))
        face = np.where(rim, RIM, np.where(lateral, LATERAL, np.where(side > 0, TOP, BOTTOM)))
        return d, n, face

    def axial_radius(self, x: np.ndarray) -> np.ndarray:
        """Distance of points [..., 3] from the axis [m]."""
        rel = np.asarray(x, float) - np.asarray(self.centre, float)
        return np.hypot(rel[..., 0], rel[..., 1])

    def beyond_distal_face(self, x: np.ndarray, ejection_direction=(0.0, 0.0, -1.0)) -> np.ndarray:
        """True where points [..., 3] lie beyond the face the net reaches last (below the bottom face
        for a net ejected towards -z)."""
        e = np.asarray(ejection_direction, float)
        rel = np.asarray(x, float) - np.asarray(self.centre, float)
        return rel @ e > 0.5 * self.height
