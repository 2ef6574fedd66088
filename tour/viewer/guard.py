"""Failures inside the window's callbacks: shown in the HUD, logged once.

VTK calls Python observers from C++ and prints whatever they raise, a full
traceback per event, so one bug repeats in the terminal every frame. Every
callback the window registers goes through a Guard instead: the viewer goes
on, the HUD says what failed, and the log gets one line per distinct failure
(where it happened and what it was; the traceback only at DEBUG level).
Ctrl-C in the terminal, which Python raises inside whichever callback runs
next, quits the viewer as ``q`` does.
"""

from __future__ import annotations

import functools
import logging
import traceback
from pathlib import Path

from ..errors import printable

log = logging.getLogger("tour.viewer")

#: The tour package's folder: failures are placed at its innermost frame.
PACKAGE = Path(__file__).resolve().parent.parent


class Guard:
    """Wraps callbacks; ``say`` shows a line in the HUD, ``quit`` ends the loop."""

    def __init__(self, say, quit):
        self.say, self.quit = say, quit
        self.seen: set[tuple[str, str]] = set()

    def __call__(self, fn):
        """``fn`` that never raises: failures go to ``failed``."""
        @functools.wraps(fn)
        def guarded(*args):
            try:
                return fn(*args)
            except KeyboardInterrupt:
                self.quit()
            except Exception as e:  # noqa: BLE001 - the point: nothing escapes into VTK
                self.failed(e)
        return guarded

    def failed(self, e: Exception) -> None:
        """Show ``e`` in the HUD; log it the first time it happens at its place."""
        where = _place(e)
        what = printable(f"{type(e).__name__} at {where}: {e}")[:300]
        try:
            self.say(f"internal error, the viewer goes on: {what}")
        except Exception:  # noqa: BLE001 - the HUD itself failing must not loop back here
            pass
        key = (type(e).__name__, where)
        if key not in self.seen:
            self.seen.add(key)
            log.error("tour run: internal error in the viewer (shown once): %s", what)
            log.debug("traceback", exc_info=e)


def _place(e: BaseException) -> str:
    """file:line of the innermost frame in this package (else the innermost)."""
    frames = traceback.extract_tb(e.__traceback__)
    ours = [f for f in frames if Path(f.filename).resolve().is_relative_to(PACKAGE)]
    f = (ours or frames or [None])[-1]
    return "?" if f is None else f"{Path(f.filename).name}:{f.lineno}"
