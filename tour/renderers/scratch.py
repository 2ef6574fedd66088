"""Renderers' temporary folders: ``tour-<renderer>-*`` in the system's
temporary folder, each with an owner file (process id and start time).

They live on the machine that renders (a Dask worker has no share of the
output folder), so that is where they go. ``close`` removes one; a bake
killed with SIGKILL cannot, so every new folder first removes the folders
of owners that are gone (same user, owner file present, process dead or its
id reused), and never one whose owner still runs.
"""

from __future__ import annotations

import os
import shutil
import tempfile
import weakref
from pathlib import Path

PREFIX = "tour-"
OWNER = ".tour-owner"

#: folders this process made and has not removed yet
_LIVE: set[Path] = set()


def _start_time(pid: int) -> str:
    """When process ``pid`` started (Linux clock ticks), "" where unknown."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[19]
    except (OSError, IndexError):
        return ""


def _alive(pid: int, started: str) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        pass  # another user's process has that id: it exists
    return not started or _start_time(pid) in ("", started)


def sweep(root=None) -> list[Path]:
    """Remove the folders of dead owners in ``root`` (default: the system's
    temporary folder); returns what was removed."""
    root = Path(root or tempfile.gettempdir())
    removed = []
    try:
        candidates = list(root.glob(PREFIX + "*"))
    except OSError:
        return removed
    for folder in candidates:
        try:
            if folder.is_symlink() or not folder.is_dir() or folder.stat().st_uid != os.getuid():
                continue
            pid, _, started = (folder / OWNER).read_text().strip().partition(" ")
            owner = int(pid)
        except (OSError, ValueError):
            continue
        if not _alive(owner, started):
            shutil.rmtree(folder, ignore_errors=True)
            removed.append(folder)
    return removed


def make(renderer: str, owner=None) -> Path:
    """A new temporary folder for ``renderer``, removed when ``owner`` is
    garbage-collected or the interpreter exits, if ``close`` was not called."""
    sweep()
    folder = Path(tempfile.mkdtemp(prefix=f"{PREFIX}{renderer}-"))
    _LIVE.add(folder)
    pid = os.getpid()
    (folder / OWNER).write_text(f"{pid} {_start_time(pid)}\n")
    if owner is not None:
        weakref.finalize(owner, shutil.rmtree, folder, True)
    return folder


def close(folder) -> None:
    """Remove a folder made by ``make`` (nothing if it is gone)."""
    if folder is not None:
        shutil.rmtree(folder, ignore_errors=True)
        _LIVE.discard(Path(folder))


def close_all() -> None:
    """Remove every folder this process made (a worker that is terminated,
    perhaps while a renderer is still starting)."""
    for folder in list(_LIVE):
        close(folder)
