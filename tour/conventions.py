"""Every other cube-map convention, as a named mapping onto ours (DESIGN.md §2).

A convention is a set of faces, each defined the way its own documentation or
code defines it: the direction the face looks along, the direction of the
image's right (increasing column) and up (decreasing row), in that system's
own world coordinates, plus the matrix taking our world directions to that
world. From those facts the face permutation and the quarter turns or flips
between it and ours are derived, so no turn is written down by hand.

The OpenGL specification's cube-map face table (OpenGL 4.6, Table 8.19):

    face   major axis  sc    tc
    +X     +rx         -rz   -ry
    -X     -rx         +rz   -ry
    +Y     +ry         +rx   +rz
    -Y     -ry         +rx   -rz
    +Z     +rz         +rx   -ry
    -Z     -rz         -rx   -ry

with s = (sc/|ma| + 1)/2 growing along a row and t = (tc/|ma| + 1)/2 along
the rows as stored (t = 0 is the first row uploaded, row 0 of the array). So
the image right is +sc and the image up is -tc. Viewers that upload through
this table (Pannellum, three.js, VTK) differ only in the lookup direction
they hand it, which is each one's world matrix here.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

import numpy as np

from . import geometry as g
from .errors import TourError

X, Y, Z = np.eye(3, dtype=int)

#: OpenGL's six slots as (major axis, image right, image up) in lookup space.
GL_SLOTS = {
    "+x": (X, -Z, Y),
    "-x": (-X, Z, Y),
    "+y": (Y, X, -Z),
    "-y": (-Y, X, Z),
    "+z": (Z, X, Y),
    "-z": (-Z, -X, Y),
}


@dataclass(frozen=True)
class Convention:
    """Faces keyed by the convention's own names, in its own order.

    ``frames[key]`` is (forward, right, up) in the convention's world and
    ``world`` the 3×3 matrix taking our world directions to it.
    """

    name: str
    keys: tuple[str, ...]
    frames: Mapping[str, tuple]
    world: np.ndarray
    source: str

    def frame_in_ours(self, key: str) -> np.ndarray:
        """(forward, right, up) of one of this convention's faces in our world."""
        m = np.asarray(self.world).T  # orthogonal: the inverse is the transpose
        return np.array([m @ np.asarray(v) for v in self.frames[key]])

    def our_face(self, key: str) -> str:
        """Which of our faces this convention's face ``key`` shows."""
        forward = self.frame_in_ours(key)[0]
        for face in g.FACES:
            if np.array_equal(g.frame(face)[0], forward):
                return face
        raise AssertionError(f"{self.name}:{key} looks along {forward}")

    def to_ours(self, faces) -> dict[str, np.ndarray]:
        """Our six faces from this convention's (a dict by key or a list in
        ``keys`` order)."""
        faces = self._by_key(faces)
        out = {}
        for key in self.keys:
            ours = self.our_face(key)
            out[ours] = reorient(faces[key], self.frame_in_ours(key), g.frame(ours))
        return out

    def from_ours(self, faces: Mapping[str, np.ndarray]) -> dict[str, np.ndarray]:
        """This convention's faces, keyed by its names, from our six."""
        out = {}
        for key in self.keys:
            ours = self.our_face(key)
            out[key] = reorient(faces[ours], g.frame(ours), self.frame_in_ours(key))
        return out

    def _by_key(self, faces) -> dict[str, np.ndarray]:
        if isinstance(faces, Mapping):
            missing = [k for k in self.keys if k not in faces]
            if missing:
                raise TourError(f"a {self.name} cube needs faces {' '.join(self.keys)}; "
                                f"missing {' '.join(missing)}")
            return dict(faces)
        faces = list(faces)
        if len(faces) != 6:
            raise TourError(f"a {self.name} cube needs six faces, not {len(faces)}")
        return dict(zip(self.keys, faces))


def reorient(image: np.ndarray, src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """The image of a face with frame ``dst`` from the image of one with frame
    ``src`` looking the same way: a transpose and flips, as numpy views."""
    src, dst = np.asarray(src), np.asarray(dst)
    if not np.array_equal(src[0], dst[0]):
        raise ValueError("reorient needs two frames looking the same way")
    # A dst pixel at (a right, y down) looks along a·r_d − y·u_d; in src
    # coordinates that is a' = (a·r_d − y·u_d)·r_s and y' = −(…)·u_s.
    m = np.array([[dst[1] @ src[1], -(dst[2] @ src[1])],
                  [-(dst[1] @ src[2]), dst[2] @ src[2]]])
    if m[0, 0] != 0:  # columns stay columns
        out = image
        if m[0, 0] < 0:
            out = out[:, ::-1]
        if m[1, 1] < 0:
            out = out[::-1]
        return out
    # dst column a reads src row y' = m[1, 0]·a; dst row y reads src column
    # a' = m[0, 1]·y: a transpose with flips.
    out = image.swapaxes(0, 1)
    if m[0, 1] < 0:
        out = out[::-1]
    if m[1, 0] < 0:
        out = out[:, ::-1]
    return out


def _gl(name: str, keys: tuple[str, ...], slots: tuple[str, ...], world, source: str) -> Convention:
    """A convention that uploads face ``keys[i]`` into GL slot ``slots[i]``."""
    return Convention(name, keys, {k: GL_SLOTS[s] for k, s in zip(keys, slots)},
                      np.array(world), source)


OURS = Convention(
    "ours", g.FACES, {f: tuple(np.array(v) for v in g.FRAMES[f]) for f in g.FACES},
    np.eye(3, dtype=int),
    "DESIGN.md §2: what Radiance rpict writes with -vu 0 0 1 for the sides, "
    "-vu 0 1 0 for pz and nz.")

CONVENTIONS: dict[str, Convention] = {c.name: c for c in [
    OURS,
    # Lookup space y-up, right-handed, our north is -z (the default camera).
    # As Qt 5.15's Boxes example uploads its sky box: GLTextureCube
    # (glbuffers.cpp lines 219-243) gives file i, a QImage unflipped, to
    # GL_TEXTURE_CUBE_MAP_POSITIVE_X + i, and its environment shader samples
    # at the box's own position (basic.vsh line 59); proved on that sky box,
    # from Debian's qtbase5-examples (assets/engines/opengl).
    _gl("opengl", tuple(GL_SLOTS), tuple(GL_SLOTS),
        [[1, 0, 0], [0, 0, 1], [0, -1, 0]],
        "The OpenGL 4.6 specification, Table 8.19, in a y-up right-handed world "
        "whose -z is our north; array row 0 is t = 0."),
    # vtkSkybox (vtk >= 9.6) negates z before the lookup; our world is z-up.
    # Files as VTK's examples load them: PBR_Skybox.py read_cubemap() puts
    # posx … negz in vtkTexture inputs 0-5, each through vtkImageFlip on y
    # (VTK's readers put the file's last row first), so t = 0 is the file's
    # first row; proved on Lorensen's VTKExamples sky box and on the one the npm
    # package vtk.js 6.2.5 ships for its cube-map test (Data/skybox/mountains,
    # createCubeFromRaw: input i to TEXTURE_CUBE_MAP_POSITIVE_X + i, the array's
    # first row at t = 0), in assets/engines/vtk.
    _gl("vtk", tuple(GL_SLOTS), tuple(GL_SLOTS),
        [[1, 0, 0], [0, 1, 0], [0, 0, -1]],
        "OpenGL's table with vtkSkybox's z negation (vtk 9.6) in our z-up "
        "world; array row 0 is t = 0 (VTK's first image row)."),
    # libpannellum.js: faces [front right back left up down] go to slots
    # +Z +X -Z -X +Y -Y; its fragment shader looks along +z at yaw 0 with
    # +x to the right and +y up, so the lookup is our (x, z, y).
    _gl("pannellum", ("front", "right", "back", "left", "up", "down"),
        ("+z", "+x", "-z", "-x", "+y", "-y"),
        [[1, 0, 0], [0, 0, 1], [0, 1, 0]],
        "Pannellum's libpannellum.js: cubeMap order front right back left up "
        "down uploaded to GL slots +Z +X -Z -X +Y -Y, lookup (x, z, y) of ours."),
    # py360convert.utils.xyzcube: F R B L U D at z=+.5, x=+.5, z=-.5, x=-.5,
    # y=+.5, y=-.5 of a y-up world whose u = atan2(x, z) is our yaw; proved
    # on its README's e2c example output (assets/engines/py360convert).
    Convention(
        "py360convert", ("F", "R", "B", "L", "U", "D"),
        {"F": (Z, X, Y), "R": (X, -Z, Y), "B": (-Z, -X, Y),
         "L": (-X, Z, Y), "U": (Y, X, -Z), "D": (-Y, X, Z)},
        np.array([[1, 0, 0], [0, 0, 1], [0, 1, 0]]),
        "py360convert 1.0 utils.xyzcube (faces F R B L U D) and xyz2uv "
        "(u = atan2(x, z), v up): its world is our (x, z, y)."),
    # three.js samples a CubeTexture at (-x, y, z) (flipEnvMap = -1 in
    # backgroundCube.glsl) of a y-up right-handed world, our north = -z.
    _gl("threejs", ("px", "nx", "py", "ny", "pz", "nz"), tuple(GL_SLOTS),
        [[-1, 0, 0], [0, 0, 1], [0, -1, 0]],
        "three.js CubeTextureLoader order px nx py ny pz nz (GL slots) sampled "
        "at (-x, y, z) (flipEnvMap) in a y-up world whose -z is our north."),
    # Irrlicht CSkyBoxSceneNode: left-handed y-up, the front face at -z;
    # frames read off its vertex positions and (u right, v down) coordinates.
    Convention(
        "irrlicht", ("ft", "bk", "lf", "rt", "up", "dn"),
        {"ft": (-Z, -X, Y), "bk": (Z, X, Y), "lf": (X, -Z, Y), "rt": (-X, Z, Y),
         "up": (Y, -Z, -X), "dn": (-Y, -Z, X)},
        np.array([[-1, 0, 0], [0, 0, 1], [0, -1, 0]]),
        "Irrlicht's CSkyBoxSceneNode.cpp vertices and texture coordinates: "
        "left-handed y-up, front at -z (our north), left at +x (our west)."),
    # Cube 2 (Sauerbraten) src/engine/sky.cpp: loadsky() loads sky[i] from
    # the file named cubemapsides[i].name (texture.cpp: lf rt ft bk dn up)
    # and draw_envbox() puts sky[0..5] on the box faces x=-w, x=+w, y=-w,
    # y=+w, z=-w, z=+w; (s, t) of each corner give right (+s) and up (-t,
    # t = 0 is the file's first row). Its world is z-up right-handed like
    # ours and the sky matrix is the camera's rotation: no turn between them.
    # So ft looks along -y (our south): the player at yaw 0 sees bk.
    Convention(
        "cube2", ("ft", "bk", "lf", "rt", "up", "dn"),
        {"lf": (-X, Y, Z), "rt": (X, -Y, Z), "ft": (-Y, -X, Z), "bk": (Y, X, Z),
         "dn": (-Z, -Y, X), "up": (Z, -Y, -X)},
        np.eye(3, dtype=int),
        "Cube 2 (Sauerbraten) src/engine/sky.cpp draw_envbox() vertices and "
        "texture coordinates, faces in texture.cpp cubemapsides order; z-up "
        "world as ours, ft at -y."),
    # CesiumJS packages/engine/Source/Scene/SkyBox.js: sources positiveX …
    # negativeZ (files …_px _mx _py _my _pz _mz) go to GL slots +X … -Z;
    # Core/loadCubeMap.js fetches each image with flipY: true, so the file's
    # first row lands at t = 1 (its up is GL's -up); Shaders/SkyBoxFS.glsl
    # samples at the box position itself (v_texCoord = position), in the
    # z-up right-handed TEME frame, whose x (the vernal equinox) we put east.
    Convention(
        "cesium", ("px", "mx", "py", "my", "pz", "mz"),
        {k: (f, r, -u) for k, (f, r, u) in zip(("px", "mx", "py", "my", "pz", "mz"),
                                                GL_SLOTS.values())},
        np.eye(3, dtype=int),
        "CesiumJS SkyBox.js sources positiveX..negativeZ in GL slots, images "
        "fetched with flipY (loadCubeMap.js), looked up at the TEME position "
        "(SkyBoxVS.glsl) of a z-up world with x east."),
]}

ALIASES = {"radiance": "ours", "canonical": "ours", "gl": "opengl", "three": "threejs",
           "py360": "py360convert", "sauerbraten": "cube2"}


# --- Photo Sphere Viewer 5 (the web export) ----------------------------------

#: Our world directions to the world PSV's cube mesh lives in: three.js y-up,
#: PSV yaw 0 along +z, yaw 90° along -x (sphericalCoordsToVector3 is
#: (-cos p sin y, sin p, cos p cos y)), so our (x, y, z) is its (-x, z, y).
PSV_WORLD = np.array([[-1, 0, 0], [0, 0, 1], [0, 1, 0]])

# @photo-sphere-viewer/cubemap-adapter 5.15 (flipTopBottom false): the frames
# read off sphericalCoordsToTextureCoords, where texture x grows to the image's
# right and texture y downward, on its BoxGeometry scaled (1, 1, -1) (npm
# package 5.15.1, index.module.js lines 91-137 and 310, from src/CubemapAdapter.ts).
# Proved on PSV's own example cube (its examples/cubemap.html gives left: px,
# front: nz, ...) in tests/test_engine_assets.py (assets/engines/psv).
CONVENTIONS["psv"] = Convention(
    "psv", ("left", "front", "right", "back", "top", "bottom"),
    {"left": (X, Z, Y), "front": (Z, -X, Y), "right": (-X, -Z, Y),
     "back": (-Z, X, Y), "top": (Y, X, Z), "bottom": (-Y, X, -Z)},
    PSV_WORLD,
    "@photo-sphere-viewer/cubemap-adapter 5.15.1 sphericalCoordsToTextureCoords with "
    "flipTopBottom false, in PSV's y-up world (our (x, y, z) is its (-x, z, y)); "
    "checked in Chromium by tests/test_web_chromium.py.")
ALIASES["photo-sphere-viewer"] = "psv"


# --- Marzipano and krpano (tour import / export) ------------------------------

#: Our world directions to Marzipano's: y-up, yaw 0 along -z (face f), +x to
#: the right, so our (x, y, z) is its (x, z, -y).
MARZIPANO_WORLD = np.array([[1, 0, 0], [0, 0, 1], [0, -1, 0]])

# marzipano 0.10.2 src/geometries/Cube.js: a face's tile corners are (x, y,
# -0.5) with x right and y up (CubeTile.vertices, makeVertex, lines 146-149),
# turned by rotateX(faceRotation.x) and then rotateY(faceRotation.y) (lines
# 37-44: f 0 0, b 0 π, l 0 π/2, r 0 -π/2, u π/2 0, d -π/2 0); texture (0, 0)
# at the corner (-0.5, -0.5) (renderers/WebGlBase.js lines 39-40) and the
# image's first row at +y (stages/WebGl.js line 335: UNPACK_FLIP_Y_WEBGL).
# No real Marzipano asset is in the suite: the Marzipano Tool exports found on
# GitHub carry no licence, and the npm package and google/marzipano ship no
# tiles (their demos load them from marzipano.net; marzipano 0.5.2, 0.7.2,
# 0.9.0 and 0.10.2 checked), nor do the npm wrappers react-marzipano 0.0.3,
# react-marzipano-component 0.1.3, rarzipano 0.1.0, @greener-games/vue-marzipano
# 0.2.0; no Debian package holds Marzipano tiles. Checked outside the suite
# (24 Dec): Google's Marzipano Tool (All Rights Reserved; a copy of its page
# run in headless Chromium, offline) exported a CC BY-SA photo and a longitude/
# latitude-coded panorama; `tour import` of its data.js and tiles reads each
# as our own cube of the same panorama, 40-46 dB a face (a face turned 90°:
# 12-19 dB), and validate is clean. Neither the tool nor its output can be kept.
_CUBE_FACES = {"f": (-Z, X, Y), "r": (X, Z, Y), "b": (Z, -X, Y), "l": (-X, -Z, Y),
               "u": (Y, X, Z), "d": (-Y, X, -Z)}
CONVENTIONS["marzipano"] = Convention(
    "marzipano", ("f", "r", "b", "l", "u", "d"), _CUBE_FACES, MARZIPANO_WORLD,
    "marzipano 0.10.2 src/geometries/Cube.js faceRotation and CubeTile.vertices, "
    "renderers/WebGlBase.js texture coordinates with UNPACK_FLIP_Y: y-up, f at -z.")
# krpano's cube faces are the usual six photographs of a cube from inside, as
# Marzipano's: the up face's lower edge meets the front face, the down face's
# upper edge meets it (krpano documentation, <cube url="..%s.."> with l f r b u d).
# krpano is closed source: there is no engine file to cite, and no krpanotools
# tour found on GitHub carries a licence. The npm packages around it
# (vue-krpano 1.5.3, react-krpano-hooks 2.1.0, react-krpano-toolkit 1.0.5,
# @0xllllh/react-krpano 0.1.5, @kris7chan/krpano 2.1.0, krpano 0.0.1) ship no
# tour images, and no Debian package holds l f r b u d faces. Proved instead on
# the faces that npm's @krpano/js-tools 1.1.18 (MIT; "cuts as krpano's tools
# do") makes for krpano of a real panorama (tests/test_engine_krpano.py): they
# meet in this convention and equal our own cube of that panorama.
CONVENTIONS["krpano"] = Convention(
    "krpano", ("l", "f", "r", "b", "u", "d"), _CUBE_FACES, MARZIPANO_WORLD,
    "krpano's documented cube faces l f r b u d (the common cube-face layout: up "
    "and down meet the front face at their lower and upper edges), as Marzipano's.")

# VRML97 (ISO/IEC 14772-1, 6.5 Background): the side images as seen facing
# each face with +y up, topUrl looking along +y with +z up, bottomUrl looking
# along -y with -z up; front is -z, the default view. The frames are
# Marzipano's, in the same y-up world. As view3dscene draws them: Castle Game
# Engine 7.0 scene/castleinternalbackgroundrenderer.pas RenderTextureSide
# (lines 250-263) puts each side's corners, e.g. front (-1,-1,-1) (1,-1,-1)
# (1,1,-1) (-1,1,-1), at texture (0,0) (1,0) (1,1) (0,1), t = 0 the image's
# bottom row. The same mapping onto ours as Pannellum's, face for face.
# Proved on Castle Game Engine's demo-model sky boxes (assets/engines/vrml).
CONVENTIONS["vrml"] = Convention(
    "vrml", ("front", "right", "back", "left", "top", "bottom"),
    {"front": _CUBE_FACES["f"], "right": _CUBE_FACES["r"], "back": _CUBE_FACES["b"],
     "left": _CUBE_FACES["l"], "top": _CUBE_FACES["u"], "bottom": _CUBE_FACES["d"]},
    MARZIPANO_WORLD,
    "ISO/IEC 14772-1:1997 (VRML97) 6.5 Background: the panorama's faces as seen from "
    "the origin, front at -z, top seen with +z up, bottom with -z up; checked in view3dscene.")


def get(name: str | None) -> Convention:
    """The named convention (None means ours)."""
    if name is None:
        return OURS
    key = ALIASES.get(name.lower(), name.lower())
    try:
        return CONVENTIONS[key]
    except KeyError:
        raise TourError(f"unknown convention {name!r}: use one of "
                        f"{', '.join(CONVENTIONS)}") from None


def keyed(faces: Mapping, c: Convention) -> dict:
    """Faces keyed by ``c``'s names. Six faces keyed otherwise (ours, px…nz,
    or another naming's names) are taken in their order as ``c``'s: a
    naming's names stand for the convention's faces in order."""
    if all(k in faces for k in c.keys):
        return {k: faces[k] for k in c.keys}
    if all(f in faces for f in g.FACES):
        return {c.keys[i]: faces[f] for i, f in enumerate(g.FACES)}
    if len(faces) == 6:
        return dict(zip(c.keys, faces.values()))
    return dict(faces)  # c.to_ours names what is missing


def to_ours(faces, convention: str | None) -> dict[str, np.ndarray]:
    """Our six faces from faces in the named convention (keyed by its names,
    or six keyed by another naming's, meaning the same files in order)."""
    c = get(convention)
    if isinstance(faces, Mapping):
        faces = keyed(faces, c)
    return c.to_ours(faces)


# --- POV-Ray ---------------------------------------------------------------

#: Our world directions to POV-Ray's left-handed y-up world: (x, y, z) ↦ (x, z, y).
POVRAY_WORLD = np.array([[1, 0, 0], [0, 0, 1], [0, 1, 0]])


def povray_camera(face: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(direction, right, up) of a POV-Ray camera that renders our face
    ``face`` (unit vectors, POV-Ray coordinates). POV-Ray's left-handed frame
    turns our right-handed face frames into unmirrored pictures."""
    return tuple(POVRAY_WORLD @ np.asarray(v) for v in g.FRAMES[face])
