"""Temporary files beside their target, for writes that land whole or not at all.

`tempfile.mkstemp` makes files only their owner may read (mode 0600), and a
rename keeps that mode; outputs are meant to be shared (served, copied,
baked on one account and viewed on another), so each temporary file gets the
mode a plain ``open()`` would have given it (0666 less the umask).
"""

from __future__ import annotations

import os
import re
import tempfile
from contextlib import contextmanager
from pathlib import Path


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


#: Every temporary file carries this before its suffix, so that a later run can
#: tell the leftovers of a killed one from the user's own hidden files.
MARK = ".tour-tmp"
_TEMPORARY = re.compile(r"\..*\.[a-z0-9_]{8}" + re.escape(MARK) + r"(\.[A-Za-z0-9]+)?")


def is_temporary(name: str) -> bool:
    """Whether a file name is one ``temp_beside`` makes (``.px.jpg.k3x9q2ab.tour-tmp.jpg``)."""
    return _TEMPORARY.fullmatch(name) is not None


def temp_beside(folder, prefix: str, suffix: str) -> tuple[int, str]:
    """``(fd, path)`` of a new empty file in ``folder`` with the usual file mode,
    to be written and then renamed (`os.replace`) onto its target."""
    fd, tmp = tempfile.mkstemp(prefix=prefix, suffix=MARK + suffix, dir=folder)
    try:
        os.fchmod(fd, 0o666 & ~_umask())
    except OSError:
        pass  # a file system without modes (a FAT stick) keeps its own
    return fd, tmp


@contextmanager
def replacing(path, suffix: str = ".tmp"):
    """Yield a temporary path beside ``path`` to write; on success it is renamed
    onto ``path``, on any failure removed, so ``path`` is old or new, never half."""
    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    fd, tmp = temp_beside(folder, f".{path.name}.", suffix)
    os.close(fd)
    try:
        yield tmp
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def write_atomic(path, data: bytes) -> None:
    """Write bytes to ``path`` whole (flushed to disk before the rename)."""
    with replacing(path) as tmp:
        with open(tmp, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
