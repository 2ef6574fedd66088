"""With its doors opened, a bake of the FZK-Haus reaches every room: on each
storey at least 90 % of the walkable floor (the points where a node could
stand, on a 0.5 m grid) lies within 1.5 m of a node, and every IFC space with
a door holds a node titled by the space's name. Prints the figures."""

from pathlib import Path

import numpy as np
import pytest

from tour.bake import bake
from tour.bake.placement import Obstacles, _free
from tour.renderers.model_parts import inside_outline, part_boxes, spaces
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
    assert len(tour.opened) == 5 and all(n.startswith("IfcDoor_") for n in tour.opened)
    shares = coverage(tour, load_mesh(HOUSE, "y", DOORS))
    print("walkable floor within 1.5 m of a node:",
          ", ".join(f"{k} {v:.0%}" for k, v in shares.items()), f"({len(tour.nodes)} nodes)")
    assert all(v >= SHARE for v in shares.values()), shares
    rooms = spaces_with_doors()
    assert len(rooms) >= 5  # Flur, Wohnen, Schlafzimmer, Bad, Buero (the kitchen has no door)
    for name, outline, z0, z1 in rooms:
        inside = [n for n in tour.nodes.values()
                  if z0 - 0.5 <= tour.floors[n.floor].z <= z1 and inside_outline((n.x, n.y), outline)]
        assert inside, f"no node in {name}"
        assert all(n.title.startswith(name) for n in inside), [n.title for n in inside]
    print("spaces with a door, all with nodes:", " ".join(sorted(r[0] for r in rooms)))


def spaces_with_doors():
    """The IFC's spaces with a door (its centre within 0.5 m of the outline)."""
    # the IFC's frame is ours for --up y: the COLLADA's y-up (x, y, z) is our (x, -z, y)
    doors = [((b[0] + b[1]) / 2) for _, b in part_boxes(HOUSE, DOORS)]
    doors = [np.array([c[0], -c[2], c[1]]) for c in doors]
    out = []
    for name, outline, z0, z1 in spaces(HOUSE):
        if any(z0 - 0.5 <= d[2] <= z1 and (inside_outline(d[:2], outline) or min(
                _to_segment(d[:2], a, b) for a, b in zip(outline, np.roll(outline, -1, axis=0)))
                <= 0.5) for d in doors):
            out.append((name, outline, z0, z1))
    return out


def _to_segment(p, a, b) -> float:
    ab = b - a
    t = np.clip((p - a) @ ab / max(ab @ ab, 1e-12), 0, 1)
    return float(np.linalg.norm(p - (a + t * ab)))
