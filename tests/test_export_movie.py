"""`tour snapshot` (rectilinear) and `tour movie`: what the viewer shows,
headless, on direction-coloured rooms (every frame decodes to where it looks)."""

import subprocess
import sys

import imageio_ffmpeg
import numpy as np
import pytest
from PIL import Image

import tour
from scene_models import psnr
from directions import angle
from tours import decode, make_tour, node_of
from tour import geometry as g
from tour.export.movie import plan_frames


@pytest.fixture(scope="module")
def tour_path(tmp_path_factory):
    return make_tour(tmp_path_factory.mktemp("movie"), count=3, n=128)


def test_snapshot_equals_the_viewers_screenshot_of_the_same_state(tour_path):
    t = tour.load(tour_path)
    shot = tour.snapshot(t, node="n1", yaw=30, pitch=-10, roll=5, fov=70, size=(320, 180),
                         overlays=True)
    v = tour.Viewer(t, size=(320, 180), offscreen=True, transition="none")
    try:
        v.goto("n1")
        v.settle()
        v.look(yaw=30, pitch=-10, roll=5, fov=70)
        assert psnr(shot, v.screenshot()) >= 60  # the same scene: identical here
    finally:
        v.close()


def test_rectilinear_snapshot_matches_the_cpu_reprojection(tour_path):
    t = tour.load(tour_path)
    shot = tour.snapshot(t, node="n2", yaw=-60, pitch=20, fov=80, size=(320, 180))
    cpu = t.node("n2").load_cube().view(yaw=-60, pitch=20, fov=80, size=(320, 180))
    assert psnr(shot, cpu) >= 62  # 64.8 dB here; half a texel off scores 56


def test_a_pan_has_one_frame_per_tick_and_turns_once():
    from tour.model import Node, Tour

    t = Tour("t", {"a": Node("a", 0, 0)}, "a")
    frames = plan_frames(t, node="a", turns=1, seconds=2, fps=15, view={"yaw": 10})
    assert len(frames) == 30
    assert frames[0][1]["yaw"] == 10 and frames[15][1]["yaw"] == pytest.approx(190)


def test_a_walk_turns_toward_each_next_node_then_fades(tour_path):
    t = tour.load(tour_path)
    frames = plan_frames(t, path="n0,n1,n2", turns=1, seconds=4, fps=10, view={"yaw": 0})
    nodes = [f[0] for f in frames]
    assert nodes[0] == "n0" and nodes[-1] == "n2"
    # n1 lies due east of n0: the walk turns to yaw 90 before it fades across.
    first_fade = next(i for i, f in enumerate(frames) if f[2] is not None)
    assert frames[first_fade][1]["yaw"] == pytest.approx(90)
    assert 0 < frames[first_fade][2][1] < 1


@pytest.mark.slow
def test_mp4_has_the_frames_size_and_duration_asked_and_starts_at_the_snapshot(tour_path, tmp_path):
    out = tmp_path / "pan.mp4"
    r = subprocess.run([sys.executable, "-m", "tour", "movie", str(tour_path), "--node", "n0",
                        "--seconds", "2", "--fps", "12", "--size", "320x180", "-o", str(out)],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    reader = imageio_ffmpeg.read_frames(str(out))
    meta = next(reader)
    frames = [np.frombuffer(f, np.uint8).reshape(180, 320, 3) for f in reader]
    assert len(frames) == 24 and meta["size"] == (320, 180)
    assert meta["fps"] == pytest.approx(12)
    assert meta["duration"] == pytest.approx(2.0, abs=0.1)
    start = tour.snapshot(str(tour_path), node="n0", size=(320, 180))
    assert psnr(frames[0], start) >= 35  # H.264 is lossy


def test_png_frames_start_exactly_at_the_snapshot(tour_path, tmp_path):
    out = tmp_path / "frames"
    path = tour.movie(str(tour_path), str(out) + "/", node="n1", seconds=1, fps=6,
                      size=(160, 90), view={"yaw": 45})
    names = sorted(p.name for p in path.iterdir())
    assert names == [f"{k:06d}.png" for k in range(1, 7)]
    first = np.asarray(Image.open(path / names[0]).convert("RGB"))
    start = tour.snapshot(str(tour_path), node="n1", yaw=45, size=(160, 90))
    assert np.array_equal(first, start)


def looks_along(frame, yaw, pitch=0.0, fov=90.0) -> float:
    """Median angle in degrees between a frame's decoded directions and the view's."""
    h, w = frame.shape[:2]
    d, _ = decode(frame)
    return float(np.degrees(np.median(angle(d, g.view_directions(w, h, yaw, pitch, 0, fov)))))


def test_a_pan_turns_once_clockwise_through_the_frames(tour_path, tmp_path):
    path = tour.movie(str(tour_path), str(tmp_path / "f") + "/", node="n1", seconds=1, fps=4,
                      size=(96, 72), view={"yaw": 10, "pitch": 0, "fov": 70})
    frames = [np.asarray(Image.open(p).convert("RGB")) for p in sorted(path.iterdir())]
    for k, frame in enumerate(frames):  # yaw 10, 100, 190, 280
        assert looks_along(frame, 10 + 90 * k, fov=70) < 0.5, k
        assert node_of(frame) == 1


def test_movie_path_from_the_command_line_walks_along_the_nodes(tour_path, tmp_path):
    out = tmp_path / "walk"
    r = subprocess.run([sys.executable, "-m", "tour", "movie", str(tour_path), "--path",
                        "n0,n1,n2", "--seconds", "2", "--fps", "6", "--size", "64x48",
                        "--yaw", "0", "-o", str(out) + "/"], capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stderr
    frames = [np.asarray(Image.open(p).convert("RGB")) for p in sorted(out.iterdir())]
    nodes = [node_of(f) for f in frames]
    assert nodes[0] == 0 and nodes[-1] == 2 and 1 in nodes, nodes
    assert nodes == sorted(nodes)           # forward along the path, never back
    assert looks_along(frames[0], 0) < 1.0  # starts at the view asked for (half a pixel)
    assert looks_along(frames[-1], 90) < 1.0  # and ends facing along the walk (east)


def test_gif_keeps_the_duration(tour_path, tmp_path):
    path = tour.movie(str(tour_path), tmp_path / "pan.gif", node="n0", seconds=1, fps=7,
                      size=(96, 54))
    with Image.open(path) as gif:
        delays = []
        for k in range(gif.n_frames):
            gif.seek(k)
            delays.append(gif.info["duration"])
    assert len(delays) == 7 and sum(delays) == 1000


def test_bad_movie_output_is_one_line_and_writes_nothing(tour_path, tmp_path):
    r = subprocess.run([sys.executable, "-m", "tour", "movie", str(tour_path), "--node", "n0",
                        "-o", str(tmp_path / "pan.avi")], capture_output=True, text=True)
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1
    assert "Traceback" not in r.stderr and list(tmp_path.iterdir()) == []


def test_ctrl_c_during_rendering_waits_for_the_check_between_frames():
    """VTK ends the process on a KeyboardInterrupt inside a Python observer it
    calls; inside DeferredInterrupt a real SIGINT is only noted, then raised by
    check() (or at the block's end), and the handler before it comes back."""
    import os
    import signal

    from tour.render_window import DeferredInterrupt

    before = signal.getsignal(signal.SIGINT)
    with pytest.raises(KeyboardInterrupt):
        with DeferredInterrupt() as ctrl_c:
            os.kill(os.getpid(), signal.SIGINT)   # handled here, not by pytest
            assert ctrl_c.pending                  # noted, nothing raised yet
            ctrl_c.check()
    assert signal.getsignal(signal.SIGINT) is before
    with DeferredInterrupt() as ctrl_c:
        ctrl_c.check()                             # nothing pending: no interrupt


def test_a_walk_between_nodes_with_depth_flies_every_frame_as_the_snapshot_of_that_moment(tmp_path):
    from depth_rooms import room_tour
    from tour.export.movie import movie_frames

    t = tour.load(room_tour(tmp_path / "room", n=64))
    size = (64, 48)
    walk = dict(path="a,b", turns=1, seconds=4, fps=10, view={"yaw": 0, "fov": 80})
    steps = plan_frames(t, **walk)
    fly = [i for i, s in enumerate(steps) if s[2] is not None and s[2][2:] == ("fly",)]
    assert len(fly) >= 4
    frames = list(movie_frames(t, size=size, **walk))
    assert len(frames) == len(steps)
    for i in fly:
        node, v, (before, at, _) = steps[i]
        want = tour.snapshot(t, node=before, toward=node, at=at, size=size, **v)
        assert psnr(frames[i], want) >= 40, (i, at)
    # the eye moves: no two frames of the flight alike
    assert all(np.abs(frames[i].astype(int) - frames[j]).mean() > 0.5 for i, j in zip(fly, fly[1:]))
