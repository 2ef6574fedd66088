"""Object nodes on the exported web page, opened from file:// in Debian's
headless Chromium: the image-swapping viewer shows the frame the drag
speed says (wrap included), hotspots stand where each frame sees their 3D
points, a click goes into the tour, and nothing is fetched from outside."""

import math

import pytest

from object_tours import SPOTS, decode, write_object_tour
from tour import orbit
from tour.tourfile import load
from tour.viewer.object_node import DRAG_PIXELS
from tour.web import web
from web_pages import TourPage, chromium

pytestmark = pytest.mark.slow

FRAME = (160, 120)


@pytest.fixture(scope="module")
def page(tmp_path_factory):
    folder = tmp_path_factory.mktemp("objweb")
    path = write_object_tour(folder / "tour")
    web(path, folder / "site", progress=False)
    with chromium() as browser:
        # the window is twice the frame: the frame is shown at its native size, centred
        p = TourPage(browser, (folder / "site").as_uri() + "/", size=(320, 240))
        p.open("node=obj")
        yield p, load(path)
        p.close()


def frame_of(p) -> tuple[int, int]:
    return tuple(p.page.evaluate("tourObject.frame()"))


def drag(p, dx, dy=0, steps=5):
    m = p.page.mouse
    m.move(60, 120)
    m.down()
    for k in range(1, steps + 1):
        m.move(60 + dx * k / steps, 120 + dy * k / steps)
    m.up()
    p.frame()


def test_it_opens_at_the_initial_frame_from_disk(page):
    p, _ = page
    assert frame_of(p) == (0, 1)
    shot = p.pixels("#object img")
    assert decode(shot) == (0, 1) and shot.shape[:2] == (FRAME[1], FRAME[0])
    assert p.errors == [] and p.outside() == []


@pytest.mark.parametrize("dx", [5, 2 * DRAG_PIXELS + 3, -DRAG_PIXELS, 12 * DRAG_PIXELS + 9])
def test_a_drag_turns_as_the_drag_speed_says(page, dx):
    p, _ = page
    p.page.evaluate("tourObject.go(0, 1)")
    drag(p, dx)
    expected = (math.trunc(dx / DRAG_PIXELS) % 12, 1)
    assert frame_of(p) == expected
    assert decode(p.pixels("#object img")) == expected


def test_hotspots_stand_on_their_projected_points(page):
    p, t = page
    grid = t.nodes["obj"].object
    left, top = (320 - FRAME[0]) / 2, (240 - FRAME[1]) / 2
    for column, row in [(0, 0), (4, 1), (9, 2)]:
        p.page.evaluate(f"tourObject.go({column}, {row})")
        for target, point in SPOTS.items():
            x, y = orbit.project(grid, column, row, FRAME, point)
            seen = p.page.evaluate(f"tourObject.spot({target!r})")
            if not (0 <= x < FRAME[0] and 0 <= y < FRAME[1]):
                assert seen is None
                continue
            # CSS pixels: a pixel's centre is at +0.5
            assert math.hypot(seen[0] - (left + x + 0.5), seen[1] - (top + y + 0.5)) <= 2


def test_a_hotspot_click_goes_into_the_tour(page):
    p, _ = page
    p.page.evaluate("tourObject.go(0, 1)")
    x, y = p.page.evaluate("tourObject.spot('b')")
    p.page.mouse.click(x, y)
    p.wait_node("b")
    assert p.page.evaluate("document.getElementById('object').hidden")
    assert p.errors == []
