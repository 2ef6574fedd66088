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
    with pytest.raises(ValueError) as e:
        g.yaw_pitch(bad)
    assert str(e.value) == "a view direction needs a non-zero, finite vector"


def test_yaw_pitch_of_long_vectors_and_of_due_south():
    assert g.yaw_pitch((0, 2, 2)) == pytest.approx((0.0, 45.0))
    assert g.yaw_pitch((3, 0, -3 * math.sqrt(3))) == pytest.approx((90.0, -60.0))
    # due south is yaw -180, never +180: the range is [-180, 180)
    assert g.yaw_pitch((0, -1, 0)) == (-180.0, 0.0)
    assert g.yaw_pitch((0, -5, 0.0)) == (-180.0, 0.0)


def test_yaw_pitch_works_in_double_precision_whatever_it_is_given():
    v = np.array([0.1, 0.3, 0.2], np.float32)
    assert g.yaw_pitch(v) == g.yaw_pitch(v.astype(np.float64))


def test_a_wide_view_has_square_pixels_and_pixel_centres():
    d = g.view_directions(4, 2, 0, 0)            # 90° vertical fov by default, no roll
    assert d.shape == (2, 4, 3)
    xs = np.array([-1.5, -0.5, 0.5, 1.5])        # the aspect widens the tan of the half fov
    ys = np.array([0.5, -0.5])
    expected = np.stack(np.broadcast_arrays(xs[None, :], 1.0, ys[:, None]), axis=-1)
    np.testing.assert_allclose(d, expected, atol=1e-12)


def test_a_view_follows_yaw_pitch_roll_and_fov():
    t = math.tan(math.radians(30))                # fov 60
    d = g.view_directions(2, 2, 90, 30, 90, 60)
    f, r, u = g.view_basis(90, 30, 90)
    for j, y in enumerate((0.5, -0.5)):
        for i, x in enumerate((-0.5, 0.5)):
            np.testing.assert_allclose(d[j, i], f + x * t * r + y * t * u, atol=1e-12)
    # with roll 90 the camera's right is its unrolled up, turned down
    np.testing.assert_allclose(r, -g.view_basis(90, 30)[2], atol=1e-12)


@pytest.mark.parametrize("fov", [0, -5, 180, 200])
def test_a_view_needs_a_fov_strictly_between_0_and_180(fov):
    with pytest.raises(ValueError) as e:
        g.view_directions(4, 4, 0, 0, 0, fov)
    assert str(e.value) == f"fov must lie strictly between 0 and 180 degrees, not {fov}"


def test_a_narrow_fov_is_allowed():
    d = g.view_directions(3, 3, 0, 0, 0, 0.5)
    assert np.isfinite(d).all() and abs(d[0, 0, 2] - math.tan(math.radians(0.25)) * 2 / 3) < 1e-12


def test_turn_yaw_by_one_degree_turns():
    d = np.array([0.0, 1.0, 0.5])
    np.testing.assert_allclose(g.turn_yaw(d, 1), [math.sin(math.radians(1)), math.cos(math.radians(1)), 0.5])
    assert g.turn_yaw(d, 0) is d


def test_equirect_directions_keep_the_dtype_and_a_given_height():
    d = g.equirect_directions(8, 3, np.float32)
    assert d.shape == (3, 8, 3) and d.dtype == np.float32
    assert g.equirect_directions(8).shape == (4, 8, 3)


def test_face_directions_in_float32():
    d = g.face_directions("nz", 4, np.float32)
    assert d.dtype == np.float32
    np.testing.assert_array_equal(d, g.face_directions("nz", 4).astype(np.float32))


def test_face_of_and_equirect_pixel_keep_float32_and_take_integers():
    d32 = np.array([[0.2, -0.9, 0.3], [0.0, 0.0, -2.0]], np.float32)
    index, a, b = g.face_of(d32)
    assert a.dtype == np.float32 and b.dtype == np.float32
    col, row = g.equirect_pixel(d32, 16, 8)
    assert col.dtype == np.float32 and row.dtype == np.float32
    di = np.array([[0, 2, 0], [0, 0, -3]])
    index, a, b = g.face_of(di)
    assert index.tolist() == [2, 5] and a.dtype == np.float64
    np.testing.assert_allclose(g.equirect_pixel(di, 16, 8), ([7.5, 7.5], [3.5, 7.5]))


def test_face_of_ties_go_to_the_first_face_in_canonical_order():
    index, _, _ = g.face_of(np.array([[1.0, 1, 0], [0, 1, 1], [0, -1, -1], [1, 0, -1], [1, 1, 1]]))
    assert [g.FACES[i] for i in index] == ["px", "py", "ny", "px", "px"]
