"""Atomic writes, checked by failing real writes: a process whose file-size
limit (RLIMIT_FSIZE, what a full disk looks like to a writer: EFBIG) stops a
tour file, a bake manifest or an image half-way must leave the old file
whole and no temporary file beside it."""

import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np

from tour.atomic import write_atomic

ROOT = Path(__file__).resolve().parents[1]
LIMIT = 4096  # bytes a write may reach before the kernel refuses it

SETUP = f"""
import resource, signal, sys
sys.path[:0] = [{str(ROOT)!r}, {str(ROOT / 'tests')!r}]
signal.signal(signal.SIGXFSZ, signal.SIG_IGN)   # EFBIG instead of a kill
resource.setrlimit(resource.RLIMIT_FSIZE, ({LIMIT}, resource.RLIM_INFINITY))
"""


def run_limited(folder: Path, code: str) -> str:
    """Run ``code`` under the file-size limit in ``folder``; its stdout."""
    r = subprocess.run([sys.executable, "-c", SETUP + textwrap.dedent(code)], cwd=folder,
                       capture_output=True, text=True, timeout=120,
                       env={**os.environ, "PYTHONDONTWRITEBYTECODE": "1"})
    assert r.returncode == 0, r.stderr
    return r.stdout.strip()


def test_a_tour_file_write_stopped_half_way_leaves_the_old_file_whole(tmp_path):
    old = tmp_path / "t.yaml"
    old.write_text("name: old\nnodes:\n  - {id: a, position: [0, 0]}\n")
    before = old.read_bytes()
    said = run_limited(tmp_path, """
        from tour.model import Node, Tour
        from tour.tourfile import save
        nodes = {f"node{k:04d}": Node(f"node{k:04d}", k, 0) for k in range(400)}
        try:
            save(Tour("new", nodes, "node0000"), "t.yaml")
            print("written")
        except OSError as e:
            print("refused", e.errno)
    """)
    assert said.startswith("refused"), said      # the new text is far over the limit
    assert old.read_bytes() == before
    assert os.listdir(tmp_path) == ["t.yaml"]  # no temporary file left


def test_a_manifest_write_stopped_half_way_leaves_the_old_manifest_whole(tmp_path):
    from tour.bake.manifest import Manifest

    m = Manifest(tmp_path)
    m.faces = {"a/px": {"settings": "s", "files": {}}}
    m.save()
    before = m.path.read_bytes()
    said = run_limited(tmp_path, """
        from tour.bake.manifest import Manifest
        m = Manifest(".")
        m.faces.update({f"n{k}/px": {"settings": "s" * 16, "files": {}} for k in range(300)})
        try:
            m.save()
            print("written")
        except OSError as e:
            print("refused", e.errno)
    """)
    assert said.startswith("refused"), said
    assert m.path.read_bytes() == before and json.loads(before)["faces"] == m.faces
    assert os.listdir(tmp_path) == ["manifest.json"]


def test_an_image_write_stopped_half_way_leaves_the_old_image_whole(tmp_path):
    from tour.images import read_image, write_image

    small = np.full((8, 8, 3), 7, np.uint8)
    write_image(tmp_path / "face.png", small)
    said = run_limited(tmp_path, """
        import numpy as np
        from tour.errors import TourError
        from tour.images import write_image
        noise = np.random.default_rng(0).integers(0, 256, (256, 256, 3), dtype=np.uint8)
        try:
            write_image("face.png", noise)   # ~200 kB of PNG: the encoder fails mid-write
            print("written")
        except TourError as e:
            print("refused", e)
    """)
    assert said.startswith("refused") and "face.png" in said, said
    assert np.array_equal(read_image(tmp_path / "face.png"), small)
    assert os.listdir(tmp_path) == ["face.png"]


def test_a_reader_of_the_old_file_keeps_the_old_bytes(tmp_path):
    """The new file is renamed into place: a process that opened the old one
    still reads it whole, whatever is written afterwards."""
    path = tmp_path / "t.yaml"
    path.write_bytes(b"old text\n" * 100)
    with open(path, "rb") as reader:
        write_atomic(path, b"new")
        assert reader.read() == b"old text\n" * 100
    assert path.read_bytes() == b"new"
    assert os.listdir(tmp_path) == ["t.yaml"]
