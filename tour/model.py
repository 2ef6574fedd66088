"""The tour as data: nodes with their faces, links between them, floors with
their plans. ``tour.tourfile`` reads and writes it as YAML; everything else
(viewer, bake, exports) works on these objects.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from .errors import TourError


@dataclass
class View:
    """A view direction and aperture (DESIGN.md §2): degrees throughout."""

    yaw: float = 0.0
    pitch: float = 0.0
    roll: float = 0.0
    fov: float = 90.0


@dataclass
class Link:
    """An edge of the tour graph: from a node toward ``target``."""

    target: str
    one_way: bool = False


@dataclass
class Floor:
    """A storey: its plan image and the world rectangle the image covers.

    ``extent`` is (xmin, ymin, xmax, ymax) in metres: the image's left edge
    is xmin, its top edge ymax (north up). ``z`` is the floor's height.
    """

    id: str
    name: str = ""
    plan: Path | None = None
    extent: tuple[float, float, float, float] | None = None
    z: float = 0.0


@dataclass
class ObjectHotspot:
    """A spot on an object node's object: the 3D ``point`` (world metres)
    drawn in every frame where it projects, leading to node ``target``."""

    target: str
    point: tuple[float, float, float]
    title: str = ""


@dataclass
class ObjectGrid:
    """The frames of an object node (``kind: object``): ``columns`` × ``rows``
    images over pan and tilt (see tour.orbit for the cameras). ``frames`` is
    a pattern with ``{column}`` and ``{row}`` (format specs allowed, such as
    ``{column:02d}``), made absolute; ``pan`` and ``tilt`` are (first frame,
    step) in degrees; ``frame`` the initial (column, row)."""

    frames: str
    columns: int
    rows: int
    center: tuple[float, float, float]
    distance: float
    pan: tuple[float, float] = (0.0, 10.0)
    tilt: tuple[float, float] = (30.0, 0.0)
    wrap: bool = True
    frame: tuple[int, int] = (0, 0)
    fov: float = 40.0
    hotspots: list[ObjectHotspot] = field(default_factory=list)

    def path(self, column: int, row: int) -> Path:
        """The file of frame (column, row)."""
        return Path(self.frames.format(column=column, row=row))


@dataclass
class Node:
    """An eye position and the six faces seen from it.

    ``faces`` is the source as written in the tour file (a folder, a pattern
    with ``{face}``, a list of six paths or one layout image), already made
    absolute. ``yaw_offset`` is the world yaw that the faces' own yaw 0 looks
    along (photographs rarely face north): world yaw = face yaw + yaw_offset.
    """

    id: str
    x: float
    y: float
    z: float | None = None
    faces: str | Path | list[Path] | None = None
    title: str = ""
    view: View | None = None
    yaw_offset: float = 0.0
    floor: str | None = None
    links: list[Link] = field(default_factory=list)
    naming: str | None = None
    layout: str | None = None
    convention: str | None = None
    depth: str | Path | list[Path] | None = None
    #: "cube" (six faces) or "object" (a grid of frames in ``object``)
    kind: str = "cube"
    object: ObjectGrid | None = None

    def label(self) -> str:
        return self.title or self.id

    def load_cube(self):
        """Read this node's faces (uncached; the viewer keeps its own cache)."""
        from .cubemap import CubeMap

        if self.faces is None:
            raise TourError(f"node {self.id}: has no faces; add 'faces:' to the node")
        return CubeMap.load(self.faces, naming=self.naming, layout=self.layout,
                            convention=self.convention)

    def load_depth(self):
        """This node's depth cube (float32 faces, metres along each ray; see
        ``tour.depth``), or None when the node has no depth."""
        if self.depth is None:
            return None
        from . import depth

        return depth.load(self.depth)


@dataclass
class Tour:
    """A graph of nodes over one or more floors, read from ``path``."""

    name: str
    nodes: dict[str, Node]
    start: str
    eye_height: float = 1.6
    floors: dict[str, Floor] = field(default_factory=dict)
    path: Path | None = None
    #: parts of the model the bake left out (opened doors), by name
    opened: list[str] = field(default_factory=list)

    def node(self, node_id: str) -> Node:
        try:
            return self.nodes[node_id]
        except KeyError:
            where = f"{self.path}: " if self.path else ""
            raise TourError(f"{where}no node {node_id!r}; nodes are "
                            f"{', '.join(sorted(self.nodes))}") from None

    def neighbours(self, node_id: str) -> list[str]:
        """Where one can go from a node, in the order the keys 1-9 take (see
        ``adjacency``); KeyError for an id that is not a node."""
        if node_id not in self.nodes:
            raise KeyError(node_id)
        return self._walk((node_id,))[node_id]

    def adjacency(self) -> dict[str, list[str]]:
        """Every node's neighbours, in time linear in the links: a node's own
        links in the order written, then the way back along other nodes'
        two-way links to it, in the order those nodes are written; each
        neighbour once, links to ids that are not nodes left out. This is the
        one neighbour walk: the viewer's keys 1-9, menu and hotspots, ``tour
        movie --path``, ``tour validate`` and ``tour info`` all go by it."""
        return self._walk(self.nodes)

    def _walk(self, ids) -> dict[str, list[str]]:
        """``adjacency`` for the nodes ``ids`` only (one pass over the links)."""
        own: dict[str, list[str]] = {nid: [] for nid in ids}
        back: dict[str, list[str]] = {nid: [] for nid in ids}
        for node in self.nodes.values():
            for link in node.links:
                if link.target not in self.nodes:
                    continue
                if node.id in own:
                    own[node.id].append(link.target)
                if not link.one_way and link.target in back:
                    back[link.target].append(node.id)
        return {nid: list(dict.fromkeys(own[nid] + back[nid])) for nid in ids}

    def eye(self, node_id: str) -> tuple[float, float, float]:
        """World position of a node's eye (z from the node, else floor + eye height)."""
        n = self.nodes[node_id]
        if n.z is not None:
            return (n.x, n.y, n.z)
        floor_z = self.floors[n.floor].z if n.floor in self.floors else 0.0
        return (n.x, n.y, floor_z + self.eye_height)

    def floor_of(self, node_id: str) -> str | None:
        return self.nodes[node_id].floor
