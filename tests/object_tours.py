"""A tour with an object node for the viewer, export and web tests: the
four-node test house (viewer_tours) and an object node "obj" whose frames
are PNGs telling their own (column, row) by the colour of a corner block,
over a noise texture (so a crop or a resampling shows), with hotspots at
3D points that lead to the house's nodes."""

from pathlib import Path

import numpy as np
from PIL import Image

from tour.model import Link, Node, ObjectGrid, ObjectHotspot
from tour.tourfile import load, save
from viewer_tours import write_tour

BLOCK = 12
SPOTS = {"b": (1.2, 0.0, 1.5), "c": (-1.0, 1.0, 0.4), "d": (0.3, -1.3, 1.0)}


def code_colour(column: int, row: int) -> tuple[int, int, int]:
    return (30 + 12 * column, 40 + 70 * row, 220)


def frame_image(column: int, row: int, size) -> np.ndarray:
    w, h = size
    rng = np.random.default_rng(1000 * row + column)
    image = rng.integers(60, 160, (h, w, 3)).astype(np.uint8)
    image[:BLOCK, :BLOCK] = code_colour(column, row)
    return image


def decode(image) -> tuple[int, int]:
    """The (column, row) whose code colour the block at the top-left shows."""
    r, g, _ = image[2:BLOCK - 2, 2:BLOCK - 2].reshape(-1, 3).mean(0)
    return int(round((r - 30) / 12)), int(round((g - 40) / 70))


def write_object_tour(folder, size=(160, 120), columns=12, rows=3, wrap=True,
                      frame=(0, 1), faces: int = 64) -> Path:
    folder = Path(folder)
    path = write_tour(folder, n=faces)
    t = load(path)
    (folder / "obj").mkdir()
    for r in range(rows):
        for c in range(columns):
            Image.fromarray(frame_image(c, r, size)).save(folder / "obj" / f"{r}_{c:02d}.png")
    grid = ObjectGrid(frames=str(folder / "obj" / "{row}_{column:02d}.png"), columns=columns,
                      rows=rows, center=(0.0, 0.0, 1.0), distance=6.0,
                      pan=(0.0, 360.0 / columns), tilt=(50.0, -25.0), wrap=wrap, frame=frame,
                      fov=40.0, hotspots=[ObjectHotspot(k, p) for k, p in SPOTS.items()])
    t.nodes["obj"] = Node("obj", 2.0, 2.0, floor="ground", title="Model", links=[Link("a")],
                          kind="object", object=grid)
    return save(t, path)
