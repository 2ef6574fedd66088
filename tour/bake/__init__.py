"""`tour bake`: place the nodes, draw the plans, render six faces per node
with a back-end (vtk, povray, radiance) on a local pool or a Dask cluster,
and write a tour file that `tour run` opens.

Re-runs are cheap and safe: every face is written to a temporary file and
renamed into place, the manifest records what each face was rendered with,
and faces already done with the same settings are skipped.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

from .. import geometry as g
from ..errors import TourError
from ..images import write_image
from ..model import Floor, Link, Node, Tour, View
from ..renderers.base import renderer_class, renderer_name
from .manifest import Manifest, file_digest, remove_stale_temporaries, settings_key
from .work import NodeJob

__all__ = ["bake"]

LOG = "bake.log"


def bake(scene, output, tour=None, grid=None, eye: float = 1.6, size: int = 1024,
         renderer: str | None = None, up: str = "z", workers: int | None = None,
         scheduler=None, force: bool = False, options=(), tour_file=None,
         quality: int = 90, progress: bool | None = None,
         allow_scene_commands: bool = False) -> Path:
    """Bake ``scene`` into the folder ``output``; returns the tour file written
    (``output/tour.yaml`` unless ``tour_file`` says otherwise).

    Nodes come from the tour file ``tour`` or a grid of ``grid`` metres over
    every floor of the model. ``scheduler`` is a Dask address (or Client);
    otherwise ``workers`` local processes render (default all cores).
    ``allow_scene_commands`` lets a scene run commands (Radiance ``!`` lines).
    """
    scene = Path(scene).resolve()
    if not scene.is_file():
        raise TourError(f"{scene}: no such scene file; check the path")
    if size < 1:
        raise TourError(f"--size must be a positive face size in pixels, not {size}")
    name = renderer_name(scene, renderer)
    options = list(options)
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
    if tour is not None:
        baked = _nodes_from_tour(tour)
        out.mkdir(parents=True, exist_ok=True)
    else:
        baked = _nodes_from_grid(scene, name, up, grid, eye, out)
    for node in baked.nodes.values():
        node.faces = (out / "nodes" / node.id / "{face}.jpg").resolve()
    _render(baked, scene, name, up, size, options, out, workers, scheduler, force,
            quality, progress, allow_scene_commands)
    tour_path.parent.mkdir(parents=True, exist_ok=True)
    from ..tourfile import save

    return save(baked, tour_path)


def scene_settings(scene: Path, name: str, up: str, options, size: int) -> dict:
    """What, besides the eye and the face, decides a face's pixels."""
    files = [scene] + [p for p in (scene.with_suffix(".mtl"),) if p.exists()]
    return {"renderer": name, "scene": [file_digest(p) for p in files], "up": up,
            "options": list(options), "size": size,
            "defaults": renderer_class(name).fingerprint()}


def _nodes_from_tour(path) -> Tour:
    from ..tourfile import load

    t = load(path)
    for node in t.nodes.values():
        node.x, node.y, node.z = t.eye(node.id)
        node.naming = node.layout = node.convention = None
    return t


def _nodes_from_grid(scene: Path, name: str, up: str, spacing: float, eye: float,
                     out: Path) -> Tour:
    from ..renderers.vtk_scene import SUPPORTED, load_mesh
    from .placement import VIEW_PITCH, Obstacles, grid_nodes, reachable_from, start_node
    from .plan import draw_plan

    if scene.suffix.lower() not in SUPPORTED:
        raise TourError(f"{scene}: --grid places nodes on a model VTK reads "
                        f"({' '.join(SUPPORTED)}); for a {scene.suffix} scene give --tour TOUR")
    mesh = load_mesh(scene, up)
    floors, grid = grid_nodes(mesh, spacing, eye)
    if not grid:
        raise TourError(f"{scene}: no grid point at {eye} m above a floor has free space "
                        f"around it; try a smaller --grid than {spacing} or check --up")
    out.mkdir(parents=True, exist_ok=True)
    start = start_node(grid, floors[0].id).id
    walkable = reachable_from(grid, start)
    if len(walkable) < len(grid):
        left = sorted({n.id for n in grid} - {n.id for n in walkable})
        print(f"bake: {len(left)} nodes left out, no link reaches them from the start "
              f"{start} (rooms behind closed doors?): {' '.join(left)}", file=sys.stderr)
    grid = walkable
    (out / "plans").mkdir(exist_ok=True)
    obstacles = Obstacles(mesh)
    tour_floors = {}
    for level in floors:
        plan = (out / "plans" / f"{level.id}.png").resolve()
        extent = draw_plan(mesh, level.z, plan, obstacles)
        tour_floors[level.id] = Floor(level.id, level.name, plan,
                                      tuple(round(v, 3) for v in extent), level.z)
    nodes = {}
    for n in grid:
        nodes[n.id] = Node(n.id, n.eye[0], n.eye[1], n.eye[2], floor=n.floor,
                           view=View(yaw=n.yaw, pitch=VIEW_PITCH, fov=90.0),
                           links=[Link(t) for t in n.links])
    return Tour(name=scene.stem, nodes=nodes, start=start,
                eye_height=eye, floors=tour_floors)


def _render(t: Tour, scene, name, up, size, options, out, workers, scheduler, force,
            quality, progress, allow_commands=False) -> None:
    base = scene_settings(scene, name, up, options, size)
    manifest = Manifest(out)
    manifest.forget_nodes(set(t.nodes), out / "nodes")
    suffixes = (".jpg", ".hdr") if renderer_class(name).hdr else (".jpg",)
    remove_stale_temporaries(out)
    keys, jobs = {}, []
    for node in t.nodes.values():
        eye = (node.x, node.y, node.z)
        folder = out / "nodes" / node.id
        todo = []
        for face in g.FACES:
            key = settings_key({**base, "eye": list(eye), "face": face, "quality": quality})
            keys[node.id, face] = key
            files = [folder / f"{face}{s}" for s in suffixes]
            if force or not manifest.done(node.id, face, key, files):
                todo.append(face)
        if todo:
            folder.mkdir(parents=True, exist_ok=True)
            jobs.append(NodeJob(node.id, eye, todo, size, str(scene), name, up, options,
                                allow_commands))
    if not jobs:
        return
    from tqdm import tqdm

    from .schedule import run

    total = sum(len(j.faces) for j in jobs)
    bar = tqdm(total=total, unit="face", file=sys.stderr, desc="bake", disable=_quiet(progress))
    with open(out / LOG, "a") as log:
        for result in run(jobs, workers, scheduler):
            node = result["node"]
            per_face = result["seconds"] / max(len(result["faces"]), 1)
            for face, image in result["faces"].items():
                folder = out / "nodes" / node
                files = [write_image(folder / f"{face}{s}", image, quality=quality)
                         for s in suffixes]
                manifest.record(node, face, keys[node, face], files)
                log.write(f"{time.strftime('%Y-%m-%dT%H:%M:%S')} {node} {face} "
                          f"{per_face:.3f}s {keys[node, face]}\n")
                log.flush()
                bar.update(1)
    bar.close()


def _quiet(progress) -> bool | None:
    # None lets tqdm decide: a bar on a terminal, silence in pipes and logs
    return None if progress is None else not progress
