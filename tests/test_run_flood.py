"""`tour run` in a real window under Xvfb, flooded: hundreds of keys, clicks,
drags and wheel clicks sent with no delay, a narrow view of large faces from
a small cache, then q. The window must quit cleanly (exit 0, no signal) and
print nothing: no traceback from the render loop or a VTK callback."""

import os
import random
import subprocess
import sys
from pathlib import Path

import pytest

import tour
from tour.tourfile import save
from test_run_e2e import display, xdotool  # noqa: F401 - the Xvfb fixture

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "bench"))

import soak_viewer  # noqa: E402

pytestmark = pytest.mark.slow

#: Keys that keep the aperture (the narrow view is the point): no zoom, no reset.
KEYS = ["Right", "Left", "Up", "Down", "c", "p", "h", "F", "Prior", "Next"]
JUMPS = ["1", "2", "BackSpace"]


def flood(rng, n, w, h):
    """xdotool arguments: n input events (keys, drags, pointer moves), 1 in
    25 a jump, none changing the aperture."""
    args = []
    for _ in range(n):
        r = rng.random()
        if r < 0.04:
            args += ["key", "--delay", "0", rng.choice(JUMPS)]
        elif r < 0.75:
            args += ["key", "--delay", "0", rng.choice(KEYS)]
        elif r < 0.9:
            x, y = rng.randrange(w), rng.randrange(h)
            args += ["mousemove", "--window", "%1", x, y, "mousedown", 1,
                     "mousemove", "--window", "%1", min(w - 1, x + 40), y, "mouseup", 1]
        else:
            args += ["mousemove", "--window", "%1", rng.randrange(w), rng.randrange(h)]
    return args


def test_quitting_during_a_flood_of_input_is_clean(display, tmp_path):  # noqa: F811
    path = save(soak_viewer.write_tour(tmp_path / "tour", n=1024, nodes=4),
                tmp_path / "tour" / "tour.yaml")
    env = dict(os.environ, DISPLAY=display, PYTHONPATH=str(Path(tour.__file__).parent.parent))
    proc = subprocess.Popen([sys.executable, "-m", "tour", "run", str(path), "--size", "640x360",
                             "--fov", "20", "--cache-mb", "16"], cwd=tmp_path, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        window = xdotool(env, "search", "--sync", "--name", "^tour: Soak").split()[0]
        rng = random.Random(0)
        # "%1" is the window found by search, in xdotool's chained commands.
        for _ in range(3):
            xdotool(env, "search", "--name", "^tour: Soak", *flood(rng, 150, 640, 360))
        xdotool(env, "key", "--window", window, "s", "q")   # s: proof the flood was read
        out, err = proc.communicate(timeout=240)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 0, (proc.returncode, err[-3000:])
    assert err == "" and out == "", err[-3000:]
    assert len(list(tmp_path.glob("*.png"))) == 1
