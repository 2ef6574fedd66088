"""The jump transition: the new node's cube fades in over the old one.

The incoming cube is drawn slightly smaller (so it lies in front) with an
opacity rising from 0 to 1 over at most 300 ms; the camera keeps turning
freely meanwhile. A fade stays ``running`` until the frame at opacity 1 has
been set up (``finish``): whoever draws frames (the window's timer, or
``Viewer.settle``) can tell that one more frame is owed, so a jump never
rests on a blend of two nodes. A first frame that comes within FIRST of
the start is drawn at opacity 0 (the scene draws it as the outgoing cube
alone, a plain frame), so a jump's first frame costs no more than a
turning one; the fade still ends FADE after its start.
"""

from __future__ import annotations

import time

#: Longest fade, seconds.
FADE = 0.3
#: A first frame this soon after the start shows the outgoing cube alone.
FIRST = 0.1


class Fade:
    """Opacity over time of a fade started by ``start``; none when disabled."""

    def __init__(self, mode: str = "fade", seconds: float = FADE):
        if mode not in ("fade", "none"):
            raise ValueError(f"transition must be 'fade' or 'none', not {mode!r}")
        self.mode = mode
        self.seconds = min(float(seconds), FADE)
        self._t0: float | None = None
        self._first = False

    def start(self) -> None:
        self._t0 = time.perf_counter() if self.mode == "fade" else None
        self._first = True

    def delay(self, seconds: float) -> None:
        """Begin a started fade ``seconds`` later (after a turn toward the target)."""
        if self._t0 is not None:
            self._t0 += float(seconds)

    @property
    def active(self) -> bool:
        """Whether the fade still owes frames (its last one at opacity 1 included)."""
        return self._t0 is not None

    def opacity(self) -> float:
        """Opacity of the incoming cube now: 0 at the start, 1 when due to end."""
        if self._t0 is None:
            return 1.0
        elapsed = time.perf_counter() - self._t0
        first, self._first = self._first, False
        if first and elapsed < FIRST:
            return 0.0
        return min(1.0, max(0.0, elapsed / self.seconds))

    def finish(self) -> None:
        """End the fade now (its next frame is the destination alone)."""
        self._t0 = None
