"""The view state (yaw, pitch, roll, fov) and how it becomes a vtkCamera.

The camera never translates: it sits at the origin (the eye) and is rebuilt
from the four angles on every change, so nothing drifts however long you turn.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import geometry as g

#: Limits of the vertical field of view, degrees.
FOV_MIN, FOV_MAX = 10.0, 120.0

#: Near and far clipping planes: hotspots lie within tens of metres, the
#: skybox on a cube of half-size SKY (see skybox.py).
NEAR, FAR = 0.05, 5000.0


def wrap_yaw(yaw: float) -> float:
    """Yaw in [-180, 180)."""
    return (float(yaw) + 180.0) % 360.0 - 180.0


def wrap_roll(roll: float) -> float:
    return wrap_yaw(roll)


@dataclass
class Look:
    """A view direction and aperture, always normalised: yaw wraps to
    [-180, 180), pitch is clamped to ±90, fov to [FOV_MIN, FOV_MAX]."""

    yaw: float = 0.0
    pitch: float = 0.0
    roll: float = 0.0
    fov: float = 90.0

    def __post_init__(self):
        self.yaw = wrap_yaw(self.yaw)
        self.pitch = float(np.clip(self.pitch, -90.0, 90.0))
        self.roll = wrap_roll(self.roll)
        self.fov = float(np.clip(self.fov, FOV_MIN, FOV_MAX))

    def changed(self, **kw) -> "Look":
        values = dict(yaw=self.yaw, pitch=self.pitch, roll=self.roll, fov=self.fov)
        values.update({k: v for k, v in kw.items() if v is not None})
        return Look(**values)


def apply(camera, look: Look) -> None:
    """Set a vtkCamera to look from the origin along ``look`` (vertical fov)."""
    f, _, u = g.view_basis(look.yaw, look.pitch, look.roll)
    camera.SetPosition(0.0, 0.0, 0.0)
    camera.SetFocalPoint(*f)
    camera.SetViewUp(*u)
    camera.SetViewAngle(look.fov)
    camera.SetClippingRange(NEAR, FAR)


def pixel_direction(look: Look, width: int, height: int, x: float, y: float) -> np.ndarray:
    """World direction through window pixel (x, y), (0, 0) the top-left pixel."""
    t = np.tan(np.radians(look.fov) / 2)
    a = (2 * (x + 0.5) / width - 1) * t * width / height
    b = (1 - 2 * (y + 0.5) / height) * t
    f, r, u = g.view_basis(look.yaw, look.pitch, look.roll)
    return f + a * r + b * u


def grab(look: Look, width: int, height: int, p0, p1) -> Look:
    """The look after dragging the picture from window pixel p0 to p1, so the
    point grabbed stays under the cursor (exact in yaw and pitch, roll kept)."""
    d0 = pixel_direction(look, width, height, *p0)
    yaw0, pitch0 = g.yaw_pitch(d0)
    # Where the grabbed direction is seen relative to the centre, in angles,
    # at the end point: rotate the view by the difference.
    d1 = pixel_direction(look, width, height, *p1)
    yaw1, pitch1 = g.yaw_pitch(d1)
    return look.changed(yaw=look.yaw - wrap_yaw(yaw1 - yaw0), pitch=look.pitch - (pitch1 - pitch0))


def degrees_per_pixel(look: Look, height: int) -> float:
    return look.fov / max(1, height)


def project(look: Look, width: int, height: int, d) -> tuple[float, float] | None:
    """Window pixel (top-left origin) where direction d is seen, or None if
    it lies behind the camera. The inverse of pixel_direction."""
    f, r, u = g.view_basis(look.yaw, look.pitch, look.roll)
    d = np.asarray(d, dtype=np.float64)
    depth = d @ f
    if depth <= 1e-9:
        return None
    t = np.tan(np.radians(look.fov) / 2)
    a = (d @ r) / depth / (t * width / height)
    b = (d @ u) / depth / t
    return (a + 1) * width / 2 - 0.5, (1 - b) * height / 2 - 0.5
