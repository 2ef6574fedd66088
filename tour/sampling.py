"""Sampling a cube map or a panorama along arbitrary directions.

Both samplers work the same way: compute, once per geometry, where every
output pixel falls in a source image, and let OpenCV's remap do the per-pixel
work. Cube maps are sampled from an *atlas*: the six faces laid out 3×2, each
grown by a border of PAD pixels taken from its neighbours, so that bilinear
and bicubic filtering run across face edges exactly as within a face (no
seams, no clamped edges). Panoramas wrap in yaw and are continued across the
poles the same way.
"""

from __future__ import annotations

from functools import lru_cache

import cv2
import numpy as np

from . import geometry as g

#: Border, in pixels, added to every face of the atlas (enough for bicubic).
PAD = 2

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


@lru_cache(maxsize=16)
def _border_sources(n: int):
    """Where each border pixel of the atlas lies, and where along its own
    direction it falls in the neighbouring face: (atlas rows, atlas columns,
    x map, y map), the maps reading the atlas's own interior pixels."""
    m = n + 2 * PAD
    c = 2 * (np.arange(-PAD, n + PAD) + 0.5) / n - 1
    ring = np.ones((m, m), dtype=bool)
    ring[PAD:-PAD, PAD:-PAD] = False
    rows, cols = np.nonzero(ring)
    a, b = c[cols], -c[rows]
    ys, xs, maps = [], [], []
    for k, face in enumerate(g.FACES):
        f, r, u = g.frame(face)
        d = f + a[:, None] * r + b[:, None] * u
        # The diagonal pixels of a corner block look exactly along the edge
        # between the two neighbours; there the value is the mean of both
        # faces' edge samples, which are half a pixel off in opposite senses.
        second = d.copy()
        axis = np.argmax(np.abs(d), axis=-1)
        tie = np.isclose(np.sort(np.abs(d), axis=-1)[:, 1], np.abs(d).max(axis=-1))
        second[np.arange(len(d)), axis] *= np.where(tie, 1 - 1e-9, 1.0)
        maps.append([_face_sample_coords(v, n) for v in (d, second)])
        ox, oy = _atlas_origin(k, n)
        ys.append(rows + oy)
        xs.append(cols + ox)
    # OpenCV wants maps under 32767 on a side: lay the list out in rows.
    coords = [rows_of(np.concatenate([m[s][c] for m in maps]).astype(np.float32))
              for s in (0, 1) for c in (0, 1)]
    return np.concatenate(ys), np.concatenate(xs), coords


def _face_sample_coords(d: np.ndarray, n: int):
    """Atlas coordinates of directions, clamped into their face's interior so
    that no filter tap reaches another face or the unfilled border."""
    index, fa, fb = g.face_of(d)
    px, py = g.face_pixel(fa, fb, n)
    sx, sy = _atlas_origin(index, n)
    return np.clip(px, 0, n - 1) + sx + PAD, np.clip(py, 0, n - 1) + sy + PAD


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
    """OpenCV's fast fixed-point form of a float map (1/32 pixel steps)."""
    if interpolation == "nearest":
        return mx, my
    return cv2.convertMaps(mx, my, cv2.CV_16SC2)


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
