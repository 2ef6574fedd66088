"""The depth-displaced mesh of a node: on a plain box room the vertices,
the ring on the faces' edges included, lie on the walls, and no triangle is
split; its walls are fewer, larger triangles tiling each face once without
cracks; across a jump in depth the triangles become flaps at the far side."""

import numpy as np

from tour import CubeMap
from tour import geometry as g
from tour.viewer.depth_mesh import FAR, FaceGrid, node_grids

ROOM = np.array([5.0, 4.0, 2.7])
EYE = np.array([1.2, 1.3, 1.6])


def empty_room_depth(n: int) -> CubeMap:
    faces = {}
    for f in g.FACES:
        d = g.face_directions(f, n)
        d = d / np.linalg.norm(d, axis=-1, keepdims=True)
        with np.errstate(divide="ignore"):
            ts = (np.where(d > 0, ROOM, 0.0) - EYE) / d
        faces[f] = np.where(ts > 0, ts, np.inf).min(-1).astype(np.float32)
    return CubeMap(faces)


def test_every_vertex_of_a_box_room_lies_on_its_walls_and_nothing_is_split():
    for grid in node_grids(empty_room_depth(48), merge=False):
        p = grid.points + EYE
        off = np.minimum(np.abs(p), np.abs(p - ROOM)).min(-1)
        # Exact on the walls; where a crease of the room passes between a
        # face's last two samples the ring is off by a fraction of a cell.
        assert np.mean(off < 1e-4) > 0.98 and off.max() < 0.03, off.max()
        assert len(grid.triangles) == 2 * (48 + 1) ** 2 and len(grid.points) == (48 + 2) ** 2


def _turns(ab) -> np.ndarray:
    """Twice the signed areas of triangles given by their (a, b) corners."""
    u, v = ab[:, 1] - ab[:, 0], ab[:, 2] - ab[:, 0]
    return u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0]


def _on_walls(grid) -> float:
    """The share of the face square (in a, b) covered by triangles whose
    centroid lies on a wall of the room."""
    ab = np.stack([grid.a, grid.b], -1)[grid.triangles]
    area = np.abs(_turns(ab)) / 2
    centroid = grid.points[grid.triangles].mean(1) + EYE
    off = np.minimum(np.abs(centroid), np.abs(centroid - ROOM)).min(-1)
    return float(area[off < 1e-4].sum() / 4.0)


def test_a_box_room_s_walls_are_fewer_triangles_tiling_each_face_once_without_cracks():
    depth = empty_room_depth(48)
    for merged, full in zip(node_grids(depth), node_grids(depth, merge=False)):
        assert len(merged.triangles) < len(full.triangles) / 1.5
        assert len(merged.points) < len(full.points) / 1.5
        # Watertight: every edge inside the face is shared by two triangles
        # (a T-junction would leave one side's edge alone), those on the
        # face's border by one.
        edges = np.sort(np.concatenate([merged.triangles[:, [0, 1]], merged.triangles[:, [1, 2]],
                                        merged.triangles[:, [2, 0]]]), 1)
        edges, count = np.unique(edges, axis=0, return_counts=True)
        a, b = merged.a[edges], merged.b[edges]
        border = ((np.abs(a) == 1).all(1) & (a[:, 0] == a[:, 1])) | ((np.abs(b) == 1).all(1) & (b[:, 0] == b[:, 1]))
        assert (count[border] == 1).all() and (count[~border] == 2).all()
        # The triangles tile the face square once: all turn the same way and
        # their areas in (a, b) add up to the square's.
        ab = np.stack([merged.a, merged.b], -1)[merged.triangles]
        turn = _turns(ab)
        assert (turn < 0).all() or (turn > 0).all()
        assert np.isclose(np.abs(turn).sum() / 2, 4.0)
        # Large triangles only where the room is one wall: no more of the face
        # off the walls than the full grid has (its cells across the creases).
        assert _on_walls(merged) >= _on_walls(full) - 1e-9


def test_a_jump_in_depth_becomes_flaps_at_the_far_side_and_inf_goes_far():
    depth = np.full((16, 16), 2.0, np.float32)
    depth[:, 8:] = 6.0
    depth[0, 0] = np.inf
    grid = FaceGrid("py", depth)
    dist = np.linalg.norm(grid.points, axis=1)[grid.triangles]
    # No triangle spans the jump: within each one the distances agree.
    assert (dist.max(1) <= 1.2 * dist.min(1)).all()
    assert np.isclose(dist, 6.0, rtol=0.05).any() and np.isclose(dist, FAR, rtol=0.01).any()
    # Flaps sit at the far side of the jump (6 m, never between 2 and 6).
    between = (dist > 2.5) & (dist < 5.5)
    assert not between.any()
    # ... and take the far side's colours: their texture lies in the far half.
    grid_points = (16 + 2) ** 2
    flap = np.arange(len(grid.points)) >= grid_points
    at_six = np.isclose(np.linalg.norm(grid.points, axis=1), 6.0, rtol=0.05)
    assert (flap & at_six).any()
    assert (grid.a[flap & at_six] > 0).all()
