"""Small tours on disk for tests: photograph-like faces and a tour file."""

from pathlib import Path

import numpy as np
from PIL import Image

from scenes import photo_cube
from tour import geometry as g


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
