"""The window's event loop: VTK interactor events to Viewer methods.

An observer on vtkInteractorStyleUser replaces VTK's default handlers; a
no-op CharEvent observer also silences VTK's own keys ('r' moves the camera,
'w' wireframe, 'e' exit, 'f' fly-to, '3' stereo). A repeating timer drives
the fade, swaps in full decodes as they land and expires HUD messages.
Every callback goes through a Guard (guard.py): nothing raised in one reaches
the terminal as a traceback. ``close`` takes the loop down in an order that
is safe with events still queued: timer, observers, then the window.
"""

from __future__ import annotations

import vtk

from .actions import click, quit_viewer
from .guard import Guard

CLICK_SLOP = 3     # pixels a press may move and still be a click
TIMER_MS = 30


def relayout(v) -> None:
    """Lay the plan inset out again and redraw the level the new height needs."""
    v.scene.show_floor(v.floor if v.tour.floors else None)
    v.scene.set_look(v.scene.look)


class Interaction:
    """Mouse and key plumbing of one viewer's window."""

    def __init__(self, viewer):
        self.v = viewer
        iren = vtk.vtkRenderWindowInteractor()
        iren.SetRenderWindow(viewer.scene.window)
        style = vtk.vtkInteractorStyleUser()
        iren.SetInteractorStyle(style)
        self.iren, self.style = iren, style
        self.pressed: str | None = None
        self.start = self.last = (0, 0)
        self.dragging = False
        self.guard = Guard(viewer.scene.hud.say, lambda: quit_viewer(viewer))
        self.timer: int | None = None
        self._observed: list[tuple[object, int]] = []
        for event, handler in (
                ("KeyPressEvent", self.on_key), ("CharEvent", lambda *a: None),
                ("KeyReleaseEvent", lambda *a: None),
                ("LeftButtonPressEvent", lambda *a: self.on_press("left")),
                ("LeftButtonReleaseEvent", lambda *a: self.on_release("left")),
                ("MiddleButtonPressEvent", lambda *a: self.on_press("middle")),
                ("MiddleButtonReleaseEvent", lambda *a: self.on_release("middle")),
                ("RightButtonPressEvent", lambda *a: self.on_press("right")),
                ("RightButtonReleaseEvent", lambda *a: self.on_release("right")),
                ("MouseMoveEvent", self.on_move),
                ("MouseWheelForwardEvent", lambda *a: self.on_wheel(1)),
                ("MouseWheelBackwardEvent", lambda *a: self.on_wheel(-1)),
                ("TimerEvent", self.on_timer),
                ("ConfigureEvent", self.on_resize)):
            self._observed.append((style, style.AddObserver(event, self._callback(handler))))
        # The window manager's close button: quit as q does (VTK would only end the loop).
        self._observed.append((iren, iren.AddObserver(
            "ExitEvent", self._callback(lambda *a: quit_viewer(viewer)))))
        viewer.interactor = iren

    def _callback(self, handler):
        """``handler`` guarded, and inert once the viewer is closed: VTK still
        dispatches the X events queued behind a quit before its loop ends."""
        def call(*args):
            if not self.v.closed:
                handler(*args)
        return self.guard(call)

    def position(self) -> tuple[int, int]:
        """The event position with (0, 0) at the top-left pixel."""
        x, y = self.iren.GetEventPosition()
        return int(x), self.v.size[1] - 1 - int(y)

    def redraw(self) -> None:
        if not self.v.closed:
            self.v.render()

    def on_key(self, *_):
        self.v.press(self.iren.GetKeySym() or "", shift=bool(self.iren.GetShiftKey()))
        self.redraw()

    def on_press(self, button: str):
        self.pressed, self.dragging = button, False
        self.start = self.last = self.position()

    def on_release(self, button: str):
        if self.pressed == button and not self.dragging:
            click(self.v, *self.start, button=button)
        self.pressed, self.dragging = None, False
        self.redraw()

    def on_move(self, *_):
        p = self.position()
        if self.pressed in ("left", "middle") and not self.v.scene.menu.open:
            if not self.dragging and max(abs(p[0] - self.start[0]), abs(p[1] - self.start[1])) > CLICK_SLOP:
                self.dragging = True
            if self.dragging:
                self.v.drag(self.last, p, self.pressed)
                self.last = p
                self.redraw()
                return
        if self.v.hover(*p):
            self.redraw()

    def on_wheel(self, clicks: int):
        self.v.scroll(clicks)
        self.redraw()

    def on_timer(self, *_):
        if self.v._poll() or self.v.scene.fade.active or self.v.state.fps:
            self.redraw()
        elif self.pressed is None:
            self.v.idle()

    def on_resize(self, *_):
        relayout(self.v)

    def start_loop(self) -> None:
        """Show the window and block until it closes (then ``close``)."""
        try:
            self.iren.Initialize()
            self.timer = self.iren.CreateRepeatingTimer(TIMER_MS)
            self.guard(self.v.render)()
            if not self.v.closed:
                self.iren.Start()
        finally:
            self.close()

    def close(self) -> None:
        """Stop the timer, drop every observer (no Python runs from VTK after
        this), then close the viewer: decoders joined, window finalized."""
        if self.timer is not None:
            self.iren.DestroyTimer(self.timer)
            self.timer = None
        for obj, tag in self._observed:
            obj.RemoveObserver(tag)
        self._observed.clear()
        self.v.closed = True
        self.v.close()
        self.v.interactor = None
