"""krpano tours: ``tour.xml`` with ``<scene>`` elements, each an
``<image><cube url="…%s…"/>`` (faces l f r b u d) or ``<sphere url>``, link
hotspots ``<hotspot ath atv linkedscene>`` (degrees, ``atv`` positive
downward) and the scene's ``heading`` (the world heading of its hlookat 0,
our yaw offset) and ``lat``/``lng`` when present. Our own positions are kept
as scene attributes ``tour_x tour_y tour_z tour_floor`` (krpano keeps
attributes it does not know), so import after export needs no solving; a
node id that is no krpano name (only a-z, 0-9 and _ are; the demo's
``floor0-01`` is not) is named ``scene_NNN`` and kept as ``tour_id``.
"""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
from pathlib import Path
from xml.sax.saxutils import quoteattr

from .. import conventions
from ..errors import TourError
from ..model import View
from .scenes import Hotspot, Scene, Source, slug

CONVENTION = "krpano"
KEYS = conventions.get(CONVENTION).keys  # its cube's %s: l f r b u d
METRES_PER_DEGREE = 111319.49  # of latitude; of longitude times cos(latitude)
LOADSCENE = re.compile(r"^\s*loadscene\(\s*['\"]?([^,'\")]+)['\"]?\s*(,[^;]*)?\)\s*;?\s*$")


def _xml_path(path: Path) -> Path:
    return path / "tour.xml" if path.is_dir() else path


def detect(path: Path) -> bool:
    path = _xml_path(path)
    if not path.is_file() or path.suffix.lower() != ".xml":
        return False
    try:
        return "<krpano" in path.open("r", encoding="utf-8", errors="replace").read(4096)
    except OSError:
        return False


def _parse(path: Path):
    from .common import read_text

    text = read_text(path, "krpano tour.xml")
    if re.search(r"<!(DOCTYPE|ENTITY)", text):
        raise TourError(f"{path}: declares a DOCTYPE or entities, which are not read; "
                        "remove them")
    try:
        root = ET.fromstring(text)
    except ET.ParseError as e:
        raise TourError(f"{path}: is not well-formed XML ({e})") from None
    if root.tag != "krpano":
        raise TourError(f"{path}: its root element is <{root.tag}>, not <krpano>")
    return root


def _num(el, key: str, where: str, default=None):
    """A number attribute; absent or empty (krpano's tools write lat="" lng=""
    heading="" on every scene) gives ``default``."""
    value = el.get(key)
    if value is None or not value.strip():
        return default
    try:
        x = float(value)
    except ValueError:
        raise TourError(f"{where}: {key}={value!r} is not a number; krpano tours this can "
                        "read give plain numbers, not expressions") from None
    if not math.isfinite(x):
        raise TourError(f"{where}: {key}={value!r} is not a finite number")
    return x


def _largest_level(image, cube, where: str):
    """(url, face size, tile size) of the largest level of a multiresolution
    cube, or None for a plain one. Two forms, as krpano's tools write them:
    ``<cube url="…%s…l%l…%v…%h…" multires="TILE,SIZE1,SIZE2,…">`` (levels
    smallest first, %l counting them from 1) and ``<image multires="true"
    tilesize="TILE"><level tiledimagewidth="SIZE"><cube url="…%s…%v…%h…"/>``."""
    def sizes(text: str, what: str) -> list[int]:
        try:
            out = [int(v) for v in text.split(",")]
        except ValueError:
            raise TourError(f"{where}: {what}={text!r} is not a list of whole numbers "
                            "(TILE,SIZE1,SIZE2,…)") from None
        if not out or min(out) <= 0 or max(out) > 16384:
            raise TourError(f"{where}: {what}={text!r} has a size out of 1…16384")
        return out

    if cube is not None and cube.get("multires"):
        tile, *levels = sizes(cube.get("multires"), "multires")
        if not levels:
            raise TourError(f"{where}: multires={cube.get('multires')!r} names no level size")
        url = cube.get("url", "").replace("%l", str(len(levels)))
        return url, levels[-1], tile
    found = [] if image is None else image.findall("level")
    if not found:
        return None
    (tile,) = sizes(image.get("tilesize", ""), "tilesize")
    size, best = max(((sizes(lv.get("tiledimagewidth", ""), "tiledimagewidth")[0], k)
                      for k, lv in enumerate(found)), key=lambda w: w[0])  # the first largest
    cube = found[best].find("cube")
    if cube is None:
        raise TourError(f"{where}: its largest <level> holds no <cube url>; only cube "
                        "levels are read")
    return cube.get("url", ""), size, tile


def _tiled_faces(path: Path, where: str, url: str, size: int, tile: int) -> dict:
    """The six faces of a multiresolution level, each put together from its
    tiles (%v the row and %h the column, from 1)."""
    from .common import assemble_faces

    if "%s" not in url or "%v" not in url or "%h" not in url or \
            "%" in url.replace("%s", "").replace("%v", "").replace("%h", ""):
        raise TourError(f"{where}: the tile url {url!r} needs %s, %v and %h and no other "
                        "placeholder (such as %0v) to be read")
    return assemble_faces(
        where, KEYS, size, tile,
        lambda k, y, x: path.parent / (url.replace("%s", k).replace("%v", str(y + 1))
                                       .replace("%h", str(x + 1))),
        "make the tour again with all its tiles")


def read(path: Path) -> Source:
    path = _xml_path(Path(path))
    root = _parse(path)
    scenes, gps = [], {}
    names = [el.get("name") for el in root.iter("scene")]
    #: krpano name -> our id (tour_id when our export had to rename it)
    ids = {el.get("name"): el.get("tour_id") or el.get("name") for el in root.iter("scene")}
    for el in root.iter("scene"):
        sid = el.get("name")
        if not sid:
            raise TourError(f"{path}: a <scene> has no name; every scene needs one")
        where = f"{path}: scene {sid}"
        s = Scene(id=ids[sid], title=el.get("title", ""), convention=CONVENTION)
        if el.get("onstart", "").strip():
            raise TourError(f"{where}: onstart runs actions ({el.get('onstart')!r}), which "
                            "are not read; remove them or export the tour without them")
        image = el.find("image")
        cube = image.find("cube") if image is not None else None
        sphere = image.find("sphere") if image is not None else None
        level = _largest_level(image, cube, where)
        if level is not None:
            s.arrays = _tiled_faces(path, where, *level)
        elif cube is not None and "%s" in cube.get("url", ""):
            url = cube.get("url")
            s.files = [path.parent / url.replace("%s", k) for k in KEYS]
        elif sphere is not None and sphere.get("url"):
            s.files, s.layout, s.convention = [path.parent / sphere.get("url")], "equirect", None
        else:
            raise TourError(f"{where}: its <image> is neither <cube url=\"…%s…\"> (one "
                            "image a face, or multires tiles) nor <sphere url>; other images "
                            "are not read")
        if s.files and "%" in "".join(str(p) for p in s.files).replace("%s", ""):
            raise TourError(f"{where}: the image url uses placeholders other than %s "
                            "(levels, tiles), which are not read")
        s.yaw_offset = _num(el, "heading", where)
        if el.get("tour_x") is not None:
            xy = (_num(el, "tour_x", where), _num(el, "tour_y", where, 0.0))
            z = _num(el, "tour_z", where)
            s.position = xy + ((z,) if z is not None else ())
            s.floor = el.get("tour_floor")
        elif None not in (lat := _num(el, "lat", where), lng := _num(el, "lng", where)):
            gps[s.id] = (lat, lng)
        view = el.find("view")
        if view is not None:
            s.view = View(yaw=_num(view, "hlookat", where, 0.0),
                          pitch=-_num(view, "vlookat", where, 0.0),
                          fov=_num(view, "fov", where, 90.0))
            if view.get("fovtype", "VFOV").upper() not in ("VFOV",):
                from .common import vfov

                s.view.fov = round(vfov(s.view.fov), 4)
        for h in el.iter("hotspot"):
            target = h.get("linkedscene")
            click = h.get("onclick", "")
            if target is None and click.strip():
                m = LOADSCENE.match(click)
                if not m:
                    raise TourError(f"{where}: hotspot {h.get('name', '')} runs the action "
                                    f"{click!r}, which is not read; link it with "
                                    "linkedscene=\"…\" or loadscene(name)")
                target = m.group(1).strip()
            if target is None:
                continue  # a decoration, not a link
            if target not in names:
                raise TourError(f"{where}: hotspot {h.get('name', '')} links to {target}, "
                                "which is not a scene")
            s.hotspots.append(Hotspot(ids[target], _num(h, "ath", where, 0.0),
                                      -_num(h, "atv", where, 0.0)))
        scenes.append(s)
    if gps and len(gps) == len(scenes):
        lat0 = sum(v[0] for v in gps.values()) / len(gps)
        lng0 = sum(v[1] for v in gps.values()) / len(gps)
        for s in scenes:
            lat, lng = gps[s.id]
            s.position = ((lng - lng0) * METRES_PER_DEGREE * math.cos(math.radians(lat0)),
                          (lat - lat0) * METRES_PER_DEGREE)
    start = root.get("tour_start") or (names[0] if names else None)
    start = ids.get(start, start)
    eye = _num(root, "tour_eye_height", str(path), 1.6)
    return Source(path, root.get("title") or path.parent.name, scenes, start=start,
                  eye_height=eye, floors=_floors(root, path))


def _floors(root, path: Path) -> dict:
    from ..model import Floor

    floors = {}
    for el in root.iter("tour_floor"):
        fid = el.get("name")
        if fid:
            floors[fid] = Floor(id=fid, name=el.get("title", ""), z=_num(el, "z", str(path), 0.0))
    return floors


# --- export -------------------------------------------------------------------

def write(t, out) -> None:
    from .hotspots import face_suffix, link_hotspots, node_faces

    names = {nid: nid if re.fullmatch(r"[A-Za-z0-9_]+", nid) else f"scene_{i:03d}"
             for i, nid in enumerate(t.nodes)}
    lines = [f'<krpano version="1.21" title={quoteattr(t.name)} '
             f'tour_start={quoteattr(names[t.start])} tour_eye_height="{t.eye_height}">']
    for fid, f in t.floors.items():
        lines.append(f'  <tour_floor name={quoteattr(fid)} title={quoteattr(f.name)} z="{f.z}"/>')
    for i, (nid, n) in enumerate(t.nodes.items()):
        folder = f"panos/{slug(nid, i)}"
        suffix = face_suffix(n)
        for key, a in node_faces(n, CONVENTION).items():
            out.image(f"{folder}/{key}{suffix}", a)
        v = n.view or View()
        z = f' tour_z="{n.z}"' if n.z is not None else ""
        floor = f" tour_floor={quoteattr(n.floor)}" if n.floor else ""
        kept = f" tour_id={quoteattr(nid)}" if names[nid] != nid else ""
        lines.append(f'  <scene name={quoteattr(names[nid])}{kept} title={quoteattr(n.label())} '
                     f'heading="{n.yaw_offset}" tour_x="{n.x}" tour_y="{n.y}" '
                     f'{z}{floor}>')
        lines.append(f'    <view hlookat="{round((v.yaw - n.yaw_offset + 180) % 360 - 180, 6)}" '
                     f'vlookat="{-v.pitch}" fovtype="VFOV" fov="{v.fov}"/>')
        lines.append(f'    <image><cube url={quoteattr(f"{folder}/%s{suffix}")}/></image>')
        for k, (target, yaw, pitch) in enumerate(link_hotspots(t, nid)):
            lines.append(f'    <hotspot name="link{k}" ath="{yaw}" atv="{-pitch}" '
                         f'linkedscene={quoteattr(names[target])} '
                         f'onclick={quoteattr(f"loadscene({names[target]}, null, MERGE, BLEND(0.4));")}/>')
        lines.append("  </scene>")
    lines.append("</krpano>\n")
    out.put("tour.xml", "\n".join(lines).encode("utf-8"))
