"""CubeMap sampling and conversions, decoded on direction-coloured images."""

import numpy as np
import pytest

from directions import direction_cube, direction_equirect, error_px, unit
from tour import CubeMap, TourError
from tour import geometry as g

N = 64


@pytest.fixture(scope="module")
def cube():
    return direction_cube(N)


@pytest.mark.parametrize("yaw,pitch,roll,fov", [
    (0, 0, 0, 90), (45, 35.26, 0, 60), (135, -35.26, 20, 100),
    (-90, 89, -30, 120), (10, -90, 0, 40), (225, 0, 90, 150),
])
def test_view_is_exact_including_edges_and_corners(cube, yaw, pitch, roll, fov):
    d = g.view_directions(160, 90, yaw, pitch, roll, fov)
    assert error_px(cube.view(yaw, pitch, roll, fov, (160, 90)), d, N) < 0.05


def test_nearest_view_picks_the_nearest_pixel(cube):
    d = g.view_directions(160, 90, 30, 20, 0, 90)
    # Half a pixel's diagonal, 0.71 face-centre pixels, is 0.9 mean pixels.
    assert error_px(cube.view(30, 20, 0, 90, (160, 90), "nearest"), d, N) < 0.9


def test_bicubic_view_is_close(cube):
    # OpenCV's cubic kernel (a = -0.75) is sharper than exact on smooth ramps.
    d = g.view_directions(160, 90, 30, 20, 0, 90)
    assert error_px(cube.view(30, 20, 0, 90, (160, 90), "bicubic"), d, N) < 0.15


def test_to_equirect_is_exact(cube):
    eq = cube.to_equirect(4 * N)
    assert eq.shape == (2 * N, 4 * N, 3)
    assert error_px(eq, g.equirect_directions(4 * N), N) < 0.05


def test_from_equirect_is_exact():
    eq = direction_equirect(4 * N)
    cube = CubeMap.from_equirect(eq, N)
    for face in g.FACES:
        # Equirect pixels are 4N wide over 360°: the same angular size as a face pixel.
        assert error_px(cube[face], g.face_directions(face, N), N) < 0.05, face


def test_round_trip_cube_equirect_cube_is_close(cube):
    back = CubeMap.from_equirect(cube.to_equirect(8 * N), N)
    for face in g.FACES:
        assert error_px(back[face], g.face_directions(face, N), N) < 0.1


def test_seams_sample_the_neighbouring_face():
    # A cube black everywhere but a white px face: along the px/py edge, a view
    # straight at the edge must blend half and half, not clamp to one face.
    faces = {f: np.zeros((8, 8, 3), np.float32) for f in g.FACES}
    faces["px"][:] = 1.0
    view = CubeMap(faces).view(yaw=45, pitch=0, fov=10, size=(2, 2))
    assert np.allclose(view[:, :, 0], [[1, 0], [1, 0]]) is False
    edge = CubeMap(faces).sample(unit(np.array([[[1.0, 1.0, 0.0]]])))
    assert edge[0, 0, 0] == pytest.approx(0.5, abs=1e-3)


def test_uint8_faces_stay_uint8():
    cube = CubeMap({f: np.full((16, 16, 3), 200, np.uint8) for f in g.FACES})
    assert cube.view(size=(10, 10)).dtype == np.uint8
    assert (cube.to_equirect(64) == 200).all()


def test_bad_cubes_are_refused_with_a_reason():
    with pytest.raises(TourError, match="not square"):
        CubeMap({f: np.zeros((4, 5, 3)) for f in g.FACES})
    with pytest.raises(TourError, match="missing"):
        CubeMap({"px": np.zeros((4, 4, 3))})
    with pytest.raises(TourError, match="2:1"):
        CubeMap.from_equirect(np.zeros((10, 10, 3)))


@pytest.mark.parametrize("interpolation,bound", [("bilinear", 0.05), ("bicubic", 0.15)])
def test_from_equirect_is_exact_over_the_poles(interpolation, bound):
    # With an odd face size the centre pixels of pz and nz look exactly at
    # the poles, where the filter must reach across to the opposite column.
    eq = direction_equirect(256)
    cube = CubeMap.from_equirect(eq, 63, interpolation)
    for face in ("pz", "nz"):
        assert error_px(cube[face], g.face_directions(face, 63), 63) < bound, face
