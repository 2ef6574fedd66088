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


#: The inset's longer side: this fraction of the window's shorter side,
#: within these bounds in pixels, and never wider than MAX_WIDTH of the window.
SIDE, MIN_SIDE, MAX_SIDE = 0.42, 120, 640
MAX_WIDTH = 0.45
TAB = 0.035            # floor tab height, fraction of the shorter side (at least 18 px)
MARGIN = 0.015         # gap to the window's edges, fraction of the shorter side (at least 6 px)
PICK_PX = 14           # a click this close to a node picks it

# Drawn to read on any plan image: light lines and dots each on a dark
# outline, the current node in a white halo, the cone with outlined edges.
LIGHT, DARK = (0.97, 0.97, 0.97), (0.05, 0.05, 0.07)
NODE, CURRENT, CONE = (0.3, 0.68, 1.0), (1.0, 0.25, 0.2), (1.0, 0.85, 0.2)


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
        self.tab, self.margin = 24, 10   # floor tab height, gap to the edges (pixels)
        self._actors: list = []
        self._tabs: list[vtk.vtkTextActor] = []
        self._cone = shapes.actor(vtk.vtkPolyData(), CONE, 0.5)
        self._cone_edges = [shapes.lines([], DARK, 0.24, 4.5), shapes.lines([], CONE, 0.25, 2.0)]
        self._extent = (0.0, 0.0, 1.0, 1.0)
        self._plan_failed: set = set()
        self._backdrops: dict = {}
        self._marks: dict = {}
        self._tabs_key = None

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
        """Draw ``floor``'s plan, nodes and links, laid out for a window of ``size``.

        Actors already shown stay in the renderer (taking one out frees its
        buffers and textures, which the next frame would rebuild): a jump on
        the same floor only moves the current node's mark."""
        was, self._actors = self._actors, []
        self.floor = floor
        self._extent = xmin, ymin, xmax, ymax = self.extent(floor)
        self._layout(size)
        if floor not in self._backdrops:   # built once per floor: plan texture, grid, links
            self._backdrops[floor] = self._backdrop(floor)
        for a in self._backdrops[floor]:
            self._add(a)
        self._add(self._cone)
        for a in self._cone_edges:
            self._add(a)
        here = self.tour.nodes.get(self.current)
        if here is not None and (floor is None or here.floor == floor):
            if floor not in self._marks:   # built once per floor, moved to the node shown
                r = 0.03 * (ymax - ymin)
                self._marks[floor] = [
                    shapes.actor(shapes.discs([(0.0, 0.0)], scale * r, 0.4 + 0.01 * k), color)
                    for k, (scale, color) in enumerate(((1.75, DARK), (1.45, LIGHT), (1.0, CURRENT)))]
            for a in self._marks[floor]:
                a.SetPosition(here.x, here.y, 0.0)
                self._add(a)
        for a in was:
            if a not in self._actors:
                self.renderer.RemoveViewProp(a)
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
        segments = [((at[a].x, at[a].y), (at[b].x, at[b].y)) for a, b in sorted(pairs)]
        out += shapes.outlined_lines(segments, LIGHT, DARK, width=2.0, border=1.25)
        centres = [(n.x, n.y) for n in self.nodes_on(floor)]
        r = 0.018 * (ymax - ymin)
        out.append(shapes.actor(shapes.discs(centres, 1.45 * r, 0.3), DARK))
        out.append(shapes.actor(shapes.discs(centres, r, 0.31), NODE))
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
        if not self.renderer.HasViewProp(actor):
            self.renderer.AddViewProp(actor)
        self._actors.append(actor)

    # --- layout and mapping -------------------------------------------------

    def _layout(self, size) -> None:
        w, h = size
        xmin, ymin, xmax, ymax = self._extent
        aspect = (xmax - xmin) / (ymax - ymin)
        short = min(w, h)
        self.margin = max(6, round(MARGIN * short))
        self.tab = max(18, round(TAB * short))
        side = min(max(SIDE * short, MIN_SIDE), MAX_SIDE, h - 2 * self.margin - self.tab)
        iw, ih = (side, side / aspect) if aspect >= 1 else (side * aspect, side)
        if iw > MAX_WIDTH * w:
            iw, ih = MAX_WIDTH * w, MAX_WIDTH * w / aspect
        iw, ih = max(1, int(round(iw))), max(1, int(round(ih)))
        x0, y0 = w - self.margin - iw, h - self.margin - ih
        self.box = (x0, y0, iw, ih)
        self.renderer.SetViewport(x0 / w, self.margin / h, (x0 + iw) / w, (self.margin + ih) / h)
        cam = self.renderer.GetActiveCamera()
        cam.ParallelProjectionOn()
        cx, cy = (xmin + xmax) / 2, (ymin + ymax) / 2
        cam.SetPosition(cx, cy, 10.0)
        cam.SetFocalPoint(cx, cy, 0.0)
        cam.SetViewUp(0.0, 1.0, 0.0)
        cam.SetParallelScale((ymax - ymin) / 2)
        cam.SetClippingRange(1.0, 20.0)

    def keepouts(self) -> list[tuple[float, float, float, float]]:
        """Window rectangles (x0, y0, x1, y1, top-left origin) the inset and
        its floor tabs cover, when shown: labels keep clear of them."""
        if not self.visible:
            return []
        bx, by, bw, bh = self.box
        top = by - (self.tab if len(self.floors) > 1 else 0)
        return [(bx, top, bx + bw, by + bh)]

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
        key = (self.floor, tuple(size), self.box, self.tab)
        if key == self._tabs_key:      # the same tabs: kept (their text is rasterised)
            return
        self._tabs_key = key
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
            tp.SetFontSize(max(12, round(0.55 * self.tab)))
            tp.SetJustificationToCentered()
            tp.SetVerticalJustificationToCentered()
            tp.SetBackgroundOpacity(0.8)
            on = fid == self.floor
            tp.SetBackgroundColor(*((0.9, 0.5, 0.1) if on else (0.2, 0.2, 0.25)))
            t.SetDisplayPosition(int(bx + (i + 0.5) * tw), int(h - (by - self.tab / 2)))
            self.hud.AddViewProp(t)
            self._tabs.append(t)

    def tab_at(self, x: float, y: float) -> str | None:
        """The floor whose tab is under the pixel, if any."""
        if not self.visible or len(self.floors) < 2:
            return None
        bx, by, bw, _ = self.box
        if not (bx <= x < bx + bw and by - self.tab <= y < by):
            return None
        return self.floors[min(len(self.floors) - 1, int((x - bx) / (bw / len(self.floors))))]

    def tab_centre(self, floor: str) -> tuple[int, int]:
        bx, by, bw, _ = self.box
        i = self.floors.index(floor)
        return int(bx + (i + 0.5) * bw / len(self.floors)), int(by - self.tab / 2)

    # --- live state ---------------------------------------------------------

    def set_cone(self, node_id: str, yaw: float, hfov: float, at=None) -> None:
        """The view cone at a node: apex at the node (or at the plan point
        ``at``, an object node's camera), spanning yaw ± hfov/2."""
        n = self.tour.nodes[node_id]
        if at is not None:
            from types import SimpleNamespace

            n = SimpleNamespace(x=at[0], y=at[1], floor=n.floor)
        on_floor = self.floor is None or n.floor == self.floor
        self._cone.SetVisibility(self.visible and on_floor)
        xmin, ymin, xmax, ymax = self._extent
        r = 0.18 * max(xmax - xmin, ymax - ymin)
        half = min(hfov, 179.0) / 2
        angles = np.radians(np.linspace(yaw - half, yaw + half, 24))
        pts = [(n.x, n.y)] + [(n.x + r * math.sin(a), n.y + r * math.cos(a)) for a in angles]
        self._cone.GetMapper().SetInputData(shapes.fan(pts, 0.2))
        rim = list(zip(pts, pts[1:] + pts[:1]))
        for a, z in zip(self._cone_edges, (0.24, 0.25)):
            a.GetMapper().SetInputData(shapes.segments_poly(rim, z))
            a.SetVisibility(self._cone.GetVisibility())

    def set_visible(self, on: bool) -> None:
        self.visible = on
        self.renderer.SetDraw(on)
        for t in self._tabs:
            t.SetVisibility(on)
