"""The vtk back-end: faces in canonical orientation (markers), faces that
reproject to what a direct camera sees (fidelity), and y-up models."""

import numpy as np
import pytest

from scene_models import (EYE, FIDELITY_VIEWS, fidelity_room, marker_errors, marker_scene,
                          psnr)
from tour import CubeMap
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
    cube = CubeMap({f: r.face(EYE, f, 512) for f in g.FACES})
    for yaw, pitch, roll in FIDELITY_VIEWS:
        f, right, up = g.view_basis(yaw, pitch, roll)
        direct = r.view(EYE, f, up, 60.0, (256, 256))
        baked = cube.view(yaw=yaw, pitch=pitch, roll=roll, fov=60, size=(256, 256),
                          interpolation="bicubic")
        assert psnr(direct, baked) >= 35, (yaw, pitch, roll, psnr(direct, baked))
