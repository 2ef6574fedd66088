"""`tour run` flies in a real window (Xvfb, xdotool): a key jumps from one
node with depth to the next, frames between the two views show the flight,
and with no further input the window rests on the static view of the target."""

import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from PIL import ImageGrab

import tour
from depth_rooms import room_tour
from test_run_e2e import display, xdotool  # noqa: F401 - the Xvfb fixture
from test_run_feel import SIZE, chrome_mask, psnr, snapshot

pytestmark = pytest.mark.slow

#: PSNR against the static view of b from which the window counts as resting on it, dB.
REST = 45


def test_a_key_flies_to_the_target_and_rests_on_its_static_view(display, tmp_path):
    path = room_tour(tmp_path / "room", n=256)
    want = {n: snapshot(path, tmp_path, n, yaw=60) for n in "ab"}
    env = dict(os.environ, DISPLAY=display, PYTHONPATH=str(Path(tour.__file__).parent.parent))
    proc = subprocess.Popen([sys.executable, "-m", "tour", "run", str(path), "--size",
                             f"{SIZE[0]}x{SIZE[1]}"], cwd=tmp_path, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        wid = xdotool(env, "search", "--sync", "--name", "tour: Box room - a$").split()[0]
        geo = dict(kv.split("=") for kv in xdotool(env, "getwindowgeometry", "--shell", wid).split())
        x, y = int(geo["X"]), int(geo["Y"])
        box = (x, y, x + int(geo["WIDTH"]), y + int(geo["HEIGHT"]))
        grab = lambda: np.asarray(ImageGrab.grab(bbox=box, xdisplay=display).convert("RGB"))  # noqa: E731
        xdotool(env, "mousemove", "--window", wid, 20, 60)
        time.sleep(1.5)
        mask = chrome_mask(grab(), want["a"])
        assert psnr(grab(), want["a"], mask) >= 35
        t0 = time.perf_counter()
        xdotool(env, "key", "1")
        shots = []
        while time.perf_counter() - t0 < 4.0:
            shots.append((time.perf_counter() - t0, grab()))
        scores = [(t, psnr(img, want["a"], mask), psnr(img, want["b"], mask)) for t, img in shots]
        between = [s for s in scores if s[1] < 30 and s[2] < 30]
        # The static view is drawn exactly (it reads inf); the flight's last
        # frames, the eye a few cm short of b, read 30-35 dB (parallax, the
        # meshes' split edges), so arriving means reaching REST.
        arrived = next((t for t, _, b in scores if b >= REST), None)
        print(f"{len(shots)} captures; {len(between)} between the two views; "
              f"the static view of b from {arrived} s")
        assert between, scores                       # it flew: frames that are neither view
        assert arrived is not None and arrived <= 2.5, scores
        assert min(b for t, _, b in scores if t >= arrived) >= REST, scores   # and stays
        xdotool(env, "key", "q")
        proc.wait(30)
        assert proc.returncode == 0, proc.stderr.read()
    finally:
        if proc.poll() is None:
            proc.kill()
        proc.communicate()
