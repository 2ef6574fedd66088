"""POV-Ray back-end: the user's .pov scene as they have it, with our camera.

Each view is a small wrapper scene that #includes the user's file and then
declares a camera; POV-Ray uses the last camera declared, so ours wins.
POV-Ray's world is left-handed and y-up; ours is right-handed and z-up:
our (x, y, z) is POV-Ray's (x, z, y). Swapping y and z is a reflection, so
the camera's vectors are given explicitly (direction of length 1; right and
up of length 2·tan(fov/2)·aspect and 2·tan(fov/2)); POV-Ray draws ``right``
toward the image's right and ``up`` toward its top, whatever the handedness.

A scene is a program (#fopen, #read, #write, photon files), so POV-Ray runs
confined (sandbox.py): it reads only the scene's folder and POV-Ray's own
files (include path, configuration), writes only its temporary work folder,
executes nothing but itself; its configuration (a povray.conf of ours, found
through HOME) forbids shell-outs, and no povray.ini from POVINI, the user's
home or the scene's folder is read. A refused file is one line naming it.
"""

from __future__ import annotations

import math
import os
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np

from ..conventions import POVRAY_WORLD, povray_camera
from ..errors import TourError
from ..images import read_image
from . import sandbox, scratch
from .base import Renderer

#: no display window, PNG, antialiasing on (adaptive, threshold 0.3)
DEFAULT_ARGS = ["-D", "+FN", "+A0.3", "+AM2", "+R3"]

#: per --quality preset: anti-aliasing switches and radiosity settings (None:
#: none, the scene's own lights only). The radiosity samples go to a file in
#: the work folder and are loaded by every later view of the worker, so the
#: six faces of a node (and its neighbours) share one cache: no seams from
#: samples placed differently per face, and less work per face. POV-Ray 3.7
#: ignores ``save_file``/``load_file`` in the scene (with a warning): the file
#: is named on the command line (RADIOSITY_FILE), and it keeps every view's samples.
PRESETS = {
    "draft": {"args": [], "radiosity": None},
    "good": {"args": ["+A0.1", "+AM2", "+R3"],
             "radiosity": "pretrace_start 0.08 pretrace_end 0.02 count 120 nearest_count 6 "
                          "error_bound 0.5 recursion_limit 1 low_error_factor 0.5 "
                          "gray_threshold 0 brightness 1 always_sample off"},
    "best": {"args": ["+A0.03", "+AM2", "+R4"],
             "radiosity": "pretrace_start 0.08 pretrace_end 0.01 count 400 nearest_count 8 "
                          "error_bound 0.3 recursion_limit 2 low_error_factor 0.5 "
                          "gray_threshold 0 brightness 1 always_sample off"},
}

#: the radiosity cache's switches: its name, written after each view (+RFO),
#: read before every view after the first (+RFI)
RADIOSITY_FILE = "radiosity.rca"

#: quiet but for warnings and fatal errors, which name the file and line (``-GA``
#: would silence them too); they change no pixel, so they are not in the fingerprint
MESSAGES = ["-GD", "-GR", "-GS"]

#: POV-Ray's own user configuration (it cannot loosen the system's):
#: no shell-outs; the file rules state the same policy as the sandbox (POV-Ray
#: 3.7 ignores them, bug FS326, so the sandbox is what enforces them).
CONF = """[File I/O Security]
restricted
[Shellout Security]
forbidden
[Permitted Paths]
{paths}
"""


def pov(v) -> str:
    """A vector in our frame as a POV-Ray vector literal (y and z swapped)."""
    x, y, z = (float(c) for c in v)
    return f"<{x!r}, {z!r}, {y!r}>"


class PovRayRenderer(Renderer):
    """Renders a .pov scene with Debian's ``povray``; ``--option`` strings are
    POV-Ray command-line switches (e.g. ``+A0.1``, ``+Q9``) passed through."""

    name = "povray"
    scene_code = True
    depth = False  # POV-Ray 3.7 has no depth output: its nodes have none

    def __init__(self, scene, up: str = "z", options=(), allow_commands: bool = False, **more):
        super().__init__(scene, up, options, allow_commands, **more)
        exe = shutil.which("povray")
        if exe is None:
            raise TourError(f"{self.scene}: the povray renderer needs POV-Ray; install it "
                            "(Debian: apt-get install povray)")
        self.exe = os.path.realpath(exe)
        self.scene = self.scene.resolve()
        self.confined = sandbox.abi() > 0
        if not self.confined and not allow_commands:
            raise TourError(f"{self.scene}: cannot confine POV-Ray here (it needs Linux 5.13 "
                            "or later with Landlock on); pass --allow-scene-commands to let "
                            "the scene read and write with your permissions")
        self.tmp = scratch.make(self.name, self)
        self.work = self.tmp / "work"
        self.home = self.tmp / "home"
        self.work.mkdir()
        self.reads = [self.scene.parent, *_povray_files(self.exe), *_user_library_paths(options)]
        conf = self.home / ".povray" / "3.7" / "povray.conf"
        conf.parent.mkdir(parents=True)
        conf.write_text(CONF.format(paths="\n".join(
            [f'read* = "{p}"' for p in self.reads] + [f'read+write* = "{self.work}"'])))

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
        wrapper = self.work / "view.pov"
        wrapper.write_text(f'#include "{self.scene}"\n{self._radiosity()}{camera}')
        out = self.work / "view.png"
        out.unlink(missing_ok=True)
        cmd = [self.exe, f"+I{wrapper.name}", f"+O{out.name}", f"+W{w}", f"+H{h}",
               f"+L{self.scene.parent}", *DEFAULT_ARGS, *PRESETS[self.preset]["args"],
               *([f"+WT{self.threads}"] if self.threads else []), *self._cache(), *MESSAGES,
               *self.options]
        if self.confined:
            cmd = sandbox.command(cmd, read=[*self.reads, self.home, "/etc/povray"],
                                  write=[self.work], execute=[self.exe])
        env = {k: v for k, v in os.environ.items() if k != "POVINI"}
        env["HOME"] = str(self.home)  # our povray.conf, and no user povray.ini
        run = subprocess.run(cmd, cwd=self.work, capture_output=True, text=True, env=env)
        if run.returncode != 0 or not out.exists():
            raise TourError(self._failure(run.stderr))
        if "shellout" in run.stderr.lower() and "prohibited" in run.stderr.lower():
            raise TourError(f"{self.scene}: POV-Ray shell-outs (Pre_Scene_Command and the like, "
                            "from --option or an ini file) are forbidden in a bake; drop them")
        return read_image(out)[..., :3]

    def _radiosity(self) -> str:
        """The preset's radiosity block."""
        settings = PRESETS[self.preset]["radiosity"]
        if settings is None:
            return ""
        return f"global_settings {{ radiosity {{ {settings} }} }}\n"

    def _cache(self) -> list[str]:
        """The switches that save the radiosity samples and load earlier views' ones."""
        if PRESETS[self.preset]["radiosity"] is None:
            return []
        load = ["+RFI"] if (self.work / RADIOSITY_FILE).exists() else []
        return [*load, "+RFO", f"+RF{RADIOSITY_FILE}"]

    def _failure(self, stderr: str) -> str:
        """POV-Ray's error as one line; a file the sandbox refused says so."""
        text = _unwrap(stderr)
        where = [w for w in re.findall(r"File '([^']*)' line (\d+):", text)
                 if Path(w[0]).name != "view.pov"]  # not our wrapper (an unclosed brace)
        at = f"{where[-1][0]}:{where[-1][1]}" if where else str(self.scene)
        path, mode = _refused_file(text)
        if path is not None:
            resolved = Path(os.path.normpath(self.scene.parent / path))
            if mode == "read" and not any(_inside(resolved, d) for d in self.reads):
                return (f"{at}: reading {path} is refused: a POV-Ray scene may read only "
                        f"files under its own folder ({self.scene.parent}) and POV-Ray's "
                        "include path; copy the file beside the scene")
            if mode in ("write", "append") and (os.path.isabs(path) or ".." in Path(path).parts):
                return (f"{at}: writing {path} is refused: a POV-Ray scene may write only "
                        "into the bake's temporary folder; write to a plain file name, "
                        "without a folder")
        return f"{at}: POV-Ray failed: {_last_error(text)}"

    @classmethod
    def fingerprint(cls) -> dict:
        return {"args": DEFAULT_ARGS, "presets": PRESETS, "cache": RADIOSITY_FILE}

    def close(self) -> None:
        scratch.close(getattr(self, "tmp", None))


def _povray_files(exe: str) -> list[Path]:
    """POV-Ray's own read-only files beside its install prefix (include path,
    ini folder): ``<prefix>/share/povray-3.*``."""
    prefix = Path(exe).parent.parent
    return sorted((prefix / "share").glob("povray-3*"))


def _user_library_paths(options) -> list[Path]:
    """Folders the user named with ``--option +L<dir>``: theirs to grant."""
    out = []
    for opt in options:
        m = re.match(r"(?:\+L|Library_Path=)(.+)", opt, re.I)
        if m:
            out.append(Path(m.group(1).strip('"')).resolve())
    return out


def _unwrap(text: str) -> str:
    """POV-Ray's messages as written: it cuts lines of 80 characters, inside
    a word where it must, else before a space that starts the next line."""
    out, last = [], 0
    for line in text.split("\n"):
        if out and (last >= 80 or (line.startswith(" ") and not line.startswith("  ")
                                   and out[-1].strip())):
            out[-1] += line
        else:
            out.append(line)
        last = len(line)
    return "\n".join(out)


def _refused_file(text: str) -> tuple[str | None, str | None]:
    """(path, "read"/"write"/"append") of the file POV-Ray could not open."""
    m = re.search(r"Cannot open user file (.+?) \((read|write|append)\)", text)
    if m:
        return m.group(1), m.group(2)
    m = re.search(r"Cannot (?:find|open include) file '?(.+?)'?(?:,| even|\.?\n|\.?$)", text, re.M)
    if m:
        return m.group(1), "read"
    return None, None


def _inside(path: Path, folder) -> bool:
    try:
        return Path(os.path.realpath(path)).is_relative_to(os.path.realpath(folder))
    except OSError:
        return False


def _last_error(text: str) -> str:
    """The most telling line: the parse error, else the last error, else the last line."""
    lines = [l.strip() for l in text.splitlines() if l.strip()]
    parse = [l.split("Parse Error:", 1)[1].strip() for l in lines
             if "Parse Error:" in l and "Possible Parse Error" not in l]
    errors = [l for l in lines if "error" in l.lower()]
    return (parse or errors or lines or ["no output"])[-1]
