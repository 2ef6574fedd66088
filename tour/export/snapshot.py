"""`tour snapshot`: still images of a tour's nodes, made without a display.

Rectilinear views come from the viewer's own scene, offscreen, so a snapshot
of a state is what the viewer shows (and what its `s` key saves); the other
projections show the whole node and are computed from the faces on the CPU.
"""

from __future__ import annotations

import os
import re
from contextlib import ExitStack, contextmanager
from pathlib import Path

import numpy as np

from ..errors import TourError
from ..outputs import check_pixels
from ..model import Tour, View
from . import projections

PROJECTIONS = ("rectilinear", "fisheye", "equirect", "cross")


def _tour(tour) -> Tour:
    if isinstance(tour, Tour):
        return tour
    from ..tourfile import load

    return load(tour)


def initial_view(tour: Tour, node_id: str, view: dict) -> dict:
    """The node's initial view, overridden by any of yaw/pitch/roll/fov given."""
    v = tour.node(node_id).view or View()
    out = {"yaw": v.yaw, "pitch": v.pitch, "roll": v.roll, "fov": v.fov}
    out.update({k: float(x) for k, x in view.items() if x is not None})
    return out


def snapshot(tour, node: str | None = None, yaw: float | None = None,
             pitch: float | None = None, roll: float | None = None,
             fov: float | None = None, size: tuple[int, int] = (1920, 1080),
             projection: str = "rectilinear", overlays: bool = False,
             exposure: float = 0.0, toward: str | None = None, at: float = 0.5,
             frame: tuple[int, int] | None = None) -> np.ndarray:
    """One image (H×W×3 uint8) of a node: a view, a dome master, a panorama or a cross.

    ``size`` is (width, height) for rectilinear views; the fisheye is a
    square of the smaller side; equirect is width × width/2; the cross has
    faces of width/4. With ``toward`` (another node), the frame
    of the flight from ``node`` toward it with the eye at ``at`` of the way
    (0…1; 0 is the view at ``node``, 1 the view at ``toward``), rectilinear only.
    At an object node ``frame`` = (column, row) picks the
    frame (default: the node's initial one), drawn as the viewer draws it.

    >>> import tour
    >>> image = tour.snapshot("tours/house.yaml", yaw=90, size=(640, 360))  # doctest: +SKIP
    """
    t = _tour(tour)
    _check_exposure(exposure)
    asked = {"yaw": yaw, "pitch": pitch, "roll": roll, "fov": fov}
    if toward is not None:
        return _flight_frame(t, node or t.start, toward, at, asked, size, projection,
                             overlays, exposure)
    if frame is not None:
        asked["frame"] = tuple(frame)
    return _render(t, node or t.start, asked, size, projection, overlays, exposure)


def _flight_frame(t: Tour, node_id: str, toward: str, at, asked: dict, size, projection: str,
                  overlays: bool, exposure: float) -> np.ndarray:
    """The frame of the flight from ``node_id`` toward ``toward`` at ``at``."""
    from ..viewer.flight import frame_toward

    t.node(node_id)
    t.node(toward)
    if projection != "rectilinear":
        raise TourError(f"--toward draws a flight's frame as the viewer does: a rectilinear "
                        f"view, not {projection}; leave out --projection")
    at = float(at)
    if not 0.0 <= at <= 1.0 or at != at:
        raise TourError(f"--at {at:g} is outside 0..1 (0: at {node_id}, 1: at {toward}); choose one inside")
    view = initial_view(t, node_id, asked)
    with offscreen_viewer(t, size, node_id, overlays, exposure, transition="fly") as v:
        _look(v, node_id, view)
        image = frame_toward(v, toward, at)
    if image is None:
        raise TourError(f"node {toward}: {v.message}")
    return image


def _render(t: Tour, node_id: str, asked: dict, size, projection: str, overlays: bool,
            exposure: float, viewer=None) -> np.ndarray:
    """One node's image; rectilinear views reuse ``viewer`` when given."""
    t.node(node_id)
    asked = dict(asked)
    frame = asked.pop("frame", None)
    view = initial_view(t, node_id, asked)
    if projection not in PROJECTIONS:
        raise TourError(f"unknown projection {projection!r}: use one of {', '.join(PROJECTIONS)}")
    if t.nodes[node_id].kind == "object":
        if projection != "rectilinear":
            raise TourError(f"node {node_id} is an object node: it has frames, not a cube to "
                            f"project as {projection}; use --projection rectilinear (and --frame C,R)")
        if frame is not None:
            view["frame"] = frame
    elif frame is not None:
        raise TourError(f"node {node_id} is a cube node: --frame picks a frame of an object "
                        "node; leave it out")
    if projection == "rectilinear":
        if viewer is None:
            with offscreen_viewer(t, size, node_id, overlays, exposure) as v:
                return _look(v, node_id, view)
        return _look(viewer, node_id, view)
    cube = t.node(node_id).load_cube()
    offset = t.node(node_id).yaw_offset
    if projection == "fisheye":
        # Looking up unless a view direction was asked for.
        looking = asked.get("pitch") is not None or asked.get("yaw") is not None
        image = projections.fisheye(cube, min(size), yaw=view["yaw"] if looking else 0.0,
                                    pitch=view["pitch"] if looking else 90.0,
                                    roll=view["roll"], fov=180.0, yaw_offset=offset)
    elif projection == "equirect":
        image = projections.equirect(cube, _even(size[0]), yaw_offset=offset)
    else:
        from ..layouts import join

        world = projections.world_cube(cube, offset)
        image = join(world.resized(max(1, size[0] // 4)), "cross")
    return _to_8bit(image, exposure)


def _look(viewer, node_id: str, view: dict) -> np.ndarray:
    """The viewer at a node (full-resolution faces) and a view: its screenshot."""
    view = dict(view)
    frame = view.pop("frame", None)
    if viewer.state.node != node_id:
        if not viewer.goto(node_id):
            if viewer.tour.nodes[node_id].kind == "object":
                from ..viewer.object_node import check_frames

                check_frames(viewer.tour.nodes[node_id])
                raise TourError(f"node {node_id}: {viewer.message}")
            # The node's own error (it names the node and the file), not the
            # viewer's "cannot go to …" around it.
            try:
                viewer.tour.node(node_id).load_cube()
            except TourError as e:
                raise TourError(f"node {node_id}: {e}") from None
            raise TourError(f"node {node_id}: {viewer.message}")
        viewer.settle()
    viewer.look(**view)
    if viewer.tour.nodes[node_id].kind == "object":
        grid = viewer.tour.nodes[node_id].object
        viewer.show_frame(*(frame if frame is not None else grid.frame))
    return viewer.screenshot()


def output_size(projection: str, size) -> tuple[int, int]:
    """Width and height of the image a projection writes for ``size``."""
    if projection == "fisheye":
        return min(size), min(size)
    if projection == "equirect":
        return _even(size[0]), _even(size[0]) // 2
    if projection == "cross":
        face = max(1, size[0] // 4)
        return 4 * face, 3 * face
    return tuple(size)


def _even(w: int) -> int:
    return max(2, w - w % 2)


def _check_exposure(exposure) -> None:
    if not np.isfinite(exposure):
        raise TourError(f"--exposure {exposure:g} is not a number of stops; give a finite EV "
                        "such as 1 or -0.5")


def _to_8bit(image: np.ndarray, exposure: float) -> np.ndarray:
    """uint8 sRGB of a face or projection exposed by ``exposure`` EV: HDR is
    scaled and tone-mapped; 8-bit sRGB is decoded to linear light, scaled by
    2**EV, clipped at white and encoded again."""
    from ..images import tone_map

    if np.issubdtype(image.dtype, np.floating):
        return tone_map(image, exposure)
    if exposure:
        from ..images import exposure_scale, srgb_decode, srgb_encode

        linear = np.clip(srgb_decode(image) * exposure_scale(exposure), 0, 1)
        return np.rint(srgb_encode(linear) * 255).astype(np.uint8)
    return image


@contextmanager
def offscreen_viewer(t: Tour, size, node_id: str, overlays: bool = False, exposure: float = 0.0,
                     transition: str = "none"):
    """The viewer's own scene, offscreen, at a node with full-resolution faces:
    with ``overlays`` as the viewer shows it (hotspots and plan inset), else
    the bare view."""
    from ..viewer import Viewer

    def load(nid):
        cube = t.nodes[nid].load_cube()
        if not cube.hdr and not exposure:
            return cube
        from ..cubemap import CubeMap

        return CubeMap({f: _to_8bit(a, exposure) for f, a in cube.faces.items()})

    viewer = Viewer(t, size=size, offscreen=True, node=node_id, transition=transition,
                    hotspots=overlays, loader=load)
    try:
        if viewer.state.plan != overlays:
            viewer.press("p")
        viewer.settle()
        yield viewer
    finally:
        viewer.close()


def snapshot_command(tour_path, output, node=None, every=False, view=None,
                     size=(1920, 1080), projection="rectilinear", overlays=False,
                     exposure=0.0, toward=None, at=0.5, frame=None) -> list[Path]:
    """`tour snapshot`: write one image, or with ``every`` one per node named
    by its id (``output`` a folder, or a pattern containing ``{node}``);
    with ``toward``, the frame of the flight from ``node`` toward it at ``at``."""
    from ..images import write_image

    t = _tour(tour_path)
    _check_exposure(exposure)
    view = dict(view or {})
    if frame is not None:
        if every:
            raise TourError("--frame picks a frame of one object node: give --node, not --all")
        view["frame"] = tuple(frame)
    out = Path(output)
    if every:
        targets = [(n, path) for n, path in zip(t.nodes, node_paths(output, list(t.nodes)))]
    else:
        if out.is_dir():
            raise TourError(f"{out} is a folder; give a file name such as {out / 'view.png'}, "
                            "or pass --all for one file per node")
        targets = [(node or t.start, out)]
    from ..images import check_writable_suffix

    for _, path in targets:  # refuse a bad name before any rendering
        check_writable_suffix(path)
    check_pixels(*output_size(projection, size), f"a {projection} image")
    if toward is not None:
        if every:
            raise TourError("--toward draws one flight's frame: give --node, not --all")
        image = _flight_frame(t, node or t.start, toward, at, view, size, projection,
                              overlays, exposure)
        out.parent.mkdir(parents=True, exist_ok=True)
        return [write_image(out, image)]
    with ExitStack() as stack:
        viewer = None
        if projection == "rectilinear" and len(targets) > 1:  # one scene for every node
            viewer = stack.enter_context(
                offscreen_viewer(t, size, targets[0][0], overlays, exposure))
        written = []
        for node_id, path in _progress(targets, "snapshot"):
            image = _render(t, node_id, view, size, projection, overlays, exposure, viewer)
            path.parent.mkdir(parents=True, exist_ok=True)
            written.append(write_image(path, image))
    return written


def node_paths(output, ids: list[str]) -> list[Path]:
    """Where ``--all`` writes each node: ``output`` is a folder (``ID.png``
    inside) or a pattern in which ``{node}`` is replaced by each id, as text
    (no other field, no format spec). Every path lies inside the folder named
    before the first ``{node}``; TourError otherwise."""
    from ..outputs import inside

    text = str(output)
    others = sorted(set(re.findall(r"\{[^{}]*\}", text)) - {"{node}"})
    if others:
        raise TourError(f"{text}: only {{node}} is replaced in an --all pattern (by each "
                        f"node's id), not {others[0]}; write {{node}} or a folder")
    if "{node}" not in text:
        text = str(Path(text) / "{node}.png")
    head = text[:text.index("{node}")]
    folder = Path(head).parent if not head.endswith(("/", os.sep)) else Path(head)
    paths = [Path(text.replace("{node}", n)) for n in ids]
    for path in paths:
        inside(folder, path, "the folder")
    return paths


def _progress(items, what):
    from tqdm import tqdm

    return tqdm(items, desc=what, unit="node", disable=len(items) < 2 or None, leave=False)
