"""The node's surroundings: a cube of six textured quads around the eye.

All six faces come from one padded 3×2 atlas (tour.atlas.atlas): each face
is grown by PAD pixels from its neighbours, and each quad's texture
coordinates cover exactly its face's interior, so the GPU's linear filter runs
across cube edges exactly as the CPU reference does (no seams, without
GL_TEXTURE_CUBE_MAP_SEAMLESS). Minification is filtered by a face pyramid
(N, N/2, N/4, …): the level drawn is the smallest whose texels per degree
reach the window's pixels per degree.
"""

from __future__ import annotations

import math
import weakref
from collections import OrderedDict

import numpy as np
import vtk
from vtk.util import numpy_support

from .. import geometry as g
from ..cubemap import CubeMap
from ..atlas import PAD
from .textures import texture, to_uint8

#: Half-size of the drawn cube in metres: far beyond any hotspot.
SKY = 1000.0

#: The smallest pyramid level kept.
MIN_LEVEL = 32


class Pyramid:
    """Display atlases of one cube at sizes N, N/2, … down to MIN_LEVEL.

    Atlases are kept bottom row first, as VTK images are, so a texture shares
    their memory instead of copying them.
    """

    def __init__(self, cube: CubeMap, preview: bool = False):
        cube = CubeMap({f: to_uint8(a) for f, a in cube.faces.items()})
        self.preview = preview
        self.levels: list[tuple[int, np.ndarray]] = []
        n = cube.size
        while True:
            level = cube.resized(n)
            self.levels.append((n, np.ascontiguousarray(level.atlas()[::-1])))
            if n // 2 < MIN_LEVEL or n % 2:
                break
            n //= 2

    @property
    def size(self) -> int:
        return self.levels[0][0]

    @property
    def nbytes(self) -> int:
        return sum(a.nbytes for _, a in self.levels)

    def level_for(self, fov: float, height: int) -> int:
        """Index of the level to draw for a vertical fov in a window this tall."""
        need = height / math.tan(math.radians(fov) / 2) - 1e-6
        best = 0
        for i, (n, _) in enumerate(self.levels):
            if n >= need:
                best = i
        return best


def _quads(n: int, k: int = 1) -> vtk.vtkPolyData:
    """Six faces, each a k×k grid of quads, textured onto their interiors in the atlas."""
    m = n + 2 * PAD
    width, height = 3 * m, 2 * m
    s = np.linspace(-1.0, 1.0, k + 1)
    a, b = np.meshgrid(s, -s)  # row 0 at the top (b = +1)
    points, tcoords, cells = [], [], []
    for i, face in enumerate(g.FACES):
        f, r, u = g.frame(face)
        ox, oy = (i % 3) * m + PAD, (i // 3) * m + PAD
        points.append(SKY * (f + a[..., None] * r + b[..., None] * u).reshape(-1, 3))
        # Texel edges: a = -1 is the left edge of the face's column 0.
        col = ox + (a + 1) * n / 2
        row = oy + (1 - b) * n / 2
        tcoords.append(np.stack([col / width, 1 - row / height], -1).reshape(-1, 2))
        base = i * (k + 1) ** 2
        for y in range(k):
            for x in range(k):
                p = base + y * (k + 1) + x
                cells.append((p, p + 1, p + k + 2, p + k + 1))
    poly = vtk.vtkPolyData()
    pts = vtk.vtkPoints()
    pts.SetData(numpy_support.numpy_to_vtk(np.concatenate(points), deep=1))
    poly.SetPoints(pts)
    cell_array = vtk.vtkCellArray()
    for c in cells:
        cell_array.InsertNextCell(4, c)
    poly.SetPolys(cell_array)
    poly.GetPointData().SetTCoords(numpy_support.numpy_to_vtk(
        np.concatenate(tcoords).astype(np.float32), deep=1))
    return poly


class TexturePool:
    """Atlases uploaded as textures, by (pyramid, level), within a byte budget.

    Uploading a 1024² level takes ~30 ms on llvmpipe; uploading the current
    level of each cached neighbour ahead of time (``preload``, at idle) makes a
    jump to it just a texture swap. Textures on screen are never dropped.
    """

    def __init__(self, budget: int):
        self.budget = int(budget)
        # (id, level) -> (weak reference to the pyramid, texture, bytes). Weak, so
        # a pyramid the cache dropped is freed; checked, as ids are reused.
        self._items: OrderedDict = OrderedDict()
        self.in_use: set = set()

    def _key(self, pyramid: Pyramid, level: int):
        key = (id(pyramid), level)
        item = self._items.get(key)
        if item is not None and item[0]() is not pyramid:
            del self._items[key]
        return key

    def has(self, pyramid: Pyramid, level: int) -> bool:
        return self._key(pyramid, level) in self._items

    def get(self, pyramid: Pyramid, level: int) -> vtk.vtkTexture:
        key = self._key(pyramid, level)
        if key not in self._items:
            atlas = pyramid.levels[level][1]
            self._items[key] = (weakref.ref(pyramid), texture(atlas, bottom_up=True), atlas.nbytes)
        self._items.move_to_end(key)
        self._trim()
        return self._items[key][1]

    def preload(self, pyramid: Pyramid, level: int, renderer) -> None:
        """Upload now (the caller's frame time), so a later jump only swaps."""
        t = self.get(pyramid, level)
        renderer.GetRenderWindow().MakeCurrent()
        t.Load(renderer)

    @property
    def nbytes(self) -> int:
        return sum(b for _, _, b in self._items.values())

    def _trim(self) -> None:
        total = self.nbytes
        # never the texture just asked for (the last): get() hands it out next
        for key in list(self._items)[:-1]:
            if total <= self.budget:
                break
            _, t, b = self._items[key]
            if t in self.in_use:
                continue
            del self._items[key]
            total -= b


class Skybox:
    """One textured cube actor showing one pyramid level of a node."""

    def __init__(self, pool: TexturePool, scale: float = 1.0):
        self.pool = pool
        self.actor = vtk.vtkActor()
        self.mapper = vtk.vtkPolyDataMapper()
        self.actor.SetMapper(self.mapper)
        prop = self.actor.GetProperty()
        prop.LightingOff()
        prop.SetAmbient(1.0)
        prop.SetDiffuse(0.0)
        self.actor.SetScale(scale)
        self.pyramid: Pyramid | None = None
        self.level: int | None = None
        self.yaw_offset = 0.0
        self._sizes: dict[int, vtk.vtkPolyData] = {}

    def show(self, pyramid: Pyramid, fov: float, height: int, yaw_offset: float = 0.0) -> bool:
        """Draw the level of ``pyramid`` that this fov needs; True if a texture
        was (re)uploaded."""
        level = pyramid.level_for(fov, height)
        # World yaw = face yaw + yaw_offset; yaw is clockwise, VTK's RotateZ counter-clockwise.
        self.actor.SetOrientation(0.0, 0.0, -yaw_offset)
        self.yaw_offset = yaw_offset
        if pyramid is self.pyramid and level == self.level:
            return False
        n = pyramid.levels[level][0]
        if n not in self._sizes:
            self._sizes[n] = _quads(n)
        self.mapper.SetInputData(self._sizes[n])
        old = self.actor.GetTexture()
        self.pool.in_use.discard(old)
        tex = self.pool.get(pyramid, level)
        self.pool.in_use.add(tex)
        self.actor.SetTexture(tex)
        self.pyramid, self.level = pyramid, level
        return True

    def relevel(self, fov: float, height: int) -> bool:
        """Draw the level a new fov needs (True if a texture was uploaded)."""
        return self.pyramid is not None and self.show(self.pyramid, fov, height, self.yaw_offset)

    @property
    def drawn_size(self) -> int | None:
        """Face size of the level drawn."""
        return None if self.pyramid is None else self.pyramid.levels[self.level][0]
