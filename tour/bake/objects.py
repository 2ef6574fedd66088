"""`tour bake SCENE --object ID`: an object node's frames (QuickTime VR's
object movies, Matterport's dollhouse) rendered from a model, and the node
written into a tour file.

The camera stands on a sphere around the object (the model's bounding box,
cut at ``--cut`` if given) and looks at its centre: ``columns`` pans all
round, ``rows`` tilts from ``tilt[0]`` to ``tilt[1]`` (see tour.orbit). Frames
go through the bake's machinery: the same renderers, workers or Dask cluster,
atomic writes, bake log and manifest, so a killed bake resumes.

Added to a tour that exists, the node links to its start and gets a hotspot
per room of the storey it shows (the highest floor below the cut): where the
nodes carry room titles (``tour bake`` takes them from an IFC's spaces and
numbers them: "Küche 1", "Küche 2"), the node of each room nearest the middle
of that room's nodes; untitled nodes
are kept at least ``ROOM_SPACING`` apart (the first of each cluster, in the
file's order).
"""

from __future__ import annotations

import math
import re
import sys
from pathlib import Path

import numpy as np

from .. import orbit
from ..errors import TourError
from ..images import write_image
from ..model import Link, Node, ObjectGrid, ObjectHotspot, Tour
from ..outputs import inside, make_writable, need_space
from ..renderers.base import renderer_class, renderer_name
from . import LOG, _quiet, face_bytes, scene_settings
from .log import BakeLog
from .manifest import Manifest, file_digest, remove_stale_temporaries, settings_key
from .work import NodeJob

#: metres: room hotspots closer than this to one already placed are left out
ROOM_SPACING = 3.5
#: frames per job (a job is the unit a worker takes)
FRAMES_PER_JOB = 6


def frame_name(column: int, row: int) -> str:
    return f"{row}_{column}"


def bake_object(scene, output, name: str, center=None, radius=None, columns: int = 36,
                rows: int = 5, tilt=(60.0, -20.0), size=(1024, 768), fov: float = 40.0,
                cut: float | None = None, renderer: str | None = None, up: str = "z",
                workers: int | None = None, scheduler=None, force: bool = False, options=(),
                tour_file=None, quality: int = 90, progress: bool | None = None,
                allow_scene_commands: bool = False) -> Path:
    """Render object node ``name``'s frames into ``output/objects/name/`` and
    write the node into ``tour_file`` (default ``output/tour.yaml``; added to
    it, or replacing a node of that id, when it exists). Returns the tour file."""
    from ..schema import id_problem
    from ..tourfile import load, save

    scene = Path(scene).resolve()
    if not scene.is_file():
        raise TourError(f"{scene}: no such scene file; check the path")
    problem = id_problem(str(name))
    if problem:
        raise TourError(f"--object {name!r} {problem}: it names the node and its folder; use "
                        "letters, digits, _ - and .")
    w, h = size
    if w < 1 or h < 1:
        raise TourError(f"--size must be a positive frame size WxH, not {w}x{h}")
    if columns < 1 or rows < 1:
        raise TourError(f"--columns and --rows must be 1 or more, not {columns} and {rows}")
    if not 0 < fov < 180:
        raise TourError(f"--fov must lie between 0 and 180 degrees, not {fov}")
    if any(abs(t) > 90 for t in tilt):
        raise TourError(f"--tilt {tilt[0]:g} {tilt[1]:g}: tilts lie between -90 and 90 degrees")
    if radius is not None and radius <= 0:
        raise TourError(f"--radius must be a positive distance in metres, not {radius}")
    kind = renderer_name(scene, renderer)
    if cut is not None and kind != "vtk":
        raise TourError(f"{scene}: --cut needs the vtk renderer (it clips the model); the "
                        f"{kind} renderer cannot cut: leave --cut out or bake a model file")
    out = Path(output)
    if out.exists() and not out.is_dir():
        raise TourError(f"{out}: is a file, not a folder; give -o a folder for the frames")
    tour_path = Path(tour_file) if tour_file else out / "tour.yaml"
    existing = load(tour_path) if tour_path.is_file() else None
    if existing is not None and name in existing.nodes and existing.nodes[name].kind != "object":
        raise TourError(f"{tour_path}: node {name} is a cube node; give --object another id")
    step = 0.0 if rows == 1 else (tilt[1] - tilt[0]) / (rows - 1)
    if center is None or radius is None:
        box_center, corners = _model_box(scene, kind, up, cut)
        center = box_center if center is None else center
        if radius is None:
            angles = [(c * 360.0 / columns, tilt[0] + r * step)
                      for r in range(rows) for c in range(columns)]
            radius = orbit.fit_distance(corners, center, fov, w / h, angles)
    make_writable(out)
    make_writable(tour_path.parent, "the tour file")
    frames = inside(out, out / "objects" / name)
    grid = ObjectGrid(frames=str(frames / "{row}_{column}.jpg"), columns=columns, rows=rows,
                      center=tuple(round(float(v), 4) for v in center),
                      distance=round(float(radius), 4), pan=(0.0, 360.0 / columns),
                      tilt=(float(tilt[0]), step), wrap=True, frame=(0, min(1, rows - 1)),
                      fov=float(fov))
    _render_frames(grid, name, scene, kind, up, (w, h), cut, options, out, workers, scheduler,
                   force, quality, progress, allow_scene_commands)
    node = Node(name, grid.center[0], grid.center[1], title=_title(name, cut), kind="object",
                object=grid)
    if existing is None:
        tour = Tour(name=scene.stem, nodes={name: node}, start=name)
    else:
        tour = existing
        _join(tour, node, cut)
        tour.nodes[name] = node
    return save(tour, tour_path)


def _title(name: str, cut) -> str:
    return "Dollhouse" if cut is not None else name


def _model_box(scene: Path, kind: str, up: str, cut):
    """The centre and corners of the model's bounding box (below ``cut``)."""
    from ..renderers.vtk_scene import SUPPORTED, load_mesh

    if kind != "vtk" or scene.suffix.lower() not in SUPPORTED:
        raise TourError(f"{scene}: give --center X Y Z and --radius R for a {scene.suffix} "
                        "scene (the bounding box is measured on models VTK reads)")
    b = list(load_mesh(scene, up).GetBounds())
    if cut is not None:
        if cut <= b[4]:
            raise TourError(f"{scene}: --cut {cut:g} lies below the whole model (its lowest "
                            f"point is at z = {b[4]:.3g}): cut higher")
        b[5] = min(b[5], cut)
    corners = np.array([(x, y, z) for x in b[0:2] for y in b[2:4] for z in b[4:6]], float)
    return corners.mean(axis=0), corners


def room_of(title: str) -> str:
    """The room a node's title names: the bake numbers a room's nodes
    ("Küche 1", "Küche 2"), so the number is left out."""
    return re.sub(r"\s+\d+$", "", title)


def _join(tour: Tour, node: Node, cut) -> None:
    """Link the object node from the tour's start and give it a hotspot per
    room (see the module docstring); its floor is the highest one below the cut."""
    floors = sorted(tour.floors.values(), key=lambda f: f.z)
    below = [f for f in floors if cut is None or f.z < cut]
    node.floor = below[-1].id if below else (floors[0].id if floors else None)
    cubes = [n for n in tour.nodes.values() if n.kind != "object" and n.id != node.id
             and (node.floor is None or n.floor == node.floor)]
    rooms: dict[str, list[Node]] = {}
    for n in cubes:
        if n.title:
            rooms.setdefault(room_of(n.title), []).append(n)
    # each room's node nearest its nodes' middle; the untitled ones as before
    chosen = {min(group, key=lambda n, m=np.mean([(k.x, k.y) for k in group], axis=0):
                  float(np.hypot(n.x - m[0], n.y - m[1]))).id for group in rooms.values()}
    placed: list[np.ndarray] = []
    for n in cubes:
        if n.title and n.id not in chosen:
            continue
        eye = np.array(tour.eye(n.id), float)
        if cut is not None and node.floor is None and eye[2] >= cut:
            continue
        if cut is not None:  # an eye above the cut is drawn just under it
            eye[2] = min(eye[2], cut - 0.2)
        if not n.title and any(np.linalg.norm(eye[:2] - p[:2]) < ROOM_SPACING for p in placed):
            continue
        placed.append(eye)
        node.object.hotspots.append(ObjectHotspot(n.id, tuple(round(float(v), 3) for v in eye),
                                                  room_of(n.title) if n.title else ""))
    start = tour.start if tour.start != node.id else None
    if start is not None:
        node.links = [Link(start)]
        for n in tour.nodes.values():  # one link between them, written at the object node
            n.links = [l for l in n.links if l.target != node.id]


def _render_frames(grid: ObjectGrid, name, scene, kind, up, size, cut, options, out: Path,
                   workers, scheduler, force, quality, progress, allow_commands) -> None:
    base = scene_settings(scene, kind, up, options, list(size))
    manifest = Manifest(out, ignore_damaged=force)
    suffixes = (".jpg", ".hdr") if renderer_class(kind).hdr else (".jpg",)
    remove_stale_temporaries(out)
    log = BakeLog(inside(out, out / LOG))
    logged = {} if force else log.written()
    folder = out / "objects" / name
    keys, todo, views = {}, [], {}
    for row in range(grid.rows):
        for column in range(grid.columns):
            eye, forward, view_up = orbit.camera(grid, column, row)
            frame = frame_name(column, row)
            view = (tuple(eye), tuple(forward), tuple(view_up), grid.fov, tuple(size))
            key = settings_key({**base, "view": [list(map(float, v)) if isinstance(v, tuple)
                                                 else v for v in view],
                                "cut": cut, "quality": quality})
            keys[frame] = key
            views[frame] = view
            files = [folder / f"{frame}{s}" for s in suffixes]
            if force or not (manifest.done(name, frame, key, files) or manifest.adopt(
                    name, frame, key, files, logged.get((name, frame)))):
                todo.append(frame)
    manifest.forget_frames(name, set(keys))
    if not todo:
        return
    w, h = size
    n = math.ceil(math.sqrt(w * h))
    need_space(out, [face_bytes(n, s) for s in suffixes] * len(todo),
               f"rendering {len(todo)} frames of {w}x{h}")
    jobs = [NodeJob(name, (0.0, 0.0, 0.0), todo[i:i + FRAMES_PER_JOB], 0, str(scene), kind, up,
                    list(options), allow_commands,
                    views={f: views[f] for f in todo[i:i + FRAMES_PER_JOB]}, cut=cut)
            for i in range(0, len(todo), FRAMES_PER_JOB)]
    folder.mkdir(parents=True, exist_ok=True)
    from tqdm import tqdm

    from .schedule import run

    bar = tqdm(total=len(todo), unit="frame", file=sys.stderr, desc="bake",
               disable=_quiet(progress))
    try:
        for result in run(jobs, workers, scheduler):
            per_frame = result["seconds"] / max(len(result["faces"]), 1)
            for frame, image in result["faces"].items():
                files = [write_image(folder / f"{frame}{s}", image, quality=quality)
                         for s in suffixes]
                digests = {manifest.relative(f): file_digest(f) for f in files}
                log.wrote(name, frame, per_frame, keys[frame], digests)
                manifest.record(name, frame, keys[frame], files, digests)
                bar.update(1)
    except OSError as e:
        raise TourError(f"{e.filename or out}: could not write ({e.strerror or e}); free "
                        "space or choose another output, then run the bake again: it goes "
                        "on from the frames done") from None
    finally:
        bar.close()
