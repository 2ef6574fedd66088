"""VRML97: one world per node, a ``Background`` of the six faces, an
``Anchor`` per link (a marker toward the target that loads the neighbour's
world) and a ``Viewpoint`` at the node's initial view. Everything is in the
node's own frame (VRML is y-up, the default view along -z: our (x, z, -y))."""

from __future__ import annotations

import math

import numpy as np

from ..model import View
from .scenes import slug

CONVENTION = "vrml"
#: Our world to VRML's.
VRML_WORLD = np.array([[1, 0, 0], [0, 0, 1], [0, -1, 0]], float)
MARKER_DISTANCE = 2.0   # metres along the link's direction
MARKER_RADIUS = 0.12


def _s(text: str) -> str:
    """A VRML SFString."""
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def direction(yaw: float, pitch: float) -> np.ndarray:
    """A view direction (degrees, ours) in VRML coordinates."""
    y, p = math.radians(yaw), math.radians(pitch)
    return VRML_WORLD @ np.array([math.sin(y) * math.cos(p), math.cos(y) * math.cos(p), math.sin(p)])


def orientation(yaw: float, pitch: float) -> tuple[float, float, float, float]:
    """The Viewpoint orientation (axis, angle) that turns the default view
    (-z, up +y) to look at (yaw, pitch) with the horizon level."""
    y, p = math.radians(yaw), math.radians(pitch)
    ry = np.array([[math.cos(-y), 0, math.sin(-y)], [0, 1, 0], [-math.sin(-y), 0, math.cos(-y)]])
    rx = np.array([[1, 0, 0], [0, math.cos(p), -math.sin(p)], [0, math.sin(p), math.cos(p)]])
    r = ry @ rx
    angle = math.acos(max(-1.0, min(1.0, (np.trace(r) - 1) / 2)))
    if angle < 1e-9:
        return (0.0, 0.0, 1.0, 0.0)
    axis = np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]])
    if np.linalg.norm(axis) < 1e-9:  # a half turn: the axis from r + I
        w, v = np.linalg.eigh(r + np.eye(3))
        axis = v[:, -1]
    axis = axis / np.linalg.norm(axis)
    return (float(axis[0]), float(axis[1]), float(axis[2]), angle)


def world(t, nid: str, names: dict, faces: dict) -> str:
    from .hotspots import link_hotspots

    n = t.nodes[nid]
    v = n.view or View()
    ax = orientation(v.yaw - n.yaw_offset, v.pitch)
    lines = ["#VRML V2.0 utf8", f"WorldInfo {{ title {_s(n.label())} }}",
             'NavigationInfo { type ["EXAMINE", "ANY"] headlight FALSE }',
             f"Viewpoint {{ position 0 0 0 orientation {ax[0]:.9f} {ax[1]:.9f} {ax[2]:.9f} "
             f"{ax[3]:.9f} fieldOfView {math.radians(v.fov):.9f} description {_s(n.label())} }}",
             "Background {"]
    for key in ("front", "back", "left", "right", "top", "bottom"):
        lines.append(f"  {key}Url {_s(faces[key])}")
    lines.append("}")
    for target, yaw, pitch in link_hotspots(t, nid):
        p = direction(yaw, pitch) * MARKER_DISTANCE
        lines += [f"Anchor {{ url {_s(names[target])} description {_s(t.nodes[target].label())}",
                  f"  children Transform {{ translation {p[0]:.6f} {p[1]:.6f} {p[2]:.6f}",
                  "    children Shape { appearance Appearance { material Material {",
                  "      diffuseColor 0 0 0 emissiveColor 1 0.8 0.1 } }",
                  f"      geometry Sphere {{ radius {MARKER_RADIUS} }} }} }} }}"]
    return "\n".join(lines) + "\n"


def write(t, out) -> None:
    from .hotspots import face_suffix, node_faces

    names = {nid: f"{slug(nid, i)}.wrl" for i, nid in enumerate(t.nodes)}
    for i, (nid, n) in enumerate(t.nodes.items()):
        suffix = face_suffix(n)
        faces = {}
        for key, a in node_faces(n, CONVENTION).items():
            faces[key] = f"faces/{slug(nid, i)}/{key}{suffix}"
            out.image(faces[key], a)
        out.put(names[nid], world(t, nid, names, faces).encode("utf-8"))
