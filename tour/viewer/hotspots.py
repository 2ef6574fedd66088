"""Hotspots: on the floor at each linked node, a ring with a chevron pointing
toward it, drawn in perspective, and a label with the link's number (the
key ``1``-``9`` that takes it, in ``tour.neighbours`` order) and its title.

Markers are placed at the neighbour's floor position relative to the eye
(the camera sits at the origin, so world − eye); their size grows with the
distance, so a far one stays readable. One whose centre is behind the
viewer is hidden, and so is one whose floor point is occluded: where the
node has depth faces (``Node.load_depth``), the surface along the ray to it
is nearer than the point by more than OCCLUDED_BY (a wall between). Without
depth nothing is hidden as occluded: links are lines of sight (``tour bake``
links only eyes with a clear segment between them, at eye and knee height).
Labels are laid out in the window on every change of view (labels.py): clear
of the HUD and the plan inset, inside the window, apart from each other.
Picking is an exact ray test against the marker's outer circle, so a click
lands where the marker is drawn.
"""

from __future__ import annotations

import math
from collections import OrderedDict

import numpy as np
import vtk

from .. import geometry as g
from . import labels, shapes

COLOR = (1.0, 0.85, 0.2)
HOVER = (0.2, 1.0, 0.4)
OUTLINE = (0.04, 0.04, 0.05)
#: Marker radius: this fraction of the distance, within these bounds (metres).
SIZE, MIN_RADIUS, MAX_RADIUS = 0.1, 0.32, 1.5
#: Outer edge of the dark outline, as a fraction of the radius (what picking hits).
OUTER = 1.1
LIFT = 0.01        # metres the light parts sit above their dark outline
FONT = 19
#: A marker is occluded when the depth along its ray is short of its floor
#: point by more than this fraction of the distance, and at least OCCLUDED_M
#: metres: depth faces are coarse, and the floor is seen at a grazing angle.
OCCLUDED_BY, OCCLUDED_M = 0.1, 0.25


def radius_for(distance: float) -> float:
    return min(MAX_RADIUS, max(MIN_RADIUS, SIZE * distance))


def marker(centre, toward, r, lift: float = 0.0, outline: bool = False) -> vtk.vtkPolyData:
    """A ring of radius r around ``centre`` and a chevron inside it pointing
    along the unit plan vector ``toward``; the outline is the same, wider."""
    c = np.asarray(centre, float)
    u = np.asarray(toward, float)
    v = np.array([-u[1], u[0]])
    o = 0.07 * r if outline else 0.0
    z = c[2] + lift
    tip, back = c[:2] + 0.40 * r * u, c[:2] - 0.16 * r * u
    arms = [(back + 0.42 * r * v, tip), (back - 0.42 * r * v, tip)]
    parts = vtk.vtkAppendPolyData()
    parts.AddInputData(shapes.ring((c[0], c[1], z), 0.74 * r - o, OUTER * r if outline else r))
    parts.AddInputData(shapes.bands(arms, 0.09 * r + o, z, extend=o))
    parts.Update()
    return parts.GetOutput()


def _project(basis, w: int, h: int, points: np.ndarray) -> np.ndarray:
    """Window pixels of many points (camera.project, vectorised); NaN for
    those not in front of the camera."""
    f, r, u, t = basis
    depth = points @ f
    depth = np.where(depth > 1e-9, depth, np.nan)
    a = (points @ r) / depth / (t * w / h)
    b = (points @ u) / depth / t
    return np.stack([(a + 1) * w / 2 - 0.5, (1 - b) * h / 2 - 0.5], -1)


_RIM = np.stack([np.cos(np.linspace(0, 2 * np.pi, 17)[:-1]),
                 np.sin(np.linspace(0, 2 * np.pi, 17)[:-1]), np.zeros(16)], -1)


class Hotspot:
    """One marker: the target node, its link number, its centre relative to
    the eye, its radius; a dark outline, a light fill and a label."""

    def __init__(self, target: str, number: int | None, title: str, centre: np.ndarray,
                 radius: float):
        self.target, self.number, self.centre, self.radius = target, number, centre, radius
        distance = float(np.hypot(centre[0], centre[1]))
        self.distance = distance
        toward = centre[:2] / distance if distance > 1e-9 else np.array([0.0, 1.0])
        self.outline = shapes.actor(marker(centre, toward, radius, outline=True), OUTLINE)
        self.fill = shapes.actor(marker(centre, toward, radius, lift=LIFT), COLOR)
        self.text = vtk.vtkTextActor()
        self.text.SetInput(f"{number}  {title}" if number is not None else title)
        tp = self.text.GetTextProperty()
        tp.SetFontSize(FONT)
        tp.SetFontFamilyToArial()
        tp.SetBackgroundColor(0.05, 0.05, 0.07)
        tp.SetBackgroundOpacity(0.8)
        tp.SetFrame(True)
        tp.SetFrameWidth(1)
        tp.SetJustificationToLeft()
        tp.SetVerticalJustificationToBottom()
        b = [0, 0, 0, 0]
        vtk.vtkTextRenderer.GetInstance().GetBoundingBox(tp, self.text.GetInput(), b, 72)
        self.extent = b                   # label pixels relative to its display position
        self.rim = centre + OUTER * radius * _RIM   # points of the outer circle
        self.occluded = False             # a surface lies between the eye and it
        self.shown = True                 # the marker is in front of the viewer, not occluded
        self.label_box: tuple | None = None  # x0, y0, x1, y1 (top-left origin) if shown
        self.highlight(False)

    @property
    def actors(self):
        return (self.outline, self.fill, self.text)

    @property
    def label_size(self) -> tuple[int, int]:
        b = self.extent
        return b[1] - b[0] + 1, b[3] - b[2] + 1

    def highlight(self, on: bool) -> None:
        c = HOVER if on else COLOR
        self.fill.GetProperty().SetColor(*c)
        tp = self.text.GetTextProperty()
        tp.SetColor(*((1.0, 1.0, 1.0) if not on else c))
        tp.SetFrameColor(*c)

    def hit(self, ray: np.ndarray) -> float | None:
        """Distance along a ray from the eye to where it crosses this marker, or None."""
        if ray[2] >= 0 or not self.shown:
            return None
        t = self.centre[2] / ray[2]
        p = t * ray
        return t if np.hypot(*(p[:2] - self.centre[:2])) <= OUTER * self.radius else None


class Hotspots:
    """The markers of the current node, in the overlay renderer.

    Markers are built once per node and kept (the last POOL nodes), their
    actors left in the renderer and only hidden when another node is shown:
    a jump back or to a neighbour prepared on an idle tick (``prepare``)
    builds nothing, and VTK keeps their buffers and label textures (taking a
    prop out of a renderer frees its graphics resources)."""

    #: Nodes whose markers are kept.
    POOL = 24

    def __init__(self, renderer: vtk.vtkRenderer):
        self.renderer = renderer
        self.items: list[Hotspot] = []
        self._points = np.zeros((0, 3))
        self.hovered: Hotspot | None = None
        self.visible = True
        self._built: OrderedDict[str, tuple[list[Hotspot], np.ndarray]] = OrderedDict()

    def prepare(self, tour, node_id: str) -> bool:
        """Build ``node_id``'s markers ahead of a jump there (hidden); True
        if that took any work."""
        if node_id in self._built:
            return False
        self._build(tour, node_id)
        return True

    def _build(self, tour, node_id: str):
        eye = np.array(tour.eye(node_id))
        depth = node_depth(tour.nodes[node_id])
        items = []
        for i, target in enumerate(tour.neighbours(node_id), 1):
            other = tour.nodes[target]
            centre = np.array([other.x, other.y, floor_z(tour, target)]) - eye
            if centre[2] >= -0.05:  # a marker at or above eye level cannot sit on a floor we see
                centre[2] = -tour.eye_height
            distance = float(np.hypot(centre[0], centre[1]))
            h = Hotspot(target, i if i <= 9 else None, other.label(), centre, radius_for(distance))
            if depth is not None:
                h.occluded = occluded(depth, centre, tour.nodes[node_id].yaw_offset)
            for a in h.actors:
                a.SetVisibility(False)
                self.renderer.AddViewProp(a)
            items.append(h)
        points = np.concatenate([np.vstack([h.centre, h.rim]) for h in items]
                                or [np.zeros((0, 3))])
        self._built[node_id] = built = (items, points)
        while len(self._built) > self.POOL:
            old = next(iter(self._built))
            if self._built[old][0] is self.items:
                self._built.move_to_end(old)
                continue
            for h in self._built.pop(old)[0]:
                for a in h.actors:
                    self.renderer.RemoveViewProp(a)
        return built

    def show(self, tour, node_id: str) -> None:
        """Replace the markers with those of ``node_id``'s links."""
        for h in self.items:
            for a in h.actors:
                a.SetVisibility(False)
        if self.hovered is not None:
            self.hovered.highlight(False)
        self.hovered = None
        built = self._built.get(node_id)
        if built is None:
            built = self._build(tour, node_id)
        self._built.move_to_end(node_id)
        self.items, self._points = built
        for h in self.items:
            h.shown, h.label_box = not h.occluded, None
        self._apply_visibility()

    def place(self, look, size, keepouts) -> None:
        """Show the markers in front of the viewer, hide the others, and lay
        their labels out for this view: above each marker if there is room,
        else moved as little as keeps them clear of ``keepouts``, of each
        other and of the window's edges (nearest markers first)."""
        w, h = size
        wanted, order = [], []
        rings = []
        f, r, u = g.view_basis(look.yaw, look.pitch, look.roll)
        basis = (f, r, u, math.tan(math.radians(look.fov) / 2))
        points = _project(basis, w, h, self._points)       # centre, then rim, per marker
        for k, hs in enumerate(self.items):
            p, rim = points[k * 17], points[k * 17 + 1:(k + 1) * 17]
            hs.shown = not np.isnan(p[0]) and not hs.occluded
            hs.label_box = None
            rim = rim[~np.isnan(rim[:, 0])]
            box = (*rim.min(0), *rim.max(0)) if hs.shown and len(rim) else None
            if box is not None and box[2] >= 0 and box[0] < w and box[3] >= 0 and box[1] < h:
                rings.append(box)
            if not hs.shown or not (0 <= p[0] < w and 0 <= p[1] < h):
                continue
            lw, lh = hs.label_size
            top = box[1] if box is not None else p[1]
            wanted.append((p[0] - lw / 2, top - labels.GAP - lh - 1, lw, lh))
            order.append(hs)
        ranked = sorted(range(len(order)), key=lambda k: order[k].distance)
        spots = labels.place([wanted[k] for k in ranked], size, list(keepouts) + rings)
        if any(s is None for s in spots):    # crowded: let labels cover markers
            spots = labels.place([wanted[k] for k in ranked], size, keepouts)
        for k, spot in zip(ranked, spots):
            hs = order[k]
            if spot is None:
                continue
            lw, lh = hs.label_size
            hs.label_box = (spot[0], spot[1], spot[0] + lw, spot[1] + lh)
            # display coordinates: origin bottom-left, the text's own offsets removed
            hs.text.SetDisplayPosition(int(spot[0] - hs.extent[0]), int(h - spot[1] - lh - hs.extent[2]))
        self._apply_visibility()

    def _apply_visibility(self) -> None:
        for hs in self.items:
            hs.outline.SetVisibility(self.visible and hs.shown)
            hs.fill.SetVisibility(self.visible and hs.shown)
            hs.text.SetVisibility(self.visible and hs.shown and hs.label_box is not None)

    def clear(self) -> None:
        """Take every marker built out of the renderer."""
        for items, _ in self._built.values():
            for h in items:
                for a in h.actors:
                    self.renderer.RemoveViewProp(a)
        self._built.clear()
        self.items, self.hovered = [], None
        self._points = np.zeros((0, 3))

    def set_visible(self, on: bool) -> None:
        self.visible = on
        self._apply_visibility()

    def hide_all(self) -> None:
        """No markers at all (an object node draws its own), until ``show``."""
        for h in self.items:
            for a in h.actors:
                a.SetVisibility(False)
        if self.hovered is not None:
            self.hovered.highlight(False)
        self.items, self.hovered = [], None
        self._points = np.zeros((0, 3))

    def pick(self, ray: np.ndarray) -> Hotspot | None:
        """The nearest marker a ray from the eye meets."""
        if not self.visible:
            return None
        ray = np.asarray(ray, dtype=np.float64)
        hits = [(t, h) for h in self.items if (t := h.hit(ray)) is not None]
        return min(hits, key=lambda th: th[0])[1] if hits else None

    def hover(self, ray: np.ndarray | None) -> bool:
        """Highlight the marker under a ray; True if the highlight changed."""
        h = None if ray is None else self.pick(ray)
        if h is self.hovered:
            return False
        if self.hovered is not None:
            self.hovered.highlight(False)
        if h is not None:
            h.highlight(True)
        self.hovered = h
        return True


def node_depth(node):
    """The node's depth cube, or None without one (or when its files cannot
    be read: then no marker is hidden as occluded; ``tour validate`` names
    the bad file)."""
    from ..errors import TourError

    try:
        return node.load_depth()
    except (TourError, OSError, ValueError):
        return None


def occluded(depth, centre, yaw_offset: float = 0.0) -> bool:
    """Whether the depth cube (faces turned by ``yaw_offset``, as the colour
    faces are) holds a surface nearer than the floor point ``centre`` (world,
    relative to the eye) along its ray, by more than the tolerance. The
    farthest of the four texels around the ray counts: a coarse depth face
    must not hide a marker on the open floor."""
    distance = float(np.linalg.norm(centre))
    if distance < 1e-9:
        return False
    d = g.turn_yaw(np.asarray(centre, float) / distance, -yaw_offset)
    k, a, b = g.face_of(d)
    face = depth.faces[g.FACES[int(k)]]
    n = face.shape[0]
    col, row = g.face_pixel(a, b, n)
    c0, r0 = int(np.floor(col)), int(np.floor(row))
    cols = np.clip([c0, c0 + 1], 0, n - 1)
    rows = np.clip([r0, r0 + 1], 0, n - 1)
    near = face[np.ix_(rows, cols)]
    if np.isnan(near).all():
        return False
    return bool(np.nanmax(near) < distance - max(OCCLUDED_M, OCCLUDED_BY * distance))


def floor_z(tour, node_id: str) -> float:
    """Height of the floor a node stands on (0 without floors)."""
    n = tour.nodes[node_id]
    return tour.floors[n.floor].z if n.floor in tour.floors else 0.0


def bearing(tour, a: str, b: str) -> float:
    """World yaw from node a toward node b, degrees."""
    (ax, ay, _), (bx, by, _) = tour.eye(a), tour.eye(b)
    return math.degrees(math.atan2(bx - ax, by - ay))
