"""Small tours for the viewer tests: nodes whose faces are easy to tell apart.

Each node's cube is a smooth procedural panorama tinted by the node's own
colour, so a screenshot says which node it shows (mean colour) and is smooth
enough for fidelity comparisons.
"""

import numpy as np

from tour import CubeMap
from tour import geometry as g
from tour.model import Floor, Link, Node, Tour, View

#: Node colours (RGB) of the standard test tour.
COLOURS = {"a": (220, 60, 60), "b": (60, 200, 60), "c": (60, 80, 220), "d": (230, 200, 40)}


def smooth_cube(n: int, seed: int = 0, tint=(128, 128, 128)) -> CubeMap:
    """A smooth, structured uint8 cube: low-frequency waves in direction space."""
    rng = np.random.default_rng(seed)
    waves = rng.normal(size=(3, 4, 3)) * 2.5
    faces = {}
    for f in g.FACES:
        d = g.face_directions(f, n)
        d = d / np.linalg.norm(d, axis=-1, keepdims=True)
        out = np.empty((n, n, 3), np.float64)
        for c in range(3):
            out[..., c] = sum(np.sin(d @ w + k) for k, w in enumerate(waves[c])) / 4
        faces[f] = np.clip(np.asarray(tint) + 45 * out, 0, 255).astype(np.uint8)
    return CubeMap(faces)


def four_node_tour(two_floors: bool = False) -> Tour:
    """a — b — c in a row on the ground floor, d linked one way from c
    (upstairs when ``two_floors``). b faces are turned: yaw_offset 90."""
    floors = {"ground": Floor("ground", "Ground floor", None, None, 0.0)}
    if two_floors:
        floors["upper"] = Floor("upper", "Upper floor", None, None, 3.0)
    nodes = {
        "a": Node("a", 0.0, 0.0, floor="ground", title="Hall", links=[Link("b")],
                  view=View(yaw=90.0)),
        "b": Node("b", 4.0, 0.0, floor="ground", title="Kitchen", links=[Link("c")],
                  yaw_offset=90.0),
        "c": Node("c", 4.0, 4.0, floor="ground", title="Garden", links=[Link("d", one_way=True)]),
        "d": Node("d", 0.0, 4.0, floor="upper" if two_floors else "ground", title="Study"),
    }
    return Tour("Test house", nodes, "a", 1.6, floors)


def cubes(n: int = 64) -> dict:
    return {k: smooth_cube(n, seed=i, tint=c) for i, (k, c) in enumerate(COLOURS.items())}


def loader(cube_by_id: dict, broken=()):
    """A loader over in-memory cubes; ids in ``broken`` fail as a bad file would."""
    def load(node_id):
        if node_id in broken:
            raise OSError(f"cannot identify image file 'faces/{node_id}/px.jpg'")
        return cube_by_id[node_id]
    return load


def which_node(image: np.ndarray) -> str:
    """The node whose colour is nearest the image's mean colour."""
    mean = image.reshape(-1, 3).mean(0)
    return min(COLOURS, key=lambda k: np.linalg.norm(mean - np.array(COLOURS[k])))


def write_tour(folder, n: int = 64, two_floors: bool = False, plan: bool = True,
               suffix: str = ".jpg"):
    """The four-node tour on disk: faces saved with CubeMap.save as
    ``<id>/{face}.jpg``, a plan image for the ground floor, and tour.yaml
    written with tourfile.save."""
    from pathlib import Path

    from PIL import Image

    from tour.tourfile import save

    folder = Path(folder)
    tour = four_node_tour(two_floors)
    for node_id, cube in cubes(n).items():
        (folder / node_id).mkdir(parents=True, exist_ok=True)
        cube.save(str(folder / node_id / ("{face}" + suffix)))
        tour.nodes[node_id].faces = f"{node_id}/{{face}}{suffix}"
    if plan:
        img = np.full((120, 140, 3), 235, np.uint8)
        img[::20] = 150
        img[:, ::20] = 150
        Image.fromarray(img).save(folder / "ground.png")
        tour.floors["ground"].plan = "ground.png"
        tour.floors["ground"].extent = (-1.0, -1.0, 6.0, 5.0)
    return save(tour, folder / "tour.yaml")
