"""`tour run`: open a tour in a window and block until it closes."""

from __future__ import annotations

from ..errors import TourError


def run(tour_path, node=None, view=None, size=(1280, 720), fullscreen=False,
        construction=False, step=5.0, transition="fade", cache_mb=1024) -> None:
    """Load the tour, check the start node's faces, then open the window.

    Bad input raises TourError before any window opens.
    """
    import tour as tour_pkg

    from .interaction import Interaction
    from .viewer import Viewer

    if cache_mb < 16:
        raise TourError(f"--cache-mb {cache_mb} is too small; give at least 16 (MB)")
    if step <= 0:
        raise TourError(f"--step {step} must be a positive number of degrees")
    t = tour_pkg.load(tour_path)
    if node is not None:
        t.node(node)
    viewer = Viewer(t, size=size, offscreen=False, node=node, view=view or {},
                    construction=construction, step=step, transition=transition,
                    cache_mb=cache_mb)
    try:
        ui = Interaction(viewer)
        if fullscreen:
            viewer.press("f")
        ui.start_loop()
    finally:
        viewer.close()
