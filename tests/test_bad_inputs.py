"""Every bad input in tests/bad/ (see make_bad_corpus.py) through the real
command line: exit 2, one clear line per problem naming the file, never a
traceback, nothing written next to it."""

import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
BAD = Path(__file__).resolve().parent / "bad"
CASES = sorted(p.name for p in BAD.iterdir() if p.is_dir() and not p.name.startswith("_"))
COMMANDS = ("validate", "info")


def target(case: str) -> Path:
    folder = BAD / case
    t = folder / "target"
    return folder / (t.read_text().strip() if t.exists() else "tour.yaml")


def listing(folder: Path) -> dict:
    return {str(p.relative_to(folder)): (p.stat().st_size, p.stat().st_mtime_ns)
            for p in sorted(folder.rglob("*"))}


def run(command: str, path: Path) -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    return subprocess.run([sys.executable, "-m", "tour", command, str(path)], cwd=ROOT,
                          env=env, capture_output=True, text=True, timeout=60)


@pytest.fixture(scope="module")
def results():
    """Run every case and command once, a few at a time, recording the
    folder listing before and after."""
    before = listing(BAD)
    jobs = [(c, cmd) for c in CASES for cmd in COMMANDS]
    with ThreadPoolExecutor(max_workers=3) as pool:
        done = dict(zip(jobs, pool.map(lambda j: run(j[1], target(j[0])), jobs)))
    return done, before, listing(BAD)


def test_corpus_is_big_enough():
    assert len(CASES) >= 30


@pytest.mark.parametrize("command", COMMANDS)
@pytest.mark.parametrize("case", CASES)
def test_bad_input(results, case, command):
    done, _, _ = results
    r = done[(case, command)]
    assert r.returncode == 2, r.stderr
    assert "Traceback" not in r.stderr
    assert r.stdout == ""
    lines = r.stderr.splitlines()
    if command == "info":
        assert len(lines) == 1, r.stderr
    assert lines
    shown = str(target(case))
    for line in lines:
        assert shown in line, line
    expect = (BAD / case / "expect").read_text().strip()
    assert expect.lower() in r.stderr.lower(), r.stderr


def test_nothing_written(results):
    _, before, after = results
    assert after == before
    assert not (ROOT / "owned").exists()  # the !!python tag was not run


def test_huge_tour_file_is_refused_unread(tmp_path):
    path = tmp_path / "huge.yaml"
    with open(path, "wb") as f:  # sparse: costs no disk
        f.truncate(64 * 2**20)
    r = run("info", path)
    assert r.returncode == 2 and "too big" in r.stderr and len(r.stderr.splitlines()) == 1
    assert sorted(os.listdir(tmp_path)) == ["huge.yaml"]


def test_deep_nesting_is_refused(tmp_path):
    path = tmp_path / "deep.yaml"
    path.write_text("name: " + "[" * 5000 + "]" * 5000 + "\nnodes: []\n")
    r = run("validate", path)
    assert r.returncode == 2 and "nested too deeply" in r.stderr, r.stderr
    assert "Traceback" not in r.stderr
