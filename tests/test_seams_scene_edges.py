"""A real edge of the scene lying along a cube edge (a room's corner or a
wall meeting the ceiling exactly 45° from the eye, common on a baked grid) is
no broken cube: validate is clean on the demo house and on a fresh box-room
bake, while the same faces turned or exchanged are still reported."""

import shutil
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from cli_runs import ROOT, tour_cli as cli
from test_renderers_exact import _box_obj
from tour import geometry as g
from tour import seams

HOUSE = ROOT / "assets" / "house" / "nodes"


def demo_faces(node: str) -> dict:
    return {f: np.asarray(Image.open(HOUSE / node / f"{f}.jpg").convert("RGB")) for f in g.FACES}


@pytest.mark.slow
def test_validate_is_clean_on_the_demo_house():
    r = cli("validate", ROOT / "tours" / "house.yaml")
    assert (r.returncode, r.stderr) == (0, "")


@pytest.mark.parametrize("node, a, b", [("floor0-02", "nx", "py"),   # a room's corner 45° off
                                        ("floor1-13", "px", "ny"),   # a corner behind a railing
                                        ("floor0-16", "px", "pz")])  # wall meets ceiling
def test_a_scene_edge_along_a_cube_edge_is_clean_but_a_turn_or_exchange_is_not(node, a, b):
    faces = demo_faces(node)
    # the edge does disagree by the plain score: a real step lies along it
    assert [(e.a, e.b) for e in seams.score(faces).disagreeing()] == [(a, b)]
    assert seams.problems(faces) == []
    turned = dict(faces, **{a: np.ascontiguousarray(np.rot90(faces[a]))})
    assert [p.kind for p in seams.problems(turned)] in (["turn"], ["disagree"])
    assert [p.kind for p in seams.problems(turned, limit=0)] == ["disagree"]
    swapped = dict(faces, **{a: faces[b], b: faces[a]})
    assert [p.kind for p in seams.problems(swapped)] in (["exchange"], ["disagree"])
    assert [p.kind for p in seams.problems(swapped, limit=0)] == ["disagree"]


def test_a_steady_step_is_forgiven_on_at_most_two_edges_a_face_and_three_in_all():
    pairs = (("px", "ny"), ("px", "pz"), ("px", "py"), ("nx", "py"), ("ny", "nz"))
    e1, e2, e3, e4, e5 = (next(e for e in seams.EDGES if (e.a, e.b) == p) for p in pairs)
    zero = {e: 0.0 for e in seams.EDGES}
    s = seams.Seams({e: 0.5 for e in seams.EDGES}, dict(zero), dict(zero), contrast=0.5,
                    steady={**zero, e1: 0.01})
    limit = seams.AGREE_CONTRAST * 0.5   # inner steps 0
    assert 0.01 <= limit and seams.MAX_SCENE_EDGES == 3
    assert s.scene_edges([e1, e4]) == [e1, e4]
    assert s.scene_edges([e1, e2]) == [e1, e2]            # a cube corner's two edges
    assert s.scene_edges([e1, e2, e3]) == []             # px has three bad edges
    assert s.scene_edges([e1, e2, e4, e5]) == []          # more than three in all
    over = seams.Seams(s.residual, s.inner, s.local, 0.5, {**zero, e1: np.nextafter(limit, 1)})
    assert over.scene_edges([e1, e4]) == [e4]
    at = seams.Seams(s.residual, s.inner, s.local, 0.5, {**zero, e1: limit})
    assert at.scene_edges([e1, e4]) == [e1, e4]            # a step at the limit is steady
    edge = {frozenset((e.a, e.b)): e for e in seams.EDGES}
    corner = [edge[frozenset(p)] for p in (("px", "py"), ("px", "pz"), ("py", "pz"))]
    assert s.scene_edges(corner) == corner                 # three in all: a room's corner
    into_py = [edge[frozenset(p)] for p in (("px", "py"), ("nx", "py"))]
    assert [e.b for e in into_py] == ["py", "py"] and s.scene_edges(into_py) == into_py
    into_pz = [edge[frozenset(p)] for p in (("px", "pz"), ("nx", "pz"), ("py", "pz"))]
    assert [e.b for e in into_pz] == ["pz"] * 3 and s.scene_edges(into_pz) == []  # pz: three


def test_faces_under_32_px_forgive_no_scene_edge():
    import cv2

    # floor0-06's room corner, at 24 px: a steady step on its own
    faces = {f: cv2.resize(a, (24, 24), interpolation=cv2.INTER_AREA)
             for f, a in demo_faces("floor0-06").items()}
    assert seams.SCENE_EDGE_SIZE == 32
    s = seams.score(faces)
    assert s.scene_edges(s.disagreeing()) == s.disagreeing() != []
    assert [p.kind for p in seams.problems(faces)] == ["disagree"]
    # at 32 px the same corner is forgiven: clean
    faces = {f: cv2.resize(a, (32, 32), interpolation=cv2.INTER_AREA)
             for f, a in demo_faces("floor0-06").items()}
    assert seams.score(faces).disagreeing() != [] and seams.problems(faces) == []


def test_a_fresh_box_room_bake_is_clean_and_a_broken_node_is_not(tmp_path):
    scene = _box_obj(tmp_path / "room.obj")
    out = tmp_path / "room"
    r = cli("bake", scene, "-o", out, "--grid", "2.5", "--size", "64")
    assert r.returncode == 0, r.stderr
    node = out / "nodes" / "floor0-02"
    faces = {f: np.asarray(Image.open(node / f"{f}.jpg")) for f in g.FACES}
    # the eye is 0.5 m from two walls: their corner lies along the px/ny edge
    assert ("px", "ny") in [(e.a, e.b) for e in seams.score(faces).disagreeing()]
    r = cli("validate", out / "tour.yaml")
    assert (r.returncode, r.stderr) == (0, "")
    keep = tmp_path / "keep"
    shutil.copytree(node, keep)
    # (px and ny, plain walls half a metre away, show no turn at all: not checked)
    Image.open(keep / "nz.jpg").rotate(90).save(node / "nz.jpg", quality=95)
    r = cli("validate", out / "tour.yaml")
    assert r.returncode == 2 and "node floor0-02: nz.jpg looks rotated" in r.stderr, r.stderr
    shutil.copy(keep / "nz.jpg", node / "nz.jpg")
    shutil.copy(keep / "ny.jpg", node / "nx.jpg")
    shutil.copy(keep / "nx.jpg", node / "ny.jpg")
    r = cli("validate", out / "tour.yaml")
    assert r.returncode == 2 and "node floor0-02: nx.jpg and ny.jpg look swapped" in r.stderr, \
        r.stderr


FZK = Path("/usr/share/assimp/models/IFC/AC14-FZK-Haus.ifc")
CORNERS = """\
name: corners
start: a
nodes:
- id: a
  position: [1, 1, 1.6]
  links: [b]
- id: b
  position: [11, 1, 1.6]
"""


@pytest.mark.skipif(not FZK.exists(), reason="needs Debian's assimp-testmodels")
def test_a_fresh_fzk_bake_with_room_corners_at_cube_corners_is_clean_and_broken_is_not(tmp_path):
    """Eyes 1 m from two walls, 1.6 m over the floor: a's floor corner lies along
    three cube edges (nx/ny, nx/nz, ny/nz), b's two wall corners along px/ny, px/py."""
    (tmp_path / "t.yaml").write_text(CORNERS)
    out = tmp_path / "out"
    r = cli("bake", FZK, "-o", out, "--tour", tmp_path / "t.yaml", "--up", "y", "--size", "128")
    assert r.returncode == 0, r.stderr
    for node, pairs in (("a", {("nx", "ny"), ("nx", "nz"), ("ny", "nz")}),
                        ("b", {("px", "ny"), ("px", "py")})):
        faces = {f: np.asarray(Image.open(out / "nodes" / node / f"{f}.jpg")) for f in g.FACES}
        assert {(e.a, e.b) for e in seams.score(faces).disagreeing()} == pairs
    r = cli("validate", out / "tour.yaml")
    assert (r.returncode, r.stderr) == (0, ""), r.stderr
    a, b = out / "nodes" / "a", out / "nodes" / "b"
    Image.open(a / "pz.jpg").rotate(90).save(a / "pz.jpg", quality=95)
    (b / "px.jpg").rename(tmp_path / "px.jpg")
    (b / "nx.jpg").rename(b / "px.jpg")
    (tmp_path / "px.jpg").rename(b / "nx.jpg")
    r = cli("validate", out / "tour.yaml")
    lines = r.stderr.splitlines()
    assert r.returncode == 2 and len(lines) == 2, r.stderr
    assert "node a: pz.jpg" in lines[0] and "node b: " in lines[1], r.stderr


def test_a_quiet_mistake_beside_a_scene_edge_is_reported():
    # floor0-22's ceiling mirrored left-right: it is nearly symmetric, so none
    # of its edges disagrees, and the one edge that does is the room's real
    # corner (px/py), forgiven; the ceiling as it was still meets clearly better.
    faces = demo_faces("floor0-22")
    assert seams.problems(faces) == []
    wrong = dict(faces, pz=np.ascontiguousarray(faces["pz"][:, ::-1]))
    assert [(e.a, e.b) for e in seams.score(wrong).disagreeing()] == [("px", "py")]
    assert seams.diagnose(wrong) == ["face pz looks mirrored left-right: "
                                     "mirror face pz left-right"]


def test_at_32_px_floor0_22s_ceiling_mirrored_is_no_change_and_turned_is_reported():
    # The ceiling is symmetric left to right: mirrored, its 32-px copy moves by
    # 0.018 grey levels on average (one level at most), less than UNSEEN, so
    # there is nothing to see and nothing is said of it, as of the ceiling as
    # it is (its room corner's two disagreeing edges are a scene edge). Turned,
    # it is reported.
    import cv2

    faces = {f: cv2.resize(a, (32, 32), interpolation=cv2.INTER_AREA)
             for f, a in demo_faces("floor0-22").items()}
    mirrored = np.ascontiguousarray(faces["pz"][:, ::-1])
    assert np.abs(seams._signal(mirrored) - seams._signal(faces["pz"])).mean() < seams.UNSEEN
    assert seams.problems(faces) == seams.problems(dict(faces, pz=mirrored)) == []
    turned = dict(faces, pz=np.ascontiguousarray(np.rot90(faces["pz"])))
    assert [p.kind for p in seams.problems(turned)] in (["turn"], ["disagree"])
