"""The Viewer: a tour in a VTK window, driven by keys, the mouse or its API.

Every input (a key, a click, a drag) goes through the same methods whether it
comes from the window (see interaction.py) or from a script or test, so the
API is the viewer. Pixel coordinates are window pixels with (0, 0) at the
top-left, as in screenshots and xdotool.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import TourError
from ..model import View
from .cache import DEFAULT_CACHE_MB, texture_mb, tour_cache
from .camera import FOV_MAX, FOV_MIN, Look, grab
from .camera import pixel_direction, project
from .keys import action_of
from .flight import Flight
from .measure import Measuring
from .scene import Scene

#: Aperture change per wheel click or < > key.
ZOOM = 1.1


@dataclass(frozen=True)
class State:
    """What the viewer shows: node, world view angles, the floor in the plan
    inset, and the toggles."""

    node: str
    yaw: float
    pitch: float
    roll: float
    fov: float
    floor: str | None
    construction: bool = False
    plan: bool = True
    help: bool = False
    fps: bool = False
    fullscreen: bool = False
    menu: bool = False
    prompt: str | None = None
    closed: bool = False
    #: (column, row) shown at an object node, None at a cube node
    frame: tuple[int, int] | None = None


class Viewer:
    """A tour in a window (or offscreen); see the module docstring.

    ``loader`` (node id -> CubeMap) and ``preview`` replace reading faces from
    the nodes' files; ``cache`` passes a ready FaceCache (``tour run`` checks
    the start node's faces with it before any window exists).

    >>> v = Viewer(tour, size=(640, 360), offscreen=True, transition="none")  # doctest: +SKIP
    >>> v.press("Right"); v.state.yaw                                         # doctest: +SKIP
    5.0
    """

    def __init__(self, tour, size=(1280, 720), offscreen: bool = False, node: str | None = None,
                 view: dict | None = None, construction: bool = False, step: float = 5.0,
                 transition: str = "fade", cache_mb: int = DEFAULT_CACHE_MB, snapshots=".",
                 loader=None, preview=None, hotspots: bool = True, cache=None):
        self.tour, self.step_deg = tour, float(step)
        self.snapshots = Path(snapshots)
        self.cache = cache or tour_cache(tour, cache_mb, loader, preview)
        self.offscreen = offscreen
        self.history: list[str] = []
        self._refining = None
        self._jumped = False     # no face is uploaded in the frame after a jump
        self._frame_times: list[float] = []
        self._toggles = dict(construction=construction, plan=True, help=False, fps=False,
                             fullscreen=False)
        self._prompt: str | None = None
        self.closed = False
        self._shut = False
        self.interactor = None
        start = node or tour.start
        tour.node(start)  # TourError naming the nodes if there is no such node
        # Bad faces at the start are an error before any window exists.
        try:
            first = None if self._is_object(start) else self.cache.load_now(start)
        except TourError:
            self.cache.close()
            raise
        self.scene = Scene(tour, size, offscreen=offscreen,
                           transition="fade" if transition == "fly" else transition,
                           texture_mb=texture_mb(cache_mb))
        self.flight = Flight(self.scene, tour, transition)
        self.measuring = Measuring(self)
        self.scene.set_construction(construction)
        self.scene.hotspots.set_visible(hotspots)
        self.scene.objects.spots_shown = hotspots
        self.node = start
        self.floor = tour.nodes[start].floor
        self._jump(start, strict=True, pyramid=first)
        self.cache.prefetch_previews([n for n in tour.nodes
                                      if n != start and not self._is_object(n)])
        self.reset()
        if view:
            self.look(**view)

    # --- state --------------------------------------------------------------

    @property
    def state(self) -> State:
        k = self._toggles
        look = self.scene.look
        objects = self.scene.objects
        return State(self.node, look.yaw, look.pitch, look.roll, look.fov, self.floor,
                     k["construction"], k["plan"], k["help"], k["fps"], k["fullscreen"],
                     self.scene.menu.open, self._prompt, self.closed,
                     objects.frame if objects.active else None)

    @property
    def size(self) -> tuple[int, int]:
        return self.scene.size

    @property
    def full_resolution(self) -> bool:
        """Whether the node is drawn at full resolution: its full decode (not
        the 1/8 preview), at the pyramid level the fov needs (see settle)."""
        return self.scene.full_resolution

    @property
    def message(self) -> str:
        """The HUD message shown now ('' if none)."""
        return self.scene.hud.said

    def look(self, yaw=None, pitch=None, roll=None, fov=None) -> None:
        """Set any of the view angles (world yaw; degrees)."""
        self.scene.set_look(self.scene.look.changed(yaw=yaw, pitch=pitch, roll=roll, fov=fov))

    def reset(self) -> None:
        """The node's initial view (its ``view:``, an object node's initial
        frame), keeping nothing."""
        if self.scene.objects.active:
            self.scene.objects.reset()
            self.scene.set_look(self.scene.look)
            return
        v = self.tour.nodes[self.node].view or View()
        self.scene.set_look(Look(v.yaw, v.pitch, v.roll, v.fov))

    def show_frame(self, column: int, row: int) -> None:
        """At an object node, show frame (column, row): the column wraps if
        the node's pan wraps, else it and the row stop at the grid's edges."""
        if not self.scene.objects.active:
            raise TourError(f"node {self.node} is a cube node; frames are shown at object nodes")
        self.scene.objects.go(column, row)
        self.scene.set_look(self.scene.look)

    # --- jumps --------------------------------------------------------------

    def goto(self, node_id: str, turn: bool = False) -> bool:
        """Jump to a node keeping the world yaw, pitch and fov; False (with a
        HUD message) if the node is unknown or its faces cannot be read.
        With ``turn`` (a key, a menu entry, a click), a node more than 60°
        off the view is turned toward first."""
        if node_id not in self.tour.nodes:
            self.scene.hud.say(f"no node {node_id!r} in this tour")
            return False
        if node_id == self.node:
            return True
        previous = self.node
        self.flight.turns = turn
        try:
            if not self._jump(node_id):
                return False
        finally:
            self.flight.turns = False
        self.history.append(previous)
        return True

    def back(self) -> bool:
        """Back to the node before the last jump."""
        while self.history:
            node_id = self.history.pop()
            if self._jump(node_id):
                return True
        self.scene.hud.say("no earlier node in the history")
        return False

    def _is_object(self, node_id: str) -> bool:
        return self.tour.nodes[node_id].kind == "object"

    def _cube_neighbours(self, node_id: str) -> list[str]:
        return [n for n in self.tour.neighbours(node_id) if not self._is_object(n)]

    def _jump_object(self, node_id: str, strict: bool) -> bool:
        """Show an object node (no faces to decode: its frames are read as shown)."""
        self.flight.finish()
        try:
            self.scene.show_object(node_id)
        except TourError as e:
            if strict:
                raise
            self.scene.hud.say(f"cannot go to {self.tour.nodes[node_id].label()}: {e}")
            return False
        self._refining = None
        self.node = node_id
        self.floor = self.tour.nodes[node_id].floor
        near = self._cube_neighbours(node_id) + [h.target for h in self.tour.nodes[node_id].object.hotspots
                                                 if not self._is_object(h.target)]
        self.cache.pinned = set()
        self.cache.prefetch(list(dict.fromkeys(near)))
        return True

    def _jump(self, node_id: str, strict: bool = False, pyramid=None) -> bool:
        if self._is_object(node_id):
            return self._jump_object(node_id, strict)
        pyramid, refining = pyramid or self.cache.get(node_id), None
        try:
            if pyramid is None:
                # The quick preview first: the full decode would compete for the CPU.
                pyramid = self.cache.preview(node_id)
                if pyramid is None:
                    pyramid = self.cache.load_now(node_id)
                else:
                    refining = (node_id, self.cache.fetch(node_id))
        except TourError as e:
            if strict:
                raise
            self.scene.hud.say(f"cannot go to {self.tour.nodes[node_id].label()}: {e}")
            return False
        previous = self.node
        self.cache.pinned = {node_id}
        if not strict:
            # Decoder threads running beside the jump's first frame would cost
            # it more than they gain: they wait for it (see FaceCache.hold).
            self.cache.hold()
        self._refining = refining
        self._jumped = True
        self.node = node_id
        self.floor = self.tour.nodes[node_id].floor
        self.flight.jump(None if strict else previous, node_id, pyramid)
        self.cache.prefetch(self._cube_neighbours(node_id))
        return True

    def idle(self) -> bool:
        """Work to do while nobody is turning: upload one face of the level
        below of the node shown (turning draws it), else of a decoded
        neighbour so that jumping there is a swap; True if it did. With no
        upload left, one neighbour's hotspots are built instead (a few ms),
        so that a jump there builds nothing either."""
        self.cache.release()
        cube_here = not self._is_object(self.node)
        here = self.scene.sky.pyramid if cube_here else None  # the level below, which turning draws
        if here is not None and not here.preview and self.scene.preload(here):
            return True
        current = [self.node] if cube_here else []
        near = self._cube_neighbours(self.node)
        if any(self.flight.prepare(n, self.cache.get(n)) for n in current + near):
            return True
        for node_id in near:
            pyramid = self.cache.get(node_id)
            if pyramid is not None and self.scene.preload(pyramid):
                return True
        any(self.scene.hotspots.prepare(self.tour, node_id) for node_id in near)
        return False

    def settle(self, timeout: float = 30.0) -> None:
        """Wait until the node shown is at full resolution and its transition
        is over (for scripts and tests): the next screenshot is the node's
        final view, never a blend. A running fade is brought to its end at
        once, as its time would (a loaded machine may not draw its frames)."""
        self.cache.release()
        if self._refining is not None:
            self._refining[1].result(timeout)
        self._poll()
        self.scene.upgrade(complete=True)
        self.scene.finish_fade()
        if self.flight.paused is None:
            self.flight.finish()

    def _poll(self, upload: bool = True) -> bool:
        """Swap in a full decode that has landed, and upload the next faces
        of the level needed (if ``upload``); True if the picture changed."""
        changed = self.scene.hud.tick()
        if self.scene.objects.advance():
            self.scene.set_look(self.scene.look)
            changed = True
        if self._refining is not None and self._refining[1].done():
            node_id, future = self._refining
            self._refining = None
            pyramid = future.result()
            if node_id == self.node and pyramid is not None:
                self.scene.refine(pyramid)
                changed = True
            elif node_id == self.node:
                self.scene.hud.say(self.cache.error(node_id) or "faces could not be decoded")
                changed = True
        return (upload and self.scene.upgrade()) or changed

    # --- input --------------------------------------------------------------

    def press(self, keysym: str, shift: bool = False) -> None:
        """A key, by its VTK/X keysym ("Left", "r", "F", "Prior", "BackSpace", …)."""
        from .actions import run_action, type_key

        self.flight.finish()
        if self._prompt is not None:
            return type_key(self, keysym)
        if self.measuring.active and keysym == "Escape":
            return self.measuring.stop()
        if self.scene.menu.open and keysym == "Escape":
            return self.scene.menu.close()
        action = action_of(keysym, shift)
        if action is not None:
            run_action(self, action, keysym, shift)

    def look_typed(self, text: str) -> bool:
        """Look along a typed direction: "x y z" (a vector) or "yaw pitch"."""
        from .actions import look_typed

        return look_typed(self, text)

    def click(self, x: float, y: float, button: str = "left") -> None:
        """A click at window pixel (x, y), top-left origin."""
        from .actions import click

        click(self, x, y, button)

    def drag(self, p0, p1, button: str = "left") -> None:
        """Drag from p0 to p1: left turns (grab the picture), middle rolls."""
        self.flight.finish()
        w, h = self.size
        look = self.scene.look
        if self.scene.objects.active:
            if button == "left":  # turn the object (see object_node.py for the speed)
                self.scene.objects.drag(p0, p1)
                self.scene.set_look(look)
            return
        if button == "left":
            self.scene.set_look(grab(look, w, h, p0, p1))
        elif button == "middle":
            self.scene.set_look(look.changed(roll=look.roll + (p1[0] - p0[0]) * look.fov / h))

    def scroll(self, clicks: int) -> None:
        """The wheel: each click forward narrows the aperture by ZOOM, backward widens."""
        self.flight.finish()
        if self.scene.objects.active:
            self.scene.objects.zoom_by(clicks, self.size)
            return
        fov = self.scene.look.fov / ZOOM ** clicks
        self.look(fov=float(np.clip(fov, FOV_MIN, FOV_MAX)))

    def hover(self, x: float, y: float) -> bool:
        """The pointer at (x, y): highlights a hotspot or menu item; True if changed."""
        if self.scene.menu.open:
            return self.scene.menu.hover(x, y)
        w, h = self.size
        if self.scene.objects.active:
            return self.scene.objects.hover(self.size, x, y)
        ray = None if self.scene.plan.contains(x, y) else pixel_direction(self.scene.look, w, h, x, y)
        return self.scene.hotspots.hover(ray)

    def hotspot_pixel(self, target: str) -> tuple[float, float] | None:
        """Window pixel of the centre of the hotspot toward ``target`` (None if
        there is none, it is occluded or out of view)."""
        w, h = self.size
        if self.scene.objects.active:
            found = [(x, y) for t, x, y in self.scene.objects.spots(self.size) if t == target]
            return found[0] if found else None
        for hs in self.scene.hotspots.items:
            if hs.target == target and not hs.occluded:
                p = project(self.scene.look, w, h, hs.centre)
                if p is not None and 0 <= p[0] < w and 0 <= p[1] < h:
                    return p
        return None

    def plan_pixel(self, node_id: str) -> tuple[float, float] | None:
        """Window pixel of a node's disc in the plan inset (None if not shown)."""
        plan = self.scene.plan
        n = self.tour.nodes[node_id]
        if not plan.visible or (plan.floor is not None and n.floor != plan.floor):
            return None
        return plan.to_window(n.x, n.y)

    @property
    def moving(self) -> bool:
        """Whether a jump's turn, flight or fade still owes frames."""
        return self.flight.active or self.scene.fade.active

    def point_at(self, x: float, y: float):
        """The world point (x, y, z) of the surface under window pixel (x, y),
        from the node's depth; None on the sky or without depth."""
        return self.measuring.point_at(x, y)

    def measure(self, p1, p2) -> float:
        """Metres between the surfaces under two window pixels (inf if either is sky)."""
        return self.measuring.measure(p1, p2)

    # --- frames -------------------------------------------------------------

    def render(self) -> None:
        """Draw a frame (swapping in a landed full decode first). The first
        frame after a jump uploads nothing: it shows what is on the GPU
        already (a preloaded level, stand-ins), the faces of the level
        needed come a few a frame from the next one on."""
        self._poll(upload=not self._jumped)
        self._jumped = False
        t = time.perf_counter()
        self.flight.step()
        self.measuring.update()
        self.scene.render()
        self._frame_times = (self._frame_times + [time.perf_counter() - t])[-30:]
        self.cache.release()
        if self._toggles["fps"]:
            self.scene.hud.set_fps(len(self._frame_times) / sum(self._frame_times))

    def screenshot(self, chrome: bool = False) -> np.ndarray:
        """The view as H×W×3 uint8: the cube and the overlays shown (hotspots,
        plan inset, construction lines); the HUD text only with ``chrome``."""
        self._poll()
        out = self.scene.capture(chrome=chrome)
        self.cache.release()
        return out

    def save_snapshot(self) -> Path:
        """Write screenshot() as a PNG named after the state (see snapshots.py)
        into the snapshots folder; returns its path."""
        from .snapshots import save_png, snapshot_name

        path = save_png(self.screenshot(), self.snapshots / snapshot_name(self.state),
                        self.snapshots)
        self.scene.hud.say(f"saved {path}")
        return path

    def close(self) -> None:
        """Close the window and stop the decoders (once; later calls do nothing).

        The order matters when quitting in a flood of events: the event loop
        is told to end, the decoder threads are joined (nothing lands after
        this), then the textures are released and the window finalized."""
        from .actions import quit_viewer

        if not self.closed:
            quit_viewer(self)
        if self._shut:
            return
        self._shut = True
        self.cache.close()
        self.flight.close()
        self.scene.close()
