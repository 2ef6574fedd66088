"""`tour convert` from Python and through the command line."""

import os
import subprocess
import sys

import numpy as np
import pytest

from tour import CubeMap, images
from tour import geometry as g
from tour.convert import convert
from tour.faceio import load_cube, save_cube


def random_cube(n=8, seed=0):
    rng = np.random.default_rng(seed)
    return CubeMap({f: rng.integers(1, 256, (n, n, 3), dtype=np.uint8) for f in g.FACES})


def run(*args, cwd):
    return subprocess.run([sys.executable, "-m", "tour", "convert", *map(str, args)],
                          cwd=cwd, capture_output=True, text=True, timeout=120)


def listing(folder):
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*"))


def test_cross_to_folder_to_quarters_is_lossless(tmp_path):
    cube = random_cube()
    save_cube(cube, tmp_path / "in.cross.png")
    convert([str(tmp_path / "in.cross.png")], str(tmp_path / "faces"))
    convert([str(tmp_path / "faces")], str(tmp_path / "out.quarters.png"))
    back = load_cube(tmp_path / "out.quarters.png")
    assert all(np.array_equal(back.faces[f], cube.faces[f]) for f in g.FACES)


def test_naming_and_convention_on_the_way_out(tmp_path):
    cube = random_cube()
    save_cube(cube, tmp_path / "in")
    convert([str(tmp_path / "in")], str(tmp_path / "sky"), to_naming="ft",
            to_convention="irrlicht")
    assert sorted(p.name for p in (tmp_path / "sky").iterdir()) == \
        sorted(f"{n}.png" for n in ("ft", "bk", "lf", "rt", "up", "dn"))
    back = load_cube(tmp_path / "sky")  # ft names imply Irrlicht's orientation
    assert all(np.array_equal(back.faces[f], cube.faces[f]) for f in g.FACES)


def test_cli_equirect_to_faces_with_size(tmp_path):
    pano = np.random.default_rng(0).integers(0, 256, (64, 128, 3), dtype=np.uint8)
    images.write_image(tmp_path / "pano.jpg", pano)
    r = run("pano.jpg", "-o", "faces/", "--size", "24", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert r.stdout == "" and r.stderr == ""
    assert load_cube(tmp_path / "faces").size == 24


def test_cli_six_files_to_an_hdr_cross(tmp_path):
    save_cube(random_cube(), tmp_path / "in")
    files = [f"in/{f}.png" for f in g.FACES]
    r = run(*files, "-o", "out.hdr", "--to", "cross", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert images.image_size(tmp_path / "out.hdr") == (32, 24)


BAD = [
    (["missing.png", "-o", "out.png"], "missing.png"),
    (["folder", "-o", "out.png"], "no image files"),
    (["odd.png", "-o", "out/"], "odd.png"),
    (["bomb.png", "-o", "out/"], "bomb"),
    (["corrupt.jpg", "-o", "out/"], "corrupt.jpg"),
    (["good.cross.png", "-o", "out.gif"], ".gif"),
    (["good.cross.png", "-o", "out/", "--from", "round"], "unknown layout"),
    (["good.cross.png", "-o", "out/", "--from", "quarters"], "4N×2N"),
    (["good.cross.png", "-o", "out/", "--to", "cross"], "one image"),
    (["good.cross.png", "-o", "out/", "--to-convention", "blender"], "unknown convention"),
    (["good.cross.png", "-o", "out/", "--to-naming", "abc"], "unknown naming"),
    (["good.cross.png", "-o", "out/", "--size", "0"], "positive"),
    (["good.cross.png", "good.cross.png", "-o", "out/"], "not 2"),
    (["good.cross.png", "-o", "nodir/out.png"], "does not exist"),
]


@pytest.mark.parametrize("args,message", BAD, ids=[b[1] for b in BAD])
def test_cli_bad_input_is_one_line_exit_2_and_writes_nothing(tmp_path, args, message):
    from test_images import png_header_only

    save_cube(random_cube(), tmp_path / "good.cross.png")
    (tmp_path / "folder").mkdir()
    images.write_image(tmp_path / "odd.png", np.zeros((30, 50, 3), np.uint8))
    png_header_only(tmp_path / "bomb.png", 100_000, 100_000)
    (tmp_path / "corrupt.jpg").write_bytes(b"\xff\xd8\xff\xe0 not really a jpeg")
    before = listing(tmp_path)
    r = run(*args, cwd=tmp_path)
    assert r.returncode == 2, r.stderr
    assert "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert message in r.stderr
    assert listing(tmp_path) == before


def test_written_files_get_the_usual_mode_not_private_0600(tmp_path):
    """A rename keeps a temporary file's 0600; outputs must be readable as a
    plain open() would make them (0666 less the umask)."""
    mask = os.umask(0o022)
    try:
        cube = CubeMap.from_equirect(np.zeros((32, 64, 3), np.uint8), 16)
        save_cube(cube, tmp_path / "{face}.png")
        save_cube(cube, tmp_path / "c.cross.jpg")
        save_cube(cube.resized(16), tmp_path / "c.hdr")
        for p in [tmp_path / "px.png", tmp_path / "c.cross.jpg", tmp_path / "c.hdr"]:
            assert p.stat().st_mode & 0o777 == 0o644, p
    finally:
        os.umask(mask)
