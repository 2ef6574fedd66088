"""Held turning keys: the turn follows the time a key is down, not its repeats.

A press turns by one step at once; a key still down after HOLD_DELAY turns
on at RATE steps a second, by the time elapsed, so however slowly frames
come the view never falls behind the hand and stops when the key is let go.
X's auto-repeat sends a KeyRelease and a KeyPress for every repeat: a
release stops the turn at once, but the key is only forgotten once
REPEAT_GAP passes with no press of it; a press before that (or while the
key is down) is a repeat, coalesced: it does nothing but resume the turn,
which makes up the time since the release.
"""

from __future__ import annotations

from dataclasses import dataclass

#: Seconds a key is down before it turns continuously (a tap is one step).
HOLD_DELAY = 0.25
#: Steps a second while a key is held.
RATE = 18.0
#: Seconds within which a press after a release is X's auto-repeat.
REPEAT_GAP = 0.05


@dataclass
class _Key:
    down: float                    # when it was pressed
    shift: bool
    done: float                    # time up to which its turn has been given
    released: float | None = None  # a release not yet known to be final


class Held:
    """The turning keys down now, by keysym."""

    def __init__(self):
        self.keys: dict[str, _Key] = {}

    def press(self, keysym: str, shift: bool, now: float) -> bool:
        """A KeyPress; True if it is a new press (the caller turns one step),
        False if it is a repeat of a key already down."""
        k = self.keys.get(keysym)
        if k is not None:
            k.released, k.shift = None, shift
            return False
        self.keys[keysym] = _Key(now, shift, now)
        return True

    def release(self, keysym: str, now: float) -> None:
        """A KeyRelease (perhaps half of an auto-repeat pair)."""
        k = self.keys.get(keysym)
        if k is not None:
            k.released = now

    def release_all(self) -> None:
        self.keys.clear()

    @property
    def busy(self) -> bool:
        """Whether any key is down (frames are owed while one is)."""
        return bool(self.keys)

    def advance(self, now: float) -> list[tuple[str, bool, float]]:
        """(keysym, shift, seconds to turn) for each key since the last call;
        keys let go for good are forgotten."""
        out = []
        for keysym, k in list(self.keys.items()):
            # Released: the turn stops there at once. If the release was half
            # of a repeat, its press resumes the turn and makes up the gap.
            end = now if k.released is None else min(now, k.released)
            start = max(k.done, k.down + HOLD_DELAY)
            if end > start:
                out.append((keysym, k.shift, end - start))
            k.done = max(k.done, end)
            if k.released is not None and now - k.released >= REPEAT_GAP:
                del self.keys[keysym]  # let go for good
        return out
