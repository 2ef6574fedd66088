"""Small tours on disk for tests: photograph-like faces, direction-coloured rooms, tour files."""

from pathlib import Path

import numpy as np
from PIL import Image

from scenes import photo_cube
from tour import CubeMap
from tour import geometry as g
from tour.model import Floor, Link, Node, Tour, View
from tour.tourfile import save


def write_faces(folder: Path, n: int = 64, seed: int = 0, faces=None) -> Path:
    """Six PNG faces px.png … nz.png of the test scene (or of ``faces``)."""
    folder.mkdir(parents=True, exist_ok=True)
    faces = faces if faces is not None else photo_cube(n, seed).faces
    for f in g.FACES:
        Image.fromarray(np.ascontiguousarray(faces[f])).save(folder / f"{f}.png")
    return folder


def write_plan(path: Path, width: int = 56, height: int = 52) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(np.full((height, width, 3), 230, np.uint8)).save(path)
    return path


HOUSE = """\
name: Test house
start: g1
eye_height: 1.6
floors:
  ground:
    name: Ground floor
    z: 0.0
    plan: plans/ground.png
    extent: [-1.0, -2.0, 13.0, 11.0]
nodes:
  - id: g1
    position: [2.5, 3.0]
    floor: ground
    title: Living room
    faces: g1/{face}.png
    view: {yaw: 10, pitch: -5, roll: 0, fov: 80}
    links: [g2, {to: g3, one_way: true}]
  - id: g2
    position: [5.0, 3.0]
    floor: ground
    title: Kitchen
    faces: g2
    yaw_offset: 90
    links: [g3]
  - id: g3
    position: [5.0, 6.0, 1.75]
    floor: ground
    faces: [g3/px.png, g3/nx.png, g3/py.png, g3/ny.png, g3/pz.png, g3/nz.png]
"""


def write_house(folder: Path, n: int = 32, text: str = HOUSE) -> Path:
    """A three-node tour with a plan; returns the tour file."""
    for i, nid in enumerate(("g1", "g2", "g3")):
        write_faces(folder / nid, n, seed=i)
    write_plan(folder / "plans" / "ground.png")
    path = folder / "house.yaml"
    path.write_text(text)
    return path


#: Per node, the amplitude of its direction colours about mid-grey, so that
#: a picture tells which node it shows as well as where each pixel looks.
AMPLITUDES = (120, 90, 60)
GREY = 127.5


def direction_colours(d, amplitude: float = AMPLITUDES[0]) -> np.ndarray:
    """8-bit colours of unit directions ``d``: mid-grey plus ``amplitude`` times
    the direction, so every pixel of every face differs (no symmetry at all)."""
    d = np.asarray(d, np.float64)
    d = d / np.linalg.norm(d, axis=-1, keepdims=True)
    return np.clip(np.rint(GREY + amplitude * d), 0, 255).astype(np.uint8)


def direction_room(n: int, amplitude: float = AMPLITUDES[0]) -> CubeMap:
    """A uint8 cube whose every pixel's colour encodes its own direction: any
    face turned, mirrored or swapped, any view turned or shifted, shows."""
    return CubeMap({f: direction_colours(g.face_directions(f, n), amplitude) for f in g.FACES})


def decode(image) -> tuple[np.ndarray, np.ndarray]:
    """(unit directions, amplitudes) of a picture of direction_room faces."""
    v = np.asarray(image, np.float64)[..., :3] - GREY
    a = np.linalg.norm(v, axis=-1)
    return v / np.maximum(a, 1e-9)[..., None], a


def node_of(image) -> int:
    """Index k of the node (AMPLITUDES[k]) a picture of direction rooms shows."""
    _, a = decode(image)
    return int(np.argmin([abs(np.median(a) - x) for x in AMPLITUDES]))


def make_tour(folder: Path, count: int = 3, n: int = 64, spacing: float = 2.0,
              name: str = "test tour") -> Path:
    """A row of ``count`` nodes along +x, each linked to the next, each a
    direction room of its own amplitude (AMPLITUDES, in turn) saved as PNG
    faces; returns the tour file's path."""
    folder = Path(folder)
    nodes = {}
    for k in range(count):
        node_id = f"n{k}"
        (folder / node_id).mkdir(parents=True, exist_ok=True)
        direction_room(n, AMPLITUDES[k % len(AMPLITUDES)]).save(folder / node_id / "{face}.png")
        links = [Link(f"n{k + 1}")] if k + 1 < count else []
        nodes[node_id] = Node(id=node_id, x=k * spacing, y=0.0, floor="ground",
                              faces=folder / node_id / "{face}.png", title=f"Room {k}",
                              view=View(yaw=90.0), links=links)
    floors = {"ground": Floor(id="ground", name="Ground floor",
                              extent=(-1.0, -2.0, (count - 1) * spacing + 1.0, 2.0))}
    tour = Tour(name=name, nodes=nodes, start="n0", floors=floors)
    return save(tour, folder / "tour.yaml")
