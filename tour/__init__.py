"""tour: walk through high-quality precomputed renderings (cube maps)."""

from .errors import TourError

__all__ = ["CubeMap", "TourError", "FACES", "load"]
__version__ = "0.1.0"


def __getattr__(name):
    # CubeMap pulls in OpenCV: imported on first use, so that commands that
    # only read a tour file (and fail early on a bad one) start quickly.
    if name == "CubeMap":
        from .cubemap import CubeMap

        return CubeMap
    if name == "FACES":
        from .geometry import FACES

        return FACES
    raise AttributeError(f"module 'tour' has no attribute {name!r}")


def load(path):
    """Read a tour file (YAML) into a ``tour.model.Tour`` (see tour.tourfile)."""
    from .tourfile import load as load_tour

    return load_tour(path)
