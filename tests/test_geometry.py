"""The conventions of DESIGN.md §2, checked one by one."""

import numpy as np
import pytest

from tour import geometry as g


def test_yaw_zero_looks_north_and_yaw_ninety_looks_east():
    assert np.allclose(g.direction(0, 0), [0, 1, 0])
    assert np.allclose(g.direction(90, 0), [1, 0, 0])
    assert np.allclose(g.direction(0, 90), [0, 0, 1])


@pytest.mark.parametrize("yaw,pitch", [(0, 0), (37, -20), (-170, 80), (90, -90)])
def test_yaw_pitch_inverts_direction(yaw, pitch):
    y, p = g.yaw_pitch(g.direction(yaw, pitch))
    assert p == pytest.approx(pitch, abs=1e-9)
    if abs(pitch) < 90:
        assert y == pytest.approx(yaw, abs=1e-9)


def test_face_frames_are_right_handed_cameras():
    for face in g.FACES:
        forward, right, up = g.frame(face)
        # A camera's right is forward × up.
        assert np.allclose(np.cross(forward, up), right), face


def test_faces_match_rpict_up_vectors():
    # -vu 0 0 1 for the sides, -vu 0 1 0 for pz and nz (the report's make6).
    for face in ("px", "nx", "py", "ny"):
        assert tuple(g.FRAMES[face][2]) == (0, 0, 1)
    for face in ("pz", "nz"):
        assert tuple(g.FRAMES[face][2]) == (0, 1, 0)


def test_pixel_centres_no_endpoints():
    d = g.face_directions("py", 2)
    # Top-left pixel of the north face looks north, a little west and up.
    assert np.allclose(d[0, 0], [-0.5, 1, 0.5])
    assert np.allclose(d[1, 1], [0.5, 1, -0.5])


@pytest.mark.parametrize("n", [1, 4, 37])
def test_face_of_inverts_face_directions(n):
    for k, face in enumerate(g.FACES):
        index, a, b = g.face_of(g.face_directions(face, n))
        assert (index == k).all()
        col, row = g.face_pixel(a, b, n)
        assert np.allclose(col, np.arange(n)[None, :])
        assert np.allclose(row, np.arange(n)[:, None])


def test_equirect_centre_column_looks_north():
    yaw, pitch = g.equirect_angles(8, 4)
    assert yaw[4] == pytest.approx(22.5) and yaw[3] == pytest.approx(-22.5)
    assert pitch[0] == pytest.approx(67.5)
    col, row = g.equirect_pixel(g.equirect_directions(8), 8, 4)
    assert np.allclose(col, np.arange(8)[None, :])
    assert np.allclose(row, np.arange(4)[:, None])


def test_view_basis_roll_turns_up_toward_right():
    f, r, u = g.view_basis(0, 0, 90)
    assert np.allclose(u, [1, 0, 0]) and np.allclose(r, [0, 0, -1])


def test_view_basis_is_defined_looking_straight_up():
    f, r, u = g.view_basis(90, 90)
    assert np.allclose(f, [0, 0, 1]) and np.allclose(r, [0, -1, 0])
    assert np.allclose(u, [-1, 0, 0])


def test_view_directions_centre_and_fov():
    d = g.view_directions(3, 3, 90, 0, 0, 90)
    assert np.allclose(d[1, 1] / np.linalg.norm(d[1, 1]), [1, 0, 0])
    # Pixel centres at ±2/3 of the half-width for a 90° view of 3 pixels.
    assert np.allclose(d[0, 1], [1, 0, 2 / 3])
    assert g.horizontal_fov(90, 2, 1) == pytest.approx(2 * np.degrees(np.arctan(2)))


def test_fisheye_rim_is_half_the_fov_from_the_axis():
    d, inside = g.fisheye_directions(101, 0, 90, 0, 180)
    assert np.allclose(d[50, 50], [0, 0, 1])
    assert abs(d[50, 0] @ [0, 0, 1]) < 0.02  # at the rim: horizontal
    assert inside[50, 0] and not inside[0, 0]


def test_turn_yaw_adds_to_the_yaw():
    d = g.turn_yaw(g.direction(10, 20), 35)
    assert g.yaw_pitch(d) == pytest.approx((45, 20))
