"""Grid placement on a model with walls and a door, checked against the
model's boxes analytically (not with the VTK queries the code uses)."""

import numpy as np
import pytest

from scene_models import walls_boxes, walls_model
from tour.bake.placement import find_floors, grid_nodes
from tour.renderers.vtk_scene import load_mesh


def box_distance(p, b) -> float:
    lo, hi = np.array(b[0::2]), np.array(b[1::2])
    return float(np.linalg.norm(np.maximum(0, np.maximum(lo - p, p - hi))))


def segment_hits_box(a, c, b) -> bool:
    """Slab test: does the segment a->c meet the box b?"""
    lo, hi = np.array(b[0::2]), np.array(b[1::2])
    d = c - a
    t0, t1 = 0.0, 1.0
    for k in range(3):
        if abs(d[k]) < 1e-12:
            if a[k] < lo[k] or a[k] > hi[k]:
                return False
            continue
        u, v = sorted(((lo[k] - a[k]) / d[k], (hi[k] - a[k]) / d[k]))
        t0, t1 = max(t0, u), min(t1, v)
        if t0 > t1:
            return False
    return True


@pytest.fixture(scope="module")
def placed(tmp_path_factory):
    path = walls_model(tmp_path_factory.mktemp("walls") / "walls.obj")
    floors, nodes = grid_nodes(load_mesh(path), spacing=0.7)
    return floors, nodes


def test_one_floor_at_the_slab_top(placed):
    floors, _ = placed
    assert [round(f.z, 2) for f in floors] == [0.0]


def test_no_node_inside_or_against_geometry(placed):
    _, nodes = placed
    assert len(nodes) >= 20
    for n in nodes:
        p = np.array(n.eye)
        assert min(box_distance(p, b) for b in walls_boxes()) >= 0.3 - 1e-9, n
        assert 0 < p[0] < 8 and 0 < p[1] < 4 and p[2] == pytest.approx(1.6)


def test_no_link_passes_through_a_wall(placed):
    _, nodes = placed
    eyes = {n.id: np.array(n.eye) for n in nodes}
    links = [(n.id, t) for n in nodes for t in n.links]
    assert len(links) >= len(nodes)
    for a, c in links:
        assert not any(segment_hits_box(eyes[a], eyes[c], b) for b in walls_boxes()), (a, c)


def test_the_door_is_linked(placed):
    _, nodes = placed
    eyes = {n.id: np.array(n.eye) for n in nodes}
    crossing = [(a, t) for a in eyes for n in nodes if n.id == a for t in n.links
                if (eyes[a][0] - 4) * (eyes[t][0] - 4) < 0]
    assert crossing, "no link between the two rooms"
    for a, t in crossing:  # every crossing goes through the door opening
        s = (4 - eyes[a][0]) / (eyes[t][0] - eyes[a][0])
        y = eyes[a][1] + s * (eyes[t][1] - eyes[a][1])
        assert 1.5 < y < 2.5, (a, t, y)


def test_storeys_are_found_and_linked_only_within_a_storey(tmp_path):
    path = walls_model(tmp_path / "two.obj", levels=2)
    mesh = load_mesh(path)
    # the top storey's roof faces up too, but nothing covers it: not a floor
    assert [round(f.z, 2) for f in find_floors(mesh)] == [0.0, 2.8]
    floors, nodes = grid_nodes(mesh, spacing=1.0)
    assert {n.floor for n in nodes} == {f.id for f in floors}
    floor_of = {n.id: n.floor for n in nodes}
    # no stair in this model: the slab between storeys blocks every link
    assert all(floor_of[t] == n.floor for n in nodes for t in n.links)


def test_a_grid_out_of_step_with_the_door_gets_a_bridge_in_the_doorway(tmp_path):
    # at 1 m the grid's x = 4 column lies in the inner wall: no grid link can
    # pass the door, so a bridge node goes in the doorway and joins the rooms
    from tour.bake.placement import groups

    _, nodes = grid_nodes(load_mesh(walls_model(tmp_path / "walls.obj")), spacing=1.0)
    assert len(groups(nodes)) == 1
    bridges = [n for n in nodes if n.cell == (-1, -1)]
    assert len(bridges) == 1
    x, y, z = bridges[0].eye
    assert abs(x - 4) <= 0.5 and 1.5 < y < 2.5 and z == pytest.approx(1.6)  # at the door
    eyes = {n.id: np.array(n.eye) for n in nodes}
    for n in nodes:
        assert min(box_distance(eyes[n.id], b) for b in walls_boxes()) >= 0.3 - 1e-9
        for t in n.links:
            assert not any(segment_hits_box(eyes[n.id], eyes[t], b) for b in walls_boxes())
    sides = {eyes[t][0] < 4 for t in bridges[0].links}
    assert sides == {True, False}
