"""Running `tour` as a person does, and checking what a run left on disk."""

import hashlib
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def tour_cli(*args, cwd=None):
    """``python -m tour ARGS`` from this checkout, output captured."""
    return subprocess.run([sys.executable, "-m", "tour", *map(str, args)], cwd=cwd,
                          capture_output=True, text=True, timeout=300,
                          env={**os.environ, "PYTHONPATH": str(ROOT)})


def one_line(result) -> str:
    """The refusal of a run that must exit 2 with one line and no traceback."""
    assert result.returncode == 2, result.stderr
    assert result.stderr.count("\n") == 1 and "Traceback" not in result.stderr, result.stderr
    return result.stderr


def tree(root: Path) -> dict:
    """Every file under ``root`` with a hash of its bytes (symlinks as their target)."""
    out = {}
    for where, dirs, names in os.walk(root):
        for name in names + [d for d in dirs if Path(where, d).is_symlink()]:
            p = Path(where, name)
            out[p.relative_to(root).as_posix()] = (
                f"-> {os.readlink(p)}" if p.is_symlink() else
                hashlib.sha256(p.read_bytes()).hexdigest())
    return out


def without(files: dict, root: Path, out: Path) -> dict:
    """A ``tree(root)`` less what lies in ``out``."""
    prefix = out.relative_to(root).as_posix() + "/"
    return {k: v for k, v in files.items() if not k.startswith(prefix)}
