"""`tour export` opened in the real viewer it targets, headless Chromium:
direction-coloured faces, and at each view the pixels show the directions
they should, the pixel under each link points at its target, and a click on
it moves there (issue 13). Pannellum, Marzipano and PSV (with its
virtual-tour plugin): the index.html the export writes, with the viewer it
vendors (tour/formats/vendor/), opened from file://; three.js 0.185.1 is
vendored in tests/vendor/three (MIT).

krpano is NOT checked in a viewer: krpano is commercial and no copy of it can
be had (none on PyPI, Debian or npm; npm's krpano, react-krpano and vue-krpano
hold no krpano.js). Its tour.xml is checked against krpano's documentation
(tests/test_formats.py::test_krpano_xml_follows_its_documented_form) and by
the round trips only."""

from __future__ import annotations

import functools
import http.server
import math
import shutil
import threading
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import pytest

from tour.formats import export_tour
from format_views import FOV, SIZE, VIEWS, angles_deg, one_room, rooms, shown_errors
from tours import decode
from web_pages import chromium

VENDOR = Path(__file__).resolve().parent / "vendor"

#: Drawn over the panorama by the export's page: hidden when pixels are read.
CHROME = ".pnlm-controls-container, .pnlm-load-box, .pnlm-hotspot-base, .link, " \
         ".psv-navbar, .psv-loader-container {display: none !important}"


@contextmanager
def http_folder(folder: Path):
    """The folder on 127.0.0.1 (WebGL may not take textures from file://)."""
    handler = functools.partial(_Quiet, directory=str(folder))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}/"
    finally:
        server.shutdown()
        server.server_close()


class _Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


def picture(page) -> np.ndarray:
    """The page as it shows now, RGB."""
    from io import BytesIO

    from PIL import Image

    return np.asarray(Image.open(BytesIO(page.screenshot())).convert("RGB"))


def frame(page) -> None:
    page.evaluate("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")


def check_views(site, page_html: str | None, look, ready: str | None = None,
                yaw_offset: float = 0.0) -> None:
    """Open ``page_html`` (written into the export as view.html, on
    127.0.0.1) or, given None, the export's own index.html from file://, and
    at each of the six VIEWS check that the picture shows the directions it
    should; ``look(page, yaw, pitch)`` turns the viewer and gives back the view it took."""
    with http_folder(site) as base, chromium() as browser:
        page = browser.new_page(viewport={"width": SIZE, "height": SIZE})
        errors = []
        page.on("pageerror", lambda e: errors.append(str(e)))
        page.on("requestfailed", lambda r: errors.append(f"failed: {r.url}"))
        page.on("response", lambda r: r.status >= 400 and not r.url.endswith("/favicon.ico")
                and errors.append(f"{r.status}: {r.url}"))
        if page_html is None:
            page.goto((site / "index.html").as_uri())
        else:
            (site / "view.html").write_text(page_html)
            page.goto(base + "view.html")
        if ready:
            page.wait_for_function(ready, timeout=30000)
        if page_html is None:
            page.add_style_tag(content=CHROME)
        for yaw, pitch in VIEWS:
            taken = look(page, yaw, pitch)
            err = shown_errors(picture(page), *taken, yaw_offset=yaw_offset)
            assert err.max() < 3.0, (yaw, pitch, taken, err.round(1))
        assert errors == []


#: The export's Marzipano page: turn the current scene's view, and know when
#: the stage has drawn every tile it shows.
MARZIPANO_LOOK = """if (!window.look) { window.stable = false;
viewer.stage().addEventListener('renderComplete', function (s) { window.stable = s; });
window.look = function (yaw, pitch, fov) {
  window.stable = false; current.view.setParameters({yaw: yaw, pitch: pitch, fov: fov}); }; }"""


def marzipano_look(page, yaw, pitch):
    """Marzipano: radians, pitch positive downward."""
    page.evaluate(MARZIPANO_LOOK)
    page.evaluate(f"look({math.radians(yaw)}, {-math.radians(pitch)}, {math.radians(FOV)})")
    page.wait_for_function("window.stable === true", timeout=30000)
    return yaw, pitch


@pytest.mark.slow
def test_marzipano_export_opened_from_file_shows_every_direction_where_it_should(tmp_path):
    site = export_tour(one_room(tmp_path), "marzipano", tmp_path / "site")
    check_views(site, None, marzipano_look, ready="window.current !== undefined")


#: The export's Pannellum page: Pannellum keeps the view off the poles, so
#: the view it took is the one checked.
PANNELLUM_LOOK = """window.look = function (yaw, pitch, hfov) {
  viewer.setHfov(hfov, false); viewer.setYaw(yaw, false); viewer.setPitch(pitch, false);
  return [viewer.getYaw(), viewer.getPitch()]; };"""


def pannellum_look(page, yaw, pitch):
    """Pannellum: degrees, pitch up."""
    taken = page.evaluate(f"{PANNELLUM_LOOK}; look({FOV}, 0, 0), look({yaw}, {pitch}, {FOV})")
    frame(page)
    return taken


@pytest.mark.slow
def test_pannellum_export_opened_from_file_shows_every_direction_where_it_should(tmp_path):
    site = export_tour(one_room(tmp_path), "pannellum", tmp_path / "site")
    check_views(site, None, pannellum_look, ready="window.viewerLoaded === true")


def psv_look(page, yaw, pitch):
    """PSV: radians, pitch up, in the corrected sphere's frame (ours, the
    yaw offset taken off by sphereCorrection); the view's vertical field is
    set by the zoom level, linear from maxFov 90 (level 0) to minFov 30 (100)."""
    y, p = page.evaluate(f"""viewer.zoom({(90 - FOV) / 60 * 100});
        viewer.rotate({{yaw: {math.radians(yaw)}, pitch: {math.radians(pitch)}}});
        var p = viewer.getPosition(); [p.yaw, p.pitch]""")
    settled(page)
    return math.degrees(y), math.degrees(p)


def settled(page):
    """PSV uploads the cube's faces after it is ready, one by one: wait until
    two frames in a row show the same (at most ~5 s)."""
    before = None
    for _ in range(100):
        frame(page)
        now = picture(page)
        if before is not None and np.array_equal(now, before):
            return
        before = now


@pytest.mark.slow
def test_psv_export_opened_from_file_shows_every_direction_where_it_should_with_a_yaw_offset(tmp_path):
    # Faces whose yaw 0 looks 30° east of north: PSV, given sphereCorrection,
    # must show world directions where they are. The export's own page, its
    # PSV and virtual-tour plugin vendored in tour/formats/vendor/psv.
    site = export_tour(one_room(tmp_path, yaw_offset=30.0), "psv", tmp_path / "site")
    check_views(site, None, psv_look, ready="window.currentNode !== undefined", yaw_offset=30.0)


GLTF_PAGE = """<!DOCTYPE html><html><body style="margin:0">
<script type="importmap">{{"imports": {{"three": "./three/three.module.min.js",
  "three/addons/": "./three/addons/"}}}}</script>
<script type="module">
import * as THREE from 'three';
import {{ GLTFLoader }} from 'three/addons/loaders/GLTFLoader.js';
const renderer = new THREE.WebGLRenderer({{preserveDrawingBuffer: true}});
renderer.setSize({size}, {size});
document.body.appendChild(renderer.domElement);
const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera({fov}, 1, 0.01, 10);
new GLTFLoader().load("{file}", function (gltf) {{
  scene.add(gltf.scene);
  window.look = function (x, y, z) {{  // a direction in glTF's world
    camera.lookAt(x, y, z); renderer.render(scene, camera); }};
  window.ready = true;
}}, undefined, function (e) {{ window.failed = String(e); }});
</script></body></html>"""


@pytest.mark.slow
def test_gltf_shows_every_direction_where_it_should_in_three_js(tmp_path):
    site = export_tour(one_room(tmp_path, yaw_offset=30.0), "gltf", tmp_path / "site")
    shutil.copytree(VENDOR / "three", site / "three")

    def look(page, yaw, pitch):
        assert page.evaluate("window.failed || null") is None
        pitch = max(-88.0, min(88.0, pitch))  # lookAt with up +y cannot look straight up
        y, p = math.radians(yaw), math.radians(pitch)
        d = (math.sin(y) * math.cos(p), math.cos(y) * math.cos(p), math.sin(p))
        page.evaluate(f"look({d[0]}, {d[2]}, {-d[1]})")  # glTF: our (x, y, z) is (x, z, -y)
        return yaw, pitch

    check_views(site, GLTF_PAGE.format(size=SIZE, fov=FOV, file="000-n0.glb"), look,
                ready="window.ready === true || window.failed", yaw_offset=30.0)


def hotspot_centres(page, selector: str) -> list[tuple[float, float]]:
    """Screen centres of the hotspot elements the viewer shows (it hides
    those behind the view)."""
    return page.evaluate(f"""Array.from(document.querySelectorAll({selector!r})).filter(e =>
        getComputedStyle(e).visibility !== 'hidden' && getComputedStyle(e).display !== 'none'
        ).map(e => {{
        var r = e.getBoundingClientRect(); return [r.left + r.width / 2, r.top + r.height / 2]; }})""")


def target_direction(tour_file, node: str, target: str) -> np.ndarray:
    """Where the link's marker stands, seen from the eye: the centre of the
    target's disc on its floor (as the desktop viewer and tour web put it)."""
    from tour.tourfile import load

    t = load(tour_file)
    eye = np.array(t.eye(node))
    other = t.nodes[target]
    d = np.array([other.x, other.y, 0.0]) - eye
    return d / np.linalg.norm(d)


#: Each viewer's page: when it has shown its first node, the node it shows,
#: the link elements, and how to look (our yaw and pitch, in the frame
#: the viewer takes them in).
LINK_PAGES = {
    "marzipano": ("window.current !== undefined",
                  "Object.keys(scenes).filter(k => scenes[k] === window.current)[0]",
                  ".link", marzipano_look),
    "pannellum": ("window.viewerLoaded === true", "viewer.getScene()", ".pnlm-hotspot-base",
                  pannellum_look),
    "psv": ("window.currentNode !== undefined", "tour.getCurrentNode().id", ".link", psv_look),
}


@pytest.mark.slow
@pytest.mark.parametrize("viewer", ["marzipano", "pannellum", "psv"])
def test_the_pixel_under_each_link_hotspot_points_at_its_target(tmp_path, viewer):
    # Three rooms in a row along +x: from the middle one, one link east, one
    # west; the middle one's faces turned 30° east (its yaw offset), which
    # Marzipano and Pannellum take their views and hotspots in, PSV not.
    from tour.tourfile import load, save

    from directions import turned_back

    tour = rooms(tmp_path, 3, start="n1")
    t = load(tour)
    t.nodes["n1"].yaw_offset = 30.0
    save(t, tour)
    site = export_tour(tour, viewer, tmp_path / "site")
    # Over HTTP this time, without the faces as data: URIs (the page works
    # from file:// with them and from a server without).
    (site / "tour-faces.js").unlink()
    ready, shown, selector, look = LINK_PAGES[viewer]
    turn = 0.0 if viewer == "psv" else 30.0
    with http_folder(site) as base, chromium() as browser:
        page = browser.new_page(viewport={"width": SIZE, "height": SIZE})
        page.goto(base + "index.html")
        page.wait_for_function(ready, timeout=30000)
        page.add_style_tag(content=".pnlm-controls-container, .pnlm-load-box, .psv-navbar, "
                           ".psv-loader-container {display: none !important}")
        for yaw in (90, -90):  # look down toward each link in turn
            look(page, yaw - turn, -25)
            centres = hotspot_centres(page, selector)
            page.add_style_tag(content=f"{selector} {{visibility: hidden !important}}")
            frame(page)
            image = picture(page)
            page.add_style_tag(content=f"{selector} {{visibility: visible !important}}")
            target = "n2" if yaw == 90 else "n0"
            seen = [(x, y) for x, y in centres if 8 <= x < SIZE - 8 and 8 <= y < SIZE - 8]
            assert len(seen) == 1, centres
            x, y = (int(round(v)) for v in seen[0])
            got = decode(image[y - 2:y + 3, x - 2:x + 3].mean((0, 1)))[0]
            want = turned_back(30.0) @ target_direction(tour, "n1", target)
            err = angles_deg(got, want)
            assert err < 2.0, (viewer, target, err)
        # a click on the west link (the one in view) goes to n0
        assert page.evaluate(shown) == "n1"
        page.mouse.click(x, y)
        page.wait_for_function(f"{shown} === 'n0'", timeout=30000)
