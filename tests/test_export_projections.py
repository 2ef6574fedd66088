"""Whole-node exports decoded on direction-coloured cubes: exact to 0.05 px."""

import pytest

from directions import direction_cube, error_px
from tour import geometry as g
from tour.export import projections

N = 64


@pytest.fixture(scope="module")
def cube():
    return direction_cube(N)


@pytest.mark.parametrize("yaw,pitch,roll", [(0, 90, 0), (30, 0, 0), (-120, -45, 15)])
def test_fisheye_is_exact_inside_the_circle(cube, yaw, pitch, roll):
    image = projections.fisheye(cube, 201, yaw, pitch, roll)
    d, inside = g.fisheye_directions(201, yaw, pitch, roll, 180)
    assert error_px(image[inside], d[inside], N) < 0.05
    assert (image[~inside] == 0).all()


def test_dome_master_has_the_zenith_at_its_centre_and_north_at_the_bottom(cube):
    image = projections.fisheye(cube, 201)
    assert error_px(image[100, 100], [0, 0, 1], N) < 0.05
    # Just inside the rim at the bottom centre: the horizon, due north.
    assert error_px(image[199, 100], g.direction(0, 0.9), N) < 1.5


def test_equirect_export_is_exact_and_honours_the_yaw_offset(cube):
    d = g.equirect_directions(256)
    assert error_px(projections.equirect(cube, 256), d, N) < 0.05
    # Faces whose own yaw 0 looks east (offset 90): world north is face yaw -90.
    turned = projections.equirect(cube, 256, yaw_offset=90)
    assert error_px(turned, g.turn_yaw(d, -90), N) < 0.05


def test_world_cube_turns_the_faces_into_world_yaw(cube):
    turned = projections.world_cube(cube, 90)
    # World north (+y) is where the faces' own west (-x) was.
    assert error_px(turned["py"], g.face_directions("nx", N), N) < 0.05
