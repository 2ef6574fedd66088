"""tour: walk through high-quality precomputed renderings (cube maps)."""

from .cubemap import CubeMap
from .errors import TourError
from .geometry import FACES

__all__ = ["CubeMap", "TourError", "FACES", "load", "Viewer"]
__version__ = "0.1.0"


def load(path):
    """Read a tour file (YAML) into a ``tour.model.Tour`` (see tour.tourfile)."""
    from .tourfile import load as load_tour

    return load_tour(path)


def __getattr__(name):
    # The viewer pulls in VTK: import it only when asked for.
    if name == "Viewer":
        from .viewer import Viewer

        return Viewer
    raise AttributeError(f"module 'tour' has no attribute {name!r}")
