"""POV-Ray back-end: the user's .pov scene as they have it, with our camera.

Each view is a small wrapper scene that #includes the user's file and then
declares a camera; POV-Ray uses the last camera declared, so ours wins.
POV-Ray's world is left-handed and y-up; ours is right-handed and z-up:
our (x, y, z) is POV-Ray's (x, z, y). Swapping y and z is a reflection, so
the camera's vectors are given explicitly (direction of length 1; right and
up of length 2·tan(fov/2)·aspect and 2·tan(fov/2)); POV-Ray draws ``right``
toward the image's right and ``up`` toward its top, whatever the handedness.

POV-Ray refuses to write outside its permitted paths (povray.conf), so it
runs in a temporary folder with the scene's folder as a library path (+L),
writes there, and we read the picture back.
"""

from __future__ import annotations

import math
import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np

from ..conventions import POVRAY_WORLD, povray_camera
from ..errors import TourError
from ..images import read_image
from .base import Renderer

#: quiet, no display window, PNG, antialiasing on (adaptive, threshold 0.3)
DEFAULT_ARGS = ["-D", "-GA", "+FN", "+A0.3", "+AM2", "+R3"]


def pov(v) -> str:
    """A vector in our frame as a POV-Ray vector literal (y and z swapped)."""
    x, y, z = (float(c) for c in v)
    return f"<{x!r}, {z!r}, {y!r}>"


class PovRayRenderer(Renderer):
    """Renders a .pov scene with Debian's ``povray``; ``--option`` strings are
    POV-Ray command-line switches (e.g. ``+A0.1``, ``+Q9``) passed through."""

    name = "povray"

    def __init__(self, scene, up: str = "z", options=()):
        super().__init__(scene, up, options)
        self.exe = shutil.which("povray")
        if self.exe is None:
            raise TourError(f"{self.scene}: the povray renderer needs POV-Ray; install it "
                            "(Debian: apt-get install povray)")
        self.scene = self.scene.resolve()
        self.tmp = Path(tempfile.mkdtemp(prefix="tour-povray-"))

    def view(self, eye, forward, up, fov: float, size: tuple[int, int]) -> np.ndarray:
        f = np.asarray(forward, float)
        f = f / np.linalg.norm(f)
        u = np.asarray(up, float)
        u = u - f * np.dot(u, f)
        u = u / np.linalg.norm(u)
        r = np.cross(f, u)  # right-handed: image right
        return self._render(eye, f, r, u, fov, size)

    def face(self, eye, face: str, n: int) -> np.ndarray:
        """Face ``face`` through the camera `conventions.povray_camera` names
        for it (the one mapping of our faces onto POV-Ray's world)."""
        back = POVRAY_WORLD.T  # POV-Ray's coordinates to ours
        d, r, u = (back @ v for v in povray_camera(face))
        return self._render(eye, d, r, u, 90.0, (n, n))

    def _render(self, eye, f, r, u, fov: float, size: tuple[int, int]) -> np.ndarray:
        """POV-Ray's picture from ``eye`` with unit forward, right and up ``f, r, u``
        (our frame), vertical aperture ``fov``."""
        w, h = size
        t = math.tan(math.radians(fov) / 2)
        camera = (f"camera {{ perspective location {pov(eye)} direction {pov(f)}\n"
                  f"  right {pov(2 * t * w / h * r)} up {pov(2 * t * u)} }}\n")
        wrapper = self.tmp / "view.pov"
        wrapper.write_text(f'#include "{self.scene}"\n{camera}')
        out = self.tmp / "view.png"
        out.unlink(missing_ok=True)
        cmd = [self.exe, f"+I{wrapper.name}", f"+O{out.name}", f"+W{w}", f"+H{h}",
               f"+L{self.scene.parent}", *DEFAULT_ARGS, *self.options]
        run = subprocess.run(cmd, cwd=self.tmp, capture_output=True, text=True)
        if run.returncode != 0 or not out.exists():
            raise TourError(f"{self.scene}: POV-Ray failed: {_last_error(run.stderr)}")
        return read_image(out)[..., :3]

    @classmethod
    def fingerprint(cls) -> dict:
        return {"args": DEFAULT_ARGS}

    def close(self) -> None:
        shutil.rmtree(self.tmp, ignore_errors=True)


def _last_error(text: str) -> str:
    lines = [l.strip() for l in text.splitlines() if l.strip()]
    errors = [l for l in lines if "error" in l.lower()]
    return (errors or lines or ["no output"])[-1]
