"""Debris targets from meshes: assets (scenes/), their mass properties, and convex decomposition.

- :mod:`netsim.targets.assets`: a shipped asset (``scenes/<name>/target.yaml``) or the user's mesh,
  resolved with a config's overrides into one :class:`~netsim.targets.assets.TargetAsset`;
- :mod:`netsim.targets.decompose`: CoACD convex hulls, cached on disk by a hash of the mesh, the
  parameters and the library version, with a recorded coverage check.

The MuJoCo side (a free or fixed body with hull geoms) is :mod:`netsim.components.rigid_target`.
"""
