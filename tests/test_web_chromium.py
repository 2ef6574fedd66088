"""The exported demo house in Debian's headless Chromium, from file:// and over
`tour serve`: clean loading, pixels as `tour snapshot`, hotspot and plan
clicks, the view cone and the floors (issue 10's "done when")."""

import math

import numpy as np
import pytest

from scene_models import psnr
from tour import snapshot
from tour.tourfile import load
from tour.viewer.hotspots import bearing
from tour.web import web
from tours import write_house
from web_pages import OVERLAYS, ROOT, TourPage, chromium, served

pytestmark = pytest.mark.slow

HOUSE = ROOT / "tours" / "house.yaml"
SIZE = (960, 640)
#: (node, yaw, pitch, fov): the initial view, straight up, straight down,
#: into an upper and a lower cube corner, an edge at a narrow fov.
VIEWS = [("floor0-09", 100.0, -10.0, 90.0), ("floor0-09", 20.0, 90.0, 90.0),
         ("floor0-09", -60.0, -90.0, 90.0), ("floor0-02", 45.0, 35.26, 90.0),
         ("floor1-04", -135.0, -35.26, 80.0), ("floor0-05", 180.0, 0.0, 50.0)]


@pytest.fixture(scope="module")
def browser():
    with chromium() as b:
        yield b


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    out = tmp_path_factory.mktemp("web") / "house"
    web(HOUSE, out, progress=False)
    return out


@pytest.fixture(scope="module", params=["file", "http"])
def site(request, exported):
    """The address of the folder holding index.html: the export on disk, or `tour serve`."""
    if request.param == "file":
        yield exported.as_uri() + "/"
    else:
        with served(HOUSE) as (url, _folder):
            yield url


@pytest.fixture
def page(browser, site):
    p = TourPage(browser, site, SIZE)
    yield p
    p.close()


@pytest.fixture(scope="module")
def tour():
    return load(HOUSE)


def test_opens_clean_and_stays_in_its_folder(page, tour):
    page.open()
    assert page.hash()["node"] == tour.start
    # the neighbours' faces are fetched ahead (prefetch), from the folder; an
    # object node (the dollhouse) has frames, not a faces script
    cubes = [n for n in tour.neighbours(tour.start) if tour.nodes[n].kind != "object"]
    page.page.wait_for_function(f"document.querySelectorAll('head script').length >= "
                                f"{1 + len(cubes)}")
    page.frame()
    assert page.errors == []
    assert page.outside() == []
    assert any("/nodes/" in u for u in page.requests)


@pytest.fixture(scope="module")
def snapshots(tour):
    return {v: snapshot(tour, node=v[0], yaw=v[1], pitch=v[2], fov=v[3], size=SIZE)
            for v in VIEWS}


@pytest.mark.parametrize("view", VIEWS, ids=lambda v: f"{v[0]}@{v[1]:g},{v[2]:g},{v[3]:g}")
def test_deep_link_shows_what_tour_snapshot_shows(page, snapshots, view):
    node, yaw, pitch, fov = view
    page.open(f"node={node}&yaw={yaw}&pitch={pitch}&fov={fov}")
    page.page.add_style_tag(content=OVERLAYS)
    page.frame()
    got = page.pixels()
    w, h = SIZE
    middle = (slice(h // 4, 3 * h // 4), slice(w // 4, 3 * w // 4))
    assert psnr(got[middle], snapshots[view][middle]) >= 30
    link = page.hash()
    assert link["node"] == node and link["fov"] == pytest.approx(fov, abs=0.01)
    assert abs((link["yaw"] - yaw + 180) % 360 - 180) < 0.01 and link["pitch"] == pytest.approx(pitch, abs=0.01)
    assert page.errors == []


def test_clicking_a_hotspot_jumps_there_keeping_the_heading(page, tour):
    here, there = "floor0-09", "floor0-10"
    heading = bearing(tour, here, there)
    # look straight at the hotspot's disc: it is then under the middle of the page
    eye, other = tour.eye(here), tour.nodes[there]
    pitch = math.degrees(math.atan2(-tour.eye_height, math.hypot(other.x - eye[0], other.y - eye[1])))
    page.open(f"node={here}&yaw={heading}&pitch={pitch}&fov=90")
    page.page.mouse.click(SIZE[0] / 2, SIZE[1] / 2)
    page.wait_node(there)
    link = page.hash()
    assert link["node"] == there
    assert abs((link["yaw"] - heading + 180) % 360 - 180) < 0.5
    assert page.page.locator("#node-title").text_content() == tour.nodes[there].label()


def plan_dot(page, node: str) -> tuple[float, float]:
    """Where a node's dot is drawn on the plan inset, in page pixels: the map
    is centred on the current node, one plan pixel a page pixel at 100 %."""
    box = page.page.locator(".psv-map canvas").bounding_box()
    here = page.page.evaluate("TOUR.nodes[tourWeb.current()].plan")
    there = page.page.evaluate(f"TOUR.nodes[{node!r}].plan")
    return (box["x"] + box["width"] / 2 + there[0] - here[0],
            box["y"] + box["height"] / 2 + there[1] - here[1])


def test_clicking_a_plan_dot_jumps_there(page):
    page.open("node=floor0-09&yaw=0&pitch=0&fov=90")
    page.page.mouse.click(*plan_dot(page, "floor0-03"))
    page.wait_node("floor0-03")
    assert page.hash()["node"] == "floor0-03"


def cone_direction(page) -> float:
    """Compass bearing (degrees clockwise from up) of the view cone on the plan
    inset: the centroid of its orange pixels around the current node's dot."""
    img = page.pixels(".psv-map canvas").astype(int)
    h, w = img.shape[:2]
    yy, xx = np.mgrid[0:h, 0:w]
    dx, dy = xx - w / 2, yy - h / 2
    r = np.hypot(dx, dy)
    orange = (img[..., 0] > 180) & (img[..., 1] < 170) & (img[..., 2] < 120) & (r > 12) & (r < 55)
    assert orange.sum() > 50, "no view cone drawn"
    return math.degrees(math.atan2(dx[orange].mean(), -dy[orange].mean()))


def test_view_cone_turns_with_the_view(page):
    page.open("node=floor0-09&yaw=0&pitch=0&fov=90")
    for yaw in (0.0, 90.0, -135.0):
        page.page.evaluate(f"location.hash = 'node=floor0-09&yaw={yaw}&pitch=0&fov=90'")
        page.page.wait_for_function(f"Math.abs(((tourWeb.view().yaw - {yaw}) % 360 + 540) % 360 - 180) < 0.01")
        page.frame()
        assert abs((cone_direction(page) - yaw + 180) % 360 - 180) < 5, yaw


def test_the_address_follows_the_view(page):
    # Arrow keys turn the view; the deep link in the address says where it looks.
    page.open("node=floor0-09&yaw=0&pitch=0&fov=90")
    for key, ms in (("ArrowRight", 700), ("ArrowUp", 300)):   # held, as a person does
        page.page.keyboard.down(key)
        page.page.wait_for_timeout(ms)
        page.page.keyboard.up(key)
    page.page.wait_for_function("tourWeb.view().yaw > 10 && tourWeb.view().pitch > 1")
    # the keys' motion eases out; the address catches up with where it stops
    # (and the view still over one poll: the address can meet a view still moving)
    page.page.wait_for_function("""() => {
        const v = tourWeb.view(), h = new URLSearchParams(location.hash.slice(1));
        const still = window.lastView && window.lastView.yaw === v.yaw && window.lastView.pitch === v.pitch;
        window.lastView = v;
        return still && Math.abs(h.get('yaw') - v.yaw) < 0.01 && Math.abs(h.get('pitch') - v.pitch) < 0.01;
    }""", polling=500, timeout=30000)
    view = page.page.evaluate("tourWeb.view()")
    link = page.hash()
    assert link["node"] == "floor0-09"
    assert link["yaw"] == pytest.approx(view["yaw"], abs=0.01) and link["yaw"] > 10
    assert link["pitch"] == pytest.approx(view["pitch"], abs=0.01) and link["pitch"] > 1
    page.frame()   # the plan's cone drawn for the view the motion stopped at
    turned = cone_direction(page)
    # the same view asked by a deep link draws the same cone (the centroid's own
    # bias, up to 5.5° where the plan has orange nearby, is the same for both)
    page.page.evaluate(f"location.hash = 'node=floor0-09&yaw={view['yaw']}&pitch={view['pitch']}&fov=90'")
    page.page.wait_for_function(f"Math.abs(tourWeb.view().yaw - {view['yaw']}) < 0.01")
    page.frame()
    assert abs((turned - cone_direction(page) + 180) % 360 - 180) < 1.5
    assert abs((turned - view["yaw"] + 180) % 360 - 180) < 8


def test_floors_switch_with_the_node_and_by_tabs(page, tour):
    page.open("node=floor0-09&yaw=0&pitch=0&fov=90")
    body = page.page.locator("body")
    assert body.get_attribute("data-floor") == "floor0"
    ground = page.pixels(".psv-map canvas")
    # jumping to a node upstairs (from the list of nodes) shows its floor
    page.page.locator("#nodes-toggle").click()
    page.page.locator("#nodes button[data-node='floor1-04']").click()
    page.wait_node("floor1-04")
    assert body.get_attribute("data-floor") == "floor1"
    assert tour.floors["floor1"].name in page.page.locator("#node-floor").text_content()
    upstairs = page.pixels(".psv-map canvas")
    assert np.abs(upstairs.astype(int) - ground).mean() > 5
    # a tab shows another floor's plan; it does not move
    page.page.get_by_role("tab", name=tour.floors["floor0"].name).click()
    page.frame()
    assert body.get_attribute("data-floor") == "floor0"
    assert np.abs(page.pixels(".psv-map canvas").astype(int) - upstairs).mean() > 5
    assert page.hash()["node"] == "floor1-04"
    page.page.get_by_role("tab", name=tour.floors["floor1"].name).click()
    assert body.get_attribute("data-floor") == "floor1"
    assert page.errors == []


def test_photographic_faces_with_a_yaw_offset_match_tour_snapshot(browser, tmp_path):
    # Photograph-like faces (structure in every direction, up and down too) and
    # a node whose faces are turned (yaw_offset 90): the mapping, proved at
    # face centres, edges and corners.
    house = write_house(tmp_path / "tour", n=256)
    web(house, tmp_path / "site", progress=False)
    t = load(house)
    p = TourPage(browser, (tmp_path / "site").as_uri() + "/", SIZE)
    try:
        for node, yaw, pitch in [("g1", 0, 90), ("g1", 30, -90), ("g2", 45, 35.26), ("g2", -90, -60),
                                 ("g3", 135, -35.26), ("g2", 10, 0)]:
            p.open(f"node={node}&yaw={yaw}&pitch={pitch}&fov=90")
            p.page.add_style_tag(content=OVERLAYS)
            p.frame()
            want = snapshot(t, node=node, yaw=yaw, pitch=pitch, fov=90, size=SIZE)
            w, h = SIZE
            middle = (slice(h // 4, 3 * h // 4), slice(w // 4, 3 * w // 4))
            assert psnr(p.pixels()[middle], want[middle]) >= 30, (node, yaw, pitch)
        assert p.errors == [] and p.outside() == []
    finally:
        p.close()
