"""``tour info``: what a tour holds, one line per fact, for people and
scripts alike.

Lines are "KIND [ID] key=value ...", split with ``shlex.split``: the tour's
name, start and eye height, then one line per floor and per node (title,
floor, eye position, face size, its depth faces' size if it has depth, where
its links lead), each node followed by one ``link`` line per neighbour,
numbered as the viewer's keys 1-9 and its menu number them. Sizes come from the images' headers alone (quick on any
tour); ``tour validate`` is the command that decodes the pixels.
"""

from __future__ import annotations

import os
import shlex

from . import tourfile
from .errors import TourError


def _num(x: float) -> str:
    return f"{float(x):g}"


def info(path) -> str:
    """A plain-text summary of the tour file at ``path``; TourError if it
    cannot be read (its structure, or any image's header)."""
    from . import facesize, headers

    reading = tourfile.read(path)
    if reading.problems:
        raise TourError(reading.problems[0])
    tour = reading.tour
    q = shlex.quote
    lines = [f"name {q(tour.name)}", f"start {q(tour.start)}",
             f"eye_height {_num(tour.eye_height)}",
             f"floors {len(tour.floors)}", f"nodes {len(tour.nodes)}"]
    for fid, floor in tour.floors.items():
        parts = [f"floor {q(fid)}", f"name={q(floor.name)}", f"z={_num(floor.z)}"]
        if floor.plan is not None:
            try:
                w, h = headers.plan_size(floor.plan)  # refused as the plan inset would
            except TourError as e:
                raise TourError(f"{reading.where(floor=fid)}plan: {reading.relative(e)}") from None
            parts += [f"plan={q(_rel(floor.plan, tour))}", f"plan_size={w}x{h}"]
        if floor.extent is not None:
            parts.append("extent=" + ",".join(_num(v) for v in floor.extent))
        lines.append(" ".join(parts))
    graph = tour.adjacency()
    for nid, node in tour.nodes.items():
        extra = []
        if node.kind == "object" and node.object is not None:
            from .object_frames import frame_problems

            o = node.object
            found, problems = frame_problems(o, decode=False)
            if problems:
                raise TourError(f"{reading.where(node=nid)}{reading.relative(problems[0])}")
            size = "none"
            extra = ["kind=object", f"frame_size={found[0]}x{found[1]}",
                     f"grid={o.columns}x{o.rows}",
                     "pan=" + ",".join(_num(v) for v in o.pan),
                     "tilt=" + ",".join(_num(v) for v in o.tilt),
                     f"wrap={'yes' if o.wrap else 'no'}", f"hotspots={len(o.hotspots)}"]
        elif node.faces is None:
            size = "none"
        else:
            try:
                size = str(facesize.face_size(node.faces, node.naming, node.layout))
            except TourError as e:
                raise TourError(f"{reading.where(node=nid)}{reading.relative(e)}") from None
        x, y, z = tour.eye(nid)
        one_way = [l.target for l in node.links if l.one_way]
        parts = [f"node {q(nid)}", f"title={q(node.title)}", f"floor={q(node.floor or '')}",
                 f"eye={_num(x)},{_num(y)},{_num(z)}", f"face_size={size}"]
        if node.depth is not None:
            parts.append(f"depth_size={_depth_size(node, reading)}")
        parts.append("links=" + q(",".join(graph[nid])))
        if one_way:
            parts.append("one_way=" + q(",".join(one_way)))
        parts += extra
        lines.append(" ".join(parts))
        lines += [f"link {q(nid)} number={i} to={q(target)}"
                  for i, target in enumerate(graph[nid], 1)]
    return "\n".join(lines)


def _depth_size(node, reading) -> int:
    """The size of a node's depth faces, from the first face's EXR header."""
    from .depth import face_paths, face_size

    try:
        w, _ = face_size(face_paths(node.depth)[0])
    except TourError as e:
        raise TourError(f"{reading.where(node=node.id)}depth: {reading.relative(e)}") from None
    return w


def _rel(p, tour) -> str:
    try:
        return os.path.relpath(p, tour.path.absolute().parent)
    except ValueError:
        return str(p)
