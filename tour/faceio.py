"""Cube maps on disk: six face files or one layout image, in any naming,
convention and format, to and from a CubeMap.

Sources and targets take four forms: a folder (face names detected, or
written as px.png … nz.png), a pattern with ``{face}`` (filled with the
naming's names), a list of six paths (px nx py ny pz nz, or the
convention's own order), or one image holding a layout. A single output file
names its layout by a second suffix, ``hall.cross.png`` or ``hall.quarters.exr``
(any name in tour.layouts.LAYOUTS); without one it is an equirect panorama.
"""

from __future__ import annotations

import os
import stat
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import conventions, images, layouts, naming as namings, readable
from .cubemap import CubeMap
from .errors import TourError
from . import geometry as g

#: Suffix used for six files when a folder is the target (8-bit faces) ...
DEFAULT_SUFFIX = ".png"
#: ... and for HDR faces, which keep their range unless a pattern names a format.
HDR_SUFFIX = ".hdr"


@dataclass
class Sources:
    """The face images of a cube as read, before any reorientation: keyed by
    the naming's (or convention's) keys in its order, with the file each
    came from, and the convention that turns them into ours."""

    faces: dict
    labels: dict
    convention: str | None
    paths: list

    def cube(self, convention: str | None = "given") -> CubeMap:
        """Our cube from these faces, in their convention or the one named."""
        return _cube(self.faces, self.convention if convention == "given" else convention,
                     self.paths)

    def frames(self, convention: str | None = "given") -> dict:
        """For each of our faces, (file label, transform): our face is that
        tour.seams transform of the file, as cube() reads it."""
        from . import seams

        c = conventions.get(self.convention if convention == "given" else convention)
        labels = conventions.keyed(self.labels, c)
        out = {}
        for ck in c.keys:
            ours = c.our_face(ck)
            r = seams.transform_of(lambda a: conventions.reorient(
                a, c.frame_in_ours(ck), g.frame(ours)))
            out[ours] = (labels[ck], r)
        return out


def load_cube(source, naming: str | None = None, layout: str | None = None,
              convention: str | None = None, interpolation: str = "bilinear",
              size: int | None = None) -> CubeMap:
    """Read a cube map from a folder, a ``{face}`` pattern, six paths or one
    layout image; every problem with the files is a TourError."""
    return load_sources(source, naming, layout, convention, interpolation, size).cube()


def load_sources(source, naming: str | None = None, layout: str | None = None,
                 convention: str | None = None, interpolation: str = "bilinear",
                 size: int | None = None) -> Sources:
    """The faces of a cube as its files hold them (see load_cube). A
    convention given wins over the one the files' naming implies."""
    if isinstance(source, (list, tuple)):
        if len(source) == 1:
            return load_sources(source[0], naming, layout, convention, interpolation, size)
        if len(source) != 6:
            raise TourError(f"six face files are needed (px nx py ny pz nz), "
                            f"not {len(source)}: {' '.join(map(str, source))}")
        named = namings.by_name([Path(p) for p in source], naming, convention)
        if named is not None:
            n, paths = named
            return _read_faces(paths, convention or n.convention)
        return _read_faces(dict(zip(g.FACES, map(Path, source))), convention)
    text = os.fspath(source)
    if "{face}" in text:
        n = namings.get(naming)
        paths = {key: Path(text.replace("{face}", name)) for key, name in zip(n.keys, n.names)}
        return _read_faces(paths, convention or n.convention)
    path = Path(source)
    st = readable.status(path)
    if st is not None and stat.S_ISDIR(st.st_mode):
        n, paths = namings.detect(path, naming, convention)
        return _read_faces(paths, convention or n.convention)
    image = images.read_image(path)
    h, w = image.shape[:2]
    try:
        chosen = layout or layouts.detect(w, h, image)
        faces = layouts.split(image, chosen, size=size, interpolation=interpolation)
    except TourError as e:
        raise TourError(f"{path}: {e}") from None
    faces = dict(faces)
    return Sources(faces, {k: f"face {k} of {path.name}" for k in faces}, convention, [path])


def _read_faces(paths: dict[str, Path], convention: str | None) -> Sources:
    """The faces of six files keyed by a convention's names (or ours)."""
    return Sources({k: images.read_image(p) for k, p in paths.items()},
                   {k: p.name for k, p in paths.items()}, convention, list(paths.values()))


def _cube(faces: dict, convention: str | None, paths: list[Path]) -> CubeMap:
    """A CubeMap from faces keyed by a convention's names (or ours)."""
    where = paths[0].parent if len(paths) > 1 else paths[0]
    arrays = {k: np.asarray(v) for k, v in faces.items()}
    for (key, a), p in zip(arrays.items(), paths if len(paths) == 6 else paths * 6):
        if a.shape[0] != a.shape[1]:
            raise TourError(f"{p}: face {key} is {a.shape[1]}×{a.shape[0]}, not square; "
                            "every face must be N×N")
    if len({a.shape for a in arrays.values()}) > 1 or len({a.dtype for a in arrays.values()}) > 1:
        listing = ", ".join(f"{p.name} {a.shape[1]}×{a.shape[0]} {a.dtype}"
                            for p, a in zip(paths, arrays.values()))
        raise TourError(f"{where}: faces differ in size or depth ({listing}); "
                        "export all six at the same size and format")
    try:
        ours = conventions.to_ours(faces, convention)
    except TourError as e:
        raise TourError(f"{where}: {e}") from None
    return CubeMap({f: np.ascontiguousarray(ours[f]) for f in g.FACES})


def layout_of_name(path) -> str | None:
    """The layout a file name asks for: ``x.cross.png`` is a cross."""
    parts = Path(path).name.lower().split(".")
    if len(parts) >= 3 and parts[-2] in layouts.LAYOUTS:
        return parts[-2]
    return None


def face_paths(path, naming: str | None = None, convention: str | None = None,
               suffix: str = DEFAULT_SUFFIX) -> dict[str, Path]:
    """Where save_cube writes six faces for a folder or a pattern, keyed by
    the convention's face names."""
    n = namings.get(naming)
    c = conventions.get(convention or n.convention)
    # The naming's names stand for the convention's faces in order.
    names = dict(zip(c.keys, n.names))
    text = os.fspath(path)
    if "{face}" in text:
        return {k: Path(text.replace("{face}", names[k])) for k in c.keys}
    folder = Path(path)
    return {k: folder / f"{names[k]}{suffix}" for k in c.keys}


def save_cube(cube: CubeMap, path, layout: str | None = None, naming: str | None = None,
              convention: str | None = None, exposure: float = 0.0,
              width: int | None = None, interpolation: str = "bilinear") -> list[Path]:
    """Write a cube: six files (a folder or a ``{face}`` pattern) or one
    layout image (layout from ``layout``, the name, else equirect). The
    format follows the suffix (a folder gets .png faces, or .hdr for an HDR
    cube); ``exposure`` (EV) scales HDR output by 2**EV and sets the tone
    mapping of HDR written as 8 bits. Returns the paths written; on error nothing is left."""
    text = os.fspath(path)
    single = "{face}" not in text and Path(text).suffix.lower() in images.WRITE_SUFFIXES \
        and not Path(text).is_dir()
    if single and naming is None:
        target = Path(text)
        chosen = layout or layout_of_name(target) or "equirect"
        layouts.check_name(chosen)
        faces = cube.faces
        if convention not in (None, "ours") and chosen not in ("dice", "horizon", "equirect"):
            # A layout of another convention's faces keeps our layout's slots.
            c = conventions.get(convention)
            theirs = c.from_ours(cube.faces)
            faces = {f: theirs[k] for f, k in zip(g.FACES, c.keys)}
        if not target.parent.is_dir():
            raise TourError(f"{target}: the folder {target.parent} does not exist; create it first")
        if cube.hdr and target.suffix.lower() in images.LDR_WRITE and chosen != "equirect":
            # Tone-map the faces, not the layout: its empty cells would cost as much again.
            faces = {f: images.tone_map(a, exposure) for f, a in faces.items()}
        image = layouts.join(faces, chosen, width=width, interpolation=interpolation)
        return [images.write_image(target, image, exposure=exposure)]
    if ("{face}" not in text and Path(text).suffix and not Path(text).is_dir()
            and not text.endswith(("/", os.sep))):
        raise TourError(f"{text}: cannot write {Path(text).suffix} files; use one of "
                        f"{' '.join(images.WRITE_SUFFIXES)}, or end a folder name with /")
    if layout is not None:
        raise TourError(f"{text}: a {layout} layout is one image; name one file "
                        f"like out.{layout}.png, not a folder or a {{face}} pattern")
    hdr = np.issubdtype(np.asarray(cube.faces["px"]).dtype, np.floating)
    paths = face_paths(text, naming, convention, HDR_SUFFIX if hdr else DEFAULT_SUFFIX)
    for p in paths.values():
        if p.suffix.lower() not in images.WRITE_SUFFIXES:
            raise TourError(f"{p}: cannot write {p.suffix or 'files without a suffix'}; "
                            f"use one of {' '.join(images.WRITE_SUFFIXES)}")
    n = namings.get(naming)
    c = conventions.get(convention or n.convention)
    theirs = c.from_ours(cube.faces)
    created = None
    if "{face}" not in text and not Path(text).is_dir():
        created = Path(text)
        try:
            created.mkdir(parents=True)
        except OSError as e:
            raise TourError(f"{text}: cannot create the folder ({e.strerror or e})") from None
    written: list[Path] = []
    try:
        for key, p in paths.items():
            if not p.parent.is_dir():
                raise TourError(f"{p}: the folder {p.parent} does not exist; create it first")
            written.append(images.write_image(p, np.ascontiguousarray(theirs[key]),
                                              exposure=exposure))
    except BaseException:
        for p in written:  # all six or none
            p.unlink(missing_ok=True)
        if created is not None:
            created.rmdir()
        raise
    return written

