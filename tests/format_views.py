"""What the real-viewer checks of `tour export` share: the six views, the
grid of pixels read, and how far what a picture shows is from what it should."""

from __future__ import annotations

import numpy as np

from directions import turned_back, view_directions
from tours import decode

SIZE = 320
FOV = 70.0
#: north, east, south, up, down and a corner (yaw, pitch), ours.
VIEWS = [(0, 0), (90, 0), (180, 0), (0, 89), (0, -89), (45, 35.26)]
#: pixels (column, row) read from each picture: its centre, edges and corners.
GRID = [(c, r) for c in (40, 160, 280) for r in (40, 160, 280)]


def angles_deg(a, b) -> np.ndarray:
    return np.degrees(np.arccos(np.clip(np.sum(np.asarray(a) * np.asarray(b), axis=-1), -1, 1)))


def shown_errors(image, yaw: float, pitch: float, yaw_offset: float = 0.0) -> np.ndarray:
    """Degrees between the direction each GRID pixel of a direction-coloured
    view shows (5×5 mean) and the one it should, for faces turned by ``yaw_offset``."""
    image = np.asarray(image, np.float64)
    got = np.array([decode(image[r - 2:r + 3, c - 2:c + 3].mean((0, 1)))[0] for c, r in GRID])
    want = view_directions(yaw, pitch, FOV, SIZE, GRID) @ turned_back(yaw_offset).T
    return angles_deg(got, want)


def one_room(folder, **node):
    """A tour of one direction-coloured room (128-pixel faces) with the given
    node fields set (``view``, ``yaw_offset``); its tour file."""
    from tour.tourfile import load, save
    from tours import make_tour

    path = make_tour(folder / "rooms", count=1, n=128)
    t = load(path)
    for key, value in node.items():
        setattr(t.nodes["n0"], key, value)
    save(t, path)
    return path


def rooms(folder, count: int, n: int = 128, **fields):
    """A tour of ``count`` direction-coloured rooms in a row along +x with the
    given tour fields set (``start``, ``name``); its tour file."""
    from tour.tourfile import load, save
    from tours import make_tour

    path = make_tour(folder / "rooms", count=count, n=n)
    t = load(path)
    for key, value in fields.items():
        setattr(t, key, value)
    save(t, path)
    return path
