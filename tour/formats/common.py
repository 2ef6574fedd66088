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


def read_json(path: Path, what: str):
    try:
        text = Path(path).read_text("utf-8")
    except UnicodeDecodeError:
        raise TourError(f"{path}: is not UTF-8 text; a {what} is JSON") from None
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
