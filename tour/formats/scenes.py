"""What an importer reads from another tool's tour, and writing it as ours.

A Source holds scenes as the other tool keeps them: faces in its own
convention, link hotspots in each scene's own frame, positions and headings
only where the format has a place for them. ``write_tour`` fills in what is
missing (positions.solve) and writes the tour file with its faces beside it,
all or nothing.
"""

from __future__ import annotations

import os
import re
import shutil
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import TourError
from ..model import Floor, Link, Node, Tour, View


@dataclass
class Hotspot:
    """A link hotspot: toward scene ``target``, degrees in the scene's own
    frame (yaw clockwise from its faces' yaw 0, pitch up)."""

    target: str
    yaw: float
    pitch: float


@dataclass
class Scene:
    """One node as another tool keeps it. Faces are either ``files`` to copy
    as they are (six in ``convention``'s key order, or one panorama with
    ``layout``) or ``arrays`` keyed by ``convention``'s names, written as PNG."""

    id: str
    title: str = ""
    files: list[Path] | None = None
    arrays: dict[str, np.ndarray] | None = None
    convention: str | None = None
    layout: str | None = None
    view: View | None = None   # yaw in the scene's own frame, as the format keeps it
    yaw_offset: float | None = None
    position: tuple[float, ...] | None = None
    floor: str | None = None
    hotspots: list[Hotspot] = field(default_factory=list)


@dataclass
class Source:
    path: Path
    name: str
    scenes: list[Scene]
    start: str | None = None
    eye_height: float = 1.6
    floors: dict[str, Floor] = field(default_factory=dict)


# Faces are written as KEY.png in the scene's convention: a list of files
# named by a convention's own keys is read as those faces (naming.own).


def slug(text: str, index: int) -> str:
    """A file-safe folder name for a node (ids may hold any character)."""
    s = re.sub(r"[^A-Za-z0-9_-]+", "_", text)[:40].strip("_") or "node"
    return f"{index:03d}-{s}"


def check(src: Source) -> None:
    """One line for the first thing that makes the source unusable."""
    ids = [s.id for s in src.scenes]
    if not ids:
        raise TourError(f"{src.path}: holds no scenes; nothing to import")
    dup = sorted({i for i in ids if ids.count(i) > 1})
    if dup:
        raise TourError(f"{src.path}: scene id {dup[0]} is used twice; give every scene its own id")
    for s in src.scenes:
        for h in s.hotspots:
            if h.target not in ids:
                raise TourError(f"{src.path}: scene {s.id}: a link hotspot goes to {h.target}, "
                                f"which is not a scene; fix its target or remove it")
        paths = list(s.files or [])
        for p in paths:
            if not Path(p).is_file():
                raise TourError(f"{src.path}: scene {s.id}: face image {p} is missing; "
                                "export the tour again with its images")


def build(src: Source, faces_of) -> tuple[Tour, list[str]]:
    """Our tour from a source (positions solved where missing) and one
    report line per node; ``faces_of(scene)`` gives the node's faces entry."""
    from .positions import solve

    check(src)
    ids = [s.id for s in src.scenes]
    report: list[str] = []
    positions = {s.id: s.position for s in src.scenes if s.position is not None}
    offsets = {s.id: s.yaw_offset for s in src.scenes if s.yaw_offset is not None}
    floors = dict(src.floors)
    if len(positions) < len(ids):
        links = [(s.id, h.target, h.yaw, h.pitch) for s in src.scenes for h in s.hotspots]
        sol = solve(ids, links, offsets, src.eye_height)
        for s in src.scenes:
            positions.setdefault(s.id, sol.positions[s.id])
        offsets = {**{k: round(v, 4) + 0.0 for k, v in sol.yaw_offsets.items()}, **offsets}
        for nid in ids:
            how = "" if nid in sol.fixed else " (heading fixed by nothing: set to 0)"
            report.append(f"{nid}: position {positions[nid][0]:.2f} {positions[nid][1]:.2f}, "
                          f"bearings agree within {sol.residuals[nid]:.2f}° RMS{how}")
    nodes = {}
    targets = {s.id: {h.target for h in s.hotspots} for s in src.scenes}
    order = {nid: k for k, nid in enumerate(ids)}
    for s in src.scenes:
        links = []
        for h in s.hotspots:
            back = s.id in targets.get(h.target, ())
            if back and order[h.target] < order[s.id]:
                continue  # the two-way link is already written at the target
            if all(link.target != h.target for link in links):
                links.append(Link(h.target, one_way=not back))
        p = positions[s.id]
        offset = float(offsets.get(s.id, 0.0))
        view = None if s.view is None else View(
            yaw=round(float((s.view.yaw + offset + 180) % 360 - 180), 6), pitch=s.view.pitch,
            roll=s.view.roll, fov=s.view.fov)
        nodes[s.id] = Node(id=s.id, x=round(float(p[0]), 4) + 0.0, y=round(float(p[1]), 4) + 0.0,
                           z=float(p[2]) if len(p) > 2 else None, title=s.title,
                           view=view, yaw_offset=offset,
                           floor=s.floor if s.floor in floors else None, links=links)
        nodes[s.id].faces, nodes[s.id].convention, nodes[s.id].layout = faces_of(s)
    start = src.start if src.start in nodes else ids[0]
    return Tour(name=src.name, nodes=nodes, start=start, eye_height=src.eye_height,
                floors=floors), report


def write_tour(src: Source, out: Path) -> tuple[Path, list[str]]:
    """Write the tour file ``out`` and its faces in ``OUT-faces/`` beside it
    (a schematic plan too when positions were solved): all or nothing."""
    from ..atomic import temp_beside
    from ..tourfile import save

    out = Path(out)
    if out.suffix.lower() not in (".yaml", ".yml"):
        raise TourError(f"-o {out}: name a tour file ending in .yaml")
    if not out.parent.is_dir():
        raise TourError(f"-o {out}: the folder {out.parent} does not exist; create it first")
    # absolute: the tour file's paths are written relative to its own folder
    final = out.parent.absolute() / f"{out.stem}-faces"
    if out.exists() or final.exists():
        raise TourError(f"-o {out}: {out if out.exists() else out.parent / final.name} exists; "
                        "name a new tour "
                        "file (nothing is overwritten)")
    check(src)
    fd, temp = temp_beside(out.parent, f".{out.stem}-faces.", "")
    os.close(fd)
    os.unlink(temp)
    temp = Path(temp)
    temp.mkdir()
    try:
        index = {s.id: i for i, s in enumerate(src.scenes)}

        def faces_of(s: Scene):
            folder = temp / slug(s.id, index[s.id])
            folder.mkdir()
            if s.files is not None:
                kept = []
                for p in s.files:
                    name = Path(p).name if len(s.files) == 1 else (
                        f"{_keys(s)[len(kept)]}{Path(p).suffix.lower()}")
                    shutil.copyfile(p, folder / name)
                    kept.append(final / folder.name / name)
                return (kept[0] if len(kept) == 1 else kept), s.convention, s.layout
            from .folder import encode

            kept = []
            for key in _keys(s):
                # zlib level 1: a third of the time of level 6 on photographs
                (folder / f"{key}.png").write_bytes(encode(s.arrays[key], ".png", png_level=1))
                kept.append(final / folder.name / f"{key}.png")
            return kept, s.convention, None

        tour, report = build(src, faces_of)
        if not tour.floors:
            tour.floors = {"plan": Floor(id="plan", name="Plan")}
            for n in tour.nodes.values():
                n.floor = "plan"
            tour.floors["plan"] = _schematic(tour, temp, final)
        os.replace(temp, final)
    except BaseException:
        shutil.rmtree(temp, ignore_errors=True)
        raise
    try:
        save(tour, out)
    except BaseException:
        shutil.rmtree(final, ignore_errors=True)
        raise
    return out, report


def _keys(s: Scene) -> tuple[str, ...]:
    from ..conventions import get

    return get(s.convention).keys


def _schematic(tour: Tour, temp: Path, final: Path) -> Floor:
    """A plan image of the nodes and links (no floor plan came with the tour)."""
    from PIL import Image, ImageDraw

    from ..web.site import plan_image, plan_pixel

    image, extent = plan_image(tour, "plan")
    picture = Image.fromarray(image)
    draw = ImageDraw.Draw(picture)
    for n in tour.nodes.values():
        x, y = plan_pixel(picture.size, extent, n)
        draw.ellipse([x - 5, y - 5, x + 5, y + 5], fill=(240, 200, 40), outline=(0, 0, 0))
    picture.save(temp / "plan.png")
    return Floor(id="plan", name="Plan", plan=final / "plan.png",
                 extent=tuple(round(v, 4) for v in extent))
