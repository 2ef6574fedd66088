"""The plan inset: a corner viewport showing the current floor from above.

The floor's plan image (or, without one, a neutral grid under the node
graph), the links, every node of the floor, the current node highlighted and
a live view cone (yaw and horizontal field of view). Clicks map back to plan
coordinates and so to nodes; tabs above the inset switch floors.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import vtk

from .. import images
from ..errors import TourError
from . import shapes


HEIGHT = 0.30          # fraction of the window height
MAX_WIDTH = 0.45       # fraction of the window width
TAB = 24               # floor tab height, pixels
MARGIN = 10            # gap to the window's edges, pixels
PICK_PX = 14           # a click this close to a node picks it


class PlanInset:
    """A renderer over one floor's extent (orthographic, north up)."""

    def __init__(self, window: vtk.vtkRenderWindow, tour, hud_renderer: vtk.vtkRenderer):
        self.tour, self.window, self.hud = tour, window, hud_renderer
        self.renderer = vtk.vtkRenderer()
        self.renderer.SetLayer(1)
        self.renderer.SetBackground(0.18, 0.18, 0.2)
        self.renderer.InteractiveOff()
        window.AddRenderer(self.renderer)
        self.floors = list(tour.floors) or [None]
        self.floor: str | None = None
        self.current: str | None = None
        self.visible = True
        self.box = (0, 0, 1, 1)        # x, y (top-left), w, h in window pixels
        self._actors: list = []
        self._tabs: list[vtk.vtkTextActor] = []
        self._cone = shapes.actor(vtk.vtkPolyData(), (1.0, 0.85, 0.2), 0.45)
        self._extent = (0.0, 0.0, 1.0, 1.0)
        self._plan_failed: set = set()
        self._backdrops: dict = {}

    # --- floors -----------------------------------------------------------

    def nodes_on(self, floor: str | None):
        return [n for n in self.tour.nodes.values() if floor is None or n.floor == floor]

    def extent(self, floor: str | None) -> tuple[float, float, float, float]:
        """The plan area shown: the floor's extent, else the nodes' bounds plus a margin."""
        f = self.tour.floors.get(floor) if floor else None
        if f is not None and f.extent is not None:
            return tuple(float(v) for v in f.extent)
        nodes = self.nodes_on(floor) or list(self.tour.nodes.values())
        xs, ys = [n.x for n in nodes], [n.y for n in nodes]
        pad = max(1.0, 0.15 * max(max(xs) - min(xs), max(ys) - min(ys)))
        return min(xs) - pad, min(ys) - pad, max(xs) + pad, max(ys) + pad

    def show(self, floor: str | None, size: tuple[int, int]) -> None:
        """Draw ``floor``'s plan, nodes and links, laid out for a window of ``size``."""
        for a in self._actors:
            self.renderer.RemoveViewProp(a)
        self._actors = []
        self.floor = floor
        self._extent = xmin, ymin, xmax, ymax = self.extent(floor)
        self._layout(size)
        if floor not in self._backdrops:   # built once per floor: plan texture, grid, links
            self._backdrops[floor] = self._backdrop(floor)
        for a in self._backdrops[floor]:
            self._add(a)
        self._add(self._cone)
        here = self.tour.nodes.get(self.current)
        if here is not None and (floor is None or here.floor == floor):
            disc = shapes.discs([(here.x, here.y)], 0.033 * (ymax - ymin), 0.4)
            self._add(shapes.actor(disc, (1.0, 0.25, 0.2)))
        self._tabs_for(size)
        self.set_visible(self.visible)

    def _backdrop(self, floor) -> list:
        xmin, ymin, xmax, ymax = self._extent
        # Layers above 0 do not clear their viewport: a backing rectangle does.
        backing = shapes.fan([(xmin, ymin), (xmax, ymin), (xmax, ymax), (xmin, ymax)], -0.1)
        out = [shapes.actor(backing, (0.16, 0.16, 0.19))]
        image = self._plan_image(floor)
        out.append(shapes.grid(self._extent) if image is None else shapes.image_quad(image, self._extent))
        ids = {n.id for n in self.nodes_on(floor)}
        pairs = {tuple(sorted((a, b))) for a in ids for b in self.tour.neighbours(a) if b in ids}
        at = self.tour.nodes
        out.append(shapes.lines([((at[a].x, at[a].y), (at[b].x, at[b].y)) for a, b in sorted(pairs)],
                          (0.95, 0.95, 0.95)))
        centres = [(n.x, n.y) for n in self.nodes_on(floor)]
        out.append(shapes.actor(shapes.discs(centres, 0.022 * (ymax - ymin), 0.3), (0.25, 0.6, 1.0)))
        return out

    def _plan_image(self, floor):
        f = self.tour.floors.get(floor) if floor else None
        if f is None or f.plan is None or f.extent is None or floor in self._plan_failed:
            return None
        path = Path(f.plan)
        if not path.is_absolute() and self.tour.path is not None:
            path = Path(self.tour.path).parent / path
        try:
            return images.read_plan(path)  # the checks faces get: size, bombs, format
        except TourError:
            self._plan_failed.add(floor)  # fall back to the grid; validate reports it
            return None

    def _add(self, actor) -> None:
        self.renderer.AddViewProp(actor)
        self._actors.append(actor)

    # --- layout and mapping -------------------------------------------------

    def _layout(self, size) -> None:
        w, h = size
        xmin, ymin, xmax, ymax = self._extent
        aspect = (xmax - xmin) / (ymax - ymin)
        ih = max(40, int(HEIGHT * h))
        iw = int(round(ih * aspect))
        if iw > MAX_WIDTH * w:
            iw = int(MAX_WIDTH * w)
            ih = int(round(iw / aspect))
        x0, y0 = w - MARGIN - iw, h - MARGIN - ih
        self.box = (x0, y0, iw, ih)
        self.renderer.SetViewport(x0 / w, MARGIN / h, (x0 + iw) / w, (MARGIN + ih) / h)
        cam = self.renderer.GetActiveCamera()
        cam.ParallelProjectionOn()
        cx, cy = (xmin + xmax) / 2, (ymin + ymax) / 2
        cam.SetPosition(cx, cy, 10.0)
        cam.SetFocalPoint(cx, cy, 0.0)
        cam.SetViewUp(0.0, 1.0, 0.0)
        cam.SetParallelScale((ymax - ymin) / 2)
        cam.SetClippingRange(1.0, 20.0)

    def contains(self, x: float, y: float) -> bool:
        bx, by, bw, bh = self.box
        return self.visible and bx <= x < bx + bw and by <= y < by + bh

    def to_plan(self, x: float, y: float) -> tuple[float, float]:
        """Plan coordinates (metres) under window pixel (x, y), top-left origin."""
        bx, by, bw, bh = self.box
        xmin, ymin, xmax, ymax = self._extent
        scale = (ymax - ymin) / bh                 # metres per pixel, as the camera draws
        cx = (xmin + xmax) / 2
        return cx + (x + 0.5 - bx - bw / 2) * scale, ymax - (y + 0.5 - by) * scale

    def to_window(self, px: float, py: float) -> tuple[float, float]:
        """Window pixel (top-left origin) where plan point (px, py) is drawn."""
        bx, by, bw, bh = self.box
        xmin, ymin, xmax, ymax = self._extent
        scale = (ymax - ymin) / bh
        return bx + bw / 2 + (px - (xmin + xmax) / 2) / scale - 0.5, by + (ymax - py) / scale - 0.5

    def node_at(self, x: float, y: float) -> str | None:
        """The node of the shown floor nearest the pixel, within PICK_PX."""
        if not self.contains(x, y):
            return None
        best, dist = None, PICK_PX
        for n in self.nodes_on(self.floor):
            wx, wy = self.to_window(n.x, n.y)
            d = math.hypot(wx - x, wy - y)
            if d <= dist:
                best, dist = n.id, d
        return best

    # --- floor tabs ---------------------------------------------------------

    def _tabs_for(self, size) -> None:
        for t in self._tabs:
            self.hud.RemoveViewProp(t)
        self._tabs = []
        if len(self.floors) < 2:
            return
        w, h = size
        bx, by, bw, _ = self.box
        tw = bw / len(self.floors)
        for i, fid in enumerate(self.floors):
            t = vtk.vtkTextActor()
            name = self.tour.floors[fid].name or fid
            chars = max(3, int(tw / 8))
            t.SetInput(name if len(name) <= chars else name[:chars - 1] + "…")
            tp = t.GetTextProperty()
            tp.SetFontSize(13)
            tp.SetJustificationToCentered()
            tp.SetVerticalJustificationToCentered()
            tp.SetBackgroundOpacity(0.8)
            on = fid == self.floor
            tp.SetBackgroundColor(*((0.9, 0.5, 0.1) if on else (0.2, 0.2, 0.25)))
            t.SetDisplayPosition(int(bx + (i + 0.5) * tw), int(h - (by - TAB / 2)))
            self.hud.AddViewProp(t)
            self._tabs.append(t)

    def tab_at(self, x: float, y: float) -> str | None:
        """The floor whose tab is under the pixel, if any."""
        if not self.visible or len(self.floors) < 2:
            return None
        bx, by, bw, _ = self.box
        if not (bx <= x < bx + bw and by - TAB <= y < by):
            return None
        return self.floors[min(len(self.floors) - 1, int((x - bx) / (bw / len(self.floors))))]

    def tab_centre(self, floor: str) -> tuple[int, int]:
        bx, by, bw, _ = self.box
        i = self.floors.index(floor)
        return int(bx + (i + 0.5) * bw / len(self.floors)), int(by - TAB / 2)

    # --- live state ---------------------------------------------------------

    def set_cone(self, node_id: str, yaw: float, hfov: float) -> None:
        """The view cone at a node: apex at the node, spanning yaw ± hfov/2."""
        n = self.tour.nodes[node_id]
        on_floor = self.floor is None or n.floor == self.floor
        self._cone.SetVisibility(self.visible and on_floor)
        xmin, ymin, xmax, ymax = self._extent
        r = 0.18 * max(xmax - xmin, ymax - ymin)
        half = min(hfov, 179.0) / 2
        angles = np.radians(np.linspace(yaw - half, yaw + half, 24))
        pts = [(n.x, n.y)] + [(n.x + r * math.sin(a), n.y + r * math.cos(a)) for a in angles]
        self._cone.GetMapper().SetInputData(shapes.fan(pts, 0.2))

    def set_visible(self, on: bool) -> None:
        self.visible = on
        self.renderer.SetDraw(on)
        for t in self._tabs:
            t.SetVisibility(on)
