"""Marzipano tours as the Marzipano Tool exports them: ``data.js``
(``var APP_DATA = {...}``) and ``tiles/{scene}/{z}/{f}/{y}/{x}.jpg``, faces f r
b l u d. Angles are radians; a hotspot's (and a view's) pitch is positive
*downward*, whatever the documentation says (Rectilinear.js rotates the
projection by +pitch about x). No start but the first scene (the Tool's page
opens it), so the export writes the start first. No positions and no north:
import solves both (positions.py), the first node's heading taken as north."""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

from ..errors import TourError
from ..model import View
from .common import number
from .scenes import Hotspot, Scene, Source, slug

CONVENTION = "marzipano"
TILE = 512
PREFIX = re.compile(r"^\s*var\s+APP_DATA\s*=\s*")


def _data_path(path: Path) -> Path:
    return path / "data.js" if path.is_dir() else path


def detect(path: Path) -> bool:
    path = _data_path(path)
    if not path.is_file() or path.suffix.lower() != ".js":
        return False
    try:
        head = path.open("r", encoding="utf-8", errors="replace").read(200)
    except OSError:
        return False
    return bool(PREFIX.match(head))


def read(path: Path) -> Source:
    path = _data_path(Path(path))
    from .common import read_text

    text = read_text(path, "Marzipano data.js")
    m = PREFIX.match(text)
    if not m:
        raise TourError(f"{path}: does not start with 'var APP_DATA =': not a Marzipano "
                        "Tool data.js")
    body = text[m.end():].strip().rstrip(";").strip()
    try:
        data = json.loads(body)
    except ValueError as e:
        raise TourError(f"{path}: APP_DATA is not plain JSON ({e}); read a data.js as the "
                        "Marzipano Tool writes it") from None
    if not isinstance(data, dict) or not isinstance(data.get("scenes"), list):
        raise TourError(f"{path}: APP_DATA has no scenes list")
    scenes = [_scene(path, sc) for sc in data["scenes"]]
    return Source(path, str(data.get("name") or path.parent.name), scenes,
                  start=scenes[0].id if scenes else None)


def _scene(path: Path, sc) -> Scene:
    if not isinstance(sc, dict) or not isinstance(sc.get("id"), str):
        raise TourError(f"{path}: a scene has no id; every scene needs one")
    sid = sc["id"]
    where = f"{path}: scene {sid}"
    if not sid or "/" in sid or "\\" in sid or sid in (".", ".."):
        raise TourError(f"{where}: the id is not a plain name, so its tiles folder cannot be "
                        "found; give the scene an id without / or \\")
    levels = sc.get("levels")
    if not isinstance(levels, list) or not levels:
        raise TourError(f"{where}: has no levels; the tiles cannot be found")
    try:
        sizes = [(int(lv["size"]), int(lv["tileSize"])) for lv in levels]
    except (KeyError, TypeError, ValueError):
        raise TourError(f"{where}: a level lacks size or tileSize") from None
    z = max(range(len(sizes)), key=lambda k: sizes[k][0])
    size, tile = sizes[z]
    if not (0 < tile and 0 < size <= 16384):
        raise TourError(f"{where}: level {z} has size {size}, tileSize {tile}")
    from .common import assemble_faces

    arrays = assemble_faces(
        where, CONVENTION_KEYS, size, tile,
        lambda f, y, x: path.parent / "tiles" / sid / str(z) / f / str(y) / f"{x}.jpg",
        "export the tour again from the Marzipano Tool with its tiles folder")
    v = sc.get("initialViewParameters") or {}
    view = View(yaw=math.degrees(number(v.get("yaw", 0), where, "initial yaw")),
                pitch=-math.degrees(number(v.get("pitch", 0), where, "initial pitch")),
                fov=math.degrees(number(v.get("fov", math.pi / 2), where, "initial fov")))
    s = Scene(id=sid, title=str(sc.get("name", "")), arrays=arrays, convention=CONVENTION,
              view=View(*(round(x, 6) for x in (view.yaw, view.pitch, 0.0, view.fov))))
    for h in sc.get("linkHotspots", []) or []:
        if not isinstance(h, dict) or not isinstance(h.get("target"), str):
            raise TourError(f"{where}: a link hotspot has no target scene")
        s.hotspots.append(Hotspot(h["target"], math.degrees(number(h.get("yaw", 0), where, "yaw")),
                                  -math.degrees(number(h.get("pitch", 0), where, "pitch"))))
    return s


CONVENTION_KEYS = ("f", "r", "b", "l", "u", "d")


# --- export -------------------------------------------------------------------

def write(t, out) -> None:
    from .hotspots import link_hotspots, node_faces

    ids = {nid: nid if re.fullmatch(r"[A-Za-z0-9_.-]+", nid) and nid not in (".", "..")
           else slug(nid, i) for i, nid in enumerate(t.nodes)}
    scenes, tiles = [], []
    first = [t.start] if t.start in t.nodes else []
    for nid in first + [k for k in t.nodes if k not in first]:
        n = t.nodes[nid]
        faces = node_faces(n, CONVENTION)
        size = next(iter(faces.values())).shape[0]
        tile = min(TILE, size)
        count = math.ceil(size / tile)
        for f, a in faces.items():
            for y in range(count):
                for x in range(count):
                    tiles.append(f"tiles/{ids[nid]}/0/{f}/{y}/{x}.jpg")
                    out.image(tiles[-1], a[y * tile:(y + 1) * tile, x * tile:(x + 1) * tile],
                              quality=98)
        v = n.view or View()
        scenes.append({
            "id": ids[nid], "name": n.label(), "levels": [{"tileSize": tile, "size": size}],
            "faceSize": size,
            "initialViewParameters": {"yaw": _rad(v.yaw - n.yaw_offset), "pitch": -_rad(v.pitch),
                                      "fov": _rad(v.fov)},
            "linkHotspots": [{"yaw": _rad(yaw), "pitch": -_rad(pitch), "rotation": 0,
                              "target": ids[target]}
                             for target, yaw, pitch in link_hotspots(t, nid)],
            "infoHotspots": []})
    data = {"scenes": scenes, "name": t.name,
            "settings": {"mouseViewMode": "drag", "autorotateEnabled": False,
                         "fullscreenButton": False, "viewControlButtons": False}}
    out.put("data.js", ("var APP_DATA = " + json.dumps(data, indent=2, allow_nan=False)
                        + ";\n").encode("utf-8"))
    from .pages import marzipano_page

    marzipano_page(out, ids.get(t.start, scenes[0]["id"] if scenes else ""), t.name, tiles)


def _rad(deg: float) -> float:
    return round(math.radians((deg + 180) % 360 - 180), 8)
