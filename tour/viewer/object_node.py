"""An object node in the viewer (QuickTime VR's object movies): one frame of
the node's grid drawn as the window's background, turned by dragging.

Drag speed: every ``DRAG_PIXELS`` pixels of horizontal drag turn one column
(right: the pan grows, so the object turns with the pointer, as QTVR's
grabber), every ``DRAG_PIXELS`` of vertical drag one row (down: the tilt
grows, the object is seen more from above). A drag of N pixels moves
trunc(N / DRAG_PIXELS) frames however its moves are split; what is left
below a frame's worth is dropped when a new drag starts.
Columns wrap when the node's pan wraps; rows stop at the grid's edges.

Zoom crops: at zoom 1 the whole frame fits the window (scaled down if it is
larger, never up); each zoom step shows a smaller part of it until one frame
pixel is one window pixel, the native size. Hotspots are drawn into the
picture where their 3D points project in the frame shown (tour.orbit).
"""

from __future__ import annotations

import math
import time
from collections import OrderedDict
from functools import lru_cache

import cv2
import numpy as np
import vtk
from vtkmodules.util.numpy_support import numpy_to_vtk

from .. import geometry as g
from .. import orbit
from ..errors import TourError

#: window pixels of drag per frame (horizontal: a column, vertical: a row)
DRAG_PIXELS = 8
#: columns per second while spinning (Space)
SPIN_RATE = 12.0
#: zoom factor per wheel click or + / - key
ZOOM_STEP = 1.25
#: decoded frames kept (a 1024x768 frame is 2.4 MB)
KEEP_FRAMES = 72
#: hotspot disc radius and the pick radius around it, window pixels
SPOT_RADIUS = 9
#: points of the spots' labels
LABEL_SIZE = 15
PICK_RADIUS = 16
SPOT_COLOUR = (255, 0, 255)
SPOT_HOVER = (255, 220, 0)


class ObjectView:
    """The object layer of a Scene: off until ``show`` is called."""

    def __init__(self, renderer: vtk.vtkRenderer):
        self.renderer = renderer
        self.texture = vtk.vtkTexture()
        self.texture.InterpolateOff()
        self.texture.SetColorModeToDirectScalars()
        self.node = None
        self.grid = None
        self.column = self.row = 0
        self.zoom = 1.0
        self.spinning = False
        self._spin_from = 0.0
        self._carry = [0.0, 0.0]
        self._drag_end = None
        self._frames: OrderedDict = OrderedDict()
        self._drawn = None
        self.hovered: str | None = None
        self.titles: dict[str, str] = {}
        self.spots_shown = True   # off for a snapshot without overlays

    @property
    def active(self) -> bool:
        return self.grid is not None

    # --- showing ------------------------------------------------------------

    def show(self, node, titles: dict[str, str]) -> None:
        """Show object node ``node`` at its initial frame; TourError if that
        frame cannot be read (nothing changes then)."""
        if self.node is not node:
            self._frames.clear()
        grid = node.object
        self.frame_image(grid, *grid.frame)  # raises before anything changes
        self.node, self.grid, self.titles = node, grid, titles
        self.reset()
        self.renderer.SetBackgroundTexture(self.texture)
        self.renderer.TexturedBackgroundOn()

    def hide(self) -> None:
        self.renderer.TexturedBackgroundOff()
        self.node = self.grid = None
        self.spinning = False
        self._drawn = None
        self._frames.clear()

    def reset(self) -> None:
        self.column, self.row = self.grid.frame
        self.zoom, self._carry, self.spinning = 1.0, [0.0, 0.0], False

    # --- input ----------------------------------------------------------------

    @property
    def frame(self) -> tuple[int, int]:
        return self.column, self.row

    def go(self, column: int, row: int) -> None:
        self.column, self.row = orbit.wrapped(self.grid, column, row)

    def step(self, columns: float = 0.0, rows: float = 0.0) -> None:
        """Move by whole frames, carrying fractions (held keys, drags)."""
        moved = []
        for i, d in enumerate((columns, rows)):
            self._carry[i] += d
            whole = math.trunc(self._carry[i])
            self._carry[i] -= whole
            moved.append(whole)
        self.go(self.column + moved[0], self.row + moved[1])

    def toward(self, pan: float, tilt: float) -> tuple[float, float]:
        """(columns, rows) that move by ``pan`` and ``tilt`` frames' worth in
        the direction of growing pan and tilt, whatever the steps' signs."""
        return (pan * (1 if self.grid.pan[1] >= 0 else -1),
                tilt * (1 if self.grid.tilt[1] >= 0 else -1))

    def drag(self, p0, p1) -> None:
        """A drag's move from p0 to p1; one that does not go on from where
        the last ended starts a new drag."""
        if self._drag_end != tuple(p0):
            self._carry = [0.0, 0.0]
        self._drag_end = tuple(p1)
        self.step(*self.toward((p1[0] - p0[0]) / DRAG_PIXELS, (p1[1] - p0[1]) / DRAG_PIXELS))

    def zoom_by(self, clicks: float, size) -> None:
        """Zoom in (clicks > 0) or out, from the whole frame fitted to the
        window up to its native size (one frame pixel per window pixel)."""
        image = self.frame_image(self.grid, self.column, self.row)
        fit = min(1.0, size[0] / image.shape[1], size[1] / image.shape[0])
        self.zoom = float(np.clip(self.zoom * ZOOM_STEP ** clicks, 1.0, 1.0 / fit))

    def spin(self, on: bool | None = None) -> bool:
        self.spinning = (not self.spinning) if on is None else on
        self._spin_from = time.perf_counter()
        self._carry[0] = 0.0
        return self.spinning

    def advance(self, now: float | None = None) -> bool:
        """Turn a spinning object by the time since the last call; True if the frame changed."""
        if not self.spinning:
            return False
        now = time.perf_counter() if now is None else now
        before = self.frame
        self.step(columns=(now - self._spin_from) * SPIN_RATE)
        self._spin_from = now
        return self.frame != before

    # --- geometry -------------------------------------------------------------

    def frame_image(self, grid, column: int, row: int) -> np.ndarray:
        """Frame (column, row) decoded (RGB uint8), from a small cache."""
        from ..images import read_image

        key = (column, row)
        if key in self._frames and grid is self.grid:
            self._frames.move_to_end(key)
            return self._frames[key]
        path = grid.path(column, row)
        image = read_image(path)
        if image.dtype != np.uint8:
            from ..images import tone_map

            image = tone_map(image)
        if image.ndim == 2:
            image = np.repeat(image[:, :, None], 3, axis=2)
        image = np.ascontiguousarray(image[:, :, :3])
        self._frames[key] = image
        while len(self._frames) > KEEP_FRAMES:
            self._frames.popitem(last=False)
        return image

    def placement(self, size, frame_size) -> dict:
        """Where the frame goes: the crop (x0, y0, cw, ch) in frame pixels,
        drawn w×h at (left, top) in the window; sx, sy = w / cw, h / ch."""
        W, H = size
        fw, fh = frame_size
        fit = min(1.0, W / fw, H / fh)
        scale = min(1.0, fit * self.zoom)
        cw, ch = min(fw, int(W / scale)), min(fh, int(H / scale))
        w, h = min(W, max(1, round(cw * scale))), min(H, max(1, round(ch * scale)))
        return dict(x0=(fw - cw) // 2, y0=(fh - ch) // 2, cw=cw, ch=ch, w=w, h=h,
                    left=(W - w) // 2, top=(H - h) // 2, sx=w / cw, sy=h / ch)

    def to_window(self, size, frame_size, p) -> tuple[float, float]:
        """A frame pixel (centres at integers) as a window pixel."""
        q = self.placement(size, frame_size)
        return ((p[0] + 0.5 - q["x0"]) * q["sx"] + q["left"] - 0.5,
                (p[1] + 0.5 - q["y0"]) * q["sy"] + q["top"] - 0.5)

    def spots(self, size) -> list[tuple[str, float, float]]:
        """(target, x, y) of every hotspot seen in the frame shown, window pixels."""
        image = self.frame_image(self.grid, self.column, self.row)
        fsize = (image.shape[1], image.shape[0])
        out = []
        for h in self.grid.hotspots:
            p = orbit.project(self.grid, self.column, self.row, fsize, h.point)
            if p is None:
                continue
            x, y = self.to_window(size, fsize, p)
            if 0 <= x < size[0] and 0 <= y < size[1]:
                out.append((h.target, x, y))
        return out

    def hit(self, size, x: float, y: float) -> str | None:
        best = None
        for target, sx, sy in self.spots(size):
            d = math.hypot(sx - x, sy - y)
            if d <= PICK_RADIUS and (best is None or d < best[0]):
                best = (d, target)
        return best[1] if best else None

    def hover(self, size, x: float, y: float) -> bool:
        target = self.hit(size, x, y)
        changed = target != self.hovered
        self.hovered = target
        return changed

    def camera_on_plan(self, extent=None) -> tuple[float, float, float]:
        """(x, y, yaw) of the camera of the frame shown, for the plan inset:
        a camera outside the plan's ``extent`` is drawn where its line of
        sight to the centre enters the plan."""
        eye, _, _ = orbit.camera(self.grid, self.column, self.row)
        yaw = orbit.frame_angles(self.grid, self.column, self.row)[0]
        cx, cy = self.grid.center[:2]
        x, y = float(eye[0]), float(eye[1])
        if extent is not None:
            xmin, ymin, xmax, ymax = extent
            t = 1.0
            for d, c, lo, hi in ((x - cx, cx, xmin, xmax), (y - cy, cy, ymin, ymax)):
                if d > 1e-12:
                    t = min(t, max(0.0, (hi - c) / d))
                elif d < -1e-12:
                    t = min(t, max(0.0, (lo - c) / d))
            x, y = cx + t * (x - cx), cy + t * (y - cy)
        return x, y, yaw

    def horizontal_fov(self, size) -> float:
        image = self.frame_image(self.grid, self.column, self.row)
        return g.horizontal_fov(self.grid.fov, image.shape[1], image.shape[0])

    # --- drawing --------------------------------------------------------------

    def picture(self, size) -> np.ndarray:
        """The window's picture (H×W×3 uint8): the frame placed, hotspots on it."""
        W, H = size
        image = self.frame_image(self.grid, self.column, self.row)
        fh, fw = image.shape[:2]
        q = self.placement(size, (fw, fh))
        crop = image[q["y0"]:q["y0"] + q["ch"], q["x0"]:q["x0"] + q["cw"]]
        if (q["w"], q["h"]) != (q["cw"], q["ch"]):
            # area averaging below half size (no aliasing); above it bilinear
            # is alias-free enough and several times faster
            area = q["sx"] <= 0.5 or q["sy"] <= 0.5
            crop = cv2.resize(crop, (q["w"], q["h"]),
                              interpolation=cv2.INTER_AREA if area else cv2.INTER_LINEAR)
        out = np.empty((H, W, 3), np.uint8)
        out[:] = image[0, 0]   # around a frame of another shape: its own background
        out[q["top"]:q["top"] + q["h"], q["left"]:q["left"] + q["w"]] = crop
        spots = self.spots(size) if self.spots_shown else []
        for target, x, y in spots:          # labels first: no label hides a spot
            self._draw_label(out, target, x, y)
        for target, x, y in spots:
            # cv2 draws at integer centres; shift=4 gives 1/16-pixel precision
            c = (int(round(x * 16)), int(round(y * 16)))
            colour = SPOT_HOVER if target == self.hovered else SPOT_COLOUR
            cv2.circle(out, c, (SPOT_RADIUS + 2) * 16, (255, 255, 255), -1, cv2.LINE_AA, 4)
            cv2.circle(out, c, SPOT_RADIUS * 16, colour, -1, cv2.LINE_AA, 4)
        return out

    def _draw_label(self, out, target, x, y) -> None:
        """A spot's title right of it, white on a dark outline, in VTK's own
        font (any language: "Küche", not OpenCV's ASCII-only "K??che")."""
        ink = label_ink(self.titles.get(target, target))
        h, w = ink.shape
        x0, y0 = int(x) + SPOT_RADIUS + 4, int(y) - h // 2
        H, W = out.shape[:2]
        a0, b0 = max(0, -y0), max(0, -x0)
        a1, b1 = min(h, H - y0), min(w, W - x0)
        if a1 <= a0 or b1 <= b0:
            return
        ink = ink[a0:a1, b0:b1]
        outline = cv2.dilate(ink, np.ones((3, 3), np.uint8))
        region = out[y0 + a0:y0 + a1, x0 + b0:x0 + b1].astype(np.float32)
        region *= 1 - outline[..., None] / 255.0                  # the dark outline
        region += (255.0 - region) * (ink[..., None] / 255.0)     # the white text over it
        out[y0 + a0:y0 + a1, x0 + b0:x0 + b1] = region.astype(np.uint8)

    def draw(self, size) -> None:
        """Upload the picture if what it shows changed (frame, zoom, hover, size)."""
        key = (self.column, self.row, self.zoom, self.hovered, self.spots_shown, tuple(size))
        if key == self._drawn:
            return
        picture = self.picture(size)
        data = vtk.vtkImageData()
        data.SetDimensions(picture.shape[1], picture.shape[0], 1)
        # VTK's rows go bottom-up; the array is kept while VTK uses it (no copy)
        self._pixels = cv2.flip(picture, 0).reshape(-1, 3)
        data.GetPointData().SetScalars(numpy_to_vtk(self._pixels, deep=False))
        self.texture.SetInputData(data)
        self.texture.Modified()
        self._drawn = key


def check_frames(node) -> None:
    """TourError unless the node's initial frame can be read (before a window)."""
    from ..images import read_image

    grid = node.object
    path = grid.path(*grid.frame)
    try:
        read_image(path)
    except TourError as e:
        raise TourError(f"node {node.id}: {e}") from None


@lru_cache(maxsize=256)
def label_ink(text: str) -> np.ndarray:
    """The coverage (H×W uint8, 255 = ink) of ``text`` in VTK's Arial at
    LABEL_SIZE points, with a pixel of margin for the outline."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkRenderingFreeType import vtkFreeTypeTools

    prop = vtk.vtkTextProperty()
    prop.SetFontFamilyToArial()
    prop.SetFontSize(LABEL_SIZE)
    prop.SetColor(1.0, 1.0, 1.0)
    image, dims = vtk.vtkImageData(), [0, 0]
    if not text or not vtkFreeTypeTools.GetInstance().RenderString(prop, text, 72, image, dims):
        return np.zeros((1, 1), np.uint8)
    e = image.GetExtent()
    rgba = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(e[3] - e[2] + 1,
                                                                   e[1] - e[0] + 1, -1)
    ink = np.ascontiguousarray(rgba[::-1, :, 3])[:max(dims[1], 1), :max(dims[0], 1)]
    return np.pad(ink, 1)
