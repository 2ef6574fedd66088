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
import warnings
from pathlib import Path

import cv2
import numpy as np
from PIL import Image

from .atomic import replacing
from .errors import TourError

#: Largest image, in pixels, we agree to decode (16384 × 16384).
MAX_PIXELS = int(os.environ.get("TOUR_MAX_PIXELS", 1 << 28))

HDR_SUFFIXES = (".hdr", ".pic", ".rgbe")
EXR_SUFFIXES = (".exr",)
LDR_WRITE = {".png": "PNG", ".jpg": "JPEG", ".jpeg": "JPEG"}
WRITE_SUFFIXES = tuple(LDR_WRITE) + HDR_SUFFIXES + EXR_SUFFIXES

# Pillow's own bomb check warns above MAX_IMAGE_PIXELS (we make that an
# error) and fails above twice that: both at our limit or beyond it.
Image.MAX_IMAGE_PIXELS = MAX_PIXELS


# --- reading ---------------------------------------------------------------


def read_image(path) -> np.ndarray:
    """Read one image as (H, W, 3) uint8 RGB or float32 linear RGB."""
    path = Path(path)
    kind = _kind(path)
    if kind == "hdr":
        return _read_hdr(path)
    if kind == "exr":
        return _read_exr(path)
    return _read_pillow(path)


def image_size(path) -> tuple[int, int]:
    """(width, height) of an image from its header alone, without decoding."""
    path = Path(path)
    kind = _kind(path)
    if kind == "hdr":
        return _hdr_size(path)
    if kind == "exr":
        return _exr_size(path)
    with _open_pillow(path) as im:
        return im.size


def _kind(path: Path) -> str:
    """Which reader a readable image file needs: "hdr" (Radiance, by suffix or
    by its header), "exr", or "pillow" for everything else."""
    _check_readable(path)
    suffix = path.suffix.lower()
    if suffix in HDR_SUFFIXES or _is_radiance(path):
        return "hdr"
    return "exr" if suffix in EXR_SUFFIXES else "pillow"


def _check_readable(path: Path) -> None:
    if path.is_dir():
        raise TourError(f"{path}: is a folder, but an image file is needed here; "
                        "name the image file (or a pattern with {face})")
    if not path.exists():
        # Tour files give absolute paths (made from the tour file's folder);
        # a relative one came from the command line, so say where it looked.
        where = "" if path.is_absolute() else f" in {Path.cwd()}"
        raise TourError(f"{path}: no such image file{where}; check the path")
    if not os.access(path, os.R_OK):
        raise TourError(f"{path}: cannot be read (permission denied); fix its permissions")


def _check_pixels(path: Path, width: int, height: int) -> None:
    if width < 1 or height < 1:
        raise TourError(f"{path}: the header says {width}×{height} pixels; "
                        "the file is corrupt, export it again")
    if width * height > MAX_PIXELS:
        raise TourError(f"{path}: {width}×{height} pixels is more than the limit of "
                        f"{MAX_PIXELS} (a corrupt file or a decompression bomb); "
                        "scale the image down, or raise TOUR_MAX_PIXELS if you trust it")


def _corrupt(path: Path, why: object) -> TourError:
    return TourError(f"{path}: not a readable image ({why}); "
                     "the file is corrupt or not an image, export it again")


def _open_pillow(path: Path):
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error", Image.DecompressionBombWarning)
            im = Image.open(path)
    except (Image.DecompressionBombError, Image.DecompressionBombWarning):
        raise TourError(f"{path}: the header claims more than {MAX_PIXELS} pixels "
                        "(a decompression bomb?); scale the image down, or raise "
                        "TOUR_MAX_PIXELS if you trust it") from None
    except OSError as e:
        raise _corrupt(path, e) from None
    _check_pixels(path, *im.size)
    return im


def _read_pillow(path: Path) -> np.ndarray:
    with _open_pillow(path) as im:
        try:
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
        except (OSError, ValueError, SyntaxError) as e:
            raise _corrupt(path, e) from None


def _is_radiance(path: Path) -> bool:
    try:
        with open(path, "rb") as f:
            return f.read(2) == b"#?"
    except OSError:
        return False


def _hdr_size(path: Path) -> tuple[int, int]:
    """Size from a Radiance header: '#?RADIANCE', variables, a blank line,
    then the resolution string such as '-Y 512 +X 1024'."""
    with open(path, "rb") as f:
        if f.read(2) != b"#?":
            raise _corrupt(path, "no '#?' Radiance signature")
        for _ in range(4096):
            line = f.readline(65536)
            if not line:
                raise _corrupt(path, "header ends before the resolution line")
            if line.strip() == b"":
                break
        else:
            raise _corrupt(path, "header too long")
        parts = f.readline(256).split()
    if len(parts) != 4 or parts[0] not in (b"-Y", b"+Y", b"-X", b"+X"):
        raise _corrupt(path, "bad resolution line")
    try:
        a, b = int(parts[1]), int(parts[3])
    except ValueError:
        raise _corrupt(path, "bad resolution line") from None
    # '-Y H +X W' is the usual order; '±X W ±Y H' stores columns first.
    width, height = (b, a) if parts[0][1:] == b"Y" else (a, b)
    _check_pixels(path, width, height)
    return width, height


def _read_hdr(path: Path) -> np.ndarray:
    _hdr_size(path)
    with open(path, "rb") as f:
        data = np.frombuffer(f.read(), np.uint8)
    a = cv2.imdecode(data, cv2.IMREAD_UNCHANGED)
    if a is None or a.ndim != 3 or a.dtype != np.float32:
        raise _corrupt(path, "OpenCV could not decode the RGBE data")
    return np.ascontiguousarray(a[..., ::-1])  # OpenCV gives BGR


def _openexr():
    try:
        import OpenEXR
    except ImportError:
        raise TourError("reading or writing .exr needs the OpenEXR package: "
                        "pip install OpenEXR (or tour[exr])") from None
    return OpenEXR


def _exr_size(path: Path) -> tuple[int, int]:
    exr = _openexr()
    try:
        with exr.File(str(path), header_only=True) as f:
            lo, hi = f.header()["dataWindow"]
    except (RuntimeError, KeyError, ValueError) as e:
        raise _corrupt(path, e) from None
    width, height = int(hi[0] - lo[0] + 1), int(hi[1] - lo[1] + 1)
    _check_pixels(path, width, height)
    return width, height


def _read_exr(path: Path) -> np.ndarray:
    _exr_size(path)
    exr = _openexr()
    try:
        with exr.File(str(path)) as f:
            channels = {k: c.pixels for k, c in f.channels().items()}
    except (RuntimeError, ValueError) as e:
        raise _corrupt(path, e) from None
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


def tone_map(image: np.ndarray, exposure: float = 0.0) -> np.ndarray:
    """Linear HDR RGB to 8-bit sRGB: scale by 2**exposure, apply the filmic
    ACES curve fitted by Narkowicz (2015), then the sRGB transfer function.

    The curve maps 0 to 0, rises monotonically and rolls highlights off
    smoothly toward 1 instead of clipping them.
    """
    x = np.maximum(np.nan_to_num(image.astype(np.float32), nan=0.0, posinf=1e30), 0)
    x *= np.float32(2.0 ** exposure)
    # the curve is 1 from x ≈ 7.3 on, and x² past 1.8e19 overflows float32 into NaN (black)
    x = np.minimum(x, np.float32(1e4))
    x = np.clip(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0, 1)
    return np.rint(srgb_encode(x) * 255).astype(np.uint8)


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
    8-bit images written to HDR formats are decoded from sRGB to linear.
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
    try:
        with replacing(path, suffix) as tmp:
            _encode(path, tmp, image, suffix, quality)
    except OSError as e:
        raise TourError(f"{path}: could not write ({e.strerror or e}); "
                        "check the folder exists, is writable and has space") from None
    return path


def _encode(path: Path, tmp: str, image: np.ndarray, suffix: str, quality: int) -> None:
    """Write ``image`` to the file ``tmp`` in the format of ``suffix``."""
    if suffix in LDR_WRITE:
        options = {"quality": quality} if LDR_WRITE[suffix] == "JPEG" else {}
        Image.fromarray(image).save(tmp, LDR_WRITE[suffix], **options)
    elif suffix in HDR_SUFFIXES:
        bgr = np.ascontiguousarray(image[..., ::-1], dtype=np.float32)
        ok, data = cv2.imencode(".hdr", bgr)
        if not ok:
            raise TourError(f"{path}: OpenCV could not encode the HDR image")
        Path(tmp).write_bytes(data.tobytes())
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
