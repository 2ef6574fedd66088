"""Construction lines: the twelve edges of the cube, drawn over the view as
the report's viewer did, to show where the faces meet."""

from __future__ import annotations

import itertools

import numpy as np
import vtk

from . import shapes
from .skybox import SKY


def cube_edges(scale: float = SKY) -> vtk.vtkActor:
    """An actor of the cube's edges (corners at ±scale), thin and unlit."""
    corners = np.array(list(itertools.product((-1, 1), repeat=3)), dtype=np.float64) * scale
    points = vtk.vtkPoints()
    for c in corners:
        points.InsertNextPoint(*c)
    lines = vtk.vtkCellArray()
    for i, j in itertools.combinations(range(8), 2):
        if np.count_nonzero(corners[i] != corners[j]) == 1:
            lines.InsertNextCell(2, [i, j])
    poly = vtk.vtkPolyData()
    poly.SetPoints(points)
    poly.SetLines(lines)
    actor = shapes.actor(poly, (1.0, 0.2, 0.2), width=2.0)
    actor.SetVisibility(False)
    return actor
