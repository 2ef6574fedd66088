"""`tour snapshot` for the whole-node projections, through the command line."""

import subprocess
import sys

import numpy as np

from tours import make_tour, room_cube, TINTS
from tour.images import read_image


def run(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "tour", *map(str, args)], cwd=cwd,
                          capture_output=True, text=True, timeout=120)


def test_equirect_snapshot_is_the_node_panorama(tmp_path):
    path = make_tour(tmp_path, count=2)
    out = tmp_path / "pano.png"
    r = run("snapshot", path, "--node", "n1", "--projection", "equirect",
            "--size", "256x128", "-o", out)
    assert r.returncode == 0, r.stderr
    assert r.stderr == "" and r.stdout == ""
    image = read_image(out)
    assert image.shape == (128, 256, 3)
    expected = room_cube(64, TINTS[1]).to_equirect(256)
    assert np.abs(image.astype(int) - expected).max() <= 1


def test_all_writes_one_dome_master_per_node(tmp_path):
    path = make_tour(tmp_path, count=3)
    r = run("snapshot", path, "--all", "--projection", "fisheye", "--size", "129x129",
            "-o", tmp_path / "domes")
    assert r.returncode == 0, r.stderr
    names = sorted(p.name for p in (tmp_path / "domes").iterdir())
    assert names == ["n0.png", "n1.png", "n2.png"]
    dome = read_image(tmp_path / "domes" / "n2.png")
    assert dome.shape == (129, 129, 3) and (dome[0, 0] == 0).all()
    zenith = room_cube(64, TINTS[2]).sample(np.array([[[0.0, 0.0, 1.0]]]))[0, 0]
    assert np.abs(dome[64, 64].astype(int) - zenith).max() <= 2


def test_cross_snapshot_has_the_cross_shape(tmp_path):
    path = make_tour(tmp_path, count=1)
    r = run("snapshot", path, "--projection", "cross", "--size", "256x192", "-o",
            tmp_path / "cross.png")
    assert r.returncode == 0, r.stderr
    assert read_image(tmp_path / "cross.png").shape == (192, 256, 3)


def test_unknown_node_is_one_line_and_writes_nothing(tmp_path):
    path = make_tour(tmp_path, count=1)
    before = sorted(p.name for p in tmp_path.rglob("*"))
    r = run("snapshot", path, "--node", "nope", "--projection", "equirect", "-o",
            tmp_path / "x.png")
    assert r.returncode == 2
    assert len(r.stderr.strip().splitlines()) == 1 and "nope" in r.stderr
    assert "Traceback" not in r.stderr
    assert sorted(p.name for p in tmp_path.rglob("*")) == before


def test_all_rectilinear_shares_one_scene_and_equals_single_snapshots(tmp_path):
    import tour

    path = make_tour(tmp_path, count=3)
    r = run("snapshot", path, "--all", "--size", "96x64", "--yaw", "20", "-o", tmp_path / "views")
    assert r.returncode == 0, r.stderr
    for node in ("n0", "n1", "n2"):
        alone = tour.snapshot(str(path), node=node, yaw=20, size=(96, 64))
        assert np.array_equal(read_image(tmp_path / "views" / f"{node}.png"), alone), node


def test_a_bad_output_suffix_is_refused_before_rendering(tmp_path):
    path = make_tour(tmp_path, count=1)
    r = run("snapshot", path, "-o", tmp_path / "view.bmp")
    assert r.returncode == 2 and ".bmp" in r.stderr and "Traceback" not in r.stderr
    assert not (tmp_path / "view.bmp").exists()
