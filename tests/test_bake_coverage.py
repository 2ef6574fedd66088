"""With its doors opened, a bake of the FZK-Haus reaches every room: on each
storey at least 90 % of the walkable floor (the points where a node could
stand, on a 0.5 m grid) lies within 1.5 m of a node. Prints the figures."""

from pathlib import Path

import numpy as np
import pytest

from tour.bake import bake
from tour.bake.placement import Obstacles, _free
from tour.renderers.vtk_scene import load_mesh
from tour.tourfile import load

HOUSE = Path("/usr/share/assimp/models/IFC/AC14-FZK-Haus.ifc")
DOORS = "IfcDoor*"
REACH, STEP, SHARE = 1.5, 0.5, 0.90

pytestmark = pytest.mark.skipif(not HOUSE.exists(), reason="needs Debian's assimp-testmodels")


def coverage(tour, mesh) -> dict[str, float]:
    """Per floor: the share of walkable grid points within REACH of a node."""
    ob = Obstacles(mesh)
    xmin, xmax, ymin, ymax, _, zmax = mesh.GetBounds()
    out = {}
    for floor in tour.floors.values():
        eyes = np.array([(n.x, n.y) for n in tour.nodes.values() if n.floor == floor.id])
        points = [(x, y) for y in np.arange(ymin, ymax, STEP) for x in np.arange(xmin, xmax, STEP)
                  if _free(ob, np.array([x, y, floor.z + tour.eye_height]), tour.eye_height, 0.3, zmax)]
        near = [len(eyes) and np.min(np.hypot(*(eyes - p).T)) <= REACH for p in points]
        out[floor.id] = float(np.mean(near)) if points else 1.0
    return out


def test_opened_doors_let_nodes_reach_every_room(tmp_path):
    bake(HOUSE, tmp_path / "house", grid=2.0, up="y", size=8, workers=1, progress=False,
         open_doors=DOORS)
    tour = load(tmp_path / "house" / "tour.yaml")
    shares = coverage(tour, load_mesh(HOUSE, "y", DOORS))
    print("walkable floor within 1.5 m of a node:",
          ", ".join(f"{k} {v:.0%}" for k, v in shares.items()), f"({len(tour.nodes)} nodes)")
    assert all(v >= SHARE for v in shares.values()), shares
