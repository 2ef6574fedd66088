"""`tour run` at a dollhouse, as a person uses it: a real window under Xvfb,
the model dragged round with xdotool, a room's hotspot clicked, and the
viewer arrives at that room's node."""

import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

import tour
from scene_models import walls_model
from test_run_e2e import display, press, wait_for, xdotool  # noqa: F401  (the fixture)
from tour.bake import bake
from tour.bake.objects import bake_object
from tour.viewer import Viewer
from tour.viewer.object_node import DRAG_PIXELS

pytestmark = pytest.mark.slow

SIZE = (640, 480)


@pytest.fixture(scope="module")
def dollhouse(tmp_path_factory):
    folder = tmp_path_factory.mktemp("house")
    walls = walls_model(folder / "walls.obj")
    path = bake(walls, folder / "out", grid=1.5, size=32, workers=1, progress=False)
    bake_object(walls, folder / "out", "dollhouse", columns=12, rows=3, tilt=(60, -20),
                size=(480, 360), cut=2.0, workers=1, progress=False)
    return path


def test_drag_the_dollhouse_and_click_into_a_room(display, dollhouse, tmp_path):
    drag = 3 * DRAG_PIXELS + DRAG_PIXELS // 2            # three frames round
    start = (200, 300)
    ghost = Viewer(tour.load(dollhouse), size=SIZE, offscreen=True, node="dollhouse",
                   transition="none")
    try:
        ghost.drag(start, (start[0] + drag, start[1]))
        assert ghost.state.frame == (3, 1)
        spots = ghost.scene.objects.spots(SIZE)
        # a spot the plan inset does not cover
        target, x, y = next(s for s in spots if not ghost.scene.plan.contains(s[1], s[2]))
    finally:
        ghost.close()

    env = dict(os.environ, DISPLAY=display, PYTHONPATH=str(Path(tour.__file__).parent.parent))
    proc = subprocess.Popen([sys.executable, "-m", "tour", "run", str(dollhouse),
                             "--node", "dollhouse", "--transition", "none",
                             "--size", f"{SIZE[0]}x{SIZE[1]}"], cwd=tmp_path, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        try:
            window = xdotool(env, "search", "--sync", "--name",
                             "tour: walls - dollhouse$").split()[0]
        except subprocess.TimeoutExpired:
            proc.kill()
            raise AssertionError(f"no window; tour run said: {proc.communicate()[1]}") from None
        time.sleep(1.0)
        xdotool(env, "mousemove", "--window", window, *start)
        time.sleep(0.2)
        xdotool(env, "mousedown", 1)
        for k in range(1, 8):                              # a hand's drag, in steps
            xdotool(env, "mousemove", "--window", window, start[0] + drag * k // 7, start[1])
            time.sleep(0.05)
        time.sleep(0.2)
        xdotool(env, "mouseup", 1)
        time.sleep(0.5)
        xdotool(env, "mousemove", "--window", window, int(round(x)), int(round(y)))
        time.sleep(0.2)
        xdotool(env, "click", 1)
        wait_for(env, f"tour: walls - {target}$")
        press(env, window, "q", proc)    # X may answer BadWindow just after the jump
        _, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 0, err
