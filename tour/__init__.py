"""tour: walk through high-quality precomputed renderings (cube maps)."""

from .cubemap import CubeMap
from .errors import TourError
from .geometry import FACES

__all__ = ["CubeMap", "TourError", "FACES"]
__version__ = "0.1.0"
