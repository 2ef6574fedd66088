"""CubeMap sampling and conversions, decoded on direction-coloured images."""

import numpy as np
import pytest

from directions import direction_cube, direction_equirect, error_px, unit
from tour import CubeMap, TourError
from tour import geometry as g
from tour.atlas import cube_map_coords
from tour.remap import remap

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


@pytest.mark.parametrize("n", range(1, 9))
def test_to_equirect_of_tiny_cubes_is_close(n):
    # Faces smaller than the seam strips (n < 4) take the atlas path; a face
    # of 3 pixels used to fail with a broadcast error.
    eq = direction_cube(n).to_equirect(4 * n)
    assert eq.shape == (2 * n, 4 * n, 3)
    assert error_px(eq, g.equirect_directions(4 * n), n) < 0.1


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
    # The left column looks just inside py (black), the right just inside px
    # (white), each a sixth of a texel from the edge: blended, not clamped to 0 and 1.
    left, right = view[:, 0, 0], view[:, 1, 0]
    assert ((0.05 < left) & (left < 0.45)).all() and ((0.55 < right) & (right < 0.95)).all()
    assert np.allclose(left + right, 1, atol=1e-3)  # the two sides mirror each other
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


# --- the fast paths: faces remapped one by one, side faces sharing a map ---------


@pytest.mark.parametrize("n,width", [(64, 256), (50, 300), (33, 98), (16, 130)])
@pytest.mark.parametrize("interpolation,bound", [("bilinear", 0.05), ("bicubic", 0.15)])
def test_to_equirect_is_exact_at_any_size(n, width, interpolation, bound):
    # Widths that are not 4n, nor even a multiple of 4, move every seam off
    # the pixel grid, so seam pixels fall anywhere along the face edges.
    eq = direction_cube(n).to_equirect(width, interpolation)
    assert error_px(eq, g.equirect_directions(width), n) < bound


@pytest.mark.parametrize("interpolation", ["nearest", "bilinear", "bicubic"])
def test_to_equirect_matches_sampling_through_the_atlas(interpolation):
    # The face-by-face path against the reference path (one remap of the
    # padded atlas), seams and corners included.
    cube = direction_cube(40)
    d = g.equirect_directions(200)
    mx, my = cube_map_coords(d, 40)
    reference = remap(cube.atlas(), mx, my, interpolation)
    assert np.abs(cube.to_equirect(200, interpolation) - reference).max() < 2e-3


@pytest.mark.parametrize("interpolation", ["nearest", "bilinear", "bicubic"])
def test_every_output_pixel_is_written(interpolation):
    # Outputs start uninitialised: a pixel no remap wrote would show here.
    faces = {f: np.full((24, 24), 0.5, np.float32) for f in g.FACES}
    assert np.allclose(CubeMap(faces).to_equirect(100, interpolation), 0.5, atol=1e-5)
    eq = np.full((50, 100, 2), 7, np.uint8)
    cube = CubeMap.from_equirect(eq, 24, interpolation)
    assert all((cube[f] == 7).all() for f in g.FACES)


@pytest.mark.parametrize("width", [256, 254])
def test_from_equirect_is_exact_with_and_without_shared_side_maps(width):
    # 256 is a multiple of 4, so the side faces share one map through
    # shifted windows (ny's window straddles the yaw seam); 254 is not.
    eq = direction_equirect(width)
    cube = CubeMap.from_equirect(eq, 60)
    for face in g.FACES:
        assert error_px(cube[face], g.face_directions(face, 60), 60) < 0.05, face


def test_more_than_four_channels_take_the_general_path():
    cube = direction_cube(32)
    six = CubeMap({f: np.concatenate([a, a[..., ::-1]], axis=-1) for f, a in cube.faces.items()})
    eq = six.to_equirect(128)
    assert eq.shape == (64, 128, 6)
    assert error_px(eq[..., :3], g.equirect_directions(128), 32) < 0.05
    back = CubeMap.from_equirect(eq, 32)
    assert np.allclose(back["px"][..., 3:], back["px"][..., 2::-1])
