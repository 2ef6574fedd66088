"""The window's event loop: VTK interactor events to Viewer methods.

An observer on vtkInteractorStyleUser replaces VTK's default handlers; a
no-op CharEvent observer also silences VTK's own keys ('r' moves the camera,
'w' wireframe, 'e' exit, 'f' fly-to, '3' stereo).

Input never queues: events only change the state and ask for a frame; a
repeating timer (about one display frame) draws at most one frame per tick,
turns by the time a key is held (held.py), drives a fade to its end, swaps
in full decodes as they land and expires HUD messages. So a jump, however
started, finishes with no further input, and a release or ``q`` acts on the
next tick however many key repeats were sent. Each tick also asks the X
server whether a held key is still down (keyboard.py): a release stuck in
the queue behind frames stops the turn all the same, and the auto-repeat
presses queued before it are dropped.
Every callback goes through a Guard (guard.py): nothing raised in one reaches
the terminal as a traceback. ``close`` takes the loop down in an order that
is safe with events still queued: timer, observers, then the window.
"""

from __future__ import annotations

import time

import vtk

from .actions import TURNS, click, quit_viewer, turn
from .guard import Guard
from .held import RATE, Held
from .keyboard import Keyboard
from .keys import action_of

CLICK_SLOP = 3     # pixels a press may move and still be a click
TIMER_MS = 15      # a tick: about one display frame
BREATH = 0.004     # seconds at least between frames, for pending events
STALE = 0.5        # seconds after the X server said a held key was up in which
                   # a press of it still waiting in the queue is a stale repeat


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
        self.held = Held()
        self.keyboard = Keyboard(viewer.scene.window)
        self.lifted: dict[str, float] = {}    # keysym -> when the keymap said it was up
        self.dirty = True              # a frame is owed
        self.frame_end = self.frame_cost = 0.0
        self._observed: list[tuple[object, int]] = []
        for event, handler in (
                ("KeyPressEvent", self.on_key), ("CharEvent", lambda *a: None),
                ("KeyReleaseEvent", self.on_key_release),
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
        self.dirty = False
        if not self.v.closed:
            self.v.render()

    def on_key(self, *_):
        keysym, shift = self.iren.GetKeySym() or "", bool(self.iren.GetShiftKey())
        v = self.v
        action = None if v._prompt is not None or v.scene.menu.open else action_of(keysym, shift)
        if action in TURNS:
            now = time.perf_counter()
            if self.keyboard.down(keysym) is False:
                # Up already: a stale auto-repeat is dropped, a tap is one step.
                stale = keysym in self.held.keys or now - self.lifted.get(keysym, -STALE) < STALE
                if not stale:
                    self.held.press(keysym, shift, now)
                    self.held.release(keysym, now)
                    v.press(keysym, shift=shift)
            # The step at once on a new press; a repeat only keeps the key down.
            elif self.held.press(keysym, shift, now):
                v.press(keysym, shift=shift)
        else:
            v.press(keysym, shift=shift)
        self.dirty = True

    def on_key_release(self, *_):
        keysym = self.iren.GetKeySym() or ""
        if self.keyboard.down(keysym) is True:
            return          # half of an auto-repeat pair: the key is still down
        self.held.release(keysym, time.perf_counter())

    def moving(self) -> bool:
        """Whether the view is being turned by hand: a turning key not let go, a drag."""
        return self.dragging or any(k.released is None for k in self.held.keys.values())

    def turn_held(self, now: float) -> bool:
        """Turn by the time each held key has been down; True if it turned.
        A key the X server says is up is released now, whatever the queue holds."""
        for keysym, k in self.held.keys.items():
            if k.released is None and self.keyboard.down(keysym) is False:
                k.released = self.lifted[keysym] = now
        turned = False
        for keysym, shift, seconds in self.held.advance(now):
            action = action_of(keysym, shift)
            if action in TURNS:
                turn(self.v, action, RATE * seconds, shift)
                turned = True
        return turned

    def on_press(self, button: str):
        self.pressed, self.dragging = button, False
        self.start = self.last = self.position()

    def on_release(self, button: str):
        if self.pressed == button and not self.dragging:
            click(self.v, *self.start, button=button)
        self.pressed, self.dragging = None, False
        self.dirty = True

    def on_move(self, *_):
        p = self.position()
        if self.pressed in ("left", "middle") and not self.v.scene.menu.open:
            if not self.dragging and max(abs(p[0] - self.start[0]), abs(p[1] - self.start[1])) > CLICK_SLOP:
                self.dragging = True
            if self.dragging:
                self.v.drag(self.last, p, self.pressed)
                self.last = p
                self.dirty = True
                return
        if self.v.hover(*p):
            self.dirty = True

    def on_wheel(self, clicks: int):
        self.v.scroll(clicks)
        self.dirty = True

    def on_timer(self, *_):
        """One tick: at most one frame, and only if something changed.

        VTK's loop fires timers after every event it dispatches, so a frame
        that takes longer than a tick would be drawn once per X event (each
        auto-repeat) and the events would queue behind the frames. A frame
        therefore waits a breath after the last one (a quarter of its cost)
        during which the loop reads every pending event."""
        now = time.perf_counter()
        if self.turn_held(now) | self.v.scene.set_moving(self.moving()) or self.v._poll():
            self.dirty = True
        if not (self.dirty or self.v.moving or self.v.state.fps):
            if self.pressed is None and not self.held.busy:
                self.v.idle()
            return
        if now - self.frame_end >= BREATH + self.frame_cost / 4:
            self.redraw()
            end = time.perf_counter()
            self.frame_cost, self.frame_end = end - now, end

    def on_resize(self, *_):
        relayout(self.v)
        self.dirty = True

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
