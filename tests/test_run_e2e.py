"""`tour run` as a person uses it: a real window under Xvfb, keys and clicks
sent with xdotool, a snapshot saved with `s`, the window closed with `q`."""

import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import tour
from tour.viewer import Viewer
from viewer_tours import which_node, write_tour
from xdisplay import display  # noqa: F401  (the fixture)

pytestmark = pytest.mark.slow

SIZE = (640, 360)


def xdotool(env, *args):
    if not shutil.which("xdotool"):
        pytest.fail("needs xdotool: apt-get install xdotool")
    return subprocess.run(["xdotool", *map(str, args)], env=env, check=True,
                          capture_output=True, text=True, timeout=30).stdout


def press(env, window, key, proc, seconds=5.0):
    """Send ``key`` to ``window`` as a person presses it again when nothing
    happens: just after the window is made, fitted or a jump, X can answer
    BadWindow to the event for a moment (X_SendEvent; seen on 93cd231 too)."""
    end = time.monotonic() + seconds
    while True:
        r = subprocess.run(["xdotool", "key", "--window", str(window), key], env=env,
                           capture_output=True, text=True, timeout=30)
        if r.returncode == 0 or proc.poll() is not None:
            return
        if time.monotonic() > end:
            raise AssertionError(f"xdotool key {key} to window {window} failed: {r.stderr.strip()}")
        time.sleep(0.1)


def wait_for(env, title, seconds=60):
    """Block until the viewer's window title says it shows ``title``'s node
    (the viewer names the node in its title): no fixed sleeps that a loaded
    machine outruns."""
    subprocess.run(["xdotool", "search", "--sync", "--name", title], env=env, check=True,
                   capture_output=True, timeout=seconds)


def wait_for_file(folder, seconds=60):
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        found = [p for p in folder.iterdir() if p.suffix == ".png"]
        if found:
            return found
        time.sleep(0.1)
    raise AssertionError(f"no snapshot appeared in {folder} within {seconds} s")


def test_click_through_the_tour_snapshot_and_quit(display, tmp_path):
    path = write_tour(tmp_path / "house", n=128, two_floors=True)
    # Where things are drawn, from the same scene offscreen (same size, same layout).
    ghost = Viewer(tour.load(path), size=SIZE, offscreen=True, transition="none")
    plan_b = ghost.plan_pixel("b")
    ghost.goto("b")
    ghost.look(yaw=0, pitch=-15)
    hotspot_c = ghost.hotspot_pixel("c")
    ghost.goto("c")
    ghost.settle()
    expected = ghost.screenshot()
    ghost.close()

    env = dict(os.environ, DISPLAY=display, PYTHONPATH=str(Path(tour.__file__).parent.parent))
    shots = tmp_path / "shots"
    shots.mkdir()
    proc = subprocess.Popen([sys.executable, "-m", "tour", "run", str(path), "--transition", "none",
                             "--size", f"{SIZE[0]}x{SIZE[1]}"], cwd=shots, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        try:
            window = xdotool(env, "search", "--sync", "--name", "tour: Test house - a$").split()[0]
        except subprocess.TimeoutExpired:
            proc.kill()
            raise AssertionError(f"no window; tour run said: {proc.communicate()[1]}") from None
        time.sleep(1.0)                                       # first frame

        def click(x, y):
            xdotool(env, "mousemove", "--window", window, int(round(x)), int(round(y)))
            time.sleep(0.2)
            xdotool(env, "click", 1)
            time.sleep(0.8)

        def keys(*names):
            for k in names:
                xdotool(env, "key", k)
                time.sleep(0.15)

        click(*plan_b)                                        # the plan inset: a -> b
        wait_for(env, "tour: Test house - b$")
        keys("v", "0", "space", "minus", "1", "5", "Return")  # look north, 15° down
        time.sleep(0.5)
        click(*hotspot_c)                                     # the hotspot: b -> c
        wait_for(env, "tour: Test house - c$")
        keys("s")
        wait_for_file(shots)
        time.sleep(0.5)
        keys("q")
        out, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 0, err
    saved = sorted(p.name for p in shots.iterdir())
    assert saved == ["c_yaw+000.0_pitch-15.0_fov090.0.png"], (saved, err)
    image = np.asarray(Image.open(shots / saved[0]))
    assert image.shape == (SIZE[1], SIZE[0], 3)
    assert which_node(image) == "c"
    # What the window saved is what the offscreen scene draws for that state.
    mse = ((image.astype(float) - expected) ** 2).mean()
    assert mse <= 255 ** 2 / 10 ** 4, mse                    # PSNR ≥ 40 dB


@pytest.mark.slow
def test_a_window_larger_than_the_screen_is_fitted_to_it_with_a_notice(display, tmp_path):
    path = write_tour(tmp_path / "house", n=32)
    env = dict(os.environ, DISPLAY=display, PYTHONPATH=str(Path(tour.__file__).parent.parent))
    proc = subprocess.Popen([sys.executable, "-m", "tour", "run", str(path), "--transition",
                             "none", "--size", "3200x2000"], cwd=tmp_path, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        window = xdotool(env, "search", "--sync", "--name", "tour: Test house - a$").split()[0]
        geometry = xdotool(env, "getwindowgeometry", window)
        w, h = map(int, geometry.split("Geometry:")[1].split()[0].split("x"))
        assert (w, h) == (1472, 920), geometry      # 1600x1000 less 80 px, shape kept
        press(env, window, "q", proc)
        _, stderr = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 0
    assert stderr == ("tour run: a 3200x2000 window does not fit the 1600x1000 screen; "
                      "opening it at 1472x920\n"), stderr
