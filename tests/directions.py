"""Direction-coloured test images: every pixel's colour is its own direction.

A conversion is right when every output pixel decodes to the direction that
pixel should look along. Errors are reported in pixels of the source faces.
"""

import numpy as np

from tour import CubeMap
from tour import geometry as g


def unit(d):
    d = np.asarray(d, dtype=np.float64)
    return d / np.linalg.norm(d, axis=-1, keepdims=True)


def direction_cube(n: int) -> CubeMap:
    """A float32 cube whose pixels hold their own unit directions."""
    return CubeMap({f: unit(g.face_directions(f, n)).astype(np.float32) for f in g.FACES})


def direction_equirect(width: int) -> np.ndarray:
    return unit(g.equirect_directions(width)).astype(np.float32)


def angle(a, b):
    """Angle in radians between direction arrays (robust for tiny angles)."""
    a, b = unit(a), unit(b)
    return 2 * np.arcsin(np.clip(np.linalg.norm(a - b, axis=-1) / 2, 0, 1))


def error_px(image, expected, n: int) -> float:
    """Largest angle between decoded and expected directions, in face pixels:
    the mean angular size of a pixel of an n×n face, (π/2)/n. (A pixel at a
    face centre subtends 2/n, 1.27 times more, so this unit is the strict one.)"""
    return float(angle(image, expected).max() / (np.pi / 2 / n))


def dome_directions(size: int) -> tuple[np.ndarray, np.ndarray]:
    """An upward 180° angular fisheye, front (north, +y) at the bottom: the
    angle from the zenith grows linearly to 90° at the rim; image right is east."""
    c = 2 * (np.arange(size) + 0.5) / size - 1
    x, y = np.meshgrid(c, -c)
    rho = np.hypot(x, y)
    theta = rho * np.pi / 2
    s = np.sin(theta) / np.maximum(rho, 1e-12)
    return np.stack([s * x, -s * y, np.cos(theta)], -1), rho <= 1


def view_directions(yaw: float, pitch: float, fov: float, size: int, points) -> np.ndarray:
    """Our world directions of pixels (column, row) of a square rectilinear
    view at (yaw, pitch) with vertical field of view ``fov``, horizon level."""
    import math

    y, p = math.radians(yaw), math.radians(pitch)
    f = np.array([math.sin(y) * math.cos(p), math.cos(y) * math.cos(p), math.sin(p)])
    r = np.array([math.cos(y), -math.sin(y), 0.0])
    u = np.cross(r, f)
    t = math.tan(math.radians(fov) / 2)
    out = []
    for c, row in points:
        a = (2 * (c + 0.5) / size - 1) * t
        b = (1 - 2 * (row + 0.5) / size) * t
        d = f + a * r + b * u
        out.append(d / np.linalg.norm(d))
    return np.array(out)


def turned_back(degrees: float) -> np.ndarray:
    """The matrix taking world directions to those of faces whose yaw 0 looks
    ``degrees`` clockwise of north (a yaw_offset): yaw less ``degrees``."""
    import math

    a = math.radians(degrees)
    return np.array([[math.cos(a), -math.sin(a), 0], [math.sin(a), math.cos(a), 0], [0, 0, 1]])
