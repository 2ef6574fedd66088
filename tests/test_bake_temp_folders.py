"""No `tour-*` temporary folder stays behind a POV-Ray or Radiance bake:
not after success, not after a failure, not after SIGINT or SIGTERM, and one
left by a SIGKILLed bake is removed by the next bake. Each test has its own
TMPDIR, so other processes' folders do not interfere."""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
POV = ("light_source { <2, 5, -2> rgb 1 }\n"
       "sphere { <0, 1.6, 3>, 1 pigment { rgb <1, 0, 0> } finish { reflection 0.3 } }\n"
       "sphere { <1.5, 1, 3>, 0.7 pigment { rgb <0, 1, 0> } finish { reflection 0.3 } }\n"
       "plane { y, 0 pigment { checker rgb 1 rgb 0.2 } }\n")
RAD = ("void plastic red\n0\n0\n5 .8 .2 .2 0 0\n"
       "red sphere ball\n0\n0\n4 0 3 1.6 1\n"
       "void light lamp\n0\n0\n3 100 100 100\n"
       "lamp sphere bulb\n0\n0\n4 2 -2 5 0.2\n")
BROKEN = {"povray": "sphere { <0, 0, 0>, 1 \n", "radiance": "void plastic red\n0\n0\n2 .8\n"}
SUFFIX = {"povray": ".pov", "radiance": ".rad"}
#: options that make the faces slow enough to interrupt a bake midway
SLOW = {"povray": ["--option", "+A0.0", "--option", "+R5"],
        "radiance": ["--option=-ab", "--option=1", "--option=-aa", "--option=0"]}


def setup(tmp_path, renderer, text=None, nodes=1):
    scene = tmp_path / "scene" / f"s{SUFFIX[renderer]}"
    scene.parent.mkdir()
    scene.write_text(text or (POV if renderer == "povray" else RAD))
    tour_file = tmp_path / "t.yaml"
    tour_file.write_text("name: t\nnodes:\n" + "".join(
        f"  - id: n{k}\n    position: [{0.25 * k}, 0]\n    faces: n{k}/\n" for k in range(nodes)))
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    return scene, tour_file, tmp


def command(scene, tour_file, out, size=16, workers=1, extra=()):
    return [sys.executable, "-m", "tour", "bake", str(scene), "-o", str(out), "--tour",
            str(tour_file), "--size", str(size), "--workers", str(workers), *extra]


def env(tmp):
    return {**os.environ, "PYTHONPATH": str(ROOT), "TMPDIR": str(tmp)}


def leftovers(tmp, out) -> list[str]:
    """Temporary folders of renderers in TMPDIR and in the output."""
    found = [p.name for p in Path(tmp).glob("tour-*")]
    if Path(out).exists():
        found += [str(p) for p in Path(out).rglob("*tour-*") if p.is_dir()]
    return found


@pytest.mark.parametrize("workers", [1, 2])
@pytest.mark.parametrize("renderer", ["povray", "radiance"])
def test_nothing_is_left_after_a_bake(tmp_path, renderer, workers):
    scene, tour_file, tmp = setup(tmp_path, renderer, nodes=2)
    out = tmp_path / "out"
    run = subprocess.run(command(scene, tour_file, out, workers=workers), env=env(tmp),
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    assert (out / "nodes" / "n1" / "nz.jpg").exists()
    assert leftovers(tmp, out) == []


@pytest.mark.parametrize("workers", [1, 2])
@pytest.mark.parametrize("renderer", ["povray", "radiance"])
def test_nothing_is_left_after_a_failed_bake(tmp_path, renderer, workers):
    scene, tour_file, tmp = setup(tmp_path, renderer, BROKEN[renderer], nodes=2)
    out = tmp_path / "out"
    run = subprocess.run(command(scene, tour_file, out, workers=workers), env=env(tmp),
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 2 and run.stderr.count("\n") == 1, run.stderr
    assert leftovers(tmp, out) == []


def start_slow_bake(tmp_path, renderer, workers):
    scene, tour_file, tmp = setup(tmp_path, renderer, nodes=4)
    out = tmp_path / "out"
    cmd = command(scene, tour_file, out, size=96, workers=workers, extra=SLOW[renderer])
    proc = subprocess.Popen(cmd, env=env(tmp), start_new_session=True, text=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    deadline = time.time() + 60
    while time.time() < deadline and proc.poll() is None:
        log = out / "bake.log"
        if list(tmp.glob("tour-*")) and log.exists() and log.read_text().strip():
            return proc, cmd, tmp, out
        time.sleep(0.05)
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGKILL)
    raise AssertionError(f"the bake ended before it could be interrupted: {proc.communicate()[1]}")


def group_ends(pgid, seconds=10) -> str:
    """"" when every process of the group has exited (multiprocessing's
    resource tracker follows the bake within moments); else kill them and
    say which they were."""
    deadline = time.time() + seconds
    while time.time() < deadline:
        try:
            os.killpg(pgid, 0)
        except ProcessLookupError:
            return ""
        time.sleep(0.1)
    left = subprocess.run(["ps", "-o", "pid,stat,args", "-g", str(pgid)],
                          capture_output=True, text=True).stdout
    os.killpg(pgid, signal.SIGKILL)
    return left


@pytest.mark.slow
@pytest.mark.parametrize("how", ["SIGINT to the group", "SIGTERM to the bake"])
@pytest.mark.parametrize("workers", [1, 2])
def test_nothing_is_left_after_an_interrupted_bake(tmp_path, how, workers):
    proc, _, tmp, out = start_slow_bake(tmp_path, "povray", workers)
    if how.startswith("SIGINT"):
        os.killpg(proc.pid, signal.SIGINT)  # what Ctrl-C in a terminal does
    else:
        proc.send_signal(signal.SIGTERM)  # `kill PID`: the workers are not told
    try:
        stderr = proc.communicate(timeout=60)[1]
    finally:
        left = group_ends(proc.pid)
        assert not left, f"processes of the bake outlived it: {left}"
    assert proc.returncode == 130 and stderr == "tour bake: interrupted\n", stderr
    assert leftovers(tmp, out) == []


@pytest.mark.slow
@pytest.mark.parametrize("renderer", ["povray", "radiance"])
def test_a_killed_bakes_folder_is_removed_by_the_next_bake(tmp_path, renderer):
    proc, cmd, tmp, out = start_slow_bake(tmp_path, renderer, 1)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    assert leftovers(tmp, out), "SIGKILL leaves the folder (the next bake's job)"
    run = subprocess.run(cmd, env=env(tmp), capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    assert leftovers(tmp, out) == []


def test_a_live_bakes_folder_is_kept(tmp_path):
    """The sweep removes only folders whose owner is gone: here the owner is
    a sleeping process, then it is dead."""
    from tour.renderers import scratch

    owner = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)"])
    try:
        live = tmp_path / "tour-povray-live"
        live.mkdir()
        (live / scratch.OWNER).write_text(f"{owner.pid} {scratch._start_time(owner.pid)}\n")
        reused = tmp_path / "tour-povray-reused"  # the pid lives on, with another start time
        reused.mkdir()
        (reused / scratch.OWNER).write_text(f"{owner.pid} 1\n")
        foreign = tmp_path / "tour-povray-not-ours"  # no owner file: not ours to remove
        foreign.mkdir()
        assert scratch.sweep(tmp_path) == [reused]
        assert live.exists() and foreign.exists()
    finally:
        owner.kill()
        owner.wait()
    assert scratch.sweep(tmp_path) == [live]
    assert foreign.exists()


@pytest.mark.slow
def test_nothing_is_left_on_dask_workers(tmp_path, monkeypatch):
    import tempfile

    import distributed

    from tour.bake import bake

    scene, tour_file, tmp = setup(tmp_path, "povray", nodes=2)
    monkeypatch.setenv("TMPDIR", str(tmp))  # the workers' temporary folder too
    monkeypatch.setattr(tempfile, "tempdir", None)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        bake(scene, tmp_path / "out", tour=tour_file, size=16,
             scheduler=cluster.scheduler_address)
        assert (tmp_path / "out" / "nodes" / "n1" / "nz.jpg").exists()
        assert leftovers(tmp, tmp_path / "out") == []  # while the workers still run


def test_povray_without_landlock_is_refused_unless_allowed(tmp_path, monkeypatch):
    """On a kernel that cannot confine POV-Ray, a scene runs only when the
    user allows it to act with their permissions."""
    from tour import TourError
    from tour.renderers import sandbox
    from tour.renderers.base import open_renderer

    scene, _, _ = setup(tmp_path, "povray")
    monkeypatch.setattr(sandbox, "abi", lambda: 0)
    with pytest.raises(TourError, match="cannot confine POV-Ray here.*--allow-scene-commands"):
        open_renderer(scene)
    r = open_renderer(scene, allow_commands=True)
    try:
        assert r.face((0, 0, 1.6), "py", 8).shape == (8, 8, 3)
    finally:
        r.close()
