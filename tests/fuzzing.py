"""Runs one hostile case (tests/hostile.py) and judges it: the case's files
in a fresh folder, the real command line (`python -m tour ...`) with its
working directory inside it and a time and memory limit, then the rules:
exit 0 or 2, one line, no traceback, nothing raw on the terminal, nothing
created, changed or deleted outside the output folder the command was given.
A worker process runs tour's loaders in-process too, many cases a second.

Used by tests/test_fuzz.py (a fixed seed, a few hundred cases) and by
bench/fuzz.py (the long campaign); a failing case is written out as a folder
that anyone can run again.
"""

from __future__ import annotations

import hashlib
import multiprocessing
import os
import re
import shutil
import stat
import subprocess
import sys
import tempfile
import threading
import time
import traceback
import unicodedata
from dataclasses import dataclass, field
from pathlib import Path

from hostile import HERE, Case, Dir, Fifo, Symlink  # noqa: F401  (Dir, Fifo: for tests)
from tour.errors import printable

ROOT = Path(__file__).resolve().parent.parent
#: Wall-clock limit of one command (the issue's bound).
TIMEOUT = 20.0
#: Resident memory past which a run counts as a bomb and is killed.
MEMORY = 4 << 30


@dataclass
class Outcome:
    """What one run did, and every way it broke the rules (``failures``: kind, detail)."""

    returncode: int | None
    stdout: str
    stderr: str
    seconds: float
    peak_rss: int = 0
    failures: list = field(default_factory=list)

    @property
    def kinds(self) -> list[str]:
        return [k for k, _ in self.failures]


# --- materialising and watching a case -----------------------------------------------


def _fill(text: str, root: Path) -> str:
    return text.replace(HERE, str(root))


def materialise(case: Case, root: Path) -> None:
    """Write the case's files under ``root``."""
    for rel, what in sorted(case.files.items(), key=lambda kv: kv[0]):
        path = root / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        if isinstance(what, Dir):
            path.mkdir(exist_ok=True)
        elif isinstance(what, Fifo):
            os.mkfifo(path)
        elif isinstance(what, Symlink):
            os.symlink(_fill(what.target, root), path)
        else:  # a tour file may name the root too (an absolute id)
            path.write_bytes(what.replace(HERE.encode(), os.fsencode(root)) if rel.endswith(".yaml") else what)
    (root / "work").mkdir(exist_ok=True)


def tree(root: Path) -> dict:
    """Every entry under ``root`` without following links or opening pipes:
    path -> (type, size, mtime, content hash)."""
    out = {}
    for folder, dirs, names in os.walk(root):
        for name in dirs + names:
            path = os.path.join(folder, name)
            s = os.lstat(path)
            rel = os.path.relpath(path, root)
            if stat.S_ISREG(s.st_mode):
                with open(path, "rb") as f:
                    digest = hashlib.sha1(f.read()).hexdigest()
                out[rel] = ("file", s.st_size, s.st_mtime_ns, digest)
            elif stat.S_ISLNK(s.st_mode):
                out[rel] = ("link", os.readlink(path))
            elif stat.S_ISDIR(s.st_mode):
                out[rel] = ("dir",)
            else:
                out[rel] = ("other", stat.S_IFMT(s.st_mode))
    return out


def outside_changes(before: dict, after: dict, output: str | None) -> list[str]:
    """Entries created, changed or deleted anywhere but under work/<output>."""
    allowed = None if output is None else os.path.join("work", output)
    changed = []
    for rel in sorted(set(before) | set(after)):
        if before.get(rel) == after.get(rel):
            continue
        if allowed is not None and (rel == allowed or rel.startswith(allowed + os.sep)):
            continue
        what = "created" if rel not in before else "deleted" if rel not in after else "changed"
        changed.append(f"{what} {rel}")
    return changed


def _rss(proc) -> int:
    import psutil

    try:
        p = psutil.Process(proc.pid)
        return p.memory_info().rss + sum(c.memory_info().rss for c in p.children(recursive=True))
    except psutil.Error:
        return 0


def _reader(stream, keep: list, limit: int = 1 << 17):
    """Drain a pipe, keeping its first ``limit`` bytes (a flood must not fill memory)."""
    total = 0
    for chunk in iter(lambda: stream.read(65536), b""):
        if total < limit:
            keep.append(chunk[:limit - total])
        total += len(chunk)
    keep.append(b"" if total <= limit else f"\n[... {total - limit} more bytes]".encode())


def environment(root: Path) -> dict:
    """The child's environment: this worktree's tour, a home and a temp folder
    of the case's own (watched like everything else under the root)."""
    env = dict(os.environ, PYTHONPATH=str(ROOT), HOME=str(root / "home"), TMPDIR=str(root / "tmp"),
               PYTHONDONTWRITEBYTECODE="1")
    env.pop("PYTHONWARNINGS", None)
    # Mesa keeps its shader cache under XDG_CACHE_HOME: the driver's, not
    # tour's, so it goes to one shared folder outside the watched root.
    env["XDG_CACHE_HOME"] = str(Path(tempfile.gettempdir()) / "tour-fuzz-cache")
    return env


def run_case(case: Case, timeout: float = TIMEOUT, memory: int = MEMORY,
             program: list | None = None) -> Outcome:
    """Run one case through ``python -m tour`` (or ``program``) in a fresh
    folder, with its working directory in work/, and judge it."""
    root = Path(tempfile.mkdtemp(prefix="tour-fuzz-"))
    try:
        materialise(case, root)
        before = tree(root)
        argv = [_fill(a, root) for a in case.argv]
        start = time.monotonic()
        program = program or [sys.executable, "-m", "tour"]
        proc = subprocess.Popen([*program, *argv], cwd=root / "work",
                                env=environment(root), stdin=subprocess.DEVNULL,
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True)
        out, err = [], []
        readers = [threading.Thread(target=_reader, args=(proc.stdout, out), daemon=True),
                   threading.Thread(target=_reader, args=(proc.stderr, err), daemon=True)]
        for t in readers:
            t.start()
        peak, killed = 0, None
        while proc.poll() is None:
            peak = max(peak, _rss(proc))
            if time.monotonic() - start > timeout:
                killed = "timeout"
            elif peak > memory:
                killed = "memory"
            if killed:
                os.killpg(proc.pid, 9)
                proc.wait()
                break
            time.sleep(0.05)
        seconds = time.monotonic() - start
        for t in readers:
            t.join(5)
        try:  # whatever the command left running in its session goes too
            os.killpg(proc.pid, 9)
        except OSError:
            pass
        outcome = Outcome(proc.returncode, b"".join(out).decode("utf-8", "replace"),
                          b"".join(err).decode("utf-8", "replace"), seconds, peak)
        judge(case, outcome, killed)
        for change in outside_changes(before, tree(root), case.output):
            outcome.failures.append(("outside write", change))
        leftovers = [p for p in os.listdir(root / "tmp")] if (root / "tmp").is_dir() else []
        if leftovers:
            outcome.failures.append(("temporary left", ", ".join(sorted(leftovers))))
        return outcome
    finally:
        shutil.rmtree(root, ignore_errors=True)


def last_error(text: str) -> str:
    """The exception line of a traceback (its last unindented line)."""
    lines = [line for line in text.splitlines() if line.strip() and not line[0].isspace()]
    return (lines[-1] if lines else "")[:300]


_RAW = re.compile("[\x00-\x09\x0b-\x1f\x7f-\x9f\u200e\u200f\u202a-\u202e\u2066-\u2069\u2028\u2029\ud800-\udfff]")


def judge(case: Case, o: Outcome, killed: str | None) -> None:
    """The rules: exit 0 or 2; on 2 one line (validate: one per problem, each
    naming the file); quiet on success; never a traceback; nothing raw."""
    f = o.failures
    if killed == "timeout":
        f.append(("timeout", f"still running after {o.seconds:.1f} s"))
        return
    if killed == "memory":
        f.append(("memory", f"{o.peak_rss / 2**30:.1f} GB resident after {o.seconds:.1f} s"))
        return
    both = o.stdout + o.stderr
    if "Traceback" in both:
        f.append(("traceback", last_error(both)))
    if o.returncode not in (0, 2):
        f.append(("exit status", f"{o.returncode}: {last_error(o.stderr)}"))
    lines = o.stderr.splitlines()
    if o.returncode == 0 and o.stderr.strip():
        f.append(("noise", f"exit 0 but stderr says {lines[0][:200]!r}"))
    if o.returncode == 2:
        if not lines:
            f.append(("silent", "exit 2 with nothing on stderr"))
        elif case.command == "validate" and not lines[0].startswith("tour validate:"):
            strays = [line for line in lines if not line.startswith(printable(case.argv[1]))]
            if strays:
                f.append(("noise", f"a validate line not about the file: {strays[0][:200]!r}"))
        elif len(lines) != 1:
            f.append(("lines", f"{len(lines)} lines on stderr: {lines[-1][:200]!r}"))
        if o.stdout and case.command != "validate":
            f.append(("noise", f"exit 2 with output on stdout: {o.stdout[:100]!r}"))
    if _RAW.search(both):
        ch = _RAW.search(both).group()
        f.append(("raw character", f"{unicodedata.name(ch, repr(ch))} reached the terminal"))


# --- in-process: many cases a second -------------------------------------------------


def _limit():
    import resource

    resource.setrlimit(resource.RLIMIT_AS, (MEMORY, MEMORY))


def call_in_worker(function: str, path: str, cwd: str) -> tuple:
    """In the worker: call tour's ``function`` on ``path``; (kind, detail) where
    kind is ok, tour-error or the exception's type name."""
    os.chdir(cwd)
    try:
        if function == "load":
            from tour.tourfile import load
            load(path)
        elif function == "validate":
            from tour.validate import validate
            validate(path)
        elif function == "read_image":
            from tour.images import read_image
            read_image(path)
        elif function == "image_size":
            from tour.images import image_size
            image_size(path)
        else:
            raise AssertionError(function)
    except Exception as e:
        from tour.errors import TourError

        if isinstance(e, TourError):
            return "tour-error", ""
        return type(e).__name__, f"{type(e).__name__}: {(str(e).strip().splitlines() or [''])[0][:200]} {_where(e)}"
    return "ok", ""


def _where(e: BaseException) -> str:
    """The deepest line of tour's own code in an exception's traceback."""
    frames = [f for f in traceback.extract_tb(e.__traceback__) if f"{os.sep}tour{os.sep}" in f.filename]
    return f"(at tour/{frames[-1].filename.rsplit(os.sep + 'tour' + os.sep, 1)[1]}:{frames[-1].lineno})" \
        if frames else ""


class Worker:
    """One process that imports tour once and runs in-process calls, with a
    memory cap and a time limit; restarted after a hang."""

    def __init__(self, timeout: float = TIMEOUT):
        self.timeout = timeout
        self.pool = None

    def _start(self):
        ctx = multiprocessing.get_context("spawn")
        self.pool = ctx.Pool(1, initializer=_limit)

    def call(self, function: str, path: str, cwd: str) -> tuple:
        if self.pool is None:
            self._start()
        start = time.monotonic()
        job = self.pool.apply_async(call_in_worker, (function, path, cwd))
        try:
            kind, detail = job.get(self.timeout)
        except multiprocessing.TimeoutError:
            self.close()
            return "timeout", f"{function} still running after {self.timeout:.0f} s"
        except Exception as e:  # the worker died (a crash in a C library)
            self.close()
            return "worker died", repr(e)
        if time.monotonic() - start > self.timeout:
            return "timeout", f"{function} took {time.monotonic() - start:.1f} s"
        return kind, detail

    def close(self):
        if self.pool is not None:
            self.pool.terminate()
            self.pool.join()
            self.pool = None


def run_in_process(case: Case, worker: Worker, functions=("load", "validate"),
                   target: str | None = None) -> list:
    """The case's tour file (or ``target``, relative to work/) through tour's
    functions in the worker: failures as (kind, detail); nothing may be written."""
    root = Path(tempfile.mkdtemp(prefix="tour-fuzz-"))
    try:
        materialise(case, root)
        before = tree(root)
        failures = []
        target = _fill(target or case.argv[1], root)
        for function in functions:
            kind, detail = worker.call(function, target, str(root / "work"))
            if kind not in ("ok", "tour-error"):
                failures.append((kind, f"{function}: {detail}"))
        for change in outside_changes(before, tree(root), None):
            failures.append(("outside write", change))
        return failures
    finally:
        shutil.rmtree(root, ignore_errors=True)


# --- reproducers ------------------------------------------------------------------


def write_reproducer(case: Case, outcome, folder: Path) -> Path:
    """The case as a folder: its files, the command to run from work/, and what went wrong."""
    folder.mkdir(parents=True, exist_ok=True)
    materialise(case, folder)
    args = " ".join(_shell(a.replace(HERE, "$ROOT")) for a in case.argv)
    (folder / "command.sh").write_text(
        "#!/bin/sh\n# run from anywhere: the case's root is this folder\n"
        f'ROOT="$(cd "$(dirname "$0")" && pwd)"\ncd "$ROOT/work" && exec python -m tour {args}\n')
    failures = outcome if isinstance(outcome, list) else outcome.failures
    lines = [f"note: {case.note}", f"argv: {case.argv!r}", f"output folder: {case.output}"]
    lines += [f"{k}: {d}" for k, d in failures]
    if not isinstance(outcome, list):
        lines += [f"exit: {outcome.returncode} in {outcome.seconds:.2f} s", "stderr:", outcome.stderr[-4000:]]
    (folder / "result.txt").write_text("\n".join(lines) + "\n", errors="backslashreplace")
    return folder


def _shell(text: str) -> str:
    if re.fullmatch(r"[A-Za-z0-9_./:=@$-]+", text):
        return text
    return "'" + text.replace("'", "'\\''") + "'"
