"""The quality presets, measured on a real room (tests/quality_scenes.py):
shadows where the sun cannot reach, ambient occlusion in a corner, the sky
through the window, and baked faces that still match direct renders of the
same views; and the radiance renderer's opened doors."""

from pathlib import Path

import numpy as np
import pytest

from quality_scenes import (CORNER_BAND, EYE, OPEN_FLOOR, SUNLIT_FLOOR, UNDER_TABLE, WINDOW,
                            quality_room, quality_room_pov)
from scene_models import FIDELITY_VIEWS, psnr
from tour import CubeMap
from tour import geometry as g
from tour.renderers.base import open_renderer

#: a shadowed floor point is at most this share of the sunlit floor's luminance
SHADOW_MARGIN = 0.6
#: the floor in a room's corner is at most this share of the open floor's
#: luminance (at least 10 % darker) where a preset claims ambient occlusion
AO_MARGIN = 0.9
#: (renderer, preset) that give ambient occlusion: POV-Ray's radiosity and
#: Radiance's ambient bounces at good, VTK's SSAO at best (good has none)
AO_PRESETS = [("vtk", "best"), ("radiance", "good"), ("povray", "good")]


def luminance(image) -> float:
    return float(np.mean(np.asarray(image, float) @ [0.2126, 0.7152, 0.0722]))


def spot(renderer, point, eye=EYE) -> float:
    """Mean luminance of a 1.5° view from ``eye`` centred on ``point``."""
    forward = np.subtract(point, eye)
    forward /= np.linalg.norm(forward)
    up = np.cross(np.cross(forward, (0, 0, 1)), forward)
    return luminance(renderer.view(eye, forward, up / np.linalg.norm(up), 1.5, (8, 8)))


def floor_luminance(renderer, centre, half: float, eye=EYE, n: int = 48) -> float:
    """Mean luminance of the floor square ``centre`` ± ``half`` (x, y, metres)
    as ``renderer`` draws it from ``eye``: only the pixels whose rays reach
    the floor inside the square (walls and the sky around it are left out;
    the room is a box, so nothing else stands between the eye and those
    points of these squares)."""
    target = np.array((*centre, 0.0))
    forward = target - eye
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, (0, 0, 1))
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    fov = 2 * np.degrees(np.arctan(1.6 * half / np.linalg.norm(target - eye)))
    image = np.asarray(renderer.view(eye, forward, up, fov, (n, n)), float)
    s = (2 * (np.arange(n) + 0.5) / n - 1) * np.tan(np.radians(fov) / 2)
    rays = forward + s[None, :, None] * right - s[:, None, None] * up
    points = np.asarray(eye) + (-eye[2] / rays[..., 2])[..., None] * rays
    inside = np.all(np.abs(points[..., :2] - centre) <= half, axis=-1)
    return luminance(image[inside])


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


@pytest.mark.parametrize("name,preset", AO_PRESETS)
def test_corners_are_darker_than_the_open_floor(name, preset, tmp_path):
    # ambient occlusion: the floor in the corner band (within 0.3 m of two
    # walls, away from the sun) takes less light than the open floor. Without
    # it (vtk ssao=0, radiance -ab 0, POV-Ray without radiosity) the corner
    # is as bright as the open floor or brighter, or the room is black
    scene = (quality_room_pov if name == "povray" else quality_room)(tmp_path)
    r = open_renderer(scene, name, preset=preset, shared=tmp_path)
    try:
        corner, half = CORNER_BAND
        in_corner, open_floor = floor_luminance(r, corner, half), floor_luminance(r, OPEN_FLOOR, half)
    finally:
        r.close()
    print(f"{name} {preset}: corner band {in_corner:.3g}, open floor {open_floor:.3g} "
          f"({in_corner / max(open_floor, 1e-12):.2f})")
    assert open_floor > 0 and in_corner <= AO_MARGIN * open_floor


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
    tour = tmp_path / "one.yaml"
    tour.write_text("name: one\nnodes:\n- id: a\n  position: [3.0, 2.2, 1.6]\n")
    missing = tour_cli("bake", room, "-o", str(tmp_path / "a"), "--grid", "2",
                       "--environment", str(tmp_path / "sky.hdr"))
    assert missing.returncode == 2 and "no such environment image" in one_line(missing)
    no_names = tour_cli("bake", room, "-o", str(tmp_path / "b"), "--grid", "2", "--open", "door*")
    assert no_names.returncode == 2 and "keeps no part names" in one_line(no_names)
    rad_obj = tour_cli("bake", room, "-o", str(tmp_path / "c"), "--tour", str(tour),
                       "--renderer", "radiance", "--open", "door*")
    assert rad_obj.returncode == 2 and "keeps no part names" in one_line(rad_obj)
    pov = tour_cli("bake", quality_room_pov(tmp_path), "-o", str(tmp_path / "d"), "--grid", "2",
                   "--open", "door*")
    assert pov.returncode == 2 and "--open leaves parts out of models" in one_line(pov)
    assert not any((tmp_path / d).exists() for d in "abcd")


@pytest.mark.slow
def test_radiance_opens_the_doors_of_an_ifc(tmp_path):
    # the FZK-Haus through a door leaf: with --open the ray through the
    # door's middle goes on into the next room; without, it stops at the leaf
    from tour.renderers.model_parts import part_boxes
    from tour.renderers.vtk_scene import _turned, up_matrix

    house = "/usr/share/assimp/models/IFC/AC14-FZK-Haus.ifc"
    name, box = part_boxes(house, "IfcDoor*")[0]
    lo, hi = _turned(box, up_matrix("y"))
    middle = (lo + hi) / 2
    thin = int(np.argmin((hi - lo)[:2]))  # the leaf's normal, horizontal
    eye = middle.copy()
    eye[thin] -= 1.0
    forward = np.zeros(3)
    forward[thin] = 1.0
    up = (0.0, 0.0, 1.0)
    seen = {}
    for opened in ([], ["open=IfcDoor*"]):
        r = open_renderer(house, "radiance", up="y", options=opened)
        try:
            depth = r.view_depth(eye, forward, up, 10.0, (8, 8))
        finally:
            r.close()
        seen[bool(opened)] = float(np.median(depth))
    print(f"{name}: {seen[False]:.2f} m to the closed leaf, {seen[True]:.2f} m with it open")
    assert abs(seen[False] - 1.0) < 0.15
    assert seen[True] > 1.5


def test_povray_keeps_its_radiosity_samples_for_later_views(tmp_path):
    # POV-Ray 3.7 ignores save_file in a scene: the cache is named on the
    # command line, and each view adds its samples to the worker's file
    r = open_renderer(quality_room_pov(tmp_path), "povray", preset="good")
    try:
        cache = r.work / "radiosity.rca"
        r.face(EYE, "px", 32)
        first = cache.stat().st_size
        r.face(EYE, "nx", 32)
        assert first > 0 and cache.stat().st_size > first
    finally:
        r.close()


def test_later_vtk_settings_leave_the_demos_keys_alone(tmp_path):
    # the demo was baked at good before shadow_exponent existed: its faces'
    # settings (hence their keys) must not change; best's do, as its pixels did
    from tour.bake import Look, scene_settings

    room = Path(quality_room(tmp_path))
    good, best = (scene_settings(room, "vtk", "z", [], 64, Look(p)) for p in ("good", "best"))
    assert "preset_defaults" not in good
    assert best["preset_defaults"] == {"shadow_exponent": 60.0}
    assert "shadow_exponent" not in good["defaults"]["defaults"]
