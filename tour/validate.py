"""``tour validate``: everything wrong with a tour, one line per problem.

The structure (what ``tour.tourfile`` checks, collected rather than stopping
at the first), the graph (nodes the start cannot reach), the floors (plan
images, nodes outside their plan) and every node's faces: readable, square,
of one size, and meeting along the cube's edges (``tour.seams``); and its
depth faces, if it has them (``tour.depth.problems``).
"""

from __future__ import annotations

from collections import deque

from . import conventions, tourfile
from .errors import TourError
from .model import Tour


def validate(path, notes: list | None = None) -> list[str]:
    """Every problem of the tour file at ``path`` as "file:line: node id:
    what: fix" lines; [] when the tour is clean. What could not be checked
    (the seams of a uniform face) is not a problem: it goes to ``notes``."""
    notes = [] if notes is None else notes
    reading = tourfile.read(path)
    problems = list(reading.problems)
    tour = reading.tour
    if tour is None:
        return problems
    problems += _unreachable(tour, reading)
    problems += _floors(tour, reading)
    for node in tour.nodes.values():
        problems += _faces(tour, node, reading, notes)
        problems += _depth(node, reading)
    return problems


def _depth(node, reading) -> list[str]:
    """The node's depth faces: each readable, six square faces of one size,
    distances positive and finite or inf (``tour.depth.problems``)."""
    if node.depth is None:
        return []
    from . import depth

    where = reading.where(node=node.id)
    try:
        cube = depth.load(node.depth)
    except TourError as e:
        return [f"{where}depth: {reading.relative(e)}"]
    return [f"{where}{p}" for p in depth.problems(cube)]


def _unreachable(tour: Tour, reading) -> list[str]:
    graph = tour.adjacency()
    seen, todo = {tour.start}, deque([tour.start])
    while todo:
        for other in graph[todo.popleft()]:
            if other not in seen:
                seen.add(other)
                todo.append(other)
    return [f"{reading.where(node=nid)}cannot be reached from the start node {tour.start}: "
            "link it from a node that can be reached (or remove it)"
            for nid in tour.nodes if nid not in seen]


def _floors(tour: Tour, reading) -> list[str]:
    from . import images

    problems = []
    for fid, floor in tour.floors.items():
        if floor.plan is not None:
            try:
                # Decoded, not only its header read: the plan inset draws it.
                h, w = images.read_plan(floor.plan).shape[:2]
            except TourError as e:
                problems.append(f"{reading.where(floor=fid)}plan: {reading.relative(e)}")
            else:
                if floor.extent is not None:
                    xmin, ymin, xmax, ymax = floor.extent
                    image_aspect, world_aspect = w / h, (xmax - xmin) / (ymax - ymin)
                    if abs(image_aspect / world_aspect - 1) > 0.05:
                        problems.append(
                            f"{reading.where(floor=fid)}the plan is {w}×{h} pixels but its "
                            f"extent is {xmax - xmin:g}×{ymax - ymin:g} m, so the plan would "
                            "be stretched: fix the extent (or crop the image)")
    for nid, node in tour.nodes.items():
        floor = tour.floors.get(node.floor)
        if floor is None or floor.extent is None:
            continue
        xmin, ymin, xmax, ymax = floor.extent
        if not (xmin <= node.x <= xmax and ymin <= node.y <= ymax):
            problems.append(
                f"{reading.where(node=nid)}position ({node.x:g}, {node.y:g}) lies outside the "
                f"plan of floor {floor.id} (x {xmin:g}..{xmax:g}, y {ymin:g}..{ymax:g}): "
                "fix the position or the floor's extent")
    return problems


def _faces(tour: Tour, node, reading, notes: list) -> list[str]:
    where = reading.where(node=node.id)
    if node.kind == "object":
        if node.object is None:
            return []  # reported by the reading
        from .object_frames import frame_problems

        return [f"{where}{reading.relative(p)}" for p in frame_problems(node.object)[1]]
    if node.faces is None:
        return [f"{where}has no faces: add 'faces:' (a folder, a pattern such as "
                f"{node.id}/{{face}}.jpg, six files or one layout image)"]
    from . import faceio

    try:
        sources = faceio.load_sources(node.faces, naming=node.naming, layout=node.layout,
                                      convention=node.convention)
        found = seam_problems(sources)
    except TourError as e:
        return [f"{where}{reading.relative(e)}"]
    # A uniform face among structured ones (a black ground) is noted; a cube
    # of nothing but plain faces (a placeholder) has no seam to speak of.
    notes += [f"{where}{p.message}" for p in found
              if p.kind == "unchecked" and len(p.files) < 6]
    return [f"{where}{p.message}" for p in found if p.kind != "unchecked"]


def seam_problems(sources) -> list:
    """How the faces read (tour.faceio.Sources) fail to meet, as
    tour.seams.Problem with fixes in the files' names and frames. A named
    convention other than the one in force that makes every seam agree is
    the fix unless one single change explains all; then it is named beside
    that change (Cube 2 and Irrlicht sky boxes differ by exactly one exchange). Faces
    that cannot make a cube raise TourError."""
    from dataclasses import replace

    from . import seams

    found = seams.problems(sources.cube(), sources.frames())
    if not any(p.kind in ("turn", "exchange", "disagree") for p in found):
        return found
    other = _convention_that_fits(sources)
    if other is None:
        return found
    current = conventions.get(sources.convention).name
    changes = [p for p in found if p.kind in ("turn", "exchange")]
    if len(changes) == 1 and not any(p.kind == "disagree" for p in found):
        return [replace(found[0], message=f"{found[0].message} (or, if the files were made "
                        f"for {other}, add 'convention: {other}' to the node)")] + found[1:]
    return [seams.Problem(
        f"the faces look like they follow the {other} convention, not {current}: "
        f"add 'convention: {other}' to the node", "convention", (other,))] + \
        [p for p in found if p.kind == "unchecked"]


def _convention_that_fits(sources) -> str | None:
    """A named convention, other than the one in force, under which every
    seam of the files agrees."""
    from . import seams

    current = conventions.get(sources.convention)
    for name, c in conventions.CONVENTIONS.items():
        if c is current:
            continue
        try:
            cube = sources.cube(name)
        except TourError:
            continue
        if not seams.score(cube.faces).disagreeing():
            return name
    return None
