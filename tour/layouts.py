"""Single-image layouts of a cube map, to and from our six canonical faces.

Pure numpy, no files. ``split(image, layout)`` gives the faces, ``join(faces,
layout)`` the image; every layout but ``equirect`` is lossless both ways.
Areas of a layout that no face covers are black.

- ``cross`` 4N×3N (DESIGN.md §2, the report's figure 1): nx py px ny in the
  middle row, pz above py and nz below it, each turned so that every edge
  shared in the picture is shared on the cube (pz turns 180°, nz stays).
- ``quarters`` 4N×2N (figure 2): the four side faces in a row, pz and nz cut
  along both diagonals, each triangle attached to the side face it touches.
  Pixels on a diagonal belong to both triangles, so nothing is lost; N even.
- ``hstrip`` 6N×N and ``vstrip`` N×6N: px nx py ny pz nz as they are.
- ``horizon`` 6N×N and ``dice`` 4N×3N: py360convert's faces F R B L U D in
  its own orientation, in a row or as its dice. py360convert's dice turns out
  to be the very same picture as our cross (its U is our pz turned 180°).
- ``equirect`` 2N'×N': a panorama, through CubeMap.from_equirect/to_equirect.
"""

from __future__ import annotations

import numpy as np

from . import conventions
from . import geometry as g
from .errors import TourError

LAYOUTS = ("cross", "quarters", "hstrip", "vstrip", "dice", "horizon", "equirect")

# Sides of an image, in the order a quarter turn counter-clockwise (np.rot90)
# moves an edge: right → top → left → bottom.
SIDES = ("right", "top", "left", "bottom")

#: What each layout's shape is, for messages.
SHAPES = {"cross": "4N×3N", "quarters": "4N×2N", "hstrip": "6N×N", "vstrip": "N×6N",
          "dice": "4N×3N", "horizon": "6N×N", "equirect": "2H×H"}


def edge_side(face: str, neighbour: str) -> str:
    """The side of ``face``'s image whose edge it shares with ``neighbour``."""
    _, right, up = g.frame(face)
    toward = g.frame(neighbour)[0]
    for side, v in zip(SIDES, (right, up, -right, -up)):
        if np.array_equal(v, toward):
            return side
    raise ValueError(f"{face} and {neighbour} share no edge")


def quarter_turns(face: str, neighbour: str, side: str) -> int:
    """Counter-clockwise quarter turns (np.rot90's k) that bring the edge
    ``face`` shares with ``neighbour`` to ``side`` of the picture."""
    return (SIDES.index(side) - SIDES.index(edge_side(face, neighbour))) % 4


# Cross: (face, column, row, quarter turns), in units of N.
_CROSS = [("nx", 0, 1, 0), ("py", 1, 1, 0), ("px", 2, 1, 0), ("ny", 3, 1, 0),
          ("pz", 1, 0, quarter_turns("pz", "py", "bottom")),
          ("nz", 1, 2, quarter_turns("nz", "py", "top"))]
_SIDE_ROW = ("nx", "py", "px", "ny")
# py360convert.utils.cube_h2dice: F R B L U D at these (column, row).
_DICE = [(1, 1), (2, 1), (3, 1), (0, 1), (1, 0), (1, 2)]


def detect(width: int, height: int, image: np.ndarray | None = None) -> str:
    """The layout an image of this shape holds.

    4:3 is ``cross`` (py360convert's dice is the same picture), 6:1
    ``hstrip`` and 1:6 ``vstrip`` (py360convert's horizon has the same shape:
    name it). 2:1 is ``quarters`` when the areas outside its triangles are
    all black and something inside them is not, else ``equirect``.
    """
    if 3 * width == 4 * height:
        return "cross"
    if width == 6 * height:
        return "hstrip"
    if height == 6 * width:
        return "vstrip"
    if width == 2 * height:
        if image is not None and height % 4 == 0 and _looks_like_quarters(image):
            return "quarters"
        return "equirect"
    raise TourError(
        f"a {width}×{height} image is no layout tour knows "
        f"({', '.join(f'{k} {v}' for k, v in SHAPES.items())}); "
        "give six face files instead, or crop the image to one of these shapes")


def check_name(layout: str, option: str | None = None) -> None:
    """A TourError unless ``layout`` names a layout; ``option`` is the flag
    it came from, if any (``--to``)."""
    if layout not in LAYOUTS:
        where = f" for {option}" if option else ""
        raise TourError(f"unknown layout {layout!r}{where}: use one of {', '.join(LAYOUTS)}")


def check_shape(layout: str, width: int, height: int) -> int:
    """The face size N of a layout image of this shape, or a TourError."""
    check_name(layout)
    n = {"cross": width // 4, "dice": width // 4, "quarters": width // 4,
         "hstrip": height, "horizon": height, "vstrip": width,
         "equirect": width // 4}[layout]
    expected = {"cross": (4 * n, 3 * n), "dice": (4 * n, 3 * n),
                "quarters": (4 * n, 2 * n), "hstrip": (6 * n, n),
                "horizon": (6 * n, n), "vstrip": (n, 6 * n),
                "equirect": (width, width // 2)}[layout]
    if n < 1 or (width, height) != expected or (layout == "equirect" and width % 2):
        raise TourError(f"a {layout} image is {SHAPES[layout]}, but this one is "
                        f"{width}×{height}; pick the layout that matches (--from / "
                        "layout:) or fix the image")
    if layout == "quarters" and n % 2:
        raise TourError(f"a quarters image needs an even face size N, but N = {n}; "
                        "resize the faces to an even size")
    return n


def split(image: np.ndarray, layout: str, size: int | None = None,
          interpolation: str = "bilinear") -> dict[str, np.ndarray]:
    """Our six faces from a layout image (``size`` only for equirect)."""
    image = np.asarray(image)
    h, w = image.shape[:2]
    n = check_shape(layout, w, h)
    if layout == "equirect":
        from .cubemap import CubeMap

        return dict(CubeMap.from_equirect(image, size, interpolation).faces)
    if layout == "cross":
        return {f: np.rot90(image[r * n:(r + 1) * n, c * n:(c + 1) * n], -k)
                for f, c, r, k in _CROSS}
    if layout == "hstrip":
        return {f: image[:, i * n:(i + 1) * n] for i, f in enumerate(g.FACES)}
    if layout == "vstrip":
        return {f: image[i * n:(i + 1) * n] for i, f in enumerate(g.FACES)}
    if layout in ("horizon", "dice"):
        c = conventions.get("py360convert")
        if layout == "horizon":
            theirs = [image[:, i * n:(i + 1) * n] for i in range(6)]
        else:
            theirs = [image[r * n:(r + 1) * n, col * n:(col + 1) * n] for col, r in _DICE]
        return c.to_ours(theirs)
    return _split_quarters(image, n)


def join(faces, layout: str, width: int | None = None,
         interpolation: str = "bilinear") -> np.ndarray:
    """A layout image of our six faces (``width`` only for equirect)."""
    check_name(layout)
    faces = getattr(faces, "faces", faces)
    if layout == "equirect":
        from .cubemap import CubeMap

        return CubeMap(faces).to_equirect(width, interpolation)
    first = np.asarray(faces["px"])
    n = first.shape[0]
    if layout == "hstrip":
        return np.concatenate([faces[f] for f in g.FACES], axis=1)
    if layout == "vstrip":
        return np.concatenate([faces[f] for f in g.FACES], axis=0)
    if layout == "horizon":
        c = conventions.get("py360convert")
        theirs = c.from_ours(faces)
        return np.concatenate([theirs[k] for k in c.keys], axis=1)
    rows = {"cross": 3, "dice": 3, "quarters": 2}[layout]
    out = np.zeros((rows * n, 4 * n) + first.shape[2:], dtype=first.dtype)
    if layout == "cross":
        for f, c, r, k in _CROSS:
            out[r * n:(r + 1) * n, c * n:(c + 1) * n] = np.rot90(faces[f], k)
    elif layout == "dice":
        c = conventions.get("py360convert")
        theirs = c.from_ours(faces)
        for key, (col, r) in zip(c.keys, _DICE):
            out[r * n:(r + 1) * n, col * n:(col + 1) * n] = theirs[key]
    else:
        if n % 2:
            raise TourError(f"a quarters image needs an even face size N, but N = {n}; "
                            "convert with --size to an even size")
        _join_quarters(faces, n, out)
    return out


# --- quarters --------------------------------------------------------------


def _triangle(n: int) -> np.ndarray:
    """Mask of the N/2×N band next to an N×N face's bottom edge that belongs
    to that edge's triangle: pixel centres at least as close to the bottom
    edge as to the left or right edge (ties belong to both triangles)."""
    j = np.arange(n // 2, n)[:, None]
    i = np.arange(n)[None, :]
    return (n - 1 - j) <= np.minimum(i, n - 1 - i)


def _quarters_parts(n: int):
    """For each side column, (side face, pz turns, nz turns): pz turned so its
    edge with the side face is at the bottom, nz so its edge is at the top."""
    return [(s, quarter_turns("pz", s, "bottom"), quarter_turns("nz", s, "top"))
            for s in _SIDE_ROW]


def _join_quarters(faces, n: int, out: np.ndarray) -> None:
    h = n // 2
    tri = _triangle(n)
    for c, (side, kp, kn) in enumerate(_quarters_parts(n)):
        cols = slice(c * n, (c + 1) * n)
        out[h:h + n, cols] = faces[side]
        top = np.rot90(faces["pz"], kp)[h:]
        out[:h, cols][tri] = top[tri]
        # nz turned so the side face is at its top: its top band, mirrored
        # triangle (the mask flipped upside down).
        bottom = np.rot90(faces["nz"], kn)[:h]
        out[h + n:, cols][tri[::-1]] = bottom[tri[::-1]]


def _split_quarters(image: np.ndarray, n: int) -> dict[str, np.ndarray]:
    h = n // 2
    tri = _triangle(n)
    shape = (n, n) + image.shape[2:]
    faces = {}
    pz, nz = np.zeros(shape, image.dtype), np.zeros(shape, image.dtype)
    for c, (side, kp, kn) in enumerate(_quarters_parts(n)):
        cols = slice(c * n, (c + 1) * n)
        faces[side] = image[h:h + n, cols]
        turned = np.rot90(pz, kp)  # a view: writing it writes pz
        turned[h:][tri] = image[:h, cols][tri]
        turned = np.rot90(nz, kn)
        turned[:h][tri[::-1]] = image[h + n:, cols][tri[::-1]]
    faces["pz"], faces["nz"] = pz, nz
    return {f: faces[f] for f in g.FACES}


def _looks_like_quarters(image: np.ndarray) -> bool:
    n = image.shape[0] // 2
    tri = _triangle(n)
    top = image[:n // 2].reshape((n // 2, 4, n) + image.shape[2:]).swapaxes(0, 1)
    bottom = image[-(n // 2):].reshape((n // 2, 4, n) + image.shape[2:]).swapaxes(0, 1)
    outside = np.concatenate([top[:, ~tri], bottom[:, ~tri[::-1]]])
    inside = np.concatenate([top[:, tri], bottom[:, tri[::-1]]])
    return not outside.any() and bool(inside.any())
