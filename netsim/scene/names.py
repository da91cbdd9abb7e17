"""MJCF element names, generated in one place. Thesis numbering: nodes and threads count from 1."""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:  # pragma: no cover
    import numpy as np


def node_body(index0: int | np.integer) -> str:
    """Body of node with 0-based index ``index0`` (thesis node index0 + 1)."""
    return f"node_{index0 + 1}"


def node_site(index0: int) -> str:
    return f"node_{index0 + 1}"


def node_joint(index0: int, axis: str) -> str:
    return f"node_{index0 + 1}_{axis}"


def thread_tendon(index0: int) -> str:
    """Tendon of thread with 0-based index ``index0`` (thesis link index0 + 1)."""
    return f"thread_{index0 + 1}"


def node_node_geom(index0: int) -> str:
    """The second sphere of a node that carries its node-node contact parameters (rigid targets)."""
    return f"node_{index0 + 1}_nn"


TARGET_BODY = "target"
TARGET_JOINT = "target"
TARGET_VISUAL = "target_visual"


def target_hull(k: int) -> str:
    return f"target_hull_{k}"
