"""`tour bake` against a faulty machine: a full disk (a 256 KB tmpfs, and one
that fills mid-bake), a read-only output, an output under a file and a
read-only place for the tour file each give one line and exit 2, before the
work where that can be known, with no partial file; fixing the fault and
running again gives the bytes of a clean bake. And a bake stopped between
writing a face and recording it neither loses nor repeats that face.

The file systems are real tmpfs mounts (the tests run as root, as CI does)."""

import json
import os
import subprocess
from contextlib import contextmanager
from pathlib import Path

import pytest

from cli_runs import one_line, tour_cli
from scene_models import walls_model
from tour import depth
from tour.atomic import is_temporary

GRID, SIZE = "1.0", "16"


@pytest.fixture(scope="module")
def walls(tmp_path_factory):
    return walls_model(tmp_path_factory.mktemp("scene") / "walls.obj")


@pytest.fixture(scope="module")
def clean(walls, tmp_path_factory):
    """A bake of the walls model on a healthy disk, to compare with."""
    out = tmp_path_factory.mktemp("clean") / "out"
    assert bake_cli(walls, out).returncode == 0
    return out


@contextmanager
def tmpfs(folder: Path, size: str, read_only: bool = False):
    folder.mkdir(parents=True, exist_ok=True)
    options = f"size={size}" + (",ro" if read_only else "")
    subprocess.run(["mount", "-t", "tmpfs", "-o", options, "tmpfs", str(folder)], check=True)
    try:
        yield folder
    finally:
        subprocess.run(["umount", "-l", str(folder)], check=True)


def remount(folder: Path, options: str) -> None:
    subprocess.run(["mount", "-o", f"remount,{options}", str(folder)], check=True)


def bake_cli(walls, out, *more):
    return tour_cli("bake", walls, "-o", out, "--grid", GRID, "--size", SIZE,
                    "--workers", "1", *more)


def files(out: Path, skip=("bake.log",)) -> dict:
    return {p.relative_to(out).as_posix(): p.read_bytes()
            for p in sorted(out.rglob("*")) if p.is_file() and p.name not in skip}


def assert_no_partial_files(out: Path) -> None:
    """No temporaries; every face is a whole JPEG; the log holds whole lines."""
    assert not [p for p in out.rglob("*") if is_temporary(p.name)]
    for face in out.rglob("*.jpg"):
        data = face.read_bytes()
        assert data[:2] == b"\xff\xd8" and data[-2:] == b"\xff\xd9", face
    for face in out.rglob("*.depth.exr"):
        assert depth.read_face(face).ndim == 2, face
    log = out / "bake.log"
    assert not log.exists() or log.read_bytes().endswith(b"\n") or not log.read_bytes()


def test_a_bake_into_a_256k_tmpfs_is_refused_before_work_then_finishes(walls, clean, tmp_path):
    with tmpfs(tmp_path / "disk", "256k") as disk:
        out = disk / "out"
        line = one_line(bake_cli(walls, out))
        assert "free on its disk" in line and "needs at least" in line
        assert list(out.iterdir()) == []  # no plan, no manifest, no face
        remount(disk, "size=4m")
        assert bake_cli(walls, out).returncode == 0
        assert files(out) == files(clean)


def test_a_disk_that_fills_mid_bake_gives_one_line_and_no_partial_file(walls, clean, tmp_path):
    faces = len(list(clean.rglob("*.jpg")))
    with tmpfs(tmp_path / "disk", "4m") as disk:
        ballast = disk / "ballast"
        free = os.statvfs(disk).f_bavail * os.statvfs(disk).f_frsize
        # Room for the faces and their depth (one 4 KB page each: the check
        # before work passes) and not for the plan, manifest and log as well.
        pages = faces + len(list(clean.rglob("*.depth.exr")))
        ballast.write_bytes(b"\0" * (free - pages * 4096 - 16 * 1024))
        out = disk / "out"
        line = one_line(bake_cli(walls, out))
        assert "could not write (No space left on device)" in line and "run the bake again" in line
        assert_no_partial_files(out)
        done = len(list(out.rglob("*.jpg")))
        assert 0 < done, "the disk filled before any face: the test proves nothing"
        ballast.unlink()
        assert bake_cli(walls, out).returncode == 0
        assert files(out) == files(clean)
        rendered = [line.split()[1:3] for line in (out / "bake.log").read_text().splitlines()]
        assert len(rendered) == faces  # nothing rendered twice


def test_a_read_only_output_is_refused_before_work_then_finishes(walls, clean, tmp_path):
    with tmpfs(tmp_path / "disk", "4m", read_only=True) as disk:
        line = one_line(bake_cli(walls, disk))
        assert "read-only" in line and str(disk) in line
        one_line(bake_cli(walls, disk / "sub"))
        remount(disk, "rw")
        assert list(disk.iterdir()) == []
        assert bake_cli(walls, disk).returncode == 0
        assert files(disk) == files(clean)


def test_an_output_under_a_file_is_refused_then_finishes(walls, clean, tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("mine")
    line = one_line(bake_cli(walls, blocker / "out"))
    assert "is a file, not a folder" in line and blocker.read_text() == "mine"
    blocker.unlink()
    blocker.mkdir()
    assert bake_cli(walls, blocker / "out").returncode == 0
    assert files(blocker / "out") == files(clean)


def test_a_read_only_tour_file_place_is_refused_before_work(walls, clean, tmp_path):
    out = tmp_path / "out"
    with tmpfs(tmp_path / "tours", "1m", read_only=True) as place:
        line = one_line(bake_cli(walls, out, "--tour-file", place / "walls.yaml"))
        assert "read-only" in line and "tour file" in line
        assert not out.exists() or list(out.rglob("*")) == []
        remount(place, "rw")
        assert bake_cli(walls, out, "--tour-file", place / "walls.yaml").returncode == 0
        assert files(out) == {k: v for k, v in files(clean).items() if k != "tour.yaml"}
        assert (place / "walls.yaml").exists()


def test_a_face_written_and_logged_but_not_recorded_is_adopted_not_rendered_again(walls, tmp_path):
    """A bake killed after a face's log line and before the manifest noted it."""
    out = tmp_path / "out"
    assert bake_cli(walls, out).returncode == 0
    manifest = (out / "manifest.json").read_text()
    log = (out / "bake.log").read_text()
    entries = json.loads(manifest)
    del entries["faces"][sorted(entries["faces"])[0]]
    (out / "manifest.json").write_text(json.dumps(entries))
    assert bake_cli(walls, out).returncode == 0
    assert (out / "bake.log").read_text() == log  # nothing rendered
    assert json.loads((out / "manifest.json").read_text()) == json.loads(manifest)


def test_a_face_renamed_into_place_but_not_logged_is_rendered_once_more(walls, tmp_path):
    """Killed after the rename and before the log line: the face is rendered
    again (its settings are unknown), and logged once."""
    out = tmp_path / "out"
    assert bake_cli(walls, out).returncode == 0
    lines = (out / "bake.log").read_text().splitlines(True)
    node, face = lines[-1].split()[1:3]
    (out / "bake.log").write_text("".join(lines[:-1]) + lines[-1][:30])  # and cut short
    entries = json.loads((out / "manifest.json").read_text())
    del entries["faces"][f"{node}/{face}"]
    (out / "manifest.json").write_text(json.dumps(entries))
    assert bake_cli(walls, out).returncode == 0
    again = (out / "bake.log").read_text().splitlines()
    assert len(again) == len(lines) + 1 and again[-1].split()[1:3] == [node, face]
