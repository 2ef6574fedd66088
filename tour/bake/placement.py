"""Where the eyes go: floors found in a model, grid nodes with free space
around them, and links that never pass through a wall.

Floors are the heights holding the most upward-facing area under cover (a
histogram by height of the area of near-horizontal, upward triangles with a
surface above them at standing height or more, so roofs, the terrain outside
and wall tops under a slab do not count); peaks
closer than a storey height to a bigger one are furniture or stairs and are
dropped. A grid candidate at eye height above a floor is kept when:

- a surface lies below it within reach (the floor, or furniture on it),
- a surface lies above it (a ceiling or roof: interiors only),
- the nearest surface is at least ``clearance`` away, and
- it is not inside a solid: most horizontal rays from it first meet a
  surface from its front side (an eye inside a solid sees back faces).

Grid neighbours (8-neighbourhood) are linked when the segment between the
two eyes, and the same segment lowered to knee height, meet no surface.
Doorways: a grid coarser than a door, or out of step with it, misses it and
leaves rooms apart; while a floor's nodes fall into separate groups, a
bridge node is added at a free point of a grid four times finer that has
clear paths to a node of the largest group and to a node of another (in the
doorway between them), shortest bridge first.
Stairs: a node of one floor and the nearest node of the next floor are linked
when they are within ``stair_reach`` horizontally and the straight segment
between the two eyes is unobstructed (it runs up over the stair flight).

Initial views: free horizontal rays from each eye every ``VIEW_STEP``
degrees; a node first looks (slightly down) along the yaw whose free
distance, averaged over the neighbouring samples, is longest: into the room,
not at the nearest wall, and not through a narrow slit. The start node is
the ground-floor node with the most open space around it: the largest area
seen within ``OPEN_RADIUS`` (a doorway or a corner sees only part of a room).
Rooms no link reaches from the start (closed door leaves are solid, so a
room behind one is sealed off) are left out of the tour: a visitor could
never walk there.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import reference, vtkIdList, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkGenericCell, vtkStaticCellLocator
from vtkmodules.vtkFiltersGeneral import vtkOBBTree

from ..errors import TourError

STOREY = 2.0  # metres: peaks closer than this to a larger one are not floors
HEADROOM = 1.8  # metres: a floor has at least this much free space above it
VIEW_STEP = 10  # degrees between the free rays that choose a node's first view
VIEW_SPREAD = 2  # a direction's score averages this many samples either side
VIEW_REACH = 30.0  # metres: rays longer than this count as this long
VIEW_PITCH = -10.0  # degrees: the first view looks slightly down into the room
OPEN_RADIUS = 6.0  # metres: how far the start node's open space is counted


@dataclass
class FloorLevel:
    """A storey found in the model: its id, name and walking height."""

    id: str
    name: str
    z: float
    area: float


@dataclass
class GridNode:
    id: str
    floor: str
    eye: tuple[float, float, float]
    cell: tuple[int, int]
    links: list[str] = field(default_factory=list)
    #: yaw (degrees, DESIGN.md §2) of the most open direction: the first view
    yaw: float = 0.0
    #: floor area (m²) seen from the eye within OPEN_RADIUS: large in the
    #: middle of a big room, small in a doorway, a corridor or a corner
    openness: float = 0.0


def triangles(mesh) -> tuple[np.ndarray, np.ndarray]:
    """(points (P, 3), triangle indices (T, 3)) of a triangle mesh."""
    pts = vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float64)
    conn = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray())
    return pts, conn.reshape(-1, 3)


def find_floors(mesh, bin_size: float = 0.05, min_area: float = 4.0,
                obstacles: "Obstacles | None" = None) -> list[FloorLevel]:
    """Storeys of a model, lowest first, from the area of covered,
    upward-facing near-horizontal triangles by height."""
    pts, tri = triangles(mesh)
    if len(tri) == 0:
        raise TourError("the model has no surfaces to find floors on")
    a, b, c = pts[tri[:, 0]], pts[tri[:, 1]], pts[tri[:, 2]]
    n = np.cross(b - a, c - a)
    area = np.linalg.norm(n, axis=1) / 2
    nz = n[:, 2] / np.maximum(2 * area, 1e-12)
    z = (a[:, 2] + b[:, 2] + c[:, 2]) / 3
    up = nz > 0.95
    obstacles = obstacles or Obstacles(mesh)
    top = mesh.GetBounds()[5] + 1.0
    centre = (a + b + c) / 3
    for k in np.nonzero(up)[0]:
        p = centre[k] + (0, 0, 0.01)
        hit = obstacles.first_hit(p, (p[0], p[1], top))
        # covered, with headroom (wall tops under a slab are not floors)
        up[k] = hit is not None and hit[0] >= HEADROOM
    if not up.any():
        raise TourError("the model has no covered upward-facing surfaces (floors under a "
                        "ceiling or roof); is it y-up? try --up y")
    lo, hi = z[up].min() - bin_size, z[up].max() + bin_size
    hist, edges = np.histogram(z[up], bins=np.arange(lo, hi + bin_size, bin_size),
                               weights=area[up])
    order = np.argsort(hist)[::-1]
    peaks: list[int] = []
    for i in order:
        if hist[i] < max(min_area, 0.05 * hist[order[0]]):
            break
        if all(abs(edges[i] - edges[j]) >= STOREY for j in peaks):
            peaks.append(i)
    levels = []
    for i in sorted(peaks, key=lambda i: edges[i]):
        near = up & (np.abs(z - (edges[i] + bin_size / 2)) <= bin_size)
        # the walking surface: the area-weighted top of the peak's triangles
        levels.append((float(np.average(z[near], weights=area[near])), float(hist[i])))
    out = []
    for k, (zf, ar) in enumerate(levels):
        name = "Ground floor" if k == 0 else f"Floor {k}"
        out.append(FloorLevel(id=f"floor{k}", name=name, z=round(zf, 3), area=round(ar, 1)))
    return out


class Obstacles:
    """Ray and distance queries against a world-frame triangle mesh."""

    def __init__(self, mesh):
        self.mesh = mesh
        self.tree = vtkOBBTree()
        self.tree.SetDataSet(mesh)
        self.tree.BuildLocator()
        self.locator = vtkStaticCellLocator()
        self.locator.SetDataSet(mesh)
        self.locator.BuildLocator()
        pts, tri = triangles(mesh)
        self.normals = np.cross(pts[tri[:, 1]] - pts[tri[:, 0]], pts[tri[:, 2]] - pts[tri[:, 0]])

    def first_hit(self, start, end):
        """(distance, cell id) of the first surface on start->end, or None."""
        points = vtkPoints()
        ids = vtkIdList()
        self.tree.IntersectWithLine(list(map(float, start)), list(map(float, end)), points, ids)
        if points.GetNumberOfPoints() == 0:
            return None
        hits = np.array([points.GetPoint(i) for i in range(points.GetNumberOfPoints())])
        d = np.linalg.norm(hits - np.asarray(start, float), axis=1)
        k = int(np.argmin(d))
        return float(d[k]), int(ids.GetId(k))

    def blocked(self, a, b) -> bool:
        """True when the straight segment a->b meets a surface."""
        return self.first_hit(a, b) is not None

    def clearance(self, p) -> float:
        """Distance from p to the nearest surface."""
        closest = [0.0, 0.0, 0.0]
        cell = vtkGenericCell()
        cid, sub, d2 = reference(0), reference(0), reference(0.0)
        self.locator.FindClosestPoint(list(map(float, p)), closest, cell, cid, sub, d2)
        return float(np.sqrt(float(d2)))

    def inside_solid(self, p, reach: float = 50.0, rays: int = 8) -> bool:
        """True when most horizontal rays from p first meet a back face."""
        back = hits = 0
        for k in range(rays):
            t = 2 * np.pi * (k + 0.5) / rays
            d = np.array([np.cos(t), np.sin(t), 0.0])
            hit = self.first_hit(p, np.asarray(p) + reach * d)
            if hit is None:
                continue
            hits += 1
            back += float(np.dot(self.normals[hit[1]], d)) > 0
        return hits > 0 and back > hits / 2


def grid_nodes(mesh, spacing: float, eye: float = 1.6, clearance: float = 0.3,
               stair_reach: float | None = None, floors: list[FloorLevel] | None = None
               ) -> tuple[list[FloorLevel], list[GridNode]]:
    """Floors and linked grid nodes for a model (see the module docstring)."""
    if spacing <= 0:
        raise TourError(f"--grid needs a positive spacing in metres, not {spacing}")
    obstacles = Obstacles(mesh)
    floors = find_floors(mesh, obstacles=obstacles) if floors is None else floors
    xmin, xmax, ymin, ymax, zmin, zmax = mesh.GetBounds()
    nx = int(np.floor((xmax - xmin) / spacing))
    ny = int(np.floor((ymax - ymin) / spacing))
    # centre the grid on the model's footprint
    x0 = xmin + ((xmax - xmin) - nx * spacing) / 2
    y0 = ymin + ((ymax - ymin) - ny * spacing) / 2
    nodes: list[GridNode] = []
    for level in floors:
        here: dict[tuple[int, int], GridNode] = {}
        for j in range(ny + 1):
            for i in range(nx + 1):
                p = np.array([x0 + i * spacing, y0 + j * spacing, level.z + eye])
                if _free(obstacles, p, eye, clearance, zmax):
                    node = GridNode(f"{level.id}-{len(here) + 1:02d}", level.id,
                                    tuple(round(float(v), 3) for v in p), (i, j))
                    here[(i, j)] = node
        for (i, j), node in here.items():
            for di, dj in ((1, 0), (0, 1), (1, 1), (1, -1)):
                other = here.get((i + di, j + dj))
                if other and _clear_path(obstacles, node.eye, other.eye, eye):
                    node.links.append(other.id)
        floor_nodes = list(here.values())
        fine = [np.array([x, y, level.z + eye]) for y in np.arange(y0, ymax, spacing / 4)
                for x in np.arange(x0, xmax, spacing / 4)]
        _bridge(obstacles, level.id, floor_nodes, fine, 1.5 * spacing, eye, clearance, zmax)
        nodes.extend(floor_nodes)
    _link_stairs(obstacles, floors, nodes, stair_reach or 1.5 * spacing)
    nodes = _reachable(nodes)
    for node in nodes:
        free = free_distances(obstacles, node.eye)
        node.yaw = open_yaw(free)
        node.openness = round(visible_area(free), 3)
    return floors, nodes


def free_distances(ob: Obstacles, eye, step: int = VIEW_STEP,
                   reach: float = VIEW_REACH) -> np.ndarray:
    """Free horizontal distance from ``eye`` along yaw 0, step, 2 step, ...
    degrees (capped at ``reach``)."""
    eye = np.asarray(eye, float)
    out = []
    for yaw in range(0, 360, step):
        t = np.radians(yaw)
        hit = ob.first_hit(eye, eye + reach * np.array([np.sin(t), np.cos(t), 0.0]))
        out.append(reach if hit is None else hit[0])
    return np.array(out)


def open_yaw(free: np.ndarray, spread: int = VIEW_SPREAD) -> float:
    """The yaw (degrees) of the sample whose free distance, averaged with
    ``spread`` samples either side (wrapping round), is largest."""
    k = len(free)
    window = np.arange(-spread, spread + 1)
    score = np.array([free[(i + window) % k].mean() for i in range(k)])
    return float(360.0 * int(np.argmax(score)) / k)


def visible_area(free: np.ndarray, radius: float = OPEN_RADIUS) -> float:
    """Area (m²) of the region seen from the eye within ``radius``, from the
    free distances of equally spaced rays (a fan of thin sectors)."""
    r = np.minimum(free, radius)
    return float(0.5 * np.sum(r ** 2) * 2 * np.pi / len(free))


def reachable_from(nodes: list[GridNode], start: str) -> list[GridNode]:
    """The nodes a visitor can walk to from ``start`` (links count both ways)."""
    seen = next(g for g in groups(nodes) if start in g)
    kept = [n for n in nodes if n.id in seen]
    for n in kept:
        n.links = [t for t in n.links if t in seen]
    return kept


def start_node(nodes: list[GridNode], floor: str) -> GridNode:
    """The node of ``floor`` (any, if it has none) with the most open space
    around it, then the most links: where a visitor should arrive."""
    here = [n for n in nodes if n.floor == floor] or nodes
    return max(here, key=lambda n: (n.openness, len(n.links)))


def groups(nodes: list[GridNode]) -> list[set[str]]:
    """The connected groups of node ids (links count both ways), largest first."""
    near: dict[str, set[str]] = {n.id: set() for n in nodes}
    for n in nodes:
        for t in n.links:
            if t in near:
                near[n.id].add(t)
                near[t].add(n.id)
    out, seen = [], set()
    for n in nodes:
        if n.id in seen:
            continue
        group, todo = set(), [n.id]
        while todo:
            k = todo.pop()
            if k not in group:
                group.add(k)
                todo.extend(near[k] - group)
        seen |= group
        out.append(group)
    return sorted(out, key=len, reverse=True)


def _bridge(ob: Obstacles, floor: str, nodes: list[GridNode], fine, reach: float,
            eye: float, clearance: float, ztop: float) -> None:
    """Join a floor's separate groups of nodes with bridge nodes (see the
    module docstring); groups no bridge reaches stay apart."""
    free = None
    stuck: set[frozenset] = set()
    while True:
        parts = groups(nodes)
        others = [g for g in parts[1:] if frozenset(g) not in stuck]
        if not others:
            return
        if free is None:
            free = [p for p in fine if _free(ob, p, eye, clearance, ztop)]
        by_id = {n.id: n for n in nodes}
        best = None
        for group in others:
            for p in free:
                ends = []
                for side in (parts[0], group):
                    near = sorted((float(np.linalg.norm(p - by_id[k].eye)), k) for k in side)
                    ok = next((c for c in near if c[0] <= reach
                               and _clear_path(ob, p, by_id[c[1]].eye, eye)), None)
                    if ok is None:
                        break
                    ends.append(ok)
                if len(ends) == 2 and (best is None or ends[0][0] + ends[1][0] < best[0]):
                    best = (ends[0][0] + ends[1][0], p, ends[0][1], ends[1][1])
            if best is not None:
                break
            stuck.add(frozenset(group))
        if best is None:
            return
        _, p, a, b = best
        nodes.append(GridNode(f"{floor}-{len(nodes) + 1:02d}", floor,
                              tuple(round(float(v), 3) for v in p), (-1, -1), links=[a, b]))


def _reachable(nodes: list[GridNode]) -> list[GridNode]:
    """Drop nodes no link reaches, unless no node has a link at all."""
    linked = {n.id for n in nodes if n.links} | {t for n in nodes for t in n.links}
    return [n for n in nodes if n.id in linked] if linked else nodes


def _free(ob: Obstacles, p, eye: float, clearance: float, ztop: float) -> bool:
    down = ob.first_hit(p, p - np.array([0, 0, eye + 0.3]))
    if down is None or down[0] < 0.5:
        return False
    if ob.first_hit(p, np.array([p[0], p[1], ztop + 1.0])) is None:
        return False
    if ob.clearance(p) < clearance:
        return False
    return not ob.inside_solid(p)


def _clear_path(ob: Obstacles, a, b, eye: float) -> bool:
    a, b = np.asarray(a, float), np.asarray(b, float)
    knee = np.array([0, 0, 0.5 - eye])
    return not ob.blocked(a, b) and not ob.blocked(a + knee, b + knee)


def _link_stairs(ob: Obstacles, floors, nodes, reach: float) -> None:
    by_floor = {f.id: [n for n in nodes if n.floor == f.id] for f in floors}
    for lower, upper in zip(floors, floors[1:]):
        best = None
        for a in by_floor[lower.id]:
            for b in by_floor[upper.id]:
                h = float(np.hypot(a.eye[0] - b.eye[0], a.eye[1] - b.eye[1]))
                if h <= reach and not ob.blocked(a.eye, b.eye):
                    if best is None or h < best[0]:
                        best = (h, a, b)
        if best:
            best[1].links.append(best[2].id)
