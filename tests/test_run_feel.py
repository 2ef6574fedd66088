"""How `tour run` feels in a real window under Xvfb (xdotool input, window
captures): every jump ends on the destination's still frame with no further
input, and a held key stops turning as soon as it is let go, on a loaded
machine too."""

import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from PIL import ImageGrab

import tour
from burners import cpu_burners
from test_run_e2e import display, xdotool  # noqa: F401 - the Xvfb fixture
from tour.viewer import Viewer
from viewer_tours import write_tour

pytestmark = pytest.mark.slow

SIZE = (640, 360)
TITLE_ROWS = 40          # the HUD's title line: not in `tour snapshot`


def psnr(a, b, mask=None) -> float:
    """PSNR below the title line, outside ``mask`` (True: not compared)."""
    keep = np.ones(a.shape[:2], bool) if mask is None else ~mask
    keep[:TITLE_ROWS] = False
    mse = ((a[keep].astype(float) - b[keep].astype(float)) ** 2).mean()
    return float("inf") if mse == 0 else 10 * np.log10(255 ** 2 / mse)


def chrome_mask(window, snap):
    """Where the window's HUD (the plan's floor tabs) covers what `tour
    snapshot` draws: pixels far off, grown by 2 px. Small, or the window
    is not showing the snapshot's view at all."""
    off = np.abs(window.astype(int) - snap).sum(-1) > 30
    off[:TITLE_ROWS] = False
    grown = off.copy()
    for dy in (-2, -1, 1, 2):
        grown |= np.roll(off, dy, 0)
    for dx in (-2, -1, 1, 2):
        grown |= np.roll(off, dx, 1)
    assert grown.mean() < 0.03, grown.mean()
    return grown


def snapshot(path, tmp_path, node, yaw, pitch=0.0, fov=90.0):
    """The node's view as `tour snapshot` draws it (with the viewer's overlays)."""
    out = tmp_path / f"snap_{node}.png"
    subprocess.run([sys.executable, "-m", "tour", "snapshot", str(path), "--node", node,
                    "--yaw", str(yaw), "--pitch", str(pitch), "--fov", str(fov),
                    "--size", f"{SIZE[0]}x{SIZE[1]}", "--overlays", "-o", str(out)],
                   check=True, capture_output=True, timeout=120)
    return np.asarray(ImageGrab.Image.open(out).convert("RGB"))


class Window:
    """`tour run` in Xvfb: its window id, xdotool input and captures."""

    def __init__(self, display, path, cwd, size=SIZE):
        self.display, self.cwd = display, Path(cwd)
        self.env = dict(os.environ, DISPLAY=display,
                        PYTHONPATH=str(Path(tour.__file__).parent.parent))
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "tour", "run", str(path), "--size", f"{size[0]}x{size[1]}"],
            cwd=cwd, env=self.env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        try:
            self.id = self.x("search", "--sync", "--name", "tour: Test house - a$").split()[0]
        except subprocess.TimeoutExpired:
            self.proc.kill()
            raise AssertionError(f"no window; tour run said: {self.proc.communicate()[1]}") from None
        geo = dict(line.split("=") for line in self.x("getwindowgeometry", "--shell", self.id).split())
        x, y = int(geo["X"]), int(geo["Y"])
        self.bbox = (x, y, x + int(geo["WIDTH"]), y + int(geo["HEIGHT"]))
        # Keys go to the window under the pointer (no window manager): a
        # corner of the view, clear of hotspots and the plan.
        self.x("mousemove", "--window", self.id, 20, 60)

    def x(self, *args):
        return xdotool(self.env, *args)

    def grab(self, centre=None) -> np.ndarray:
        """The window's pixels; only a centre×centre square at its middle if given."""
        box = self.bbox
        if centre:
            cx, cy = (box[0] + box[2]) // 2, (box[1] + box[3]) // 2
            box = (cx - centre // 2, cy - centre // 2, cx + centre // 2, cy + centre // 2)
        return np.asarray(ImageGrab.grab(bbox=box, xdisplay=self.display).convert("RGB"))

    def move(self, x, y):
        self.x("mousemove", "--window", self.id, int(round(x)), int(round(y)))
        time.sleep(0.2)

    def click(self, x, y, button=1):
        self.move(x, y)
        self.x("click", button)

    def shown(self) -> bool:
        """Whether the window is still on the screen (mapped)."""
        r = subprocess.run(["xwininfo", "-id", self.id], env=self.env, capture_output=True,
                           text=True, timeout=30)
        return r.returncode == 0 and "IsViewable" in r.stdout

    def frames(self, seconds, centre=None):
        """(time, capture) pairs for ``seconds`` from now, as fast as they come
        (the time each capture was taken: after it was asked for)."""
        out, end = [], time.perf_counter() + seconds
        while time.perf_counter() < end:
            img = self.grab(centre)
            out.append((time.perf_counter(), img))
        return out

    def yaw(self) -> float:
        """The yaw shown, as the window says it: `s` saves a snapshot named by it."""
        before = set(self.cwd.glob("*.png"))
        self.x("key", "s")
        end = time.monotonic() + 30
        while not (new := set(self.cwd.glob("*.png")) - before) and time.monotonic() < end:
            time.sleep(0.05)
        [name] = [p.name for p in new]
        return float(name.split("_yaw")[1].split("_")[0])

    def close(self):
        if self.proc.poll() is None:
            self.proc.kill()
        self.proc.communicate()


def reaches(w, act, expected, mask, seconds=2.0):
    """Do ``act`` (one input), then capture with no further input: the time
    to the first capture that is the expected view, and the PSNR of every
    capture from then on (the picture must stay there: still, un-blended)."""
    t0 = time.perf_counter()
    act()
    shots = w.frames(seconds)
    scores = [(t - t0, psnr(img, expected, mask)) for t, img in shots]
    first = next((t for t, s in scores if s >= 35), None)
    after = [s for t, s in scores if first is not None and t >= first]
    return first, after, scores


def test_every_jump_ends_on_the_destination_with_no_further_input(display, tmp_path):
    path = write_tour(tmp_path / "house", n=128, two_floors=True)
    ghost = Viewer(tour.load(path), size=SIZE, offscreen=True, transition="none")
    plan_c = ghost.plan_pixel("c")
    ghost.click(SIZE[0] / 2, SIZE[1] / 2, "right")
    menu_b = ghost.scene.menu.item_centre(0)          # "Go to Kitchen" (b)
    assert ghost.scene.menu.items[0][1] == "goto:b"
    ghost.close()
    # The start node a looks at yaw 90; jumps keep the world view.
    want = {n: snapshot(path, tmp_path, n, yaw=90) for n in "ab"}
    # c lies 90° off the view from b (due north): the jump turns toward it first.
    want["c"] = snapshot(path, tmp_path, "c", yaw=0)
    w = Window(display, path, tmp_path)
    try:
        time.sleep(1.0)
        mask = chrome_mask(w.grab(), want["a"])
        assert psnr(w.grab(), want["a"], mask) >= 35
        report = {}
        key = lambda k: lambda: w.x("key", k)          # noqa: E731
        left = lambda: w.x("click", 1)                 # noqa: E731
        for name, prepare, act, node in (
                ("key 1", None, key("1"), "b"),
                ("Backspace", None, key("BackSpace"), "a"),
                ("menu", lambda: (w.click(SIZE[0] / 2, SIZE[1] / 2, 3), time.sleep(0.5),
                                  w.move(*menu_b)), left, "b"),
                ("plan click", lambda: w.move(*plan_c), left, "c")):
            if prepare:
                prepare()
            first, after, scores = reaches(w, act, want[node], mask)
            report[name] = first
            assert first is not None and first <= 1.0, (name, scores)
            assert min(after) >= 35, (name, scores)             # and stays there
        print("time to the destination's still frame:", report)
        w.x("key", "q")
        w.proc.wait(30)
        assert w.proc.returncode == 0, w.proc.stderr.read()
    finally:
        w.close()


def still_since(frames, t_release):
    """Seconds from the release to the first capture of the final still picture."""
    last_change = 0
    for i in range(1, len(frames)):
        if not np.array_equal(frames[i][1], frames[i - 1][1]):
            last_change = i
    return frames[last_change][0] - t_release, frames[-1][0] - frames[last_change][0]


def test_a_held_key_stops_at_its_release_and_q_acts_at_once_under_load(display, tmp_path):
    """At 1280×720 with both cores busy: the turn follows the time held
    (RATE steps a second after HOLD_DELAY), the picture stops changing within
    0.25 s of the release, and q after a held key takes the window down
    within 0.5 s."""
    from tour.viewer.held import HOLD_DELAY, RATE

    path = write_tour(tmp_path / "house", n=128, two_floors=True)
    w = Window(display, path, tmp_path, size=(1280, 720))
    try:
        time.sleep(1.0)
        yaw0 = w.yaw()
        with cpu_burners(2):
            time.sleep(0.5)
            before = w.grab(centre=160)
            t_press = time.perf_counter()
            w.x("keydown", "Right")
            time.sleep(5.0)
            t_up = time.perf_counter()
            w.x("keyup", "Right")
            # The release is when X has the key-up: xdotool returns once it
            # has sent it, and starting xdotool on a loaded machine takes
            # tens of milliseconds that are not the viewer's.
            t_release = time.perf_counter()
            frames = w.frames(1.5, centre=160)
            assert not np.array_equal(before, frames[0][1])      # it did turn
            stop, quiet = still_since(frames, t_release)
            yaw1 = w.yaw()
            step = 5.0
            expected = step + RATE * step * (t_up - t_press - HOLD_DELAY)
            off = (yaw1 - yaw0 - expected + 180) % 360 - 180
            print(f"stop {stop * 1000:.0f} ms after the release ({len(frames)} captures); "
                  f"turned {expected + off:.0f}° for {expected:.0f}° expected")
            assert quiet >= 1.0 and stop <= 0.25, (stop, quiet)
            assert abs(off) <= 20, (yaw0, yaw1, expected)
            w.x("keydown", "Right")
            time.sleep(2.0)
            w.x("keyup", "Right")
            t_q = time.perf_counter()
            w.x("key", "q")
            while w.shown() and time.perf_counter() - t_q < 10:
                pass
            closed = time.perf_counter() - t_q
            w.proc.wait(30)
            exited = time.perf_counter() - t_q
        print(f"q: the window gone {closed * 1000:.0f} ms after the press, "
              f"the process ended after {exited * 1000:.0f} ms")
        assert w.proc.returncode == 0 and closed <= 0.5, (closed, w.proc.communicate())
    finally:
        w.close()
