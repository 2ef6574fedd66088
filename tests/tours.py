"""Small tours on disk for tests: distinct, structured faces per node."""

from pathlib import Path

import numpy as np

from tour import CubeMap
from tour import geometry as g
from tour.model import Floor, Link, Node, Tour, View
from tour.tourfile import save

#: A colour per node, so a screenshot tells which node it shows.
TINTS = [(230, 80, 60), (60, 170, 90), (70, 110, 230), (220, 190, 40), (170, 70, 200),
         (40, 190, 200)]


def room_cube(n: int, tint=(200, 200, 200)) -> CubeMap:
    """A smooth, structured uint8 cube: sky, floor, a horizon band and
    stripes by yaw, tinted so that nodes differ."""
    faces = {}
    for face in g.FACES:
        d = g.face_directions(face, n)
        d = d / np.linalg.norm(d, axis=-1, keepdims=True)
        yaw = np.arctan2(d[..., 0], d[..., 1])
        up = d[..., 2]
        base = 0.55 + 0.35 * up[..., None]
        stripes = 0.5 + 0.5 * np.cos(8 * yaw)[..., None] * (1 - np.abs(up))[..., None]
        rgb = np.array(tint, np.float32) / 255 * base * (0.6 + 0.4 * stripes)
        rgb[..., 2] += 0.25 * np.clip(up, 0, 1)  # a bluish sky
        faces[face] = np.clip(rgb * 255, 0, 255).astype(np.uint8)
    return CubeMap(faces)


def make_tour(folder: Path, count: int = 3, n: int = 64, spacing: float = 2.0,
              name: str = "test tour") -> Path:
    """A row of ``count`` nodes along +x, each linked to the next, saved with
    its faces as PNG files; returns the tour file's path."""
    folder = Path(folder)
    nodes = {}
    for k in range(count):
        node_id = f"n{k}"
        (folder / node_id).mkdir(parents=True, exist_ok=True)
        room_cube(n, TINTS[k % len(TINTS)]).save(folder / node_id / "{face}.png")
        links = [Link(f"n{k + 1}")] if k + 1 < count else []
        nodes[node_id] = Node(id=node_id, x=k * spacing, y=0.0, floor="ground",
                              faces=folder / node_id / "{face}.png", title=f"Room {k}",
                              view=View(yaw=90.0), links=links)
    floors = {"ground": Floor(id="ground", name="Ground floor",
                              extent=(-1.0, -2.0, (count - 1) * spacing + 1.0, 2.0))}
    tour = Tour(name=name, nodes=nodes, start="n0", floors=floors)
    return save(tour, folder / "tour.yaml")
