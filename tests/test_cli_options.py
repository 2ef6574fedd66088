"""Options of `tour bake` and `tour convert` typed as a user types them, each
checked by what it changes in the output (snapshot and movie options are
tested in test_export_snapshot.py and test_export_movie.py)."""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from scene_models import walls_model
from test_bake_run import face_bytes, rendered
from tours import direction_room
from tour import conventions
from tour import geometry as g
from tour.images import read_image, write_image

ROOT = Path(__file__).resolve().parents[1]
ONE_NODE = "name: t\nnodes:\n  - id: a\n    position: [1, 1]\n    faces: a/\n"


def tour_cli(*args, timeout=300):
    return subprocess.run([sys.executable, "-m", "tour", *map(str, args)], capture_output=True,
                          text=True, timeout=timeout, env={**os.environ, "PYTHONPATH": str(ROOT)})


@pytest.fixture(scope="module")
def walls(tmp_path_factory):
    return walls_model(tmp_path_factory.mktemp("scene") / "walls.obj")


def test_bake_force_renders_every_face_again(walls, tmp_path):
    plan = tmp_path / "t.yaml"
    plan.write_text(ONE_NODE)
    out = tmp_path / "o"
    args = (walls, "-o", out, "--tour", plan, "--size", "8", "--workers", "1")
    for extra, renders in (((), 6), ((), 6), (("--force",), 12)):
        r = tour_cli("bake", *args, *extra)
        assert r.returncode == 0, r.stderr
        assert len(rendered(out)) == renders, (extra, rendered(out))
    assert sorted(rendered(out)[6:]) == sorted(("a", f) for f in g.FACES)


@pytest.mark.slow
def test_bake_scheduler_sends_the_work_to_that_dask_cluster(walls, tmp_path):
    import distributed

    plan = tmp_path / "t.yaml"
    plan.write_text(ONE_NODE.replace("faces: a/\n", "faces: a/\n    links: [b]\n")
                    + "  - id: b\n    position: [2.5, 1]\n    faces: b/\n")
    local, remote = tmp_path / "local", tmp_path / "remote"
    r = tour_cli("bake", walls, "-o", local, "--tour", plan, "--size", "16", "--workers", "1")
    assert r.returncode == 0, r.stderr
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        assert "render_node" not in cluster.scheduler.task_prefixes
        r = tour_cli("bake", walls, "-o", remote, "--tour", plan, "--size", "16",
                     "--scheduler", cluster.scheduler_address)
        assert r.returncode == 0, r.stderr
        # The cluster ran the two node jobs, and they made the local pool's faces.
        assert "render_node" in cluster.scheduler.task_prefixes
    assert face_bytes(remote) and face_bytes(remote) == face_bytes(local)
    assert sorted(rendered(remote)) == sorted((n, f) for n in "ab" for f in g.FACES)


def test_convert_convention_turns_the_faces_into_ours(tmp_path):
    ours = direction_room(16)
    theirs = conventions.get("threejs").from_ours(ours.faces)
    src = tmp_path / "three"
    src.mkdir()
    for key, image in theirs.items():  # three.js names its faces px … nz too
        write_image(src / f"{key}.png", image)
    for extra, name in ((("--convention", "threejs"), "fixed"), ((), "asis")):
        (tmp_path / name).mkdir()
        r = tour_cli("convert", src, "-o", tmp_path / name / "{face}.png", *extra)
        assert r.returncode == 0, r.stderr
    fixed = {f: read_image(tmp_path / "fixed" / f"{f}.png") for f in g.FACES}
    asis = {f: read_image(tmp_path / "asis" / f"{f}.png") for f in g.FACES}
    assert all(np.array_equal(fixed[f], ours.faces[f]) for f in g.FACES)
    assert not all(np.array_equal(asis[f], ours.faces[f]) for f in g.FACES)
