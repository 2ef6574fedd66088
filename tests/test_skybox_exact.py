"""The skybox geometry: each face a grid of quads on the cube at distance SKY,
its texture coordinates on the texel edges of that face's interior in the
atlas (a half-texel shift would blur every face), and the pyramid's levels."""

from contextlib import contextmanager

import numpy as np
import pytest
from vtk.util import numpy_support

from directions import direction_cube
from tour import CubeMap
from tour import geometry as g
from tour.atlas import PAD
from tour.viewer.skybox import MIN_LEVEL, SKY, Pyramid, _quads
from tour.viewer.textures import to_uint8


@pytest.mark.parametrize("n,k", [(8, 1), (6, 3)])
def test_quads_sit_on_the_faces_with_texel_edge_coordinates(n, k):
    m = n + 2 * PAD
    s = np.linspace(-1, 1, k + 1)
    for i, face in enumerate(g.FACES):
        poly = _quads(n, i, k)
        points = numpy_support.vtk_to_numpy(poly.GetPoints().GetData())
        tcoords = numpy_support.vtk_to_numpy(poly.GetPointData().GetTCoords())
        assert points.shape == ((k + 1) ** 2, 3) and tcoords.shape == ((k + 1) ** 2, 2)
        assert tcoords.dtype == np.float32
        f, r, u = g.frame(face)
        for row, b in enumerate(s[::-1]):          # grid row 0 at the top, b = +1
            for col, a in enumerate(s):
                p = row * (k + 1) + col
                np.testing.assert_allclose(points[p], SKY * (f + a * r + b * u))
                # a = -1 is the left edge of the face's column 0 in its padded tile
                x = (PAD + (a + 1) * n / 2) / m
                y = 1 - (PAD + (1 - b) * n / 2) / m
                np.testing.assert_allclose(tcoords[p], [x, y], atol=1e-7)
        assert poly.GetNumberOfPolys() == k * k


def test_quad_cells_are_the_grid_squares_in_order():
    poly = _quads(4, 0, 2)
    cells = numpy_support.vtk_to_numpy(poly.GetPolys().GetConnectivityArray())
    cells = cells.reshape(-1, 4)
    assert cells.tolist() == [[0, 1, 4, 3], [1, 2, 5, 4], [3, 4, 7, 6], [4, 5, 8, 7]]


def test_pyramid_halves_down_to_the_smallest_level_and_picks_enough_texels():
    pyr = Pyramid(direction_cube(128))
    assert [n for n, _ in pyr.levels] == [128, 64, 32]
    assert pyr.size == 128 and MIN_LEVEL == 32
    for n, a in pyr.levels:
        m = n + 2 * PAD
        assert a.shape == (6, m, m, 3) and a.dtype == np.uint8
        assert a.flags["C_CONTIGUOUS"]
    assert pyr.nbytes == sum(a.nbytes for _, a in pyr.levels)
    assert pyr.face_bytes(1) == 68 * 68 * 3
    # the tiles of the padded atlas, in g.FACES order, each bottom row first as VTK images are
    top_down = CubeMap({f: to_uint8(a) for f, a in direction_cube(128).faces.items()}).atlas()
    m = 128 + 2 * PAD
    for i in range(6):
        ox, oy = (i % 3) * m, (i // 3) * m
        np.testing.assert_array_equal(pyr.levels[0][1][i], top_down[oy:oy + m, ox:ox + m][::-1])
    # 90° in a 64-pixel window needs 64 texels per face: level 64, not 32
    assert pyr.level_for(90, 64) == 1
    assert pyr.level_for(90, 65) == 0
    assert pyr.level_for(90, 32) == 2
    assert pyr.level_for(90, 4000) == 0
    # odd sizes are not halved
    assert [n for n, _ in Pyramid(direction_cube(66)).levels] == [66, 33]


def test_skybox_shows_a_level_turned_into_world_yaw_and_keeps_its_textures_on_screen():
    from tour.viewer.skybox import Skybox, TexturePool

    pool = TexturePool(10 ** 9)
    sky = Skybox(pool)
    assert sky.pyramid is None and sky.level is None and sky.drawn_size is None
    assert sky.relevel(90, 64) is False                   # nothing shown yet
    assert len(sky.actors) == 6
    for actor in sky.actors:
        prop = actor.GetProperty()
        assert not prop.GetLighting() and prop.GetAmbient() == 1.0 and prop.GetDiffuse() == 0.0
    pyr = Pyramid(direction_cube(64))
    assert sky.show(pyr, 90, 64, yaw_offset=30) is True
    # world yaw is clockwise, VTK's rotation about z counter-clockwise
    for actor in sky.actors:
        assert actor.GetOrientation() == pytest.approx((0, 0, -30))
    assert sky.drawn_size == 64 and sky.yaw_offset == 30 and not sky.pending
    first = [a.GetTexture() for a in sky.actors]
    assert set(first) <= pool.on_screen() and pool.has(pyr, 0)
    assert sky.show(pyr, 90, 64, yaw_offset=30) is False    # same level: no upload
    assert sky.relevel(90, 32) is True                      # a narrower window: level 32
    assert sky.drawn_size == 32 and not sky.pending
    assert not set(first) & pool.on_screen()
    assert {a.GetTexture() for a in sky.actors} <= pool.on_screen()


def test_a_jump_draws_stand_ins_for_faces_not_uploaded_then_upgrades_a_few_at_a_time():
    from tour.viewer.skybox import UPLOAD_BYTES, Skybox, TexturePool

    pool = TexturePool(10 ** 9)
    sky = Skybox(pool)
    big = Pyramid(direction_cube(1024))                    # a face is 3.2 MB
    face = big.face_bytes(0)
    assert face < UPLOAD_BYTES < 2 * face
    assert sky.show(big, 90, 1024, uploads=0) is True       # nothing made: stand-ins only
    assert sky.pending and sky.level == 0
    assert all(d[0] is big and 6 * big.face_bytes(d[1]) <= UPLOAD_BYTES for d in sky.drawn)
    steps = 0
    while sky.upgrade():
        steps += 1
        assert sum(d[1] == 0 for d in sky.drawn) == steps   # one face a step
    assert steps == 6 and not sky.pending and sky.drawn_size == 1024
    # a better pyramid of the same node, kept: faces keep what they drew until reached
    other = Pyramid(direction_cube(1024))
    assert sky.show(other, 90, 1024, uploads=UPLOAD_BYTES, keep=True)
    assert [d[0] is other for d in sky.drawn] == [True] + [False] * 5
    assert sky.upgrade(None) and not sky.pending


def test_texture_pool_keeps_within_its_budget_but_never_drops_what_is_shown():
    from tour.viewer.skybox import TexturePool

    a, b = Pyramid(direction_cube(64)), Pyramid(direction_cube(64))
    one = a.face_bytes(0)
    pool = TexturePool(one + 1)
    ta = pool.get(a, 0, 0)
    assert pool.get(a, 0, 0) is ta and pool.nbytes == one
    pool.in_use.add(ta)
    pool.get(b, 0, 0)                    # over budget: b's own texture is the one to go
    assert pool.has_face(a, 0, 0)
    pool.in_use.clear()
    pool.get(b, 1, 0)
    assert not pool.has_face(a, 0, 0) and pool.nbytes <= one + 1
    assert not pool.has(Pyramid(direction_cube(32)), 0)


def test_defaults_of_quads_pyramid_and_skybox():
    from tour.viewer.skybox import Skybox, TexturePool

    assert _quads(8, 0).GetNumberOfPolys() == 1         # one quad a face unless asked
    cube = direction_cube(32)
    assert Pyramid(cube).preview is False and Pyramid(cube, preview=True).preview is True
    sky = Skybox(TexturePool(10 ** 9))
    assert all(a.GetScale() == (1, 1, 1) for a in sky.actors)
    assert all(a.GetScale() == (2.5, 2.5, 2.5) for a in Skybox(TexturePool(1), 2.5).actors)
    assert sky.yaw_offset == 0.0 and isinstance(sky.yaw_offset, float)
    sky.show(Pyramid(cube), 90, 32, yaw_offset=40)
    sky.show(Pyramid(cube), 90, 32)                     # no offset given: none
    assert sky.yaw_offset == 0.0
    assert all(a.GetOrientation() == pytest.approx((0, 0, 0)) for a in sky.actors)


def sized():
    """Four pyramids of 32² faces (one level each) and the bytes of one face."""
    pyrs = [Pyramid(direction_cube(32)) for _ in range(4)]
    assert all(len(p.levels) == 1 for p in pyrs)
    return pyrs, pyrs[0].face_bytes(0)


def test_the_pool_drops_the_least_recent_spare_textures_down_to_its_budget_exactly():
    from tour.viewer.skybox import TexturePool

    (a, b, c, d), one = sized()
    pool = TexturePool(2 * one)
    for p in (a, b):
        pool.get(p, 0, 0)
    assert pool.has_face(a, 0, 0) and pool.has_face(b, 0, 0)   # exactly at the budget: both kept
    pool.get(c, 0, 0)                               # the oldest, a, goes: then it fits
    assert [pool.has_face(p, 0, 0) for p in (a, b, c)] == [False, True, True]
    pool.get(d, 0, 0)
    assert [pool.has_face(p, 0, 0) for p in (a, b, c, d)] == [False, False, True, True]
    assert pool.nbytes == 2 * one


def test_the_pool_passes_over_textures_on_screen_and_drops_the_next_oldest():
    from tour.viewer.skybox import TexturePool

    (a, b, c, _), one = sized()
    pool = TexturePool(one)
    pool.in_use.add(pool.get(a, 0, 0))              # on screen, and the oldest
    pool.get(b, 0, 0)
    pool.get(c, 0, 0)
    assert [pool.has_face(p, 0, 0) for p in (a, b, c)] == [True, False, True]


def test_the_texture_just_asked_for_stays_even_over_budget():
    from tour.viewer.skybox import TexturePool

    (a, *_), one = sized()
    pool = TexturePool(one - 1)
    t = pool.get(a, 0, 0)
    assert pool.has_face(a, 0, 0) and pool.nbytes == one and pool.get(a, 0, 0) is t


def test_fits_counts_only_the_textures_not_on_screen_against_the_budget():
    from tour.viewer.skybox import TexturePool

    (a, b, c, _), one = sized()
    pool = TexturePool(6 * one)
    assert pool.fits(a, 0)                          # six faces in an empty pool of six: fit
    pool.in_use.add(pool.get(a, 0, 0))
    assert pool.fits(b, 0)                          # a is on screen: not counted
    pool.in_use.clear()
    assert not pool.fits(b, 0)                      # a kept for later: b would not fit beside it
    assert pool.fits(a, 0)                          # a's own level is not counted against it
    assert TexturePool(6 * one - 1).fits(c, 0) is False


def test_a_texture_of_a_freed_pyramid_is_never_given_to_another_with_its_id():
    """ids are reused: an entry whose weak reference is not this pyramid is dropped."""
    from tour.viewer.skybox import TexturePool

    (a, b, *_), _ = sized()
    pool = TexturePool(10 ** 9)
    pool.get(a, 0, 0)
    # what a reused id leaves: b's key, holding a texture made for another pyramid
    pool._items[(id(b), 0, 0)] = pool._items.pop((id(a), 0, 0))
    assert not pool.has_face(b, 0, 0) and (id(b), 0, 0) not in pool._items
    assert pool.get(b, 0, 0) is not None and pool.has_face(b, 0, 0)


@contextmanager
def drawn_window():
    """A 16² offscreen window, drawn once, and its renderer; finalized after."""
    import vtk

    from tour.render_window import render_window

    window = render_window(offscreen=True)
    renderer = vtk.vtkRenderer()
    window.AddRenderer(renderer)
    window.SetSize(16, 16)
    window.Render()
    try:
        yield window, renderer
    finally:
        window.Finalize()


def test_preload_uploads_one_face_and_release_frees_it():
    from tour.viewer.skybox import TexturePool

    with drawn_window() as (window, renderer):
        (a, *_), _ = sized()
        pool = TexturePool(10 ** 9)
        assert pool.preload(a, 0, renderer) is True
        assert pool.has_face(a, 0, 0) and not pool.has_face(a, 0, 1)   # one face a call
        t = pool.get(a, 0, 0)
        assert t.GetTextureObject() is not None and t.GetTextureObject().GetHandle() > 0
        pool.release(window)
        assert t.GetTextureObject().GetHandle() == 0
        assert pool.nbytes == 0 and not pool.in_use


def test_preload_makes_one_face_a_call_until_the_six_are_made():
    from tour.viewer.skybox import TexturePool

    with drawn_window() as (window, renderer):
        (a, *_), _ = sized()
        pool = TexturePool(10 ** 9)
        for face in range(6):
            assert pool.preload(a, 0, renderer) is True
            assert [pool.has_face(a, 0, i) for i in range(6)] == [i <= face for i in range(6)]
        assert pool.preload(a, 0, renderer) is False and pool.has(a, 0)   # none left
        pool.release(window)


def test_clear_then_show_draws_every_face_again():
    from tour.viewer.skybox import Skybox, TexturePool

    sky = Skybox(TexturePool(10 ** 9))
    pyr = Pyramid(direction_cube(32))
    sky.show(pyr, 90, 32)
    sky.clear()
    assert sky.pyramid is None and sky.drawn == [None] * 6 and not sky.pending
    assert all(a.GetTexture() is None for a in sky.actors)
    assert sky.show(pyr, 90, 32) is True and not sky.pending and sky.drawn_size == 32


def test_relevel_keeps_the_yaw_offset():
    from tour.viewer.skybox import Skybox, TexturePool

    sky = Skybox(TexturePool(10 ** 9))
    sky.show(Pyramid(direction_cube(64)), 90, 64, yaw_offset=30)
    assert sky.relevel(90, 32) is True and sky.yaw_offset == 30
    assert all(a.GetOrientation() == pytest.approx((0, 0, -30)) for a in sky.actors)


def test_a_stand_in_is_never_finer_than_the_level_needed():
    """Faces made at the finest level stand in for a coarse level only if
    nothing at or below the level needed is made: a coarser one is made instead."""
    from tour.viewer.skybox import Skybox, TexturePool

    pool = TexturePool(10 ** 9)
    sky = Skybox(pool)
    pyr = Pyramid(direction_cube(128))                     # levels 128, 64, 32
    sky.show(pyr, 90, 128)                                 # level 0 made, all six faces
    assert pool.has(pyr, 0) and not pool.has_face(pyr, 2, 0)
    other = Skybox(pool)
    other.show(pyr, 90, 32, uploads=0)                     # level 2 needed, none of it made
    assert other.level == 2 and [d[1] for d in other.drawn] == [2] * 6


def test_the_stand_in_made_is_the_first_level_whose_six_faces_fit_one_step():
    from tour.viewer.skybox import UPLOAD_BYTES, Skybox, TexturePool

    pyr = Pyramid(direction_cube(920))                    # levels 920, 460, 230
    assert 6 * pyr.face_bytes(1) <= UPLOAD_BYTES < 7 * pyr.face_bytes(1)
    sky = Skybox(TexturePool(10 ** 9))
    sky.show(pyr, 90, 920, uploads=0)
    assert [d[1] for d in sky.drawn] == [1] * 6


def test_upgrade_keeps_what_faces_not_reached_yet_drew():
    from tour.viewer.skybox import UPLOAD_BYTES, Skybox, TexturePool

    sky = Skybox(TexturePool(10 ** 9))
    big = Pyramid(direction_cube(1024))
    sky.show(big, 90, 1024)
    other = Pyramid(direction_cube(1024))
    sky.show(other, 90, 1024, uploads=UPLOAD_BYTES, keep=True)
    assert sky.upgrade() is True
    assert [d[0] is other for d in sky.drawn] == [True, True] + [False] * 4
    assert all(d == (big, 0) for d in sky.drawn[2:])


def test_with_no_level_small_enough_the_coarsest_stands_in():
    from tour.viewer.skybox import UPLOAD_BYTES, Skybox, TexturePool

    pyr = Pyramid(direction_cube(601))                    # odd: one level, too big for a step
    assert len(pyr.levels) == 1 and 6 * pyr.face_bytes(0) > UPLOAD_BYTES
    sky = Skybox(TexturePool(10 ** 9))
    sky.show(pyr, 90, 601, uploads=0)
    assert [d[1] for d in sky.drawn] == [0] * 6


def test_an_upload_allowance_counts_only_faces_not_made_yet():
    """Faces made already cost nothing; the others fit the allowance exactly
    (bytes <= uploads), and the first face to upload goes even over it."""
    from tour.viewer.skybox import Skybox, TexturePool

    pool = TexturePool(10 ** 9)
    pyr = Pyramid(direction_cube(1024))                     # level 0 does not fit one step
    fb = pyr.face_bytes(0)
    for face in range(3):
        pool.get(pyr, 0, face)                              # faces 0-2 made
    sky = Skybox(pool)
    sky.show(pyr, 90, 1024, uploads=2 * fb)
    assert [d[1] == 0 for d in sky.drawn] == [True] * 5 + [False]
    fresh = Skybox(TexturePool(10 ** 9))                  # a pool of its own: nothing made
    fresh.show(pyr, 90, 1024, uploads=1)
    assert [d[1] == 0 for d in fresh.drawn] == [True] + [False] * 5


def test_another_cube_not_kept_never_shows_the_old_cubes_faces():
    """show() of another pyramid, keep left at its default (a jump to another node):
    faces not uploaded within the budget get stand-ins of the new cube, never what
    the old cube drew."""
    from tour.viewer.skybox import UPLOAD_BYTES, Skybox, TexturePool

    sky = Skybox(TexturePool(10 ** 9))
    old = Pyramid(direction_cube(1024))
    sky.show(old, 90, 1024)
    assert all(d == (old, 0) for d in sky.drawn)
    new = Pyramid(direction_cube(1024))
    assert sky.show(new, 90, 1024, uploads=UPLOAD_BYTES) is True
    assert all(d[0] is new for d in sky.drawn)
    assert sum(d[1] == 0 for d in sky.drawn) == 1 and sky.pending  # one face, stand-ins


def test_a_turn_drafts_from_the_coarsest_level_when_it_is_the_level_below():
    """A 64-px cube has two levels (64, 32): turning at level 0 draws level 1, the
    last one; the still frame after is level 0 again (draft's guard stops only
    where no level lies below)."""
    from tour.viewer import Viewer
    from viewer_tours import four_node_tour, smooth_cube

    cube = smooth_cube(64, seed=5)
    v = Viewer(four_node_tour(), size=(320, 240), offscreen=True, transition="none",
               loader=lambda _: cube)
    try:
        v.settle()
        sky = v.scene.sky
        assert len(sky.pyramid.levels) == 2 and sky.level == 0
        # the level below not on the GPU yet: nothing drafted, and exactly False (the
        # window's timer joins it to a bool with |)
        assert v.scene.set_moving(True) is False and not sky.drafted
        assert v.scene.set_moving(False) is False
        for face in range(6):      # the level below on the GPU (as a preload leaves it)
            sky.pool.get(sky.pyramid, 1, face)
        still = v.screenshot()
        assert v.scene.set_moving(True)
        assert sky.drafted and [d[1] for d in sky.drawn] == [1] * 6
        assert v.scene.set_moving(False)
        assert not sky.drafted and [d[1] for d in sky.drawn] == [0] * 6
        assert np.array_equal(v.screenshot(), still)
    finally:
        v.close()


def test_a_drag_at_an_object_node_opened_first_drafts_nothing(tmp_path):
    """A viewer opened at an object node has drawn no cube: turning there (a drag)
    drafts nothing and the frame stays the object's (draft's guard on a skybox with
    no pyramid)."""
    import tour
    from object_tours import write_object_tour
    from tour.viewer import Viewer

    v = Viewer(tour.load(write_object_tour(tmp_path)), size=(160, 120), offscreen=True,
               node="obj", transition="none")
    try:
        before = v.screenshot()
        assert v.scene.sky.pyramid is None
        assert not v.scene.set_moving(True) and not v.scene.sky.drafted
        assert np.array_equal(v.screenshot(), before)
        assert not v.scene.set_moving(False)
    finally:
        v.close()


def test_a_turn_drafts_only_faces_at_the_level_needed_of_this_cube_and_lets_them_go():
    """draft(True) draws the level below only for faces that draw this cube at the
    level needed (not the last cube's faces a jump kept, not stand-ins), each face on
    its own (one that cannot draft stops no other); draft(False) draws them at the
    level needed again and pins no texture in the pool any more."""
    from tour.viewer.skybox import Skybox, TexturePool

    pool = TexturePool(10 ** 9)
    old, new = Pyramid(direction_cube(64)), Pyramid(direction_cube(64))   # two levels each
    sky = Skybox(pool)
    sky.show(old, 90, 64)
    for face in range(1, 6):                  # face 0's level below is not on the GPU
        pool.get(old, 1, face)
    assert sky.draft(True) is True
    assert [d[1] for d in sky.drawn] == [0, 1, 1, 1, 1, 1] and all(d[0] is old for d in sky.drawn)
    assert pool.in_use                       # the full faces kept while turning
    assert sky.draft(False) is True and not sky.drafted
    assert [d for d in sky.drawn] == [(old, 0)] * 6
    assert not pool.in_use                   # nothing pinned after the turn
    # a jump that keeps the old cube's faces until the new ones are made
    for face in range(6):
        pool.get(new, 1, face)
    sky.show(new, 90, 64, uploads=0, keep=True)
    assert all(d == (old, 0) for d in sky.drawn) and sky.pyramid is new and sky.level == 0
    assert sky.draft(True) is False and not sky.drafted
    assert all(d == (old, 0) for d in sky.drawn)
    # stand-ins of the new cube (its level below), not the level needed: nothing to draft
    sky.clear()
    sky.show(new, 90, 64, uploads=0)
    assert all(d == (new, 1) for d in sky.drawn)
    assert sky.draft(True) is False and not sky.drafted and not pool.in_use
