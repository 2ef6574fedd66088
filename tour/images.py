"""Reading and writing single images: PNG, JPEG (and what else Pillow reads),
Radiance HDR (.hdr/.pic, RGBE) and OpenEXR.

In memory an image is (H, W, 3) RGB, uint8 (sRGB-encoded) or float32 (linear).
Every failure a user can cause (missing, corrupt, too large, a folder where a
file should be) is a TourError naming the path and the fix. Sizes are checked
from the header before anything is decoded, so a decompression bomb costs
nothing. Writes go to a temporary file in the target folder and are renamed
into place, so a failed write leaves nothing behind.
"""

from __future__ import annotations

import os
import sys
import threading
import warnings
from contextlib import contextmanager
from functools import lru_cache
from pathlib import Path

import cv2
import numpy as np
from PIL import Image

from . import headers, png
from .atomic import replacing
from .errors import TourError
from .headers import EXR_SUFFIXES, HDR_SUFFIXES, MAX_PIXELS, image_size  # noqa: F401 (ours to offer)

LDR_WRITE = {".png": "PNG", ".jpg": "JPEG", ".jpeg": "JPEG"}
WRITE_SUFFIXES = tuple(LDR_WRITE) + HDR_SUFFIXES + EXR_SUFFIXES


# --- reading ---------------------------------------------------------------


def read_image(path) -> np.ndarray:
    """Read one image as (H, W, 3) uint8 RGB or float32 linear RGB."""
    path = Path(path)
    kind = headers.kind(path)
    if kind == "hdr":
        return _read_hdr(path)
    if kind == "exr":
        return _read_exr(path)
    return _read_pillow(path)


def read_plan(path) -> np.ndarray:
    """Read a floor plan as (H, W, 3) uint8 RGB, checked as faces are (size,
    bombs, decodable); the plan inset draws 8-bit images, so HDR and EXR
    plans are refused."""
    path = Path(path)
    headers.plan_size(path)
    return _read_pillow(path)


def _read_pillow(path: Path) -> np.ndarray:
    with headers.open_pillow(path) as im:
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("error", Image.DecompressionBombWarning)
                im.load()
            if im.mode in ("I;16", "I;16B", "I;16L", "I"):
                # 16-bit greyscale: keep the top 8 bits, as a viewer would.
                a = (np.asarray(im, dtype=np.uint32) >> 8).astype(np.uint8)
                return np.repeat(a[..., None], 3, axis=2)
            if im.mode == "F":
                a = np.asarray(im, dtype=np.float32)
                return np.repeat(a[..., None], 3, axis=2)
            if im.mode != "RGB":
                im = im.convert("RGB")
            return np.asarray(im).copy()
        except (OSError, ValueError, SyntaxError, EOFError, Image.DecompressionBombError,
                Image.DecompressionBombWarning) as e:
            raise headers.pillow_error(path, e) from None


_quiet_lock = threading.Lock()
_quiet: dict = {"depth": 0, "saved": ()}


@contextmanager
def _c_output_silenced():
    """Send what C and C++ code writes to file descriptors 1 and 2 to
    /dev/null meanwhile: OpenEXR and OpenCV print their own lines on corrupt
    files (OpenEXR to stdout), and our one line says it instead. Counted, so
    threads may overlap."""
    with _quiet_lock:
        if _quiet["depth"] == 0:
            for stream in (sys.stdout, sys.stderr):
                try:
                    stream.flush()
                except (AttributeError, OSError, ValueError):
                    pass
            null = os.open(os.devnull, os.O_WRONLY)
            _quiet["saved"] = (os.dup(1), os.dup(2))
            os.dup2(null, 1)
            os.dup2(null, 2)
            os.close(null)
        _quiet["depth"] += 1
    try:
        yield
    finally:
        with _quiet_lock:
            _quiet["depth"] -= 1
            if _quiet["depth"] == 0:
                for fd, saved in zip((1, 2), _quiet["saved"]):
                    os.dup2(saved, fd)
                    os.close(saved)


def _short_header(data: bytearray) -> memoryview:
    """The file with its header cut to the signature and the FORMAT line.

    OpenCV's RGBE reader gives up on a header line of about 128 characters or
    more, and rpict writes its whole command line into the header (long with
    options such as ``-ab 2 -ad 512``); the other lines carry nothing the
    pixels need (OpenCV ignores EXPOSURE as well). The short header is
    written over the end of the long one, so the pixels are not copied."""
    end = data.find(b"\n\n")
    if end < 0:
        return memoryview(data)
    lines = bytes(data[:end]).split(b"\n")
    keep = [line for line in lines[1:] if line.startswith(b"FORMAT=")]
    header = b"\n".join([b"#?RADIANCE", *keep])
    if len(header) > end:  # a "#?RGBE" signature, shorter than ours
        return memoryview(header + data[end:])
    data[end - len(header):end] = header
    return memoryview(data)[end - len(header):]


def _read_hdr(path: Path) -> np.ndarray:
    width, height = headers.hdr_size(path)
    name = _opencv_name(path)
    if name is not None:
        # OpenCV reads the file itself: its imdecode would copy the bytes to
        # a file of its own in /tmp first (its RGBE reader reads only files).
        with _c_output_silenced():
            a = cv2.imread(name, cv2.IMREAD_UNCHANGED)
    else:
        # Four bytes a pixel, run-length coding adds at most 1/128 and four
        # bytes a scanline: what lies beyond that (a huge file behind a small
        # header) is not read.
        most = 65536 + height * (4 + (width * 4 * 129 + 127) // 128)
        with open(path, "rb") as f:
            data = bytearray(min(most, os.fstat(f.fileno()).st_size))
            del data[f.readinto(data):]  # a file shortened meanwhile
        with _c_output_silenced():
            a = cv2.imdecode(np.frombuffer(_short_header(data), np.uint8), cv2.IMREAD_UNCHANGED)
    if a is None or a.ndim != 3 or a.dtype != np.float32:
        raise headers.corrupt(path, "OpenCV could not decode the RGBE data")
    # OpenCV gives BGR. cvtColor is faster than a[..., ::-1] and, into a new
    # array, than in place: numpy's allocation gets huge pages, OpenCV's
    # in-place temporary does not (12 000 page faults more a 2048² face).
    return cv2.cvtColor(a, cv2.COLOR_BGR2RGB)


def _opencv_name(path: Path) -> str | None:
    """The name to hand cv2.imread for a Radiance file it reads as it is, or
    None: a name that is not UTF-8, or a header line too long for OpenCV
    (see _short_header), which then reads a shortened copy from memory."""
    try:
        name = os.fspath(path)
        name.encode("utf-8")
    except UnicodeEncodeError:
        return None
    with open(path, "rb") as f:
        head = f.read(65536)
    end = head.find(b"\n\n")
    if end < 0 or max(len(line) for line in head[:end].split(b"\n")) >= OPENCV_HEADER_LINE:
        return None
    return name


#: Header lines at least this long (newline apart) are cut for OpenCV, whose
#: RGBE reader reads them in 128-byte pieces and may take a piece for the
#: blank line that ends the header.
OPENCV_HEADER_LINE = 120


def _openexr():
    try:
        import OpenEXR
    except ImportError:
        from .extras import install

        raise TourError(f"reading or writing .exr needs the OpenEXR package: {install('exr')}") from None
    return OpenEXR


def exr_channels(path) -> dict:
    """An EXR's channels by name (arrays), its size checked from the header
    first; a damaged file is one TourError."""
    headers.exr_size(path)
    exr = _openexr()
    try:
        with _c_output_silenced(), exr.File(str(path)) as f:
            return {k: c.pixels for k, c in f.channels().items()}
    except (RuntimeError, ValueError, TypeError) as e:
        raise headers.corrupt(path, e) from None


def _read_exr(path: Path) -> np.ndarray:
    channels = exr_channels(path)
    for name in ("RGB", "RGBA"):
        if name in channels:
            a = channels[name][..., :3]
            break
    else:
        if all(k in channels for k in "RGB"):
            a = np.stack([channels[k] for k in "RGB"], axis=-1)
        elif "Y" in channels:
            a = np.repeat(channels["Y"][..., None], 3, axis=2)
        else:
            raise TourError(f"{path}: an EXR with channels {', '.join(sorted(channels))}; "
                            "tour reads RGB, RGBA or Y: export the colour layer")
    return np.ascontiguousarray(a, dtype=np.float32)


# --- tone mapping ----------------------------------------------------------


def exposure_scale(exposure: float) -> np.float32:
    """2**exposure as a float32 factor for 8-bit output, capped: 2**1000
    overflows, and 1e30 already makes the darkest non-black 8-bit value white."""
    return np.float32(min(2.0 ** min(exposure, 1000), 1e30))


def tone_map(image: np.ndarray, exposure: float = 0.0) -> np.ndarray:
    """Linear HDR RGB to 8-bit sRGB: scale by 2**exposure, apply the filmic
    ACES curve fitted by Narkowicz (2015), then the sRGB transfer function.

    The curve maps 0 to 0, rises monotonically and rolls highlights off
    smoothly toward 1 instead of clipping them. Worked in float32 a band of
    rows at a time (temporaries of a few MB, whatever the image), the sRGB
    step and the rounding by a table (see _srgb_levels).
    """
    image = np.asarray(image)
    out = np.empty(image.shape, np.uint8)
    # The curve is 1 (after clipping) from x = 1e4 on; clamping there keeps its
    # squares finite in float32, so infinite or huge pixels warn nothing.
    scale = exposure_scale(exposure)
    row = max(1, image[:1].size)
    step = max(1, TONE_BAND // row)
    for r in range(0, image.shape[0], step):
        with np.errstate(over="ignore", invalid="ignore"):
            x = np.multiply(image[r:r + step], scale, dtype=np.float32)
        np.fmax(x, 0, out=x)  # NaN and negatives to 0
        np.minimum(x, 1e4, out=x)
        den = x * np.float32(2.43)
        den += np.float32(0.59)
        den *= x
        den += np.float32(0.14)
        num = x * np.float32(2.51)
        num += np.float32(0.03)
        num *= x
        num /= den
        np.clip(num, 0, 1, out=num)
        out[r:r + step] = _srgb_levels(num)
    return out


#: Pixel values per band of tone_map (a few MB of float32 temporaries).
TONE_BAND = 1 << 18


@lru_cache(maxsize=1)
def _level_table(bins: int = 1 << 16):
    """For y in [0, 1] cut in ``bins`` equal bins: the 8-bit sRGB level at
    each bin's start, and the one level step inside it (2 where none). Steps
    lie at least 3e-4 apart, wider than a bin, so a bin holds one at most."""
    steps = _srgb_decode64((np.arange(1, 256) - 0.5) / 255)  # y where level k begins
    starts = np.arange(bins + 1) / bins
    base = np.searchsorted(steps, starts, side="right")
    inside = np.append(steps, 2.0)[base]
    inside = np.where(inside < starts + 1 / bins, inside, 2.0)
    # Each step as the least float32 at or above it: y >= it then holds
    # exactly when it holds in float64.
    up = inside.astype(np.float32)
    up = np.where(up < inside, np.nextafter(up, np.float32(np.inf)), up)
    return base.astype(np.uint8), up, bins


def _srgb_levels(y: np.ndarray) -> np.ndarray:
    """rint(255 · sRGB(y)) for y in [0, 1], exact to the formula in float64."""
    base, inside, bins = _level_table()
    j = (y * np.float32(bins)).astype(np.intp)
    return base[j] + (y >= inside[j])


def _srgb_decode64(c):
    """srgb_decode in float64, for tables."""
    c = np.asarray(c, np.float64)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def srgb_encode(linear: np.ndarray) -> np.ndarray:
    """The sRGB transfer function, [0, 1] linear to [0, 1] encoded."""
    return np.where(linear <= 0.0031308, 12.92 * linear,
                    1.055 * np.power(linear, 1 / 2.4, dtype=np.float32) - 0.055)


def srgb_decode(encoded: np.ndarray) -> np.ndarray:
    """Inverse of srgb_encode: 8-bit images become linear float32."""
    c = encoded.astype(np.float32) / 255 if encoded.dtype == np.uint8 else encoded
    return np.where(c <= 0.04045, c / 12.92,
                    np.power((c + 0.055) / 1.055, 2.4, dtype=np.float32)).astype(np.float32)


# --- writing ---------------------------------------------------------------


def check_writable_suffix(path) -> str:
    """The lower-case suffix of an image to write, or a TourError naming those we write."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in WRITE_SUFFIXES:
        raise TourError(f"{path}: cannot write {suffix or 'files without a suffix'}; "
                        f"use one of {' '.join(WRITE_SUFFIXES)}")
    return suffix


def write_image(path, image: np.ndarray, exposure: float = 0.0, quality: int = 95) -> Path:
    """Write an (H, W[, C]) image, format from the suffix, atomically.

    Float images written to 8-bit formats are tone mapped (see tone_map);
    8-bit images written to HDR formats are decoded from sRGB to linear, and
    HDR output is scaled by 2**exposure.
    """
    path = Path(path)
    suffix = check_writable_suffix(path)
    if path.is_dir():
        raise TourError(f"{path}: is a folder; name an image file to write")
    if not path.parent.is_dir():
        raise TourError(f"{path}: the folder {path.parent} does not exist; create it first")
    image = _rgb(np.asarray(image))
    hdr_out = suffix not in LDR_WRITE
    if hdr_out and image.dtype == np.uint8:
        image = srgb_decode(image)
    elif not hdr_out and image.dtype != np.uint8:
        image = tone_map(image, exposure)
    if hdr_out and exposure:
        # EV applies to HDR output too: a scale by 2**EV, kept finite.
        scale = np.float32(2.0 ** float(np.clip(exposure, -126, 126)))
        image = np.minimum(image.astype(np.float32) * scale, np.finfo(np.float32).max)
    try:
        # OpenCV picks its encoder by the name's suffix: .pic and .rgbe are .hdr.
        with replacing(path, ".hdr" if suffix in HDR_SUFFIXES else suffix) as tmp:
            _encode(path, tmp, image, suffix, quality)
    except OSError as e:
        raise TourError(f"{path}: could not write ({e.strerror or e}); "
                        "check the folder exists, is writable and has space") from None
    return path


def _encode(path: Path, tmp: str, image: np.ndarray, suffix: str, quality: int) -> None:
    """Write ``image`` to the file ``tmp`` in the format of ``suffix``."""
    if LDR_WRITE.get(suffix) == "PNG":
        try:
            png.write(tmp, image)
        except ValueError as e:
            raise TourError(f"{path}: {e}") from None
    elif suffix in LDR_WRITE:
        Image.fromarray(image).save(tmp, LDR_WRITE[suffix], quality=quality)
    elif suffix in HDR_SUFFIXES:
        bgr = np.ascontiguousarray(image[..., ::-1], dtype=np.float32)
        try:
            tmp.encode("utf-8")
        except UnicodeEncodeError:  # a name OpenCV cannot open: through memory
            ok, data = cv2.imencode(".hdr", bgr)  # (by a temporary file of OpenCV's)
            if ok:
                Path(tmp).write_bytes(data.tobytes())
        else:
            # Straight to the file: imencode's RGBE writer writes a temporary
            # file in /tmp and reads it back.
            ok = cv2.imwrite(tmp, bgr)
        if not ok:
            raise TourError(f"{path}: OpenCV could not encode the HDR image")
    else:
        exr = _openexr()
        header = {"compression": exr.ZIP_COMPRESSION, "type": exr.scanlineimage}
        with exr.File(header, {"RGB": np.ascontiguousarray(image, np.float32)}) as f:
            f.write(tmp)


def _rgb(image: np.ndarray) -> np.ndarray:
    """An (H, W, 3) view of a grey, RGB or RGBA image."""
    if image.ndim == 2:
        image = image[..., None]
    if image.ndim != 3 or image.shape[2] not in (1, 3, 4):
        raise TourError(f"cannot write an image of shape {image.shape}; "
                        "images are H×W grey, RGB or RGBA")
    if image.shape[2] == 1:
        image = np.repeat(image, 3, axis=2)
    image = image[..., :3]
    if image.dtype != np.uint8 and not np.issubdtype(image.dtype, np.floating):
        raise TourError(f"cannot write {image.dtype} pixels; use uint8 or float32")
    return np.ascontiguousarray(image)
