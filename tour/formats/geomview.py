"""Geomview: one OOGL file per node, an inward-facing textured cube (``STOFF``,
one per face, each with its face as a PPM texture) around the eye, in our
world coordinates turned by the node's yaw offset (so that the world's
directions are where they are). Geomview reads PPM textures without any
converter, so the faces are written as PPM."""

from __future__ import annotations

import math

import numpy as np

from .. import geometry as g
from .scenes import slug


def cube(faces: dict[str, str], yaw_offset: float) -> str:
    """The OOGL text of the cube of half-size 1 with the named face files."""
    a = math.radians(yaw_offset)
    # World yaw = face yaw + offset: clockwise seen from above, about -z.
    turn = np.array([[math.cos(a), math.sin(a), 0], [-math.sin(a), math.cos(a), 0], [0, 0, 1]])
    parts = ["LIST"]
    for f in g.FACES:
        forward, right, up = (np.asarray(v, float) for v in g.FRAMES[f])
        corners = [(-1, -1), (1, -1), (1, 1), (-1, 1)]
        rows = []
        for s, t in corners:
            x, y, z = turn @ (forward + s * right + t * up)
            # Geomview's texture t grows upward from the image's last row.
            rows.append(f"{x:.6f} {y:.6f} {z:.6f} {(s + 1) / 2:g} {(t + 1) / 2:g}")
        parts.append("{ appearance { +texturing -edge shading constant\n"
                     f"    texture {{ clamp st apply replace file {faces[f]} }} }}\n"
                     "  STOFF\n  4 1 0\n  " + "\n  ".join(rows) + "\n  4 0 1 2 3\n}")
    return "\n".join(parts) + "\n"


def write(t, out) -> None:
    from .hotspots import node_faces

    for i, (nid, n) in enumerate(t.nodes.items()):
        folder = f"faces/{slug(nid, i)}"
        names = {}
        for f, a in node_faces(n, "ours").items():
            names[f] = f"{folder}/{f}.ppm"
            out.image(names[f], a)
        out.put(f"{slug(nid, i)}.oogl", cube(names, n.yaw_offset).encode("ascii"))
