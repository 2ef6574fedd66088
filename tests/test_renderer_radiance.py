"""The radiance back-end with the pyradiance wheel's rpict: make6's views
land in our frame (markers), HDR faces reproject to what an rpict view sees
directly (fidelity, compared tone-mapped as people see them)."""

import numpy as np

from scene_models import EYE, assert_faces_match_direct_views, fidelity_rad, marker_errors, marker_rad
from tour import geometry as g
from tour.images import tone_map
from tour.renderers.base import open_renderer


def test_markers_land_where_the_conventions_say(tmp_path):
    r = open_renderer(marker_rad(tmp_path / "markers.rad"))
    assert r.name == "radiance" and r.hdr
    n = 96
    faces = {f: r.face(EYE, f, n) for f in g.FACES}
    assert faces["px"].dtype == np.float32
    errors = marker_errors(faces, n)
    assert all(e <= 1.0 for _, e in errors), errors


def test_direct_views_match_the_reprojected_faces(tmp_path):
    options = ["ssaa=2", "-ab", "0", "-av", ".1", ".1", ".1"]
    r = open_renderer(fidelity_rad(tmp_path / "room.rad"), options=options)
    assert_faces_match_direct_views(r, face_size=128, view_size=64, bound=30, to_8bit=tone_map)


def test_an_octree_renders_as_the_scene_does(tmp_path):
    import subprocess

    from tour.renderers.radiance import _tool

    rad = marker_rad(tmp_path / "markers.rad")
    oct_path = tmp_path / "markers.oct"
    with open(oct_path, "wb") as f:
        subprocess.run([_tool("oconv"), rad], stdout=f, check=True)
    a = open_renderer(rad).face(EYE, "py", 32)
    b = open_renderer(oct_path).face(EYE, "py", 32)
    assert np.array_equal(a, b)
