"""`tour movie`: a 360° pan at a node (a turntable at an object node: its
columns in turn), or a walk along a path of nodes.

Frames come from the viewer's scene, offscreen. A walk turns toward each
next node at the pan's angular speed, then flies to it as the viewer does
where both nodes have depth (the eye moving, eased, over the viewer's flight
time), else cross-fades into it (250 ms), keeping the world yaw across the jump.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Iterator

import numpy as np

from ..errors import TourError
from ..render_window import DeferredInterrupt
from .snapshot import _look, _tour, initial_view, offscreen_viewer
from .video import open_writer

FADE_SECONDS = 0.25


def _bearing(t, a: str, b: str) -> float:
    (ax, ay, _), (bx, by, _) = t.eye(a), t.eye(b)
    return math.degrees(math.atan2(bx - ax, by - ay))


def plan_frames(t, node=None, path=None, turns=1.0, seconds=12.0, fps=30.0, view=None):
    """The movie as a list of (node, view, fade) steps, one per frame.

    ``fade`` is None, or (from node, weight of the new node) during a
    cross-fade, or (from node, fraction of the way, "fly") during a flight.
    """
    from ..viewer.flight import ease, flight_seconds

    if fps <= 0 or seconds <= 0:
        raise TourError(f"--fps and --seconds must be positive (got {fps} and {seconds})")
    nodes = [n.strip() for n in path.split(",")] if path else [node or t.start]
    for n in nodes:
        t.node(n)
    v = initial_view(t, nodes[0], view or {})
    rate = 360.0 * turns / seconds  # degrees per second
    frames = []
    if len(nodes) == 1 and t.nodes[nodes[0]].kind == "object":
        # a turntable: the columns go by, turns times round, at the initial row
        grid = t.nodes[nodes[0]].object
        count = max(1, round(seconds * fps))
        c0, row = grid.frame
        span = grid.columns * turns if grid.wrap else (grid.columns - 1 - c0)
        for k in range(count):
            frames.append((nodes[0], dict(v, frame=(c0 + int(span * k / count), row)), None))
        return frames
    if len(nodes) == 1:
        count = max(1, round(seconds * fps))
        for k in range(count):
            frames.append((nodes[0], dict(v, yaw=v["yaw"] + 360.0 * turns * k / count), None))
        return frames
    if rate == 0:
        raise TourError("a walk needs --turns > 0: it turns toward each next node at the pan's speed")
    fade = max(1, round(FADE_SECONDS * fps))
    yaw = v["yaw"]
    for here, there in zip(nodes, nodes[1:]):
        if there not in t.neighbours(here):
            raise TourError(f"{t.path or 'tour'}: node {here} has no link to {there}; "
                            "give a --path along links")
        turn = (_bearing(t, here, there) - yaw + 180.0) % 360.0 - 180.0
        steps = max(1, round(abs(turn) / abs(rate) * fps))
        for k in range(steps):
            frames.append((here, dict(v, yaw=yaw + turn * k / steps), None))
        yaw += turn
        if t.nodes[here].depth is not None and t.nodes[there].depth is not None:
            distance = math.dist(t.eye(here), t.eye(there))
            count = max(1, round(flight_seconds(distance) * fps))
            for k in range(1, count):
                frames.append((there, dict(v, yaw=yaw), (here, ease(k / count), "fly")))
            continue
        for k in range(fade):
            frames.append((there, dict(v, yaw=yaw), (here, (k + 1) / (fade + 1))))
    frames.append((nodes[-1], dict(v, yaw=yaw), None))
    return frames


def movie_frames(tour, node=None, path=None, turns=1.0, seconds=12.0, fps=30.0,
                 size=(1280, 720), view=None) -> Iterator[np.ndarray]:
    """Yield the movie's frames (H×W×3 uint8), rendered by the viewer's scene."""
    t = _tour(tour)
    return _render(t, plan_frames(t, node, path, turns, seconds, fps, view), size)


def _render(t, steps, size) -> Iterator[np.ndarray]:
    from ..viewer.flight import frame_toward

    with offscreen_viewer(t, size, steps[0][0], transition="fly") as viewer:
        for node_id, v, fade in steps:
            if fade is not None and len(fade) == 3:
                before, at, _ = fade
                if viewer.flight.paused is None or viewer.node != node_id:
                    viewer.flight.finish()
                    _look(viewer, before, v)
                    frame_toward(viewer, node_id, at, stay=True)
                viewer.look(**v)
                viewer.flight.paused = at
                viewer.flight.step()  # the eye to ``at``: a screenshot alone poses nothing
                yield viewer.screenshot()
                continue
            viewer.flight.finish()
            if fade is None:
                yield _look(viewer, node_id, v)
                continue
            before, weight = fade
            a = _look(viewer, before, v).astype(np.float32)
            b = _look(viewer, node_id, v).astype(np.float32)
            yield np.rint(a + (b - a) * weight).astype(np.uint8)


def movie(tour, output, node=None, path=None, turns=1.0, seconds=12.0, fps=30.0,
          size=(1280, 720), view=None) -> Path:
    """Write a movie: ``.mp4`` (H.264), ``.gif`` or a folder of numbered PNGs."""
    from tqdm import tqdm

    t = _tour(tour)
    steps = plan_frames(t, node, path, turns, seconds, fps, view)
    with open_writer(output, size, fps) as writer, DeferredInterrupt() as ctrl_c:
        for frame in tqdm(_render(t, steps, size), total=len(steps), desc="movie",
                          unit="frame", leave=False, disable=None):
            ctrl_c.check()   # Ctrl-C ends the movie here, never inside VTK
            writer.write(frame)
    return writer.path
