"""Plan images: for each floor, a horizontal section of the model seen from
above, north up. Walls are the section about 1 m above the floor (vtkCutter),
drawn thick; the floor area is the upward-facing triangles at the floor's
height that have something over them (so the garden outside is not filled).
"""

from __future__ import annotations

import math

import cv2
import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkPlane
from vtkmodules.vtkFiltersCore import vtkCutter

from ..images import write_image
from .placement import Obstacles, triangles

FLOOR_COLOUR = (236, 228, 210)
WALL_COLOUR = (60, 60, 64)
PAPER = (255, 255, 255)


def section_segments(mesh, z: float) -> np.ndarray:
    """Line segments (S, 2, 2) where the plane at height z cuts the model."""
    plane = vtkPlane()
    plane.SetOrigin(0, 0, z)
    plane.SetNormal(0, 0, 1)
    cutter = vtkCutter()
    cutter.SetInputData(mesh)
    cutter.SetCutFunction(plane)
    cutter.Update()
    out = cutter.GetOutput()
    segs = []
    lines = out.GetLines()
    if out.GetNumberOfPoints() == 0:
        return np.zeros((0, 2, 2))
    pts = vtk_to_numpy(out.GetPoints().GetData())[:, :2].astype(float)
    offsets = vtk_to_numpy(lines.GetOffsetsArray())
    conn = vtk_to_numpy(lines.GetConnectivityArray())
    for a, b in zip(offsets[:-1], offsets[1:]):
        ids = conn[a:b]
        segs.extend(zip(pts[ids[:-1]], pts[ids[1:]]))
    return np.array(segs, float).reshape(-1, 2, 2)


def floor_triangles(mesh, z: float, obstacles: Obstacles, tolerance: float = 0.15) -> np.ndarray:
    """Upward triangles (T, 3, 2) within ``tolerance`` of z with a surface over them."""
    pts, tri = triangles(mesh)
    a, b, c = pts[tri[:, 0]], pts[tri[:, 1]], pts[tri[:, 2]]
    n = np.cross(b - a, c - a)
    norm = np.linalg.norm(n, axis=1)
    centre = (a + b + c) / 3
    keep = (n[:, 2] > 0.95 * norm) & (norm > 0) & (np.abs(centre[:, 2] - z) <= tolerance)
    top = mesh.GetBounds()[5] + 1.0
    out = []
    for k in np.nonzero(keep)[0]:
        p = centre[k] + np.array([0, 0, 0.05])
        if obstacles.first_hit(p, (p[0], p[1], top)) is not None:
            out.append(np.stack([a[k], b[k], c[k]])[:, :2])
    return np.array(out, float).reshape(-1, 3, 2)


def draw_plan(mesh, z: float, path, obstacles: Obstacles | None = None, cut: float = 1.0,
              pixels_per_metre: float = 40.0, margin: float = 0.5, max_side: int = 2048):
    """Draw the plan of the floor at height z into ``path`` (PNG); returns its
    extent (xmin, ymin, xmax, ymax) in metres, the rectangle the image covers."""
    obstacles = obstacles or Obstacles(mesh)
    walls = section_segments(mesh, z + cut)
    floor = floor_triangles(mesh, z, obstacles)
    xy = np.concatenate([walls.reshape(-1, 2), floor.reshape(-1, 2)])
    if len(xy) == 0:
        b = mesh.GetBounds()
        xy = np.array([[b[0], b[2]], [b[1], b[3]]])
    lo, hi = xy.min(0) - margin, xy.max(0) + margin
    ppm = min(pixels_per_metre, max_side / max(hi - lo))
    w, h = (int(math.ceil(v)) for v in (hi - lo) * ppm)
    # snap the extent to whole pixels so the image and extent agree exactly
    hi = lo + np.array([w, h]) / ppm
    image = np.full((h, w, 3), PAPER, np.uint8)

    def pixel(p):
        p = np.asarray(p, float)
        return np.stack([(p[..., 0] - lo[0]) * ppm, (hi[1] - p[..., 1]) * ppm], -1)

    shift = 4  # sub-pixel precision for OpenCV's drawing
    scale = float(1 << shift)
    polys = [np.rint(pixel(t) * scale).astype(np.int32) for t in floor]
    if polys:
        cv2.fillPoly(image, polys, FLOOR_COLOUR, lineType=cv2.LINE_AA, shift=shift)
    thick = max(2, int(round(0.12 * ppm)))
    for a, b in pixel(walls):
        cv2.line(image, tuple(np.rint(a * scale).astype(int)), tuple(np.rint(b * scale).astype(int)),
                 WALL_COLOUR, thick, cv2.LINE_AA, shift)
    write_image(path, image)
    return (float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]))
