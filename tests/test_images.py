"""Image files: every format both ways, tone mapping, and every bad file."""

import os
import struct
import time
import zlib

import numpy as np
import pytest

from tour import TourError, images


def rgb8(h=16, w=24, seed=0):
    return np.random.default_rng(seed).integers(0, 256, (h, w, 3), dtype=np.uint8)


def hdr(h=16, w=24, seed=0):
    rng = np.random.default_rng(seed)
    return (rng.random((h, w, 3)) * 10 ** rng.uniform(-3, 3, (h, w, 1))).astype(np.float32)


def test_png_round_trip_is_exact(tmp_path):
    a = rgb8()
    images.write_image(tmp_path / "a.png", a)
    b = images.read_image(tmp_path / "a.png")
    assert b.dtype == np.uint8 and np.array_equal(a, b)


def test_jpeg_round_trip_is_close(tmp_path):
    a = np.full((16, 16, 3), (200, 40, 90), np.uint8)
    images.write_image(tmp_path / "a.jpg", a)
    assert np.abs(images.read_image(tmp_path / "a.jpg").astype(int) - a).max() <= 3


@pytest.mark.parametrize("suffix", [".hdr", ".pic"])
def test_radiance_round_trip_keeps_rgbe_precision_and_channel_order(tmp_path, suffix):
    a = hdr()
    a[0, 0] = (4.0, 0.5, 0.0625)  # distinct channels: catches an RGB/BGR swap
    images.write_image(tmp_path / f"a{suffix}", a)
    assert (tmp_path / f"a{suffix}").read_bytes()[:2] == b"#?"
    b = images.read_image(tmp_path / f"a{suffix}")
    assert b.dtype == np.float32
    # RGBE keeps 8 mantissa bits per channel against the largest of the three.
    assert np.all(np.abs(b - a) <= a.max(axis=-1, keepdims=True) / 128)
    assert np.allclose(b[0, 0], (4.0, 0.5, 0.0625), rtol=1 / 128)


def test_exr_round_trip_is_exact(tmp_path):
    a = hdr()
    images.write_image(tmp_path / "a.exr", a)
    b = images.read_image(tmp_path / "a.exr")
    assert b.dtype == np.float32 and np.array_equal(a, b)


def test_hdr_to_8_bits_is_tone_mapped_and_exposure_brightens(tmp_path):
    a = hdr()
    images.write_image(tmp_path / "dark.png", a)
    images.write_image(tmp_path / "bright.png", a, exposure=2)
    dark, bright = (images.read_image(tmp_path / n).astype(int) for n in ("dark.png", "bright.png"))
    assert (bright >= dark).all() and (bright > dark).any()


def test_tone_map_is_monotone_from_black_toward_white():
    x = np.geomspace(1e-4, 1e4, 2000, dtype=np.float32)
    y = images.tone_map(np.repeat(x[:, None], 3, 1)[None])[0, :, 0].astype(int)
    assert (np.diff(y) >= 0).all()
    assert images.tone_map(np.zeros((1, 1, 3), np.float32)).max() == 0
    assert y[-1] == 255 and y[0] <= 1


#: Narkowicz's ACES fit f(x) = x(2.51x + 0.03) / (x(2.43x + 0.59) + 0.14)
#: ("ACES Filmic Tone Mapping Curve", 2015) at a few linear values, worked out
#: by hand, then the sRGB transfer function and 8 bits: x -> (f(x), 8-bit).
#: (Reinhard's x / (1 + x) gives 25, 62, 109, 156, 188, 213, 242.)
ACES_REFERENCE = [(0.01, 0.0038, 12), (0.05, 0.0443, 59), (0.18, 0.2669, 141),
                  (0.5, 0.6163, 206), (1.0, 0.8038, 232), (2.0, 0.9149, 245), (8.0, 1.0031, 255)]


@pytest.mark.parametrize("x,curve,byte", ACES_REFERENCE)
def test_tone_map_is_narkowiczs_aces_fit_then_srgb(x, curve, byte):
    c = min(curve, 1.0)  # the table is consistent: sRGB of the curve is the byte
    assert round(255 * (12.92 * c if c <= 0.0031308 else 1.055 * c ** (1 / 2.4) - 0.055)) == byte
    got = images.tone_map(np.full((1, 1, 3), x, np.float32))
    assert got.dtype == np.uint8 and (got == byte).all(), (x, got[0, 0])
    # The same value one stop darker with exposure +1.
    assert (images.tone_map(np.full((1, 1, 3), x / 2, np.float32), exposure=1) == byte).all()


def test_8_bit_to_hdr_decodes_srgb(tmp_path):
    a = np.full((4, 4, 3), 188, np.uint8)  # sRGB 188 is about 0.5 linear
    images.write_image(tmp_path / "a.exr", a)
    assert np.allclose(images.read_image(tmp_path / "a.exr"), 0.5, atol=0.01)


def png_header_only(path, width, height):
    """A tiny PNG whose IHDR claims width×height (a decompression bomb)."""
    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data
                + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    idat = zlib.compress(b"\0" * 1024)
    path.write_bytes(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", idat)
                     + chunk(b"IEND", b""))


def test_a_decompression_bomb_is_refused_quickly(tmp_path):
    bomb = tmp_path / "bomb.png"
    png_header_only(bomb, 100_000, 100_000)
    assert bomb.stat().st_size < 200
    start = time.perf_counter()
    with pytest.raises(TourError) as e:
        images.read_image(bomb)
    assert time.perf_counter() - start < 1.0
    assert "bomb" in str(e.value) and str(bomb) in str(e.value)


def test_a_radiance_bomb_is_refused_from_its_header(tmp_path):
    bomb = tmp_path / "bomb.hdr"
    bomb.write_bytes(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 100000 +X 100000\n" + b"\0" * 64)
    with pytest.raises(TourError, match="decompression bomb"):
        images.read_image(bomb)


@pytest.mark.parametrize("name,data", [
    ("noise.png", os.urandom(300)),
    ("noise.jpg", b"\xff\xd8\xff" + os.urandom(300)),
    ("empty.png", b""),
    ("noise.hdr", b"#?RADIANCE\n\n-Y 4 +X 4\n" + b"\x02"),
    ("nohead.hdr", b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n"),
    ("noise.exr", b"v/1\x01" + os.urandom(100)),
    ("text.pic", b"hello"),
])
def test_corrupt_files_are_one_clear_error(tmp_path, name, data):
    p = tmp_path / name
    p.write_bytes(data)
    with pytest.raises(TourError) as e:
        images.read_image(p)
    assert str(p) in str(e.value) and "\n" not in str(e.value)


def test_a_truncated_png_is_refused(tmp_path):
    images.write_image(tmp_path / "a.png", rgb8(64, 64))
    data = (tmp_path / "a.png").read_bytes()
    (tmp_path / "cut.png").write_bytes(data[: len(data) // 2])
    with pytest.raises(TourError, match="cut.png"):
        images.read_image(tmp_path / "cut.png")


def test_a_folder_where_a_file_should_be(tmp_path):
    (tmp_path / "face.png").mkdir()
    with pytest.raises(TourError, match="is a folder"):
        images.read_image(tmp_path / "face.png")


def test_a_missing_file(tmp_path):
    with pytest.raises(TourError, match="no such image file"):
        images.read_image(tmp_path / "gone.png")


def test_a_failed_write_leaves_nothing(tmp_path, monkeypatch):
    def fail(src, dst):
        raise OSError(28, "No space left on device")
    monkeypatch.setattr(images.os, "replace", fail)
    with pytest.raises(TourError, match="No space left"):
        images.write_image(tmp_path / "a.png", rgb8())
    assert list(tmp_path.iterdir()) == []


def test_an_unknown_suffix_is_refused_before_writing(tmp_path):
    with pytest.raises(TourError, match=".gif"):
        images.write_image(tmp_path / "a.gif", rgb8())
    assert list(tmp_path.iterdir()) == []


def test_image_size_reads_only_the_header(tmp_path):
    images.write_image(tmp_path / "a.hdr", hdr(8, 20))
    images.write_image(tmp_path / "a.exr", hdr(8, 20))
    images.write_image(tmp_path / "a.png", rgb8(8, 20))
    for n in ("a.hdr", "a.exr", "a.png"):
        assert images.image_size(tmp_path / n) == (20, 8)


def test_a_radiance_header_with_a_long_command_line_reads_like_a_short_one(tmp_path):
    # rpict writes its whole command line into the header; OpenCV's reader
    # reads lines in 128-byte pieces and loses its place on some lengths
    # (127 characters fails, 128 does not), so try every length up to 400.
    pixels = (np.random.default_rng(5).random((8, 16, 3)) * 50).astype(np.float32)
    short = images.write_image(tmp_path / "short.hdr", pixels)
    data = short.read_bytes()
    end = data.find(b"\n\n")
    expected = images.read_image(short)
    for n in range(100, 400):
        command = (b"rpict -vta -vh 90 -vv 90 " + b"-ab 2 -ad 512 " * 30)[:n]
        long = tmp_path / f"long{n}.hdr"
        long.write_bytes(data[:end] + b"\n" + command + b"\nEXPOSURE=1.0" + data[end:])
        assert np.array_equal(images.read_image(long), expected), n


def _read_in_child(path, env_extra):
    """Write ``path`` (.hdr, .pic or .rgbe) and read it back in a child process."""
    import subprocess
    import sys

    code = ("import sys, numpy as np; from tour import images; "
            "p = images.write_image(sys.argv[1], np.full((8, 12, 3), 0.5, np.float32)); "
            "a = images.read_image(p); print(a.shape, a.dtype)")
    return subprocess.run([sys.executable, "-c", code, str(path)], capture_output=True,
                          text=True, env={**os.environ, **env_extra})


@pytest.mark.parametrize("name", ["sky.hdr", "sky.pic", "sky.rgbe"])
def test_radiance_files_are_written_and_read_without_a_temporary_file_of_opencvs(tmp_path, name):
    # cv2.imencode's and cv2.imdecode's RGBE code goes through a file in
    # OpenCV's temporary folder (written outside the output the user named);
    # a folder that does not exist makes that fail. cv2.imwrite and imread
    # work on the file itself.
    r = _read_in_child(tmp_path / name, {"OPENCV_TEMP_PATH": str(tmp_path / "missing")})
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "(8, 12, 3) float32"
    assert not (tmp_path / "missing").exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == [name]
