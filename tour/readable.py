"""Is this path a file we may open? Answered from ``os.stat`` alone, before
anything is opened: a named pipe or a device would block or never end, and a
path no file can have (too long, a lone surrogate, a NUL) would raise deep
inside a library. Every answer but "yes" is a TourError naming the path.
"""

from __future__ import annotations

import errno
import os
import stat

from .errors import TourError

#: Longest file or folder name and whole path that Linux accepts (bytes).
NAME_MAX = 255
PATH_MAX = 4096

_SPECIAL = ((stat.S_ISFIFO, "a named pipe (FIFO)"), (stat.S_ISCHR, "a character device"),
            (stat.S_ISBLK, "a block device"), (stat.S_ISSOCK, "a socket"))


def status(path) -> os.stat_result | None:
    """``os.stat(path)``, or None when nothing is there (or a folder on the
    way is missing); TourError for a path that cannot name a file at all."""
    shown = os.fspath(path)
    try:
        return os.stat(path)
    except (FileNotFoundError, NotADirectoryError):
        return None
    except UnicodeEncodeError as e:
        bad = shown[e.start] if isinstance(shown, str) and e.start < len(shown) else "?"
        raise TourError(f"{shown}: the path holds \\u{ord(bad):04x}, half of a surrogate "
                        "pair and no character, so no file can have it: fix the path") from None
    except ValueError:  # an embedded NUL
        raise TourError(f"{shown}: the path holds a NUL character, so no file can have "
                        "it: fix the path") from None
    except OSError as e:
        raise TourError(f"{shown}: {_why(shown, e)}") from None


def _why(shown: str, e: OSError) -> str:
    if e.errno == errno.ENAMETOOLONG:
        names = shown.split(os.sep)
        longest = max(len(os.fsencode(n)) for n in names) if names else 0
        if longest > NAME_MAX:
            return (f"a name in the path is {longest} bytes long, more than the "
                    f"{NAME_MAX} a file system allows: shorten it")
        return (f"the path is {len(os.fsencode(shown))} bytes long, more than the "
                f"{PATH_MAX} the system allows: shorten it")
    if e.errno == errno.ELOOP:
        return "symbolic links in the path form a loop: fix the links"
    if e.errno == errno.EACCES:
        return "a folder on the path cannot be entered (permission denied): fix its permissions"
    return f"cannot be read ({e.strerror or e}): check the path"


def regular_file(path, missing: str, folder: str) -> os.stat_result:
    """Make sure ``path`` is a regular file we can read, without opening it.
    ``missing`` and ``folder`` are what the message says (after the path)
    when nothing is there or it is a folder."""
    shown = os.fspath(path)
    st = status(path)
    if st is None:
        raise TourError(f"{shown}: {missing}")
    if stat.S_ISDIR(st.st_mode):
        raise TourError(f"{shown}: {folder}")
    if not stat.S_ISREG(st.st_mode):
        kind = next((name for test, name in _SPECIAL if test(st.st_mode)), "not a regular file")
        raise TourError(f"{shown}: is {kind}, not a file: reading it could block or never "
                        "end; give a regular file")
    if not os.access(path, os.R_OK):
        raise TourError(f"{shown}: cannot be read (permission denied): fix its permissions")
    return st


def open_regular(path, missing: str, folder: str):
    """``open(path, "rb")`` of a checked regular file, opened without blocking
    and checked again once open (the file could have been swapped meanwhile)."""
    regular_file(path, missing, folder)
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | os.O_NOCTTY)
    except OSError as e:
        raise TourError(f"{os.fspath(path)}: {_why(os.fspath(path), e)}") from None
    if not stat.S_ISREG(os.fstat(fd).st_mode):
        os.close(fd)
        raise TourError(f"{os.fspath(path)}: changed into something that is not a regular "
                        "file while being opened: give a regular file")
    os.set_blocking(fd, True)
    return os.fdopen(fd, "rb")
