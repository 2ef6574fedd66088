"""atomic.py's promises, with real failing writes and no mocks: the old file
survives a write that fails, no temporary file is left behind, the temporary
file sits beside its target with the usual file mode."""

import os
import stat

import pytest

from tour.atomic import replacing, temp_beside, write_atomic


@pytest.fixture
def umask_022():
    old = os.umask(0o022)
    yield
    os.umask(old)


def test_a_failed_write_leaves_the_old_file_and_no_temporary(tmp_path):
    target = tmp_path / "tour.yaml"
    target.write_bytes(b"old")
    with pytest.raises(TypeError):
        write_atomic(target, "text, not bytes")  # open(..., "wb").write(str) fails
    assert target.read_bytes() == b"old"
    assert os.listdir(tmp_path) == ["tour.yaml"]


def test_a_failure_inside_replacing_keeps_the_old_file(tmp_path):
    target = tmp_path / "face.png"
    target.write_bytes(b"old")
    with pytest.raises(RuntimeError):
        with replacing(target) as tmp:
            with open(tmp, "wb") as f:
                f.write(b"half")
            raise RuntimeError("the encoder died")
    assert target.read_bytes() == b"old"
    assert os.listdir(tmp_path) == ["face.png"]


def test_replacing_writes_beside_the_target_then_renames(tmp_path, umask_022):
    target = tmp_path / "face.png"
    with replacing(target, suffix=".part") as tmp:
        assert os.path.dirname(tmp) == str(tmp_path)
        name = os.path.basename(tmp)
        assert name.startswith(".face.png.") and name.endswith(".part")
        assert os.path.exists(tmp) and not target.exists()
        with open(tmp, "wb") as f:
            f.write(b"new")
    assert target.read_bytes() == b"new"
    assert os.listdir(tmp_path) == ["face.png"]
    assert stat.S_IMODE(target.stat().st_mode) == 0o644


def test_write_atomic_replaces_whole_with_the_usual_mode(tmp_path, umask_022):
    target = tmp_path / "manifest.json"
    target.write_bytes(b"old and longer than the new")
    write_atomic(target, b"new")
    assert target.read_bytes() == b"new"
    assert os.listdir(tmp_path) == ["manifest.json"]
    assert stat.S_IMODE(target.stat().st_mode) == 0o644


def test_a_bare_file_name_is_written_in_the_current_folder(tmp_path, monkeypatch, umask_022):
    monkeypatch.chdir(tmp_path)
    write_atomic("plain.txt", b"x")
    assert (tmp_path / "plain.txt").read_bytes() == b"x"
    assert os.listdir(tmp_path) == ["plain.txt"]


def test_temp_beside_gives_an_empty_file_with_the_umask_mode(tmp_path):
    old = os.umask(0o027)
    try:
        fd, tmp = temp_beside(tmp_path, ".x.", ".tmp")
        assert os.umask(0o027) == 0o027  # reading the umask left it as it was
    finally:
        os.umask(old)
    try:
        assert os.path.dirname(tmp) == str(tmp_path)
        assert os.path.basename(tmp).startswith(".x.") and tmp.endswith(".tmp")
        assert os.fstat(fd).st_size == 0
        assert stat.S_IMODE(os.stat(tmp).st_mode) == 0o640
    finally:
        os.close(fd)
