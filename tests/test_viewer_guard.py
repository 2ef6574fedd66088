"""A failure inside a window callback: one line in the log, a message in the
HUD, no traceback from VTK, and the viewer goes on. The callbacks are the
real ones of tour.viewer.interaction, fired through VTK's own InvokeEvent on
an offscreen window."""

import logging

import pytest

from tour.viewer import Viewer
from tour.viewer.interaction import Interaction
from viewer_tours import cubes, four_node_tour

W, H = 320, 180


@pytest.fixture
def window():
    node_cubes = cubes(64)

    def load(node_id):          # a decoder failing in a way nobody foresaw
        if node_id == "b":
            raise RuntimeError("decoder state corrupted")
        return node_cubes[node_id]

    v = Viewer(four_node_tour(), size=(W, H), offscreen=True, transition="none", loader=load)
    ui = Interaction(v)
    yield v, ui
    ui.close()


def key(ui, keysym):
    ui.iren.SetKeySym(keysym)
    ui.style.InvokeEvent("KeyPressEvent")


def test_a_decoder_failing_in_a_way_nobody_foresaw_is_the_nodes_error(window, capfd):
    v, ui = window
    for _ in range(3):
        key(ui, "1")                # a -> b: the decoder raises every time
        ui.style.InvokeEvent("TimerEvent")
    assert "decoder state corrupted" in v.message and v.state.node == "a"
    assert "Traceback" not in capfd.readouterr().err


def test_a_failing_callback_is_logged_once_shown_in_the_hud_and_the_viewer_goes_on(
        window, caplog, capfd, monkeypatch):
    v, ui = window

    def broken(node_id, *args, **kwargs):   # a bug in an action nobody foresaw
        raise RuntimeError("jump state corrupted")

    monkeypatch.setattr(v, "goto", broken)
    with caplog.at_level(logging.ERROR, logger="tour.viewer"):
        for _ in range(5):
            key(ui, "1")
            ui.style.InvokeEvent("TimerEvent")
    lines = [r.getMessage() for r in caplog.records if r.name == "tour.viewer"]
    assert len(lines) == 1 and "RuntimeError" in lines[0] and "jump state corrupted" in lines[0]
    assert "\n" not in lines[0]
    assert "jump state corrupted" in v.message and v.state.node == "a"
    assert "Traceback" not in capfd.readouterr().err
    key(ui, "Right")
    assert v.state.yaw == 95.0      # still answering keys


def test_callbacks_are_inert_once_the_viewer_quit(window):
    v, ui = window
    key(ui, "q")
    assert v.closed
    key(ui, "Right")                # a key queued behind the quit
    ui.style.InvokeEvent("TimerEvent")
    assert v.state.yaw == 90.0
