"""When the search for a fix (seams._best_fix) forgives a steady step as a
real edge of the scene, and when a cube whose edges all agree is still
searched: a room's edge 45° from the eye on cubes of 16 and 32 px, and a
correct cube of a noisy sky whose edges all meet well within their limits;
and a face turned beside a uniform one, whose edges cannot be judged."""

import numpy as np
import pytest

from directions import unit
from scenes import photo_cube, scene_colour
from tour import geometry as g
from tour import seams


def room(n: int, across: float, axis: int = 0) -> dict:
    """The photograph-like scene, 30 % brighter where d[axis] > across * z: a
    wall's edge 45° from the eye, a steady step along two opposite cube edges
    (for x: px-pz and nx-nz when across = 1, px-nz and nx-pz when across = -1)."""
    faces = {}
    for f in g.FACES:
        d = unit(g.face_directions(f, n))
        lit = (d[..., axis] > across * d[..., 2])[..., None]
        faces[f] = (np.clip(0.7 * scene_colour(d) + 0.3 * lit, 0, 1) * 255 + 0.5).astype(np.uint8)
    return faces


def pairs(edges) -> set:
    return {(e.a, e.b) for e in edges}


def test_a_32_px_cube_with_a_room_edge_along_its_floor_and_the_floor_turned_gets_the_turn():
    # At 32 px the steady steps are forgiven in the search too, so the floor's
    # quiet mistake beside them is found, though the step along nx-nz, which
    # the turn touches, still disagrees after it.
    cube = room(32, 1)
    assert seams.SCENE_EDGE_SIZE == 32
    s = seams.score(cube)
    assert pairs(s.disagreeing()) == pairs(s.scene_edges(s.disagreeing())) == {
        ("px", "pz"), ("nx", "nz")}
    assert seams.problems(cube) == []
    turned = dict(cube, nz=np.ascontiguousarray(np.rot90(cube["nz"], 2)))
    found = seams.problems(turned)
    assert [(p.kind, p.files, p.transform) for p in found] == [("turn", ("face nz",), "rot180")]
    fixed = found[0].apply({f"face {f}": a for f, a in turned.items()})
    assert all(np.array_equal(fixed[f"face {f}"], cube[f]) for f in g.FACES)


def test_a_correct_16_px_cube_with_a_room_edge_is_told_its_seams_disagree_with_no_turn_made_up():
    # Under 32 px a steady step is not forgiven, in the search either: it is
    # a loud edge, which no change explains, so no quiet change beside it (here
    # the floor mirrored, which meets a little better) is offered as a fix.
    cube = room(16, -1)
    s = seams.score(cube)
    assert pairs(s.disagreeing()) == pairs(s.scene_edges(s.disagreeing())) == {
        ("px", "nz"), ("nx", "pz"), ("nx", "nz")}
    assert [p.kind for p in seams.problems(cube)] == ["disagree"]


@pytest.mark.parametrize("broken", ["cw90", "ccw90", "transpose", "antitranspose"])
def test_a_32_px_cube_with_a_room_edge_and_its_floor_turned_or_mirrored_gets_the_fix(broken):
    # The wrong floor moves the steps onto px-nz and nx-nz, where they look
    # steady and are forgiven; the change back brings a step onto ny-nz (or
    # py-nz), which agreed before it: a scene edge after the change is
    # forgiven too, or the cube would be called clean.
    cube = room(32, 1, axis=1)   # steps along py-pz and ny-nz
    assert seams.problems(cube) == []
    turned = dict(cube, nz=np.ascontiguousarray(seams.TRANSFORMS[broken](cube["nz"])))
    s = seams.score(turned)
    assert s.disagreeing() and pairs(s.disagreeing()) == pairs(s.scene_edges(s.disagreeing()))
    found = seams.problems(turned)
    assert [(p.kind, p.files) for p in found] == [("turn", ("face nz",))]
    fixed = found[0].apply({f"face {f}": a for f, a in turned.items()})
    assert all(np.array_equal(fixed[f"face {f}"], cube[f]) for f in g.FACES)


def test_a_floor_that_meets_as_well_mirrored_is_named_as_unchecked_mirrored_or_not():
    # With the room's edge across the other diagonal (steps along py-nz and
    # ny-pz, steady, forgiven) the floor mirrored top-bottom leaves the same
    # two edges disagreeing, and mirroring it back would even raise the
    # touched edges' cost (x1.009): no seam can tell the two apart. Neither
    # cube is called clean: the floor is named, with the change its seams
    # cannot see, whichever way it lies.
    cube = room(32, -1, axis=1)
    s = seams.score(cube)
    assert pairs(s.disagreeing()) == pairs(s.scene_edges(s.disagreeing())) == {
        ("py", "nz"), ("ny", "pz")}
    blind = ("unchecked", ("face nz",), "flipud")
    assert [(p.kind, p.files, p.transform) for p in seams.problems(cube)] == [blind]
    mirrored = dict(cube, nz=np.ascontiguousarray(cube["nz"][::-1]))
    found = seams.problems(mirrored)
    assert [(p.kind, p.files, p.transform) for p in found] == [blind]
    assert found[0].message == ("face nz would meet its neighbours as well mirrored "
                                "top-bottom: its seams cannot show which way it lies, "
                                "so check it by eye")
    # what it names is the change that undoes the mistake
    assert np.array_equal(seams.TRANSFORMS[found[0].transform](mirrored["nz"]), cube["nz"])


def sky(n: int, noise: float, seed: int) -> dict:
    """A correct 8-bit cube of a sky gradient (dark below, bright above) with
    sensor noise of ``noise`` (0..1) on every pixel."""
    rng = np.random.default_rng(seed)
    return {f: (np.clip(0.5 + 0.4 * unit(g.face_directions(f, n))[..., 2:]
                        + rng.normal(0, noise, (n, n, 3)), 0, 1) * 255 + 0.5).astype(np.uint8)
            for f in g.FACES}


def test_a_correct_cube_whose_edges_meet_within_half_their_limit_is_clean_though_a_change_fits():
    cube = sky(16, 0.005, seed=0)   # noise of 1.3 levels
    s = seams.score(cube)
    assert max(s.residual[e] / s.limit(e) for e in seams.EDGES) < seams.NEAR
    # Mirroring px shuffles its noise into a better fit with its neighbours:
    # the quiet rule alone would take it for the fix.
    mirrored = seams.score(cube, {**{f: (f, "identity") for f in g.FACES}, "px": ("px", "fliplr")})
    touched = [e for e in seams.EDGES if "px" in (e.a, e.b)]
    assert mirrored.cost(touched) < seams.QUIET_IMPROVEMENT * s.cost(touched)
    assert all(mirrored.agrees(e) for e in touched)
    # No fix is made up; the seams of a sky that is the same all round cannot
    # show how a face lies, and the faces are named so, never called right.
    found = seams.problems(cube)
    assert {p.kind for p in found} == {"unchecked"} and all(p.transform for p in found)


@pytest.mark.parametrize("n", [16, 32, 64])
def test_beside_a_black_floor_every_turned_or_mirrored_face_gets_the_fix_that_restores_it(n):
    # The floor's four edges disagree however the face beside it lies (black
    # meets nothing), so they are left out of judging a change of that face;
    # judged, they made every such change fail (13 % of single mistakes beside
    # a uniform face were called clean).
    cube = {**photo_cube(n, 0).faces}
    cube["nz"] = np.zeros_like(cube["nz"])
    assert [p.kind for p in seams.problems(cube)] == ["unchecked"]
    for face in ("px", "nx", "py", "ny", "pz"):
        for t in seams.TRANSFORMS:
            if t == "identity":
                continue
            broken = dict(cube, **{face: np.ascontiguousarray(seams.TRANSFORMS[t](cube[face]))})
            found = [p for p in seams.problems(broken) if p.kind != "unchecked"]
            assert [(p.kind, p.files) for p in found] == [("turn", (f"face {face}",))], (face, t)
            fixed = found[0].apply({f"face {f}": a for f, a in broken.items()})
            assert all(np.array_equal(fixed[f"face {f}"], cube[f]) for f in g.FACES), (face, t)


def test_a_correct_32_px_cube_with_a_uniform_wall_is_told_only_that_the_wall_cannot_be_checked():
    # No exchange with the plain wall is made up: the edges a change leaves
    # disagreeing must still agree, or be a scene edge before the change.
    cube = {**photo_cube(32, 0).faces}
    cube["py"] = np.full_like(cube["py"], 200)
    assert [(p.kind, p.files) for p in seams.problems(cube)] == [("unchecked", ("face py",))]


def test_a_32_px_room_with_a_uniform_wall_and_its_floor_turned_gets_a_turn_that_makes_it_clean():
    # The steps along the plain wall's edges are left out of the scene edges
    # after the change too, or there are more than three and none is forgiven.
    # With py plain, the floor's edge to it is not judged, and the floor
    # mirrored top-bottom would leave one steady step as now: it is named.
    cube = room(32, 1, axis=1)
    cube["py"] = np.full_like(cube["py"], 200)
    notes = [("unchecked", ("face nz",), "flipud"), ("unchecked", ("face py",), None)]
    assert [(p.kind, p.files, p.transform) for p in seams.problems(cube)] == notes
    turned = dict(cube, nz=np.ascontiguousarray(np.rot90(cube["nz"], -1)))
    found = seams.problems(turned)
    assert [(p.kind, p.files) for p in found] == [("turn", ("face nz",)), ("unchecked", ("face py",))]
    fixed = found[0].apply({f"face {f}": a for f, a in turned.items()})
    after = seams.problems({f: fixed[f"face {f}"] for f in g.FACES})
    assert [(p.kind, p.files, p.transform) for p in after] == notes


def test_a_ground_unchanged_by_one_turn_is_still_named_for_the_mirror_its_seams_cannot_see():
    # sunset's ground made the same turned 180°: that turn hides nothing (it
    # moves no pixel), and the looking goes on to the mirrors, which change
    # it (0.003 on average) and which no seam can see.
    from test_engine_assets import by_label, sources, with_files
    from tour.validate import seam_problems

    s = sources("vrml/sunset", "vrml")
    files = by_label(s)
    ground = files["sunset_bottom.png"].astype(float)
    same = np.rint((ground + np.rot90(ground, 2)) / 2).astype(np.uint8)
    found = seam_problems(with_files(s, {**files, "sunset_bottom.png": same}))
    assert [(p.kind, p.files, p.transform) for p in found] == [
        ("unchecked", ("sunset_bottom.png",), "fliplr")]
