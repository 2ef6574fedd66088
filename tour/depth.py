"""Depth faces: for each pixel of a node's six faces, the distance in metres
from the eye to the first surface along that pixel's ray (not a z-buffer value,
not the distance along the face's axis), ``inf`` where the ray hits nothing.

A depth cube is a ``CubeMap`` of float32 (N, N) faces, N usually a quarter of
the colour faces' size. On disk each face is a single-channel OpenEXR (channel
``Z``, the standard name for depth) named like the colour face with ``.depth``
before the suffix: ``px.depth.exr``. The tour file's ``depth`` key takes the
same forms as ``faces``: a folder (holding ``{face}.depth.exr``), a pattern with
``{face}``, or six files in the order px nx py ny pz nz.
"""

from __future__ import annotations

import errno
import os
from pathlib import Path
from typing import TYPE_CHECKING

from . import headers
from .atomic import replacing
from .errors import TourError
from .facenames import FACES

if TYPE_CHECKING:  # numpy is imported where pixels are touched: tour info reads none
    import numpy as np

SUFFIX = ".depth.exr"
CHANNEL = "Z"


def face_paths(source) -> list[Path]:
    """The six depth files a ``depth`` source names, in the order px nx py ny pz nz."""
    if isinstance(source, (list, tuple)):
        if len(source) != 6:
            raise TourError(f"depth: six files are needed (px nx py ny pz nz), not {len(source)}")
        return [Path(p) for p in source]
    text = str(source)
    if "{face}" in text:
        return [Path(text.replace("{face}", f)) for f in FACES]
    return [Path(source) / f"{f}{SUFFIX}" for f in FACES]


def read_face(path) -> np.ndarray:
    """One depth face as an (N, N) float32 array of metres (``inf``: nothing hit)."""
    import numpy as np

    from .images import exr_channels

    path = Path(path)
    face_size(path)   # a missing file named as a depth file
    channels = exr_channels(path)
    for name in (CHANNEL, "Y", "R"):
        if name in channels:
            a = channels[name]
            return np.ascontiguousarray(a if a.ndim == 2 else a[..., 0], dtype=np.float32)
    raise TourError(f"{path}: a depth EXR with channels {', '.join(sorted(channels))}; "
                    f"depth is read from the channel {CHANNEL}: write the distance there")


def face_size(path) -> tuple[int, int]:
    """(width, height) of a depth face from its EXR header alone."""
    path = Path(path)
    try:
        return headers.exr_size(path)
    except FileNotFoundError:
        raise TourError(f"{path}: no such depth file; bake the node again, or fix "
                        "its 'depth:' key") from None
    except OSError as e:
        raise TourError(f"{path}: cannot read it ({e.strerror or e}); check the file "
                        "and its permissions") from None


def problems(cube) -> list[str]:
    """What is wrong with the distances of a depth cube's faces (loading it
    checked that they are six square faces of one size): each must be
    positive, and finite or ``inf``. Any size will do: depth is looked up
    by direction, not by colour pixel."""
    import numpy as np

    found = []
    for f, a in cube.faces.items():
        bad = ~(a > 0)  # NaN, zero, negative and -inf alike
        if bad.any():
            i, j = np.argwhere(bad)[0]
            found.append(f"depth face {f} has {int(bad.sum())} pixels that are not a "
                         f"distance (positive, or inf where nothing is hit), the first "
                         f"{float(a[i, j])} at row {i}, column {j}: bake the node again")
    return found


def write_face(path, depth: np.ndarray) -> Path:
    """Write one (N, N) depth face as a single-channel EXR, atomically."""
    try:
        return store_face(path, depth)
    except OSError as e:
        raise TourError(f"{path}: could not write ({e.strerror or e}); "
                        "check the folder exists, is writable and has space") from None


def store_face(path, depth: np.ndarray, compact: bool = False) -> Path:
    """``write_face`` for the bake: a failed write raises OSError (a full
    disk is ENOSPC), which the bake turns into its one line for a full disk.
    ``compact`` packs with PXR24: float32 rounded to 24 bits (a relative error
    below 2^-16, 1.5e-5), a quarter of the lossless ZIP's size on a rendering
    (ZIP barely packs the low bits of float distances)."""
    import numpy as np

    from .images import _openexr

    path = Path(path)
    exr = _openexr()
    a = np.ascontiguousarray(np.asarray(depth, np.float32))
    if a.ndim != 2:
        raise TourError(f"{path}: a depth face is one channel (N, N), not {a.shape}")
    packing = exr.PXR24_COMPRESSION if compact else exr.ZIP_COMPRESSION
    header = {"compression": packing, "type": exr.scanlineimage}
    try:
        # the temporary's suffix is one extension (.exr), as tour.atomic's
        # is_temporary knows them: a killed bake's leftovers are recognised
        with replacing(path, ".exr") as tmp, exr.File(header, {CHANNEL: a}) as f:
            f.write(tmp)
    except RuntimeError as e:  # OpenEXR's own: its message names the cause
        full = "No space left on device" in str(e)
        raise OSError(errno.ENOSPC if full else errno.EIO,
                      os.strerror(errno.ENOSPC) if full else str(e), str(path)) from None
    return path


def load(source):
    """The depth cube a ``depth`` source names, as a CubeMap of float32 faces."""
    from .cubemap import CubeMap

    return CubeMap({f: read_face(p) for f, p in zip(FACES, face_paths(source))})


def save(cube, source) -> list[Path]:
    """Write a depth CubeMap to the six files ``source`` names; returns them."""
    paths = face_paths(source)
    for f, p in zip(FACES, paths):
        write_face(p, cube.faces[f])
    return paths
