"""The folder an export writes: every file whole (atomic) and inside it, and
nothing left behind when the export fails (the files and folders it made go)."""

from __future__ import annotations

import io
import json
from pathlib import Path

import numpy as np

from ..errors import TourError

#: Listing of what an export wrote: marks a folder as ours for the next one.
MARK = ".tour-export.json"


class Folder:
    """``with Folder(path, what) as out: out.put(name, data)``."""

    def __init__(self, path: Path, what: str):
        self.path, self.what = Path(path), what
        self.fresh: list[Path] = []
        self.made: list[Path] = []
        self.written: list[str] = []

    def __enter__(self) -> "Folder":
        from ..outputs import make_writable

        p = self.path
        if p.exists() and not p.is_dir():
            raise TourError(f"{p}: is a file; name a folder for {self.what}")
        if p.is_dir() and any(p.iterdir()) and not (p / MARK).is_file():
            raise TourError(f"{p}: is a folder that holds files and was not made by tour "
                            "export; name a new or empty folder")
        if not p.exists():
            self.made.append(p)
        make_writable(p)
        return self

    def put(self, name: str, data: bytes) -> Path:
        """Write one file (``name`` relative to the folder, / separated)."""
        from ..atomic import write_atomic
        from ..outputs import inside

        path = inside(self.path, self.path / name, "the output folder")
        for parent in reversed(path.relative_to(self.path.resolve()).parents):
            folder = self.path.resolve() / parent
            if not folder.exists():
                folder.mkdir()
                self.made.append(folder)
        existed = path.exists()
        write_atomic(path, data)
        if not existed:
            self.fresh.append(path)
        self.written.append(name)
        return path

    def image(self, name: str, array: np.ndarray, quality: int = 95) -> Path:
        """An 8-bit image as PNG or JPEG, by the name's suffix."""
        return self.put(name, encode(array, Path(name).suffix.lower(), quality))

    def __exit__(self, kind, value, tb) -> None:
        if kind is None:
            from ..atomic import write_atomic

            write_atomic(self.path / MARK, json.dumps(
                {"generator": self.what, "files": sorted(self.written)}, indent=1).encode())
            return
        for path in self.fresh:
            path.unlink(missing_ok=True)
        for folder in reversed(self.made):
            try:
                folder.rmdir()
            except OSError:
                pass


def _radiance_picture(array: np.ndarray) -> bytes:
    """A float RGB image as a Radiance picture (RGBE, -Y N +X N)."""
    import cv2

    bgr = np.ascontiguousarray(np.asarray(array, np.float32)[..., 2::-1])
    ok, data = cv2.imencode(".hdr", bgr)
    if not ok:
        raise TourError("OpenCV could not encode a Radiance picture")
    return data.tobytes()


def encode(array: np.ndarray, suffix: str, quality: int = 95, png_level: int = 6) -> bytes:
    """An 8-bit image as the bytes of a JPEG (``quality``), PPM, PNG (zlib
    level ``png_level``: 1 is three times as quick, 25 % larger) or, for
    float images, a Radiance picture."""
    from PIL import Image

    if suffix == ".hdr":
        return _radiance_picture(array)
    buf = io.BytesIO()
    image = Image.fromarray(np.ascontiguousarray(array))
    if suffix in (".jpg", ".jpeg"):
        image.save(buf, "JPEG", quality=quality, subsampling=0)
    elif suffix == ".ppm":
        image.save(buf, "PPM")
    else:
        image.save(buf, "PNG", compress_level=png_level)
    return buf.getvalue()
