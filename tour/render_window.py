"""The one place that makes VTK render windows.

Without a display VTK tries X first, prints "bad X server connection" and
only then falls back to EGL; offscreen windows here go straight to EGL so
headless commands stay quiet. Nothing is changed in the process environment,
so child processes (a `tour run` started from a test, say) still open X windows.
"""

from __future__ import annotations

import os
import sys

import numpy as np


def render_window(offscreen: bool = True):
    """A vtkRenderWindow without multisampling (it cripples Mesa llvmpipe)."""
    from vtkmodules.vtkRenderingCore import vtkRenderWindow

    window = None
    if offscreen and sys.platform.startswith("linux") and not os.environ.get("DISPLAY"):
        try:
            from vtkmodules.vtkRenderingOpenGL2 import vtkEGLRenderWindow

            window = vtkEGLRenderWindow()
        except ImportError:  # a VTK build without EGL: let VTK choose
            window = None
    if window is None:
        window = vtkRenderWindow()
    window.SetOffScreenRendering(1 if offscreen else 0)
    window.SetMultiSamples(0)
    return window


def window_pixels(window) -> np.ndarray:
    """The window's last rendered frame (back buffer, no re-render) as
    H×W×3 uint8 RGB, row 0 at the top."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter

    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.ShouldRerenderOff()
    grab.Update()
    image = grab.GetOutput()
    w, h, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, 3)
    return np.ascontiguousarray(pixels[::-1])


class DeferredInterrupt:
    """Ctrl-C while VTK renders, held back to a point where Python code runs.

    A KeyboardInterrupt raised inside a Python observer that VTK calls makes
    VTK's wrapping end the process at once ("Caught a Ctrl-C within python,
    exiting program.", exit 1), leaving half-written output behind. Within
    ``with DeferredInterrupt() as ctrl_c:`` a SIGINT is only noted, and
    ``ctrl_c.check()`` (between frames) raises it where our clean-up runs.
    Outside the main thread it changes nothing."""

    def __init__(self):
        self.pending = False
        self._previous = None

    def __enter__(self) -> "DeferredInterrupt":
        import signal
        import threading

        if threading.current_thread() is threading.main_thread():
            self._previous = signal.signal(signal.SIGINT, self._note)
        return self

    def _note(self, signum, frame) -> None:
        self.pending = True

    def check(self) -> None:
        if self.pending:
            self.pending = False
            raise KeyboardInterrupt

    def __exit__(self, *exc) -> None:
        import signal

        if self._previous is not None:
            signal.signal(signal.SIGINT, self._previous)
        self.check()
