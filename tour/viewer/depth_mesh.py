"""A node drawn as a depth-displaced mesh: per face a grid whose vertices lie
at the eye + ray · distance, textured with the colour face.

The grid's vertices are the depth pixels' centres (every one up to MESH_MAX a
side, evenly picked beyond), plus a ring on the face's edges so that the six
faces meet. The ring is extrapolated in 1/z (z the distance along the face's
axis), which is affine across the face for a plane: on walls, floors and
ceilings the ring lies exactly on the surface and on the edge's rays.
A triangle whose corners' distances differ by more than JUMP (relative) is
split off: no rubber sheet spans a door frame and the room behind it. It is
drawn instead as a flap of its own, every corner pushed back along its ray
to the farthest corner's distance and coloured as that corner: a sliver of
the background reaching under the foreground's silhouette, which fills the crack a step aside would open
and is hidden behind the foreground otherwise. ``inf`` (nothing hit) is drawn
at FAR, a far sphere that stands in for the sky. Where the surface is one
plane across a block of whole cells (1/z affine in the face coordinates),
the block is a fan from its centre to its corners and to the vertices its
neighbours have on its edges: a wall costs tens of triangles, not
thousands, and meets its neighbours vertex to vertex.
"""

from __future__ import annotations

import numpy as np
import vtk
from numpy.lib.stride_tricks import sliding_window_view
from vtk.util import numpy_support

from .. import geometry as g
from ..atlas import PAD

#: Grid cells per face edge at most: the demo's 128² depth is drawn whole (at
#: 64² its attic pair floor1-02>03 fell under the mid-flight test's 3 dB gain);
#: with planar blocks merged, a flight frame costs 1.09× the CPU of 64²
#: (bench_flight.py --against, load 6.5).
MESH_MAX = 128

#: Where rays that hit nothing are drawn, metres (inside the sky's cube).
FAR = 900.0

#: Largest relative difference of distances within one triangle.
JUMP = 0.2

#: Square blocks of cells (sides in cells, largest first) drawn as a fan of
#: a few triangles where the surface is one plane across them, within PLANAR
#: (relative, of 1/z). A plane is affine in 1/z across a face, so a wall is a
#: few large blocks; the texture is looked up per pixel through the ray
#: (flight.py's MESH_SHADER), so large triangles sample it exactly.
BLOCKS, PLANAR = (32, 16, 8, 4, 2), 1e-3

#: Added to the texture coordinates of the flaps: the shader takes their
#: colour from the coordinates given, not through the ray.
FLAP_MARK = 10.0


def _extend(w: np.ndarray, a: np.ndarray, axis: int, cut: float) -> np.ndarray:
    """``w`` with one more sample at each end along ``axis`` (at a = -1 and
    +1), linearly extrapolated from the two nearest; the nearest alone where
    those two lie across a jump."""
    w = np.moveaxis(w, axis, 0)
    out = [w]
    for first, second, edge in ((0, 1, -1.0), (-1, -2, 1.0)):
        w0, w1 = w[first], w[second]
        if len(a) > 1:
            e = w0 + (w0 - w1) * (edge - a[first]) / (a[first] - a[second])
            smooth = np.abs(w0 - w1) <= cut * np.minimum(w0, w1)
            e = np.where(smooth & (e > 0), e, w0)
        else:
            e = w0
        out.insert(0 if first == 0 else len(out), e[None])
    return np.moveaxis(np.concatenate(out), 0, axis)


def _planar_blocks(w: np.ndarray, a: np.ndarray, b: np.ndarray, whole: np.ndarray):
    """Blocks of cells (BLOCKS sides, aligned to multiples of the side) where
    1/z ``w`` is affine in (a, b) within PLANAR at every vertex and every cell
    is whole (no triangle split): (claimed cells, [(row, column, side)])."""
    claimed = np.zeros_like(whole)
    blocks = []
    for s in BLOCKS:
        if s > whole.shape[0]:
            continue
        free = sliding_window_view(whole & ~claimed, (s, s))[::s, ::s].all((-1, -2))
        wv, av, bv = (sliding_window_view(x, (s + 1, s + 1))[::s, ::s] for x in (w, a, b))
        w0, a0, b0 = wv[..., :1, :1], av[..., :1, :1], bv[..., :1, :1]
        fit = (w0 + (wv[..., :1, s:] - w0) / (av[..., :1, s:] - a0) * (av - a0)
               + (wv[..., s:, :1] - w0) / (bv[..., s:, :1] - b0) * (bv - b0))
        good = free & (np.abs(fit - wv) <= PLANAR * wv).all((-1, -2))
        for i, j in np.argwhere(good):
            claimed[i * s:(i + 1) * s, j * s:(j + 1) * s] = True
            blocks.append((i * s, j * s, s))
    return claimed, blocks


def _fan(i: int, j: int, s: int, m: int, meets: np.ndarray) -> np.ndarray:
    """Triangles of a block of s × s cells from vertex (i, j) of a grid m
    vertices wide: a fan from its centre to its corners and to every vertex
    on its edges that a neighbour (or the next face, on the face's border)
    ``meets``, so that it meets its neighbours vertex to vertex (a
    T-junction's rounding lets single pixels through)."""
    k = np.arange(s)
    rows = np.concatenate([np.full(s, i), i + k, np.full(s, i + s), i + s - k])
    cols = np.concatenate([j + k, np.full(s, j + s), j + s - k, np.full(s, j)])
    ring = rows * m + cols
    ring = ring[meets[ring]]
    centre = (i + s // 2) * m + j + s // 2
    return np.stack([np.full(len(ring), centre), np.roll(ring, -1), ring], 1)


class FaceGrid:
    """One face's mesh: points (relative to the eye, the faces' own frame),
    the triangles kept, and the grid's face-plane coordinates for texturing.
    Points from ``flaps_from`` on are the flaps' (coloured as given by a, b);
    with ``merge``, planar blocks of cells are a fan of a few triangles each."""

    def __init__(self, face: str, depth: np.ndarray, cells: int = MESH_MAX, merge: bool = True):
        n = depth.shape[0]
        k = min(n, cells)
        idx = (np.arange(k) * n) // k + n // (2 * k)
        a = g.face_coords(n)[idx]
        t = np.asarray(depth, np.float64)[np.ix_(idx, idx)]
        t = np.where(np.isfinite(t) & (t > 0), np.minimum(t, FAR), FAR)
        # Rows run down the face (b from +1 to -1), columns along a.
        norm = np.sqrt(1 + a[None, :] ** 2 + a[:, None] ** 2)
        w = norm / t                                      # 1 / z
        w = _extend(_extend(w, a, 1, JUMP), a, 0, JUMP)   # row j has b = -a[j]
        ax = np.concatenate([[-1.0], a, [1.0]])
        a, b = np.meshgrid(ax, -ax)
        f, r, u = g.frame(face)
        d = f + a[..., None] * r + b[..., None] * u
        points = (d / w[..., None]).reshape(-1, 3)
        dist = np.linalg.norm(points, axis=1)
        m = k + 2
        p = np.arange(m * m).reshape(m, m)[:-1, :-1].ravel()
        tris = np.concatenate([np.stack([p, p + m, p + 1], 1),
                               np.stack([p + 1, p + m, p + m + 1], 1)])
        dt = dist[tris]
        keep = dt.max(1) <= (1 + JUMP) * dt.min(1)
        split = tris[~keep]
        drawn = tris[keep]
        if merge:
            c = m - 1
            claimed, blocks = _planar_blocks(w, a, b, (keep[:c * c] & keep[c * c:]).reshape(c, c))
            cell = np.concatenate([np.arange(c * c)] * 2)[keep]
            drawn = drawn[~claimed.ravel()[cell]]
            meets = np.zeros((m, m), bool)
            meets[[0, -1], :] = meets[:, [0, -1]] = True    # the next face's ring meets these
            meets = meets.ravel()
            meets[drawn.ravel()] = True
            for i, j, s in blocks:
                meets[[i * m + j, i * m + j + s, (i + s) * m + j, (i + s) * m + j + s]] = True
            drawn = np.concatenate([drawn] + [_fan(i, j, s, m, meets) for i, j, s in blocks])
        # The flaps: corners of their own, at the farthest corner's distance.
        flap = points[split] * (dt[~keep].max(1)[:, None] / dt[~keep])[..., None]
        # Only the grid's vertices a triangle uses, in their order.
        used = np.zeros(len(points), bool)
        used[drawn.ravel()] = True
        index = np.cumsum(used) - 1
        self.flaps_from = int(used.sum())
        self.points = np.concatenate([points[used], flap.reshape(-1, 3)])
        # Coloured as their farthest corner: the background, not the
        # foreground's colours smeared at the background's distance.
        far = np.repeat(split[np.arange(len(split)), dt[~keep].argmax(1)], 3)
        self.a = np.concatenate([a.ravel()[used], a.ravel()[far]])
        self.b = np.concatenate([b.ravel()[used], b.ravel()[far]])
        self.triangles = np.concatenate([index[drawn].reshape(-1, 3),
                                         self.flaps_from + np.arange(3 * len(split)).reshape(-1, 3)])
        # The truncated pyramid holding every point: the face's square at the
        # nearest and the farthest distance along its axis (for culling).
        z = self.points @ f
        self.nearest = float(np.linalg.norm(self.points, axis=1).min())
        square = np.array([f + i * r + j * u for i in (-1, 1) for j in (-1, 1)])
        self.corners = np.concatenate([square * z.min(), square * z.max()])

    def polydata(self, n: int) -> vtk.vtkPolyData:
        """The mesh with texture coordinates on a padded tile of face size
        ``n`` (the flaps' marked by FLAP_MARK added)."""
        m = n + 2 * PAD
        col = PAD + (self.a + 1) * n / 2
        row = PAD + (1 - self.b) * n / 2
        tcoords = np.stack([col / m, 1 - row / m], -1)
        tcoords[self.flaps_from:] += FLAP_MARK
        tcoords = tcoords.astype(np.float32)
        poly = vtk.vtkPolyData()
        pts = vtk.vtkPoints()
        pts.SetData(numpy_support.numpy_to_vtk(self.points.astype(np.float32), deep=1))
        poly.SetPoints(pts)
        offsets = np.arange(0, 3 * len(self.triangles) + 1, 3, dtype=np.int64)
        cells = vtk.vtkCellArray()
        cells.SetData(numpy_support.numpy_to_vtkIdTypeArray(offsets, deep=1),
                      numpy_support.numpy_to_vtkIdTypeArray(
                          self.triangles.astype(np.int64).ravel(), deep=1))
        poly.SetPolys(cells)
        poly.GetPointData().SetTCoords(numpy_support.numpy_to_vtk(tcoords, deep=1))
        return poly


def tile_scale(n: int) -> float:
    """k in texture coordinates = 0.5 + k·(a, b) on a padded tile of face size n."""
    return n / (2.0 * (n + 2 * PAD))


def node_grids(depth_cube, cells: int = MESH_MAX, merge: bool = True) -> list[FaceGrid]:
    """The six face grids of a node's depth cube, in g.FACES order."""
    return [FaceGrid(f, depth_cube.faces[f], cells, merge) for f in g.FACES]
