"""Hostile files made at test time (issue 14): named pipes and devices where a
tour, a face or a plan should be, an alias bomb of a megabyte, header-only
plans in every format Pillow writes, and HDR pixels that are infinite. Each
through the real command line: exit 2 and one line (or a quiet exit 0 for
the valid infinite pixels), quickly, within bounded memory, nothing written."""

import io
import os
import resource
import shutil
import subprocess
import sys
import time
import warnings
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import tour
from tour import images
from tour.validate import validate

ROOT = Path(__file__).resolve().parent.parent
GOOD = ROOT / "tests" / "bad" / "_assets" / "good"
FACES = ("px", "nx", "py", "ny", "pz", "nz")
#: Seconds any hostile input may take, and the address space a run may use.
SECONDS = 20
MEMORY = 3 * 2**30


def _limit_memory():
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY, MEMORY))


def cli(*args, cwd=None) -> subprocess.CompletedProcess:
    """`tour ARGS` without a display, in at most 3 GB; its seconds recorded."""
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    for name in ("DISPLAY", "WAYLAND_DISPLAY"):
        env.pop(name, None)
    start = time.monotonic()
    r = subprocess.run([sys.executable, "-m", "tour", *map(str, args)], cwd=cwd or ROOT, env=env,
                       capture_output=True, text=True, timeout=60, preexec_fn=_limit_memory)
    r.seconds = time.monotonic() - start
    return r


def refused(r, *phrases):
    """Exit 2, one line holding every phrase, no traceback, nothing on stdout."""
    assert r.returncode == 2, r.stderr
    assert r.stdout == "" and "Traceback" not in r.stderr, r.stderr
    assert len(r.stderr.splitlines()) == 1, r.stderr
    for phrase in phrases:
        assert phrase in r.stderr, r.stderr
    # `tour run` imports VTK before it reads the tour: 2 s alone, 15 s when loaded.
    assert r.seconds < (2 if r.args[3] == "run" else 1) * SECONDS


def write_tour(folder: Path, faces: str = f"{GOOD}/{{face}}.png", plan: str | None = None) -> Path:
    floors = (f"floors:\n  g:\n    plan: {plan}\n    extent: [-1, -1, 1, 1]\n" if plan else "")
    path = folder / "tour.yaml"
    path.write_text(f"name: hostile\n{floors}nodes:\n  - id: a\n    position: [0, 0]\n"
                    f"    faces: {faces}\n")
    return path


def face_folder(folder: Path) -> Path:
    folder.mkdir()
    for f in FACES:
        shutil.copy(GOOD / f"{f}.png", folder / f"{f}.png")
    return folder


# --- named pipes and devices: refused from os.stat, never opened --------------------------


@pytest.mark.parametrize("command", ["validate", "info", "run"])
def test_fifo_as_the_tour_file(tmp_path, command):
    os.mkfifo(tmp_path / "tour.yaml")
    refused(cli(command, tmp_path / "tour.yaml"), "named pipe", str(tmp_path / "tour.yaml"))


@pytest.mark.parametrize("command", ["validate", "info", "run"])
def test_fifo_as_a_face(tmp_path, command):
    faces = face_folder(tmp_path / "faces")
    (faces / "py.png").unlink()
    os.mkfifo(faces / "py.png")
    path = write_tour(tmp_path, "faces/{face}.png")
    refused(cli(command, path), "named pipe", "py.png")


def test_fifo_in_a_folder_of_faces_is_named_not_missing(tmp_path):
    faces = face_folder(tmp_path / "faces")
    (faces / "nz.png").unlink()
    os.mkfifo(faces / "nz.png")
    refused(cli("convert", faces, "-o", tmp_path / "out.png"), "named pipe", "nz.png")
    refused(cli("info", write_tour(tmp_path, "faces")), "named pipe", "nz.png")
    assert sorted(os.listdir(tmp_path)) == ["faces", "tour.yaml"]


@pytest.mark.parametrize("command", ["validate", "info", "run"])
def test_fifo_as_the_plan(tmp_path, command):
    os.mkfifo(tmp_path / "plan.png")
    refused(cli(command, write_tour(tmp_path, plan="plan.png")), "named pipe", "plan.png")


@pytest.mark.parametrize("device", ["/dev/zero", "/dev/null", "/dev/urandom"])
def test_device_as_the_tour_file(device):
    refused(cli("validate", device), "character device", device)


def test_device_as_a_face_and_as_the_plan(tmp_path):
    faces = "[" + ", ".join(["/dev/zero"] + [f"{GOOD}/{f}.png" for f in FACES[1:]]) + "]"
    refused(cli("info", write_tour(tmp_path, faces)), "character device", "/dev/zero")
    refused(cli("run", write_tour(tmp_path, plan="/dev/urandom")), "character device")
    faces = face_folder(tmp_path / "faces")
    (faces / "px.png").unlink()
    (faces / "px.png").symlink_to("/dev/zero")
    refused(cli("convert", faces, "-o", tmp_path / "out.png"), "character device")
    assert not (tmp_path / "out.png").exists()


def test_symbolic_link_loops(tmp_path):
    (tmp_path / "tour.yaml").symlink_to(tmp_path / "loop.yaml")
    (tmp_path / "loop.yaml").symlink_to(tmp_path / "tour.yaml")
    refused(cli("validate", tmp_path / "tour.yaml"), "form a loop")
    faces = face_folder(tmp_path / "faces")
    (faces / "pz.png").unlink()
    (faces / "pz.png").symlink_to(faces / "pz.png")
    refused(cli("info", write_tour(tmp_path / "faces", "./{face}.png")), "form a loop", "pz.png")


# --- bounded in time and memory -------------------------------------------------------


def test_a_megabyte_aliasing_one_string_2000_times(tmp_path):
    """17-20 s and 7.8 GB before the text of aliases was counted in bytes."""
    path = tmp_path / "tour.yaml"
    path.write_text(f"name: &s {'x' * 500_000}\nnodes:\n  - id: a\n    position: [0, 0]\n"
                    f"    faces: {GOOD}/{{face}}.png\n    links: [" + ", ".join(["*s"] * 2000) + "]\n")
    assert path.stat().st_size > 500_000
    for command in ("validate", "info"):
        refused(cli(command, path), "16 MB of text", f"{path}:6:")  # the list


def test_jpeg_claiming_16384_squared_costs_nothing(tmp_path):
    """An 840-byte JPEG whose header claims 16384² pixels: 4 GB and 28 s before."""
    b = io.BytesIO()
    Image.fromarray(np.zeros((16, 16, 3), np.uint8)).save(b, "JPEG")
    data = bytearray(b.getvalue())
    sof = data.find(b"\xff\xc0")
    data[sof + 5:sof + 9] = (16384).to_bytes(2, "big") * 2
    (tmp_path / "pano.jpg").write_bytes(data)
    refused(cli("convert", tmp_path / "pano.jpg", "-o", tmp_path / "faces/"), "16384×16384", "too few")
    assert sorted(os.listdir(tmp_path)) == ["pano.jpg"]


# --- plans: decoded as the plan inset will draw them ------------------------------------------


FORMATS = {"PNG": ".png", "JPEG": ".jpg", "BMP": ".bmp", "GIF": ".gif", "TIFF": ".tif",
           "WEBP": ".webp"}


@pytest.mark.parametrize("keep", [0.1, 0.5, 0.9])
@pytest.mark.parametrize("fmt", sorted(FORMATS))
def test_truncated_plans_fail_validate(tmp_path, capfd, fmt, keep):
    """Header-only and cut plans passed validate before (only their header was read)."""
    noise = np.random.default_rng(5).integers(0, 256, (64, 64, 3), np.uint8)
    b = io.BytesIO()
    Image.fromarray(noise).save(b, fmt)
    data = b.getvalue()
    plan = tmp_path / f"plan{FORMATS[fmt]}"
    plan.write_bytes(data[: int(len(data) * keep)])
    problems = validate(write_tour(tmp_path, plan=plan.name))
    assert len(problems) == 1 and "floor g: plan:" in problems[0], problems
    assert capfd.readouterr() == ("", "")


def test_a_good_plan_in_every_format_passes(tmp_path, capfd):
    noise = np.random.default_rng(5).integers(0, 256, (64, 64, 3), np.uint8)
    for fmt, suffix in FORMATS.items():
        Image.fromarray(noise).save(tmp_path / f"plan{suffix}", fmt)
        assert validate(write_tour(tmp_path, plan=f"plan{suffix}")) == [], fmt
    assert capfd.readouterr() == ("", "")


# --- infinite pixels: valid, and quiet -------------------------------------------------------


def test_exr_faces_with_infinite_pixels_convert_quietly(tmp_path):
    faces = tmp_path / "faces"
    faces.mkdir()
    a = np.full((16, 16, 3), 0.5, np.float32)
    a[3, 3], a[4, 4], a[5, 5] = np.inf, -np.inf, np.nan
    for f in FACES:
        images.write_image(faces / f"{f}.exr", a)
    path = write_tour(tmp_path, "faces/{face}.exr")
    for args in (("convert", faces, "-o", tmp_path / "out.png"),
                 ("convert", faces, "-o", tmp_path / "out.cross.jpg", "--exposure", "3000"),
                 ("validate", path), ("info", path)):
        r = cli(*args)
        assert r.returncode == 0 and r.stderr == "", r.stderr
    assert tour.images.read_image(tmp_path / "out.png").shape[2] == 3


def test_tone_map_of_infinite_pixels_warns_nothing():
    a = np.array([[[np.inf, -np.inf, np.nan], [3e38, 1e30, 0.5]]], np.float32)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for exposure in (0.0, 100.0, 2000.0):
            out = images.tone_map(a, exposure)
            assert out.dtype == np.uint8 and out[0, 0, 0] == 255 and out[0, 0, 2] == 0
        assert images.tone_map(a, -2000.0).max() == 0


# --- the plan inset reads plans through the same checks ----------------------------------------


def test_the_plan_inset_draws_a_good_plan_and_falls_back_on_a_bomb(tmp_path):
    from viewer_tours import write_tour as write_viewer_tour

    path = write_viewer_tour(tmp_path, n=16)
    drawn = np.asarray(Image.open(tmp_path / "ground.png").convert("RGB"))
    v = tour.Viewer(tour.load(path), size=(320, 240), offscreen=True)
    try:
        assert np.array_equal(v.scene.plan._plan_image("ground"), drawn)
    finally:
        v.close()
    from make_bad_corpus import bomb_png

    (tmp_path / "ground.png").write_bytes(bomb_png())
    v = tour.Viewer(tour.load(path), size=(320, 240), offscreen=True)
    try:
        assert v.scene.plan._plan_image("ground") is None  # the grid instead
    finally:
        v.close()
