"""The povray back-end with Debian's povray: our camera overrides the
scene's, POV-Ray's y-up left-handed world lands in our frame (markers), and
the faces reproject to what a POV-Ray camera sees directly (fidelity)."""

import shutil

import pytest

from scene_models import EYE, assert_faces_match_direct_views, fidelity_pov, marker_errors, marker_pov
from tour import geometry as g
from tour.renderers.base import open_renderer

# POV-Ray is required (Debian: povray; .ci/run installs it): no skip that would hide it.
assert shutil.which("povray"), "these tests need POV-Ray: apt-get install povray"


def test_markers_land_where_the_conventions_say(tmp_path):
    r = open_renderer(marker_pov(tmp_path / "markers.pov"))
    assert r.name == "povray"
    n = 96
    faces = {f: r.face(EYE, f, n) for f in g.FACES}
    errors = marker_errors(faces, n)
    assert all(e <= 1.0 for _, e in errors), errors


@pytest.mark.slow
def test_direct_views_match_the_reprojected_faces(tmp_path):
    r = open_renderer(fidelity_pov(tmp_path / "room.pov"))
    assert_faces_match_direct_views(r, face_size=256, view_size=128, bound=30)


def test_a_broken_scene_is_one_clear_error(tmp_path):
    bad = tmp_path / "bad.pov"
    bad.write_text("sphere { <0, 0, 0>, 1 pigment { rgb <1, 0, 0> } \n")  # unclosed
    r = open_renderer(bad)
    from tour import TourError

    with pytest.raises(TourError, match="bad.pov: POV-Ray failed"):
        r.face(EYE, "px", 16)


@pytest.mark.slow
def test_the_good_preset_adds_radiosity_and_keeps_the_faces_seamless(tmp_path):
    scene = fidelity_pov(tmp_path / "room.pov")
    draft, good = open_renderer(scene), open_renderer(scene, preset="good")
    # radiosity brings light bounced off the walls: the room is brighter
    assert good.face(EYE, "py", 64).mean() > draft.face(EYE, "py", 64).mean() + 10
    assert_faces_match_direct_views(good, face_size=128, view_size=96, bound=30)
