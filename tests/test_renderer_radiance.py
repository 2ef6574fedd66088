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


def test_a_model_is_converted_with_its_materials_under_a_sky(tmp_path):
    from quality_scenes import EYE as ROOM_EYE
    from quality_scenes import OPEN_FLOOR, quality_room
    from tour.renderers.radiance_model import materials

    assert "void glass Glas 0 0 3" in materials(_mtl(tmp_path, "Glas", "0.06 0.07 0.07", 0.12))
    r = open_renderer(quality_room(tmp_path), "radiance", options=["-ab", "1"])
    floor = np.subtract((*OPEN_FLOOR, 0.0), ROOM_EYE)
    up = np.cross(np.cross(floor, (0, 0, 1)), floor)
    rgb = r.view(ROOM_EYE, floor / np.linalg.norm(floor), up / np.linalg.norm(up), 2.0, (4, 4))
    red, _, blue = rgb.reshape(-1, 3).mean(axis=0)
    assert 0.005 < red and blue < 0.8 * red  # the oak floor of the MTL, lit by the sky
    r.close()


def _mtl(folder, name, kd, d):
    path = folder / "glass.mtl"
    path.write_text(f"newmtl {name}\nKd {kd}\nd {d}\n")
    return path
