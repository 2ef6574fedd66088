"""Radiance back-end: a .rad scene (compiled once with oconv) or an octree,
rendered with rpict as the report's make6 does: ``-vh 90 -vv 90 -vd <axis>``
with ``-vu 0 0 1`` for the four side faces and ``-vu 0 1 0`` for the top and
bottom (DESIGN.md §2's face frames are exactly rpict's). Radiance scenes are
already in our frame (z up). Views are float32 radiance; the bake keeps them
as .hdr and writes tone-mapped 8-bit faces beside them.

The rpict and oconv binaries come from the pyradiance wheel (or PATH).
``--option`` strings are rpict switches passed through (``-ab 1``, ``-aa .1``);
``ssaa=K`` renders K times larger and area-averages down (rpict has no
supersampling of its own).

A ``!`` line in a scene is a shell command oconv (and rpict, reading an
unfrozen octree) would run; such a scene is refused, naming the line, unless
the user passes ``--allow-scene-commands``. Without it the tools also run
where the kernel lets them execute nothing but themselves (sandbox.py), so a
command the scan missed fails instead of running. Our octree is frozen
(``oconv -f``): rpict never reads the scene files again.
"""

from __future__ import annotations

import math
import os
import re
import shutil
import subprocess
from pathlib import Path

import cv2
import numpy as np

from ..errors import TourError
from ..images import read_image
from . import sandbox, scratch
from .base import Renderer, parse_options
from .radiance_commands import scene_commands
from .radiance_model import MODEL, SKY, convert

ALLOW = ("pass --allow-scene-commands to run scene commands; they run programs through "
         "the shell with your permissions")

#: repeatable by default: no pixel jitter, one sample per pixel, and rpict
#: told not to change the resolution to fit the view's aspect (-pa 0)
DEFAULT_ARGS = ["-ps", "1", "-pj", "0", "-pa", "0", "-dj", "0"]
#: after the user's switches for a depth render: one ray through each pixel's
#: centre whatever the user chose for the picture, and no indirect light
#: (the depth render's picture is not kept)
DEPTH_ARGS = ["-ps", "1", "-pj", "0", "-ab", "0"]
#: a ray that hits nothing: rpict's distance is FHUGE (1e10) or more
MISSED = 1e9

#: changes when the conversion of models (radiance_model.py) changes their pixels
MODEL_VERSION = 1

#: per --quality preset: ambient bounces (-ab) and their accuracy, and
#: supersampling. good and best keep an ambient cache (-af) that every view
#: of the bake reads and adds to (one file for all local workers, which
#: rpict locks while writing; a Dask worker's own): the faces of a node and
#: its neighbours share their indirect light, so no seam comes from values
#: interpolated differently per face, and no worker computes them again.
PRESETS = {
    "draft": {"args": [], "ssaa": 1},
    "good": {"args": ["-ab", "2", "-aa", "0.15", "-ar", "128", "-ad", "1024", "-as", "256",
                      "-lw", "0.002"], "ssaa": 2},
    "best": {"args": ["-ab", "3", "-aa", "0.1", "-ar", "256", "-ad", "2048", "-as", "512",
                      "-lw", "0.001"], "ssaa": 3},
}


def _tool(name: str) -> str:
    try:
        import pyradiance

        exe = Path(pyradiance.BINPATH) / name
        if exe.exists():
            return str(exe)
    except ImportError:
        pass
    found = shutil.which(name)
    if found is None:
        from ..extras import install

        raise TourError(f"the radiance renderer needs {name}; {install('radiance')} "
                        "(the pyradiance wheel carries rpict and oconv)")
    return found


def _env() -> dict:
    """rpict's environment: RAYPATH includes pyradiance's library (.cal files)."""
    env = dict(os.environ)
    try:
        import pyradiance

        lib = str(Path(pyradiance.__file__).parent / "lib")
        env["RAYPATH"] = os.pathsep.join(p for p in (".", env.get("RAYPATH"), lib) if p)
    except ImportError:
        pass
    return env


class RadianceRenderer(Renderer):
    """rpict views of a Radiance scene; see the module docstring."""

    name = "radiance"
    hdr = True
    scene_code = True

    def __init__(self, scene, up: str = "z", options=(), allow_commands: bool = False, **more):
        super().__init__(scene, up, options, allow_commands, **more)
        self.model = self.scene.suffix.lower() not in (".rad", ".oct")
        if up != "z" and not self.model:
            raise TourError(f"{self.scene}: Radiance scenes are z-up already; drop --up y")
        preset = PRESETS[self.preset]
        defaults = {"ssaa": preset["ssaa"], **(MODEL if self.model else {})}
        self.config, args = parse_options(options, defaults, str(self.scene))
        self.args = [*preset["args"], *args]  # the user's switches come last and win
        self.scene = self.scene.resolve()
        commands = [] if allow_commands or self.model else scene_commands(self.scene)
        if commands:
            c = commands[0]
            raise TourError(f"{c.file}:{c.line}: the scene runs the command {c.text!r}; {ALLOW}")
        self.rpict = _tool("rpict")
        self.tmp = scratch.make(self.name, self)
        if preset["args"]:  # one ambient file for the whole bake where its workers share a disk
            ambient = (self.shared or self.tmp) / "ambient.amb"
            self.args = ["-af", str(ambient), *self.args]
        try:
            if self.model:  # a model: our own scene of it, under a gensky sky
                self.scene = convert(self.scene, up, self.tmp, self.config, _tool)
            self._compile()
        except BaseException:
            self.close()
            raise

    def _compile(self) -> None:
        if self.scene.suffix.lower() == ".oct":
            self.octree = self.scene
            return
        self.octree = self.tmp / "scene.oct"
        with open(self.octree, "wb") as f:
            # "./" so that a file name starting with "!" is not a command
            run = subprocess.run(self._confined([_tool("oconv"), "-f", f"./{self.scene.name}"]),
                                 stdout=f, stderr=subprocess.PIPE, text=False,
                                 cwd=self.scene.parent, env=_env())
        stderr = run.stderr.decode(errors="replace")
        self._check_refused(stderr)
        if run.returncode != 0:
            raise TourError(f"{self.scene}: oconv failed: {stderr.strip()[-300:]}")

    def _confined(self, cmd: list[str]) -> list[str]:
        """``cmd`` allowed to execute nothing but itself, unless the user allows
        scene commands or the kernel cannot confine."""
        if self.allow_commands or sandbox.abi() < 1:
            return cmd
        return sandbox.command(cmd, execute=[cmd[0]], only_execute=True)

    def _check_refused(self, stderr: str) -> None:
        """A command the scan did not see, that the sandbox stopped."""
        if not self.allow_commands and ('bad status from "!' in stderr
                                        or "cannot execute" in stderr):
            line = next((l for l in stderr.splitlines() if "!" in l), stderr.strip())
            raise TourError(f"{self.scene}: the scene ran a command and was stopped "
                            f"({line.strip()}); {ALLOW}")

    def view(self, eye, forward, up, fov: float, size: tuple[int, int]) -> np.ndarray:
        w, h = size
        k = max(1, int(self.config["ssaa"]))
        out = self._rpict(eye, forward, up, fov, (w, h), k, [])
        image = read_image(out).astype(np.float32)[..., :3]
        if image.shape[:2] != (k * h, k * w):
            raise TourError(f"{self.scene}: rpict wrote {image.shape[1]}x{image.shape[0]}, "
                            f"not {k * w}x{k * h}; do not pass -x/-y/-pa through --option")
        if k > 1:
            image = cv2.resize(image, (w, h), interpolation=cv2.INTER_AREA)
        if self.model:  # daylight is bright: expose a converted model's interior
            image *= np.float32(2.0 ** self.config["exposure"])
        return image

    def view_depth(self, eye, forward, up, fov: float, size: tuple[int, int]) -> np.ndarray:
        """rpict's ``-z`` distances (world units, metres, along each ray from
        the view point) at exactly ``size``, one ray through each pixel's
        centre (``DEPTH_ARGS``: no jitter, no sampling between pixels).
        A ray that hits nothing gets rpict's FHUGE (1e10): ``inf`` here."""
        w, h = size
        z = self.tmp / "view.z"
        z.unlink(missing_ok=True)  # rpict writes into an existing file, not over it
        self._rpict(eye, forward, up, fov, (w, h), 1, [*DEPTH_ARGS, "-z", str(z)])
        data = np.fromfile(z, dtype=np.float32)
        if data.size != w * h:
            raise TourError(f"{self.scene}: rpict wrote {data.size} distances, not {w}x{h}; "
                            "do not pass -x/-y/-pa through --option")
        depth = data.reshape(h, w)
        return np.where(depth < MISSED, depth, np.inf).astype(np.float32)

    def _rpict(self, eye, forward, up, fov, size, k: int, extra: list[str]) -> Path:
        """Run rpict for the view at ``k`` times ``size``; the picture's path."""
        w, h = size
        vv = float(fov)
        vh = math.degrees(2 * math.atan(math.tan(math.radians(fov) / 2) * w / h))
        cmd = [self.rpict, "-vtv", "-vp", *map(repr, map(float, eye)),
               "-vd", *map(repr, map(float, forward)), "-vu", *map(repr, map(float, up)),
               "-vh", repr(vh), "-vv", repr(vv), "-x", str(k * w), "-y", str(k * h),
               *DEFAULT_ARGS, *self.args, *extra, str(self.octree)]
        out = self.tmp / "view.hdr"
        with open(out, "wb") as f:
            run = subprocess.run(self._confined(cmd), stdout=f, stderr=subprocess.PIPE,
                                 cwd=self.scene.parent, env=_env())
        self._check_refused(run.stderr.decode(errors="replace"))
        if run.returncode != 0:
            raise TourError(f"{self.scene}: rpict failed: "
                            f"{_rpict_error(run.stderr.decode(errors='replace'))}; check the "
                            "scene and the rpict switches passed with --option")
        return out

    @classmethod
    def fingerprint(cls) -> dict:
        return {"args": DEFAULT_ARGS, "presets": PRESETS, "sky": SKY, "model": MODEL_VERSION}

    def close(self) -> None:
        scratch.close(getattr(self, "tmp", None))


def _rpict_error(stderr: str) -> str:
    """rpict's telling line (its last fatal, system, internal or consistency
    error, else its last line), at most 300 characters: the rest is warnings
    and its ray count and timing."""
    lines = [line.strip() for line in stderr.splitlines() if line.strip()]
    errors = [line for line in lines if re.search(r"\b(fatal|system|internal|consistency) - ", line)]
    return (errors or lines or ["no output"])[-1][-300:]
