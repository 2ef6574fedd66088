"""Depth in the bake: six depth faces per node beside the colour faces (vtk
and radiance; none for povray, which the bake says), at a quarter of the
face size or --depth-size, through the same manifest and resume as the
faces, named by the tour file's ``depth`` key, and known to validate and info."""

import subprocess
import sys

import numpy as np
import pytest

from test_depth_exact import EYES, TOLERANCE, expected, sphere_obj, sphere_rad
from tour import depth, tourfile
from tour.atomic import is_temporary
from tour.bake import bake
from tour.errors import TourError
from tour.geometry import FACES
from tour.info import info
from tour.renderers.base import open_renderer
from tour.validate import validate


def tour_at(path, eyes=EYES[:2]):
    links = lambda k: f"    links: [n{(k + 1) % len(eyes)}]\n" if len(eyes) > 1 else ""
    nodes = "".join(f"  - id: n{k}\n    position: [{x}, {y}, {z}]\n{links(k)}"
                    for k, (x, y, z) in enumerate(eyes))
    path.write_text(f"name: t\nstart: n0\nnodes:\n{nodes}")
    return path


def log_lines(out):
    return (out / "bake.log").read_text().count("\n")


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    return sphere_obj(tmp_path_factory.mktemp("scene") / "room.obj")


def test_a_bake_writes_exact_depth_beside_the_faces_and_names_it(tmp_path, scene):
    out = tmp_path / "out"
    written = bake(scene, out, tour=tour_at(tmp_path / "t.yaml"), size=32, workers=1,
                   progress=False)
    t = tourfile.load(written)
    for k, eye in enumerate(EYES[:2]):
        node = t.nodes[f"n{k}"]
        assert node.depth == out / "nodes" / f"n{k}" / "{face}.depth.exr"
        cube = node.load_depth()
        assert cube.size == 8   # a quarter of the face size
        direct = open_renderer(scene)
        for face in FACES:      # packed to 24-bit floats: 1.5e-5 at most
            np.testing.assert_allclose(cube.faces[face], direct.face_depth(eye, face, 8),
                                       rtol=2 ** -16, atol=0)
        direct.close()
        for face in FACES:
            want, clean = expected(eye, face, 8)
            got = cube.faces[face]
            assert np.isinf(got[clean & np.isinf(want)]).all()
            hit = clean & np.isfinite(want)
            assert (np.abs(got[hit] / want[hit] - 1) <= TOLERANCE).all(), face
    assert not [p for p in out.rglob("*") if is_temporary(p.name)]
    # (the plain walls' colour seams are validate's business, not depth's)
    assert not [p for p in validate(written) if "depth:" in p or "depth face" in p]
    lines = info(written).splitlines()
    node = [l for l in lines if l.startswith("node n0 ")][0].split()
    assert node[node.index("face_size=32") + 1] == "depth_size=8"


def test_depth_resumes_like_the_faces(tmp_path, scene):
    out, tour = tmp_path / "out", tour_at(tmp_path / "t.yaml", EYES[:1])
    bake(scene, out, tour=tour, size=16, workers=1, progress=False)
    assert log_lines(out) == 6
    bake(scene, out, tour=tour, size=16, workers=1, progress=False)
    assert log_lines(out) == 6                      # nothing to do
    (out / "nodes" / "n0" / "py.depth.exr").unlink()
    bake(scene, out, tour=tour, size=16, workers=1, progress=False)
    assert log_lines(out) == 7                      # that face alone, again
    assert (out / "nodes" / "n0" / "py.depth.exr").is_file()
    bake(scene, out, tour=tour, size=16, workers=1, progress=False, depth_size=6)
    assert log_lines(out) == 13                     # another depth size: all again
    assert depth.load(out / "nodes" / "n0").size == 6


def test_no_depth_removes_the_depth_it_had_baked_and_the_key(tmp_path, scene):
    out, tour = tmp_path / "out", tour_at(tmp_path / "t.yaml", EYES[:1])
    bake(scene, out, tour=tour, size=16, workers=1, progress=False)
    mine = out / "nodes" / "n0" / "mine.depth.exr"
    mine.write_bytes(b"the user's")
    written = bake(scene, out, tour=tour, size=16, workers=1, progress=False, depth=False)
    assert sorted(p.name for p in (out / "nodes" / "n0").iterdir()) == sorted(
        [f"{f}.jpg" for f in FACES] + ["mine.depth.exr"])
    assert tourfile.load(written).nodes["n0"].depth is None
    assert "depth" not in written.read_text()


def test_a_killed_bakes_depth_temporary_is_removed(tmp_path, scene):
    out, tour = tmp_path / "out", tour_at(tmp_path / "t.yaml", EYES[:1])
    bake(scene, out, tour=tour, size=16, workers=1, progress=False)
    left = out / "nodes" / "n0" / ".px.depth.exr.k3x9q2ab.tour-tmp.exr"
    left.write_bytes(b"half")
    bake(scene, out, tour=tour, size=16, workers=1, progress=False)
    assert not left.exists()


def test_radiance_bakes_depth_with_rpict(tmp_path):
    scene = sphere_rad(tmp_path / "room.rad")
    written = bake(scene, tmp_path / "out", tour=tour_at(tmp_path / "t.yaml", EYES[1:2]),
                   size=16, workers=1, progress=False, depth_size=12,
                   options=["-ab", "0"])
    cube = tourfile.load(written).nodes["n0"].load_depth()
    assert cube.size == 12
    for face in FACES:
        want, clean = expected(EYES[1], face, 12)
        hit = clean & np.isfinite(want)
        assert (np.abs(cube.faces[face][hit] / want[hit] - 1) <= TOLERANCE).all(), face
        assert np.isinf(cube.faces[face][clean & np.isinf(want)]).all()


def test_povray_has_no_depth_and_the_bake_says_so(tmp_path):
    pov = tmp_path / "s.pov"
    pov.write_text("background { rgb <0.5, 0.6, 0.7> }\nlight_source { <0, 0, 5> rgb 1 }\n"
                   "plane { z, 0 pigment { rgb 0.8 } }\n")
    run = subprocess.run([sys.executable, "-m", "tour", "bake", str(pov), "-o",
                          str(tmp_path / "out"), "--tour", str(tour_at(tmp_path / "t.yaml",
                                                                        EYES[:1])),
                          "--size", "8", "--workers", "1"], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert run.stderr.count("\n") == 1 and "povray renderer has no depth output" in run.stderr
    assert not list((tmp_path / "out").rglob("*.depth.exr"))
    assert tourfile.load(tmp_path / "out" / "tour.yaml").nodes["n0"].depth is None
    quiet = subprocess.run([sys.executable, "-m", "tour", "bake", str(pov), "-o",
                            str(tmp_path / "out"), "--tour", str(tmp_path / "t.yaml"),
                            "--size", "8", "--workers", "1", "--no-depth"],
                           capture_output=True, text=True)
    assert quiet.returncode == 0 and quiet.stderr == ""


def test_a_depth_size_below_one_is_one_line(tmp_path, scene):
    run = subprocess.run([sys.executable, "-m", "tour", "bake", str(scene), "-o",
                          str(tmp_path / "out"), "--tour", str(tour_at(tmp_path / "t.yaml")),
                          "--depth-size", "0"], capture_output=True, text=True)
    assert run.returncode == 2 and run.stderr.count("\n") == 1
    assert "--depth-size must be a positive face size in pixels, not 0" in run.stderr
    assert not (tmp_path / "out").exists()


def test_validate_names_each_depth_problem(tmp_path, scene):
    out = tmp_path / "out"
    written = bake(scene, out, tour=tour_at(tmp_path / "t.yaml", EYES[:2] + EYES[:2]),
                   size=16, workers=1, progress=False)
    bad = depth.read_face(out / "nodes" / "n0" / "px.depth.exr")
    bad[1, 2], bad[3, 0] = np.nan, -1.0
    depth.write_face(out / "nodes" / "n0" / "px.depth.exr", bad)
    (out / "nodes" / "n1" / "nz.depth.exr").unlink()
    (out / "nodes" / "n2" / "py.depth.exr").write_bytes(b"not an EXR")
    depth.write_face(out / "nodes" / "n3" / "pz.depth.exr", np.ones((3, 3)))
    problems = [p for p in validate(written) if "depth:" in p or "depth face" in p]
    assert len(problems) == 4, problems
    assert "node n0: depth face px has 2 pixels that are not a distance" in problems[0]
    assert "the first nan at row 1, column 2" in problems[0]
    assert "node n1: depth: nodes/n1/nz.depth.exr: no such depth file" in problems[1]
    assert "node n2: depth: nodes/n2/py.depth.exr: not a readable image" in problems[2]
    assert "node n3: depth: face pz is (3, 3)" in problems[3]
    (out / "nodes" / "n1" / "px.depth.exr").unlink()   # info reads the first face's header
    with pytest.raises(TourError, match="node n1: depth: .*px.depth.exr: no such depth file"):
        info(written)


def test_a_full_disk_while_writing_depth_is_an_os_error_and_leaves_nothing(tmp_path):
    """OpenEXR reports a full disk as RuntimeError: store_face makes it the
    OSError (ENOSPC) that the bake turns into its one line for a full disk;
    write_face makes it a TourError."""
    import errno

    from test_bake_faults import tmpfs

    big = np.random.default_rng(1).uniform(1, 9, (256, 256)).astype(np.float32)
    with tmpfs(tmp_path / "disk", "64k") as disk:
        (disk / "ballast").write_bytes(b"\0" * (60 * 1024))
        with pytest.raises(OSError) as caught:
            depth.store_face(disk / "px.depth.exr", big)
        assert caught.value.errno == errno.ENOSPC
        with pytest.raises(TourError, match=r"px.depth.exr: could not write \(No space left"):
            depth.write_face(disk / "px.depth.exr", big)
        assert sorted(p.name for p in disk.iterdir()) == ["ballast"]
