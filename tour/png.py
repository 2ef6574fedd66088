"""Writing 8-bit PNG quickly: every row filtered "Up", deflated at zlib level 1,
bands of rows compressed on two threads.

Pillow's PNG encoder tries all five filters on every row and deflates at
level 6: a 8192×6144 cross of a real HDR sky (Cube 2's skyfantasy, tone
mapped) took 5.9 s of CPU for 18.2 MB. Up at level 1 takes 0.9 s for 22.0 MB
(level 2: 1.0 s, 21.0 MB; level 3: 1.5 s, 20.1 MB; Sub and no filter are
larger at each level). Each band ends in a zlib sync flush, so the bands'
deflate streams, concatenated, are one valid stream; the Adler-32 of the
whole is combined from the bands' own (RFC 1950). Pixels are exactly those
given; no metadata is written (none was before).
"""

from __future__ import annotations

import os
import struct
import zlib
from concurrent.futures import ThreadPoolExecutor

import numpy as np

SIGNATURE = b"\x89PNG\r\n\x1a\n"
#: zlib level: see the module docstring for the sizes and times behind it.
LEVEL = 1
#: Bytes of filtered rows per band (a band is compressed on its own).
BAND_BYTES = 1 << 23
#: PNG colour types by channels: grey, RGB, RGBA.
COLOUR = {1: 0, 3: 2, 4: 6}
_ADLER = 65521


def write(path, image: np.ndarray) -> None:
    """Write an (H, W) or (H, W, 1|3|4) uint8 image to ``path`` as PNG."""
    image = np.asarray(image)
    if image.ndim == 2:
        image = image[..., None]
    if image.dtype != np.uint8 or image.ndim != 3 or image.shape[2] not in COLOUR:
        raise ValueError(f"PNG writes uint8 grey, RGB or RGBA, not {image.dtype} {image.shape}")
    h, w, c = image.shape
    if not (0 < h < 2 ** 31 and 0 < w < 2 ** 31):
        raise ValueError(f"PNG cannot hold an image of {w}×{h}")
    rows = np.ascontiguousarray(image).reshape(h, w * c)
    band = max(1, BAND_BYTES // (w * c + 1))
    starts = range(0, h, band)
    with open(path, "wb") as f:
        f.write(SIGNATURE)
        f.write(_chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, COLOUR[c], 0, 0, 0)))
        adler = 1
        first = True
        with ThreadPoolExecutor(min(2, os.cpu_count() or 1)) as pool:
            # zlib lets go of the GIL while it deflates: two bands at a time.
            parts = pool.map(lambda r: _deflate_band(rows, r, band), starts) \
                if len(starts) > 1 else [_deflate_band(rows, 0, band)]
            for data, band_adler, length in parts:
                if first:
                    data = b"\x78\x01" + data  # zlib header: deflate, 32K window, fastest
                    first = False
                adler = _adler_combine(adler, band_adler, length)
                f.write(_chunk(b"IDAT", data))
        f.write(_chunk(b"IDAT", struct.pack(">I", adler)))
        f.write(_chunk(b"IEND", b""))


def _deflate_band(rows: np.ndarray, start: int, band: int) -> tuple[bytes, int, int]:
    """Rows ``start``… of one band, each as filter byte 2 (Up: the byte minus
    the one above it, mod 256) then its bytes, deflated: (raw deflate data,
    Adler-32 of the filtered bytes, their length)."""
    h = rows.shape[0]
    end = min(h, start + band)
    out = np.empty((end - start, rows.shape[1] + 1), np.uint8)
    out[:, 0] = 2
    np.subtract(rows[start:end], rows[start - 1:end - 1] if start else
                np.vstack([np.zeros_like(rows[:1]), rows[:end - 1]]), out=out[:, 1:])
    raw = memoryview(out).cast("B")
    z = zlib.compressobj(LEVEL, zlib.DEFLATED, -15)
    data = z.compress(raw) + z.flush(zlib.Z_FINISH if end == h else zlib.Z_SYNC_FLUSH)
    return data, zlib.adler32(raw), out.nbytes


def _adler_combine(a: int, b: int, length: int) -> int:
    """The Adler-32 of two byte strings joined, from each one's and the second's length."""
    s1 = ((a & 0xFFFF) + (b & 0xFFFF) - 1) % _ADLER
    s2 = ((a >> 16) + (b >> 16) + length * (a & 0xFFFF) - length) % _ADLER
    return (s2 << 16) | s1


def _chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(data, zlib.crc32(kind)))
