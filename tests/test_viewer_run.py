"""`tour run` refuses bad input with one line and exit 2, before any window."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

import tour
from viewer_tours import write_tour

ROOT = Path(tour.__file__).parent.parent


def run(*args):
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    env.pop("DISPLAY", None)            # no window can open: errors must come first
    return subprocess.run([sys.executable, "-m", "tour", "run", *map(str, args)],
                          env=env, capture_output=True, text=True, timeout=60)


def refused(r) -> str:
    """The stderr of a run refused as a user should see it: exit 2, one line,
    no traceback."""
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1
    return r.stderr


@pytest.fixture(scope="module")
def house(tmp_path_factory):
    return write_tour(tmp_path_factory.mktemp("house"), n=32)


def test_a_missing_tour_file(tmp_path):
    assert "nope.yaml" in refused(run(tmp_path / "nope.yaml"))


def test_an_unknown_start_node(house):
    assert "attic" in refused(run(house, "--node", "attic"))


def test_unreadable_start_faces(tmp_path):
    path = write_tour(tmp_path, n=32)
    (tmp_path / "a" / "py.jpg").write_bytes(b"garbage")
    assert "py.jpg" in refused(run(path))


def test_a_bad_step(house):
    r = run(house, "--step", "0")
    assert r.returncode == 2 and "--step" in r.stderr and "Traceback" not in r.stderr


def test_no_display_is_a_clear_error(house):
    assert "needs a display" in refused(run(house))


def test_a_view_out_of_range(house):
    r = run(house, "--fov", "170")
    assert r.returncode == 2 and "--fov 170" in r.stderr and "Traceback" not in r.stderr
    r = run(house, "--pitch", "-95")
    assert r.returncode == 2 and "--pitch -95" in r.stderr
