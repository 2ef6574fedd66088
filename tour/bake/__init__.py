"""`tour bake`: place the nodes, draw the plans, render six faces per node
with a back-end (vtk, povray, radiance) on a local pool or a Dask cluster,
and write a tour file that `tour run` opens.

Re-runs are cheap and safe: every face is written to a temporary file and
renamed into place, the log and then the manifest record what each face was
rendered with, and faces already done with the same settings are skipped.
Everything it writes or deletes lies inside the output folder (see
``tour.outputs``), and an output it cannot write, or a disk with clearly no
room for the faces, is refused before any work.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass, replace
from pathlib import Path

from .. import geometry as g
from ..depth import SUFFIX as DEPTH_SUFFIX
from ..depth import store_face
from ..errors import TourError
from ..images import write_image
from ..model import Floor, Link, Node, Tour, View
from ..outputs import inside, make_writable, need_space
from ..renderers.base import PRESETS, SUFFIXES, renderer_class, renderer_name
from .log import BakeLog
from .manifest import Manifest, file_digest, remove_stale_temporaries, settings_key
from .work import NodeJob

__all__ = ["bake"]

LOG = "bake.log"


def bake(scene, output, tour=None, grid=None, eye: float = 1.6, size: int = 1024,
         renderer: str | None = None, up: str = "z", workers: int | None = None,
         scheduler=None, force: bool = False, options=(), tour_file=None,
         quality: int = 90, progress: bool | None = None,
         allow_scene_commands: bool = False, depth: bool = True,
         depth_size: int | None = None, preset: str = "draft", environment=None,
         open_doors=None) -> Path:
    """Bake ``scene`` into the folder ``output``; returns the tour file written
    (``output/tour.yaml`` unless ``tour_file`` says otherwise).

    Nodes come from the tour file ``tour`` or a grid of ``grid`` metres over
    every floor of the model. ``scheduler`` is a Dask address (or Client);
    otherwise ``workers`` local processes render (default all cores).
    ``allow_scene_commands`` lets a scene run commands (Radiance ``!`` lines).
    With ``depth`` each node also gets six depth faces (``tour.depth``) of
    ``depth_size`` pixels (default a quarter of ``size``), where the renderer
    has depth output (vtk, radiance; not povray).
    ``preset`` is the rendering quality (draft, good, best; the CLI's
    ``--quality``, default good there), ``environment`` an HDR panorama of the
    surroundings for the vtk renderer (default: a procedural sky).
    ``open_doors`` (``--open``) is a name pattern of parts left out for
    placement and rendering, such as ``IfcDoor*`` for an IFC's door leaves.
    """
    scene = Path(scene).resolve()
    if not scene.is_file():
        raise TourError(f"{scene}: no such scene file; check the path")
    if size < 1:
        raise TourError(f"--size must be a positive face size in pixels, not {size}")
    name = renderer_name(scene, renderer)
    depth_n = _depth_size(name, size, depth, depth_size)
    options = list(options)
    if preset not in PRESETS:
        raise TourError(f"--quality must be one of {', '.join(PRESETS)}, not {preset!r}")
    if environment is not None:
        if name != "vtk":
            raise TourError(f"{scene}: --environment is a sky for the vtk renderer; a {name} "
                            "scene brings its own (leave --environment out)")
        environment = Path(environment).resolve()
        if not environment.is_file():
            raise TourError(f"{environment}: no such environment image; give an "
                            "equirectangular .hdr, .exr, .png or .jpg file")
    look = Look(preset, str(environment) if environment else None)
    if open_doors:
        if SUFFIXES.get(scene.suffix.lower()):
            raise TourError(f"{scene}: --open leaves parts out of models (IFC, DAE, FBX...) "
                            f"the vtk and radiance renderers draw, not of {name} scenes")
        from ..renderers.vtk_scene import ASSIMP

        if scene.suffix.lower() not in ASSIMP:
            raise TourError(f"{scene}: --open finds parts by name in models assimp reads "
                            f"({' '.join(sorted(ASSIMP))}); a {scene.suffix.lower()} file "
                            "keeps no part names")
        options.append(f"open={open_doors}")
    out = Path(output)
    if out.exists() and not out.is_dir():
        raise TourError(f"{out}: is a file, not a folder; give -o a folder for the faces, "
                        "plans and tour file")
    if tour is None and grid is None:
        raise TourError(f"{scene}: say where the eyes go: --grid SPACING (metres) "
                        "or --tour TOUR (a tour file with node positions)")
    if tour is None and grid <= 0:
        raise TourError(f"--grid needs a positive spacing in metres, not {grid}")
    tour_path = Path(tour_file) if tour_file else out / "tour.yaml"

    def writable():
        """Before any work: the output and the tour file's folder take files."""
        make_writable(out)
        if tour_path.is_dir():
            raise TourError(f"{tour_path}: is a folder; give --tour-file a file name "
                            "such as tour.yaml")
        make_writable(tour_path.parent, "the tour file")

    if tour is not None:
        baked, draw_plans = _nodes_from_tour(tour), None
        writable()
    else:
        baked, draw_plans = _grid_tour(scene, name, up, grid, eye, out, writable, open_doors)
    if open_doors:
        baked.opened = _opened(scene, open_doors)
    for node in baked.nodes.values():
        node.faces = inside(out, out / "nodes" / node.id) / "{face}.jpg"
        node.depth = node.faces.parent / f"{{face}}{DEPTH_SUFFIX}" if depth_n else None
    work = _faces_to_render(baked, scene, name, up, size, options, out, force, quality,
                            allow_scene_commands, depth_n, look)
    if draw_plans:
        draw_plans()
    _render(work, out, workers, scheduler, quality, progress)
    from ..tourfile import save

    written = save(baked, tour_path)
    if depth and not depth_n:
        print(f"bake: the {name} renderer has no depth output (POV-Ray 3.7 writes none): "
              "the nodes have no depth, and the viewer fades between them; bake a model "
              "with vtk or a Radiance scene for depth", file=sys.stderr)
    return written


def _depth_size(name: str, size: int, depth: bool, depth_size: int | None) -> int:
    """The depth faces' size for this bake, 0 for none (``--no-depth``, or a
    renderer without depth output)."""
    if depth_size is not None and depth_size < 1:
        raise TourError(f"--depth-size must be a positive face size in pixels, not {depth_size}")
    if not depth:
        return 0
    if not renderer_class(name).depth:
        return 0
    return depth_size or max(1, size // 4)


@dataclass(frozen=True)
class Look:
    """The quality preset and environment image of a bake."""

    preset: str = "draft"
    environment: str | None = None


def scene_settings(scene: Path, name: str, up: str, options, size: int,
                   look: Look = Look()) -> dict:
    """What, besides the eye and the face, decides a face's pixels."""
    files = [scene] + [p for p in (scene.with_suffix(".mtl"),) if p.exists()]
    settings = {"renderer": name, "scene": [file_digest(p) for p in files], "up": up,
                "options": list(options), "size": size,
                "defaults": renderer_class(name).fingerprint(), "preset": look.preset}
    later = renderer_class(name).preset_fingerprint(look.preset)
    if later:
        settings["preset_defaults"] = later
    if look.environment:
        settings["environment"] = file_digest(Path(look.environment))
    return settings


def _nodes_from_tour(path) -> Tour:
    from ..tourfile import load

    t = load(path)
    for node in t.nodes.values():
        node.x, node.y, node.z = t.eye(node.id)
        node.naming = node.layout = node.convention = None
    return t


def _nodes_from_grid(scene: Path, name: str, up: str, spacing: float, eye: float,
                     out: Path) -> Tour:
    """The tour of grid nodes with its plans drawn in ``out``."""
    tour, draw_plans = _grid_tour(scene, name, up, spacing, eye, out,
                                  lambda: make_writable(out))
    draw_plans()
    return tour


def _grid_tour(scene: Path, name: str, up: str, spacing: float, eye: float,
               out: Path, writable, open_doors: str | None = None):
    """The tour of grid nodes, and a function that draws its plans (called
    once the bake knows the disk has room); ``writable`` is called once the
    model has given nodes, before anything is written."""
    from ..renderers.vtk_scene import SUPPORTED, load_mesh
    from .placement import VIEW_PITCH, Obstacles, grid_nodes, reachable_from, start_node
    from .plan import draw_plan

    if scene.suffix.lower() not in SUPPORTED:
        raise TourError(f"{scene}: --grid places nodes on a model VTK reads "
                        f"({' '.join(SUPPORTED)}); for a {scene.suffix} scene give --tour TOUR")
    mesh = load_mesh(scene, up, open_doors)
    floors, grid = grid_nodes(mesh, spacing, eye)
    if not grid:
        raise TourError(f"{scene}: no grid point at {eye} m above a floor has free space "
                        f"around it; try a smaller --grid than {spacing} or check --up")
    writable()
    start = start_node(grid, floors[0].id).id
    walkable = reachable_from(grid, start)
    if len(walkable) < len(grid):
        left = sorted({n.id for n in grid} - {n.id for n in walkable})
        print(f"bake: {len(left)} nodes left out, no link reaches them from the start "
              f"{start} (rooms behind closed doors?): {' '.join(left)}", file=sys.stderr)
    grid = walkable
    tour_floors = {level.id: Floor(level.id, level.name,
                                   inside(out, out / "plans" / f"{level.id}.png"), None, level.z)
                   for level in floors}

    def draw_plans():
        (out / "plans").mkdir(exist_ok=True)
        obstacles = Obstacles(mesh)
        for floor in tour_floors.values():
            extent = draw_plan(mesh, floor.z, floor.plan, obstacles)
            floor.extent = tuple(round(v, 3) for v in extent)

    titles = room_titles(scene, up, grid, {f.id: f.z for f in floors})
    nodes = {}
    for n in grid:
        nodes[n.id] = Node(n.id, n.eye[0], n.eye[1], n.eye[2], floor=n.floor,
                           title=titles.get(n.id, ""),
                           view=View(yaw=n.yaw, pitch=VIEW_PITCH, fov=90.0),
                           links=[Link(t) for t in n.links])
    return Tour(name=scene.stem, nodes=nodes, start=start, eye_height=eye,
                floors=tour_floors), draw_plans


def _opened(scene: Path, pattern: str) -> list[str]:
    """The names of the parts ``--open`` leaves out, said on stderr."""
    from ..renderers.model_parts import part_boxes

    names = [n for n, _ in part_boxes(scene, pattern)]
    print(f"bake: opened {len(names)} parts matching {pattern!r}"
          + (f": {' '.join(names)}" if names else "; check the pattern"), file=sys.stderr)
    return names


def room_titles(scene: Path, up: str, grid, floor_z: dict) -> dict[str, str]:
    """Node id -> the name of the IFC space it stands in ("Küche", "Wohnen 2"
    when a room holds several nodes); none for other models. IFCs reach us
    y-up through assimp, so with ``--up y`` the IFC's frame is ours."""
    if scene.suffix.lower() != ".ifc" or up != "y":
        return {}
    from ..renderers.model_parts import inside_outline, spaces

    rooms: dict[str, list[str]] = {}
    for n in grid:
        z = floor_z[n.floor]
        for name, outline, z0, z1 in spaces(scene):
            if z0 - 0.5 <= z <= z1 and inside_outline(n.eye[:2], outline):
                rooms.setdefault(name, []).append(n.id)
                break
    titles = {}
    for name, ids in rooms.items():
        for k, node_id in enumerate(sorted(ids), 1):
            titles[node_id] = name if len(ids) == 1 else f"{name} {k}"
    return titles


@dataclass
class Work:
    """What a bake has left to render, and where its records go."""

    jobs: list
    keys: dict
    suffixes: tuple
    manifest: Manifest
    log: BakeLog


def _faces_to_render(t: Tour, scene, name, up, size, options, out, force, quality,
                     allow_commands: bool = False, depth_size: int = 0,
                     look: Look = Look()) -> Work:
    """The faces not done yet (by the manifest, or by the log of a killed
    bake), after removing what an earlier bake left that this one does not
    make; TourError when the disk has clearly no room for them."""
    base = scene_settings(scene, name, up, options, size, look)
    if depth_size:  # absent without depth: faces baked before depth keep their keys
        base["depth"] = depth_size
    manifest = Manifest(out, ignore_damaged=force)
    manifest.forget_nodes(set(t.nodes))
    suffixes = (".jpg", ".hdr") if renderer_class(name).hdr else (".jpg",)
    remove_stale_temporaries(out)
    log = BakeLog(inside(out, out / LOG))
    logged = {} if force else log.written()
    keys, jobs = {}, []
    for node in t.nodes.values():
        eye = (node.x, node.y, node.z)
        folder = inside(out, out / "nodes" / node.id)
        todo = []
        for face in g.FACES:
            key = settings_key({**base, "eye": list(eye), "face": face, "quality": quality})
            keys[node.id, face] = key
            files = [folder / f"{face}{s}" for s in suffixes]
            if depth_size:
                files.append(folder / f"{face}{DEPTH_SUFFIX}")
            if force or not (manifest.done(node.id, face, key, files) or manifest.adopt(
                    node.id, face, key, files, logged.get((node.id, face)))):
                todo.append(face)
        if todo:
            jobs.append(NodeJob(node.id, eye, todo, size, str(scene), name, up, options,
                                allow_commands, depth_size=depth_size,
                                preset=look.preset, environment=look.environment))
    total = sum(len(j.faces) for j in jobs)
    if total:
        each = [face_bytes(size, s) for s in suffixes]
        if depth_size:
            each.append(depth_bytes(depth_size))
        need_space(out, each * total, f"rendering {total} faces of {size}²")
    return Work(jobs, keys, suffixes, manifest, log)


def _render(work: Work, out: Path, workers, scheduler, quality, progress) -> None:
    if not work.jobs:
        return
    for job in work.jobs:
        (out / "nodes" / job.node).mkdir(parents=True, exist_ok=True)
    from tqdm import tqdm

    from .schedule import run

    manifest, keys = work.manifest, work.keys
    total = sum(len(j.faces) for j in work.jobs)
    shared = None
    if scheduler is None and work.jobs[0].renderer == "radiance":
        from ..renderers import scratch

        shared = scratch.make("radiance")  # the workers' ambient file; removed below
        for job in work.jobs:
            job.shared = str(shared)
        if workers != 1:
            work.jobs = _face_jobs(work.jobs)
    bar = tqdm(total=total, unit="face", file=sys.stderr, desc="bake", disable=_quiet(progress))
    try:
        for result in run(work.jobs, workers, scheduler):
            node = result["node"]
            per_face = result["seconds"] / max(len(result["faces"]), 1)
            for face, image in result["faces"].items():
                folder = out / "nodes" / node
                files = [write_image(folder / f"{face}{s}", image, quality=quality)
                         for s in work.suffixes]
                if face in result.get("depth", {}):
                    files.append(store_face(folder / f"{face}{DEPTH_SUFFIX}",
                                            result["depth"][face], compact=True))
                digests = {manifest.relative(f): file_digest(f) for f in files}
                # The log first: a bake killed between the two adopts the face
                # from the log on its next run instead of rendering it again.
                work.log.wrote(node, face, per_face, keys[node, face], digests)
                manifest.record(node, face, keys[node, face], files, digests)
                bar.update(1)
    except OSError as e:  # a full disk mid-bake: every face so far is whole and kept
        raise TourError(f"{e.filename or out}: could not write ({e.strerror or e}); free "
                        "space or choose another output, then run the bake again: it goes "
                        "on from the faces done") from None
    finally:
        bar.close()
        if shared is not None:
            scratch.close(shared)


def _face_jobs(jobs: list) -> list:
    """Radiance's jobs one face each, for local workers that share an ambient
    file. The first faces rendered compute nearly all of a room's indirect
    light (in a 4-node test room, the first node took 29 CPU seconds and each
    later one 3); rpict hands its new values to the file only in batches, so
    two workers starting on two nodes of one room computed the same values
    twice (two workers used 1.77x the CPU seconds of one). One face per job puts the
    workers on different faces of the same node at once (px beside nx, ...):
    they look at different walls, compute different values, and each face
    read later finds the others' values in the file."""
    return [replace(job, faces=[face]) for job in jobs for face in job.faces]


def face_bytes(size: int, suffix: str) -> int:
    """A low estimate of the bytes one face file takes (what the space check
    before a bake asks for): a JPEG of a rendering seldom packs tighter than
    1/300 of its pixels' bytes (the demo house's 1024² faces: 1/180 at best),
    plus its headers; a run-length HDR than 1/8."""
    pixels = size * size
    return 600 + pixels * 3 // 300 if suffix == ".jpg" else 100 + pixels // 8


def depth_bytes(size: int) -> int:
    """A low estimate of one depth face's bytes: PXR24-packed distances of a
    rendering seldom take less than half a byte a pixel (the demo house's
    256² depth faces: 55 KB, 0.84 bytes a pixel)."""
    return 400 + size * size // 2


def _quiet(progress) -> bool | None:
    # None lets tqdm decide: a bar on a terminal, silence in pipes and logs
    return None if progress is None else not progress
