"""The viewer at an object node, through its API on an offscreen window: a
drag of N pixels moves trunc(N / DRAG_PIXELS) frames (wrapping or stopping
as the node says), arrows step, zoom crops down to the native size without
resampling, Space spins, hotspots are drawn where their 3D points project in
every frame, and clicking one goes to its node."""

import math

import cv2
import numpy as np
import pytest

import tour
from object_tours import SPOTS, decode, frame_image, write_object_tour
from tour import orbit
from tour.viewer import Viewer
from tour.viewer.object_node import DRAG_PIXELS, SPIN_RATE, SPOT_COLOUR

SIZE = (160, 120)


@pytest.fixture(scope="module")
def object_tour(tmp_path_factory):
    return write_object_tour(tmp_path_factory.mktemp("obj"))


@pytest.fixture
def viewer(object_tour):
    v = Viewer(tour.load(object_tour), size=SIZE, offscreen=True, node="obj", transition="none")
    yield v
    v.close()


def shown(v) -> tuple[int, int]:
    return decode(v.screenshot())


def test_it_opens_at_the_initial_frame(viewer):
    assert viewer.state.node == "obj" and viewer.state.frame == (0, 1)
    assert shown(viewer) == (0, 1)
    # native size, no resampling: the window is the frame, pixel for pixel
    viewer.press("p")                        # (the plan inset is drawn over it)
    mask = spot_free(viewer)
    assert np.array_equal(viewer.screenshot()[mask], frame_image(0, 1, SIZE)[mask])


@pytest.mark.parametrize("dx", [0, 7, 8, 23, -8, -9, 12 * DRAG_PIXELS + 17])
def test_a_horizontal_drag_of_n_pixels_turns_trunc_n_over_the_drag_speed(viewer, dx):
    viewer.drag((20, 60), (20 + dx, 60))
    expected = (math.trunc(dx / DRAG_PIXELS) % 12, 1)
    assert viewer.state.frame == expected
    assert shown(viewer) == expected


@pytest.mark.parametrize("dy,row", [(DRAG_PIXELS, 0), (-DRAG_PIXELS, 2), (-5 * DRAG_PIXELS, 2),
                                    (DRAG_PIXELS - 1, 1)])
def test_a_vertical_drag_tilts_and_stops_at_the_grid(viewer, dy, row):
    # rows go from tilt 50 down by 25: dragging down shows it more from above (row 0)
    viewer.drag((80, 60), (80, 60 + dy))
    assert viewer.state.frame == (0, row)
    assert shown(viewer) == (0, row)


def test_small_moves_add_up_as_one_drag(viewer):
    for k in range(10):
        viewer.drag((10 + 3 * k, 50), (13 + 3 * k, 50))
    assert viewer.state.frame == (30 // DRAG_PIXELS, 1)


def test_without_wrap_the_columns_stop_at_the_ends(tmp_path):
    path = write_object_tour(tmp_path, wrap=False, frame=(1, 0))
    v = Viewer(tour.load(path), size=SIZE, offscreen=True, node="obj", transition="none")
    try:
        v.drag((100, 60), (100 - 5 * DRAG_PIXELS, 60))
        assert v.state.frame == (0, 0)
        v.drag((0, 60), (40 * DRAG_PIXELS, 60))
        assert v.state.frame == (11, 0) and shown(v) == (11, 0)
    finally:
        v.close()


def test_arrows_step_one_frame(viewer):
    viewer.press("Right")
    assert viewer.state.frame == (1, 1)
    viewer.press("Left")
    viewer.press("Left")
    assert viewer.state.frame == (11, 1)
    viewer.press("Up")                       # the tilt grows: row 0 (50°)
    assert viewer.state.frame == (11, 0)
    viewer.press("Down")
    viewer.press("Down")
    assert viewer.state.frame == (11, 2) and shown(viewer) == (11, 2)
    viewer.press("r")
    assert viewer.state.frame == (0, 1)


def test_space_spins_at_the_spin_rate(viewer):
    viewer.press("space")
    objects = viewer.scene.objects
    start = objects._spin_from
    objects.advance(start + 0.5)
    assert viewer.state.frame == (int(0.5 * SPIN_RATE) % 12, 1)
    viewer.press("space")
    objects.advance(start + 5.0)
    assert viewer.state.frame == (int(0.5 * SPIN_RATE) % 12, 1)


def test_zoom_crops_down_to_the_native_size(tmp_path):
    big = (320, 240)
    path = write_object_tour(tmp_path, size=big)
    v = Viewer(tour.load(path), size=SIZE, offscreen=True, node="obj", transition="none")
    v.press("p")                             # no plan inset over the picture
    try:
        frame = frame_image(0, 1, big)
        fitted = cv2.resize(frame, SIZE, interpolation=cv2.INTER_AREA)
        # hotspots are drawn into the picture: compare where none is
        mask = spot_free(v)
        assert np.abs(v.screenshot().astype(int) - fitted)[mask].max() <= 1
        for _ in range(8):
            v.scroll(1)
        native = frame[60:180, 80:240]       # the middle, pixel for pixel
        mask = spot_free(v)
        assert np.array_equal(v.screenshot()[mask], native[mask])
        v.press("minus")
        assert not np.array_equal(v.screenshot()[mask], native[mask])
    finally:
        v.close()


def spot_free(v) -> np.ndarray:
    """Pixels away from every drawn hotspot and its label."""
    mask = np.ones((v.size[1], v.size[0]), bool)
    for _, x, y in v.scene.objects.spots(v.size):
        mask[max(0, int(y) - 14):int(y) + 14, max(0, int(x) - 14):] = False
    return mask


def spot_centre(image, near):
    """Centre of the hotspot disc (SPOT_COLOUR) drawn nearest ``near``."""
    r, g, b = (image[..., i].astype(int) for i in range(3))
    hit = (np.abs(r - SPOT_COLOUR[0]) < 40) & (g < 60) & (np.abs(b - SPOT_COLOUR[2]) < 40)
    ys, xs = np.nonzero(hit)
    keep = np.hypot(xs - near[0], ys - near[1]) < 14
    assert keep.sum() > 20, f"no hotspot drawn near {near}"
    return xs[keep].mean(), ys[keep].mean()


@pytest.mark.parametrize("window", [SIZE, (200, 150)])
def test_hotspots_are_drawn_where_their_points_project_in_every_frame(object_tour, window):
    t = tour.load(object_tour)
    grid = t.nodes["obj"].object
    v = Viewer(t, size=window, offscreen=True, node="obj", transition="none")
    v.press("p")                             # no plan inset over the spots
    # the frame at its native size, centred: frame pixel + the margin
    left, top = (window[0] - SIZE[0]) // 2, (window[1] - SIZE[1]) // 2
    worst, seen = 0.0, 0
    try:
        for row in range(grid.rows):
            for column in range(grid.columns):
                v.show_frame(column, row)
                image = v.screenshot()
                where = {k: orbit.project(grid, column, row, SIZE, p) for k, p in SPOTS.items()}
                for target, (x, y) in where.items():
                    x, y = x + left, y + top
                    if not (14 <= x < window[0] - 14 and 14 <= y < window[1] - 14):
                        continue
                    if any(math.hypot(x - left - a, y - top - b) < 2 * 11 + 2 and k != target
                           for k, (a, b) in where.items()):
                        continue             # another spot overlaps this one
                    cx, cy = spot_centre(image, (x, y))
                    worst = max(worst, math.hypot(cx - x, cy - y))
                    assert v.hotspot_pixel(target) == pytest.approx((x, y), abs=1e-6)
                    seen += 1
    finally:
        v.close()
    assert seen >= grid.rows * grid.columns
    assert worst <= 2.0, worst


def test_clicking_a_hotspot_goes_to_its_node_and_back(viewer):
    viewer.press("Right")
    x, y = viewer.hotspot_pixel("b")
    viewer.click(x + 3, y - 2)
    assert viewer.state.node == "b" and viewer.state.frame is None
    viewer.settle()
    viewer.press("BackSpace")
    assert viewer.state.node == "obj"
    assert shown(viewer) == viewer.state.frame == (0, 1)   # the node's initial frame again


def test_a_click_off_the_hotspots_stays(viewer):
    viewer.click(5, 115)
    assert viewer.state.node == "obj"


def test_the_plan_inset_shows_the_camera_around_the_object(viewer):
    cone = viewer.scene.plan._cone
    def apex():
        pts = cone.GetMapper().GetInput().GetPoints()
        return np.array(pts.GetPoint(0)[:2])
    assert cone.GetVisibility()
    a = apex()
    viewer.show_frame(6, 1)                  # half a turn: the camera across the object
    b = apex()
    centre = np.array(viewer.tour.nodes["obj"].object.center[:2])
    assert np.dot(a - centre, b - centre) < 0
    # the camera of frame 6 stands north of the object (pan 180 looks south)
    assert b[1] > centre[1]
    # and the cone opens toward the object
    pts = cone.GetMapper().GetInput().GetPoints()
    rim = np.array([pts.GetPoint(i)[:2] for i in range(1, pts.GetNumberOfPoints())]).mean(0)
    toward, seen = centre - b, rim - b
    assert np.dot(toward, seen) / np.linalg.norm(toward) / np.linalg.norm(seen) > 0.99


def test_snapshot_of_a_frame_is_the_viewer_s_picture(object_tour, viewer):
    image = tour.snapshot(object_tour, node="obj", frame=(5, 2), size=SIZE, overlays=True)
    viewer.show_frame(5, 2)
    assert np.array_equal(image, viewer.screenshot())
    assert decode(image) == (5, 2)


def test_a_movie_at_an_object_node_is_a_turntable(object_tour):
    from tour.export.movie import movie_frames

    frames = list(movie_frames(object_tour, node="obj", seconds=1, fps=12, size=SIZE))
    assert [decode(f) for f in frames] == [(c, 1) for c in range(12)]


def test_the_s_key_names_the_frame(viewer, tmp_path):
    viewer.snapshots = tmp_path
    viewer.press("Right")
    viewer.press("s")
    assert [p.name for p in tmp_path.iterdir()] == ["obj_frame01_1.png"]


def test_spot_labels_are_drawn_in_any_language():
    # the FZK-Haus's rooms are German: "Küche" has the advance of "Kuche" and its dots
    from tour.viewer.object_node import label_ink

    a, b = label_ink("Küche"), label_ink("Kuche")
    assert a.shape == b.shape and a.max() == 255
    assert (a != b).any() and (a[: a.shape[0] // 3] > b[: b.shape[0] // 3]).any()
