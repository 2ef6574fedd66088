"""The jump transition: the new node's cube fades in over the old one.

The incoming cube is drawn slightly smaller (so it lies in front) with an
opacity rising from 0 to 1 over at most 300 ms; the camera keeps turning
freely meanwhile.
"""

from __future__ import annotations

import time

#: Longest fade, seconds.
FADE = 0.3


class Fade:
    """Opacity over time of a fade started by ``start``; none when disabled."""

    def __init__(self, mode: str = "fade", seconds: float = FADE):
        if mode not in ("fade", "none"):
            raise ValueError(f"transition must be 'fade' or 'none', not {mode!r}")
        self.mode = mode
        self.seconds = min(float(seconds), FADE)
        self._t0: float | None = None

    def start(self) -> None:
        self._t0 = time.perf_counter() if self.mode == "fade" else None

    @property
    def active(self) -> bool:
        return self._t0 is not None and self.opacity() < 1.0

    def opacity(self) -> float:
        """Opacity of the incoming cube now: 0 at the start, 1 when done."""
        if self._t0 is None:
            return 1.0
        t = (time.perf_counter() - self._t0) / self.seconds
        if t >= 1.0:
            self._t0 = None
            return 1.0
        return max(0.0, t)
