"""Seam diagnosis on photograph-like cubes: every face turned or mirrored and
every pair swapped is named with its fix; correct and plain cubes pass."""

import io
import itertools

import numpy as np
import pytest
from PIL import Image

from scenes import photo_cube
from tour import geometry as g
from tour import seams
from tour.cubemap import CubeMap

N = 64
CUBE = photo_cube(N)

# (np.rot90 k applied to the true face, how it then looks, the fix)
TURNS = [(-1, "rotated by 90° clockwise", "rotate {} 90° counter-clockwise"),
         (2, "rotated by 180°", "rotate {} 180°"),
         (1, "rotated by 90° counter-clockwise", "rotate {} 90° clockwise")]


def test_edges_pair_every_face_side_once():
    assert len(seams.EDGES) == 12
    sides = [(e.a, e.side_a) for e in seams.EDGES] + [(e.b, e.side_b) for e in seams.EDGES]
    assert sorted(sides) == sorted((f, s) for f in g.FACES for s in seams.SIDES)


def test_edges_meet_in_world_terms():
    # The last pixel centre of one face and the first of the next lie either
    # side of the same edge: their directions are about a pixel apart.
    n = 16
    for e in seams.EDGES:
        a = seams.lines(g.face_directions(e.a, n), e.side_a, 1)[0]
        b = seams.lines(g.face_directions(e.b, n), e.side_b, 1)[0]
        a = a / np.linalg.norm(a, axis=-1, keepdims=True)
        b = b / np.linalg.norm(b, axis=-1, keepdims=True)
        b = b[::-1] if e.reverse else b
        assert np.degrees(np.arccos(np.clip((a * b).sum(-1), -1, 1))).max() < 2 * 90 / n


def test_correct_cube_has_no_problem():
    assert seams.diagnose(CUBE) == []
    assert not seams.score(CUBE.faces).disagreeing()


@pytest.mark.parametrize("face", g.FACES)
@pytest.mark.parametrize("k, looks, fix", TURNS)
def test_turned_face_is_named(face, k, looks, fix):
    faces = dict(CUBE.faces, **{face: np.ascontiguousarray(np.rot90(CUBE.faces[face], k))})
    assert seams.diagnose(faces) == [f"face {face} looks {looks}: {fix.format('face ' + face)}"]


@pytest.mark.parametrize("face", g.FACES)
@pytest.mark.parametrize("axis, looks", [(1, "left-right"), (0, "top-bottom")])
def test_mirrored_face_is_named(face, axis, looks):
    faces = dict(CUBE.faces, **{face: np.ascontiguousarray(np.flip(CUBE.faces[face], axis))})
    assert seams.diagnose(faces) == [
        f"face {face} looks mirrored {looks}: mirror face {face} {looks}"]


@pytest.mark.parametrize("a, b", list(itertools.combinations(g.FACES, 2)))
def test_swapped_faces_are_named(a, b):
    faces = dict(CUBE.faces, **{a: CUBE.faces[b], b: CUBE.faces[a]})
    assert seams.diagnose(faces) == [
        f"face {a} and face {b} look swapped: exchange face {a} and face {b}"]


def test_two_problems_are_both_named():
    faces = dict(CUBE.faces, pz=np.rot90(CUBE.faces["pz"], 2), nx=CUBE.faces["nx"][::-1])
    assert sorted(seams.diagnose(faces)) == [
        "face nx looks mirrored top-bottom: mirror face nx top-bottom",
        "face pz looks rotated by 180°: rotate face pz 180°"]


def test_uniform_faces_are_reported_as_unchecked_not_as_correct():
    plain = {f: np.full((N, N, 3), 128, np.uint8) for f in g.FACES}
    assert seams.diagnose(plain) == ["the faces are uniform: their seams cannot be checked"]
    # Each face plain but of its own colour (a cubic room seen from its
    # centre): nothing to compare, so nothing is called correct either.
    walls = {f: np.full((N, N, 3), 30 * i + 40, np.uint8) for i, f in enumerate(g.FACES)}
    assert seams.diagnose(walls) == ["the faces are uniform: their seams cannot be checked"]
    # One black ground face: the other seams are judged, its own are not.
    ground = dict(CUBE.faces, nz=np.zeros_like(CUBE.faces["nz"]))
    assert seams.diagnose(ground) == ["face nz is uniform: its seams cannot be checked"]
    ground["pz"] = np.rot90(ground["pz"], 2)
    assert seams.diagnose(ground) == ["face pz looks rotated by 180°: rotate face pz 180°",
                                      "face nz is uniform: its seams cannot be checked"]


def test_disagreeing_seams_no_single_change_explains_are_listed():
    # Two faces exchanged and one of them turned too: two changes at once
    # with a limit of one; whatever is left is named, never called clean.
    faces = dict(CUBE.faces, px=np.rot90(CUBE.faces["py"], 1), py=CUBE.faces["px"])
    found = seams.problems(faces, limit=0)
    assert [p.kind for p in found] == ["disagree"]
    assert found[0].message.startswith("the seams between face px and face ny, ")
    assert "disagree, and no single turn, mirror or exchange" in found[0].message


def test_jpeg_photographs_and_hdr():
    def jpeg(a):
        buf = io.BytesIO()
        Image.fromarray(a).save(buf, "JPEG", quality=80)
        return np.asarray(Image.open(buf))

    cube = photo_cube(128, seed=3)
    faces = {f: jpeg(a) for f, a in cube.faces.items()}
    assert seams.diagnose(faces) == []
    faces["py"] = np.rot90(faces["py"], -1)
    assert seams.diagnose(faces) == ["face py looks rotated by 90° clockwise: "
                                     "rotate face py 90° counter-clockwise"]
    hdr = {f: (a.astype(np.float32) / 255) ** 2.2 * 40 for f, a in cube.faces.items()}
    hdr["nz"] = hdr["nz"][:, ::-1]
    assert seams.diagnose(CubeMap(hdr)) == ["face nz looks mirrored left-right: "
                                            "mirror face nz left-right"]


@pytest.mark.parametrize("n, face, change, looks", [
    (16, "ny", "fliplr", "mirrored left-right"),
    (24, "nz", "rot180", "rotated by 180°"),
    (32, "nz", "flipud", "mirrored top-bottom")])
def test_a_faint_face_turned_on_a_small_cube_is_named_though_every_edge_agrees(
        n, face, change, looks):
    # The floor straight down and the view back, at 16-32 px, carry so little
    # detail that the changed face's edges stay under the agreement limit;
    # the true arrangement still meets better, and every change of a correct
    # cube meets worse.
    cube = photo_cube(n).faces
    assert seams.problems(cube) == []
    faces = dict(cube, **{face: np.ascontiguousarray(seams.TRANSFORMS[change](cube[face]))})
    assert not seams.score(faces).disagreeing()
    found = seams.problems(faces)
    assert [p.message.split(":")[0] for p in found] == [f"face {face} looks {looks}"]
    fixed = found[0].apply({f"face {f}": a for f, a in faces.items()})
    assert seams.problems({f: fixed[f"face {f}"] for f in g.FACES}) == []


@pytest.mark.parametrize("n", [16, 24, 32])
def test_no_single_mistake_on_a_small_cube_is_called_clean(n):
    cube = photo_cube(n).faces
    for f in g.FACES:
        for t, change in seams.TRANSFORMS.items():
            if t != "identity":
                faces = dict(cube, **{f: np.ascontiguousarray(change(cube[f]))})
                assert seams.problems(faces), f"{t} {f}"
    for a, b in itertools.combinations(g.FACES, 2):
        assert seams.problems(dict(cube, **{a: cube[b], b: cube[a]})), f"exchange {a} {b}"
