"""MjSpec scene generation (nodes, threads; later tether, chaser, targets, cords)."""

from netsim.scene.builder import Scene, SceneSettings, build_scene

__all__ = ["Scene", "SceneSettings", "build_scene"]
