"""Run a renderer confined by Linux Landlock: it may read only the folders it
is given, write only the ones it is given, and execute only the programs it
is given; the kernel refuses everything else (EACCES), whatever the path
spelling (``..``, symlinks) or the tool's own configuration says.

POV-Ray 3.7's ``povray.conf`` cannot do this itself: a typo in its parser
ignores ``[File I/O Security]`` (POV-Ray bug FS326, present in Debian's
3.7.0.10), so its permitted paths are never checked.

This file is also a script, run with ``python -I -S sandbox.py POLICY -- CMD``:
it confines itself and execs CMD, so the confinement starts before the tool
does and nothing is done between fork and exec. Standard library only.
"""

from __future__ import annotations

import ctypes
import functools
import json
import os
import sys

# syscall numbers are the same on every Linux architecture (added in 5.13)
_CREATE, _ADD_RULE, _RESTRICT = 444, 445, 446
_PATH_BENEATH = 1
_VERSION = 1
_NO_NEW_PRIVS = 38
_SET_PDEATHSIG = 1

EXECUTE, WRITE_FILE, READ_FILE, READ_DIR = 1 << 0, 1 << 1, 1 << 2, 1 << 3
#: remove dir/file, make char/dir/reg/sock/fifo/block/sym
_MAKE = sum(1 << b for b in range(4, 13))
_REFER, _TRUNCATE, _IOCTL_DEV = 1 << 13, 1 << 14, 1 << 15
#: rights that apply to a file (the rest are about directory entries)
_FILE_RIGHTS = EXECUTE | WRITE_FILE | READ_FILE | _TRUNCATE | _IOCTL_DEV

READ = READ_FILE | READ_DIR
WRITE = READ | WRITE_FILE | _MAKE | _TRUNCATE

#: folders a dynamically linked program needs to start (loader, libraries)
#: and nothing else; /etc/ld.so.cache is the loader's index.
SYSTEM = ["/lib", "/lib32", "/lib64", "/usr/lib", "/usr/lib32", "/usr/lib64",
          "/usr/local/lib", "/etc/ld.so.cache", "/sys/devices/system/cpu"]


def _libc():
    libc = ctypes.CDLL(None, use_errno=True)
    libc.syscall.restype = ctypes.c_long
    return libc


@functools.lru_cache(maxsize=None)
def abi() -> int:
    """The kernel's Landlock ABI version, 0 when Landlock is missing or off."""
    if not sys.platform.startswith("linux"):
        return 0
    try:
        v = _libc().syscall(_CREATE, None, ctypes.c_size_t(0), ctypes.c_uint32(_VERSION))
    except (OSError, AttributeError):
        return 0
    return max(int(v), 0)


def _handled(version: int) -> int:
    rights = EXECUTE | READ | WRITE
    if version >= 2:
        rights |= _REFER
    if version >= 3:
        rights |= _TRUNCATE
    if version >= 5:
        rights |= _IOCTL_DEV
    return rights


class _PathBeneath(ctypes.Structure):
    _pack_ = 1
    _fields_ = [("allowed_access", ctypes.c_uint64), ("parent_fd", ctypes.c_int32)]


def confine(read=(), write=(), execute=(), only_execute: bool = False) -> None:
    """Restrict this process and its children for good: read files under
    ``read``, create and write under ``write``, execute under ``execute``
    (and start from SYSTEM); with ``only_execute``, restrict execution only.
    Paths that do not exist are skipped."""
    version = abi()
    if version < 1:
        raise OSError("Landlock is not available")
    libc = _libc()
    handled = EXECUTE if only_execute else _handled(version)
    attr = (ctypes.c_uint64 * 3)(handled, 0, 0)  # fs, net (ABI 4), scoped (ABI 6)
    fd = libc.syscall(_CREATE, ctypes.byref(attr), ctypes.c_size_t(8), ctypes.c_uint32(0))
    if fd < 0:
        raise OSError(ctypes.get_errno(), "landlock_create_ruleset failed")
    rules: dict[str, int] = {}
    for paths, rights in ((SYSTEM, READ | EXECUTE), (read, READ), (write, WRITE),
                          (execute, READ | EXECUTE)):
        for p in paths:
            rules[os.path.realpath(p)] = rules.get(os.path.realpath(p), 0) | rights
    try:
        for path, rights in rules.items():
            if not rights & handled:
                continue
            try:
                pfd = os.open(path, os.O_PATH | os.O_CLOEXEC)
            except FileNotFoundError:
                continue
            try:
                if not os.path.isdir(path):
                    rights &= _FILE_RIGHTS
                rule = _PathBeneath(rights & handled, pfd)
                if libc.syscall(_ADD_RULE, fd, _PATH_BENEATH, ctypes.byref(rule),
                                ctypes.c_uint32(0)) < 0:
                    raise OSError(ctypes.get_errno(), f"landlock_add_rule failed for {path}")
            finally:
                os.close(pfd)
        if libc.prctl(_NO_NEW_PRIVS, 1, 0, 0, 0) != 0:
            raise OSError(ctypes.get_errno(), "prctl(PR_SET_NO_NEW_PRIVS) failed")
        if libc.syscall(_RESTRICT, fd, ctypes.c_uint32(0)) < 0:
            raise OSError(ctypes.get_errno(), "landlock_restrict_self failed")
    finally:
        os.close(fd)


def command(cmd: list[str], read=(), write=(), execute=(), only_execute: bool = False) -> list[str]:
    """The argv that runs ``cmd`` confined (see ``confine``)."""
    policy = json.dumps({"read": [str(p) for p in read], "write": [str(p) for p in write],
                         "execute": [str(p) for p in execute], "only_execute": only_execute,
                         "parent": os.getpid()})
    return [sys.executable, "-I", "-S", os.path.abspath(__file__), policy, "--", *cmd]


def _main(argv: list[str]) -> None:
    policy, sep, cmd = argv[0], argv[1], argv[2:]
    if sep != "--" or not cmd:
        sys.exit("usage: sandbox.py POLICY -- COMMAND [ARG...]")
    p = json.loads(policy)
    # the tool dies with the process that started it (a terminated worker),
    # also when that happened before this line
    _libc().prctl(_SET_PDEATHSIG, 9, 0, 0, 0)
    if os.getppid() != p["parent"]:
        sys.exit(1)
    try:
        confine(p["read"], p["write"], p["execute"], p["only_execute"])
    except OSError as e:
        print(f"tour sandbox: cannot confine {cmd[0]}: {e}", file=sys.stderr)
        sys.exit(126)
    os.execv(cmd[0], cmd)


if __name__ == "__main__":
    _main(sys.argv[1:])
