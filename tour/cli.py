"""The `tour` command: parse, call one function, print, set the exit code.

Errors a user can meet are TourError: one line on stderr and exit 2.
"""

from __future__ import annotations

import argparse
import os
import sys

from .errors import TourError, printable


def _number(text: str) -> float:
    """A finite number: nan and inf parse as floats but mean no angle, size or exposure."""
    try:
        x = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"give a number, not {text!r}") from None
    if x != x or x in (float("inf"), float("-inf")):
        raise argparse.ArgumentTypeError(f"give a finite number, not {text!r}")
    return x


def _size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"size must be WIDTHxHEIGHT, like 1280x720, not {text!r}")
    if w < 1 or h < 1:
        raise argparse.ArgumentTypeError(f"size must be positive, not {text!r}")
    return w, h


def _bake_size(text: str):
    """A face size N, or a frame size WxH (for --object)."""
    if "x" in text.lower():
        return _size(text)
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"size must be N or WIDTHxHEIGHT, not {text!r}") from None


def _frame(text: str) -> tuple[int, int]:
    try:
        c, r = (int(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"a frame is COLUMN,ROW, like 3,1, not {text!r}") from None
    if c < 0 or r < 0:
        raise argparse.ArgumentTypeError(f"a frame counts from 0, not {text!r}")
    return c, r


def _view_options(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("view (degrees; default: the node's initial view)")
    g.add_argument("--yaw", type=_number, help="clockwise from north (+y)")
    g.add_argument("--pitch", type=_number, help="up from the horizon, -90..90")
    g.add_argument("--roll", type=_number, help="positive turns the camera's up to its right")
    g.add_argument("--fov", type=_number, help="vertical field of view")


def _view_args(a) -> dict:
    return {k: getattr(a, k) for k in ("yaw", "pitch", "roll", "fov") if getattr(a, k) is not None}


TOUR_HELP = "the tour file (YAML)"


class _Commands:
    """The subcommands, each with its one-line help as the description its
    own --help opens with."""

    def __init__(self, sub):
        self.sub = sub

    def add_parser(self, name: str, help: str) -> argparse.ArgumentParser:
        return self.sub.add_parser(name, help=help, description=help[0].upper() + help[1:] + ".")


def parser() -> argparse.ArgumentParser:
    top = argparse.ArgumentParser(
        prog="tour", description="Walk through precomputed cube-map renderings.")
    top.add_argument("--version", action="version", version=_version())
    sub = _Commands(top.add_subparsers(dest="command", required=True, metavar="COMMAND"))

    p = sub.add_parser("run", help="open a tour in a window")
    p.add_argument("tour", help=TOUR_HELP)
    p.add_argument("--node", help="node to start at (default: the tour's start)")
    _view_options(p)
    p.add_argument("--size", type=_size, default=(1280, 720), help="window WxH (default 1280x720)")
    p.add_argument("--fullscreen", action="store_true")
    p.add_argument("--construction", action="store_true", help="draw the cube's edges")
    p.add_argument("--step", type=_number, default=5.0, help="degrees per arrow key (default 5)")
    p.add_argument("--transition", choices=("fly", "fade", "none"), default="fly",
                   help="a jump: fly (where both nodes have depth, else fade), fade or none")
    p.add_argument("--cache-mb", type=int, default=None,
                   help="decoded-face cache in MB (default 256: a node and eight neighbours of 1024² faces)")

    p = sub.add_parser("validate", help="check a tour's structure, assets and seams")
    p.add_argument("tour", help=TOUR_HELP)

    p = sub.add_parser("info", help="nodes, links, face sizes and floors of a tour")
    p.add_argument("tour", help=TOUR_HELP)

    sub.add_parser("schema", help="print the JSON Schema of tour files")

    p = sub.add_parser("convert", help="convert between cube layouts, namings and panoramas")
    p.add_argument("inputs", nargs="+", metavar="IN",
                   help="a folder, a pattern with {face}, six files or one image")
    p.add_argument("-o", "--output", required=True, metavar="OUT",
                   help="a folder, a pattern with {face}, or one image file")
    p.add_argument("--from", dest="from_layout", metavar="LAYOUT", help="input layout (default: detected)")
    p.add_argument("--to", dest="to_layout", metavar="LAYOUT", help="output layout (default: from OUT)")
    p.add_argument("--size", type=int, help="face size N of the output (default: the input's)")
    p.add_argument("--naming", help="input file naming (default: detected)")
    p.add_argument("--to-naming", help="output file naming (default px nx py ny pz nz)")
    p.add_argument("--convention", help="orientation convention of the input faces")
    p.add_argument("--to-convention", help="orientation convention of the output faces")
    p.add_argument("--exposure", type=_number, default=0.0,
                   help="EV added: HDR output is scaled by 2^EV, 8-bit output tone mapped after it")
    p.add_argument("--interpolation", choices=("nearest", "bilinear", "bicubic"), default="bilinear")

    p = sub.add_parser("bake", help="render the six faces of every node from a 3D model")
    p.add_argument("scene", help="a model file (.glb .obj .3ds .wrl .ply .stl .vtp), .pov or .rad/.oct")
    p.add_argument("-o", "--output", required=True, metavar="DIR")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--tour", help="place nodes as in this tour file")
    where.add_argument("--grid", type=_number, metavar="SPACING", help="place nodes on a grid (metres)")
    p.add_argument("--eye", type=_number, default=1.6, metavar="HEIGHT", help="eye height (default 1.6 m)")
    p.add_argument("--size", type=_bake_size, default=None,
                   help="face size N (default 1024); with --object a frame size WxH (default 1024x768)")
    p.add_argument("--renderer", choices=("vtk", "povray", "radiance"), help="default: by file type")
    p.add_argument("--up", choices=("y", "z"), default="z", help="the model's up axis (default z)")
    scale = p.add_mutually_exclusive_group()
    scale.add_argument("--workers", type=int, help="local processes (default: all cores)")
    scale.add_argument("--scheduler", metavar="ADDRESS", help="a Dask scheduler, like tcp://host:8786")
    p.add_argument("--force", action="store_true", help="render faces already done again")
    p.add_argument("--tour-file", metavar="PATH",
                   help="where to write the tour file (default DIR/tour.yaml)")
    p.add_argument("--option", action="append", default=[], metavar="ARG",
                   help="pass an option through to the renderer (repeatable)")
    p.add_argument("--allow-scene-commands", action="store_true",
                   help="let the scene run commands (Radiance ! lines) with your permissions")
    p.add_argument("--depth-size", type=int, metavar="N",
                   help="depth face size (default: a quarter of --size)")
    p.add_argument("--no-depth", action="store_true",
                   help="bake no depth faces (povray never has them)")
    p.add_argument("--quality", choices=("draft", "good", "best"),
                   help="rendering preset (default good, or $TOUR_QUALITY)")
    p.add_argument("--open", metavar="PATTERN",
                   help="leave out the parts so named (IFC door leaves: 'IfcDoor*') to open doors")
    p.add_argument("--environment", metavar="FILE",
                   help="vtk: an equirectangular HDR panorama around the model (default: a sky)")
    o = p.add_argument_group("object node (frames around the model, as QuickTime VR object movies)")
    o.add_argument("--object", metavar="ID", help="bake object node ID instead of the nodes' faces")
    o.add_argument("--center", type=_number, nargs=3, metavar=("X", "Y", "Z"),
                   help="the point the frames look at (default: the model's box centre)")
    o.add_argument("--radius", type=_number, metavar="R",
                   help="metres from the centre to the camera (default: the box fits every frame)")
    o.add_argument("--columns", type=int, default=36, help="frames around, every 360°/C (default 36)")
    o.add_argument("--rows", type=int, default=5, help="tilt steps (default 5)")
    o.add_argument("--tilt", type=_number, nargs=2, default=(60.0, -20.0), metavar=("A", "B"),
                   help="tilt of the first and last row, degrees down: 60 -20 unless given")
    o.add_argument("--frame-fov", type=_number, default=40.0, metavar="DEG",
                   help="vertical field of view of the frames (default 40)")
    o.add_argument("--cut", type=_number, metavar="Z",
                   help="leave out the model above height Z (a dollhouse of a storey)")

    p = sub.add_parser("snapshot", help="export views of a tour, headless")
    p.add_argument("tour", help=TOUR_HELP)
    which = p.add_mutually_exclusive_group()
    which.add_argument("--node")
    which.add_argument("--all", action="store_true", help="one file per node, named by its id")
    _view_options(p)
    p.add_argument("--size", type=_size, default=(1920, 1080))
    p.add_argument("--projection", choices=("rectilinear", "fisheye", "equirect", "cross"),
                   default="rectilinear")
    p.add_argument("--overlays", action="store_true", help="draw the plan inset and hotspots")
    p.add_argument("--frame", type=_frame, metavar="C,R",
                   help="at an object node, the frame: column,row (default: its initial frame)")
    p.add_argument("--exposure", type=_number, default=0.0, metavar="EV")
    p.add_argument("--toward", metavar="NODE", help="a frame of the flight from --node toward NODE")
    p.add_argument("--at", type=_number, default=0.5, metavar="T",
                   help="with --toward: the eye at T of the way, 0..1 (default 0.5)")
    p.add_argument("-o", "--output", required=True, metavar="PATH")

    p = sub.add_parser("movie", help="a 360° pan at a node, or a walk along nodes")
    p.add_argument("tour", help=TOUR_HELP)
    which = p.add_mutually_exclusive_group()
    which.add_argument("--node", help="pan at this node (default: the tour's start)")
    which.add_argument("--path", help="comma-separated node ids to walk through")
    p.add_argument("--turns", type=_number, default=1.0)
    p.add_argument("--seconds", type=_number, default=12.0)
    p.add_argument("--fps", type=_number, default=30.0)
    p.add_argument("--size", type=_size, default=(1280, 720))
    _view_options(p)
    p.add_argument("-o", "--output", required=True, metavar="OUT", help="OUT.mp4, OUT.gif or DIR/")

    for name, what in (("web", "write the tour as a static web page that opens from disk"),
                       ("serve", "serve the tour's web page on 127.0.0.1 for a quick look")):
        p = sub.add_parser(name, help=what)
        p.add_argument("tour", help=TOUR_HELP)
        if name == "web":
            p.add_argument("-o", "--output", required=True, metavar="DIR")
        else:
            p.add_argument("--port", type=int, default=8000, help="port (default 8000; 0: any free one)")
        p.add_argument("--face-size", type=int, metavar="N",
                       help="face size on the page (default: as they are, at most 2048)")
        p.add_argument("--quality", type=int, default=90, help="JPEG quality of the faces (default 90)")
        p.add_argument("--title", help="the page's title (default: the tour's name)")
        p.add_argument("--exposure", type=_number, default=0.0, metavar="EV",
                       help="EV added when HDR faces are tone-mapped")
        p.add_argument("--transition", choices=("fade", "none"), default="fade",
                       help="how a jump looks (a 400 ms fade by default)")
        if name == "web":
            p.add_argument("--force", action="store_true",
                           help="write into a folder that holds other files")
    p = sub.add_parser("import", help="read a Marzipano, Pannellum, krpano or PSV tour as a tour file")
    p.add_argument("source", help="its config (data.js, tour.json, tour.xml) or the folder holding it")
    p.add_argument("-o", "--output", required=True, metavar="OUT.yaml",
                   help="the tour file to write; its faces go in OUT-faces/ beside it")
    p.add_argument("--from", dest="from_format", metavar="FORMAT",
                   help="marzipano, pannellum, krpano or psv (default: detected)")

    p = sub.add_parser("export", help="write a tour for another viewer or renderer")
    p.add_argument("tour", help=TOUR_HELP)
    p.add_argument("--to", dest="to_format", required=True, metavar="FORMAT",
                   help="marzipano, pannellum, krpano, psv, vrml, geomview, gltf or radiance")
    p.add_argument("-o", "--output", required=True, metavar="DIR")
    return top


def _version() -> str:
    from . import __version__

    return f"tour {__version__}"


def dispatch(a) -> int:
    """Run one parsed command; return its exit status."""
    if a.command == "validate":
        from .validate import validate

        notes: list = []
        problems = validate(a.tour, notes)
        for line in problems + notes:  # notes (what could not be checked) pass
            print(printable(line), file=sys.stderr)
        return 2 if problems else 0
    if a.command == "info":
        from .info import info

        print("\n".join(printable(line) for line in info(a.tour).split("\n")))
        return 0
    if a.command == "schema":
        import json

        from .schema import schema

        print(json.dumps(schema(), indent=2))
        return 0
    if a.command == "convert":
        from .convert import convert

        convert(a.inputs, a.output, from_layout=a.from_layout, to_layout=a.to_layout,
                size=a.size, naming=a.naming, to_naming=a.to_naming,
                convention=a.convention, to_convention=a.to_convention,
                exposure=a.exposure, interpolation=a.interpolation)
        return 0
    if a.command == "run":
        from .tourfile import load

        # A bad tour file or --node is refused before VTK is imported (2-15 s).
        t = load(a.tour)
        if a.node is not None:
            t.node(a.node)
        from .viewer import run

        run(a.tour, node=a.node, view=_view_args(a), size=a.size, fullscreen=a.fullscreen,
            construction=a.construction, step=a.step, transition=a.transition,
            cache_mb=a.cache_mb)
        return 0
    if a.command == "bake":
        if a.object is not None:
            from .bake.objects import bake_object

            if a.tour is not None or a.grid is not None:
                raise TourError("--object bakes one object node: leave out --tour and --grid")
            size = (1024, 768) if a.size is None else a.size
            bake_object(a.scene, a.output, a.object, center=a.center, radius=a.radius,
                        columns=a.columns, rows=a.rows, tilt=tuple(a.tilt),
                        size=size if isinstance(size, tuple) else (size, size),
                        fov=a.frame_fov, cut=a.cut, renderer=a.renderer, up=a.up,
                        workers=a.workers, scheduler=a.scheduler, force=a.force,
                        options=a.option, tour_file=a.tour_file,
                        allow_scene_commands=a.allow_scene_commands)
            return 0
        from .bake import bake

        if isinstance(a.size, tuple):
            raise TourError(f"--size {a.size[0]}x{a.size[1]}: faces are square; give one "
                            "number N (WxH is for --object frames)")
        bake(a.scene, a.output, tour=a.tour, grid=a.grid, eye=a.eye,
             size=1024 if a.size is None else a.size,
             renderer=a.renderer, up=a.up, workers=a.workers, scheduler=a.scheduler,
             force=a.force, options=a.option, tour_file=a.tour_file,
             allow_scene_commands=a.allow_scene_commands, depth=not a.no_depth,
             depth_size=a.depth_size,
             preset=a.quality or os.environ.get("TOUR_QUALITY", "good"),
             environment=a.environment, open_doors=a.open)
        return 0
    if a.command == "snapshot":
        from .export import snapshot_command

        snapshot_command(a.tour, a.output, node=a.node, every=a.all, view=_view_args(a),
                         size=a.size, projection=a.projection, overlays=a.overlays,
                         exposure=a.exposure, toward=a.toward, at=a.at, frame=a.frame)
        return 0
    if a.command == "movie":
        from .export import movie

        movie(a.tour, a.output, node=a.node, path=a.path, turns=a.turns,
              seconds=a.seconds, fps=a.fps, size=a.size, view=_view_args(a))
        return 0
    if a.command == "web":
        from .web import web

        web(a.tour, a.output, face_size=a.face_size, quality=a.quality, title=a.title,
            exposure=a.exposure, transition=a.transition, force=a.force)
        return 0
    if a.command == "serve":
        from .web import serve

        def ready(url, folder):
            print(printable(f"serving {url} from {folder} (Ctrl-C stops)"), flush=True)

        serve(a.tour, port=a.port, face_size=a.face_size, quality=a.quality, title=a.title,
              exposure=a.exposure, transition=a.transition, ready=ready)
        return 0
    if a.command == "import":
        from .formats import import_tour

        _, report = import_tour(a.source, a.output, a.from_format)
        for line in report:
            print(printable(line))
        return 0
    if a.command == "export":
        from .formats import export_tour

        export_tour(a.tour, a.to_format, a.output)
        return 0
    raise AssertionError(a.command)


def _os_fix(e: OSError) -> str:
    """What to do about an operating-system error, by its kind."""
    import errno

    fixes = {
        errno.ENOSPC: "free space on that disk or choose another output, then run it again",
        errno.EDQUOT: "free space on that disk or choose another output, then run it again",
        errno.ENAMETOOLONG: "use a shorter file or folder name",
        errno.EACCES: "choose a file or folder you may read and write",
        errno.EPERM: "choose a file or folder you may read and write",
        errno.EROFS: "the disk is read-only: choose an output on a writable disk",
        errno.ENOENT: "check that the path exists",
        errno.ENOTDIR: "a part of the path is a file, not a folder: check the path",
    }
    return fixes.get(e.errno, "check the path and the disk, then run the command again")


def _out_of_memory(e: Exception) -> bool:
    """Python's MemoryError, or OpenCV's error for an allocation it could not make
    (cv2.error is not a MemoryError; cv2 is not imported here to keep start-up light)."""
    if isinstance(e, MemoryError):
        return True
    return (type(e).__module__ == "cv2" and type(e).__name__ == "error"
            and ("Insufficient memory" in str(e) or "Failed to allocate" in str(e)))


def main(argv: list[str] | None = None) -> int:
    a = parser().parse_args(argv)
    try:
        return dispatch(a)
    except TourError as e:
        print(f"tour {a.command}: {printable(e)}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        # The reader went away (`tour schema | head`): not an error of ours.
        sys.stderr.close()
        return 0
    except OSError as e:
        # A fault of the machine, not of the input (a full disk, a vanished
        # folder) that no check before the work could foresee: one line all the same.
        where = f"{printable(e.filename)}: " if e.filename else ""
        print(f"tour {a.command}: {where}{e.strerror or e}; {_os_fix(e)}", file=sys.stderr)
        return 2
    except Exception as e:
        if not _out_of_memory(e):
            raise
        print(f"tour {a.command}: out of memory; use smaller images or a smaller --size",
              file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"tour {a.command}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
