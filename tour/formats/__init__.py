"""`tour import` and `tour export`: other tools' tours in and out, one module per format.

Formats are registered by name (as trimesh's ``exchange/`` and imageio's
plugins): each module named in FORMATS holds ``detect(path)`` and
``read(path) -> Source`` when it imports, and ``write(tour, out: Folder)``
when it exports. Modules are imported only when used.
"""

from __future__ import annotations

from importlib import import_module
from pathlib import Path

from ..errors import TourError

#: Name -> (module, imports?, exports?): what each format can do.
FORMATS = {
    "marzipano": ("marzipano", True, True),
    "pannellum": ("pannellum", True, True),
    "krpano": ("krpano", True, True),
    "psv": ("psv", True, True),
    "gltf": ("gltf", False, True),
    "vrml": ("vrml", False, True),
    "geomview": ("geomview", False, True),
    "radiance": ("radiance", False, True),
}
ALIASES = {"photo-sphere-viewer": "psv"}
IMPORTS = tuple(n for n, (_, i, _) in FORMATS.items() if i)
EXPORTS = tuple(n for n, (_, _, e) in FORMATS.items() if e)


def module(name: str, exporting: bool):
    """The module of a format by name; a TourError names the choices."""
    key = ALIASES.get(name.lower(), name.lower())
    choices = EXPORTS if exporting else IMPORTS
    if key not in choices:
        verb = "--to" if exporting else "--from"
        raise TourError(f"{verb} {name}: unknown format; use one of {', '.join(choices)}")
    return import_module(f"{__name__}.{FORMATS[key][0]}")


def detect(source) -> str:
    """The format of a source (a file or the folder holding it)."""
    path = Path(source)
    for name in IMPORTS:
        if module(name, False).detect(path):
            return name
    raise TourError(f"{path}: not a tour this can import (a Marzipano data.js, a Pannellum "
                    "tour JSON, a krpano tour.xml or a PSV tour JSON); name the file, or "
                    "say which with --from")


def import_tour(source, output, fmt: str | None = None) -> tuple[Path, list[str]]:
    """`tour import`: read ``source`` and write the tour file ``output`` with
    its faces in a folder beside it; the tour file written and one line per
    node when positions were solved (how well its bearings agree)."""
    from .scenes import write_tour

    path = Path(source)
    if not path.exists():
        raise TourError(f"{path}: no such file or folder; check the path")
    name = fmt if fmt is not None else detect(path)
    if not module(name, False).detect(path):
        other = next((n for n in IMPORTS if module(n, False).detect(path)), None)
        if other is not None:
            raise TourError(f"{path}: is a {other} tour, not a {name} one: "
                            f"give --from {other}, or leave --from out")
    src = module(name, False).read(path)
    return write_tour(src, Path(output))


def cubes_only(tour, fmt: str):
    """The tour without its object nodes (and the links to them), which none
    of the formats holds; each one left out is said on stderr."""
    import copy
    import sys

    objects = [n for n, node in tour.nodes.items() if node.kind == "object"]
    if not objects:
        return tour
    for n in objects:
        print(f"tour export: object node {n} left out: {fmt} has no object movies "
              "(tour web shows them)", file=sys.stderr)
    t = copy.deepcopy(tour)
    for n in objects:
        del t.nodes[n]
    for node in t.nodes.values():
        node.links = [link for link in node.links if link.target not in objects]
    if t.start in objects:
        t.start = next(iter(t.nodes))
    return t


def export_tour(tour, fmt: str, output) -> Path:
    """`tour export`: write ``tour`` as format ``fmt`` into the folder ``output``."""
    from ..tourfile import load
    from .folder import Folder

    mod = module(fmt, True)
    t = cubes_only(load(tour) if not hasattr(tour, "nodes") else tour, fmt)
    with Folder(Path(output), f"tour export --to {fmt}") as out:
        mod.write(t, out)
    return Path(output)
