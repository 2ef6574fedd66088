"""tour: walk through high-quality precomputed renderings (cube maps).

>>> import tour
>>> t = tour.load("tours/house.yaml")          # doctest: +SKIP
>>> cube = t.node(t.start).load_cube()         # doctest: +SKIP
>>> image = cube.view(yaw=90, fov=75, size=(640, 360))  # doctest: +SKIP

The heavy parts (VTK for the viewer and exports) load only when used.
"""

from .errors import TourError

__all__ = ["CubeMap", "TourError", "FACES", "load", "Viewer", "snapshot", "movie"]
__version__ = "0.1.0"


def load(path):
    """Read a tour file (YAML) into a ``tour.model.Tour`` (see tour.tourfile)."""
    from .tourfile import load as load_tour

    return load_tour(path)


# Imported on first use: CubeMap pulls in OpenCV and the viewer VTK, so
# commands that only read a tour file (and fail early on a bad one) start quickly.
_LAZY = {
    "CubeMap": ("tour.cubemap", "CubeMap"),
    "FACES": ("tour.geometry", "FACES"),
    "Viewer": ("tour.viewer", "Viewer"),
    "snapshot": ("tour.export", "snapshot"),
    "movie": ("tour.export", "movie"),
}


def __getattr__(name):
    if name in _LAZY:
        import importlib

        module, attr = _LAZY[name]
        return getattr(importlib.import_module(module), attr)
    raise AttributeError(f"module 'tour' has no attribute {name!r}")
