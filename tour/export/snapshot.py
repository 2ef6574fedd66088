"""`tour snapshot`: still images of a tour's nodes, made without a display.

Rectilinear views come from the viewer's own scene, offscreen, so a snapshot
of a state is what the viewer shows (and what its `s` key saves); the other
projections show the whole node and are computed from the faces on the CPU.
"""

from __future__ import annotations

from contextlib import contextmanager
from pathlib import Path

import numpy as np

from ..errors import TourError
from ..model import Tour
from . import projections

PROJECTIONS = ("rectilinear", "fisheye", "equirect", "cross")


def _tour(tour) -> Tour:
    if isinstance(tour, Tour):
        return tour
    from ..tourfile import load

    return load(tour)


def initial_view(tour: Tour, node_id: str, view: dict) -> dict:
    """The node's initial view, overridden by any of yaw/pitch/roll/fov given."""
    v = tour.node(node_id).view
    out = {"yaw": 0.0, "pitch": 0.0, "roll": 0.0, "fov": 90.0}
    if v is not None:
        out.update(yaw=v.yaw, pitch=v.pitch, roll=v.roll, fov=v.fov)
    out.update({k: float(x) for k, x in view.items() if x is not None})
    return out


def snapshot(tour, node: str | None = None, yaw: float | None = None,
             pitch: float | None = None, roll: float | None = None,
             fov: float | None = None, size: tuple[int, int] = (1920, 1080),
             projection: str = "rectilinear", overlays: bool = False,
             exposure: float = 0.0) -> np.ndarray:
    """One image (H×W×3 uint8) of a node: a view, a dome master, a panorama or a cross.

    ``size`` is (width, height) for rectilinear views; the fisheye is a
    square of the smaller side; equirect is width × width/2; the cross has
    faces of width/4.

    >>> import tour
    >>> image = tour.snapshot("tours/house.yaml", yaw=90, size=(640, 360))  # doctest: +SKIP
    """
    t = _tour(tour)
    node_id = node or t.start
    t.node(node_id)
    view = initial_view(t, node_id, {"yaw": yaw, "pitch": pitch, "roll": roll, "fov": fov})
    if projection not in PROJECTIONS:
        raise TourError(f"unknown projection {projection!r}: use one of {', '.join(PROJECTIONS)}")
    if projection == "rectilinear":
        return _rectilinear(t, node_id, view, size, overlays, exposure)
    cube = t.node(node_id).load_cube()
    offset = t.node(node_id).yaw_offset
    if projection == "fisheye":
        # Looking up unless a view direction was asked for.
        asked = pitch is not None or yaw is not None
        image = projections.fisheye(cube, min(size), yaw=view["yaw"] if asked else 0.0,
                                    pitch=view["pitch"] if asked else 90.0,
                                    roll=view["roll"], fov=180.0, yaw_offset=offset)
    elif projection == "equirect":
        image = projections.equirect(cube, _even(size[0]), yaw_offset=offset)
    else:
        from ..layouts import join

        world = projections.world_cube(cube, offset)
        image = join(world.resized(max(1, size[0] // 4)), "cross")
    return _to_8bit(image, exposure)


def _even(w: int) -> int:
    return max(2, w - w % 2)


def _to_8bit(image: np.ndarray, exposure: float) -> np.ndarray:
    from ..images import tone_map

    if np.issubdtype(image.dtype, np.floating):
        return tone_map(image, exposure)
    if exposure:
        from ..images import srgb_decode, srgb_encode

        return srgb_encode(srgb_decode(image) * 2.0 ** exposure)
    return image


def _rectilinear(t: Tour, node_id: str, view: dict, size, overlays: bool, exposure: float):
    with offscreen_viewer(t, size, node_id, overlays, exposure) as viewer:
        viewer.look(**view)
        return viewer.screenshot()


@contextmanager
def offscreen_viewer(t: Tour, size, node_id: str, overlays: bool = False, exposure: float = 0.0):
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

    viewer = Viewer(t, size=size, offscreen=True, node=node_id, transition="none",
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
                     exposure=0.0) -> list[Path]:
    """`tour snapshot`: write one image, or with ``every`` one per node named
    by its id (``output`` a folder, or a pattern containing ``{node}``)."""
    from ..images import write_image

    t = _tour(tour_path)
    view = view or {}
    out = Path(output)
    if every:
        pattern = str(out) if "{node}" in str(out) else str(out / "{node}.png")
        targets = [(n, Path(pattern.format(node=n))) for n in t.nodes]
    else:
        if out.is_dir():
            raise TourError(f"{out} is a folder; give a file name such as {out / 'view.png'}, "
                            "or pass --all for one file per node")
        targets = [(node or t.start, out)]
    written = []
    for node_id, path in _progress(targets, "snapshot"):
        image = snapshot(t, node=node_id, size=size, projection=projection,
                         overlays=overlays, exposure=exposure, **view)
        path.parent.mkdir(parents=True, exist_ok=True)
        written.append(write_image(path, image))
    return written


def _progress(items, what):
    from tqdm import tqdm

    return tqdm(items, desc=what, unit="node", disable=len(items) < 2 or None, leave=False)
