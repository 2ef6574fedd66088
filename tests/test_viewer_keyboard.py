"""The X keymap as the viewer asks it (keyboard.py): a key held with xdotool
reads down, released reads up, at once, whatever the event queue holds; an
offscreen (EGL) window has no keymap and answers None."""

import os
import time

from test_run_e2e import display, xdotool  # noqa: F401 - the Xvfb fixture
from tour.render_window import render_window
from tour.viewer.keyboard import Keyboard


def test_the_keymap_says_whether_a_key_is_down_now(display, monkeypatch):
    monkeypatch.setenv("DISPLAY", display)
    env = dict(os.environ)
    window = render_window(offscreen=False)
    window.SetSize(64, 64)
    try:
        window.Render()
        keys = Keyboard(window)
        assert keys.down("Right") is False
        xdotool(env, "keydown", "Right")
        time.sleep(0.1)
        assert keys.down("Right") is True and keys.down("Left") is False
        xdotool(env, "keyup", "Right")
        time.sleep(0.1)
        assert keys.down("Right") is False
        assert keys.down("NoSuchKey") is None
    finally:
        window.Finalize()


def test_an_offscreen_window_has_no_keymap(monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    window = render_window(offscreen=True)
    try:
        window.Render()
        assert Keyboard(window).down("Right") is None
    finally:
        window.Finalize()
