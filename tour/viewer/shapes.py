"""Simple unlit shapes for the overlays (plan inset, hotspots, cube edges):
fans, discs, line sets, a grid and a textured image quad."""

from __future__ import annotations

import math

import numpy as np
import vtk

from .textures import texture


def actor(poly, color, opacity=1.0, width=1.0) -> vtk.vtkActor:
    """An unlit actor of a polydata in one colour (no shading on overlays)."""
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputData(poly)
    a = vtk.vtkActor()
    a.SetMapper(mapper)
    p = a.GetProperty()
    p.LightingOff()
    p.SetColor(*color)
    p.SetOpacity(opacity)
    p.SetLineWidth(width)
    return a


def fan(points, z) -> vtk.vtkPolyData:
    pts = vtk.vtkPoints()
    for x, y in points:
        pts.InsertNextPoint(x, y, z)
    cells = vtk.vtkCellArray()
    for i in range(1, len(points) - 1):
        cells.InsertNextCell(3, [0, i, i + 1])
    poly = vtk.vtkPolyData()
    poly.SetPoints(pts)
    poly.SetPolys(cells)
    return poly


def discs(centres, radius, z) -> vtk.vtkPolyData:
    """Filled discs (32-gon fans) at the centres, one polydata."""
    t = np.linspace(0, 2 * np.pi, 33)[:-1]
    ring = np.stack([np.cos(t), np.sin(t)], -1) * radius
    pts = vtk.vtkPoints()
    cells = vtk.vtkCellArray()
    for cx, cy in centres:
        base = pts.InsertNextPoint(cx, cy, z)
        for dx, dy in ring:
            pts.InsertNextPoint(cx + dx, cy + dy, z)
        for i in range(32):
            cells.InsertNextCell(3, [base, base + 1 + i, base + 1 + (i + 1) % 32])
    poly = vtk.vtkPolyData()
    poly.SetPoints(pts)
    poly.SetPolys(cells)
    return poly


def lines(segments, color) -> vtk.vtkActor:
    pts = vtk.vtkPoints()
    cells = vtk.vtkCellArray()
    for (x0, y0), (x1, y1) in segments:
        i = pts.InsertNextPoint(x0, y0, 0.1)
        pts.InsertNextPoint(x1, y1, 0.1)
        cells.InsertNextCell(2, [i, i + 1])
    poly = vtk.vtkPolyData()
    poly.SetPoints(pts)
    poly.SetLines(cells)
    return actor(poly, color, width=2.0)


def grid(extent) -> vtk.vtkActor:
    """A neutral grid, one line a metre (or coarser on large floors)."""
    xmin, ymin, xmax, ymax = extent
    step = 10 ** math.floor(math.log10(max(xmax - xmin, ymax - ymin) / 2)) or 1.0
    segs = [((x, ymin), (x, ymax)) for x in np.arange(math.ceil(xmin / step) * step, xmax, step)]
    segs += [((xmin, y), (xmax, y)) for y in np.arange(math.ceil(ymin / step) * step, ymax, step)]
    a = lines(segs, (0.32, 0.32, 0.36))
    a.GetProperty().SetLineWidth(1.0)
    return a


def image_quad(image, extent) -> vtk.vtkActor:
    xmin, ymin, xmax, ymax = extent
    plane = vtk.vtkPlaneSource()
    plane.SetOrigin(xmin, ymin, 0.0)
    plane.SetPoint1(xmax, ymin, 0.0)
    plane.SetPoint2(xmin, ymax, 0.0)
    plane.Update()
    a = actor(plane.GetOutput(), (1, 1, 1))
    a.SetTexture(texture(image))
    return a
