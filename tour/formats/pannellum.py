"""Pannellum tours: the tour JSON (``default.firstScene``, ``scenes``) with
cubemap, equirectangular and multires scenes and ``scene`` hotspots
(degrees, pitch up, yaw in the scene's own frame; ``northOffset`` is the
world heading of its yaw 0, our yaw offset). Pannellum has no place for a
node's position: import recovers it (positions.py)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import TourError
from ..model import View
from .common import finite_json, hfov, number, read_json, vfov
from .scenes import Hotspot, Scene, Source, slug

CONVENTION = "pannellum"
MULTIRES_FACES = ("f", "r", "b", "l", "u", "d")  # = front right back left up down


def _config_path(path: Path) -> Path:
    if path.is_dir():
        for name in ("tour.json", "config.json"):
            if (path / name).is_file():
                return path / name
    return path


def detect(path: Path) -> bool:
    path = _config_path(path)
    if path.suffix.lower() != ".json" or not path.is_file():
        return False
    try:
        doc = read_json(path, "Pannellum tour")
    except TourError:
        return False
    return isinstance(doc, dict) and (isinstance(doc.get("scenes"), dict) or "type" in doc
                                      or "panorama" in doc or "cubeMap" in doc)


def read(path: Path) -> Source:
    path = _config_path(Path(path))
    doc = read_json(path, "Pannellum tour")
    if not isinstance(doc, dict):
        raise TourError(f"{path}: is not a Pannellum tour (a JSON object with scenes)")
    default = doc.get("default", {}) if isinstance(doc.get("default"), dict) else {}
    scenes = doc.get("scenes")
    if scenes is None:
        scenes = {"scene": doc}
    if not isinstance(scenes, dict):
        raise TourError(f"{path}: scenes is not an object of scenes by id")
    out = []
    for sid, sc in scenes.items():
        if not isinstance(sc, dict):
            raise TourError(f"{path}: scene {sid}: is not an object")
        out.append(_scene(path, str(sid), {**{k: v for k, v in default.items()
                                              if k not in ("firstScene",)}, **sc}))
    return Source(path, str(default.get("title") or doc.get("title") or path.parent.name),
                  out, start=default.get("firstScene"))


def _scene(path: Path, sid: str, sc: dict) -> Scene:
    where = f"{path}: scene {sid}"
    base = path.parent / str(sc.get("basePath", ""))
    kind = sc.get("type", "equirectangular")
    s = Scene(id=sid, title=str(sc.get("title", "")), convention=CONVENTION)
    if kind == "cubemap":
        faces = sc.get("cubeMap")
        if not isinstance(faces, list) or len(faces) != 6 or not all(isinstance(f, str) for f in faces):
            raise TourError(f"{where}: cubeMap must list six images (front right back left "
                            "up down)")
        s.files = [base / f for f in faces]
    elif kind == "equirectangular":
        if not isinstance(sc.get("panorama"), str):
            raise TourError(f"{where}: an equirectangular scene needs panorama: an image")
        s.files, s.layout, s.convention = [base / sc["panorama"]], "equirect", None
    elif kind == "multires":
        s.arrays = _multires(path, where, base, sc.get("multiRes"))
    else:
        raise TourError(f"{where}: type {kind!r} is not read; use cubemap, equirectangular "
                        "or multires")
    if "northOffset" in sc:
        s.yaw_offset = number(sc["northOffset"], where, "northOffset")
    s.view = View(yaw=number(sc.get("yaw", 0), where, "yaw"),
                  pitch=number(sc.get("pitch", 0), where, "pitch"),
                  fov=round(vfov(number(sc.get("hfov", 100), where, "hfov")), 4))
    for h in sc.get("hotSpots", []) or []:
        if not isinstance(h, dict) or h.get("type") != "scene":
            continue  # info hotspots are not kept
        if "sceneId" not in h:
            raise TourError(f"{where}: a scene hotspot has no sceneId; add the scene it opens")
        s.hotspots.append(Hotspot(str(h["sceneId"]), number(h.get("yaw", 0), where, "hotspot yaw"),
                                  number(h.get("pitch", 0), where, "hotspot pitch")))
    return s


def _multires(path: Path, where: str, base: Path, m) -> dict[str, np.ndarray]:
    """The six faces of a multires scene from the tiles of its top level."""
    from .common import assemble_faces

    if not isinstance(m, dict):
        raise TourError(f"{where}: a multires scene needs multiRes: {{basePath, path, ...}}")
    try:
        size, tile, top = int(m["cubeResolution"]), int(m["tileResolution"]), int(m["maxLevel"])
        pattern, ext = str(m["path"]), str(m.get("extension", "jpg"))
    except (KeyError, TypeError, ValueError) as e:
        raise TourError(f"{where}: multiRes lacks {e}; it needs path, extension, "
                        "tileResolution, maxLevel and cubeResolution") from None
    if not (0 < tile <= size <= 16384 and 1 <= top <= 16):
        raise TourError(f"{where}: multiRes sizes make no sense (cubeResolution {size}, "
                        f"tileResolution {tile}, maxLevel {top})")
    root = base / str(m.get("basePath", ""))
    letters = dict(zip(("front", "right", "back", "left", "up", "down"), MULTIRES_FACES))

    def tile_path(key, y, x):
        return root / (pattern.replace("%l", str(top)).replace("%s", letters[key])
                       .replace("%y", str(y)).replace("%x", str(x)) + "." + ext).lstrip("/")

    return assemble_faces(where, letters, size, tile, tile_path,
                          f"multires level {top} is incomplete: generate the tiles again "
                          "(pannellum's generate.py)")


# --- export -------------------------------------------------------------------

def write(t, out) -> None:
    from .hotspots import face_suffix, link_hotspots, node_faces

    scenes, images = {}, []
    for i, (nid, n) in enumerate(t.nodes.items()):
        folder = f"faces/{slug(nid, i)}"
        suffix = face_suffix(n)
        faces = node_faces(n, CONVENTION)
        names = []
        for key, a in faces.items():
            names.append(f"{folder}/{key}{suffix}")
            out.image(names[-1], a)
        images += names
        v = n.view or View()
        scenes[nid] = {
            "title": n.label(), "type": "cubemap", "cubeMap": names,
            "yaw": round((v.yaw - n.yaw_offset + 180) % 360 - 180, 6), "pitch": v.pitch,
            "hfov": round(hfov(v.fov), 6), "northOffset": n.yaw_offset,
            "hotSpots": [{"type": "scene", "sceneId": target, "yaw": yaw, "pitch": pitch,
                          "text": t.nodes[target].label(), "targetYaw": "sameAzimuth"}
                         for target, yaw, pitch in link_hotspots(t, nid)]}
    doc = {"default": {"firstScene": t.start, "title": t.name, "sceneFadeDuration": 400,
                       "autoLoad": True}, "scenes": scenes}
    out.put("tour.json", finite_json(doc).encode("utf-8"))
    from .pages import pannellum_page

    pannellum_page(out, doc, t.name, images)
