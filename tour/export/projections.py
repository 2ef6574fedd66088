"""Whole-node projections computed on the CPU from a node's cube map:
the dome master (angular fisheye), the equirectangular panorama, the cross."""

from __future__ import annotations

import numpy as np

from .. import geometry as g
from ..cubemap import CubeMap


def fisheye(cube: CubeMap, size: int, yaw: float = 0.0, pitch: float = 90.0,
            roll: float = 0.0, fov: float = 180.0, yaw_offset: float = 0.0) -> np.ndarray:
    """A circular angular fisheye (a dome master), black outside the circle.

    The default looks straight up, as a planetarium dome does; pass the view
    direction to centre it elsewhere. Directions are world directions.
    """
    d, inside = g.fisheye_directions(size, yaw, pitch, roll, fov)
    out = cube.sample(g.turn_yaw(d, -yaw_offset))
    out[~inside] = 0
    return out


def equirect(cube: CubeMap, width: int, yaw_offset: float = 0.0) -> np.ndarray:
    """The whole node as a W×W/2 panorama in world yaw."""
    if yaw_offset == 0:
        return cube.to_equirect(width)
    d = g.turn_yaw(g.equirect_directions(width), -yaw_offset)
    return cube.sample(d)


def world_cube(cube: CubeMap, yaw_offset: float = 0.0) -> CubeMap:
    """The cube turned into world yaw (itself when the offset is zero)."""
    if yaw_offset == 0:
        return cube
    n = cube.size
    return CubeMap({f: cube.sample(g.turn_yaw(g.face_directions(f, n), -yaw_offset))
                    for f in g.FACES})
