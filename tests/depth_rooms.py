"""A box room of known size, traced analytically: colour and depth faces of
any eye, for the flight and measuring tests before the bake writes depth.

The room is ROOM (x, y, z extents in metres) with furniture-like boxes and a
window in the east wall through which rays see the sky (depth ``inf``). Each
surface has its own colour and a smooth asymmetric pattern in its plane, so
a view tells position and direction apart; the sky's colour depends on the
direction only, as a sky at infinity does.
"""

from pathlib import Path

import numpy as np

from tour import CubeMap
from tour import depth as tdepth
from tour import geometry as g
from tour.model import Floor, Link, Node, Tour, View

ROOM = np.array([5.0, 4.0, 2.7])
BOXES = [np.array([[0.4, 2.9, 0.0], [1.8, 3.7, 0.9]]),      # a sideboard
         np.array([[3.0, 0.5, 0.0], [4.2, 1.4, 0.75]]),     # a table
         np.array([[3.3, 1.7, 0.0], [3.6, 2.0, 2.7]])]      # a pillar
WINDOW = (5.0, (1.4, 2.6), (0.9, 2.1))                      # x, y range, z range
EYES = {"a": (1.2, 1.2, 1.6), "b": (3.8, 2.8, 1.6), "c": (1.2, 2.4, 1.6)}
PALETTE = np.array([[200, 170, 140], [150, 190, 210], [210, 140, 150], [160, 200, 140],
                    [225, 215, 170], [120, 110, 100],
                    [190, 110, 60], [90, 150, 90], [200, 200, 200]], np.float64)


def trace(eye, d):
    """Distance (inf: sky) and colour (float RGB) along unit directions ``d`` from ``eye``."""
    eye = np.asarray(eye, np.float64)
    d = np.asarray(d, np.float64)
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1.0 / d
        far = np.where(d > 0, ROOM, 0.0)
        ts = (far - eye) * inv
        ts = np.where(np.isfinite(ts), ts, np.inf)
    axis = np.argmin(ts, -1)
    t = np.take_along_axis(ts, axis[..., None], -1)[..., 0]
    side = axis * 2 + (np.take_along_axis(d, axis[..., None], -1)[..., 0] < 0)
    surface = np.array([0, 1, 2, 3, 4, 5])[side]
    p = eye + d * t[..., None]
    x, (y0, y1), (z0, z1) = WINDOW
    sky = (axis == 0) & (d[..., 0] > 0) & (p[..., 1] > y0) & (p[..., 1] < y1) \
        & (p[..., 2] > z0) & (p[..., 2] < z1)
    t = np.where(sky, np.inf, t)
    for k, (lo, hi) in enumerate(BOXES):
        with np.errstate(divide="ignore", invalid="ignore"):
            t0, t1 = (lo - eye) * inv, (hi - eye) * inv
        near, farther = np.minimum(t0, t1), np.maximum(t0, t1)
        near = np.where(np.isnan(near), -np.inf, near)
        farther = np.where(np.isnan(farther), np.inf, farther)
        enter, leave = near.max(-1), farther.min(-1)
        hit = (enter <= leave) & (enter > 0) & (enter < t)
        t = np.where(hit, enter, t)
        surface = np.where(hit, 6 + k, surface)
        sky &= ~hit
    p = eye + d * np.where(np.isfinite(t), t, 0.0)[..., None]
    u = p[..., 0] + 0.7 * p[..., 2]
    v = p[..., 1] - 0.4 * p[..., 2]
    pattern = (np.sin(2 * np.pi * u / 1.1 + 0.3) * np.cos(2 * np.pi * v / 0.7)
               + 0.5 * np.sin(2 * np.pi * (u + 2 * v) / 2.3))
    colour = PALETTE[surface] * (0.78 + 0.15 * pattern)[..., None]
    sky_colour = np.stack([90 + 60 * d[..., 2], 150 + 50 * d[..., 1], 235 + 0 * d[..., 0]], -1)
    colour = np.where(sky[..., None], sky_colour, colour)
    return t, colour


def _unit(d):
    return d / np.linalg.norm(d, axis=-1, keepdims=True)


def colour_cube(eye, n: int) -> CubeMap:
    """The six n×n uint8 colour faces seen from ``eye``."""
    return CubeMap({f: np.clip(np.rint(trace(eye, _unit(g.face_directions(f, n)))[1]), 0, 255)
                    .astype(np.uint8) for f in g.FACES})


def depth_cube(eye, n: int) -> CubeMap:
    """The six n×n float32 depth faces (metres along each ray, inf: sky)."""
    return CubeMap({f: trace(eye, _unit(g.face_directions(f, n)))[0].astype(np.float32)
                    for f in g.FACES})


def view(eye, yaw, pitch=0.0, fov=90.0, size=(640, 360), roll=0.0) -> np.ndarray:
    """The exact view from ``eye`` (traced per window pixel), uint8."""
    d = _unit(g.view_directions(size[0], size[1], yaw, pitch, roll, fov))
    return np.clip(np.rint(trace(eye, d)[1]), 0, 255).astype(np.uint8)


def room_tour(folder, n: int = 512, depth_size: int | None = None, eyes=None,
              with_depth=True) -> Path:
    """Nodes a, b, c of the room on disk (faces ``ID/{face}.png``, depth
    ``ID/{face}.depth.exr`` at n/4 unless ``depth_size``), a—b and a—c linked;
    returns tour.yaml's path."""
    from tour.tourfile import save

    folder = Path(folder)
    eyes = eyes or EYES
    ids = list(eyes)
    nodes = {}
    for i, (node_id, eye) in enumerate(eyes.items()):
        (folder / node_id).mkdir(parents=True, exist_ok=True)
        colour_cube(eye, n).save(str(folder / node_id / "{face}.png"))
        links = [Link(other) for other in ids[i + 1:] if i == 0]
        nodes[node_id] = Node(node_id, eye[0], eye[1], z=eye[2], floor="ground",
                              faces=f"{node_id}/{{face}}.png", links=links,
                              view=View(yaw=60.0) if i == 0 else None)
        if with_depth:
            tdepth.save(depth_cube(eye, depth_size or n // 4), str(folder / node_id / "{face}.depth.exr"))
            nodes[node_id].depth = f"{node_id}/{{face}}.depth.exr"
    floors = {"ground": Floor("ground", "Ground floor", None, None, 0.0)}
    return save(Tour("Box room", nodes, ids[0], 1.6, floors), folder / "tour.yaml")
