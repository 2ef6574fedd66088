"""Hotspots hidden where a wall stands between the eye and the neighbour's
floor point, from the node's depth faces (written analytically with
tour.depth.save); without depth, every marker in front is drawn. Offscreen,
real VTK renders."""

import math

import numpy as np
import pytest

from tour import CubeMap
from tour import depth as tour_depth
from tour import geometry as g
from tour.model import Link, Node, Tour
from tour.viewer import Viewer
from tour.viewer.camera import project
from tour.viewer.hotspots import occluded
from viewer_tours import smooth_cube

EYE = 1.6
#: The hall at the origin; the kitchen 4 m east behind a wall at x = 2 (from
#: y = -1 to 1, floor to ceiling); the study 4 m north in the open.
WALL_X, WALL_HALF = 2.0, 1.0
SPOTS = {"hall": (0.0, 0.0), "kitchen": (4.0, 0.0), "study": (0.0, 4.0)}


def room_depth(n: int, yaw_offset: float = 0.0) -> CubeMap:
    """Distance along each face pixel's ray from the hall's eye: the wall,
    the floor (z = 0) or nothing (inf), faces turned by ``yaw_offset``."""
    faces = {}
    for f in g.FACES:
        d = g.face_directions(f, n)
        d = d / np.linalg.norm(d, axis=-1, keepdims=True)
        w = g.turn_yaw(d, yaw_offset)               # face direction -> world
        with np.errstate(divide="ignore", invalid="ignore"):
            t_floor = np.where(w[..., 2] < 0, EYE / -w[..., 2], np.inf)
            t_wall = np.where(w[..., 0] > 0, WALL_X / w[..., 0], np.inf)
        y_at = t_wall * w[..., 1]
        z_at = EYE + t_wall * w[..., 2]
        hits = np.isfinite(t_wall) & (np.abs(y_at) <= WALL_HALF) & (z_at >= 0)
        faces[f] = np.where(hits, np.minimum(t_wall, t_floor), t_floor).astype(np.float32)
    return CubeMap(faces)


def room(tmp_path, with_depth: bool, yaw_offset: float = 0.0) -> Tour:
    depth = None
    if with_depth:
        depth = tmp_path / "hall-depth"
        depth.mkdir()
        tour_depth.save(room_depth(64, yaw_offset), depth)
    nodes = {"hall": Node("hall", 0.0, 0.0, title="Hall", links=[Link("kitchen"), Link("study")],
                          yaw_offset=yaw_offset, depth=depth),
             "kitchen": Node("kitchen", *SPOTS["kitchen"], title="Kitchen"),
             "study": Node("study", *SPOTS["study"], title="Study")}
    return Tour("Room", nodes, "hall", EYE)


def floor_point(target: str) -> np.ndarray:
    x, y = SPOTS[target]
    return np.array([x, y, -EYE])


def marker_pixels(v) -> int:
    """How many pixels the markers and labels change."""
    shown = v.screenshot().astype(int)
    v.scene.hotspots.set_visible(False)
    bare = v.screenshot().astype(int)
    v.scene.hotspots.set_visible(True)
    return int((np.abs(shown - bare).max(-1) > 0).sum())


def look_at(v, target: str) -> None:
    yaw, pitch = g.yaw_pitch(floor_point(target))
    v.look(yaw=yaw, pitch=pitch, fov=60)


@pytest.mark.parametrize("yaw_offset", [0.0, 90.0])
def test_a_neighbour_behind_a_wall_has_no_marker_and_one_in_the_open_has(tmp_path, yaw_offset):
    v = Viewer(room(tmp_path, True, yaw_offset), size=(480, 320), offscreen=True,
               transition="none", loader=lambda _: smooth_cube(32))
    try:
        v.scene.plan.set_visible(False)
        look_at(v, "kitchen")
        assert v.hotspot_pixel("kitchen") is None
        assert marker_pixels(v) == 0
        w, h = v.size
        ray = floor_point("kitchen")
        x, y = project(v.scene.look, w, h, ray)
        v.click(x, y)                               # nothing there to click
        assert v.state.node == "hall"
        look_at(v, "study")
        assert v.hotspot_pixel("study") is not None
        assert marker_pixels(v) > 100
    finally:
        v.close()


def test_without_depth_the_marker_behind_the_wall_is_drawn(tmp_path):
    v = Viewer(room(tmp_path, False), size=(480, 320), offscreen=True, transition="none",
               loader=lambda _: smooth_cube(32))
    try:
        v.scene.plan.set_visible(False)
        look_at(v, "kitchen")
        assert v.hotspot_pixel("kitchen") is not None
        assert marker_pixels(v) > 100
    finally:
        v.close()


def test_the_open_floor_is_never_occluded_by_its_own_coarse_depth():
    """Floor points at every bearing and distance out to 12 m, a floor-only
    depth cube of 16² faces: none is hidden (the tolerance covers the texels)."""
    faces = {}
    for f in g.FACES:
        d = g.face_directions(f, 16)
        d = d / np.linalg.norm(d, axis=-1, keepdims=True)
        with np.errstate(divide="ignore"):
            faces[f] = np.where(d[..., 2] < 0, EYE / -d[..., 2], np.inf).astype(np.float32)
    floor = CubeMap(faces)
    for r in (0.8, 2.0, 5.0, 12.0):
        for bearing in range(0, 360, 7):
            b = math.radians(bearing)
            assert not occluded(floor, np.array([r * math.sin(b), r * math.cos(b), -EYE])), (r, bearing)
    assert occluded(floor, np.array([0.0, 5.0, -EYE - 1.0]))     # a metre under the floor
