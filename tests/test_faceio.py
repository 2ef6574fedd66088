"""Cube maps on disk in every source form, naming, convention and layout."""

import numpy as np
import pytest

from directions import angle, direction_cube
from tour import CubeMap, TourError, conventions, images
from tour import geometry as g
from tour.faceio import load_cube, save_cube


def random_cube(n=8, seed=0):
    rng = np.random.default_rng(seed)
    return CubeMap({f: rng.integers(1, 256, (n, n, 3), dtype=np.uint8) for f in g.FACES})


def same(a, b):
    return all(np.array_equal(a.faces[f], b.faces[f]) for f in g.FACES)


def test_folder_pattern_and_list_round_trip(tmp_path):
    cube = random_cube()
    written = save_cube(cube, tmp_path / "faces")
    assert sorted(p.name for p in written) == sorted(f"{f}.png" for f in g.FACES)
    assert same(load_cube(tmp_path / "faces"), cube)
    save_cube(cube, str(tmp_path / "hall_{face}.png"))
    assert same(load_cube(str(tmp_path / "hall_{face}.png")), cube)
    assert same(load_cube([tmp_path / "faces" / f"{f}.png" for f in g.FACES]), cube)


@pytest.mark.parametrize("name,layout", [("c.cross.png", "cross"), ("q.quarters.png", "quarters"),
                                         ("s.hstrip.png", "hstrip"), ("v.vstrip.png", "vstrip"),
                                         ("d.dice.png", "dice"), ("h.horizon.png", "horizon")])
def test_single_image_layouts_from_the_file_name(tmp_path, name, layout):
    cube = random_cube()
    (path,) = save_cube(cube, tmp_path / name)
    forced = load_cube(path, layout=layout)
    assert same(forced, cube)


def test_a_plain_single_file_is_an_equirect(tmp_path):
    (path,) = save_cube(direction_cube(16), tmp_path / "pano.exr")
    assert images.image_size(path) == (64, 32)
    back = load_cube(path)  # 2:1, detected as equirect
    err = max(angle(back.faces[f], g.face_directions(f, 16)).max() for f in g.FACES)
    assert err / (np.pi / 2 / 16) < 0.3


@pytest.mark.parametrize("name", ["pannellum", "irrlicht", "threejs", "opengl", "vtk", "py360convert"])
def test_six_files_in_another_convention_load_as_ours(tmp_path, name):
    cube = random_cube()
    save_cube(cube, tmp_path / "x", convention=name)
    back = load_cube(tmp_path / "x", convention=name)
    assert same(back, cube)
    # Without saying so they are read as ours, which is wrong.
    assert not same(load_cube(tmp_path / "x"), cube)


def test_word_names_default_to_pannellums_orientation(tmp_path):
    cube = random_cube()
    theirs = conventions.get("pannellum").from_ours(cube.faces)
    for key, word in zip(("front", "right", "back", "left", "up", "down"),
                         ("front", "right", "back", "left", "top", "bottom")):
        images.write_image(tmp_path / f"room_{word}.png", np.ascontiguousarray(theirs[key]))
    assert same(load_cube(tmp_path), cube)


def test_hdr_faces_load_as_float32(tmp_path):
    cube = direction_cube(8)
    save_cube(CubeMap({f: np.abs(a) for f, a in cube.faces.items()}), str(tmp_path / "{face}.hdr"))
    back = load_cube(str(tmp_path / "{face}.hdr"))
    assert back.hdr and back.size == 8
    for f in g.FACES:
        # float32, linear, the values written (RGBE keeps 8 bits of mantissa)
        assert back.faces[f].dtype == np.float32, f
        assert np.allclose(back.faces[f], np.abs(cube.faces[f]), rtol=0.01, atol=0.005), f


def test_mismatched_face_sizes(tmp_path):
    save_cube(random_cube(8), tmp_path)
    images.write_image(tmp_path / "pz.png", np.zeros((16, 16, 3), np.uint8))
    with pytest.raises(TourError, match="differ in size"):
        load_cube(tmp_path)


def test_a_non_square_face(tmp_path):
    save_cube(random_cube(8), tmp_path)
    images.write_image(tmp_path / "px.png", np.zeros((8, 9, 3), np.uint8))
    with pytest.raises(TourError, match="not square"):
        load_cube(tmp_path)


def test_a_missing_face_file_in_a_pattern(tmp_path):
    save_cube(random_cube(8), str(tmp_path / "{face}.png"))
    (tmp_path / "ny.png").unlink()
    with pytest.raises(TourError, match="ny.png"):
        load_cube(str(tmp_path / "{face}.png"))


def test_a_layout_image_of_the_wrong_shape(tmp_path):
    images.write_image(tmp_path / "odd.png", np.zeros((30, 50, 3), np.uint8))
    with pytest.raises(TourError, match="odd.png"):
        load_cube(tmp_path / "odd.png")
    with pytest.raises(TourError, match="4N×3N"):
        load_cube(tmp_path / "odd.png", layout="cross")


def test_a_failed_six_file_write_leaves_nothing(tmp_path, monkeypatch):
    calls = []
    real = images.write_image

    def fifth_fails(path, *a, **k):
        calls.append(path)
        if len(calls) == 5:
            raise TourError(f"{path}: disk full")
        return real(path, *a, **k)
    monkeypatch.setattr(images, "write_image", fifth_fails)
    with pytest.raises(TourError, match="disk full"):
        save_cube(random_cube(), tmp_path / "out")
    assert not (tmp_path / "out").exists()


def test_a_layout_for_a_folder_is_refused(tmp_path):
    with pytest.raises(TourError, match="one image"):
        save_cube(random_cube(), tmp_path / "out", layout="cross")


def test_six_files_named_as_faces_are_read_by_name_in_any_order(tmp_path):
    """`tour convert hall/*.png` lists nx ny nz px py pz: each file is the face
    its name says, not the face of its place in the list."""
    cube = random_cube()
    save_cube(cube, tmp_path / "faces")
    listed = sorted((tmp_path / "faces").iterdir())
    assert [p.stem for p in listed] != list(g.FACES)
    assert same(load_cube(listed), cube)
    shuffled = [tmp_path / "faces" / f"{f}.png" for f in ("nz", "px", "nx", "py", "ny", "pz")]
    assert same(load_cube(shuffled), cube)


def test_six_files_without_face_names_go_by_their_order(tmp_path):
    cube = random_cube()
    paths = []
    for i, f in enumerate(g.FACES):
        paths.append(tmp_path / f"shot{i + 10}.png")
        images.write_image(paths[-1], cube.faces[f])
    assert same(load_cube(paths), cube)


@pytest.mark.parametrize("layout", ["cross", "dice", "quarters", "hstrip"])
def test_an_8_bit_layout_of_hdr_faces_is_the_tone_mapped_layout(tmp_path, layout):
    """The faces are tone-mapped before they are laid out (the empty cells
    cost nothing): the same image as tone-mapping the whole layout."""
    from tour import layouts

    cube = direction_cube(16)
    faces = {f: a * np.float32(3) for f, a in cube.faces.items()}
    save_cube(CubeMap(faces), tmp_path / "out.png", layout=layout, exposure=1.5)
    expected = images.tone_map(layouts.join(faces, layout), 1.5)
    np.testing.assert_array_equal(images.read_image(tmp_path / "out.png"), expected)


@pytest.mark.parametrize("convention", ["psv", "pannellum", "krpano", "marzipano"])
def test_files_named_by_their_conventions_own_keys_are_those_faces(tmp_path, convention):
    # PSV's keys left front right back top bottom also fit the `front`
    # naming (Pannellum's order): the convention given names its own keys,
    # so each file is the face its name says, as a list, in any order, and as a folder.
    from tours import direction_room

    room = direction_room(16)
    c = conventions.get(convention)
    for key, a in c.from_ours(room.faces).items():
        images.write_image(tmp_path / f"{key}.png", a)
    listed = [tmp_path / f"{key}.png" for key in c.keys]
    for paths in (listed, listed[::-1], tmp_path):
        got = load_cube(paths, convention=convention)
        assert same(got, room), (convention, paths)
