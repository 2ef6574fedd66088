"""Snapshot files: the name carries node, yaw, pitch and fov, and the PNG is
written to a temporary file and renamed, so a failed write leaves nothing."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from ..atomic import temp_beside
from ..errors import TourError


def snapshot_name(state) -> str:
    """Like ``g1_yaw+030.0_pitch-05.0_fov090.0.png``."""
    return (f"{state.node}_yaw{state.yaw:+06.1f}_pitch{state.pitch:+05.1f}"
            f"_fov{state.fov:05.1f}.png")


def save_png(image: np.ndarray, path) -> Path:
    """Write an RGB uint8 image as PNG atomically; TourError if the folder is unusable."""
    from PIL import Image

    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = temp_beside(path.parent, f".{path.stem}.", ".png")
    except OSError as e:
        raise TourError(f"{path.parent}: cannot write a snapshot here ({e.strerror}); "
                        "choose a writable folder") from None
    os.close(fd)
    try:
        Image.fromarray(image).save(tmp, format="PNG")
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return path
