"""Single-image layouts: lossless round trips, shared edges, detection."""

import numpy as np
import pytest

from directions import angle, direction_cube
from tour import CubeMap, TourError, layouts
from tour import geometry as g

LOSSLESS = ("cross", "quarters", "hstrip", "vstrip", "dice", "horizon")


def random_cube(n, seed=0):
    rng = np.random.default_rng(seed)
    return CubeMap({f: rng.integers(1, 256, (n, n, 3), dtype=np.uint8) for f in g.FACES})


@pytest.mark.parametrize("layout", LOSSLESS)
@pytest.mark.parametrize("cube", [direction_cube(8), random_cube(6)], ids=["float32", "uint8"])
def test_round_trip_is_lossless(layout, cube):
    image = layouts.join(cube.faces, layout)
    back = layouts.split(image, layout)
    for f in g.FACES:
        assert back[f].dtype == cube.faces[f].dtype
        assert np.array_equal(back[f], cube.faces[f]), f


@pytest.mark.parametrize("layout", ["cross", "hstrip", "vstrip", "dice", "horizon"])
def test_odd_face_sizes_round_trip(layout):
    cube = random_cube(7)
    back = layouts.split(layouts.join(cube.faces, layout), layout)
    assert all(np.array_equal(back[f], cube.faces[f]) for f in g.FACES)


@pytest.mark.parametrize("layout,shape", [("cross", (24, 32)), ("quarters", (16, 32)),
                                          ("hstrip", (8, 48)), ("vstrip", (48, 8)),
                                          ("dice", (24, 32)), ("horizon", (8, 48))])
def test_shapes(layout, shape):
    assert layouts.join(random_cube(8).faces, layout).shape[:2] == shape


@pytest.mark.parametrize("layout", ["cross", "dice", "quarters"])
def test_every_edge_shared_in_the_picture_is_shared_on_the_cube(layout):
    # Neighbouring coloured pixels of a foldout look along neighbouring
    # directions: at most about one pixel apart (√2 across a corner).
    n = 16
    image = layouts.join(direction_cube(n).faces, layout).astype(np.float64)
    unit = np.pi / 2 / n
    for a, b in ((image[:, :-1], image[:, 1:]), (image[:-1], image[1:])):
        both = (np.abs(a).sum(-1) > 0) & (np.abs(b).sum(-1) > 0)
        assert angle(a[both], b[both]).max() < 1.6 * unit


def test_cross_top_is_pz_turned_half_way_and_bottom_is_nz_as_is():
    cube = random_cube(4)
    image = layouts.join(cube.faces, "cross")
    assert np.array_equal(image[0:4, 4:8], np.rot90(cube.faces["pz"], 2))
    assert np.array_equal(image[8:12, 4:8], cube.faces["nz"])
    assert np.array_equal(image[4:8, 0:4], cube.faces["nx"])
    assert not image[0:4, 0:4].any() and not image[8:12, 8:16].any()  # unused is black


def test_quarters_unused_areas_are_black_and_diagonals_in_both_triangles():
    n = 8
    cube = CubeMap({f: np.full((n, n, 3), 200, np.uint8) for f in g.FACES})
    image = layouts.join(cube.faces, "quarters")
    band = image[:n // 2, :n, 0]
    # Row nearest the side face is full; the first row only holds the apex.
    assert (band[-1] == 200).all()
    assert list(np.nonzero(band[0])[0]) == [n // 2 - 1, n // 2]
    # Each triangle: pixels on both diagonals included, the rest black.
    assert (band > 0).sum() == sum(n - 2 * r for r in range(n // 2))


def test_quarters_needs_an_even_face_size():
    with pytest.raises(TourError, match="even"):
        layouts.join(random_cube(7).faces, "quarters")


def test_detect_by_shape():
    assert layouts.detect(400, 300) == "cross"
    assert layouts.detect(600, 100) == "hstrip"
    assert layouts.detect(100, 600) == "vstrip"
    assert layouts.detect(512, 256) == "equirect"
    with pytest.raises(TourError, match="500×300"):
        layouts.detect(500, 300)


def test_detect_tells_quarters_from_an_equirect():
    cube = random_cube(8)
    quarters = layouts.join(cube.faces, "quarters")
    assert layouts.detect(32, 16, quarters) == "quarters"
    pano = layouts.join(cube.faces, "equirect")
    assert layouts.detect(32, 16, pano) == "equirect"
    assert layouts.detect(32, 16, np.zeros((16, 32, 3), np.uint8)) == "equirect"


def test_split_refuses_the_wrong_shape():
    with pytest.raises(TourError, match="4N×3N"):
        layouts.split(np.zeros((10, 30, 3), np.uint8), "cross")


def test_equirect_round_trip_is_close():
    cube = direction_cube(32)
    pano = layouts.join(cube.faces, "equirect", width=256)
    back = layouts.split(pano, "equirect", size=32)
    for f in g.FACES:
        err = angle(back[f], g.face_directions(f, 32)).max() / (np.pi / 2 / 32)
        assert err < 0.3, f


def test_edge_side_from_frames():
    assert layouts.edge_side("pz", "py") == "top"
    assert layouts.edge_side("nz", "py") == "top"
    assert layouts.edge_side("py", "px") == "right"
    assert layouts.quarter_turns("pz", "py", "bottom") == 2
    assert layouts.quarter_turns("nz", "py", "top") == 0
