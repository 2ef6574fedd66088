"""Named parts of a model that the OBJ the bake reads has lost: the boxes of
the parts whose names match a pattern (IFC door leaves, ``IfcDoor*``), so
that the meshes inside them can be left out ("open the doors"), and the IFC
spaces' names and boxes, for node titles.

``assimp export`` to OBJ drops the IFC's element names, but its COLLADA
export keeps them as node names (``IfcDoor_Innentuer-1_<guid>``), in the
same model frame as the OBJ; the names of spaces ("Wohnen") are read from
the IFC's own IFCSPACE lines.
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


def space_names(path) -> dict[str, str]:
    """IFC space GlobalId -> its long name, else its name ("Wohnen", "1")."""
    text = Path(path).read_text(errors="replace")
    names = {}
    for m in re.finditer(r"IFCSPACE\('([^']*)',[^,]*,('(?:[^']|'')*'|\$),('(?:[^']|'')*'|\$),"
                         r"[^,]*,[^,]*,[^,]*,('(?:[^']|'')*'|\$)", text):
        guid, name, _, long_name = m.groups()
        label = next((s.strip("'") for s in (long_name, name) if s != "$" and s.strip("'")), guid)
        names[guid] = _decode(label)
    return names


def space_boxes(path) -> list[tuple[str, np.ndarray]]:
    """(title, box) of every IFC space of the model, in the model frame."""
    names = space_names(path)
    out = []
    for node_name, box in part_boxes(path, "IfcSpace*"):
        guid = node_name[-22:]
        out.append((names.get(guid, node_name.split("_")[1] if "_" in node_name else node_name), box))
    return out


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
