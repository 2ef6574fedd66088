"""`tour bake` end to end on the walls model: the tour it writes opens, a
re-run skips what is done, changed settings and damaged faces are redone,
a SIGKILLed bake finishes on re-run as if never stopped, and a Dask
LocalCluster makes the same faces as the local pool."""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

import tour
from scene_models import walls_model
from tour import geometry as g
from tour.bake import bake

ROOT = Path(__file__).resolve().parents[1]


def rendered(out) -> list[tuple[str, str]]:
    """(node, face) of every render the bake log records."""
    log = Path(out) / "bake.log"
    if not log.exists():
        return []
    return [tuple(line.split()[1:3]) for line in log.read_text().splitlines() if line.strip()]


def face_bytes(out) -> dict:
    return {p.relative_to(out).as_posix(): p.read_bytes()
            for p in sorted(Path(out, "nodes").rglob("*.jpg"))}


@pytest.fixture(scope="module")
def walls(tmp_path_factory):
    return walls_model(tmp_path_factory.mktemp("scene") / "walls.obj")


def test_the_baked_tour_opens_with_faces_plans_and_links(walls, tmp_path):
    path = bake(walls, tmp_path / "out", grid=1.0, size=32, workers=1)
    t = tour.load(path)
    assert len(t.nodes) >= 10 and t.start in t.nodes
    assert list(t.floors) == ["floor0"]
    floor = t.floors["floor0"]
    assert floor.plan.exists() and floor.extent[0] < 0 < 8 < floor.extent[2]
    for node in t.nodes.values():
        cube = node.load_cube()
        assert cube.size == 32 and cube.faces["px"].std() > 0
        assert t.eye(node.id)[2] == pytest.approx(1.6)
    assert sum(len(n.links) for n in t.nodes.values()) >= len(t.nodes)


def test_a_rerun_skips_done_faces_and_redoes_changed_or_damaged_ones(walls, tmp_path):
    out = tmp_path / "out"
    bake(walls, out, grid=1.0, size=16, workers=1)
    first = rendered(out)
    n = len(first)
    assert n == 6 * len(tour.load(out / "tour.yaml").nodes)
    bake(walls, out, grid=1.0, size=16, workers=1)
    assert len(rendered(out)) == n  # nothing redone
    victim = out / "nodes" / first[0][0] / f"{first[0][1]}.jpg"
    victim.write_bytes(victim.read_bytes()[:100])  # a damaged face
    bake(walls, out, grid=1.0, size=16, workers=1)
    assert rendered(out)[n:] == [first[0]]
    bake(walls, out, grid=1.0, size=16, workers=1, options=["ssaa=1"])
    assert len(rendered(out)) == 2 * n + 1  # new settings: every face again
    bake(walls, out, grid=1.0, size=16, workers=1, options=["ssaa=1"], force=True)
    assert len(rendered(out)) == 3 * n + 1


def test_a_grid_needs_a_model(tmp_path):
    pov = tmp_path / "s.pov"
    pov.write_text("sphere { <0,0,0>, 1 }\n")
    result = subprocess.run([sys.executable, "-m", "tour", "bake", str(pov), "-o",
                             str(tmp_path / "o"), "--grid", "1"], capture_output=True, text=True,
                            env={**os.environ, "PYTHONPATH": str(ROOT)})
    assert result.returncode == 2
    assert result.stderr.count("\n") == 1 and "--tour" in result.stderr


def _bake_command(walls, out):
    return [sys.executable, "-m", "tour", "bake", walls, "-o", str(out), "--grid", "0.5",
            "--size", "64", "--workers", "1", "--option", "ssaa=3"]


@pytest.mark.slow
def test_a_killed_bake_finishes_on_rerun_with_nothing_rendered_twice(walls, tmp_path):
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    killed, whole = tmp_path / "killed", tmp_path / "whole"
    proc = subprocess.Popen(_bake_command(walls, killed), env=env, start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 120
    while len(rendered(killed)) < 40 and time.time() < deadline and proc.poll() is None:
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    done_before = len(rendered(killed))
    assert done_before >= 40, "the bake ended before it could be killed"
    subprocess.run(_bake_command(walls, killed), env=env, check=True, capture_output=True)
    subprocess.run(_bake_command(walls, whole), env=env, check=True, capture_output=True)
    renders = rendered(killed)
    assert len(renders) == len(set(renders)) == len(rendered(whole)) > done_before
    assert face_bytes(killed) == face_bytes(whole)
    assert not [p for p in killed.rglob(".*") if p.is_file()]  # no temporaries left
    assert (killed / "tour.yaml").read_text() == (whole / "tour.yaml").read_text()


@pytest.mark.slow
def test_dask_local_cluster_makes_the_same_faces_as_the_local_pool(walls, tmp_path):
    import distributed

    local, dask = tmp_path / "local", tmp_path / "dask"
    bake(walls, local, grid=1.5, size=32, workers=2)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        bake(walls, dask, grid=1.5, size=32, scheduler=cluster.scheduler_address)
    assert face_bytes(local) and face_bytes(local) == face_bytes(dask)
    assert sorted(rendered(local)) == sorted(rendered(dask))
    faces = tour.load(dask / "tour.yaml")
    assert all(n.load_cube().size == 32 for n in faces.nodes.values())
    assert sorted(rendered(dask)) == sorted((n, f) for n in faces.nodes for f in g.FACES)


def _bake_cli(*args):
    return subprocess.run([sys.executable, "-m", "tour", "bake", *map(str, args)],
                          capture_output=True, text=True,
                          env={**os.environ, "PYTHONPATH": str(ROOT)})


@pytest.mark.parametrize("renderer", ["povray"])  # radiance converts models (obj2rad)
def test_a_model_given_to_a_scene_renderer_is_refused_by_name(walls, tmp_path, renderer):
    tour_file = tmp_path / "t.yaml"
    tour_file.write_text("name: t\nnodes:\n  - id: a\n    position: [1, 1]\n    faces: a/\n")
    result = _bake_cli(walls, "-o", tmp_path / "o", "--renderer", renderer,
                       "--tour", tour_file, "--size", "8")
    assert result.returncode == 2
    assert result.stderr.count("\n") == 1, result.stderr
    assert "--renderer vtk" in result.stderr and "failed" not in result.stderr
    assert not (tmp_path / "o").exists()


def test_an_output_that_is_a_file_is_refused_in_one_line(walls, tmp_path):
    target = tmp_path / "o"
    target.write_text("mine")
    result = _bake_cli(walls, "-o", target, "--grid", "1", "--size", "8")
    assert result.returncode == 2
    assert result.stderr.count("\n") == 1 and "Traceback" not in result.stderr, result.stderr
    assert "is a file" in result.stderr and target.read_text() == "mine"


@pytest.mark.parametrize("args", [("--grid", "0"), ("--size", "0", "--grid", "1"), ()])
def test_bad_bake_arguments_write_nothing(walls, tmp_path, args):
    result = _bake_cli(walls, "-o", tmp_path / "o", *args)
    assert result.returncode == 2 and result.stderr.count("\n") == 1, result.stderr
    assert not (tmp_path / "o").exists()


def test_a_model_without_materials_bakes_quietly(walls, tmp_path):
    """A plain OBJ (no .mtl) gives no VTK log lines on stderr."""
    obj = tmp_path / "plain.obj"
    obj.write_text("".join(line for line in Path(walls).read_text().splitlines(True)
                           if not line.startswith(("mtllib", "usemtl")))
                   + "usemtl Default\n")
    tour_file = tmp_path / "t.yaml"
    tour_file.write_text("name: t\nnodes:\n  - id: a\n    position: [1, 1]\n    faces: a/\n")
    result = _bake_cli(obj, "-o", tmp_path / "o", "--tour", tour_file, "--size", "8",
                       "--workers", "1")
    assert result.returncode == 0 and result.stderr == "", result.stderr
