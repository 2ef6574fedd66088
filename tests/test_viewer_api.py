"""The viewer through its public API, offscreen: every key and mouse action
changes the state as documented."""

import numpy as np
import pytest

from tour.viewer import Viewer
from viewer_tours import cubes, four_node_tour, loader, which_node

W, H = 320, 180


@pytest.fixture(scope="module")
def node_cubes():
    return cubes(64)


@pytest.fixture
def viewer(node_cubes, tmp_path):
    v = Viewer(four_node_tour(two_floors=True), size=(W, H), offscreen=True, transition="none",
               loader=loader(node_cubes, broken={"d"}), snapshots=tmp_path)
    yield v
    v.close()


def test_starts_at_the_start_node_with_its_initial_view(viewer):
    s = viewer.state
    assert (s.node, s.yaw, s.pitch, s.roll, s.fov, s.floor) == ("a", 90.0, 0.0, 0.0, 90.0, "ground")
    assert which_node(viewer.screenshot()) == "a"
    assert viewer.screenshot().shape == (H, W, 3)


def test_arrow_keys_turn_by_the_step_and_shift_by_one_degree(viewer):
    viewer.press("Right")
    assert viewer.state.yaw == 95.0
    viewer.press("Left", shift=True)
    assert viewer.state.yaw == 94.0
    viewer.press("Up")
    viewer.press("Up", shift=True)
    assert viewer.state.pitch == 6.0
    viewer.press("Down")
    assert viewer.state.pitch == 1.0


def test_pitch_clamps_and_yaw_wraps(viewer):
    for _ in range(40):
        viewer.press("Up")
    assert viewer.state.pitch == 90.0
    viewer.look(yaw=178.0)
    viewer.press("Right")
    assert viewer.state.yaw == pytest.approx(-177.0)


def test_aperture_keys_and_wheel_stay_within_limits(viewer):
    viewer.press("less")            # the report's viewer: < decreases the aperture
    assert viewer.state.fov == pytest.approx(90 / 1.1)
    viewer.press("greater")
    viewer.press("minus")           # zoom out
    assert viewer.state.fov == pytest.approx(90 * 1.1)
    viewer.press("plus")            # zoom in
    assert viewer.state.fov == pytest.approx(90.0)
    viewer.scroll(1)
    assert viewer.state.fov == pytest.approx(90 / 1.1)
    viewer.scroll(-100)
    assert viewer.state.fov == 120.0
    viewer.scroll(100)
    assert viewer.state.fov == 10.0


def test_r_resets_to_the_initial_view(viewer):
    viewer.look(yaw=10, pitch=20, roll=30, fov=40)
    viewer.press("r")
    s = viewer.state
    assert (s.yaw, s.pitch, s.roll, s.fov) == (90.0, 0.0, 0.0, 90.0)


def test_v_takes_a_typed_vector_or_yaw_and_pitch(viewer):
    viewer.press("v")
    assert viewer.state.prompt == ""
    for k in ["1", "space", "0", "space", "1"]:
        viewer.press(k)
    assert viewer.state.prompt == "1 0 1"
    viewer.press("Return")
    assert viewer.state.prompt is None
    assert (viewer.state.yaw, viewer.state.pitch) == pytest.approx((90.0, 45.0))
    viewer.press("v")
    for k in ["minus", "3", "0", "space", "minus", "1", "0", "period", "5"]:
        viewer.press(k)
    viewer.press("Return")
    assert (viewer.state.yaw, viewer.state.pitch) == pytest.approx((-30.0, -10.5))
    viewer.press("v")
    viewer.press("x")
    viewer.press("Return")
    assert "not a view" in viewer.message
    viewer.press("v")
    viewer.press("Escape")
    assert viewer.state.prompt is None and not viewer.state.closed


def test_left_drag_grabs_the_picture(viewer):
    from tour import geometry as g
    from tour.viewer.camera import Look, pixel_direction

    cx, cy = W / 2 - 0.5, H / 2 - 0.5          # the pixel coordinate of the view centre
    viewer.look(yaw=0, pitch=0)
    viewer.drag((cx, cy), (cx + 40, cy))       # picture moves right: look left
    assert viewer.state.yaw < 0 and viewer.state.pitch == pytest.approx(0, abs=1e-9)
    viewer.look(yaw=0, pitch=0)
    viewer.drag((cx, cy), (cx, cy + 30))       # picture moves down: look up
    assert viewer.state.pitch > 0 and viewer.state.yaw == pytest.approx(0, abs=1e-9)
    # The grabbed point stays under the cursor.
    viewer.look(yaw=20, pitch=10)
    before = pixel_direction(Look(20, 10), W, H, 100, 60)
    viewer.drag((100, 60), (160, 80))
    s = viewer.state
    after = pixel_direction(Look(s.yaw, s.pitch), W, H, 160, 80)
    assert g.yaw_pitch(after) == pytest.approx(g.yaw_pitch(before), abs=0.5)


def test_middle_drag_rolls(viewer):
    viewer.drag((100, 100), (130, 100), button="middle")
    assert viewer.state.roll == pytest.approx(30 * 90 / H)


def test_the_camera_never_drifts(viewer):
    from tour import geometry as g

    for _ in range(72):
        viewer.press("Right")
    assert viewer.state.yaw == pytest.approx(90.0)
    for _ in range(300):
        viewer.drag((100, 90), (103, 91))
        viewer.drag((10, 10), (12, 9), button="middle")
        viewer.press("Up")
    # The camera is rebuilt from the state, at the origin, every time.
    s = viewer.state
    cam = viewer.scene.sky_renderer.GetActiveCamera()
    f, _, u = g.view_basis(s.yaw, s.pitch, s.roll)
    assert cam.GetPosition() == (0.0, 0.0, 0.0)
    assert np.allclose(cam.GetFocalPoint(), f) and np.allclose(cam.GetViewUp(), u)
    assert cam.GetViewAngle() == pytest.approx(s.fov)


def test_toggles(viewer):
    viewer.press("c")
    assert viewer.state.construction and viewer.scene.edges.GetVisibility()
    viewer.press("p")
    assert not viewer.state.plan and not viewer.scene.plan.renderer.GetDraw()
    viewer.press("h")
    assert viewer.state.help
    viewer.press("question")
    assert not viewer.state.help
    viewer.press("F")
    assert viewer.state.fps
    viewer.press("f", shift=True)
    assert not viewer.state.fps
    viewer.press("f")
    assert viewer.state.fullscreen


def test_construction_lines_are_drawn(viewer):
    viewer.goto("c")                       # blue, so red lines stand out
    viewer.look(yaw=45, pitch=0, fov=60)   # the px/py edge at the centre column
    plain = viewer.screenshot()
    viewer.press("c")
    lined = viewer.screenshot()
    changed = np.abs(lined.astype(int) - plain).max(-1) > 40
    assert changed[:, W // 2 - 2:W // 2 + 2].any(axis=1).mean() > 0.9
    assert changed.mean() < 0.05


def test_help_overlay_is_drawn_in_the_hud(viewer):
    plain = viewer.screenshot(chrome=True)
    bare = viewer.screenshot()
    viewer.press("h")
    assert np.abs(viewer.screenshot(chrome=True).astype(int) - plain).mean() > 5
    assert np.array_equal(viewer.screenshot(), bare)  # the HUD is left out of screenshot()


def test_the_help_keeps_clear_of_the_plan_inset_in_a_1280_by_720_window(node_cubes):
    v = Viewer(four_node_tour(two_floors=True), size=(1280, 720), offscreen=True,
               transition="none", loader=loader(node_cubes))
    try:
        v.press("h")
        plain = v.screenshot(chrome=True)
        b = [0.0] * 4
        v.scene.hud.help.GetBoundingBox(v.scene.hud.renderer, b)
        x, _ = v.scene.hud.help.GetPositionCoordinate().GetComputedDisplayValue(v.scene.hud.renderer)
        (px0, _, _, _), = v.scene.plan.keepouts()
        assert plain.shape == (720, 1280, 3) and x + b[1] < px0, (x + b[1], px0)
    finally:
        v.close()


def test_number_keys_follow_links_and_backspace_goes_back(viewer):
    viewer.look(yaw=33, pitch=-12, fov=70)
    viewer.press("1")
    s = viewer.state
    assert s.node == "b" and (s.yaw, s.pitch, s.fov) == (33.0, -12.0, 70.0)
    assert which_node(viewer.screenshot()) == "b"
    viewer.press("1")          # b's first link is c
    assert viewer.state.node == "c"
    viewer.press("BackSpace")
    assert viewer.state.node == "b"
    viewer.press("BackSpace")
    assert viewer.state.node == "a"
    viewer.press("9")
    assert viewer.state.node == "a" and "1 links" in viewer.message


def test_a_jump_keeps_the_world_yaw_across_a_yaw_offset(viewer, node_cubes):
    viewer.goto("b")            # b's faces are turned by yaw_offset 90
    viewer.look(yaw=90, pitch=0, fov=60)
    expected = node_cubes["b"].view(yaw=0, pitch=0, fov=60, size=(W, H))
    viewer.press("p")
    got = viewer.screenshot().astype(float)
    viewer.scene.hotspots.set_visible(False)
    got = viewer.screenshot().astype(float)
    assert 10 * np.log10(255 ** 2 / ((got - expected) ** 2).mean()) > 40


def test_a_broken_node_refuses_the_jump_with_a_message(viewer):
    viewer.goto("c")
    viewer.press("1")          # c -> d, whose faces cannot be read
    assert viewer.state.node == "c"
    assert "cannot go to Study" in viewer.message and "px.jpg" in viewer.message
    assert not viewer.goto("nowhere") and "no node" in viewer.message


def test_page_keys_change_the_floor_shown(viewer):
    viewer.press("Prior")
    assert viewer.state.floor == "upper" and viewer.state.node == "a"
    viewer.press("Prior")
    assert viewer.state.floor == "upper"
    viewer.press("Next")
    assert viewer.state.floor == "ground"


def test_s_saves_the_view_named_by_its_state(viewer, tmp_path):
    from PIL import Image

    viewer.look(yaw=30, pitch=-5, fov=90)
    viewer.press("s")
    path = tmp_path / "a_yaw+030.0_pitch-05.0_fov090.0.png"
    assert path.exists() and "saved" in viewer.message
    assert np.array_equal(np.asarray(Image.open(path)), viewer.screenshot())
    assert [p.name for p in tmp_path.iterdir()] == [path.name]   # no temporary left


def test_q_and_escape_quit(viewer):
    viewer.press("q")
    assert viewer.state.closed


def test_escape_closes_the_menu_before_quitting(viewer):
    viewer.click(50, 50, button="right")
    assert viewer.state.menu
    viewer.press("Escape")
    assert not viewer.state.menu and not viewer.state.closed
    viewer.press("Escape")
    assert viewer.state.closed


def test_a_snapshot_into_an_unwritable_place_is_a_message(viewer, tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    viewer.snapshots = blocker / "shots"
    viewer.press("s")
    assert "snapshot not saved" in viewer.message and not viewer.state.closed


def test_fps_readout_shows_a_rate(viewer):
    viewer.press("F")
    for _ in range(3):
        viewer.render()
    assert "fps" in viewer.scene.hud.fps.GetInput()
    assert float(viewer.scene.hud.fps.GetInput().split()[0]) > 0


def test_fade_transition_blends_the_two_nodes_within_300_ms(node_cubes):
    import time

    v = Viewer(four_node_tour(), size=(W, H), offscreen=True, transition="fade",
               loader=loader(node_cubes))
    try:
        v.scene.plan.set_visible(False)
        v.scene.hotspots.set_visible(False)
        a, b = (np.array(v) for v in ([220, 60, 60], [60, 200, 60]))
        v.goto("b")
        assert v.scene.fade.seconds <= 0.3 and v.scene.fade.active
        v.scene.fade._t0 = time.perf_counter() - 0.15     # half way, whatever the load
        mean = v.screenshot().reshape(-1, 3).mean(0)
        assert np.linalg.norm(mean - a) > 30 and np.linalg.norm(mean - b) > 30   # a blend
        v.scene.fade._t0 = time.perf_counter() - 0.301    # 300 ms on: done
        v.render()
        assert not v.scene.fade.active
        assert np.linalg.norm(v.screenshot().reshape(-1, 3).mean(0) - b) < 40
    finally:
        v.close()


def test_hdr_faces_are_shown_tone_mapped(node_cubes):
    from tour import CubeMap

    hdr = CubeMap({f: np.full((32, 32, 3), 0.25, np.float32) for f in node_cubes["a"].faces})
    v = Viewer(four_node_tour(), size=(W, H), offscreen=True, transition="none",
               loader=lambda nid: hdr)
    v.scene.plan.set_visible(False)
    v.scene.hotspots.set_visible(False)
    value = v.screenshot()[H // 2, W // 2]
    v.close()
    from tour.images import tone_map

    expected = tone_map(np.full((1, 1, 3), 0.25, np.float32))[0, 0].astype(int)
    assert np.all(np.abs(value.astype(int) - expected) <= 1)
