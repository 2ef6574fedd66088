"""The fly transition and measuring, on a box room traced analytically
(depth_rooms.py): mid-flight frames against the exact view from the midpoint
eye, the flight's ends, its timing rules, and distances through Viewer.measure.

Mid-flight frames are checked on the demo house too (slow): there the
reference is a bake of a node at the midpoint eye of each pair, viewed
through CubeMap.view; tests/assets/midflight/README.md says how they were
made (tools/midpoint_tour.py).
"""

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import tour
from depth_rooms import EYES, ROOM, room_tour, trace, view
from tour.viewer import Viewer

SIZE = (640, 360)
VIEWS = [(60, -10), (20, 0), (100, -20), (60, 20), (200, -15)]
ROOT = Path(__file__).resolve().parents[1]
#: Nodes ``A_B`` at the midpoint eye of the demo's linked nodes A and B.
MIDPOINTS = Path(__file__).parent / "assets" / "midflight" / "tour.yaml"


@pytest.fixture(scope="module")
def room(tmp_path_factory):
    return room_tour(tmp_path_factory.mktemp("room"))


def psnr(a, b) -> float:
    mse = ((a.astype(float) - b.astype(float)) ** 2).mean()
    return float("inf") if mse == 0 else 10 * np.log10(255 ** 2 / mse)


def unseen(a, b, yaw, pitch) -> float:
    """The share of the midpoint view that neither eye sees (analytic): a
    surface point hidden from both, or sky where both see a wall."""
    from tour import geometry as g

    ea, eb = np.asarray(EYES[a]), np.asarray(EYES[b])
    mid = (ea + eb) / 2
    d = g.view_directions(*SIZE, yaw, pitch, 0.0, 90.0)
    d = d / np.linalg.norm(d, axis=-1, keepdims=True)
    t, _ = trace(mid, d)
    sky = ~np.isfinite(t)
    p = mid + d * np.where(sky, 0.0, t)[..., None]
    seen = np.zeros(t.shape, bool)
    for eye in (ea, eb):
        to = p - eye
        dist = np.linalg.norm(to, axis=-1)
        back, _ = trace(eye, to / dist[..., None])
        seen |= np.where(sky, ~np.isfinite(trace(eye, d)[0]), np.abs(back - dist) < 0.02 * dist)
    return float((~seen).mean())


def unseen_baked(house, mid, a, b, yaw, pitch, tolerance=0.03) -> float:
    """The share of the midpoint view that neither eye sees, from depth: the
    surface point behind each pixel of the midpoint bake's depth, looked up
    in A's and B's depth (within ``tolerance``, relative); sky where both
    see a surface. An estimate: the depth faces are coarse (128² here)."""
    from tour import geometry as g

    eyes = [np.asarray(house.eye(n)) for n in (a, b)]
    depths = [house.nodes[n].load_depth() for n in (a, b)]
    m = np.asarray(mid.eye(f"{a}_{b}"))
    d = g.view_directions(*SIZE, yaw, pitch, 0.0, 90.0)
    d = d / np.linalg.norm(d, axis=-1, keepdims=True)
    t = mid.nodes[f"{a}_{b}"].load_depth().sample(d, "nearest")
    sky = ~np.isfinite(t)
    p = m + d * np.where(sky, 0.0, t)[..., None]
    seen = np.zeros(t.shape, bool)
    for eye, depth in zip(eyes, depths):
        to = p - eye
        dist = np.linalg.norm(to, axis=-1)
        back = depth.sample(to / np.maximum(dist, 1e-9)[..., None], "nearest")
        seen |= np.where(sky, ~np.isfinite(depth.sample(d, "nearest")),
                         np.abs(back - dist) < tolerance * dist)
    return float((~seen).mean())


def assert_mid_flight_frames_beat_the_cross_fade(t, pairs, reference, unseen_share):
    """For each pair and view: the flight's frame at T = 0.5 against
    ``reference(a, b, yaw, pitch)`` (PSNR, and that of the cross-fade of the
    two end views), and the share of its pixels that neither node's mesh
    covers; printed, then held to a gain of 3 dB and holes of at most 1 %
    beyond ``unseen_share(a, b, yaw, pitch)``."""
    from tour.export.snapshot import _look, offscreen_viewer
    from tour.viewer.flight import frame_toward

    rows = []
    with offscreen_viewer(t, SIZE, pairs[0][0], transition="fly") as v:
        for a, b in pairs:
            for yaw, pitch in VIEWS:
                ends = [_look(v, n, dict(yaw=yaw, pitch=pitch, fov=90.0)).astype(float)
                        for n in (a, b)]
                _look(v, a, dict(yaw=yaw, pitch=pitch, fov=90.0))
                mid = frame_toward(v, b, 0.5, stay=True)
                hole_share = float(v.flight.holes().mean())
                v.flight.finish()
                ref = reference(a, b, yaw, pitch)
                rows.append((f"{a}>{b}", yaw, pitch, psnr(mid, ref),
                             psnr((ends[0] + ends[1]) / 2, ref), hole_share,
                             unseen_share(a, b, yaw, pitch)))
    width = max(len(r[0]) for r in rows)
    print(f"\n{'pair':{width}}  yaw pitch  flight dB  cross-fade dB   gain   holes  unseen")
    for pair, yaw, pitch, fly, fade, holes, allowed in rows:
        print(f"{pair:{width}} {yaw:4} {pitch:5}  {fly:9.2f}  {fade:13.2f}  {fly - fade:5.2f}  "
              f"{holes:6.2%}  {allowed:6.2%}")
    gains = [r[3] - r[4] for r in rows]
    print(f"gain: min {min(gains):.2f} dB, mean {np.mean(gains):.2f} dB, "
          f"{sum(x < 3.0 for x in gains)} of {len(gains)} views under 3 dB; "
          f"holes beyond the unseen: max {max(r[5] - r[6] for r in rows):.2%}")
    short = [f"{pair} {yaw}/{pitch}" for pair, yaw, pitch, fly, fade, _, _ in rows if fly - fade < 3.0]
    holed = [f"{pair} {yaw}/{pitch}" for pair, yaw, pitch, *_, holes, allowed in rows
             if holes > allowed + 0.01]
    assert not short and not holed, f"gain under 3 dB: {short}; holes over 1 % beyond the unseen: {holed}"


def test_mid_flight_frames_beat_the_cross_fade_and_leave_few_holes(room):
    # Holes allowed: 1 % beyond what neither eye can see (the room's pillar
    # hides a side of the table).
    assert_mid_flight_frames_beat_the_cross_fade(
        tour.load(room), [("a", "b"), ("a", "c"), ("b", "a")],
        lambda a, b, yaw, pitch: view((np.array(EYES[a]) + EYES[b]) / 2, yaw, pitch, 90.0, SIZE),
        unseen)


@pytest.mark.slow
def test_mid_flight_frames_in_the_demo_house_beat_the_cross_fade():
    house, mid = tour.load(ROOT / "tours" / "house.yaml"), tour.load(MIDPOINTS)
    pairs = [tuple(n.split("_")) for n in mid.nodes]
    for a, b in pairs:
        assert b in house.neighbours(a), f"{a} and {b} are not linked"
        assert np.allclose(mid.eye(f"{a}_{b}"), np.add(house.eye(a), house.eye(b)) / 2)
    assert len(pairs) >= 6 and all(sum(a.startswith(f) for a, _ in pairs) >= 2
                                   for f in ("floor0-", "floor1-"))
    # Holes allowed: 1 % beyond what neither eye sees, from the depth of
    # the midpoint bake and of both nodes.
    assert_mid_flight_frames_beat_the_cross_fade(
        house, pairs,
        lambda a, b, yaw, pitch: mid.nodes[f"{a}_{b}"].load_cube().view(yaw, pitch, 0.0, 90.0, SIZE),
        lambda a, b, yaw, pitch: unseen_baked(house, mid, a, b, yaw, pitch))


def test_a_flight_starts_on_the_view_at_a_and_ends_on_the_view_at_b(room):
    look = dict(yaw=70.0, pitch=-5.0, fov=80.0, size=(320, 180))
    a = tour.snapshot(room, node="a", **look)
    b = tour.snapshot(room, node="b", **look)
    assert np.array_equal(tour.snapshot(room, node="a", toward="b", at=0.0, **look), a)
    assert np.array_equal(tour.snapshot(room, node="a", toward="b", at=1.0, **look), b)
    mid = tour.snapshot(room, node="a", toward="b", at=0.5, **look)
    assert psnr(mid, a) < 30 and psnr(mid, b) < 30


def test_the_viewer_flies_then_rests_on_the_static_view_of_the_target(room):
    t = tour.load(room)
    still = Viewer(t, size=SIZE, offscreen=True, node="b", transition="none")
    still.look(yaw=60.0, pitch=0.0)
    still.settle()
    want = still.screenshot()
    still.close()
    v = Viewer(t, size=SIZE, offscreen=True, transition="fly")
    try:
        v.look(yaw=60.0, pitch=0.0)
        v.settle()
        v.render()
        v.goto("b")
        assert v.flight.flying and v.moving
        frames = 0
        while v.moving and frames < 500:
            v.render()
            frames += 1
        assert not v.moving and frames > 1
        v.settle()
        assert np.array_equal(v.screenshot(), want)
    finally:
        v.close()


def test_flight_time_follows_the_distance_and_turns_come_first(room):
    from tour.viewer.flight import flight_seconds

    assert flight_seconds(0.0) == pytest.approx(0.3)
    assert flight_seconds(2.0) == pytest.approx(0.6)
    assert flight_seconds(100.0) == pytest.approx(1.2)
    t = tour.load(room)
    v = Viewer(t, size=SIZE, offscreen=True, transition="fly")
    try:
        bearing = math.degrees(math.atan2(EYES["b"][0] - EYES["a"][0], EYES["b"][1] - EYES["a"][1]))
        v.look(yaw=bearing + 40.0, pitch=0.0)        # within 60°: the view is kept
        v.goto("b", turn=True)
        assert v.flight.turn is None
        v.settle()
        assert v.state.yaw == pytest.approx(bearing + 40.0)
        v.goto("a")
        v.settle()
        v.look(yaw=bearing + 150.0, pitch=0.0)       # far off: it turns to face b first
        v.goto("b", turn=True)
        assert v.flight.turn is not None and v.flight.turn[2] <= 0.3
        v.settle()
        assert v.state.yaw == pytest.approx(bearing, abs=1e-6)
        v.goto("a")
        v.settle()
        v.look(yaw=bearing + 150.0, pitch=0.0)       # the API's goto keeps the view
        v.goto("b")
        assert v.flight.turn is None
        v.settle()
        v.goto("a")
        v.settle()
        v.look(yaw=bearing + 150.0, pitch=0.0)
        v.press("1")                                  # a key (link 1 is b) turns
        assert v.state.node == "b"
        assert v.flight.turn is not None and v.flight.turn[2] <= 0.3
        v.settle()
        assert v.state.yaw == pytest.approx(bearing, abs=1e-6)
    finally:
        v.close()


def test_a_key_during_a_flight_finishes_it_then_acts(room):
    v = Viewer(tour.load(room), size=SIZE, offscreen=True, transition="fly")
    try:
        v.look(yaw=60.0)
        v.render()
        v.goto("b")
        v.render()
        assert v.flight.active
        v.press("Right")
        assert not v.flight.active and v.state.node == "b"
        assert v.state.yaw == pytest.approx(65.0)
        assert v.scene.overlay.GetDraw()                 # the hotspots are back
    finally:
        v.close()


def test_without_depth_a_jump_fades_after_the_same_turn(tmp_path):
    path = room_tour(tmp_path, n=64, with_depth=False)
    v = Viewer(tour.load(path), size=SIZE, offscreen=True, transition="fly")
    try:
        v.look(yaw=-120.0)
        v.render()
        v.goto("b", turn=True)
        assert not v.flight.flying and v.flight.turn is not None and v.scene.fade.active
        assert v.scene.fade.opacity() == 0.0             # the fade waits for the turn
        v.settle()
        assert not v.moving
    finally:
        v.close()


# --- measuring -----------------------------------------------------------


def _hit(eye, v, x, y):
    """The analytic surface point under a window pixel of viewer v."""
    from tour.viewer.camera import pixel_direction

    d = pixel_direction(v.scene.look, *v.size, x, y)
    d = d / np.linalg.norm(d)
    t, _ = trace(eye, d[None])
    return np.asarray(eye) + d * t[0]


def test_measuring_the_box_room_wall_to_wall_floor_to_ceiling_and_across(room):
    t = tour.load(room)
    v = Viewer(t, size=SIZE, offscreen=True, transition="none")
    try:
        w, h = SIZE
        v.look(yaw=90.0, pitch=0.0, fov=120.0)       # north wall at the left, south at the right
        north, south = v.point_at(2, h * 0.3), v.point_at(w - 3, h * 0.3)
        print(f"\nnorth {north}, south {south}")
        assert abs(north[1] - south[1]) == pytest.approx(ROOM[1], rel=0.01)
        v.look(yaw=0.0, pitch=0.0, fov=120.0)         # ceiling at the top, floor at the bottom
        top, bottom = v.point_at(w / 2, 2), v.point_at(w / 2, h - 3)
        assert abs(top[2] - bottom[2]) == pytest.approx(ROOM[2], rel=0.01)
        cases = [((2, h * 0.3), (w - 3, h * 0.3), 90.0), ((w / 2, 2), (w / 2, h - 3), 0.0),
                 ((40, 30), (w - 50, h - 40), 250.0), ((w / 3, h / 2), (w * 0.8, h * 0.9), 160.0)]
        for p1, p2, yaw in cases:
            v.look(yaw=yaw, pitch=0.0, fov=120.0)
            want = float(np.linalg.norm(_hit(EYES["a"], v, *p1) - _hit(EYES["a"], v, *p2)))
            got = v.measure(p1, p2)
            print(f"yaw {yaw}: measured {got:.4f} m, exact {want:.4f} m")
            assert got == pytest.approx(want, rel=0.01)
    finally:
        v.close()


def test_point_at_the_sky_through_the_window_is_none(room):
    t = tour.load(room)
    v = Viewer(t, size=SIZE, offscreen=True, node="b", transition="none")
    try:
        ex, ey, ez = EYES["b"]
        window_centre = np.array([ROOM[0], 2.0, 1.5])
        yaw = math.degrees(math.atan2(window_centre[0] - ex, window_centre[1] - ey))
        pitch = math.degrees(math.atan2(window_centre[2] - ez, math.hypot(*(window_centre[:2] - (ex, ey)))))
        v.look(yaw=yaw, pitch=pitch, fov=60.0)
        assert v.point_at(SIZE[0] / 2, SIZE[1] / 2) is None
        assert v.measure((SIZE[0] / 2, SIZE[1] / 2), (10, SIZE[1] - 10)) == math.inf
        assert v.point_at(10, SIZE[1] - 10) is not None   # the wall below the window
    finally:
        v.close()


def test_m_then_two_clicks_shows_the_distance_and_escape_ends_it(room):
    v = Viewer(tour.load(room), size=SIZE, offscreen=True, transition="none")
    try:
        v.look(yaw=0.0, pitch=0.0, fov=120.0)
        v.press("m")
        assert v.measuring.active
        v.click(SIZE[0] / 2, 2)
        v.click(SIZE[0] / 2, SIZE[1] - 3)
        shown = v.measuring.text.GetInput()
        assert shown == f"{v.measure((SIZE[0] / 2, 2), (SIZE[0] / 2, SIZE[1] - 3)):.2f} m"
        assert v.measuring.actor.GetVisibility()
        v.press("Escape")
        assert not v.measuring.active and not v.state.closed
        assert not v.measuring.actor.GetVisibility()
        v.click(SIZE[0] / 2, SIZE[1] / 2, "right")
        labels = [label for label, _ in v.scene.menu.items]
        assert "Measure" in labels
        v.click(*v.scene.menu.item_centre(labels.index("Measure")))
        assert v.measuring.active
    finally:
        v.close()


def test_snapshot_toward_refuses_a_bad_fraction_in_one_line(room, tmp_path):
    r = subprocess.run([sys.executable, "-m", "tour", "snapshot", str(room), "--node", "a",
                        "--toward", "b", "--at", "1.5", "-o", str(tmp_path / "x.png")],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and "--at 1.5" in r.stderr
    assert not (tmp_path / "x.png").exists()


def test_a_snapshot_toward_a_node_without_depth_is_the_fade_blend(tmp_path):
    path = room_tour(tmp_path, n=64, with_depth=False)
    look = dict(yaw=70.0, pitch=0.0, size=(160, 90))
    a = tour.snapshot(path, node="a", **look).astype(float)
    b = tour.snapshot(path, node="b", **look).astype(float)
    mid = tour.snapshot(path, node="a", toward="b", at=0.25, **look).astype(float)
    assert np.abs(mid - (0.75 * a + 0.25 * b)).max() <= 1.0
