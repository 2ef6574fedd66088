"""The renderers' view options measured exactly, on tiny real renders (VTK,
POV-Ray, rpict) of asymmetric scenes: supersampling is the area average of
the k-times larger render, the SSAO guard band is the centre of the widened
render, a non-square view is a band of the face, any forward length and up
tilt give the same camera, and rpict's failures are one line naming the file."""

import math

import numpy as np
import pytest
from vtkmodules.vtkRenderingCore import vtkMapper

from scene_models import EYE, fidelity_pov, fidelity_rad
from tour import TourError
from tour import geometry as g
from tour.renderers.base import open_renderer
from tour.renderers.radiance import _rpict_error

#: a room of zero-thickness walls (x -3..3, y -3..3, z 0..3; its inner corners
#: are its bounding box's corners) with two boxes in it, no symmetry
ROOM = [((-3, 3), (-3, 3), (0, 3))]
BOXES = [((0.6, 1.4), (1.5, 2.9), (0.0, 1.1)), ((-1.5, -0.9), (2.0, 2.6), (0.0, 2.2))]
ROOM_EYE = np.array([0.2, -0.5, 1.4])
#: the vertical aperture of a view half as tall as a 90° face with the same pixels
BAND_FOV = math.degrees(2 * math.atan(0.5))
RAD_OPTIONS = ["-ab", "0", "-av", ".1", ".1", ".1"]


def _box_obj(path, boxes=ROOM + BOXES) -> str:
    """``boxes`` ((x0, x1), (y0, y1), (z0, z1)) as an OBJ: the first wound inward (a room),
    the others outward."""
    corners = [(0, 2, 4), (1, 2, 4), (1, 3, 4), (0, 3, 4), (0, 2, 5), (1, 2, 5), (1, 3, 5), (0, 3, 5)]
    quads = [(1, 4, 3, 2), (5, 6, 7, 8), (1, 2, 6, 5), (2, 3, 7, 6), (3, 4, 8, 7), (4, 1, 5, 8)]
    lines, base = [], 1
    for k, box in enumerate(boxes):
        b = [v for pair in box for v in pair]
        lines += ["v %g %g %g" % (b[c[0]], b[c[1]], b[c[2]]) for c in corners]
        for q in quads:
            q = q[::-1] if k == 0 else q
            lines.append("f " + " ".join(str(base + i - 1) for i in q))
        base += 8
    path.write_text("\n".join(lines) + "\n")
    return str(path)


def room(tmp_path, *options):
    return open_renderer(_box_obj(tmp_path / "room.obj"), options=list(options))


def looking(yaw, pitch, roll=0.0):
    forward, _, up = g.view_basis(yaw, pitch, roll)
    return np.asarray(forward), np.asarray(up)


# --- VTK ---------------------------------------------------------------------

def test_vtk_supersampling_is_the_area_average_of_the_larger_render(tmp_path):
    fwd, up = looking(20, -15)
    big = room(tmp_path, "ssaa=1").view(ROOM_EYE, fwd, up, 60.0, (96, 64)).astype(float)
    four = room(tmp_path, "ssaa=4").view(ROOM_EYE, fwd, up, 60.0, (24, 16))
    assert four.shape == (16, 24, 3)
    mean = big.reshape(16, 4, 24, 4, 3).mean(axis=(1, 3))
    assert np.abs(four - mean).max() <= 0.5   # rounded to 8 bits, nothing else
    # and without supersampling an edge is not blended: only the flat faces' colours
    one = room(tmp_path, "ssaa=1").view(ROOM_EYE, fwd, up, 60.0, (24, 16))
    assert len(np.unique(one.reshape(-1, 3), axis=0)) <= 6
    assert len(np.unique(four.reshape(-1, 3), axis=0)) > 20


def test_vtk_ssao_guard_band_is_the_centre_of_the_widened_render(tmp_path):
    guard, w, h = 8, 24, 18   # h is not 2 guard, so that row guard - h from the end is not guard + h
    fwd, up = looking(20, -15)
    banded = room(tmp_path, "ssaa=1", "ssao=1", f"guard={guard}").view(ROOM_EYE, fwd, up, 60.0, (w, h))
    wide = math.degrees(2 * math.atan(math.tan(math.radians(30)) * (h + 2 * guard) / h))
    bare = room(tmp_path, "ssaa=1", "ssao=1", "guard=0")
    centre = bare.view(ROOM_EYE, fwd, up, wide, (w + 2 * guard, h + 2 * guard))
    assert banded.shape == (h, w, 3)
    assert np.array_equal(banded, centre[guard:guard + h, guard:guard + w])
    # the band matters: what lies just outside the frame darkens its edge pixels
    unbanded = bare.view(ROOM_EYE, fwd, up, 60.0, (w, h)).astype(int)
    assert np.abs(banded - unbanded).max() > 10
    # and without SSAO there is no band: the view is the plain render
    plain = room(tmp_path, "ssaa=1", f"guard={guard}").view(ROOM_EYE, fwd, up, 60.0, (w, h))
    assert np.array_equal(plain, room(tmp_path, "ssaa=1").view(ROOM_EYE, fwd, up, 60.0, (w, h)))
    assert np.abs(plain.astype(int) - banded).max() > 10


@pytest.mark.parametrize("walls, eye", [(ROOM + BOXES, ROOM_EYE),
                                        ([((-20, 3), (-20, 3), (0, 3))], np.array([2.0, 2.0, 1.4]))],
                         ids=["room", "hall"])
def test_vtk_far_corner_is_drawn_and_the_offset_mode_restored(tmp_path, walls, eye):
    # the room's farthest corner from the eye, dead centre, must not be clipped: the far
    # plane lies at 1.01 d + 0.1, past d whether d is 5 m (the room) or 31 m (the hall,
    # whose eye is near a corner far from the origin, so that |corner + eye| < d)
    r = open_renderer(_box_obj(tmp_path / "walls.obj", walls), options=["ssaa=1", "background=1,0,1"])
    corners = np.array([(x, y, z) for x in walls[0][0] for y in walls[0][1] for z in walls[0][2]])
    corner = corners[np.argmax(np.linalg.norm(corners - eye, axis=1))]
    fwd = corner - eye
    up = np.cross(np.cross(fwd, (0, 0, 1)), fwd)
    original = vtkMapper.GetResolveCoincidentTopology()
    vtkMapper.SetResolveCoincidentTopologyToShiftZBuffer()
    shift = vtkMapper.GetResolveCoincidentTopology()
    try:
        image = r.view(eye, fwd, up, 20.0, (9, 9))
        assert shift != original and vtkMapper.GetResolveCoincidentTopology() == shift
    finally:
        vtkMapper.SetResolveCoincidentTopology(original)
    magenta = (image[..., 0] > 200) & (image[..., 1] < 50) & (image[..., 2] > 200)
    assert not magenta.any(), f"{magenta.sum()} background pixels around the far corner"


def test_vtk_non_square_view_is_a_band_of_the_face(tmp_path):
    r = room(tmp_path, "ssaa=1")
    n = 32
    for face in ("py", "nz"):
        forward, _, up = g.frame(face)
        band = r.view(ROOM_EYE, forward, up, BAND_FOV, (n, n // 2))
        assert band.shape == (n // 2, n, 3)
        assert np.array_equal(band, r.face(ROOM_EYE, face, n)[n // 4:3 * n // 4])


def test_vtk_forward_length_and_up_tilt_do_not_move_the_camera(tmp_path):
    r = room(tmp_path, "ssaa=1")
    fwd, up = looking(140, 25, 10)
    want = r.view(ROOM_EYE, fwd, up, 60.0, (24, 16))
    assert np.array_equal(r.view(ROOM_EYE, 2.5 * fwd, 2 * up + 0.7 * fwd, 60.0, (24, 16)), want)


# --- POV-Ray -----------------------------------------------------------------

def test_povray_view_is_the_face_camera_and_ignores_forward_length_and_up_tilt(tmp_path):
    r = open_renderer(fidelity_pov(tmp_path / "room.pov"))
    n = 32
    forward, _, up = g.frame("px")
    forward, up = np.asarray(forward, float), np.asarray(up, float)
    band = r.view(EYE, forward, up, BAND_FOV, (n, n // 2)).astype(int)
    face = r.face(EYE, "px", n)[n // 4:3 * n // 4]
    # adaptive antialiasing (+A0.3) may sample a few edge pixels differently
    assert np.abs(band - face).mean() < 0.5 and np.abs(band - face).max() <= 12
    tilted = r.view(EYE, 3.0 * forward, 2.0 * up - 0.6 * forward, BAND_FOV, (n, n // 2))
    assert np.array_equal(tilted, band)


# --- Radiance ----------------------------------------------------------------

def _glow(path) -> str:
    """One glowing sphere off-centre in front of EYE (along +y), nothing else."""
    path.write_text("void glow lamp\n0\n0\n4 2 1 .5 0\n"
                    "lamp sphere ball\n0\n0\n4 %r %r %r 0.9\n" % tuple(map(float, EYE + (0.7, 4, 0.4))))
    return str(path)


def test_rpict_supersampling_is_the_area_average_of_the_larger_render(tmp_path):
    scene = fidelity_rad(tmp_path / "room.rad")
    fwd, up = looking(30, 10)
    three = open_renderer(scene, options=["ssaa=3", *RAD_OPTIONS]).view(EYE, fwd, up, 60.0, (12, 8))
    big = open_renderer(scene, options=RAD_OPTIONS).view(EYE, fwd, up, 60.0, (36, 24))
    assert three.shape == (8, 12, 3) and three.dtype == np.float32
    np.testing.assert_allclose(three, big.reshape(8, 3, 12, 3, 3).mean(axis=(1, 3)), rtol=1e-5)


def test_rpict_without_supersampling_blends_no_edge(tmp_path):
    r = open_renderer(_glow(tmp_path / "glow.rad"))
    forward, _, up = g.frame("py")
    image = r.view(EYE, forward, up, 60.0, (24, 16))
    assert image.shape == (16, 24, 3)
    values = np.unique(image.reshape(-1, 3), axis=0)
    assert len(values) == 2 and (image == 0).all(axis=-1).mean() > 0.3   # black or the lamp


def test_rpict_non_square_view_is_a_band_of_the_face(tmp_path):
    r = open_renderer(fidelity_rad(tmp_path / "room.rad"), options=RAD_OPTIONS)
    n = 24
    forward, _, up = g.frame("nx")
    band = r.view(EYE, forward, up, BAND_FOV, (n, n // 2))
    assert band.shape == (n // 2, n, 3)
    np.testing.assert_allclose(band, r.face(EYE, "nx", n)[n // 4:3 * n // 4], rtol=1e-5)
    tilted = r.view(EYE, 2.0 * np.asarray(forward), 3.0 * np.asarray(up) + 0.5 * np.asarray(forward),
                    BAND_FOV, (n, n // 2))
    np.testing.assert_allclose(tilted, band, rtol=1e-5)


def test_rpict_failure_is_one_line_with_the_file_and_the_fix(tmp_path):
    scene = _glow(tmp_path / "glow.rad")
    r = open_renderer(scene, options=["-zz"])
    with pytest.raises(TourError) as caught:
        r.face(EYE, "px", 8)
    message = str(caught.value)
    assert message == (f"{r.scene}: rpict failed: rpict: fatal - command line error at '-zz'; "
                       "check the scene and the rpict switches passed with --option")


def test_rpict_failure_with_a_byte_that_is_not_utf8_is_still_one_line(tmp_path):
    r = open_renderer(_glow(tmp_path / "glow.rad"), options=["-\udcff"])   # the byte 0xff
    with pytest.raises(TourError, match="rpict failed: rpict: fatal - command line error at '-\ufffd'; "):
        r.face(EYE, "px", 8)


def test_rpict_runs_in_the_scene_folder_where_its_cal_files_are(tmp_path):
    (tmp_path / "waves.cal").write_text("wr = .5 + .4*sin(Px);\nwg = .5;\nwb = .5 + .4*cos(Py);\n")
    (tmp_path / "cal.rad").write_text("void colorfunc waves\n4 wr wg wb waves.cal\n0\n0\n"
                                      "waves glow lamp\n0\n0\n4 1 1 1 0\n"
                                      "lamp sphere ball\n0\n0\n4 1.7 6 1.9 0.9\n")
    r = open_renderer(tmp_path / "cal.rad")
    forward, _, up = g.frame("py")
    image = r.view(EYE, forward, up, 60.0, (24, 16))
    assert len(np.unique(image.reshape(-1, 3), axis=0)) > 10   # the waves, not one colour


def test_a_converted_models_exposure_scales_its_picture_by_two_to_the_ev(tmp_path):
    """A model (OBJ through obj2rad) under the daylight sky: ``exposure`` (EV)
    multiplies the picture by 2^EV, one EV more is twice the picture."""
    box = ((EYE[0] - 1, EYE[0] + 1), (EYE[1] + 3, EYE[1] + 4), (EYE[2] - 2, EYE[2] + 0.5))
    far = ((90, 91), (90, 91), (90, 91))          # the first box is a room: far away, tiny
    model = _box_obj(tmp_path / "box.obj", [far, box])
    forward, _, up = g.frame("py")
    at = {ev: open_renderer(model, "radiance", options=[f"exposure={ev}"]).view(
        EYE, forward, up, 60.0, (16, 12)) for ev in (-4, -3)}
    assert at[-4].mean() > 0.1 and len(np.unique(at[-4])) > 20     # the box and the sky
    np.testing.assert_allclose(at[-3], 2.0 * at[-4], rtol=1e-6)


def test_rpict_error_line_is_its_last_error_line_cut_to_300_characters():
    assert _rpict_error("rpict: warning - a\nrpict: fatal - b\nrpict: 0 rays\n") == "rpict: fatal - b"
    assert _rpict_error("x: system - c\n  \nrpict: fatal - d\nrpict: 0 rays") == "rpict: fatal - d"
    assert _rpict_error("rpict: system - cannot find \"w.cal\"\nrpict: 8 rays") == 'rpict: system - cannot find "w.cal"'
    assert _rpict_error("rpict: internal - e\nrpict: warning - f\n") == "rpict: internal - e"
    assert _rpict_error("rpict: consistency - g\n0 rays\n") == "rpict: consistency - g"
    assert _rpict_error("rpict: nonfatal - h\nlast\n") == "last"
    assert _rpict_error("something odd\n  last words  \n\n") == "last words"
    assert _rpict_error("") == "no output" and _rpict_error("\n \n") == "no output"
    long = "rpict: fatal - cannot open " + "p" * 400
    assert _rpict_error(long) == long[-300:]


@pytest.mark.parametrize("options, wrote", [(["-x", "8"], "8x16"), (["ssaa=2", "-y", "5"], "48x5")])
def test_a_wrong_size_rpict_picture_is_refused(tmp_path, options, wrote):
    scene = _glow(tmp_path / "glow.rad")
    r = open_renderer(scene, options=options)
    want = "48x32" if "ssaa=2" in options else "24x16"
    forward, _, up = g.frame("py")
    with pytest.raises(TourError) as caught:
        r.view(EYE, forward, up, 60.0, (24, 16))
    assert str(caught.value) == (f"{r.scene}: rpict wrote {wrote}, not {want}; "
                                 "do not pass -x/-y/-pa through --option")
