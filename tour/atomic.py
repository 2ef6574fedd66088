"""Temporary files beside their target, for writes that land whole or not at all.

`tempfile.mkstemp` makes files only their owner may read (mode 0600), and a
rename keeps that mode; outputs are meant to be shared (served, copied,
baked on one account and viewed on another), so each temporary file gets the
mode a plain ``open()`` would have given it (0666 less the umask).
"""

from __future__ import annotations

import os
import tempfile


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def temp_beside(folder, prefix: str, suffix: str) -> tuple[int, str]:
    """``(fd, path)`` of a new empty file in ``folder`` with the usual file mode,
    to be written and then renamed (`os.replace`) onto its target."""
    fd, tmp = tempfile.mkstemp(prefix=prefix, suffix=suffix, dir=folder)
    try:
        os.fchmod(fd, 0o666 & ~_umask())
    except OSError:
        pass  # a file system without modes (a FAT stick) keeps its own
    return fd, tmp
