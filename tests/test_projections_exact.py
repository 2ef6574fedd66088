"""export.projections with their defaults, decoded on a direction-coloured cube:
the dome master looks straight up over a 180° circle, no yaw offset unless given."""

import numpy as np
import pytest

from directions import direction_cube, error_px
from tour import geometry as g
from tour.export import projections

N = 32


@pytest.fixture(scope="module")
def cube():
    return direction_cube(N)


def test_default_dome_master_is_180_degrees_looking_up(cube):
    image = projections.fisheye(cube, 101)
    d, inside = g.fisheye_directions(101, 0.0, 90.0, 0.0, 180.0)
    assert error_px(image[inside], d[inside], N) < 0.05
    assert (image[~inside] == 0).all() and inside.sum() > 0.78 * 101 * 101


def test_fisheye_yaw_offset_turns_world_into_face_yaw(cube):
    image = projections.fisheye(cube, 61, 0, 0, 0, 120, yaw_offset=90)
    d, inside = g.fisheye_directions(61, 0, 0, 0, 120)
    assert error_px(image[inside], g.turn_yaw(d[inside], -90), N) < 0.05


def test_equirect_and_world_cube_default_to_no_offset(cube):
    d = g.equirect_directions(96)                  # not the default width 4N
    assert error_px(projections.equirect(cube, 96), d, N) < 0.05
    # even a one-degree offset turns the panorama
    assert error_px(projections.equirect(cube, 96, 1.0), g.turn_yaw(d, -1.0), N) < 0.05
    assert projections.world_cube(cube) is cube
    turned = projections.world_cube(cube, -90)
    assert error_px(turned["py"], g.face_directions("px", N), N) < 0.05
    assert turned.size == N
