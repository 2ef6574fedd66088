"""Radiance: each node's faces as Radiance pictures plus ``cube.cal`` and a
``colorpict`` environment that maps them onto the sky, so that a Radiance
scene can be lit or backed by a node's view (the report's map6 step). For
each node ``NNN-ID.rad`` holds six ``colorpict`` patterns (one per face,
its picture coordinates from the ray direction), ``mixfunc`` modifiers that
pick the face a direction falls on, and a ``glow`` ``source`` of 360° that
carries them; ``!xform`` or ``oconv`` it with any scene. The node's yaw
offset is the pair (cos, sin) passed to cube.cal."""

from __future__ import annotations

import math

import numpy as np

from .. import geometry as g
from .scenes import slug

AXES = ("Ex", "Ey", "Ez")


def _dot(v) -> str:
    terms = [f"{'+' if c > 0 else '-'}{name}" for c, name in zip(v, AXES) if c]
    return "".join(terms).lstrip("+") or "0"


def cal() -> str:
    """cube.cal: the direction turned into the faces' frame (A1 = cos, A2 =
    sin of the yaw offset), each face's picture coordinates (0, 0 at its
    lower left, as colorpict reads a picture) and the face selectors."""
    lines = ["{ tour export --to radiance: six faces of a cube map on the sky.",
             "  A1, A2: cos and sin of the node's yaw offset (world yaw = face yaw + offset). }",
             "Ex = A1*Dx - A2*Dy;", "Ey = A1*Dy + A2*Dx;", "Ez = Dz;",
             "nonzero(d) = if(abs(d) - 1e-9, d, 1e-9);",
             "bigger(a, b) = if(a - b, a, b);"]
    for f in g.FACES:
        forward, right, up = g.FRAMES[f]
        lines.append(f"u_{f} = (1 + ({_dot(right)}) / nonzero({_dot(forward)})) / 2;")
        lines.append(f"v_{f} = (1 + ({_dot(up)}) / nonzero({_dot(forward)})) / 2;")
    lines += ["pos_x = if(Ex, 1, 0);", "pos_y = if(Ey, 1, 0);", "pos_z = if(Ez, 1, 0);",
              "major_x = if(abs(Ex) - bigger(abs(Ey), abs(Ez)), 1, 0);",
              "major_y = if(abs(Ey) - abs(Ez), 1, 0);"]
    return "\n".join(lines) + "\n"


def environment(prefix: str, pictures: dict[str, str], yaw_offset: float) -> str:
    """The .rad text of one node's sky."""
    c, s = math.cos(math.radians(yaw_offset)), math.sin(math.radians(yaw_offset))
    args = f"0\n2 {c:.12g} {s:.12g}"
    out = [f"# tour export --to radiance: the sky of one node; oconv it with a scene, or view"
           f" it alone:\n# oconv {prefix}.rad > sky.oct; rpict -vtv -vp 0 0 0 -vd 0 1 0 "
           "-vu 0 0 1 sky.oct > view.hdr"]
    for f in g.FACES:
        out.append(f"void colorpict {prefix}_{f}\n7 red green blue {pictures[f]} cube.cal "
                   f"u_{f} v_{f}\n{args}")
    for axis, (p, n) in zip("xyz", (("px", "nx"), ("py", "ny"), ("pz", "nz"))):
        out.append(f"void mixfunc {prefix}_{axis}\n4 {prefix}_{p} {prefix}_{n} pos_{axis} "
                   f"cube.cal\n{args}")
    out.append(f"void mixfunc {prefix}_yz\n4 {prefix}_y {prefix}_z major_y cube.cal\n{args}")
    out.append(f"void mixfunc {prefix}_sky\n4 {prefix}_x {prefix}_yz major_x cube.cal\n{args}")
    out.append(f"{prefix}_sky glow {prefix}_glow\n0\n0\n4 1 1 1 0")
    out.append(f"{prefix}_glow source {prefix}_dome\n0\n0\n4 0 0 1 360")
    return "\n\n".join(out) + "\n"


def linear_faces(node) -> dict[str, np.ndarray]:
    """A node's faces in linear light (8-bit sRGB decoded; HDR as it is)."""
    from ..images import srgb_decode

    out = {}
    for f, a in node.load_cube().faces.items():
        a = np.asarray(a)
        if a.ndim == 2:
            a = np.stack([a] * 3, axis=-1)
        a = a[..., :3]
        out[f] = srgb_decode(a) if a.dtype == np.uint8 else a.astype(np.float32)
    return out


def write(t, out) -> None:
    out.put("cube.cal", cal().encode("ascii"))
    for i, (nid, n) in enumerate(t.nodes.items()):
        name = slug(nid, i)
        pictures = {}
        for f, a in linear_faces(n).items():
            pictures[f] = f"faces/{name}/{f}.hdr"
            out.image(pictures[f], a)
        prefix = "n" + name.split("-")[0]
        out.put(f"{name}.rad", environment(prefix, pictures, n.yaw_offset).encode("ascii"))
