"""geometry's smaller promises, each checked against values worked out by hand
(the mutation run of tools/mutation.py showed these were not pinned down)."""

import math

import numpy as np
import pytest

from tour import geometry as g


def test_cube_directions_stacks_the_six_faces_in_canonical_order():
    cube = g.cube_directions(3)
    assert cube.shape == (6, 3, 3, 3)
    for k, face in enumerate(g.FACES):
        np.testing.assert_array_equal(cube[k], g.face_directions(face, 3))
    # the centre of each face looks along its own axis
    np.testing.assert_array_equal(cube[:, 1, 1], [f for f, _, _ in (g.frame(x) for x in g.FACES)])


def test_default_dome_master_looks_up_with_the_front_at_the_bottom():
    """A 180° angular fisheye looking up: centre +z, the rim on the horizon,
    east (+x) on the right, the front (+y, yaw 0) at the bottom (README)."""
    n = 9
    d, inside = g.fisheye_directions(n)
    edge = 1 - 1 / n                      # the outermost pixel centre on an axis
    theta = edge * math.pi / 2            # linear in the distance from the centre
    np.testing.assert_allclose(d[4, 4], [0, 0, 1], atol=1e-15)
    np.testing.assert_allclose(d[4, 8], [math.sin(theta), 0, math.cos(theta)], atol=1e-12)
    np.testing.assert_allclose(d[8, 4], [0, math.sin(theta), math.cos(theta)], atol=1e-12)
    np.testing.assert_allclose(d[0, 4], [0, -math.sin(theta), math.cos(theta)], atol=1e-12)
    assert inside[4, 8] and not inside[0, 0]


def test_fisheye_roll_and_fov_turn_and_widen_the_image():
    n = 9
    edge = 1 - 1 / n
    # roll 90 turns the camera's up toward its right: the right edge now shows what was below
    d, _ = g.fisheye_directions(n, yaw=0, pitch=0, roll=90, fov=120)
    theta = edge * math.radians(120) / 2
    np.testing.assert_allclose(d[4, 4], [0, 1, 0], atol=1e-12)
    np.testing.assert_allclose(d[4, 8], [0, math.cos(theta), -math.sin(theta)], atol=1e-12)
    np.testing.assert_allclose(d[4, 0], [0, math.cos(theta), math.sin(theta)], atol=1e-12)


def test_horizontal_fov_of_a_wide_view():
    assert g.horizontal_fov(90, 200, 100) == pytest.approx(math.degrees(2 * math.atan(2)))
    assert g.horizontal_fov(60, 300, 200) == pytest.approx(
        math.degrees(2 * math.atan(math.tan(math.radians(30)) * 1.5)))


@pytest.mark.parametrize("bad", [(0, 0, 0), (math.inf, 0, 0), (math.nan, 1, 0)])
def test_yaw_pitch_refuses_a_vector_without_a_direction(bad):
    with pytest.raises(ValueError, match="a view direction needs a non-zero, finite vector"):
        g.yaw_pitch(bad)


def test_yaw_pitch_of_long_vectors_and_of_due_south():
    assert g.yaw_pitch((0, 2, 2)) == pytest.approx((0.0, 45.0))
    assert g.yaw_pitch((3, 0, -3 * math.sqrt(3))) == pytest.approx((90.0, -60.0))
    # due south is yaw -180, never +180: the range is [-180, 180)
    assert g.yaw_pitch((0, -1, 0)) == (-180.0, 0.0)
    assert g.yaw_pitch((0, -5, 0.0)) == (-180.0, 0.0)


def test_yaw_pitch_works_in_double_precision_whatever_it_is_given():
    v = np.array([0.1, 0.3, 0.2], np.float32)
    assert g.yaw_pitch(v) == g.yaw_pitch(v.astype(np.float64))
