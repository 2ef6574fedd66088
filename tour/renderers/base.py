"""The small interface every bake back-end implements, and the registry of
back-ends by name (``vtk``, ``povray``, ``radiance``).

A renderer draws perspective views of one scene from any eye; the six faces
of a node are six such views (DESIGN.md §2). Back-ends are imported only when
used, so a missing optional tool fails with a message, not at import time.
"""

from __future__ import annotations

from importlib import import_module
from pathlib import Path

import numpy as np

from .. import geometry as g
from ..errors import TourError

#: name -> "module:Class"; adding a back-end is adding a file and a line here.
REGISTRY = {
    "vtk": "tour.renderers.vtk:VTKRenderer",
    "povray": "tour.renderers.povray:PovRayRenderer",
    "radiance": "tour.renderers.radiance:RadianceRenderer",
}

#: scene file suffix -> default renderer
SUFFIXES = {".pov": "povray", ".rad": "radiance", ".oct": "radiance"}

#: quality presets, fastest first; each back-end maps them onto its own settings
PRESETS = ("draft", "good", "best")


class Renderer:
    """Draws views of one scene. Subclasses set ``name`` and ``hdr`` and
    implement ``view``; ``face`` and ``settings`` come for free.

    ``up`` is the scene's up axis ("z" or "y"); ``options`` are strings the
    user passed with ``--option``, each back-end reads them its own way.
    ``allow_commands`` (``--allow-scene-commands``) lets a scene that is a
    program run commands and files with the user's permissions. ``preset``
    is one of PRESETS; ``threads`` the threads one render may use (None: all
    cores; a bake's pool workers take one each, so K workers use K cores).
    ``environment`` is an HDR image of the surroundings (or None: a sky).
    ``shared`` is a folder every worker of one bake on this machine can
    write, for caches they share (Radiance's ambient file), or None.
    """

    name = "base"
    #: True when views are float32 radiance (HDR), False for uint8 RGB.
    hdr = False
    #: True when scene files are programs (POV-Ray, Radiance): such back-ends
    #: confine them and take ``allow_commands``.
    scene_code = False
    #: True when the back-end gives each pixel's ray distance (``view_depth``);
    #: False (POV-Ray 3.7 has no depth output): its nodes are baked without depth.
    depth = True

    def __init__(self, scene, up: str = "z", options=(), allow_commands: bool = False,
                 preset: str = "draft", threads: int | None = None, environment=None,
                 shared=None):
        self.scene = Path(scene)
        self.shared = Path(shared) if shared else None
        if preset not in PRESETS:
            raise TourError(f"{self.scene}: --quality must be one of {', '.join(PRESETS)}, "
                            f"not {preset!r}")
        self.preset = preset
        self.threads = threads
        self.environment = Path(environment) if environment else None
        if self.environment is not None and not self.environment.is_file():
            raise TourError(f"{self.environment}: no such environment image; give an "
                            "equirectangular .hdr, .exr, .png or .jpg file")
        if not self.scene.exists():
            raise TourError(f"{self.scene}: no such scene file; check the path")
        if up not in ("y", "z"):
            raise TourError(f"{self.scene}: --up must be y or z, not {up!r}")
        self.up = up
        self.options = list(options)
        self.allow_commands = allow_commands

    def view(self, eye, forward, up, fov: float, size: tuple[int, int]) -> np.ndarray:
        """An (h, w, 3) perspective image from ``eye`` looking along
        ``forward`` with ``up`` toward the top, vertical aperture ``fov``
        degrees, ``size`` = (w, h), all in our world frame."""
        raise NotImplementedError

    def face(self, eye, face: str, n: int) -> np.ndarray:
        """Face ``face`` (px..nz) of the cube at ``eye``, n×n, canonical."""
        forward, _, up = g.frame(face)
        return self.view(eye, forward, up, 90.0, (n, n))

    def view_depth(self, eye, forward, up, fov: float, size: tuple[int, int]) -> np.ndarray:
        """An (h, w) float32 image of the same view as ``view``: for each pixel,
        the distance in metres from ``eye`` to the first surface along the ray
        through the pixel's centre, ``inf`` where the ray hits nothing."""
        raise NotImplementedError

    def face_depth(self, eye, face: str, n: int) -> np.ndarray:
        """Depth face ``face`` (px..nz) of the cube at ``eye``, n×n, canonical."""
        forward, _, up = g.frame(face)
        return self.view_depth(eye, forward, up, 90.0, (n, n))

    def cut_above(self, z: float) -> None:
        """Leave out the model above height ``z`` (an object node's
        ``--cut``, a dollhouse): back-ends that can say so override this."""
        raise TourError(f"{self.scene}: the {self.name} renderer cannot cut the model "
                        "(--cut); use --renderer vtk")

    @classmethod
    def fingerprint(cls) -> dict:
        """The back-end's own defaults that change pixels (lights, tool
        arguments): part of each face's settings, so changing them re-renders."""
        return {}

    @classmethod
    def preset_fingerprint(cls, preset: str) -> dict:
        """Settings added to the back-end after faces were baked that change
        the pixels of ``preset`` only: part of that preset's faces' settings,
        where they are not empty, so other presets' faces keep their keys."""
        return {}

    def close(self) -> None:
        """Free what the back-end holds (windows, temp files)."""


def renderer_name(scene, name: str | None = None) -> str:
    """The back-end for a scene: ``name`` if given, else by file suffix (vtk
    for models)."""
    if name is not None:
        if name not in REGISTRY:
            raise TourError(f"no renderer {name!r}; choose one of {', '.join(REGISTRY)}")
    else:
        name = SUFFIXES.get(Path(scene).suffix.lower(), "vtk")
    _check_scene_kind(Path(scene), name)
    return name


def _check_scene_kind(scene: Path, name: str) -> None:
    """Refuse a scene the named back-end cannot read, before any tool fails on it."""
    from .vtk_scene import SUPPORTED

    suffix = scene.suffix.lower()
    own = SUFFIXES.get(suffix) or ("vtk" if suffix in SUPPORTED else None)
    if own is None and name == "vtk":
        raise TourError(f"{scene}: unknown scene format {suffix!r}; bake reads models "
                        f"({' '.join(SUPPORTED)}), .pov and .rad/.oct scenes")
    if own == "vtk" and name == "radiance":
        return  # converted with obj2rad (radiance_model.py)
    if own is not None and own != name:
        raise TourError(f"{scene}: the {name} renderer cannot read a {suffix} file; "
                        f"use --renderer {own}, or leave --renderer out")


def renderer_class(name: str) -> type:
    """The back-end class registered under ``name`` (imports its module)."""
    module, cls = REGISTRY[name].split(":")
    return getattr(import_module(module), cls)


def open_renderer(scene, name: str | None = None, up: str = "z", options=(),
                  allow_commands: bool = False, preset: str = "draft",
                  threads: int | None = None, environment=None, shared=None) -> Renderer:
    """An instance of the named (or suffix-chosen) back-end for ``scene``."""
    cls = renderer_class(renderer_name(scene, name))
    more = {"preset": preset, "threads": threads, "environment": environment,
            "shared": shared}
    if cls.scene_code:
        return cls(scene, up=up, options=options, allow_commands=allow_commands, **more)
    return cls(scene, up=up, options=options, **more)


def parse_options(options, defaults: dict, where: str) -> tuple[dict, list[str]]:
    """Split ``--option`` strings into known ``key=value`` settings (typed as
    the default) and the rest, passed through to a tool's command line."""
    known, rest = dict(defaults), []
    for opt in options:
        key, eq, value = opt.partition("=")
        if eq and key in defaults:
            kind = type(defaults[key])
            try:
                known[key] = bool(int(value)) if kind is bool else kind(value)
            except ValueError:
                raise TourError(f"{where}: option {opt!r} needs a {kind.__name__} value") from None
        else:
            rest.append(opt)
    return known, rest
