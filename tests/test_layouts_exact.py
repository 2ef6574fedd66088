"""layouts: each face lands at its own place in every foldout (checked pixel
block by pixel block on random faces, so any swap, turn or shift shows), and
the messages name what is wrong."""

import numpy as np
import pytest

from tour import CubeMap, TourError, layouts
from tour import geometry as g


def random_faces(n, channels=(3,), dtype=np.uint8, seed=1):
    rng = np.random.default_rng(seed)
    return {f: rng.integers(1, 256, (n, n) + channels).astype(dtype) for f in g.FACES}


def test_strips_hold_the_faces_in_canonical_order():
    faces = random_faces(4)
    h = layouts.join(faces, "hstrip")
    v = layouts.join(faces, "vstrip")
    for i, f in enumerate(g.FACES):
        assert np.array_equal(h[:, 4 * i:4 * i + 4], faces[f])
        assert np.array_equal(v[4 * i:4 * i + 4], faces[f])


def test_cross_places_every_face_and_leaves_the_rest_black():
    faces = random_faces(4)
    image = layouts.join(faces, "cross")
    assert image.shape == (12, 16, 3) and image.dtype == np.uint8
    for face, col, row, k in [("nx", 0, 1, 0), ("py", 1, 1, 0), ("px", 2, 1, 0),
                              ("ny", 3, 1, 0), ("pz", 1, 0, 2), ("nz", 1, 2, 0)]:
        block = image[4 * row:4 * row + 4, 4 * col:4 * col + 4]
        assert np.array_equal(block, np.rot90(faces[face], k)), face
    used = np.zeros((12, 16), bool)
    used[4:8, :] = True
    used[:, 4:8] = True
    assert not image[~used].any()


def test_dice_is_the_same_picture_as_the_cross():
    faces = random_faces(4)
    assert np.array_equal(layouts.join(faces, "dice"), layouts.join(faces, "cross"))


def test_horizon_is_py360convert_f_r_b_l_u_d():
    faces = random_faces(4)
    image = layouts.join(faces, "horizon")
    assert image.shape == (4, 24, 3)
    # F R B L are our py px ny nx as they are; U is pz and D is nz, turned
    for i, f in enumerate(("py", "px", "ny", "nx")):
        assert np.array_equal(image[:, 4 * i:4 * i + 4], faces[f]), f
    pz, nz = image[:, 16:20], image[:, 20:24]
    assert any(np.array_equal(pz, np.rot90(faces["pz"], k)) for k in range(4))
    assert any(np.array_equal(nz, np.rot90(faces["nz"], k)) for k in range(4))


@pytest.mark.parametrize("layout", ["cross", "quarters", "hstrip", "vstrip", "dice", "horizon"])
def test_join_takes_a_cube_map_and_faces_without_channels(layout):
    faces = random_faces(4, channels=(), dtype=np.float32)
    from_dict = layouts.join(faces, layout)
    from_cube = layouts.join(CubeMap({f: faces[f][..., None].repeat(3, 2) for f in g.FACES}),
                             layout)
    assert from_dict.dtype == np.float32 and from_dict.ndim == 2
    assert np.array_equal(from_cube[..., 0], from_dict)
    back = layouts.split(from_dict, layout)
    assert all(np.array_equal(back[f], faces[f]) for f in g.FACES)


def test_quarters_side_faces_sit_in_the_middle_band():
    faces = random_faces(4)
    image = layouts.join(faces, "quarters")
    assert image.shape == (8, 16, 3)
    for i, f in enumerate(("nx", "py", "px", "ny")):
        assert np.array_equal(image[2:6, 4 * i:4 * i + 4], faces[f]), f
    # pz's edge with py sits on top of py, its triangle's tip at the band's top row
    top = np.rot90(faces["pz"], 2)
    assert np.array_equal(image[2 - 1, 4 + 1:4 + 3], top[3, 1:3])
    assert np.array_equal(image[0, 4 + 1:4 + 3], top[2, 1:3])
    assert np.array_equal(image[6, 4:8], faces["nz"][0])


def test_quarters_of_odd_faces_is_refused_with_the_fix():
    with pytest.raises(TourError, match=r"a quarters image needs an even face size N, "
                                        r"but N = 5; convert with --size to an even size"):
        layouts.join(random_faces(5), "quarters")


def test_an_unknown_layout_is_named_with_the_flag_and_the_choices():
    with pytest.raises(TourError) as e:
        layouts.check_name("crosss", "--to")
    assert str(e.value) == ("unknown layout 'crosss' for --to: use one of "
                            "cross, quarters, hstrip, vstrip, dice, horizon, equirect")
    with pytest.raises(TourError) as e:
        layouts.join(random_faces(2), "strip")
    assert str(e.value) == ("unknown layout 'strip': use one of "
                            "cross, quarters, hstrip, vstrip, dice, horizon, equirect")


def test_join_equirect_gives_a_panorama_of_the_width_asked():
    faces = random_faces(8, dtype=np.float32)
    pano = layouts.join(faces, "equirect", width=64)
    assert pano.shape == (32, 64, 3)
    np.testing.assert_allclose(pano, CubeMap(faces).to_equirect(64), atol=1e-6)


def test_check_shape_gives_the_face_size_of_each_layout():
    assert layouts.check_shape("cross", 4, 3) == 1          # N = 1 is a cube too
    assert layouts.check_shape("hstrip", 6, 1) == 1
    assert layouts.check_shape("equirect", 64, 32) == 16
    assert layouts.check_shape("quarters", 16, 8) == 4


def test_check_shape_refuses_odd_panoramas_and_odd_quarters_with_the_fix():
    with pytest.raises(TourError) as e:
        layouts.check_shape("equirect", 5, 2)
    assert str(e.value) == ("a equirect image is 2H×H, but this one is 5×2; pick the layout "
                            "that matches (--from / layout:) or fix the image")
    with pytest.raises(TourError) as e:
        layouts.check_shape("quarters", 20, 10)
    assert str(e.value) == ("a quarters image needs an even face size N, but N = 5; "
                            "resize the faces to an even size")


def test_detect_names_every_shape_it_knows():
    with pytest.raises(TourError) as e:
        layouts.detect(5, 5)
    assert str(e.value) == (
        "a 5×5 image is no layout tour knows (cross 4N×3N, quarters 4N×2N, hstrip 6N×N, "
        "vstrip N×6N, dice 4N×3N, horizon 6N×N, equirect 2H×H); give six face files "
        "instead, or crop the image to one of these shapes")


def test_faces_that_share_no_edge_are_named():
    with pytest.raises(ValueError) as e:
        layouts.edge_side("px", "nx")
    assert str(e.value) == "px and nx share no edge"


def test_quarters_are_told_by_one_pixel_inside_the_bottom_triangles():
    image = np.zeros((16, 32, 3), np.uint8)
    image[12, 0] = 255        # nz's triangle under nx: its widest row, at the corner
    assert layouts.detect(32, 16, image) == "quarters"
    image[12, 0] = 0
    image[15, 0] = 255        # outside every triangle: a panorama
    assert layouts.detect(32, 16, image) == "equirect"
