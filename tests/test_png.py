"""tour.png, the fast PNG writer: every file it writes is a valid PNG (each
chunk's CRC, the zlib stream's Adler-32, the Up filter) that libpng (through
OpenCV) and Pillow decode to exactly the pixels given."""

import struct
import zlib

import cv2
import numpy as np
import pytest
from PIL import Image

from tour import images, png


def chunks(data: bytes):
    """(kind, data) of every chunk, each CRC checked."""
    assert data[:8] == png.SIGNATURE
    at, out = 8, []
    while at < len(data):
        (n,) = struct.unpack(">I", data[at:at + 4])
        kind, body = data[at + 4:at + 8], data[at + 8:at + 8 + n]
        (crc,) = struct.unpack(">I", data[at + 8 + n:at + 12 + n])
        assert crc == zlib.crc32(kind + body), kind
        out.append((kind, body))
        at += 12 + n
    assert at == len(data)
    return out


def decoded_by_spec(data: bytes) -> np.ndarray:
    """The pixels, decoded here from the PNG specification: IDAT data joined,
    inflated (zlib checks the Adler-32), rows unfiltered."""
    parts = chunks(data)
    assert parts[0][0] == b"IHDR" and parts[-1] == (b"IEND", b"")
    w, h, depth, colour, *_ = struct.unpack(">IIBBBBB", parts[0][1])
    assert depth == 8
    c = {0: 1, 2: 3, 6: 4}[colour]
    raw = zlib.decompress(b"".join(body for kind, body in parts if kind == b"IDAT"))
    rows = np.frombuffer(raw, np.uint8).reshape(h, 1 + w * c)
    out = np.zeros((h, w * c), np.uint8)
    for y in range(h):
        filt, line = rows[y, 0], rows[y, 1:]
        assert filt in (0, 2)  # none or Up: what the writer uses
        out[y] = line if filt == 0 or y == 0 else line + out[y - 1]
    return out.reshape(h, w, c)


def photo(h, w, c=3, seed=0):
    """Smooth gradients with noise (what faces look like), uint8."""
    rng = np.random.default_rng(seed)
    y, x = np.mgrid[0:h, 0:w]
    base = (128 + 100 * np.sin(x / 37.0 + y / 53.0))[..., None] + rng.normal(0, 20, (h, w, c))
    return np.clip(base, 0, 255).astype(np.uint8)


@pytest.mark.parametrize("shape", [(1, 1, 3), (3, 5, 3), (17, 31, 1), (9, 4, 4), (64, 64, 3)])
def test_small_images_decode_to_the_same_pixels_everywhere(tmp_path, shape):
    a = photo(*shape)
    path = tmp_path / "a.png"
    png.write(path, a)
    data = path.read_bytes()
    assert np.array_equal(decoded_by_spec(data), a)
    with Image.open(path) as im:
        back = np.asarray(im)
    assert np.array_equal(back.reshape(a.shape), a)
    flag = cv2.IMREAD_UNCHANGED
    theirs = cv2.imdecode(np.frombuffer(data, np.uint8), flag)
    if shape[2] == 3:
        theirs = theirs[..., ::-1]
    elif shape[2] == 4:
        theirs = theirs[..., [2, 1, 0, 3]]
    assert np.array_equal(theirs.reshape(a.shape), a)


def test_a_large_image_is_deflated_in_bands_that_join_into_one_valid_stream(tmp_path):
    a = photo(1500, 2100)  # 9.4 MB of rows: two bands
    path = tmp_path / "big.png"
    png.write(path, a)
    data = path.read_bytes()
    idat = [body for kind, body in chunks(data) if kind == b"IDAT"]
    assert len(idat) >= 3  # two bands and the Adler-32
    assert np.array_equal(decoded_by_spec(data), a)
    theirs = cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_UNCHANGED)[..., ::-1]
    assert np.array_equal(theirs, a)
    with Image.open(path) as im:
        assert np.array_equal(np.asarray(im), a)


def test_the_adler_of_joined_bytes_is_combined_from_their_parts():
    rng = np.random.default_rng(3)
    for n in (0, 1, 5521, 65521, 200000):
        a, b = rng.bytes(n), rng.bytes(rng.integers(0, 70000))
        assert png._adler_combine(zlib.adler32(a), zlib.adler32(b), len(b)) == zlib.adler32(a + b)


def test_write_image_writes_png_through_it_pixels_unchanged(tmp_path):
    a = photo(40, 70)
    path = images.write_image(tmp_path / "face.png", a)
    assert np.array_equal(images.read_image(path), a)
    assert np.array_equal(decoded_by_spec(path.read_bytes()), a)
    # HDR faces are tone mapped first, then written exactly so.
    hdr = np.random.default_rng(1).gamma(1.0, 2.0, (20, 30, 3)).astype(np.float32)
    path = images.write_image(tmp_path / "hdr.png", hdr, exposure=-1)
    assert np.array_equal(images.read_image(path), images.tone_map(hdr, -1))


def test_bad_arrays_are_refused_in_one_line(tmp_path):
    with pytest.raises(ValueError, match="uint8 grey, RGB or RGBA"):
        png.write(tmp_path / "x.png", np.zeros((4, 4, 2), np.uint8))
    with pytest.raises(ValueError, match="cannot hold"):
        png.write(tmp_path / "x.png", np.zeros((0, 4, 3), np.uint8))
