"""The static site of `tour web`: what goes in it and how it is written.

Everything a page opened from ``file://`` may load (DESIGN.md §3, issue 10):
classic scripts only, the configuration inline in index.html, every image a
``data:`` URI inside a script (one per node, loaded when the node or a
neighbour is shown). Files are written whole (atomic) inside the folder the
user named; a listing of them marks the folder as ours for the next export.
"""

from __future__ import annotations

import base64
import html
import io
import json
import math
import os
import re
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np

from ..errors import TourError
from ..model import Tour, View

#: Listing of the files an export wrote: marks a folder as ours.
MARK = ".tour-web.json"
MAX_FACE = 2048
#: Our own files, copied from the package as they are.
STATIC = {"tour-web.js": "viewer.js", "tour-web.css": "viewer.css",
          "tour-object.js": "object.js",
          "vendor/psv.js": "vendor/psv.js", "vendor/psv.css": "vendor/psv.css",
          "LICENSES.txt": "vendor/LICENSES.txt"}
FOV_MIN, FOV_MAX = 10.0, 120.0  # as the desktop viewer (tour/viewer/camera.py)


@dataclass
class Options:
    face_size: int | None = None
    quality: int = 90
    title: str | None = None
    exposure: float = 0.0
    transition: str = "fade"


def _tour(tour) -> Tour:
    if isinstance(tour, Tour):
        return tour
    from ..tourfile import load

    return load(tour)


def check_options(o: Options) -> None:
    if o.face_size is not None and not 16 <= o.face_size <= 8192:
        raise TourError(f"--face-size {o.face_size}: give a face size in pixels from 16 "
                        "to 8192, like 1024")
    if o.transition not in ("fade", "none"):
        raise TourError(f"transition {o.transition!r}: use fade or none")
    if not 1 <= o.quality <= 100:
        raise TourError(f"--quality {o.quality}: give a JPEG quality from 1 to 100, like 90")


# --- faces -------------------------------------------------------------------

def web_faces(node, o: Options) -> dict[str, np.ndarray]:
    """PSV's six faces (keyed left…bottom) of a node, 8-bit, in world yaw
    (``yaw_offset`` applied, so the page needs no sphere correction), at
    most ``face_size`` (default: as they are, at most 2048)."""
    from ..conventions import get
    from ..export.projections import world_cube
    from ..export.snapshot import _to_8bit

    cube = node.load_cube()
    size = min(o.face_size or cube.size, MAX_FACE if o.face_size is None else o.face_size)
    if size < cube.size:  # resample before turning: less work, the same result
        cube = cube.resized(size)
    cube = world_cube(cube, node.yaw_offset)
    ours = {f: _rgb(_to_8bit(a, o.exposure)) for f, a in cube.faces.items()}
    return get("psv").from_ours(ours)


def _rgb(a: np.ndarray) -> np.ndarray:
    if a.ndim == 2:
        a = np.stack([a] * 3, axis=-1)
    return np.ascontiguousarray(a[..., :3])


def jpeg_uri(image: np.ndarray, quality: int) -> str:
    from PIL import Image

    buf = io.BytesIO()
    Image.fromarray(image).save(buf, "JPEG", quality=quality, optimize=True)
    return "data:image/jpeg;base64," + base64.b64encode(buf.getvalue()).decode("ascii")


def png_uri(image: np.ndarray) -> str:
    from PIL import Image

    buf = io.BytesIO()
    Image.fromarray(image).save(buf, "PNG", optimize=True)
    return "data:image/png;base64," + base64.b64encode(buf.getvalue()).decode("ascii")


#: the longest side of an object node's frames on the page (default)
MAX_FRAME = 1024


def web_frames(node, o: Options) -> list[np.ndarray]:
    """An object node's frames, row by row, 8-bit, at most ``face_size`` (or
    MAX_FRAME) on their longer side."""
    from PIL import Image

    from ..export.snapshot import _to_8bit
    from ..images import read_image

    grid, out = node.object, []
    longest = o.face_size or MAX_FRAME
    for row in range(grid.rows):
        for column in range(grid.columns):
            image = _rgb(_to_8bit(read_image(grid.path(column, row)), o.exposure))
            h, w = image.shape[:2]
            if max(w, h) > longest:
                k = longest / max(w, h)
                image = np.asarray(Image.fromarray(image).resize(
                    (max(1, round(w * k)), max(1, round(h * k))), Image.LANCZOS))
            out.append(image)
    return out


def object_config(t: Tour, node, size) -> dict:
    """What the page's object viewer (object.js) needs: the grid and, per
    frame, where each hotspot is seen, as fractions of the frame's size."""
    from .. import orbit

    grid = node.object
    spots = []
    for row in range(grid.rows):
        for column in range(grid.columns):
            here = []
            for h in grid.hotspots:
                p = orbit.project(grid, column, row, size, h.point)
                if p is not None and 0 <= p[0] < size[0] and 0 <= p[1] < size[1]:
                    here.append([h.target, round((p[0] + 0.5) / size[0], 5),
                                 round((p[1] + 0.5) / size[1], 5)])
            spots.append(here)
    from ..viewer.object_node import DRAG_PIXELS, SPIN_RATE

    return {"columns": grid.columns, "rows": grid.rows, "wrap": grid.wrap,
            "frame": list(grid.frame), "panStep": grid.pan[1], "tiltStep": grid.tilt[1],
            "dragPixels": DRAG_PIXELS, "spinRate": SPIN_RATE, "spots": spots,
            "titles": {h.target: h.title or t.nodes[h.target].label() for h in grid.hotspots}}


def face_script(node_id: str, faces: dict[str, str]) -> str:
    """The script that hands one node's faces to the page."""
    return f"tourFaces({_js(node_id)}, {_js(faces)});\n"


def _js(value) -> str:
    """JSON that is also safe inside an HTML <script> element."""
    text = json.dumps(value, ensure_ascii=True, separators=(",", ":"))
    return text.replace("<", "\\u003c").replace(">", "\\u003e").replace("&", "\\u0026")


# --- plans -------------------------------------------------------------------

PLAN_MIN = 480  # plans smaller than this are scaled up so dots and links read


def floor_ids(t: Tour) -> list[str]:
    """The floors shown as tabs; "" is the one pseudo-floor of a tour without floors."""
    return list(t.floors) if t.floors else [""]


def _on_floor(t: Tour, floor: str) -> list:
    return [n for n in t.nodes.values() if not floor or n.floor == floor]


def plan_extent(t: Tour, floor: str) -> tuple[float, float, float, float]:
    """The world rectangle a floor's plan covers; without one the nodes' bounds
    plus a metre (as the desktop inset)."""
    f = t.floors.get(floor) if floor else None
    if f is not None and f.extent is not None:
        return tuple(float(v) for v in f.extent)
    nodes = _on_floor(t, floor) or list(t.nodes.values())
    xs, ys = [n.x for n in nodes], [n.y for n in nodes]
    return (min(xs) - 1, min(ys) - 1, max(xs) + 1, max(ys) + 1)


def plan_image(t: Tour, floor: str) -> tuple[np.ndarray, tuple]:
    """A floor's plan with its links drawn, and its extent; a neutral grid
    when the floor has no plan image."""
    from PIL import Image, ImageDraw

    from ..images import read_plan

    extent = plan_extent(t, floor)
    x0, y0, x1, y1 = extent
    f = t.floors.get(floor) if floor else None
    if f is not None and f.plan is not None:
        base = Image.fromarray(read_plan(f.plan))
    else:
        aspect = (x1 - x0) / max(1e-9, y1 - y0)
        w, h = (512, max(1, round(512 / aspect))) if aspect >= 1 else (max(1, round(512 * aspect)), 512)
        base = Image.new("RGB", (w, h), (70, 72, 78))
        d = ImageDraw.Draw(base)
        for gx in range(math.ceil(x0), math.floor(x1) + 1):
            d.line([((gx - x0) / (x1 - x0) * w, 0), ((gx - x0) / (x1 - x0) * w, h)], (90, 92, 98))
        for gy in range(math.ceil(y0), math.floor(y1) + 1):
            d.line([(0, (y1 - gy) / (y1 - y0) * h), (w, (y1 - gy) / (y1 - y0) * h)], (90, 92, 98))
    scale = max(1, math.ceil(PLAN_MIN / max(base.size)))
    if scale > 1:
        base = base.resize((base.width * scale, base.height * scale), Image.NEAREST)
    d = ImageDraw.Draw(base)
    width = max(2, round(max(base.size) / 200))
    here = {n.id for n in _on_floor(t, floor)}
    pairs = {tuple(sorted((n, m))) for n in here for m in t.neighbours(n) if m in here}
    for a, b in sorted(pairs):
        d.line([plan_pixel(base.size, extent, t.nodes[a]),
                plan_pixel(base.size, extent, t.nodes[b])], fill=(40, 110, 230), width=width)
    return np.asarray(base), extent


def plan_pixel(size, extent, node) -> tuple[float, float]:
    """Where a node lies on its plan image, in pixels (top-left origin, north up)."""
    w, h = size
    x0, y0, x1, y1 = extent
    return ((node.x - x0) / (x1 - x0) * w, (y1 - node.y) / (y1 - y0) * h)


# --- hotspots ----------------------------------------------------------------

def hotspot(t: Tour, node_id: str, target: str) -> dict:
    """A link's marker as the desktop viewer draws it (tour/viewer/hotspots.py):
    a disc on the target's floor, seen from the eye, as a polygon of (yaw,
    pitch) in PSV radians, plus where its label stands."""
    from ..viewer.hotspots import floor_z

    eye = np.array(t.eye(node_id))
    other = t.nodes[target]
    centre = np.array([other.x, other.y, floor_z(t, target)]) - eye
    if centre[2] >= -0.05:
        centre[2] = -t.eye_height
    radius = max(0.35, 0.08 * float(np.hypot(centre[0], centre[1])))
    angles = np.linspace(0, 2 * np.pi, 32, endpoint=False)
    ring = centre + radius * np.stack([np.cos(angles), np.sin(angles), 0 * angles], axis=1)
    return {"to": target, "title": other.label(),
            "polygon": [list(_yaw_pitch(p, 4)) for p in ring],  # 1e-4 rad: a hundredth of a degree
            "centre": list(_yaw_pitch(centre)),
            "label": list(_yaw_pitch(centre + np.array([0.0, 0.0, 0.35])))}


def _yaw_pitch(d, digits: int = 6) -> tuple[float, float]:
    """PSV's (yaw, pitch) in radians of a world direction: yaw clockwise from
    north, pitch up, as ours."""
    x, y, z = (float(v) for v in d)
    return (round(math.atan2(x, y), digits), round(math.atan2(z, math.hypot(x, y)), digits))


# --- the site ------------------------------------------------------------------

def script_name(index: int, node_id: str) -> str:
    """A node's face script: its index (ids may hold any character) and a readable slug."""
    slug = re.sub(r"[^A-Za-z0-9_-]+", "_", node_id)[:40].strip("_") or "node"
    return f"nodes/{index:03d}-{slug}.js"


def config(t: Tour, o: Options, plans: dict, frame_sizes: dict | None = None) -> dict:
    """Everything the page knows about the tour, inlined into index.html
    (``frame_sizes``: each object node's frame size on the page)."""
    frame_sizes = frame_sizes or {}
    nodes = {}
    for i, (nid, n) in enumerate(t.nodes.items()):
        v = n.view or View()
        floor = n.floor if t.floors else ""
        size, extent = plans[floor]["size"], plans[floor]["extent"]
        x, y = plan_pixel(size, extent, n)
        nodes[nid] = {"title": n.label(), "floor": floor, "script": script_name(i, nid),
                      "view": {"yaw": v.yaw, "pitch": v.pitch, "fov": v.fov},
                      "plan": [round(x, 2), round(y, 2)],
                      "links": [hotspot(t, nid, target) for target in t.neighbours(nid)]}
        if n.kind == "object":
            nodes[nid]["kind"] = "object"
            nodes[nid]["object"] = object_config(t, n, frame_sizes[nid])
    floors = {f: {"name": (t.floors[f].name or f) if f else "",
                  "width": plans[f]["size"][0], "height": plans[f]["size"][1]}
              for f in floor_ids(t)}
    return {"title": o.title or t.name, "start": t.start, "order": list(t.nodes),
            "nodes": nodes, "floors": floors, "fovMin": FOV_MIN, "fovMax": FOV_MAX,
            "transition": o.transition}


PAGE = """<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<meta name="generator" content="tour web">
<title>{title}</title>
<link rel="icon" href="data:,">
<link rel="stylesheet" href="vendor/psv.css">
<link rel="stylesheet" href="tour-web.css">
</head>
<body>
<div id="viewer"></div>
<div id="caption"><span id="node-title"></span> <span id="node-floor"></span></div>
<div id="floors" role="tablist"></div>
<button id="nodes-toggle" type="button" aria-expanded="false">Nodes</button>
<nav id="nodes" hidden></nav>
<noscript>This tour needs JavaScript and WebGL.</noscript>
<script>window.TOUR = {config};</script>
<script src="plans.js"></script>
<script src="vendor/psv.js"></script>
<script src="tour-object.js"></script>
<script src="tour-web.js"></script>
</body>
</html>
"""


def build(tour, output, o: Options, progress: bool = True) -> list[Path]:
    """Write the site for ``tour`` into the folder ``output``; the paths
    written. The nodes' scripts come first and index.html last, and a run that
    fails (a face that cannot be read, Ctrl-C) removes what it wrote, so a
    folder never holds a page that points at faces it lacks."""
    from tqdm import tqdm

    from ..atomic import write_atomic
    from ..outputs import inside

    check_options(o)
    t = _tour(tour)
    out = Path(output)
    plans, plan_uris = {}, {}
    for f in floor_ids(t):
        image, extent = plan_image(t, f)
        plans[f] = {"size": (image.shape[1], image.shape[0]), "extent": extent}
        plan_uris[f] = png_uri(image)
    written: list[Path] = []
    fresh: list[Path] = []   # files this run made where there were none

    def put(name: str, data: bytes) -> None:
        path = inside(out, out / name, "the output folder")
        path.parent.mkdir(parents=True, exist_ok=True)
        existed = path.exists()
        write_atomic(path, data)
        written.append(path)
        if not existed:
            fresh.append(path)

    try:
        bar = tqdm(list(t.nodes.items()), desc="web", unit="node", leave=False,
                   disable=not progress or len(t.nodes) < 2 or None)
        frame_sizes = {}
        for i, (nid, n) in enumerate(bar):
            if n.kind == "object":  # its frames, row by row, as {frames: [...]}
                frames = web_frames(n, o)
                frame_sizes[nid] = (frames[0].shape[1], frames[0].shape[0])
                faces = {"frames": [jpeg_uri(a, o.quality) for a in frames]}
            else:
                faces = {k: jpeg_uri(a, o.quality) for k, a in web_faces(n, o).items()}
            put(script_name(i, nid), face_script(nid, faces).encode("ascii"))
        cfg = config(t, o, plans, frame_sizes)
        put("plans.js", f"window.TOUR_PLANS = {_js(plan_uris)};\n".encode("ascii"))
        package = resources.files(__package__)
        for name, source in STATIC.items():
            put(name, package.joinpath(source).read_bytes())
        put("index.html", PAGE.format(title=html.escape(cfg["title"]),
                                      config=_js(cfg)).encode("utf-8"))
    except BaseException:
        for path in fresh:
            path.unlink(missing_ok=True)
        raise
    return written


def previous_files(out: Path) -> list[str] | None:
    """The files a previous export listed in ``out``, or None if it is not ours."""
    try:
        listing = json.loads((out / MARK).read_text("utf-8"))
        files = listing["files"]
        if not all(isinstance(f, str) for f in files):
            return None
        return files
    except (OSError, ValueError, KeyError, TypeError):
        return None


def listing(out: Path, written: list[Path]) -> bytes:
    root = Path(os.path.realpath(out))
    names = sorted(str(p.relative_to(root)) for p in written)
    return json.dumps({"generator": "tour web", "files": names}, indent=1).encode()
