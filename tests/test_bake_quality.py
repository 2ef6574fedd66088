"""The quality presets, measured on a real room (tests/quality_scenes.py):
shadows where the sun cannot reach, the sky through the window, and baked
faces that still match direct renders of the same views."""

import numpy as np
import pytest

from quality_scenes import EYE, SUNLIT_FLOOR, UNDER_TABLE, WINDOW, quality_room
from scene_models import FIDELITY_VIEWS, psnr
from tour import CubeMap
from tour import geometry as g
from tour.renderers.base import open_renderer

#: a shadowed floor point is at most this share of the sunlit floor's luminance
SHADOW_MARGIN = 0.6


def luminance(image) -> float:
    return float(np.mean(np.asarray(image, float) @ [0.2126, 0.7152, 0.0722]))


def spot(renderer, point, eye=EYE) -> float:
    """Mean luminance of a 1.5° view from ``eye`` centred on ``point``."""
    forward = np.subtract(point, eye)
    forward /= np.linalg.norm(forward)
    up = np.cross(np.cross(forward, (0, 0, 1)), forward)
    return luminance(renderer.view(eye, forward, up / np.linalg.norm(up), 1.5, (8, 8)))


@pytest.fixture(scope="module")
def good(tmp_path_factory):
    r = open_renderer(quality_room(tmp_path_factory.mktemp("room")), preset="good")
    yield r
    r.close()


def test_the_sun_casts_shadows_under_the_table(good):
    # the table stands in the sun's way (without shadow maps the floor under
    # it is as bright as the sunlit floor); corners are not darker at good:
    # its sky fills cast no shadows, and best's SSAO darkens them only a little
    sunlit = spot(good, (*SUNLIT_FLOOR, 0.0))
    under = spot(good, (*UNDER_TABLE, 0.0))
    print(f"floor luminance at good: sunlit {sunlit:.1f}, under the table {under:.1f}")
    assert under < SHADOW_MARGIN * sunlit


def test_the_window_shows_the_sky_not_a_flat_colour(good, tmp_path):
    forward = np.subtract(WINDOW, EYE)
    forward /= np.linalg.norm(forward)
    view = good.view(EYE, forward, (0, 0, 1), 20.0, (64, 64)).astype(float)
    top, bottom = view[:16].mean(axis=(0, 1)), view[-16:].mean(axis=(0, 1))
    assert top[2] > top[0] + 20          # blue sky above the horizon
    assert luminance(top) > luminance(bottom) + 20  # darker ground below it
    draft = open_renderer(quality_room(tmp_path), preset="draft")
    flat = draft.view(EYE, forward, (0, 0, 1), 20.0, (64, 64)).astype(float)
    assert np.ptp(flat[:16].mean(axis=(0, 1)) - flat[-16:].mean(axis=(0, 1))) < 3  # draft: flat


def test_good_faces_match_direct_renders(good):
    cube = CubeMap({f: good.face(EYE, f, 128) for f in g.FACES})
    for yaw, pitch, roll in FIDELITY_VIEWS:
        forward, _, up = g.view_basis(yaw, pitch, roll)
        direct = good.view(EYE, forward, up, 60.0, (96, 96))
        baked = cube.view(yaw=yaw, pitch=pitch, roll=roll, fov=60, size=(96, 96),
                          interpolation="bicubic")
        assert psnr(direct, baked) >= 35, (yaw, pitch, roll, psnr(direct, baked))


def test_an_environment_panorama_shows_through_the_window(tmp_path):
    from tour.images import write_image

    pano = np.zeros((32, 64, 3), np.float32)
    pano[:16] = (0.9, 0.05, 0.05)   # red above the horizon
    pano[16:] = (0.05, 0.6, 0.05)   # green below
    env = write_image(tmp_path / "env.hdr", pano)
    r = open_renderer(quality_room(tmp_path), preset="good", environment=env)
    forward = np.subtract(WINDOW, EYE)
    forward /= np.linalg.norm(forward)
    top = r.view(EYE, forward, (0, 0, 1), 20.0, (64, 64))[:16].reshape(-1, 3).mean(axis=0)
    assert top[0] > top[1] + 40 and top[0] > top[2] + 40
    r.close()


def test_bad_look_options_are_one_line_each(tmp_path):
    from cli_runs import one_line, tour_cli

    room = quality_room(tmp_path)
    missing = tour_cli("bake", room, "-o", str(tmp_path / "a"), "--grid", "2",
                       "--environment", str(tmp_path / "sky.hdr"))
    assert missing.returncode == 2 and "no such environment image" in one_line(missing)
    no_names = tour_cli("bake", room, "-o", str(tmp_path / "b"), "--grid", "2", "--open", "door*")
    assert no_names.returncode == 2 and "keeps no part names" in one_line(no_names)
    assert not (tmp_path / "a").exists() and not (tmp_path / "b").exists()
