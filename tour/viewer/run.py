"""`tour run`: open a tour in a window and block until it closes."""

from __future__ import annotations

import os
import sys

from ..errors import TourError


def run(tour_path, node=None, view=None, size=(1280, 720), fullscreen=False,
        construction=False, step=5.0, transition="fade", cache_mb=1024) -> None:
    """Load the tour, check the start node's faces, then open the window.

    Bad input raises TourError before any window opens.
    """
    import tour as tour_pkg

    from .cache import tour_cache
    from .camera import FOV_MAX, FOV_MIN
    from .interaction import Interaction
    from .viewer import Viewer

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
        cache.load_now(node or t.start)   # bad faces: an error before any window
    except TourError:
        cache.close()
        raise
    if sys.platform.startswith("linux") and not (os.environ.get("DISPLAY")
                                                 or os.environ.get("WAYLAND_DISPLAY")):
        cache.close()
        raise TourError(f"{tour_path}: tour run needs a display and DISPLAY is not set; "
                        "run it in a desktop session, or export views with tour snapshot")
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
