"""Where nodes stand, from what web tours keep: the direction of each link hotspot.

Every link hotspot gives the bearing from its node to the target in that
node's own frame; a reciprocal pair fixes the two nodes' headings relative to
each other (their bearings differ by 180°); a hotspot's angle below the
horizon gives the distance (eye height / tan). All of it is solved at once by
least squares: first the per-node yaw offsets, then the positions and one
length per link, with a default spacing where nothing fixes a length.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np

#: Hotspots closer to the horizon than this give no distance (degrees).
MIN_DEPRESSION = 1.0


@dataclass
class Solution:
    positions: dict[str, tuple[float, float]]
    yaw_offsets: dict[str, float]
    residuals: dict[str, float]   # per node, RMS bearing disagreement (degrees)
    fixed: set[str]               # nodes whose heading something fixed


def wrap(deg):
    """Degrees into [-180, 180)."""
    return (np.asarray(deg, float) + 180.0) % 360.0 - 180.0


def solve(ids: list[str], links: list[tuple[str, str, float, float]],
          yaw_offsets: dict[str, float] | None = None, eye_height: float = 1.6,
          spacing: float = 2.0) -> Solution:
    """Positions and yaw offsets of ``ids`` from ``links`` (from, to, yaw,
    pitch: degrees in the from-node's own frame, pitch up). Yaw offsets given
    are kept; the others are solved (0 for a node nothing fixes)."""
    index = {nid: k for k, nid in enumerate(ids)}
    seen = {}
    for i, j, yaw, pitch in links:
        seen.setdefault((i, j), (yaw, pitch))  # one hotspot per direction
    theta, fixed = _headings(ids, seen, dict(yaw_offsets or {}))
    pos = _positions(ids, index, seen, theta, eye_height, spacing)
    residuals: dict[str, list[float]] = {nid: [] for nid in ids}
    for (i, j), (yaw, _) in seen.items():
        d = pos[index[j]] - pos[index[i]]
        if np.hypot(*d) > 1e-9:
            got = math.degrees(math.atan2(d[0], d[1]))
            residuals[i].append(float(wrap(got - yaw - theta[i])))
    return Solution({nid: (float(pos[k][0]), float(pos[k][1])) for nid, k in index.items()},
                    theta, {nid: float(np.sqrt(np.mean(np.square(r)))) if r else 0.0
                            for nid, r in residuals.items()}, fixed)


def _headings(ids, seen, known: dict[str, float]) -> tuple[dict[str, float], set[str]]:
    """Yaw offsets: known ones kept, others by least squares over reciprocal
    pairs (theta_j - theta_i = yaw_ij - yaw_ji + 180), each component rooted
    at a known node or, failing one, at 0."""
    pairs = {}
    for (i, j), (a_ij, _) in seen.items():
        if (j, i) in seen and i < j:
            pairs[(i, j)] = float(wrap(a_ij - seen[(j, i)][0] + 180.0))
    graph: dict[str, list[tuple[str, float]]] = {nid: [] for nid in ids}
    for (i, j), c in pairs.items():
        graph[i].append((j, c))
        graph[j].append((i, -c))
    theta = dict(known)
    fixed = set(known) | {nid for nid in ids if graph[nid]}

    def spread(queue: deque) -> None:
        while queue:
            i = queue.popleft()
            for j, c in graph[i]:
                if j not in theta:
                    theta[j] = theta[i] + c
                    queue.append(j)

    spread(deque(known))
    for root in ids:  # parts with no known heading start at 0
        if root not in theta:
            theta[root] = 0.0
            spread(deque([root]))
    free = [nid for nid in ids if nid not in known]
    col = {nid: k for k, nid in enumerate(free)}
    for _ in range(5):  # Gauss-Newton on wrapped residuals (linear once unwrapped)
        rows, rhs = [], []
        for (i, j), c in pairs.items():
            if i not in col and j not in col:
                continue
            row = np.zeros(len(free))
            if j in col:
                row[col[j]] += 1
            if i in col:
                row[col[i]] -= 1
            rows.append(row)
            rhs.append(-float(wrap(theta[j] - theta[i] - c)))
        if not rows:
            break
        step = np.linalg.lstsq(np.array(rows), np.array(rhs), rcond=None)[0]
        for nid, k in col.items():
            theta[nid] += float(step[k])
        if np.abs(step).max() < 1e-9:
            break
    return {nid: float(wrap(theta[nid])) if nid not in known else float(theta[nid])
            for nid in ids}, fixed


def _positions(ids, index, seen, theta, eye_height, spacing) -> np.ndarray:
    """Linear least squares over positions and one length per link."""
    edges: dict[tuple[str, str], list[float]] = {}
    for (i, j), (_, pitch) in seen.items():
        key = (min(i, j), max(i, j))
        dep = -pitch
        d = eye_height / math.tan(math.radians(dep)) if MIN_DEPRESSION < dep < 89.9 else None
        edges.setdefault(key, []).append(d)
    lengths = {}
    for key, ds in edges.items():
        ds = [d for d in ds if d is not None]
        # A hotspot drawn on a lower floor (a stair going down) is seen more
        # steeply than the floor it stands on: of two that disagree, keep the
        # shallower one, the longer length.
        lengths[key] = (max(ds) if max(ds) > 1.15 * min(ds) else sum(ds) / len(ds)) if ds else None
    ecol = {key: 2 * len(ids) + k for k, key in enumerate(edges)}
    n = 2 * len(ids) + len(edges)
    rows, rhs, weights = [], [], []

    def equation(coeffs: dict[int, float], value: float, w: float) -> None:
        row = np.zeros(n)
        for c, v in coeffs.items():
            row[c] += v
        rows.append(row)
        rhs.append(value)
        weights.append(w)

    for (i, j), (yaw, _) in seen.items():
        b = math.radians(yaw + theta[i])
        u = (math.sin(b), math.cos(b))
        e = ecol[(min(i, j), max(i, j))]
        for axis in (0, 1):
            equation({2 * index[j] + axis: 1, 2 * index[i] + axis: -1, e: -u[axis]}, 0.0, 1.0)
    for key, length in lengths.items():
        if length is None:
            equation({ecol[key]: 1}, spacing, 0.01)
        else:
            equation({ecol[key]: 1}, length, 0.3)
    # Each connected part is pinned at one node, parts side by side along x.
    offset = 0.0
    for part in _components(ids, edges):
        root = part[0]
        equation({2 * index[root]: 1}, offset, 1.0)
        equation({2 * index[root] + 1: 1}, 0.0, 1.0)
        offset += spacing * (1 + len(part))
    a = np.array(rows) * np.array(weights)[:, None]
    x = np.linalg.lstsq(a, np.array(rhs) * np.array(weights), rcond=None)[0]
    return x[:2 * len(ids)].reshape(-1, 2)


def _components(ids, edges) -> list[list[str]]:
    graph: dict[str, set[str]] = {nid: set() for nid in ids}
    for i, j in edges:
        graph[i].add(j)
        graph[j].add(i)
    parts, seen = [], set()
    for root in ids:
        if root in seen:
            continue
        part, queue = [], deque([root])
        seen.add(root)
        while queue:
            i = queue.popleft()
            part.append(i)
            for j in sorted(graph[i]):
                if j not in seen:
                    seen.add(j)
                    queue.append(j)
        parts.append(part)
    return parts
