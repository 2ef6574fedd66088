"""Link hotspots of an export: where each link's marker stands, from our plan
positions, as (yaw, pitch) in degrees in the node's own face frame."""

from __future__ import annotations

import math

from ..model import Tour


def link_hotspots(t: Tour, node_id: str) -> list[tuple[str, float, float]]:
    """(target, yaw, pitch) of each link from a node: the centre of the disc
    the web export and the desktop viewer draw on the target's floor (yaw
    clockwise from the faces' yaw 0, pitch up, degrees)."""
    from ..web.site import hotspot

    offset = t.nodes[node_id].yaw_offset
    out = []
    for target in t.neighbours(node_id):
        yaw, pitch = hotspot(t, node_id, target)["centre"]
        out.append((target, round((math.degrees(yaw) - offset + 180) % 360 - 180, 4),
                    round(math.degrees(pitch), 4)))
    return out


def node_faces(node, convention: str, exposure: float = 0.0) -> dict:
    """A node's faces as 8-bit RGB, keyed and turned as ``convention`` wants
    them, in the node's own frame (its yaw offset goes in the config)."""
    import numpy as np

    from ..conventions import get
    from ..export.snapshot import _to_8bit

    cube = node.load_cube()
    ours = {}
    for f, a in cube.faces.items():
        a = _to_8bit(a, exposure)
        if a.ndim == 2:
            a = np.stack([a] * 3, axis=-1)
        ours[f] = np.ascontiguousarray(a[..., :3])
    return {k: np.ascontiguousarray(v) for k, v in get(convention).from_ours(ours).items()}


def face_suffix(node) -> str:
    """.png for faces read from PNG files (kept bit for bit), .jpg otherwise."""
    from pathlib import Path

    faces = node.faces
    if isinstance(faces, list):
        names = [str(p) for p in faces]
    elif faces is not None and "{face}" in str(faces):
        names = [str(faces)]
    elif faces is not None and Path(faces).is_dir():
        names = [str(p) for p in Path(faces).iterdir()]
    else:
        names = [str(faces)]
    return ".png" if names and all(n.lower().endswith(".png") for n in names) else ".jpg"
