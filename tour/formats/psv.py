"""Photo Sphere Viewer virtual tours as JSON: ``{"startNodeId", "nodes": [...],
"map": {...}}``, the nodes as the virtual-tour plugin takes them (``id``,
``name``, ``panorama`` with faces left front right back top bottom or one
equirectangular image, ``links`` with ``nodeId`` and ``position {yaw,
pitch}`` in radians of the corrected sphere, ``sphereCorrection.pan`` our yaw
offset in radians). The export's index.html shows it in PSV with its
virtual-tour plugin (tour/formats/pages.py), from file:// too. Positions:
``map {x, y}``, pixels of the plan image whose world rectangle is
``map.extent`` (our key: PSV's map has no metres), or ``gps`` [longitude,
latitude] when that is what a tour has.
"""

from __future__ import annotations

import math
from pathlib import Path

from ..errors import TourError
from ..model import View
from .common import finite_json, number, read_json
from .scenes import Hotspot, Scene, Source, slug

CONVENTION = "psv"
KEYS = ("left", "front", "right", "back", "top", "bottom")
METRES_PER_DEGREE = 111319.49


def _json_path(path: Path) -> Path:
    return path / "tour.json" if path.is_dir() else path


def detect(path: Path) -> bool:
    path = _json_path(path)
    if not path.is_file() or path.suffix.lower() != ".json":
        return False
    try:
        doc = read_json(path, "PSV tour")
    except TourError:
        return False
    return isinstance(doc, dict) and isinstance(doc.get("nodes"), list)


def read(path: Path) -> Source:
    path = _json_path(Path(path))
    doc = read_json(path, "PSV tour")
    if not isinstance(doc, dict) or not isinstance(doc.get("nodes"), list):
        raise TourError(f"{path}: is not a PSV virtual tour (a JSON object with a nodes list)")
    m = doc.get("map") if isinstance(doc.get("map"), dict) else {}
    extent, size = m.get("extent"), m.get("size") or {}
    scenes, gps = [], {}
    for raw in doc["nodes"]:
        if not isinstance(raw, dict) or not isinstance(raw.get("id"), str):
            raise TourError(f"{path}: a node has no id; every node needs one")
        where = f"{path}: node {raw['id']}"
        s = Scene(id=raw["id"], title=str(raw.get("name", "")), convention=CONVENTION)
        pano = raw.get("panorama")
        if isinstance(pano, dict) and all(isinstance(pano.get(k), str) for k in KEYS):
            s.files = [path.parent / pano[k] for k in KEYS]
        elif isinstance(pano, str):
            s.files, s.layout, s.convention = [path.parent / pano], "equirect", None
        else:
            raise TourError(f"{where}: panorama must be one image or the six faces "
                            "left front right back top bottom")
        pan = (raw.get("sphereCorrection") or {}).get("pan")
        s.yaw_offset = None if pan is None else round(-math.degrees(number(pan, where, "pan")), 6)
        data = raw.get("data") if isinstance(raw.get("data"), dict) else {}
        if isinstance(raw.get("map"), dict) and extent and size:
            x0, y0, x1, y1 = (number(v, where, "map extent") for v in extent)
            w, h = number(size.get("width"), where, "width"), number(size.get("height"), where, "height")
            px, py = number(raw["map"].get("x"), where, "map x"), number(raw["map"].get("y"), where, "map y")
            z = data.get("z")
            s.position = (x0 + px / w * (x1 - x0), y1 - py / h * (y1 - y0)) + (
                (number(z, where, "z"),) if z is not None else ())
            s.floor = data.get("floor")
        elif isinstance(raw.get("gps"), list) and len(raw["gps"]) >= 2:
            gps[s.id] = (number(raw["gps"][0], where, "gps"), number(raw["gps"][1], where, "gps"))
        v = data.get("view")
        if isinstance(v, dict):
            s.view = View(yaw=number(v.get("yaw", 0), where, "view yaw") - (s.yaw_offset or 0.0),
                          pitch=number(v.get("pitch", 0), where, "view pitch"),
                          fov=number(v.get("fov", 90), where, "view fov"))
        for link in raw.get("links", []) or []:
            if not isinstance(link, dict) or not isinstance(link.get("nodeId"), str):
                raise TourError(f"{where}: a link has no nodeId")
            p = link.get("position")
            if not isinstance(p, dict):
                continue  # a link placed by gps alone: its direction comes from the positions
            s.hotspots.append(Hotspot(
                link["nodeId"],
                math.degrees(number(p.get("yaw", 0), where, "link yaw")) - (s.yaw_offset or 0.0),
                math.degrees(number(p.get("pitch", 0), where, "link pitch"))))
        scenes.append(s)
    if gps and len(gps) == len(scenes):
        lng0 = sum(g[0] for g in gps.values()) / len(gps)
        lat0 = sum(g[1] for g in gps.values()) / len(gps)
        for s in scenes:
            lng, lat = gps[s.id]
            s.position = ((lng - lng0) * METRES_PER_DEGREE * math.cos(math.radians(lat0)),
                          (lat - lat0) * METRES_PER_DEGREE)
    from ..model import Floor

    floors = {str(fid): Floor(id=str(fid), name=str(f.get("name", "")),
                              z=number(f.get("z", 0), f"{path}: floor {fid}", "z"))
              for fid, f in (doc.get("floors") or {}).items() if isinstance(f, dict)}
    return Source(path, str(doc.get("name") or path.parent.name), scenes,
                  start=doc.get("startNodeId"),
                  eye_height=number(doc.get("eyeHeight", 1.6), str(path), "eyeHeight"),
                  floors=floors)


# --- export -------------------------------------------------------------------

def write(t, out) -> None:
    from ..web.site import plan_image, plan_pixel
    from .folder import encode
    from .hotspots import face_suffix, link_hotspots, node_faces
    from .pages import psv_page

    floor = t.nodes[t.start].floor if t.floors else ""
    plan, extent = plan_image(t, floor or "")
    out.put("plan.png", encode(plan, ".png"))
    size = (plan.shape[1], plan.shape[0])
    nodes = []
    for i, (nid, n) in enumerate(t.nodes.items()):
        folder = f"faces/{slug(nid, i)}"
        suffix = face_suffix(n)
        panorama = {}
        for key, a in node_faces(n, CONVENTION).items():
            panorama[key] = f"{folder}/{key}{suffix}"
            out.image(panorama[key], a)
        x, y = plan_pixel(size, extent, n)
        v = n.view or View()
        data = {"view": {"yaw": v.yaw, "pitch": v.pitch, "fov": v.fov}}
        if n.floor:
            data["floor"] = n.floor
        if n.z is not None:
            data["z"] = n.z
        nodes.append({
            "id": nid, "name": n.label(), "panorama": panorama,
            "sphereCorrection": {"pan": -math.radians(n.yaw_offset)},
            "map": {"x": x, "y": y}, "data": data,
            "links": [{"nodeId": target, "position": {
                "yaw": math.radians(yaw + n.yaw_offset), "pitch": math.radians(pitch)}}
                for target, yaw, pitch in link_hotspots(t, nid)]})
    doc = {"name": t.name, "startNodeId": t.start, "eyeHeight": t.eye_height,
           "map": {"imageUrl": "plan.png", "size": {"width": size[0], "height": size[1]},
                   "extent": list(extent)},
           "floors": {fid: {"name": f.name, "z": f.z} for fid, f in t.floors.items()},
           "nodes": nodes}
    out.put("tour.json", finite_json(doc).encode("utf-8"))
    psv_page(out, doc, t.name, [f for n in nodes for f in n["panorama"].values()])
