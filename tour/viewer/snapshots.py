"""Snapshot files: the name carries node, yaw, pitch and fov, and the PNG is
written by `tour.images.write_image` (a temporary file, then a rename), so a
failed write leaves nothing."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import TourError
from ..images import write_image


def snapshot_name(state) -> str:
    """Like ``g1_yaw+030.0_pitch-05.0_fov090.0.png``."""
    return (f"{state.node}_yaw{state.yaw:+06.1f}_pitch{state.pitch:+05.1f}"
            f"_fov{state.fov:05.1f}.png")


def save_png(image: np.ndarray, path) -> Path:
    """Write an RGB uint8 image as PNG, making its folder; TourError if the
    folder is unusable."""
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        return write_image(path, image)
    except OSError as e:  # write_image's own write errors are TourErrors already
        raise TourError(f"{path.parent}: cannot write a snapshot here ({e.strerror}); "
                        "choose a writable folder") from None
