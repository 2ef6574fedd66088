"""Photograph-like test cubes: a procedural scene (sky, sun, clouds, a tiled
floor, posts, fine detail, sensor noise) evaluated along each pixel's own
direction, so the cube is exact and no seam is an artefact of resampling."""

import numpy as np

from tour import CubeMap
from tour import geometry as g


def scene_colour(d: np.ndarray, seed: int = 0) -> np.ndarray:
    """RGB in 0..1 seen along directions d (..., 3)."""
    d = d / np.linalg.norm(d, axis=-1, keepdims=True)
    x, y, z = d[..., 0], d[..., 1], d[..., 2]
    yaw = np.degrees(np.arctan2(x, y))
    pitch = np.degrees(np.arcsin(np.clip(z, -1, 1)))
    rgb = np.zeros(d.shape[:-1] + (3,))
    # sky: a gradient, soft clouds, a sun toward the north-east
    sky = np.clip(z, 0, 1)[..., None]
    rgb += (np.array([0.75, 0.85, 0.95]) * (1 - sky) + np.array([0.2, 0.4, 0.85]) * sky)
    clouds = (0.5 + 0.5 * np.sin(5 * x + 3 * np.sin(4 * y)) * np.cos(3 * y - 2 * z + 1.3)
              + 0.3 * np.sin(11 * x - 7 * y + 5 * z) * np.sin(9 * y + 13 * z + 0.7))
    rgb += 0.25 * (clouds * (z > 0))[..., None]
    sun = np.exp(-np.sum((d - g.direction(40, 35)) ** 2, axis=-1) / 0.01)
    rgb += sun[..., None] * np.array([1.0, 0.9, 0.5])
    # floor: tiles 1 m wide seen from 1.6 m up, fading toward the horizon
    below = z < -0.02
    t = 1.6 / np.where(below, -z, 1)
    fx, fy = x * t + 0.5, y * t + 0.35  # the eye is not over a tile corner
    ix, iy = np.floor(fx), np.floor(fy / 0.7)
    tiles = (ix + iy) % 2 + 0.6 * (np.sin(ix * 12.9898 + iy * 78.233) * 43758.5 % 1)
    grain = 0.5 + 0.5 * np.sin(7 * fx + 2 * np.sin(3 * fy))
    floor = (np.array([0.45, 0.3, 0.2]) + 0.25 * tiles[..., None]
             + 0.1 * grain[..., None] * np.array([1, 0.8, 0.6]))
    haze = np.exp(-np.hypot(fx, fy) / 12)[..., None]
    floor = floor * haze + np.array([0.7, 0.75, 0.8]) * (1 - haze)
    rgb = np.where(below[..., None], floor, rgb)
    # posts at a few yaws, sharp-edged, of different colours and heights
    for k, (at, width, top, colour) in enumerate([
            (20, 6, 30, (0.8, 0.1, 0.1)), (75, 3, 60, (0.1, 0.6, 0.2)),
            (160, 10, 15, (0.9, 0.8, 0.1)), (-130, 4, 45, (0.3, 0.2, 0.7)),
            (-60, 8, 70, (0.1, 0.5, 0.6))]):
        dyaw = (yaw - at + 180) % 360 - 180
        post = (np.abs(dyaw) < width / 2) & (pitch < top) & (pitch > -25)
        shade = 0.75 + 0.25 * np.cos(np.radians(dyaw) * 90 / width)
        rgb = np.where(post[..., None], np.array(colour) * shade[..., None], rgb)
    # fine, text-like detail in a band above the horizon
    band = (pitch > 4) & (pitch < 9)
    ticks = (np.sin(np.radians(yaw) * 90) > 0.3) & (np.sin(np.radians(pitch) * 700) > 0)
    rgb = np.where((band & ticks)[..., None], 0.1, rgb)
    # a big blob toward the zenith and one at the nadir so top and bottom are not plain
    for centre, colour in ((g.direction(-100, 75), (0.9, 0.3, 0.6)),
                           (g.direction(130, -80), (0.2, 0.8, 0.4))):
        blob = np.exp(-np.sum((d - centre) ** 2, axis=-1) / 0.05)
        rgb = rgb * (1 - blob[..., None]) + np.array(colour) * blob[..., None]
    rng = np.random.default_rng(seed)
    rgb += rng.normal(0, 0.01, rgb.shape)
    return np.clip(rgb, 0, 1)


def photo_cube(n: int, seed: int = 0) -> CubeMap:
    """The scene as an 8-bit cube of n×n faces, in canonical orientation."""
    return CubeMap({f: (scene_colour(g.face_directions(f, n), seed) * 255 + 0.5).astype(np.uint8)
                    for f in g.FACES})


def photo_equirect(width: int, seed: int = 0) -> np.ndarray:
    """The same scene as an 8-bit equirectangular panorama."""
    return (scene_colour(g.equirect_directions(width), seed) * 255 + 0.5).astype(np.uint8)
