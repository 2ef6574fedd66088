"""Whether a key is down now, asked of the X server (XQueryKeymap), not
learnt from the event queue.

On a loaded machine the KeyRelease of a held key can wait in the queue
behind frames and behind stale auto-repeat presses; the keymap says at once
that the key is up. Only for VTK's X11 windows; elsewhere (or if libX11
cannot be loaded) ``down`` answers None and the events alone are trusted.
"""

from __future__ import annotations

import ctypes
import ctypes.util


class Keyboard:
    """The X keymap of one VTK render window's display connection."""

    def __init__(self, window):
        self._window = window
        self._x = self._display = None
        self._codes: dict[str, int] = {}

    def _open(self, window) -> None:
        """Find the window's X display connection (it exists once the window
        is shown, so this is done at the first question)."""
        if not window.IsA("vtkXOpenGLRenderWindow"):
            return
        try:
            pointer = window.GetGenericDisplayId()   # '_0000562d53f7d000_p_void'
            display = int(pointer[1:].split("_", 1)[0], 16) if isinstance(pointer, str) else 0
            name = ctypes.util.find_library("X11")
            x = ctypes.CDLL(name) if display and name else None
        except (OSError, ValueError, TypeError):
            return
        if x is None:
            return
        x.XQueryKeymap.argtypes = [ctypes.c_void_p, ctypes.c_char_p]
        x.XStringToKeysym.argtypes = [ctypes.c_char_p]
        x.XStringToKeysym.restype = ctypes.c_ulong
        x.XKeysymToKeycode.argtypes = [ctypes.c_void_p, ctypes.c_ulong]
        x.XKeysymToKeycode.restype = ctypes.c_ubyte
        self._x, self._display = x, ctypes.c_void_p(display)

    def _code(self, keysym: str) -> int:
        if keysym not in self._codes:
            sym = self._x.XStringToKeysym(keysym.encode("ascii", "replace"))
            self._codes[keysym] = self._x.XKeysymToKeycode(self._display, sym) if sym else 0
        return self._codes[keysym]

    def down(self, keysym: str) -> bool | None:
        """True if the key is down now, False if up, None if unknown."""
        if self._window is not None:
            window, self._window = self._window, None
            self._open(window)
        if self._x is None:
            return None
        code = self._code(keysym)
        if not code:
            return None
        keys = ctypes.create_string_buffer(32)
        self._x.XQueryKeymap(self._display, keys)
        return bool(keys.raw[code // 8] & (1 << (code % 8)))
