"""Depth faces on disk and in the tour file: single-channel EXR written and
read back exactly (inf kept), the ``depth`` key's three forms, and the tour
file written back with it."""

import math

import numpy as np
import pytest

from tour import depth, tourfile
from tour.cubemap import CubeMap
from tour.errors import TourError
from tour.geometry import FACES


def _cube(n=8):
    rng = np.random.default_rng(3)
    faces = {f: rng.uniform(0.3, 9.0, (n, n)).astype(np.float32) + i for i, f in enumerate(FACES)}
    faces["pz"][0, 1] = np.inf  # the sky through a window
    return CubeMap(faces)


def test_a_depth_cube_round_trips_bit_for_bit_inf_included(tmp_path):
    cube = _cube()
    paths = depth.save(cube, tmp_path)
    assert [p.name for p in paths] == [f"{f}.depth.exr" for f in FACES]
    back = depth.load(tmp_path)
    for f in FACES:
        assert back.faces[f].dtype == np.float32 and back.faces[f].shape == (8, 8)
        np.testing.assert_array_equal(back.faces[f], cube.faces[f])
    assert math.isinf(back.faces["pz"][0, 1])
    assert not list(tmp_path.glob("*tmp*"))


@pytest.mark.parametrize("form", ["folder", "pattern", "list"])
def test_the_depth_key_takes_the_forms_of_faces_and_is_written_back(tmp_path, form):
    cube = _cube()
    (tmp_path / "d").mkdir()
    depth.save(cube, tmp_path / "d" / "{face}.depth.exr")
    value = {"folder": "d", "pattern": "d/{face}.depth.exr",
             "list": "[" + ", ".join(f"d/{f}.depth.exr" for f in FACES) + "]"}[form]
    (tmp_path / "t.yaml").write_text(
        "name: t\nstart: a\nnodes:\n  - id: a\n    position: [0, 0]\n"
        f"    depth: {value}\n  - id: b\n    position: [1, 0]\n")
    t = tourfile.load(tmp_path / "t.yaml")
    np.testing.assert_array_equal(t.nodes["a"].load_depth().faces["ny"], cube.faces["ny"])
    assert t.nodes["b"].load_depth() is None
    tourfile.save(t, tmp_path / "u.yaml")
    again = tourfile.load(tmp_path / "u.yaml")
    assert again.nodes["a"].depth == t.nodes["a"].depth


def test_a_colour_exr_is_not_read_as_depth(tmp_path):
    from tour.images import write_image

    write_image(tmp_path / "px.depth.exr", np.ones((4, 4, 3), np.float32))
    with pytest.raises(TourError, match="channel Z"):
        depth.read_face(tmp_path / "px.depth.exr")
