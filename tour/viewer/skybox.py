"""The node's surroundings: a cube of six textured quads around the eye.

Each face is its own texture: the face grown by PAD pixels from its
neighbours (the tiles of tour.atlas's padded atlas), and each quad's texture
coordinates cover exactly the face's interior, so the GPU's linear filter
runs across cube edges exactly as the CPU reference does (no seams, without
GL_TEXTURE_CUBE_MAP_SEAMLESS). Six face textures rather than one atlas: on
Mesa llvmpipe a 1024² face uploads in ~2 ms, the whole 3×2 atlas in ~45 ms
(a 2048² face in ~20 ms, the atlas in ~210 ms), and one face at a time is
work that can be spread over frames. Minification is filtered by a face
pyramid (N, N/2, N/4, …): the level drawn is the smallest whose texels per
degree reach the window's pixels per degree.
"""

from __future__ import annotations

import math
import weakref
from collections import OrderedDict
from functools import lru_cache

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

#: Texture bytes a progressive step uploads (at least one face): about 2 ms
#: of llvmpipe time, so a jump or a landed decode never stalls a frame.
UPLOAD_BYTES = 4 * 2**20

#: The face actors' fragment shader: the texel and the actor's opacity, no
#: more. VTK's default one (colour terms, lighting branches, a discard)
#: draws the same pixels but costs llvmpipe a fifth of a turning frame more
#: (measured at 1280×720: 17.6 → 13.7 ms of CPU for the cube).
FACE_SHADER = """//VTK::System::Dec
in vec2 tcoordVCVSOutput;
uniform sampler2D actortexture;
uniform float opacityUniform;
//VTK::Output::Dec
void main()
{
  gl_FragData[0] = vec4(texture(actortexture, tcoordVCVSOutput).rgb, opacityUniform);
}
"""


class Pyramid:
    """Padded faces of one cube at sizes N, N/2, … down to MIN_LEVEL.

    Each level is a (6, N + 2·PAD, N + 2·PAD, 3) uint8 stack in g.FACES
    order, every face bottom row first, as VTK images are, so a texture
    shares its memory instead of copying it.
    """

    def __init__(self, cube: CubeMap, preview: bool = False):
        cube = CubeMap({f: to_uint8(a) for f, a in cube.faces.items()})
        self.preview = preview
        self.levels: list[tuple[int, np.ndarray]] = []
        n = cube.size
        while True:
            self.levels.append((n, tiles(cube.resized(n).atlas())))
            if n // 2 < MIN_LEVEL or n % 2:
                break
            n //= 2

    @property
    def size(self) -> int:
        return self.levels[0][0]

    @property
    def nbytes(self) -> int:
        return sum(a.nbytes for _, a in self.levels)

    def face_bytes(self, level: int) -> int:
        return self.levels[level][1][0].nbytes

    def level_for(self, fov: float, height: int) -> int:
        """Index of the level to draw for a vertical fov in a window this tall."""
        need = height / math.tan(math.radians(fov) / 2) - 1e-6
        best = 0
        for i, (n, _) in enumerate(self.levels):
            if n >= need:
                best = i
        return best


def tiles(atlas: np.ndarray) -> np.ndarray:
    """The six padded faces of a 3×2 padded atlas, each bottom row first."""
    m = atlas.shape[0] // 2
    stack = atlas.reshape(2, m, 3, m, -1).transpose(0, 2, 1, 3, 4).reshape(6, m, m, -1)
    return np.ascontiguousarray(stack[:, ::-1])


def _quads(n: int, face: int, k: int = 1) -> vtk.vtkPolyData:
    """One face as a k×k grid of quads, textured onto its padded tile's interior."""
    m = n + 2 * PAD
    s = np.linspace(-1.0, 1.0, k + 1)
    a, b = np.meshgrid(s, -s)  # row 0 at the top (b = +1)
    f, r, u = g.frame(g.FACES[face])
    points = SKY * (f + a[..., None] * r + b[..., None] * u).reshape(-1, 3)
    # Texel edges: a = -1 is the left edge of the face's column 0.
    col = PAD + (a + 1) * n / 2
    row = PAD + (1 - b) * n / 2
    tcoords = np.stack([col / m, 1 - row / m], -1).reshape(-1, 2)
    poly = vtk.vtkPolyData()
    pts = vtk.vtkPoints()
    pts.SetData(numpy_support.numpy_to_vtk(points, deep=1))
    poly.SetPoints(pts)
    cell_array = vtk.vtkCellArray()
    for y in range(k):
        for x in range(k):
            p = y * (k + 1) + x
            cell_array.InsertNextCell(4, (p, p + 1, p + k + 2, p + k + 1))
    poly.SetPolys(cell_array)
    poly.GetPointData().SetTCoords(numpy_support.numpy_to_vtk(tcoords.astype(np.float32), deep=1))
    return poly


@lru_cache(maxsize=96)
def _face_geometry(n: int, face: int) -> vtk.vtkPolyData:
    """One face's quad for faces of size n, shared by every skybox."""
    return _quads(n, face)


class TexturePool:
    """Face textures by (pyramid, level, face), within a byte budget.

    Uploading the current level of each cached neighbour ahead of time
    (``preload``, a face per idle tick) makes a jump to it a swap. The budget
    bounds the textures kept for later: the ones on screen (drawn by a
    Skybox of this pool, or added to ``in_use``) and the ones just asked for
    are never dropped, whatever their size, so a narrow view of large faces
    always gets its full-resolution level even from a small pool.
    """

    def __init__(self, budget: int):
        self.budget = int(budget)
        # (id, level, face) -> (weak reference to the pyramid, texture, bytes). Weak,
        # so a pyramid the cache dropped is freed; checked, as ids are reused.
        self._items: OrderedDict = OrderedDict()
        self.in_use: set = set()
        self.skies: list = []

    def _key(self, pyramid: Pyramid, level: int, face: int):
        key = (id(pyramid), level, face)
        item = self._items.get(key)
        if item is not None and item[0]() is not pyramid:
            del self._items[key]
        return key

    def has_face(self, pyramid: Pyramid, level: int, face: int) -> bool:
        return self._key(pyramid, level, face) in self._items

    def has(self, pyramid: Pyramid, level: int) -> bool:
        """Whether all six faces of this level are made."""
        return all(self.has_face(pyramid, level, i) for i in range(6))

    def get(self, pyramid: Pyramid, level: int, face: int) -> vtk.vtkTexture:
        """The texture of one face of a level, made if needed (uploaded when
        first drawn); it stays until the next call at least, and while on screen."""
        key = self._key(pyramid, level, face)
        item = self._items.get(key)
        if item is None:
            tile = pyramid.levels[level][1][face]
            item = (weakref.ref(pyramid), texture(tile, bottom_up=True), tile.nbytes)
            self._items[key] = item
        self._items.move_to_end(key)
        self._trim(keep=key)
        return item[1]

    def on_screen(self) -> set:
        return self.in_use | {a.GetTexture() for s in self.skies for a in s.actors}

    def fits(self, pyramid: Pyramid, level: int) -> bool:
        """Whether this level could be kept beside the textures kept now
        (preloading one that does not would only evict another preload)."""
        shown = self.on_screen()
        spare = sum(b for k, (_, t, b) in self._items.items()
                    if t not in shown and k[:2] != (id(pyramid), level))
        return spare + 6 * pyramid.face_bytes(level) <= self.budget

    def preload(self, pyramid: Pyramid, level: int, renderer) -> bool:
        """Upload the next face of this level not yet made (the caller's
        frame time), so a later jump only swaps; False if none was left or
        the window has no context yet (a texture loaded before the first
        frame fails, and can crash Mesa)."""
        if renderer.GetRenderWindow().GetNeverRendered():
            return False
        for face in range(6):
            if not self.has_face(pyramid, level, face):
                t = self.get(pyramid, level, face)
                renderer.GetRenderWindow().MakeCurrent()
                t.Load(renderer)
                # Load binds the texture to a unit until PostRender frees it;
                # a few dozen preloads would otherwise hold every unit there is.
                t.PostRender(renderer)
                return True
        return False

    def release(self, window) -> None:
        """Free every texture's GL storage (before the window is finalized)."""
        for _, t, _ in self._items.values():
            t.ReleaseGraphicsResources(window)
        self._items.clear()
        self.in_use.clear()

    @property
    def nbytes(self) -> int:
        return sum(b for _, _, b in self._items.values())

    def _trim(self, keep=None) -> None:
        """Drop the least recently used textures not on screen (nor ``keep``)
        until those left for later fit the budget."""
        shown = self.on_screen()
        spare = sum(b for _, t, b in self._items.values() if t not in shown)
        for key in list(self._items):
            if spare <= self.budget:
                break
            _, t, b = self._items[key]
            if t in shown or key == keep:
                continue
            del self._items[key]
            spare -= b


class Skybox:
    """Six textured face actors showing one pyramid level of a node.

    ``show`` may be given an upload allowance (bytes): faces whose texture at
    the level needed is not made yet, beyond it, keep what they drew (if
    ``keep``: the same node's preview or another level), else a small level
    of the pyramid, until ``upgrade`` reaches them.
    """

    def __init__(self, pool: TexturePool, scale: float = 1.0):
        self.pool = pool
        pool.skies.append(self)
        self.actors = []
        for _ in range(6):
            actor = vtk.vtkActor()
            actor.SetMapper(vtk.vtkPolyDataMapper())
            prop = actor.GetProperty()
            prop.LightingOff()
            prop.SetAmbient(1.0)
            prop.SetDiffuse(0.0)
            actor.GetShaderProperty().SetFragmentShaderCode(FACE_SHADER)
            actor.SetScale(scale)
            self.actors.append(actor)
        self.pyramid: Pyramid | None = None
        self.level: int | None = None
        self.yaw_offset = 0.0
        # What each face draws: (pyramid, level), or None.
        self.drawn: list = [None] * 6
        # Faces drawn from the level below while turning: face -> the full
        # level's texture, kept in the pool (see ``draft``).
        self._drafted: dict = {}

    # --- the actors as one ------------------------------------------------

    def add_to(self, renderer) -> None:
        for a in self.actors:
            renderer.AddActor(a)

    @property
    def visible(self) -> bool:
        return bool(self.actors[0].GetVisibility())

    def set_visible(self, on: bool) -> None:
        for a in self.actors:
            a.SetVisibility(bool(on))

    def set_scale(self, scale: float) -> None:
        for a in self.actors:
            a.SetScale(scale)

    def set_opacity(self, opacity: float) -> None:
        for a in self.actors:
            a.GetProperty().SetOpacity(opacity)

    def clear(self) -> None:
        self._undraft()
        for a in self.actors:
            a.SetTexture(None)
        self.pyramid, self.level, self.drawn = None, None, [None] * 6

    # --- turning ------------------------------------------------------------

    def draft(self, on: bool) -> bool:
        """While turning (``on``): each face drawn at the level needed is drawn
        from the level below where that is on the GPU already (a quarter of
        the texels: llvmpipe samples it ~4 ms quicker a 1280×720 frame), its
        full texture kept; off: the full level again, uploading nothing.
        Still frames are the level needed, exactly. True if a face changed."""
        pyramid, level = self.pyramid, self.level
        if not on:
            changed = bool(self._drafted)
            for face in list(self._drafted):
                if self.drawn[face] == (pyramid, level + 1):
                    self._draw(face, level)
            self._undraft()
            return changed
        if pyramid is None or level + 1 >= len(pyramid.levels):
            return False
        changed = False
        for face in range(6):
            d = self.drawn[face]
            if d is None or d[0] is not pyramid or d[1] != level or face in self._drafted \
                    or not self.pool.has_face(pyramid, level + 1, face):
                continue
            full = self.actors[face].GetTexture()
            self._drafted[face] = full
            self.pool.in_use.add(full)
            self._draw(face, level + 1)
            changed = True
        return changed

    @property
    def drafted(self) -> bool:
        return bool(self._drafted)

    def _undraft(self) -> None:
        for t in self._drafted.values():
            self.pool.in_use.discard(t)
        self._drafted = {}

    # --- what is drawn ----------------------------------------------------

    def show(self, pyramid: Pyramid, fov: float, height: int, yaw_offset: float = 0.0,
             uploads: int | None = None, keep: bool = False) -> bool:
        """Draw the level of ``pyramid`` that this fov needs, uploading at
        most ``uploads`` bytes of faces (None: all; at least one face if > 0;
        0: only faces already made, stand-ins for the rest); True if anything
        changed."""
        level = pyramid.level_for(fov, height)
        # World yaw = face yaw + yaw_offset; yaw is clockwise, VTK's RotateZ counter-clockwise.
        for a in self.actors:
            a.SetOrientation(0.0, 0.0, -yaw_offset)
        self.yaw_offset = yaw_offset
        if pyramid is not self.pyramid:
            keep = keep and self.pyramid is not None
        self._undraft()
        self.pyramid, self.level = pyramid, level
        return self._fill(uploads, keep)

    def upgrade(self, uploads: int | None = UPLOAD_BYTES) -> bool:
        """Bring faces still on a stand-in to the level needed (at most
        ``uploads`` bytes); True if any face changed."""
        return self.pending and self._fill(uploads, keep=True)

    def relevel(self, fov: float, height: int) -> bool:
        """Draw the level a new fov needs, completely (True if a face changed)."""
        if self.pyramid is None or self.pyramid.level_for(fov, height) == self.level:
            return False
        return self.show(self.pyramid, fov, height, self.yaw_offset, keep=True)

    @property
    def pending(self) -> bool:
        """Whether some face still draws something else than the level needed
        (not counting faces drafted while turning)."""
        if self._drafted:
            return any(d is None or d[0] is not self.pyramid or d[1] != self.level
                       for i, d in enumerate(self.drawn) if i not in self._drafted)
        return self.pyramid is not None and any(
            d is None or d[0] is not self.pyramid or d[1] != self.level for d in self.drawn)

    @property
    def drawn_size(self) -> int | None:
        """Face size of the coarsest level drawn."""
        sizes = [d[0].levels[d[1]][0] for d in self.drawn if d is not None]
        return min(sizes) if sizes and self.pyramid is not None else None

    def _fill(self, uploads: int | None, keep: bool) -> bool:
        pyramid, level, pool = self.pyramid, self.level, self.pool
        spent, changed = 0, False
        for face in range(6):
            d = self.drawn[face]
            if d is not None and d[0] is pyramid and d[1] == level or face in self._drafted:
                continue
            made = pool.has_face(pyramid, level, face)
            cost = 0 if made else pyramid.face_bytes(level)
            if uploads is None or spent + cost <= uploads or (spent == 0 and uploads > 0):
                spent += cost
                self._draw(face, level)
                changed = True
            elif not keep or self.drawn[face] is None:
                self._draw(face, self._stand_in(face))
                changed = True
        return changed

    def _stand_in(self, face: int) -> int:
        """The finest level of this face already made, else the first level
        whose six faces fit one upload step (made now)."""
        pyramid = self.pyramid
        for i in range(self.level, len(pyramid.levels)):
            if self.pool.has_face(pyramid, i, face):
                return i
        for i in range(self.level, len(pyramid.levels)):
            if 6 * pyramid.face_bytes(i) <= UPLOAD_BYTES:
                return i
        return len(pyramid.levels) - 1

    def _draw(self, face: int, level: int) -> None:
        pyramid = self.pyramid
        actor = self.actors[face]
        actor.GetMapper().SetInputData(_face_geometry(pyramid.levels[level][0], face))
        actor.SetTexture(self.pool.get(pyramid, level, face))
        self.drawn[face] = (pyramid, level)
