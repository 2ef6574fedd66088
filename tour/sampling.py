"""Sampling a cube map or a panorama along arbitrary directions.

Both samplers work the same way: compute, once per geometry, where every
output pixel falls in a source image, and let OpenCV's remap do the per-pixel
work. Cube maps are sampled from an *atlas*: the six faces laid out 3×2, each
grown by a border of PAD pixels taken from its neighbours, so that bilinear
and bicubic filtering run across face edges exactly as within a face (no
seams, no clamped edges). Panoramas wrap in yaw and are continued across the
poles the same way.

Large conversions avoid copying anything they can avoid: cube → equirect
remaps each face straight from the caller's array and redoes only the pixels
at the seams from thin strips (sample_faces), and the work is split in bands
of rows shared by both cores (remap_all).
"""

from __future__ import annotations

import os
import threading
from concurrent.futures import ThreadPoolExecutor
from functools import lru_cache

import cv2
import numpy as np

from . import geometry as g

#: Border, in pixels, added to every face of the atlas (enough for bicubic).
PAD = 2

#: Rows per remap call for large outputs. Thin bands take about 15% less CPU
#: than one large call (measured at 4096×2048 and 6×1024²; OpenCV walks a
#: large output in 128×128 blocks, reading maps and source in short pieces).
#: Calls this small run on one thread each inside OpenCV: see remap_all.
BAND = 16

INTERPOLATIONS = {
    "nearest": cv2.INTER_NEAREST,
    "bilinear": cv2.INTER_LINEAR,
    "bicubic": cv2.INTER_CUBIC,
}


def _interp(name: str) -> int:
    try:
        return INTERPOLATIONS[name]
    except KeyError:
        raise ValueError(
            f"unknown interpolation {name!r}: use one of {', '.join(INTERPOLATIONS)}") from None


def _atlas_origin(index, n: int):
    """Top-left (x, y) in the atlas of the padded face with this index."""
    m = n + 2 * PAD
    index = np.asarray(index)
    return (index % 3) * m, (index // 3) * m


def _ring_samples(n: int):
    """The border ring of a face grown by PAD: its pixels' padded coordinates
    (x, y, each in [-PAD, n + PAD)) and, for each of the six faces, two
    samples (face index, column, row) of the neighbour it shows; the ring
    value is the mean of the two."""
    m = n + 2 * PAD
    ring = np.ones((m, m), dtype=bool)
    ring[PAD:-PAD, PAD:-PAD] = False
    rows, cols = np.nonzero(ring)
    return cols - PAD, rows - PAD, [_neighbour_samples(k, cols - PAD, rows - PAD, n)
                                    for k in range(6)]


def _neighbour_samples(k: int, x: np.ndarray, y: np.ndarray, n: int):
    """Two samples, clamped into their face, along the directions of padded
    pixels (x, y) of face k (see _ring_samples)."""
    f, r, u = g.frame(g.FACES[k])
    a, b = 2 * (x + 0.5) / n - 1, 1 - 2 * (y + 0.5) / n
    d = f + a[:, None] * r + b[:, None] * u
    # The diagonal pixels of a corner block look exactly along the edge
    # between the two neighbours; there the value is the mean of both
    # faces' edge samples, which are half a pixel off in opposite senses.
    second = d.copy()
    axis = np.argmax(np.abs(d), axis=-1)
    tie = np.isclose(np.sort(np.abs(d), axis=-1)[:, 1], np.abs(d).max(axis=-1))
    second[np.arange(len(d)), axis] *= np.where(tie, 1 - 1e-9, 1.0)
    out = []
    for v in (d, second):
        index, fa, fb = g.face_of(v)
        px, py = g.face_pixel(fa, fb, n)
        out.append((index, np.clip(px, 0, n - 1), np.clip(py, 0, n - 1)))
    return out


@lru_cache(maxsize=16)
def _border_sources(n: int):
    """Where each border pixel of the atlas lies, and where along its own
    direction it falls in the neighbouring face: (atlas rows, atlas columns,
    x map, y map), the maps reading the atlas's own interior pixels."""
    x, y, samples = _ring_samples(n)
    ys, xs, maps = [], [], []
    for k, pair in enumerate(samples):
        maps.append([_in_atlas(j, px, py, n) for j, px, py in pair])
        ox, oy = _atlas_origin(k, n)
        ys.append(y + PAD + oy)
        xs.append(x + PAD + ox)
    # OpenCV wants maps under 32767 on a side: lay the list out in rows.
    coords = [rows_of(np.concatenate([m[s][c] for m in maps]).astype(np.float32))
              for s in (0, 1) for c in (0, 1)]
    return np.concatenate(ys), np.concatenate(xs), coords


def _in_atlas(index, px, py, n: int):
    """Atlas coordinates of face pixel coordinates."""
    sx, sy = _atlas_origin(index, n)
    return px + sx + PAD, py + sy + PAD


def rows_of(v: np.ndarray, width: int = 1024) -> np.ndarray:
    """A list of map values laid out as rows (OpenCV maps stay under 32767 a side)."""
    out = np.zeros(-(-v.size // width) * width, dtype=v.dtype)
    out[:v.size] = v
    return out.reshape(-1, width)


def atlas(faces: np.ndarray) -> np.ndarray:
    """The padded 3×2 atlas of a (6, n, n[, c]) stack of faces."""
    n = faces.shape[1]
    m = n + 2 * PAD
    out = np.zeros((2 * m, 3 * m) + faces.shape[3:], dtype=faces.dtype)
    for k in range(6):
        ox, oy = _atlas_origin(k, n)
        out[oy + PAD:oy + PAD + n, ox + PAD:ox + PAD + n] = faces[k]
    ys, xs, (mx1, my1, mx2, my2) = _border_sources(n)
    v1 = remap(out, mx1, my1, "bilinear").astype(np.float32)
    v2 = remap(out, mx2, my2, "bilinear").astype(np.float32)
    values = ((v1 + v2) / 2).reshape((-1,) + faces.shape[3:])[:ys.size]
    if np.issubdtype(faces.dtype, np.integer):
        values = np.rint(values)
    out[ys, xs] = values.astype(faces.dtype)
    return out


def cube_map_coords(d: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Atlas coordinates (x, y), float32, of directions d for faces of size n."""
    index, a, b = g.face_of(d)
    px, py = g.face_pixel(a, b, n)
    ox, oy = _atlas_origin(index, n)
    return (px + PAD + ox).astype(np.float32), (py + PAD + oy).astype(np.float32)


def remap(image: np.ndarray, mx: np.ndarray, my=None, interpolation: str = "bilinear",
          border: int = cv2.BORDER_REPLICATE) -> np.ndarray:
    """cv2.remap that accepts any channel count (OpenCV stops at four)."""
    mode = _interp(interpolation)
    if mode == cv2.INTER_NEAREST and mx.dtype == np.float32 and my is not None:
        mx, my = np.rint(mx), np.rint(my)  # OpenCV truncates: round to the centre
    if image.ndim == 3 and image.shape[2] > 4:
        return np.stack([remap(image[..., c], mx, my, interpolation, border)
                         for c in range(image.shape[2])], axis=-1)
    out = cv2.remap(image, mx, my, mode, borderMode=border)
    if image.ndim == 3 and out.ndim == 2:
        out = out[..., None]
    return out


def sample_cube(faces: np.ndarray, d: np.ndarray, interpolation: str = "bilinear") -> np.ndarray:
    """Sample a (6, n, n[, c]) face stack along directions d of shape (h, w, 3)."""
    mx, my = cube_map_coords(d, faces.shape[1])
    return remap(atlas(faces), mx, my, interpolation)


def fixed_point(mx: np.ndarray, my: np.ndarray, interpolation: str):
    """OpenCV's fast fixed-point form of a float map (1/32 pixel steps);
    for nearest, the float map rounded to pixel centres."""
    if interpolation == "nearest":
        return np.rint(mx), np.rint(my)
    return cv2.convertMaps(mx, my, cv2.CV_16SC2)


def remap_banded(image: np.ndarray, map1: np.ndarray, map2, interpolation: str,
                 border: int, band: int = 2 * BAND, out: np.ndarray | None = None) -> np.ndarray:
    """remap in bands of rows into one output (made, or given as ``out``),
    on all cores: for a large output this takes about 15% less CPU than one
    call (see BAND). At most four channels."""
    h, w = map1.shape[:2]
    if out is None:
        out = np.empty((h, w) + image.shape[2:], dtype=image.dtype)
    mode = _interp(interpolation)
    remap_all([(image, map1[r:r + band], map2[r:r + band], mode, out[r:r + band], border)
               for r in range(0, h, band)])
    return out


_pool: ThreadPoolExecutor | None = None
_pool_size = 0


def remap_all(calls) -> None:
    """Run cv2.remap calls (source, map1, map2, mode, dst, border) on as many
    threads as OpenCV uses. A call this small runs on one thread inside
    OpenCV (it splits work in pieces of 64K pixels), so we share them out:
    each thread takes the next call when it is free, which keeps both cores
    busy even when calls differ in cost or another process takes a core for
    a while. cv2 releases the GIL while it works."""
    global _pool, _pool_size
    workers = max(1, min(cv2.getNumThreads(), os.cpu_count() or 1, len(calls)))
    order = iter(calls)
    lock = threading.Lock()

    def run():
        while True:
            with lock:
                call = next(order, None)
            if call is None:
                return
            src, m1, m2, mode, dst, border = call
            cv2.remap(src, m1, m2, mode, dst=dst, borderMode=border)

    if _pool_size < workers - 1:
        _pool, _pool_size = ThreadPoolExecutor(workers - 1, thread_name_prefix="tour-remap"), workers - 1
    futures = [_pool.submit(run) for _ in range(workers - 1)]
    run()
    for f in futures:
        f.result()


# --- panoramas ------------------------------------------------------------


def continued_equirect(image: np.ndarray, rows: slice = slice(None)) -> np.ndarray:
    """Rows of a panorama grown by PAD rows across each pole they touch.

    Past the top row at column x lies the top row at column x + W/2 (over the
    pole). Columns are not padded: remap with BORDER_WRAP wraps yaw.
    """
    h, w = image.shape[:2]
    start, stop, _ = rows.indices(h)
    parts = [image[start:stop]]
    if start == 0:
        parts.insert(0, np.roll(image[PAD - 1::-1], w // 2, axis=1))
    if stop == h:
        parts.append(np.roll(image[:h - PAD - 1:-1], w // 2, axis=1))
    return np.concatenate(parts, axis=0)


def equirect_coords(d: np.ndarray, width: int, height: int, rows: slice = slice(None)):
    """Map coordinates of directions d into continued_equirect(image, rows)."""
    col, row = g.equirect_pixel(d, width, height)
    start = rows.indices(height)[0]
    shift = PAD if start == 0 else -start
    return col.astype(np.float32), (row + shift).astype(np.float32)


def sample_equirect(image: np.ndarray, d: np.ndarray, interpolation: str = "bilinear") -> np.ndarray:
    """Sample a W×H panorama along directions d of shape (h, w, 3)."""
    h, w = image.shape[:2]
    mx, my = equirect_coords(d, w, h)
    return remap(continued_equirect(image), mx, my, interpolation, cv2.BORDER_WRAP)


# --- a cube sampled face by face ----------------------------------------------
#
# Building the atlas copies all six faces (18 MB at 1024²), which costs as
# much as a fifth of a cube → equirect conversion. Instead, each face is
# remapped straight from the caller's array into the rectangles of the output
# it covers (BORDER_TRANSPARENT leaves other faces' pixels alone), and only
# the few output pixels whose filter reaches over a face edge are redone from
# thin *seam strips*: for each face and edge, the rows [-PAD, 2 PAD) of the
# padded face (as in the atlas) along that edge, turned so the edge is
# horizontal. Turning and flipping keep bilinear and bicubic taps exact.

#: Rows of a seam strip: PAD of border, then 2 PAD of the face itself.
STRIP = 3 * PAD


def _strip_coords(k, x, y, n: int):
    """Seam-strip coordinates (column, row) of padded pixel (x, y) of face k,
    on the strip of its nearest edge (0 top, 1 bottom, 2 left, 3 right)."""
    x, y = np.asarray(x, np.float64), np.asarray(y, np.float64)
    depth = np.stack([y, n - 1 - y, x, n - 1 - x])
    edge = np.argmin(depth, axis=0)
    v = np.take_along_axis(depth, edge[None], axis=0)[0]
    u = np.where(edge < 2, x, y)
    return u + PAD, (np.asarray(k) * 4 + edge) * STRIP + v + PAD


def _strip_border(n: int):
    """The border of every seam strip, (strip, v, u) in the order seam_strips
    fills it: the PAD rows beyond the edge, then the PAD columns before and
    after the face on the face rows."""
    k = np.arange(24)[:, None, None]
    parts = [np.mgrid[-PAD:0, -PAD:n + PAD], np.mgrid[0:2 * PAD, -PAD:0],
             np.mgrid[0:2 * PAD, n:n + PAD]]
    return [np.broadcast_arrays(k, v[None], u[None]) for v, u in parts]


@lru_cache(maxsize=16)
def _strip_sources(n: int):
    """Maps (x, y) from the border pixels of the seam strips (in the order
    of _strip_border) to the strips' face rows, plus the few border pixels
    whose value is the mean of two samples (corner diagonals) and the maps
    of their second sample."""
    strip, v, u = (np.concatenate([p[i].ravel() for p in _strip_border(n)]) for i in range(3))
    k, edge = strip // 4, strip % 4
    x = np.select([edge < 2, edge == 2], [u, v], n - 1 - v)
    y = np.select([edge == 0, edge == 1], [v, n - 1 - v], u)
    coords = np.zeros((2, 2, x.size))
    for face in range(6):
        mine = np.flatnonzero(k == face)
        for s, (j, px, py) in enumerate(_neighbour_samples(face, x[mine], y[mine], n)):
            depth = np.stack([py, n - 1 - py, px, n - 1 - px])
            # Both bilinear taps must be face rows, which are filled first.
            assert (depth.min(axis=0) < 2 * PAD - 1).all()
            coords[s, :, mine] = np.stack(_strip_coords(j, px, py, n), axis=-1)
    tie = np.flatnonzero((coords[0] != coords[1]).any(axis=0))
    first = [rows_of(c.astype(np.float32)) for c in coords[0]]
    second = [rows_of(c[tie].astype(np.float32)) for c in coords[1]]
    return first, tie, second


def seam_strips(faces) -> np.ndarray:
    """The seam strips of six faces (a sequence of (n, n[, c]) arrays), stacked
    as a (24 STRIP, n + 2 PAD[, c]) image: face k's edge e is strip 4k + e."""
    n = faces[0].shape[0]
    m = n + 2 * PAD
    out = np.zeros((24 * STRIP, m) + faces[0].shape[2:], dtype=faces[0].dtype)
    body = slice(PAD, PAD + n)
    for k, face in enumerate(faces):
        rows = [face[:2 * PAD], face[n - 1:n - 1 - 2 * PAD:-1],
                face[:, :2 * PAD].swapaxes(0, 1), face[:, n - 1:n - 1 - 2 * PAD:-1].swapaxes(0, 1)]
        for edge, r in enumerate(rows):
            top = (4 * k + edge) * STRIP + PAD
            out[top:top + 2 * PAD, body] = r
    (mx, my), tie, (tx, ty) = _strip_sources(n)
    channels = faces[0].shape[2:]
    values = remap(out, mx, my, "bilinear").reshape((-1,) + channels)
    if tie.size:
        second = remap(out, tx, ty, "bilinear").reshape((-1,) + channels)[:tie.size]
        mean = (values[tie].astype(np.float32) + second) / 2
        values[tie] = np.rint(mean) if np.issubdtype(out.dtype, np.integer) else mean
    strips = out.reshape((24, STRIP, m) + channels)
    start = 0
    for (_, v, _), rows, cols in zip(_strip_border(n), (slice(0, PAD), slice(PAD, None),
                                                        slice(PAD, None)),
                                     (slice(None), slice(0, PAD), slice(n + PAD, None))):
        stop = start + v.size
        strips[:, rows, cols] = values[start:stop].reshape(v.shape + channels)
        start = stop
    return out


def _reach(interpolation: str) -> tuple[int, int]:
    """Filter taps before and after a sample's integer part."""
    return {"nearest": (0, 0), "bilinear": (0, 1), "bicubic": (1, 2)}[interpolation]


def _column_runs(present: np.ndarray):
    """(start, stop) of the runs of True in a 1-D boolean array."""
    edges = np.flatnonzero(np.diff(np.concatenate([[0], present.astype(np.int8), [0]])))
    return list(zip(edges[::2], edges[1::2]))


def _bands(index: np.ndarray, k: int, band: int = BAND):
    """Rectangles (row0, row1, col0, col1) covering the pixels of face k: in
    bands of rows, each run of columns the face has there."""
    rects = []
    for r0 in range(0, index.shape[0], band):
        r1 = min(index.shape[0], r0 + band)
        present = (index[r0:r1] == k).any(axis=0)
        rects += [(r0, r1, a, b) for a, b in _column_runs(present)]
    return rects


def _convert(mx: np.ndarray, my: np.ndarray, interpolation: str):
    """A map in the form remap is fastest with, and the integer part of each
    sample as OpenCV will see it."""
    if interpolation == "nearest":
        mx, my = np.rint(mx), np.rint(my)
        return (mx, my), mx.astype(np.int32), my.astype(np.int32)
    m1, m2 = cv2.convertMaps(mx, my, cv2.CV_16SC2)
    return (m1, m2), m1[..., 0].astype(np.int32), m1[..., 1].astype(np.int32)


def face_plan(d: np.ndarray, n: int, interpolation: str = "bilinear"):
    """How sample_faces samples faces of size n along directions d (h, w, 3):
    per face, output rectangles with their maps; then the seam pixels (flat
    output indices) with their maps into the seam strips. Cache it."""
    lo, hi = _reach(interpolation)
    h, w = d.shape[:2]
    index, a, b = g.face_of(d)
    px, py = g.face_pixel(a, b, n)
    calls, seams, seam_x, seam_y = [], [], [], []
    for k in range(6):
        for r0, r1, c0, c1 in _bands(index, k):
            mine = index[r0:r1, c0:c1] == k
            # Other faces' pixels get a sample far outside: remap skips them.
            mx = np.where(mine, px[r0:r1, c0:c1], -8).astype(np.float32)
            my = np.where(mine, py[r0:r1, c0:c1], -8).astype(np.float32)
            maps, ix, iy = _convert(mx, my, interpolation)
            inside = ((ix >= lo) & (ix <= n - 1 - hi) & (iy >= lo) & (iy <= n - 1 - hi))
            rr, cc = np.nonzero(mine & ~inside)
            calls.append((slice(r0, r1), slice(c0, c1), k, maps))
            if not rr.size:
                continue
            flat = (rr + r0) * w + cc + c0
            sx, sy = _strip_coords(k, px.ravel()[flat], py.ravel()[flat], n)
            seams.append(flat)
            seam_x.append(sx)
            seam_y.append(sy)
    if not seams:  # possible for nearest: no sample falls outside its face
        return calls, np.zeros(0, np.intp), (None, None)
    sx = rows_of(np.concatenate(seam_x).astype(np.float32))
    sy = rows_of(np.concatenate(seam_y).astype(np.float32))
    maps = _convert(sx, sy, interpolation)[0]
    return calls, np.concatenate(seams), maps


def sample_faces(faces, plan, interpolation: str = "bilinear") -> np.ndarray:
    """Sample six faces (a sequence of (n, n[, c]) arrays, at most four
    channels) through a face_plan, without building the atlas."""
    calls, seams, (m1, m2) = plan
    mode = _interp(interpolation)
    first = faces[0]
    h = max(c[0].stop for c in calls)
    w = max(c[1].stop for c in calls)
    out = np.empty((h, w) + first.shape[2:], dtype=first.dtype)
    remap_all([(faces[k], map1, map2, mode, out[rows, cols], cv2.BORDER_TRANSPARENT)
               for rows, cols, k, (map1, map2) in calls])
    if seams.size:
        values = cv2.remap(seam_strips(faces), m1, m2, mode, borderMode=cv2.BORDER_REPLICATE)
        flat = out.reshape((-1,) + first.shape[2:])
        flat[seams] = values.reshape((-1,) + first.shape[2:])[:seams.size]
    return out
