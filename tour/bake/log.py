"""The bake log: one line per face rendered (time, node, face, seconds,
settings key, and the hash of each file written), appended after the face's
files are in place and before the manifest records them, so that it doubles
as a journal: a face the log names whose files still have the logged hashes
was written with those settings even if the manifest never heard of it."""

from __future__ import annotations

import errno
import os
import time
from pathlib import Path


class BakeLog:
    """``bake.log`` of one output folder."""

    def __init__(self, path):
        self.path = Path(path)

    def written(self) -> dict[tuple[str, str], tuple[str, dict]]:
        """``(node, face) -> (settings key, {relative path: sha256})`` of the
        last whole line for each face; lines of another shape are skipped."""
        out = {}
        try:
            text = self.path.read_text(errors="replace")
        except OSError:
            return out
        for line in text.split("\n")[:-1]:  # the last is empty, or a line cut short
            fields = line.split()
            if len(fields) < 6:
                continue
            files = dict(f.split("=", 1) for f in fields[5:] if "=" in f)
            if files:
                out[fields[1], fields[2]] = (fields[4], files)
        return out

    def wrote(self, node: str, face: str, seconds: float, key: str, digests: dict) -> None:
        """Append a face's line whole, or nothing (a full disk leaves no half line)."""
        files = " ".join(f"{rel}={digest}" for rel, digest in digests.items())
        line = (f"{time.strftime('%Y-%m-%dT%H:%M:%S')} {node} {face} {seconds:.3f}s "
                f"{key} {files}\n").encode()
        fd = os.open(self.path, os.O_RDWR | os.O_APPEND | os.O_CREAT, 0o666)
        try:
            end = os.lseek(fd, 0, os.SEEK_END)
            if end and os.pread(fd, 1, end - 1) != b"\n":
                line = b"\n" + line  # a line an older run left unfinished
            try:
                if os.write(fd, line) != len(line):
                    raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
            except OSError as e:
                os.ftruncate(fd, end)
                raise OSError(e.errno, e.strerror, str(self.path)) from None
        finally:
            os.close(fd)
