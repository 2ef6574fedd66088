"""Measuring in the view: the world point under a pixel from the node's depth,
and the distance between two clicked points, drawn as a line with its length.

The distance along a ray is interpolated between the four nearest depth
pixels in 1/z (z along the face's axis), which is exact on planes; across a
jump between them (an edge, a door frame) the nearest pixel is taken alone.
"""

from __future__ import annotations

import math

import numpy as np
import vtk

from .. import geometry as g
from .camera import pixel_direction
from .depth_mesh import JUMP


def ray_distance(depth_cube, d: np.ndarray) -> float:
    """Metres from the eye to the surface along direction ``d`` (the faces'
    own frame), ``inf`` where nothing is hit."""
    d = np.asarray(d, np.float64)
    face, a, b = (float(x) for x in g.face_of(d))
    n = depth_cube.size
    depth = depth_cube.faces[g.FACES[int(face)]]
    col, row = g.face_pixel(a, b, n)
    c0, r0 = int(np.floor(col)), int(np.floor(row))
    cs = np.clip([c0, c0 + 1], 0, n - 1)
    rs = np.clip([r0, r0 + 1], 0, n - 1)
    t = depth[np.ix_(rs, cs)].astype(np.float64)
    nearest = depth[int(np.clip(round(row), 0, n - 1)), int(np.clip(round(col), 0, n - 1))]
    norm = math.sqrt(1 + a * a + b * b)
    if not np.all(np.isfinite(t)) or t.max() > (1 + JUMP) * t.min():
        return float(nearest)          # inf where the nearest pixel is sky
    coords = g.face_coords(n)
    ca, cb = coords[cs], -coords[rs]
    w = np.sqrt(1 + ca[None, :] ** 2 + cb[:, None] ** 2) / t       # 1 / z at each pixel
    fx = float(np.clip(col - c0, 0, 1)) if cs[0] != cs[1] else 0.0
    fy = float(np.clip(row - r0, 0, 1)) if rs[0] != rs[1] else 0.0
    wi = (w[0, 0] * (1 - fx) + w[0, 1] * fx) * (1 - fy) + (w[1, 0] * (1 - fx) + w[1, 1] * fx) * fy
    return float(norm / wi)


class Measuring:
    """The measuring mode of one viewer: ``m`` starts it, two clicks measure,
    Escape ends it. Depth is read once per node shown."""

    def __init__(self, viewer):
        self.v = viewer
        self.active = False
        self.points: list[np.ndarray] = []
        self._depth = (None, None)
        self.distance: float | None = None
        self.line = vtk.vtkLineSource()
        mapper = vtk.vtkPolyDataMapper()
        mapper.SetInputConnection(self.line.GetOutputPort())
        self.actor = vtk.vtkActor()
        self.actor.SetMapper(mapper)
        prop = self.actor.GetProperty()
        prop.SetColor(1.0, 0.85, 0.1)
        prop.SetLineWidth(3)
        prop.LightingOff()
        self.actor.SetVisibility(False)
        viewer.scene.overlay.AddActor(self.actor)
        self.text = vtk.vtkTextActor()
        tp = self.text.GetTextProperty()
        tp.SetFontSize(20)
        tp.SetColor(1.0, 0.85, 0.1)
        tp.SetBackgroundColor(0, 0, 0)
        tp.SetBackgroundOpacity(0.6)
        tp.SetJustificationToCentered()
        self.text.GetPositionCoordinate().SetCoordinateSystemToNormalizedViewport()
        self.text.SetPosition(0.5, 0.16)
        self.text.SetVisibility(False)
        viewer.scene.hud_renderer.AddViewProp(self.text)
        self._node = None

    def depth(self):
        """The depth cube of the node shown (None without depth)."""
        node_id = self.v.node
        if self._depth[0] != node_id:
            from ..errors import TourError

            try:
                cube = self.v.tour.nodes[node_id].load_depth()
            except (TourError, OSError):
                cube = None
            self._depth = (node_id, cube)
        return self._depth[1]

    def point_at(self, x: float, y: float):
        cube = self.depth()
        if cube is None:
            return None
        w, h = self.v.size
        d = pixel_direction(self.v.scene.look, w, h, x, y)
        d = d / np.linalg.norm(d)
        t = ray_distance(cube, g.turn_yaw(d, -self.v.tour.nodes[self.v.node].yaw_offset))
        if not math.isfinite(t):
            return None
        p = np.asarray(self.v.tour.eye(self.v.node)) + d * t
        return tuple(float(c) for c in p)

    def measure(self, p1, p2) -> float:
        a, b = self.point_at(*p1), self.point_at(*p2)
        if a is None or b is None:
            return math.inf
        return float(np.linalg.norm(np.subtract(a, b)))

    # --- the mode --------------------------------------------------------------

    def start(self) -> None:
        if self.depth() is None:
            self.v.scene.hud.say(f"{self.v.tour.nodes[self.v.node].label()} has no depth to measure with")
            return
        self.active, self.points, self.distance = True, [], None
        self._node = self.v.node
        self._show("measure: click two points (Esc ends)")

    def stop(self) -> None:
        self.active, self.points, self.distance = False, [], None
        self.actor.SetVisibility(False)
        self.text.SetVisibility(False)

    def click(self, x: float, y: float) -> None:
        p = self.point_at(x, y)
        if p is None:
            self.v.scene.hud.say("no surface there to measure to")
            return
        if len(self.points) == 2:
            self.points = []
        self.points.append(np.asarray(p))
        eye = np.asarray(self.v.tour.eye(self.v.node))
        if len(self.points) == 1:
            self.actor.SetVisibility(False)
            self._show("measure: click the second point (Esc ends)")
            return
        a, b = self.points
        self.distance = float(np.linalg.norm(a - b))
        self.line.SetPoint1(*(a - eye))
        self.line.SetPoint2(*(b - eye))
        self.actor.SetVisibility(True)
        self._show(f"{self.distance:.2f} m")

    def update(self) -> None:
        """Before a frame: a jump to another node ends the measurement."""
        if self.active and self.v.node != self._node:
            self.stop()

    def _show(self, text: str) -> None:
        self.text.SetInput(text)
        self.text.SetVisibility(True)
