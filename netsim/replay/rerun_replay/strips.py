"""Strip geometry: links covered by polylines, and the Rerun LineStrips3D columns of fixed and varying strips."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np


def thread_strips(links: np.ndarray, ref_pos: np.ndarray) -> list[np.ndarray]:
    """Cover every link exactly once with polylines (node-index chains), preferring straight
    continuation at each node (rows and columns of a grid come out as single strips).

    Fewer, longer strips mean fewer points per frame than one 2-point strip per thread.
    """
    links = np.asarray(links, dtype=np.int64).reshape(-1, 2)
    n = int(links.max()) + 1 if len(links) else 0
    adj: list[list[int]] = [[] for _ in range(n)]
    for k, (i, j) in enumerate(links):
        adj[i].append(k)
        adj[j].append(k)
    used = np.zeros(len(links), dtype=bool)
    remaining = np.array([len(a) for a in adj])

    def other(k: int, i: int) -> int:
        a, b = links[k]
        return int(b if a == i else a)

    strips = []
    while not used.all():
        # start at an odd-degree node with free links if any (fewer strips), else any free node
        free_nodes = np.flatnonzero(remaining > 0)
        odd = free_nodes[remaining[free_nodes] % 2 == 1]
        start = int(odd[0] if len(odd) else free_nodes[0])
        chain, node, direction = [start], start, None
        while True:
            cands = [k for k in adj[node] if not used[k]]
            if not cands:
                break
            if direction is None:
                k = cands[0]
            else:

                def alignment(k: int, node: int = node, direction: np.ndarray = direction) -> float:
                    d = ref_pos[other(k, node)] - ref_pos[node]
                    nrm = np.linalg.norm(d)
                    return float(d @ direction / nrm) if nrm > 0 else -1.0

                k = max(cands, key=alignment)
            used[k] = True
            nxt = other(k, node)
            remaining[node] -= 1
            remaining[nxt] -= 1
            d = ref_pos[nxt] - ref_pos[node]
            nrm = np.linalg.norm(d)
            direction = d / nrm if nrm > 0 else None
            chain.append(nxt)
            node = nxt
        strips.append(np.array(chain, dtype=np.int64))
    return strips


def _line_strips_column(pos: np.ndarray, strips: list[np.ndarray]):
    """LineStrips3D columns for frames pos [F, N, 3]: every frame holds the same strips."""
    import pyarrow as pa
    import rerun as rr

    order = np.concatenate(strips)
    lengths = np.array([len(s) for s in strips], dtype=np.int64)
    frames = pos.shape[0]
    pts = np.ascontiguousarray(pos[:, order, :], dtype=np.float32).reshape(-1)
    offsets = np.concatenate([[0], np.cumsum(np.tile(lengths, frames))]).astype(np.int32)
    dtype = rr.components.LineStrip3DBatch._ARROW_DATATYPE  # list<fixed_size_list<float32 not null>[3] not null>
    inner = pa.FixedSizeListArray.from_arrays(pa.array(pts, type=pa.float32()), type=dtype.value_type)
    strips_arr = pa.ListArray.from_arrays(pa.array(offsets, type=pa.int32()), inner, type=dtype)
    return rr.LineStrips3D.columns(strips=strips_arr).partition(np.full(frames, len(strips)))


def _polyline_column(shapes: Sequence[np.ndarray]):
    """LineStrips3D columns of one strip per frame, with a point count that may vary by frame."""
    import pyarrow as pa
    import rerun as rr

    lengths = np.array([len(s) for s in shapes], dtype=np.int64)
    pts = np.ascontiguousarray(
        np.concatenate([np.asarray(s, dtype=np.float32).reshape(-1, 3) for s in shapes])
        if len(shapes)
        else np.zeros((0, 3), np.float32)
    ).reshape(-1)
    offsets = np.concatenate([[0], np.cumsum(lengths)]).astype(np.int32)
    dtype = rr.components.LineStrip3DBatch._ARROW_DATATYPE
    inner = pa.FixedSizeListArray.from_arrays(pa.array(pts, type=pa.float32()), type=dtype.value_type)
    strips_arr = pa.ListArray.from_arrays(pa.array(offsets, type=pa.int32()), inner, type=dtype)
    return rr.LineStrips3D.columns(strips=strips_arr).partition(np.ones(len(shapes), dtype=np.int64))
