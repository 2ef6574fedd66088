"""Snapshot files: the name carries node, yaw, pitch and fov, and the PNG is
written by `tour.images.write_image` (a temporary file, then a rename), so a
failed write leaves nothing; it lands in the snapshots folder or nowhere."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import TourError
from ..images import write_image


def snapshot_name(state) -> str:
    """Like ``g1_yaw+030.0_pitch-05.0_fov090.0.png``; at an object node
    ``dollhouse_frame03_1.png`` (column, row)."""
    frame = getattr(state, "frame", None)
    if frame is not None:
        return f"{state.node}_frame{frame[0]:02d}_{frame[1]}.png"
    return (f"{state.node}_yaw{state.yaw:+06.1f}_pitch{state.pitch:+05.1f}"
            f"_fov{state.fov:05.1f}.png")


def save_png(image: np.ndarray, path, folder=None) -> Path:
    """Write an RGB uint8 image as PNG, making its folder; TourError if the
    folder is unusable or ``path`` lies outside ``folder`` (the snapshots
    folder: a node id names the file, and nothing is written elsewhere)."""
    path = Path(path)
    if folder is not None:
        from ..outputs import inside

        inside(folder, path, "the snapshots folder")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        return write_image(path, image)
    except OSError as e:  # write_image's own write errors are TourErrors already
        raise TourError(f"{path.parent}: cannot write a snapshot here ({e.strerror}); "
                        "choose a writable folder") from None
