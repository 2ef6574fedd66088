"""First views and the start node of a grid bake: each node looks into the
most open direction (checked against the model's boxes analytically), and
the tour starts in the big room."""

import numpy as np
import pytest

from scene_models import boxes_obj, hall_boxes
from test_bake_placement import segment_hits_box
from tour import geometry as g
from tour.bake.placement import VIEW_PITCH, grid_nodes, start_node
from tour.renderers.vtk_scene import load_mesh


def free_distance(p, yaw, reach=30.0, step=0.02) -> float:
    """Free horizontal distance from p along yaw, by marching against the boxes."""
    d = g.direction(yaw, 0.0)
    lo, hi = 0.0, reach
    if not any(segment_hits_box(p, p + reach * d, b) for b in hall_boxes()):
        return reach
    while hi - lo > step:  # bisect for the first blocked length
        mid = (lo + hi) / 2
        if any(segment_hits_box(p, p + mid * d, b) for b in hall_boxes()):
            hi = mid
        else:
            lo = mid
    return lo


@pytest.fixture(scope="module")
def placed(tmp_path_factory):
    path = boxes_obj(hall_boxes(), tmp_path_factory.mktemp("hall") / "hall.obj")
    return grid_nodes(load_mesh(path), spacing=1.0)


def test_hall_nodes_look_down_the_hall_not_at_the_near_wall(placed):
    _, nodes = placed
    hall = [n for n in nodes if n.eye[1] < 3 and n.eye[0] != 5]
    assert len(hall) >= 12
    for n in hall:
        p = np.array(n.eye)
        along = 90.0 if p[0] < 5 else 270.0  # the far end of the hall
        off = abs((n.yaw - along + 180) % 360 - 180)
        assert off <= 20, (n.id, n.eye, n.yaw)
        # the view's free distance is most of the best one, far beyond the walls
        best = max(free_distance(p, y) for y in range(0, 360, 10))
        assert free_distance(p, n.yaw) >= 0.6 * best, (n.id, n.yaw)
        assert free_distance(p, n.yaw) > 3.5, (n.id, n.yaw)


def test_closet_nodes_look_toward_its_longer_side_or_the_door(placed):
    _, nodes = placed
    closet = [n for n in nodes if n.eye[1] > 3.2]
    assert closet
    for n in closet:
        p = np.array(n.eye)
        # the closet is 3 m east-west, 1.8 m north-south; the door opens south
        assert free_distance(p, n.yaw) > 1.5, (n.id, n.eye, n.yaw)


def test_start_is_in_the_hall_where_it_is_most_open(placed):
    floors, nodes = placed
    start = start_node(nodes, floors[0].id)
    assert start.eye[1] < 3
    assert start.openness == max(n.openness for n in nodes)
    assert 3 <= start.eye[0] <= 7  # the middle of the hall sees both ends


def test_baked_tour_carries_the_views_and_the_start(tmp_path):
    from tour.bake import _nodes_from_grid

    scene = tmp_path / "hall.obj"
    boxes_obj(hall_boxes(), scene)
    tour = _nodes_from_grid(scene, "vtk", "z", 1.0, 1.6, tmp_path)
    floors, nodes = grid_nodes(load_mesh(scene), spacing=1.0)
    assert tour.start == start_node(nodes, floors[0].id).id
    for n in nodes:
        v = tour.nodes[n.id].view
        assert (v.yaw, v.pitch, v.roll, v.fov) == (n.yaw, VIEW_PITCH, 0.0, 90.0)


def test_a_room_behind_a_closed_door_is_left_out(tmp_path, capfd):
    # the walls model's two rooms with a door leaf shut in the doorway: the
    # tour keeps only the room of the start, every kept node reachable
    from scene_models import walls_boxes

    from tour.bake import _nodes_from_grid

    scene = tmp_path / "shut.obj"
    boxes_obj(walls_boxes() + [(3.97, 4.03, 1.5, 2.5, 0.0, 2.1)], scene)
    tour = _nodes_from_grid(scene, "vtk", "z", 0.7, 1.6, tmp_path)
    sides = {tour.nodes[k].x < 4 for k in tour.nodes}
    assert len(sides) == 1 and len(tour.nodes) >= 10
    assert "left out" in capfd.readouterr().err
    seen, todo = set(), [tour.start]
    while todo:
        k = todo.pop()
        if k not in seen:
            seen.add(k)
            todo.extend(tour.neighbours(k))
    assert seen == set(tour.nodes)
