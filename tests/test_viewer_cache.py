"""Decoding nodes from disk: background prefetch, a quick low-resolution
first picture for a cold node, the memory budget, and broken files."""

import time

import numpy as np
import pytest

import tour
from tour.errors import TourError
from tour.viewer import Viewer
from tour.viewer.cache import FaceCache, jpeg_preview
from tour.viewer.skybox import Pyramid
from viewer_tours import cubes, smooth_cube, which_node, write_tour

W, H = 320, 180


@pytest.fixture(scope="module")
def tour_path(tmp_path_factory):
    return write_tour(tmp_path_factory.mktemp("house"), n=256, two_floors=True)


def wait_for(cond, timeout=20.0):
    end = time.monotonic() + timeout
    while not cond():
        assert time.monotonic() < end, "timed out"
        time.sleep(0.01)


def test_jpeg_preview_decodes_at_an_eighth_and_matches_the_full_faces(tour_path):
    t = tour.load(tour_path)
    small = jpeg_preview(t.nodes["b"])
    full = t.nodes["b"].load_cube()
    assert small.size == 32 and full.size == 256
    ref = full.resized(32)
    for f in small.faces:
        err = (small[f].astype(float) - ref[f]) ** 2
        assert 10 * np.log10(255 ** 2 / err.mean()) > 30, f


def test_a_cold_node_shows_a_low_resolution_picture_first_then_refines(tour_path):
    t = tour.load(tour_path)
    v = Viewer(t, size=(W, H), offscreen=True, transition="none", cache_mb=64)
    try:
        # Nothing of c is decoded (a's only neighbour is b).
        assert v.cache.get("c") is None
        v.goto("c")
        assert v.state.node == "c" and v.scene.sky.pyramid.preview
        assert v.scene.sky.pyramid.size == 32
        assert which_node(v.screenshot()) == "c"
        v.settle()
        assert not v.scene.sky.pyramid.preview and v.scene.sky.pyramid.size == 256
    finally:
        v.close()


def test_neighbours_are_decoded_in_the_background(tour_path):
    t = tour.load(tour_path)
    v = Viewer(t, size=(W, H), offscreen=True, transition="none", cache_mb=64)
    try:
        wait_for(lambda: v.cache.get("b") is not None)
        v.goto("b")
        assert not v.scene.sky.pyramid.preview     # full resolution at once
        wait_for(lambda: v.cache.get("c") is not None)   # b's neighbour c, next
    finally:
        v.close()


def test_the_cache_stays_within_its_budget_and_evicts_the_least_recent():
    cube = smooth_cube(128)
    per_node = Pyramid(cube).nbytes
    cache = FaceCache(lambda nid: cube, budget=int(2.5 * per_node))
    for nid in "abcdef":
        cache.load_now(nid)
        assert cache.nbytes <= cache.budget
    assert cache.ids() == ["e", "f"]
    cache.get("e")
    cache.load_now("g")
    assert cache.ids() == ["e", "g"]
    cache.close()


def test_the_pinned_node_is_never_evicted():
    cube = smooth_cube(64)
    cache = FaceCache(lambda nid: cube, budget=Pyramid(cube).nbytes)
    cache.load_now("a")
    cache.pinned = {"a"}
    cache.load_now("b")
    assert "a" in cache.ids()
    cache.close()


def test_a_broken_jpeg_refuses_the_jump_and_the_viewer_goes_on(tmp_path):
    path = write_tour(tmp_path, n=64)
    (tmp_path / "b" / "pz.jpg").write_bytes(b"\xff\xd8\xff\xe0 not really a jpeg")
    (tmp_path / "c" / "nx.jpg").unlink()
    v = Viewer(tour.load(path), size=(W, H), offscreen=True, transition="none")
    try:
        assert not v.goto("b")
        assert v.state.node == "a" and "pz.jpg" in v.message
        assert not v.goto("c")
        assert v.state.node == "a" and "nx.jpg" in v.message
        v.render()
        assert v.goto("d") and which_node(v.screenshot()) == "d"
    finally:
        v.close()


def test_a_broken_start_node_is_an_error_before_any_window(tmp_path):
    path = write_tour(tmp_path, n=64)
    (tmp_path / "a" / "px.jpg").unlink()
    with pytest.raises(TourError, match="px.jpg"):
        Viewer(tour.load(path), size=(W, H), offscreen=True)


def test_idle_time_uploads_neighbours_so_a_jump_is_a_swap():
    """Idle ticks upload a face each, at the level below the one needed: the
    node's own first (turning by hand draws it), then its neighbours'; the
    jump then swaps those in, and the level needed follows face by face."""
    from viewer_tours import four_node_tour, loader

    v = Viewer(four_node_tour(), size=(W, H), offscreen=True, transition="none",
               loader=loader(cubes(128)))
    try:
        assert not v.idle()              # no frame yet: no GL context to upload into
        v.render()
        wait_for(lambda: all(v.cache.get(n) is not None for n in v.tour.neighbours("a")))
        uploads = 0
        while v.idle():
            uploads += 1
        assert uploads == 6 * (1 + len(v.tour.neighbours("a")))   # a face per tick
        here = v.scene.sky.pyramid
        assert v.scene.textures.has(here, here.level_for(v.state.fov, H) + 1)
        pyramid = v.cache.get("b")
        level = pyramid.level_for(v.state.fov, H)
        assert v.scene.textures.has(pyramid, level + 1)
        before = v.scene.textures.nbytes
        v.goto("b")
        assert v.scene.sky.pyramid is pyramid
        assert v.scene.textures.nbytes == before   # the jump uploaded nothing new
        assert v.scene.sky.drawn_size == pyramid.levels[level + 1][0] and not v.full_resolution
        v.settle()
        assert v.full_resolution and v.scene.sky.drawn_size == pyramid.levels[level][0]
    finally:
        v.close()


def test_decoder_threads_run_at_a_lower_priority_than_the_window():
    """On a busy machine the frames come first: decodes run DECODER_NICENESS nicer."""
    import os
    import threading

    from tour.viewer.cache import DECODER_NICENESS

    seen = []

    def load(node_id):
        seen.append(os.getpriority(os.PRIO_PROCESS, threading.get_native_id()))
        return smooth_cube(32, seed=0)

    cache = FaceCache(load, 2**30)
    try:
        cache.load_now("a")
        cache.load_now("b")
    finally:
        cache.close()
    mine = os.getpriority(os.PRIO_PROCESS, threading.get_native_id())
    assert seen == [min(19, mine + DECODER_NICENESS)] * 2


def test_the_cli_default_cache_is_the_viewers():
    from tour.cli import parser
    from tour.viewer.cache import DEFAULT_CACHE_MB

    run = parser()._subparsers._group_actions[0].choices["run"]
    option = next(a for a in run._actions if "--cache-mb" in a.option_strings)
    assert f"default {DEFAULT_CACHE_MB}:" in option.help
