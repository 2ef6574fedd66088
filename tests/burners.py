"""A loaded machine for timing tests: one busy Python process per core."""

import os
import subprocess
import sys
from contextlib import contextmanager


@contextmanager
def cpu_burners(n: int | None = None):
    """``n`` (default: one per core) processes spinning at nice 0, killed on exit."""
    procs = [subprocess.Popen([sys.executable, "-c", "while 1: pass"])
             for _ in range(n or os.cpu_count() or 2)]
    try:
        yield procs
    finally:
        for p in procs:
            p.kill()
        for p in procs:
            p.wait()
