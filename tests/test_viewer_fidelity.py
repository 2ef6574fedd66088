"""The VTK view matches the CPU reprojection of the same faces (the
reference), at face centres, along cube edges and into corners."""

import numpy as np
import pytest

from tour import geometry as g
from tour.viewer import Scene
from tour.viewer.camera import Look
from tour.viewer.skybox import Pyramid
from viewer_tours import four_node_tour, smooth_cube

W, H, N = 320, 240, 256
CORNER_PITCH = float(np.degrees(np.arctan(1 / np.sqrt(2))))


def views():
    rng = np.random.default_rng(7)
    out = [(rng.uniform(-180, 180), rng.uniform(-80, 80), rng.uniform(-30, 30),
            rng.uniform(60, 100)) for _ in range(8)]
    out += [(45 + 90 * k, 0.0, 0.0, 70.0) for k in range(4)]            # vertical edges
    out += [(0.0, 45.0, 10.0, 70.0), (90.0, -45.0, 0.0, 70.0)]          # top and bottom edges
    out += [(45 + 90 * k, s * CORNER_PITCH, 0.0, 80.0) for k in range(3) for s in (1, -1)]
    return out


@pytest.fixture(scope="module")
def scene():
    cube = smooth_cube(N, seed=3, tint=(128, 128, 128))
    s = Scene(four_node_tour(), size=(W, H), offscreen=True)
    s.plan.set_visible(False)
    s.hotspots.set_visible(False)
    s.show_node("c", Pyramid(cube))   # c has yaw_offset 0
    yield s, cube
    s.close()


def test_there_are_twenty_views_into_centres_edges_and_corners():
    assert len(views()) == 20


@pytest.mark.parametrize("yaw,pitch,roll,fov", views())
def test_vtk_view_matches_the_cpu_reference(scene, yaw, pitch, roll, fov):
    s, cube = scene
    s.set_look(Look(yaw, pitch, roll, fov))
    assert s.sky.drawn_size == N                       # level 0 of the pyramid is drawn
    got = s.capture().astype(np.float64)
    ref = cube.view(yaw=yaw, pitch=pitch, roll=roll, fov=fov, size=(W, H)).astype(np.float64)
    err = ((got - ref) ** 2).mean(-1)
    psnr = 10 * np.log10(255 ** 2 / err.mean())
    # The correct code reaches 63.6 dB or more on every view here; half a texel off
    # scores 56–60 dB, two texels 51.
    assert psnr >= 62, psnr
    # Pixels that look within one texel of a cube edge versus all the others.
    _, a, b = g.face_of(g.view_directions(W, H, yaw, pitch, roll, fov))
    edge = np.maximum(np.abs(a), np.abs(b)) > 1 - 2 / N
    if edge.sum() > 20:
        assert np.sqrt(err[edge].mean()) <= np.sqrt(err[~edge].mean()) + 0.25, \
            (np.sqrt(err[edge].mean()), np.sqrt(err[~edge].mean()))


def test_a_seam_shows_no_step_across_the_edge(scene):
    """Colour changes smoothly across the px/py edge (no clamped border)."""
    s, cube = scene
    s.set_look(Look(45.0, 0.0, 0.0, 20.0))
    row = s.capture()[H // 2].astype(float)
    steps = np.abs(np.diff(row, axis=0)).max(-1)
    assert steps[W // 2 - 3:W // 2 + 3].max() <= steps.max() * 1.01 + 1


def test_the_pyramid_level_drawn_follows_pixels_per_degree():
    p = Pyramid(smooth_cube(256))
    assert [n for n, _ in p.levels] == [256, 128, 64, 32]
    sizes = lambda fov, h: p.levels[p.level_for(fov, h)][0]  # noqa: E731
    assert sizes(90, 128) == 128        # needs 128 texels per face: exactly level 1
    assert sizes(90, 129) == 256
    assert sizes(90, 60) == 64
    assert sizes(20, 1000) == 256       # narrower than the source can give: level 0


def test_a_minified_view_matches_the_cpu_view_of_the_level_drawn(scene):
    s, cube = scene
    s.set_look(Look(30.0, 20.0, 0.0, 120.0))   # 240/tan(60°) = 139 texels: level 256
    s.window.SetSize(160, 90)                   # 90/tan(60°) = 52: level 64
    s.set_look(Look(30.0, 20.0, 0.0, 120.0))
    try:
        assert s.sky.drawn_size == 64
        got = s.capture().astype(float)
        ref = cube.resized(64).view(yaw=30, pitch=20, fov=120, size=(160, 90)).astype(float)
        # 58.2 dB here; half a texel off scores 51.6
        assert 10 * np.log10(255 ** 2 / ((got - ref) ** 2).mean()) >= 56
    finally:
        s.window.SetSize(W, H)
