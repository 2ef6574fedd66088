"""atlas: a 3×2 layout of the faces each grown by PAD pixels; the diagonal of
each corner block (looking exactly along an edge of the cube) is the mean of
both neighbouring faces, and 8-bit borders are rounded, never truncated."""

import numpy as np
import pytest

from directions import direction_cube
from tour import CubeMap
from tour import geometry as g
from tour.atlas import PAD, atlas


def padded(at, k, n):
    m = n + 2 * PAD
    ox, oy = (k % 3) * m, (k // 3) * m
    return at[oy:oy + m, ox:ox + m]


@pytest.mark.parametrize("n", [6, 16])
def test_the_atlas_is_three_by_two_padded_faces(n):
    cube = direction_cube(n)
    at = atlas(cube.stack())
    m = n + 2 * PAD
    assert at.shape == (2 * m, 3 * m, 3) and at.dtype == np.float32
    for k, f in enumerate(g.FACES):
        np.testing.assert_array_equal(padded(at, k, n)[PAD:-PAD, PAD:-PAD], cube.faces[f])


@pytest.mark.parametrize("n", [8, 15])
def test_corner_diagonals_look_along_the_edge_between_the_two_neighbours(n):
    at = atlas(direction_cube(n).stack())
    m = n + 2 * PAD
    for k, f in enumerate(g.FACES):
        _, r, u = g.frame(f)
        p = padded(at, k, n)
        for i in range(PAD):
            j = m - 1 - i
            for (y, x), (sr, su) in (((i, i), (-1, 1)), ((i, j), (1, 1)),
                                     ((j, i), (-1, -1)), ((j, j), (1, -1))):
                v = p[y, x].astype(np.float64)
                # halfway between the two faces: as far along r as along u
                assert abs(v @ r * sr - v @ u * su) < 1e-5, (f, y, x)
                assert v @ r * sr > 0 and v @ u * su > 0


def facing(v):
    return next(f for f in g.FACES if np.array_equal(g.frame(f)[0], v))


def test_8_bit_corner_diagonals_are_rounded_means_without_overflow():
    """Plain faces: a border pixel is its neighbour's value, a corner diagonal
    the mean of two, rounded to even (203.5 -> 204), never wrapped past 255."""
    value = dict(zip(g.FACES, (200, 201, 207, 202, 250, 253)))
    n = 6
    cube = CubeMap({f: np.full((n, n, 3), value[f], np.uint8) for f in g.FACES})
    at = atlas(cube.stack())
    assert at.dtype == np.uint8
    m = n + 2 * PAD
    for k, f in enumerate(g.FACES):
        _, r, u = g.frame(f)
        p = padded(at, k, n)[..., 0].astype(int)
        assert (p[PAD:-PAD, :PAD] == value[facing(-r)]).all()      # left border
        assert (p[:PAD, PAD:-PAD] == value[facing(u)]).all()       # top border
        for i in range(PAD):
            j = m - 1 - i
            for (y, x), (sr, su) in (((i, i), (-1, 1)), ((i, j), (1, 1)),
                                     ((j, i), (-1, -1)), ((j, j), (1, -1))):
                a, b = value[facing(sr * r)], value[facing(su * u)]
                assert p[y, x] == np.rint((a + b) / 2), (f, y, x)
