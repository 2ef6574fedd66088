"""Object nodes' cameras (QuickTime VR object movies): frame (column, row)
of a grid over pan and tilt is a view from a sphere around the object,
looking at its centre. Pure numpy: the bake renders these cameras, the
viewer and exports project hotspots with them.

Frame (c, r) has pan = pan0 + c·pan_step and tilt = tilt0 + r·tilt_step. The
camera looks along yaw = pan, pitch = −tilt (DESIGN.md §2): tilt 60 looks
down on the object from 60° above its horizon, pan 90 stands west of it
looking east. The eye is ``distance`` metres from the centre, the image's
up is the camera's up at roll 0, and ``fov`` is the vertical aperture.
"""

from __future__ import annotations

import math

import numpy as np

from . import geometry as g


def frame_angles(obj, column: int, row: int) -> tuple[float, float]:
    """(pan, tilt) in degrees of frame (column, row) of ``obj`` (a model.ObjectGrid)."""
    return (obj.pan[0] + column * obj.pan[1], obj.tilt[0] + row * obj.tilt[1])


def camera(obj, column: int, row: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(eye, forward, up) of frame (column, row), world frame."""
    pan, tilt = frame_angles(obj, column, row)
    forward, _, up = g.view_basis(pan, -tilt)
    eye = np.asarray(obj.center, float) - obj.distance * forward
    return eye, forward, up


def project(obj, column: int, row: int, size: tuple[int, int], point):
    """Pixel (x, y), (0, 0) the top-left pixel's centre, where the world
    ``point`` is seen in frame (column, row) of ``size`` = (w, h); None if it
    lies behind the camera."""
    w, h = size
    pan, tilt = frame_angles(obj, column, row)
    f, r, u = g.view_basis(pan, -tilt)
    eye = np.asarray(obj.center, float) - obj.distance * f
    d = np.asarray(point, float) - eye
    depth = float(d @ f)
    if depth <= 1e-9:
        return None
    t = math.tan(math.radians(obj.fov) / 2)
    a = float(d @ r) / depth / (t * w / h)
    b = float(d @ u) / depth / t
    return (a + 1) * w / 2 - 0.5, (1 - b) * h / 2 - 0.5


def fit_distance(corners, center, fov: float, aspect: float, angles,
                 margin: float = 0.92) -> float:
    """The least camera distance at which every point of ``corners`` (a
    box's eight) lies inside every frame of the (pan, tilt) ``angles``,
    within ``margin`` of the frame's half-width and half-height; vertical
    aperture ``fov``, width/height ``aspect``."""
    ty = math.tan(math.radians(fov) / 2) * margin
    tx = ty * aspect
    q = np.asarray(corners, float) - np.asarray(center, float)
    need = 0.0
    for pan, tilt in angles:
        f, r, u = g.view_basis(pan, -tilt)
        # a corner at depth D + q·f is inside when |q·r| ≤ tx (D + q·f), |q·u| ≤ ty (D + q·f)
        d = np.maximum(np.abs(q @ r) / tx, np.abs(q @ u) / ty) - q @ f
        need = max(need, float(d.max()))
    # and the camera stays outside the box
    return max(need, float(np.linalg.norm(q, axis=1).max()) * 1.05)


def wrapped(obj, column: int, row: int) -> tuple[int, int]:
    """A frame index brought into the grid: the column wraps if pan wraps,
    else it and the row stop at the grid's edges."""
    if obj.wrap:
        column %= obj.columns
    else:
        column = min(max(column, 0), obj.columns - 1)
    return column, min(max(row, 0), obj.rows - 1)
