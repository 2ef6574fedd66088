"""Real sky boxes made for each engine whose convention we name (64-px
copies under assets/engines, licences beside them): read in that engine's
convention every seam agrees; every single mistake a user can make with the
files (one turned or mirrored, two exchanged) is reported, never called
clean, and doing exactly what the report says makes validate clean."""

import itertools
import shutil
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from cli_runs import tour_cli as cli
from tour import faceio, seams
from tour.validate import seam_problems

ASSETS = Path(__file__).parent / "assets" / "engines"

#: folder, the convention its engine uses, the naming its files have.
CASES = {
    "cube2/philo": "cube2",
    "cube2/cybersky": "cube2",
    "cube2/skysf": "cube2",
    "irrlicht/irrlicht2": "irrlicht",
    "cesium/tycho2t3_80": "cesium",
    # Pannellum's own example cube, its files in its cubeMap order.
    "pannellum/jordanpond": "pannellum",
    # three.js's example sky boxes, loaded by CubeTextureLoader px nx … nz.
    "threejs/SwedishRoyalCastle": "threejs",
    "threejs/Park3Med": "threejs",
    # Qt's Boxes example sky box (Debian's qtbase5-examples), uploaded posx … negz
    # by its GLTextureCube to GL_TEXTURE_CUBE_MAP_POSITIVE_X + i unflipped.
    "opengl/qtboxes": "opengl",
    # Bill Lorensen's VTKExamples sky box, read by its PBR_Skybox.py read_cubemap
    # (posx … negz into vtkTexture inputs 0-5, each flipped in y) for vtkSkybox.
    "vtk/lorensen": "vtk",
    # vtk.js's own test sky box (npm vtk.js 6.2.5 Data/skybox/mountains), its
    # arrays as createCubeFromRaw uploads them to TEXTURE_CUBE_MAP_POSITIVE_X + i.
    "vtk/mountains": "vtk",
    # py360convert's own e2c example output (its README's), split by its cube_dice2h.
    "py360convert/example_e2c": "py360convert",
    # Castle Game Engine's demo-model sky boxes, the frontUrl … bottomUrl of
    # VRML97 Background nodes in its .wrl worlds (see vrml/README.txt).
    "vrml/sky_lake": "vrml",
    "vrml/sunset": "vrml",  # its mistakes: see test_sunsets_mistakes_...
    # Photo Sphere Viewer's own example cube, its files named after the faces
    # its examples/cubemap.html hands them to (left: px.jpg, front: nz.jpg …).
    "psv/mercantour": "psv",
}

MISTAKES = ([(f"{k} turn", lambda a, k=k: np.rot90(a, k)) for k in (1, 2, 3)]
            + [("mirror lr", lambda a: a[:, ::-1]), ("mirror tb", lambda a: a[::-1])])


def sources(folder: str, convention: str | None) -> faceio.Sources:
    if folder.startswith("py360convert/"):
        # Its faces F R B L U D match no naming: six files, in its order.
        return faceio.load_sources([ASSETS / folder / f"{k}.png" for k in "FRBLUD"],
                                   convention=convention)
    return faceio.load_sources(ASSETS / folder, convention=convention)


def by_label(s: faceio.Sources) -> dict:
    return {s.labels[k]: a for k, a in s.faces.items()}


def clean(s: faceio.Sources) -> bool:
    """What validate calls clean: no problem but uniform faces noted."""
    return all(p.kind == "unchecked" for p in seam_problems(s))


def with_files(s: faceio.Sources, files: dict, convention=None) -> faceio.Sources:
    keys = {label: k for k, label in s.labels.items()}
    return faceio.Sources({keys[label]: np.ascontiguousarray(a) for label, a in files.items()},
                          s.labels, convention or s.convention, s.paths)


@pytest.mark.parametrize("folder", list(CASES))
def test_real_sky_box_meets_on_every_edge_in_its_engines_convention(folder):
    s = sources(folder, CASES[folder])
    assert not seams.score(s.cube().faces).disagreeing()
    assert clean(s)


@pytest.mark.parametrize("folder", [f for f in CASES if f != "vrml/sunset"])
def test_every_single_mistake_is_reported_and_its_fix_makes_it_clean(folder):
    assert every_single_mistake_is_reported_and_fixed(sources(folder, CASES[folder])) == []


def test_sunsets_mistakes_are_reported_and_the_one_no_seam_can_see_is_named():
    # Castle's sunset has a nearly black ground (mean 4, sigma 3 grey levels)
    # almost symmetric top to bottom: mirrored so, it differs by 1.1 grey
    # levels on average and every seam still agrees, mirrored or not. It is
    # named as a face its seams cannot check, with that mirror; every other
    # mistake on it is reported and fixed.
    s = sources("vrml/sunset", "vrml")
    assert every_single_mistake_is_reported_and_fixed(s) == ["mirror tb sunset_bottom.png"]
    note = [p for p in seam_problems(s) if p.files == ("sunset_bottom.png",)]
    assert [(p.kind, p.transform) for p in note] == [("unchecked", "flipud")]


def every_single_mistake_is_reported_and_fixed(s: faceio.Sources) -> list[str]:
    """Each face of ``s`` turned or mirrored, each pair exchanged: none is
    called clean, and the printed fix makes at least 95 % of them clean.
    Returns the mistakes named only as a face whose seams cannot show it
    (an "unchecked" note on the changed file, with a change it cannot see)."""
    folder = s.paths[0].parent.name
    files = by_label(s)
    # Turning a uniform face (philo's black ground) changes no pixel: no mistake.
    mistakes = [(f"{name} {label}", {**files, label: change(files[label])})
                for label in files for name, change in MISTAKES
                if not np.array_equal(change(files[label]), files[label])]
    mistakes += [(f"exchange {a} {b}", {**files, a: files[b], b: files[a]})
                 for a, b in itertools.combinations(files, 2)]
    fixed, unexplained, blind = 0, [], []
    for what, wrong in mistakes:
        found = seam_problems(with_files(s, wrong))
        changed = {label for label in files if wrong[label] is not files[label]}
        if not [p for p in found if p.kind != "unchecked"]:  # philo's black ground
            assert [p for p in found if p.transform and set(p.files) <= changed], \
                f"{folder}: {what} was called clean"
            blind.append(what)
            continue
        found = [p for p in found if p.kind != "unchecked"]
        assert f"convention: {s.convention}'" not in found[0].message, ("in force", found[0])
        if found[0].kind == "convention":
            after = with_files(s, wrong, convention=found[0].files[0])
        elif found[0].kind in ("turn", "exchange"):
            after = with_files(s, found[0].apply(wrong))
        else:
            unexplained.append(what)
            continue
        if clean(after):
            fixed += 1
        else:
            unexplained.append(what)
    assert len(mistakes) >= 40
    assert fixed >= 0.95 * len(mistakes), unexplained
    return blind


@pytest.mark.parametrize("folder", ["threejs/SwedishRoyalCastle", "opengl/qtboxes",
                                    "vtk/lorensen", "vtk/mountains"])
def test_opengl_vtk_and_three_js_files_are_alike_to_the_seams(folder):
    # All three upload the files unchanged into OpenGL's six slots and differ
    # only by a turn or mirror of the whole world, which no seam can see:
    # each one's files are continuous in all three, and only a world-
    # orientation check (not this one) tells them apart. Ours is not alike.
    for name in ("opengl", "vtk", "threejs"):
        assert not seams.score(sources(folder, name).cube().faces).disagreeing()
    assert seams.score(sources(folder, "ours").cube().faces).disagreeing()


def test_files_read_in_another_engines_convention_are_told_their_own():
    # Cube 2 files carry Irrlicht's names (ft bk lf rt up dn) and are read as
    # Irrlicht's by default; the two differ by exactly lf and rt exchanged.
    found = [p.message for p in seam_problems(sources("cube2/philo", None))]
    assert found == [
        "sky3_rt.png and sky3_lf.png look swapped: exchange sky3_rt.png and sky3_lf.png "
        "(or, if the files were made for cube2, add 'convention: cube2' to the node)",
        "sky3_dn.png is uniform: its seams cannot be checked"]
    # Cesium's px mx … names are read as Cesium's by default: clean.
    assert clean(sources("cesium/tycho2t3_80", None))
    # The convention given wins over the names' default; no single change
    # explains the seams then, and the convention that does is named.
    found = seam_problems(sources("cesium/tycho2t3_80", "ours"))
    assert [p.message for p in found] == [
        "the faces look like they follow the cesium convention, not ours: "
        "add 'convention: cesium' to the node"]


TOUR = """\
name: sky
start: a
nodes:
  - id: a
    position: [0, 0]
    faces: sky/
"""


def test_validate_names_the_users_file_and_fixing_it_so_is_clean(tmp_path):
    shutil.copytree(ASSETS / "cube2" / "philo", tmp_path / "sky")
    (tmp_path / "sky" / "LICENSE.txt").unlink(missing_ok=True)
    path = tmp_path / "tour.yaml"
    path.write_text(TOUR + "    convention: cube2\n")
    r = cli("validate", path)
    # Its black ground face is noted, not failed.
    assert r.returncode == 0
    assert r.stderr.splitlines() == [f"{path}:4: node a: sky3_dn.png is uniform: "
                                     "its seams cannot be checked"]
    up = tmp_path / "sky" / "sky3_up.png"
    Image.open(up).rotate(180).save(up)
    r = cli("validate", path)
    assert r.returncode == 2
    assert r.stderr.splitlines() == [
        f"{path}:4: node a: sky3_up.png looks rotated by 180°: rotate sky3_up.png 180°",
        f"{path}:4: node a: sky3_dn.png is uniform: its seams cannot be checked"]
    Image.open(up).rotate(180).save(up)  # doing exactly that
    assert cli("validate", path).returncode == 0


def test_py360convert_faces_of_a_real_sky_meet_in_its_convention():
    # py360convert is a tool, not an engine with sky boxes of its own: the
    # faces are what its e2c makes of a real sky (Cube 2's skysf) unrolled.
    import py360convert

    pano = sources("cube2/skysf", "cube2").cube().to_equirect(512)
    theirs = py360convert.e2c(pano, face_w=64, cube_format="dict")
    s = faceio.Sources({k: np.ascontiguousarray(np.clip(theirs[k], 0, 255).astype(np.uint8))
                        for k in ("F", "R", "B", "L", "U", "D")},
                       {k: f"{k}.png" for k in "FRBLUD"}, "py360convert", [Path("F.png")])
    assert not seams.score(s.cube().faces).disagreeing()
    assert clean(s)
    wrong = {**by_label(s), "U.png": np.rot90(by_label(s)["U.png"])}
    found = seam_problems(with_files(s, wrong))
    assert found[0].message.startswith("U.png looks rotated by 90° counter-clockwise: "
                                       "rotate U.png 90° clockwise")


EARTH = Path("/usr/share/assimp/models/LWO/LWO2/MappingModes/earthSpherical.jpg")


def earth_cube() -> faceio.Sources:
    """A real equirectangular image from a Debian package (assimp's test
    models: the Earth for spherical mapping, BSD-3-clause), made into a cube
    by the real py360convert's e2c, read in its F R B L U D order."""
    import cv2
    import py360convert

    pano = cv2.resize(np.asarray(Image.open(EARTH).convert("RGB")), (512, 256),
                      interpolation=cv2.INTER_AREA)
    theirs = py360convert.e2c(pano, face_w=64, cube_format="dict")
    return faceio.Sources({k: np.ascontiguousarray(np.clip(theirs[k], 0, 255).astype(np.uint8))
                           for k in "FRBLUD"},
                          {k: f"{k}.png" for k in "FRBLUD"}, "py360convert",
                          [Path("earth") / f"{k}.png" for k in "FRBLUD"])


@pytest.mark.skipif(not EARTH.exists(), reason="needs Debian's assimp-testmodels")
def test_py360convert_faces_of_a_real_panorama_meet_and_every_mistake_in_them_is_reported():
    s = earth_cube()
    assert not seams.score(s.cube().faces).disagreeing()
    assert clean(s)
    assert seams.score(s.cube("ours").faces).disagreeing()
    every_single_mistake_is_reported_and_fixed(s)


def test_any_convention_reads_files_of_any_naming_in_order():
    # The issue's "a ours cube needs faces px nx py ny pz nz; missing px nx
    # py ny pz nz": six files named ft bk … (or px mx …) given another
    # convention are that convention's faces in the naming's order.
    for folder in ("irrlicht/irrlicht2", "cesium/tycho2t3_80"):
        for name in ("ours", "opengl", "pannellum", "cube2", "cesium", "irrlicht"):
            assert sources(folder, name).cube().size == 64


def test_right_left_top_bottom_front_back_files_read_continuous_by_default(tmp_path):
    # right left top bottom front back (LearnOpenGL's names for the slots +X
    # -X +Y -Y +Z -Z, and VTK's examples' skybox0) are the "front" naming,
    # Pannellum's faces: Pannellum uploads front right back left up down to
    # +Z +X -Z -X +Y -Y, the very slots those names mean, so an OpenGL sky
    # box (Qt's) named so meets.
    names = {"posx": "right", "negx": "left", "posy": "top", "negy": "bottom",
             "posz": "front", "negz": "back"}
    for slot, name in names.items():
        shutil.copy(ASSETS / "opengl" / "qtboxes" / f"cubemap_{slot}.png", tmp_path / f"{name}.png")
    s = faceio.load_sources(tmp_path)
    assert s.convention == "pannellum"
    assert clean(s)


@pytest.mark.parametrize("folder", ["vrml/sky_lake", "vrml/sunset"])
def test_vrml_background_files_read_continuous_by_their_own_names(folder):
    # front back left right top bottom (the Background fields' names) are
    # the "front" naming, Pannellum's faces, which land on ours face for face
    # as VRML97's do: the files meet with no convention given.
    s = sources(folder, None)
    assert s.convention == "pannellum"
    assert clean(s)
    assert not clean(sources(folder, "ours"))


def test_photo_sphere_viewer_files_read_by_their_names_are_reported_never_clean():
    # PSV's left … bottom names are the "front" naming too, read as
    # Pannellum's, whose top and bottom are PSV's turned half a turn: both
    # are reported, and doing what the report says makes them meet.
    s = sources("psv/mercantour", None)
    assert s.convention == "pannellum"
    found = seam_problems(s)
    assert [(p.kind, p.files[0]) for p in found] == [("turn", "top.png"), ("turn", "bottom.png")]
    assert clean(with_files(s, found[1].apply(found[0].apply(by_label(s)))))
    assert clean(sources("psv/mercantour", "psv"))
