"""The vtk back-end: faces in canonical orientation (markers), faces that
reproject to what a direct camera sees (fidelity), and y-up models."""

import numpy as np
import pytest

from scene_models import (EYE, assert_faces_match_direct_views, fidelity_room, marker_errors,
                          marker_scene)
from tour import geometry as g
from tour.renderers.base import open_renderer


@pytest.mark.parametrize("up", ["z", "y"])
def test_markers_land_where_the_conventions_say(tmp_path, up):
    r = open_renderer(marker_scene(tmp_path / "markers.vtp", up), up=up)
    n = 128
    faces = {f: r.face(EYE, f, n) for f in g.FACES}
    errors = marker_errors(faces, n)
    assert all(e <= 1.0 for _, e in errors), errors


def test_direct_views_match_the_reprojected_faces(tmp_path):
    r = open_renderer(fidelity_room(tmp_path / "room.vtp"), options=["ssaa=3"])
    assert_faces_match_direct_views(r, face_size=512, view_size=256, bound=35)


def test_flush_parts_do_not_z_fight(tmp_path):
    # battens flush with a sloping slab's underside: each batten must show as
    # one solid band (no slab stripes through it), the slab around it clean
    from scene_models import BATTEN_RGB, BATTENS, ROOF_RGB, flush_roof

    r = open_renderer(flush_roof(tmp_path / "roof.obj"), options=["ssaa=1"])
    n = 256
    eye = np.array([0.0, 0.0, 1.0])
    image = r.face(eye, "pz", n).astype(float)
    # pz: image right is -x, image up is +y; a pixel's ray meets the slab at
    # the height of its y, so find each pixel's (x, y) on the slab
    d = g.face_directions("pz", n)
    t = (2.5 - eye[2]) / (d[..., 2] - 0.5 * d[..., 1])
    x, y = eye[0] + t * d[..., 0], eye[1] + t * d[..., 1]
    batten = np.zeros((n, n), bool)
    for c in BATTENS:
        batten |= (np.abs(x - c) < 0.15 - 0.03) & (y > -3.6) & (y < 3.8)
    roof = (np.min([np.abs(x - c) for c in BATTENS], axis=0) > 0.15 + 0.03)
    blue = image[..., 2] > image[..., 0]
    assert batten.sum() > 2000 and roof.sum() > 20000
    assert blue[batten].mean() > 0.995, \
        f"slab shows through the battens: {1 - blue[batten].mean():.1%}"
    assert (~blue[roof]).mean() > 0.995, f"battens show through the slab: {blue[roof].mean():.1%}"
    assert ROOF_RGB[0] > ROOF_RGB[2] and BATTEN_RGB[2] > BATTEN_RGB[0]


@pytest.mark.parametrize("before", ["px", "a narrow view", "a 2:1 view"])
def test_a_good_face_does_not_depend_on_what_was_rendered_before(tmp_path, before):
    # VTK keeps its shadow maps until a light or prop changes, and they were
    # baked from the view of the time (its culling, its aspect ratio): ny
    # after px was 24 dB from ny alone, after a 2:1 view 17 dB
    from quality_scenes import EYE as ROOM_EYE
    from quality_scenes import quality_room
    from scene_models import psnr

    room = quality_room(tmp_path)
    first = open_renderer(room, preset="good")
    alone = first.face(ROOM_EYE, "ny", 128)
    first.close()
    later = open_renderer(room, preset="good")
    if before == "px":
        later.face(ROOM_EYE, "px", 128)
    elif before == "a narrow view":
        later.view(ROOM_EYE, (0.3, 0.9, -0.3), (0, 0, 1), 20.0, (8, 8))
    else:
        later.view(ROOM_EYE, (0.0, -0.95, -0.3), (0, 0, 1), 60.0, (120, 60))
    after = later.face(ROOM_EYE, "ny", 128)
    later.close()
    assert psnr(alone, after) >= 50, psnr(alone, after)


def test_a_narrow_view_sees_the_shadows_of_the_wide_one(tmp_path):
    # the middle 64x64 pixels of a 256x256 view at 90 degrees are a 64x64
    # view at 2 atan(1/4): the same rays, so the same pixels, the sun patch's
    # shadow edges too (with the camera's culling, the shadow map depended
    # on what the view saw: 55 dB)
    from quality_scenes import EYE as ROOM_EYE
    from quality_scenes import SUNLIT_FLOOR, quality_room
    from scene_models import psnr

    r = open_renderer(quality_room(tmp_path), preset="good")
    forward = np.subtract((*SUNLIT_FLOOR, 0.0), ROOM_EYE)
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, (0, 0, 1))
    up = np.cross(right / np.linalg.norm(right), forward)
    wide = r.view(ROOM_EYE, forward, up, 90.0, (256, 256))[96:160, 96:160]
    narrow = r.view(ROOM_EYE, forward, up, np.degrees(2 * np.arctan(0.25)), (64, 64))
    r.close()
    assert psnr(wide, narrow) >= 70, psnr(wide, narrow)
