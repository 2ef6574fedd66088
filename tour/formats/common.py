"""Small facts several formats share: field-of-view conversion, JSON reading."""

from __future__ import annotations

import json
import math
from pathlib import Path

from ..errors import TourError

#: Formats with a horizontal field of view: the window shape assumed to turn
#: it into our vertical one.
ASPECT = 16 / 9


def hfov(vfov: float) -> float:
    return math.degrees(2 * math.atan(math.tan(math.radians(vfov) / 2) * ASPECT))


def vfov(hfov_deg: float) -> float:
    return math.degrees(2 * math.atan(math.tan(math.radians(hfov_deg) / 2) / ASPECT))


#: Configs larger than this are refused unread (a tour of 10 000 scenes is a few MB).
MAX_BYTES = 64 * 2**20


def read_text(path: Path, what: str) -> str:
    """A config's text: UTF-8, of a sane size, or one line saying what is wrong."""
    path = Path(path)
    if path.is_dir():
        raise TourError(f"{path}: is a folder; name the {what} file")
    if path.stat().st_size > MAX_BYTES:
        raise TourError(f"{path}: is over {MAX_BYTES >> 20} MB; that is no {what}")
    try:
        return path.read_text("utf-8")
    except UnicodeDecodeError:
        raise TourError(f"{path}: is not UTF-8 text; a {what} is") from None


def read_json(path: Path, what: str):
    text = read_text(path, what)
    try:
        return json.loads(text)
    except ValueError as e:
        raise TourError(f"{path}: is not valid JSON ({e}); a {what} is JSON") from None


def number(value, where: str, key: str) -> float:
    """A finite number from a config, or one line saying which key is wrong."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise TourError(f"{where}: {key} is {value!r}, not a number; write it in degrees")
    return float(value)


def finite_json(value) -> str:
    return json.dumps(value, indent=1, ensure_ascii=False, allow_nan=False)


def assemble_faces(where: str, keys, size: int, tile: int, tile_path, missing: str) -> dict:
    """Each face of ``keys`` put together from its tiles by assemble(), with
    ``tile_path(key, y, x)`` naming each file (y, x from 0); a problem is
    said of ``where`` (the scene)."""
    faces = {}
    for key in keys:
        try:
            faces[key] = assemble(size, tile, lambda y, x: tile_path(key, y, x), missing)
        except TourError as e:
            raise TourError(f"{where}: {e}") from None
    return faces


def assemble(size: int, tile: int, tile_path, missing: str):
    """One face of ``size`` pixels from its tiles of ``tile`` pixels (the last
    row and column may be smaller); ``tile_path(y, x)`` names each file and
    ``missing`` says, after the file's name, what to do when one is absent."""
    import numpy as np

    from ..images import read_image

    count = math.ceil(size / tile)
    face = None
    for y in range(count):
        for x in range(count):
            p = tile_path(y, x)
            if not Path(p).is_file():
                raise TourError(f"tile {p} is missing; {missing}")
            a = read_image(p)
            h, w = min(tile, size - y * tile), min(tile, size - x * tile)
            if a.shape[:2] != (h, w) or (face is not None and a.shape[2:] != face.shape[2:]):
                raise TourError(f"tile {p} is {a.shape[1]}×{a.shape[0]}, not {w}×{h} like "
                                f"the others of its face; {missing}")
            if face is None:
                face = np.zeros((size, size) + a.shape[2:], a.dtype)
            face[y * tile:y * tile + h, x * tile:x * tile + w] = a
    return face
