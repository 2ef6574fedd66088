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
