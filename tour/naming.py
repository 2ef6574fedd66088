"""Face file namings: which file in a folder holds which face.

A naming lists six name suffixes and the convention (tour.conventions) whose
faces they name. A file matches a name when its stem ends with it, case
apart, after a separator (``_ . - space``) or as the whole stem: Radiance's
make6 writes ``2_3_1.6_p+100.pic``, other tools ``hall_px.jpg`` or ``px.png``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace
from pathlib import Path

from .errors import TourError
from .facenames import FACES

IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".hdr", ".pic", ".rgbe", ".exr",
                  ".tif", ".tiff", ".bmp", ".webp")


@dataclass(frozen=True)
class Naming:
    """Six names, each of a face ``keys[i]`` of ``convention``."""

    name: str
    names: tuple[str, ...]
    convention: str
    keys: tuple[str, ...]

    def name_of(self, key: str) -> str:
        return self.names[self.keys.index(key)]


NAMINGS: dict[str, Naming] = {n.name: n for n in [
    Naming("px", ("px", "nx", "py", "ny", "pz", "nz"), "ours", FACES),
    # Same faces, spelled out as many tools write them (our orientation; say
    # --convention opengl or threejs for sets made for a GL skybox).
    Naming("posx", ("posx", "negx", "posy", "negy", "posz", "negz"), "ours", FACES),
    # Cesium's sky box files: px mx py my pz mz, read as Cesium's faces
    # (three.js examples name theirs px nx …: that is the px naming).
    Naming("mx", ("px", "mx", "py", "my", "pz", "mz"), "cesium",
           ("px", "mx", "py", "my", "pz", "mz")),
    # Radiance make6: -vd 1 0 0 is p+100, and so on (DESIGN.md §2).
    Naming("make6", ("p+100", "p-100", "p0+10", "p0-10", "p00+1", "p00-1"), "ours", FACES),
    Naming("front", ("front", "right", "back", "left", "top", "bottom"), "pannellum",
           ("front", "right", "back", "left", "up", "down")),
    # Irrlicht's and Cube 2's sky boxes share these names but not their
    # faces' orientation: Irrlicht's unless told (naming cube2, or a convention).
    Naming("ft", ("ft", "bk", "lf", "rt", "up", "dn"), "irrlicht",
           ("ft", "bk", "lf", "rt", "up", "dn")),
    Naming("0", ("0", "1", "2", "3", "4", "5"), "ours", FACES),
    Naming("1", ("1", "2", "3", "4", "5", "6"), "ours", FACES),
]}

ALIASES = {"posx": "posx", "pos": "posx", "radiance": "make6", "p+100": "make6",
           "words": "front", "pannellum": "front", "irrlicht": "ft", "cube2": "ft",
           "ours": "px", "0..5": "0", "1..6": "1", "cesium": "mx",
           "sauerbraten": "ft"}

# Numbered namings match any digit suffix (frame numbers, node ids), so they
# are tried only when no word naming matches.
_NUMBERED = ("0", "1")


#: Namings named after an engine read the files as that engine's faces.
ENGINES = {"cube2": "cube2", "sauerbraten": "cube2", "irrlicht": "irrlicht",
           "cesium": "cesium", "pannellum": "pannellum"}


def get(name: str | None) -> Naming:
    """The named naming (None means ``px``)."""
    if name is None:
        return NAMINGS["px"]
    key = name if name in NAMINGS else ALIASES.get(name.lower(), name.lower())
    try:
        n = NAMINGS[key]
    except KeyError:
        raise TourError(f"unknown naming {name!r}: use one of {', '.join(NAMINGS)}") from None
    engine = ENGINES.get(name.lower())
    return replace(n, convention=engine) if engine else n


def own(convention: str | None) -> Naming | None:
    """The naming of a convention's own face keys (PSV's files left … bottom
    are its faces left … bottom), or None for none given. A convention named
    wins with it over a naming whose names merely fit, in another order."""
    if convention is None:
        return None
    from .conventions import get as convention_of

    c = convention_of(convention)
    return Naming(c.name, c.keys, c.name, c.keys)


def _matches(stem: str, face_name: str) -> bool:
    stem, face_name = stem.lower(), face_name.lower()
    if stem == face_name:
        return True
    # A face number may follow a word directly (Pannellum's own example
    # cube is examplepanocube0 … 5), but not another digit.
    before = r"(?<![0-9])" if face_name.isdigit() else r"[_.\- ]"
    return bool(re.search(before + re.escape(face_name) + r"$", stem))


def match(files: list[Path], naming: Naming) -> dict[str, list[Path]]:
    """Files whose stem ends with each of a naming's names, by face key."""
    return {key: [p for p in files if _matches(p.stem, name)]
            for key, name in zip(naming.keys, naming.names)}


def image_files(folder: Path) -> list[Path]:
    """Image files directly in a folder, sorted by name. Anything but a folder
    counts, so that reading a named pipe or a device with an image's name is
    refused with its own message rather than reported missing."""
    try:
        return sorted(p for p in folder.iterdir()
                      if p.suffix.lower() in IMAGE_SUFFIXES and not p.is_dir())
    except OSError as e:
        raise TourError(f"{folder}: cannot list the folder ({e.strerror or e}); "
                        "check its permissions") from None


def detect(folder, naming: str | None = None,
           convention: str | None = None) -> tuple[Naming, dict[str, Path]]:
    """The naming of the six face files in a folder and the file of each face
    key. With ``naming`` given, only that one is tried; else six files named
    by ``convention``'s own keys are those faces."""
    folder = Path(folder)
    if not folder.is_dir():
        raise TourError(f"{folder}: not a folder of faces; check the path")
    files = image_files(folder)
    fix = (f"name the files like px.png … nz.png, or pass --naming "
           f"({', '.join(NAMINGS)}; in a tour file, naming:)")
    if not files:
        raise TourError(f"{folder}: no image files found; {fix}")
    mine = None if naming else _one_each(files, own(convention))
    if mine is not None:
        return mine
    candidates = [get(naming)] if naming else [n for k, n in NAMINGS.items() if k not in _NUMBERED]
    complete, partial = [], []
    for n in candidates:
        found = match(files, n)
        if all(found.values()):
            complete.append((n, found))
        elif any(found.values()):
            partial.append((n, found))
    if not complete and not naming:
        for k in _NUMBERED:
            found = match(files, NAMINGS[k])
            if all(found.values()):
                complete.append((NAMINGS[k], found))
    if len(complete) > 1:
        names = " and ".join(n.name for n, _ in complete)
        raise TourError(f"{folder}: the files fit more than one naming ({names}); "
                        f"pass --naming (in a tour file, naming:) to choose one")
    if not complete:
        if partial:
            n, found = max(partial, key=lambda nf: sum(map(bool, nf[1].values())))
            missing = [n.name_of(k) for k, v in found.items() if not v]
            raise TourError(f"{folder}: faces named like {n.name} but missing "
                            f"{', '.join(missing)}; add them, or pass --naming if the "
                            "files follow another naming")
        shown = ", ".join(p.name for p in files[:6]) + (" …" if len(files) > 6 else "")
        raise TourError(f"{folder}: cannot tell which file is which face (found {shown}); {fix}")
    n, found = complete[0]
    for key, paths in found.items():
        if len(paths) > 1:
            raise TourError(f"{folder}: several files could be face {n.name_of(key)} "
                            f"({', '.join(p.name for p in paths)}); keep one, or point "
                            "faces: at a pattern with {face}")
    return n, {k: v[0] for k, v in found.items()}


def by_name(paths: list[Path], naming: str | None = None,
            convention: str | None = None) -> tuple[Naming, dict[str, Path]] | None:
    """The face of each of six listed files when their names say it (one file
    per face in one naming, as in a folder), else None: then the list's order
    px nx py ny pz nz decides. So ``tour convert hall/*.png`` (alphabetical:
    nx ny nz px py pz) reads each file as the face its name says; without a
    naming, ``convention``'s own keys are tried first."""
    candidates = [get(naming)] if naming else [own(convention)] + list(NAMINGS.values())
    for n in candidates:
        named = _one_each(paths, n)
        if named is not None:
            return named
    return None


def _one_each(files: list[Path], n: Naming | None) -> tuple[Naming, dict[str, Path]] | None:
    """The naming and the file of each face when exactly one file has each name."""
    if n is None:
        return None
    found = match(files, n)
    if all(len(v) == 1 for v in found.values()) and len({v[0] for v in found.values()}) == 6:
        return n, {k: v[0] for k, v in found.items()}
    return None
