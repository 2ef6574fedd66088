"""Named parts of a model that the OBJ the bake reads has lost: the boxes of
the parts whose names match a pattern (IFC door leaves, ``IfcDoor*``), so
that the meshes inside them can be left out ("open the doors"), and the IFC
spaces' names and outlines, for node titles.

``assimp export`` to OBJ drops the IFC's element names, but its COLLADA
export keeps them as node names (``IfcDoor_Innentuer-1_<guid>``), in the
same model frame as the OBJ. Spaces have no mesh there: their names
("Wohnen") and extruded outlines are read from the IFC (STEP) text itself.
"""

from __future__ import annotations

import fnmatch
import re
import shutil
import subprocess
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from ..errors import TourError

NS = {"c": "http://www.collada.org/2005/11/COLLADASchema"}


def part_boxes(path, pattern: str) -> list[tuple[str, np.ndarray]]:
    """(name, [[xmin, ymin, zmin], [xmax, ymax, zmax]]) in the model frame of
    every top-most part of the model at ``path`` whose name matches the
    shell pattern ``pattern`` (case-insensitive)."""
    root = _collada(Path(path))
    geometries = {g.get("id"): _positions(g) for g in root.iterfind(".//c:geometry", NS)}
    out = []

    def walk(node, matrix, matched: bool):
        m = matrix @ _matrix(node)
        name = node.get("name") or ""
        hit = not matched and fnmatch.fnmatch(name.lower(), pattern.lower())
        if hit:
            points = list(_points(node, m, geometries))
            if points:
                p = np.vstack(points)
                out.append((name, np.array([p.min(axis=0), p.max(axis=0)])))
        for child in node.iterfind("c:node", NS):
            walk(child, m, matched or hit)

    for scene in root.iterfind(".//c:visual_scene", NS):
        for node in scene.iterfind("c:node", NS):
            walk(node, np.eye(4), False)
    return out


def inside_any(bounds, boxes, slack: float = 0.02) -> bool:
    """True when the VTK ``bounds`` (xmin, xmax, ymin, ymax, zmin, zmax) lie
    within one of ``boxes`` grown by ``slack`` metres."""
    lo, hi = np.array(bounds[0::2]), np.array(bounds[1::2])
    return any(np.all(lo >= b[0] - slack) and np.all(hi <= b[1] + slack) for _, b in boxes)


def spaces(path) -> list[tuple[str, np.ndarray, float, float]]:
    """The IFC's spaces as (name, outline, z bottom, z top): the outline an
    (n, 2) polygon in the IFC's frame (z up, metres; our world frame for a
    model baked with ``--up y``, as assimp turns IFCs y-up). The name is the
    space's long name ("Wohnen"), else its name. Spaces whose body is not an
    extruded polyline or rectangle are left out."""
    step = _step(Path(path))
    out = []
    for args in step.of_type("IFCSPACE"):
        name = next((v for v in (args[7], args[2]) if isinstance(v, str) and v), None)
        try:
            placement = _placement(step, args[5])
            for item in _items(step, args[6]):
                outline, z0, z1 = _extrusion(step, item, placement)
                out.append((_decode(name or args[0]), outline, z0, z1))
        except (KeyError, IndexError, TypeError, ValueError):
            continue  # a shape this reader does not follow
    return out


class _Step(dict):
    """The entities of an IFC (STEP) file: id -> (TYPE, arguments), the
    arguments parsed when first asked for."""

    def __init__(self, path: Path):
        text = path.read_text(errors="replace")
        super().__init__((int(m.group(1)), (m.group(2), m.group(3))) for m in re.finditer(
            r"#(\d+)\s*=\s*([A-Z0-9_]+)\s*\((.*?)\);\s*$", text, re.M | re.S))

    def __getitem__(self, key):
        kind, args = super().__getitem__(key)
        if isinstance(args, str):
            args = _args(args)
            self[key] = (kind, args)
        return kind, args

    def of_type(self, kind: str):
        return [self[k][1] for k, (t, _) in list(super().items()) if t == kind]


def _step(path: Path) -> _Step:
    return _Step(path)


_TOKEN = re.compile(r"\s*(?:(\()|(\))|(,)|'((?:[^']|'')*)'|#(\d+)|(\$|\*)|\.([A-Z0-9_]+)\.|"
                    r"([-+]?(?:\d+\.?\d*|\.\d+)(?:[Ee][-+]?\d+)?)|([A-Z0-9_]+))")


def _args(text: str) -> list:
    """STEP arguments as Python values: lists, strings, ('#', id), floats,
    None for $ and *, enumerations as their names; typed values as (TYPE, [...])."""
    stack, top = [], []
    pos = 0
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if m is None:
            raise ValueError(text[pos:pos + 20])
        pos = m.end()
        open_, close, comma, string, ref, null, enum, number, word = m.groups()
        if open_:
            stack.append(top)
            top = []
        elif close:
            inner, top = top, stack.pop()
            if top and isinstance(top[-1], tuple) and top[-1][0] == "type":
                top[-1] = (top[-1][1], inner)
            else:
                top.append(inner)
        elif comma:
            continue
        elif string is not None:
            top.append(string.replace("''", "'"))
        elif ref:
            top.append(("#", int(ref)))
        elif null:
            top.append(None)
        elif enum:
            top.append(enum)
        elif number:
            top.append(float(number))
        elif word:
            top.append(("type", word))
    return top


def _get(step, ref):
    return step[ref[1]]


def _point(step, ref) -> np.ndarray:
    t, a = _get(step, ref)
    return np.array([*a[0], 0.0, 0.0][:3], float) if len(a[0]) < 3 else np.array(a[0], float)


def _axis(step, ref) -> np.ndarray:
    """IFCAXIS2PLACEMENT3D/2D as a 4x4 matrix."""
    t, a = _get(step, ref)
    m = np.eye(4)
    m[:3, 3] = _point(step, a[0])
    z = np.array(_get(step, a[1])[1][0], float) if len(a) > 2 and a[1] else np.array((0, 0, 1.0))
    xref = a[2] if len(a) > 2 else (a[1] if len(a) > 1 else None)
    x = np.array([*_get(step, xref)[1][0], 0.0][:3], float) if xref else np.array((1.0, 0, 0))
    z = z / np.linalg.norm(z)
    x = x - z * (x @ z)
    x = x / np.linalg.norm(x)
    m[:3, 0], m[:3, 1], m[:3, 2] = x, np.cross(z, x), z
    return m


def _placement(step, ref) -> np.ndarray:
    """IFCLOCALPLACEMENT chain as one 4x4 matrix."""
    if ref is None:
        return np.eye(4)
    t, a = _get(step, ref)
    return _placement(step, a[0]) @ _axis(step, a[1])


def _items(step, shape_ref):
    for rep in _get(step, shape_ref)[1][2]:
        yield from _get(step, rep)[1][3]


def _extrusion(step, ref, placement) -> tuple[np.ndarray, float, float]:
    t, a = _get(step, ref)
    if t in ("IFCBOOLEANCLIPPINGRESULT", "IFCBOOLEANRESULT"):
        return _extrusion(step, a[1], placement)  # the outline before the roof clips it
    if t != "IFCEXTRUDEDAREASOLID":
        raise ValueError(t)
    m = placement @ _axis(step, a[1])
    pt, pa = _get(step, a[0])
    if pt in ("IFCARBITRARYCLOSEDPROFILEDEF", "IFCARBITRARYPROFILEDEFWITHVOIDS"):
        # the outer curve (a gallery's void, the stair well, still counts as the room)
        points = np.array([_point(step, p)[:2] for p in _get(step, pa[2])[1][0]])
    elif pt == "IFCRECTANGLEPROFILEDEF":
        c = _axis(step, pa[2])
        hx, hy = pa[3] / 2, pa[4] / 2
        corners = np.array([(-hx, -hy, 0, 1), (hx, -hy, 0, 1), (hx, hy, 0, 1), (-hx, hy, 0, 1)])
        points = (corners @ c.T)[:, :2]
    else:
        raise ValueError(pt)
    flat = np.c_[points, np.zeros(len(points)), np.ones(len(points))] @ m.T
    z0 = float(flat[:, 2].min())
    return flat[:, :2], z0, z0 + float(a[3])


def inside_outline(p, outline) -> bool:
    """Whether the point (x, y) lies inside the polygon ``outline`` (even-odd)."""
    x, y = p
    hit = False
    for (x0, y0), (x1, y1) in zip(outline, np.roll(outline, -1, axis=0)):
        if (y0 > y) != (y1 > y) and x < x0 + (y - y0) * (x1 - x0) / (y1 - y0):
            hit = not hit
    return hit


def _decode(text: str) -> str:
    """IFC string escapes: \\X2\\00FC\\X0\\ -> ü, \\S\\| -> ü (ISO 8859 high half)."""
    text = re.sub(r"\\X2\\((?:[0-9A-F]{4})+)\\X0\\",
                  lambda m: "".join(chr(int(m.group(1)[i:i + 4], 16))
                                    for i in range(0, len(m.group(1)), 4)), text)
    text = re.sub(r"\\S\\(.)", lambda m: chr(ord(m.group(1)) + 128), text)
    return text.replace("''", "'")


def _collada(path: Path):
    exe = shutil.which("assimp")
    if exe is None:
        raise TourError(f"{path}: opening doors needs the assimp command; install it "
                        "(Debian: apt-get install assimp-utils)")
    with tempfile.TemporaryDirectory(prefix="tour-assimp-") as tmp:
        out = Path(tmp) / "model.dae"
        run = subprocess.run([exe, "export", str(path), str(out)], capture_output=True, text=True)
        if run.returncode != 0 or not out.exists():
            raise TourError(f"{path}: assimp could not list the model's parts "
                            f"({(run.stderr or run.stdout).strip()[-200:] or 'no output'})")
        return ET.parse(out).getroot()


def _matrix(node) -> np.ndarray:
    m = node.find("c:matrix", NS)
    if m is None:
        return np.eye(4)
    return np.array([float(v) for v in m.text.split()]).reshape(4, 4)


def _positions(geometry) -> np.ndarray:
    mesh = geometry.find("c:mesh", NS)
    if mesh is None:
        return np.zeros((0, 3))
    vertices = mesh.find("c:vertices/c:input[@semantic='POSITION']", NS)
    source = mesh.find(f"c:source[@id='{vertices.get('source').lstrip('#')}']", NS)
    values = np.array([float(v) for v in source.find("c:float_array", NS).text.split()])
    return values.reshape(-1, 3)


def _points(node, matrix, geometries):
    """World points of the node's meshes and its children's (``matrix`` is
    the node's own placement; each child adds its matrix)."""
    for inst in node.iterfind("c:instance_geometry", NS):
        p = geometries.get(inst.get("url", "").lstrip("#"))
        if p is not None and len(p):
            yield p @ matrix[:3, :3].T + matrix[:3, 3]
    for child in node.iterfind("c:node", NS):
        yield from _points(child, matrix @ _matrix(child), geometries)
