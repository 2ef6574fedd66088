"""Hotspots: a disc on the floor toward each linked node, with its title.

Markers are placed at the neighbour's floor position relative to the eye
(the camera sits at the origin, so world − eye). Picking is an exact ray test
against the discs, so a click lands where the marker is drawn.
"""

from __future__ import annotations

import math

import numpy as np
import vtk

from . import shapes

COLOR = (1.0, 0.85, 0.2)
HOVER = (0.2, 1.0, 0.4)


class Hotspot:
    """One marker: the target node, its centre relative to the eye, its radius."""

    def __init__(self, target: str, label: str, centre: np.ndarray, radius: float):
        self.target, self.centre, self.radius = target, centre, radius
        disc = vtk.vtkRegularPolygonSource()
        disc.SetNumberOfSides(48)
        disc.SetRadius(radius)
        disc.SetCenter(*centre)
        disc.SetNormal(0, 0, 1)
        ring = vtk.vtkRegularPolygonSource()
        ring.SetNumberOfSides(48)
        ring.SetRadius(radius)
        ring.SetCenter(*centre)
        ring.GeneratePolygonOff()
        self.disc = _actor(disc)   # opaque: no translucent pass per frame
        self.ring = _actor(ring, width=3)
        self.text = vtk.vtkBillboardTextActor3D()
        self.text.SetInput(label)
        self.text.SetPosition(*(centre + np.array([0.0, 0.0, 0.35])))
        tp = self.text.GetTextProperty()
        tp.SetFontSize(18)
        tp.SetJustificationToCentered()
        tp.SetBackgroundColor(0, 0, 0)
        tp.SetBackgroundOpacity(0.5)
        tp.SetFrameColor(*COLOR)
        self.highlight(False)

    @property
    def actors(self):
        return (self.disc, self.ring, self.text)

    def highlight(self, on: bool) -> None:
        c = HOVER if on else COLOR
        self.disc.GetProperty().SetColor(*c)
        self.ring.GetProperty().SetColor(*(0.1 * np.array(c)))
        self.text.GetTextProperty().SetColor(*c)
        self.text.GetTextProperty().SetFrame(on)

    def hit(self, ray: np.ndarray) -> float | None:
        """Distance along a ray from the eye to where it crosses this disc, or None."""
        if ray[2] >= 0:
            return None
        t = self.centre[2] / ray[2]
        p = t * ray
        return t if np.hypot(*(p[:2] - self.centre[:2])) <= self.radius else None


def _actor(source, opacity: float = 1.0, width: float = 1.0) -> vtk.vtkActor:
    source.Update()
    return shapes.actor(source.GetOutput(), COLOR, opacity, width)


class Hotspots:
    """The markers of the current node, in the overlay renderer."""

    def __init__(self, renderer: vtk.vtkRenderer):
        self.renderer = renderer
        self.items: list[Hotspot] = []
        self.hovered: Hotspot | None = None
        self.visible = True

    def show(self, tour, node_id: str) -> None:
        """Replace the markers with those of ``node_id``'s links."""
        self.clear()
        eye = np.array(tour.eye(node_id))
        for target in tour.neighbours(node_id):
            other = tour.nodes[target]
            centre = np.array([other.x, other.y, floor_z(tour, target)]) - eye
            if centre[2] >= -0.05:  # a marker at or above eye level cannot sit on a floor we see
                centre[2] = -tour.eye_height
            distance = float(np.hypot(centre[0], centre[1]))
            radius = max(0.35, 0.08 * distance)
            h = Hotspot(target, other.label(), centre, radius)
            for a in h.actors:
                a.SetVisibility(self.visible)
                self.renderer.AddActor(a)
            self.items.append(h)

    def clear(self) -> None:
        for h in self.items:
            for a in h.actors:
                self.renderer.RemoveActor(a)
        self.items, self.hovered = [], None

    def set_visible(self, on: bool) -> None:
        self.visible = on
        for h in self.items:
            for a in h.actors:
                a.SetVisibility(on)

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


def floor_z(tour, node_id: str) -> float:
    """Height of the floor a node stands on (0 without floors)."""
    n = tour.nodes[node_id]
    return tour.floors[n.floor].z if n.floor in tour.floors else 0.0


def bearing(tour, a: str, b: str) -> float:
    """World yaw from node a toward node b, degrees."""
    (ax, ay, _), (bx, by, _) = tour.eye(a), tour.eye(b)
    return math.degrees(math.atan2(bx - ax, by - ay))
