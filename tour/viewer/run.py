"""`tour run`: open a tour in a window and block until it closes."""

from __future__ import annotations

import os
import sys

from ..errors import TourError


def run(tour_path, node=None, view=None, size=(1280, 720), fullscreen=False,
        construction=False, step=5.0, transition="fade", cache_mb=None) -> None:
    """Load the tour, check the start node's faces, then open the window.

    Bad input raises TourError before any window opens.
    """
    import tour as tour_pkg

    from .cache import DEFAULT_CACHE_MB, tour_cache
    from .camera import FOV_MAX, FOV_MIN
    from .interaction import Interaction
    from .viewer import Viewer

    cache_mb = DEFAULT_CACHE_MB if cache_mb is None else cache_mb
    if cache_mb < 16:
        raise TourError(f"--cache-mb {cache_mb} is too small; give at least 16 (MB)")
    if step <= 0:
        raise TourError(f"--step {step} must be a positive number of degrees")
    view = dict(view or {})
    fov, pitch = view.get("fov"), view.get("pitch")
    if fov is not None and not FOV_MIN <= fov <= FOV_MAX:
        raise TourError(f"--fov {fov:g} is outside {FOV_MIN:g}..{FOV_MAX:g} degrees; choose one inside")
    if pitch is not None and not -90 <= pitch <= 90:
        raise TourError(f"--pitch {pitch:g} is outside -90..90 degrees; choose one inside")
    t = tour_pkg.load(tour_path)
    if node is not None:
        t.node(node)
    check_plans(t, tour_path)
    cache = tour_cache(t, cache_mb)
    try:
        first = t.nodes[node or t.start]
        if first.kind == "object":
            from .object_node import check_frames

            check_frames(first)            # a bad first frame: an error before any window
        else:
            cache.load_now(first.id)       # bad faces: an error before any window
    except TourError:
        cache.close()
        raise
    if sys.platform.startswith("linux") and not (os.environ.get("DISPLAY")
                                                 or os.environ.get("WAYLAND_DISPLAY")):
        cache.close()
        raise TourError("the window needs a display and DISPLAY is not set: run it in a desktop "
                        "session, on a virtual one (xvfb-run -a tour run ...), or export views "
                        "with tour snapshot")
    size = fitted_to_screen(size)
    viewer = Viewer(t, size=size, offscreen=False, node=node, view=view,
                    construction=construction, step=step, transition=transition,
                    cache_mb=cache_mb, cache=cache)
    try:
        ui = Interaction(viewer)
        if fullscreen:
            viewer.press("f")
        ui.start_loop()
    finally:
        viewer.close()


#: Room left on the screen for the title bar and a desktop's panels (pixels).
SCREEN_MARGIN = (0, 80)


def fitted_to_screen(size: tuple[int, int]) -> tuple[int, int]:
    """``size``, or the largest size of the same shape that fits the screen
    (less SCREEN_MARGIN) when it does not, with a one-line notice on stderr:
    a window larger than the screen would open partly off it."""
    from ..render_window import render_window

    probe = render_window(offscreen=False)
    screen = tuple(probe.GetScreenSize())   # opens the display connection only
    probe.Finalize()
    w, h = size
    room = (screen[0] - SCREEN_MARGIN[0], screen[1] - SCREEN_MARGIN[1])
    if min(room) < 1 or (w <= room[0] and h <= room[1]):
        return size
    scale = min(room[0] / w, room[1] / h)
    fitted = (max(1, int(w * scale)), max(1, int(h * scale)))
    print(f"tour run: a {w}x{h} window does not fit the {screen[0]}x{screen[1]} screen; "
          f"opening it at {fitted[0]}x{fitted[1]}", file=sys.stderr)
    return fitted


def check_plans(t, tour_path) -> None:
    """Every floor's plan decodes as the plan inset will draw it, or TourError
    (before any window: the inset would only fall back to a grid)."""
    from .. import images

    for fid, floor in t.floors.items():
        if floor.plan is not None:
            try:
                images.read_plan(floor.plan)
            except TourError as e:
                raise TourError(f"{tour_path}: floor {fid}: plan: {e}") from None
