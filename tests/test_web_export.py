"""`tour web` without a browser: what the folder holds, the face mapping onto
Photo Sphere Viewer's slots, the hotspots, and the output rules."""

import json
import math
import re

import numpy as np
import pytest
from PIL import Image

from cli_runs import ROOT, one_line, tour_cli, tree
from directions import direction_cube, unit
from tour import conventions, geometry as g
from tour.tourfile import load
from tour.viewer.hotspots import bearing
from tour.web import web
from tour.web.site import hotspot, web_faces, Options
from tours import write_house


def page_config(index) -> dict:
    text = index.read_text("utf-8")
    return json.loads(re.search(r"window\.TOUR = (\{.*?\});</script>", text).group(1))


def faces_of(script) -> dict:
    import base64
    import io

    text = script.read_text("ascii")
    uris = json.loads(text[text.index(",") + 1:text.rindex(")")])
    return {k: np.asarray(Image.open(io.BytesIO(base64.b64decode(v.split(",", 1)[1]))))
            for k, v in uris.items()}


@pytest.fixture(scope="module")
def house(tmp_path_factory):
    return write_house(tmp_path_factory.mktemp("house"), n=32)


def psv_direction(key: str, n: int) -> np.ndarray:
    """Where PSV's cube adapter (5.15.1, flipTopBottom false) shows each pixel
    centre of face ``key``, in our world: its textureCoordsToSphericalCoords
    (u right, v down in -1..1) and sphericalCoordsToVector3, transcribed."""
    c = (np.arange(n) + 0.5) / n * 2 - 1
    u, v = np.meshgrid(c, c)
    one = np.ones_like(u)
    x, y, z = {"front": (one, u, v), "right": (-u, one, v), "left": (u, -one, v),
               "back": (-one, -u, v), "bottom": (v, -u, one), "top": (-v, -u, -one)}[key]
    yaw, pitch = np.arctan2(y, x), -np.arcsin(z / np.sqrt(x * x + y * y + z * z))
    # PSV's (yaw clockwise, pitch up) are ours: d = (sin yaw cos p, cos yaw cos p, sin p)
    return np.stack([np.sin(yaw) * np.cos(pitch), np.cos(yaw) * np.cos(pitch), np.sin(pitch)], -1)


@pytest.mark.parametrize("key", ["left", "front", "right", "back", "top", "bottom"])
def test_psv_faces_show_each_pixel_where_psv_looks(key):
    # A direction cube mapped by conventions["psv"] must put at every pixel the
    # colour of the direction PSV's adapter shows there (to well under a pixel).
    n = 16
    cube = direction_cube(n)
    psv = conventions.get("psv").from_ours(cube.faces)
    got = unit(psv[key])
    want = psv_direction(key, n)
    err = np.degrees(np.arccos(np.clip(np.sum(got * want, -1), -1, 1)))
    assert err.max() < 0.5 * 90 / n, (key, err.max())


def test_psv_mapping_is_the_one_measured():
    # issue 10: left nx, front py, right px, back ny, top pz as is, bottom nz turned 180°
    c = conventions.get("psv")
    assert [c.our_face(k) for k in c.keys] == ["nx", "py", "px", "ny", "pz", "nz"]
    a = np.arange(12).reshape(3, 4)
    faces = c.from_ours({f: a + i for i, f in enumerate(g.FACES)})
    assert np.array_equal(faces["top"], a + 4)
    assert np.array_equal(faces["bottom"], (a + 5)[::-1, ::-1])
    assert np.array_equal(faces["front"], a + 2)


def test_hotspots_where_the_desktop_viewer_puts_them():
    # The demo house, stairs included (a link to the floor above puts its
    # marker at the foot, eye height down): every marker's centre as the
    # desktop viewer's own Hotspots place it, in PSV's yaw and pitch.
    import vtk

    from tour.viewer.hotspots import Hotspots

    t = load(ROOT / "tours" / "house.yaml")
    desktop = Hotspots(vtk.vtkRenderer())
    for nid in t.nodes:
        desktop.show(t, nid)
        for item in desktop.items:
            h = hotspot(t, nid, item.target)
            x, y, z = item.centre
            assert h["centre"][0] == pytest.approx(math.atan2(x, y), abs=1e-5)
            assert h["centre"][1] == pytest.approx(math.atan2(z, math.hypot(x, y)), abs=1e-5)
            assert math.degrees(h["centre"][0]) == pytest.approx(bearing(t, nid, item.target), abs=1e-3)
            assert h["title"] == t.nodes[item.target].label()
    assert t.nodes["floor1-04"].floor != t.nodes["floor0-11"].floor  # the stairs are covered
    assert "floor1-04" in t.neighbours("floor0-11")


def test_yaw_offset_is_baked_into_the_faces(house):
    # g2's faces have yaw_offset 90: on the page, world north (PSV front) is
    # what the faces' own yaw -90 shows, i.e. their nx face.
    t = load(house)
    n = t.nodes["g2"]
    assert n.yaw_offset == 90
    raw = n.load_cube()
    front = web_faces(n, Options())["front"]
    assert np.abs(front.astype(int) - raw["nx"].astype(int)).mean() < 2


def test_the_folder_holds_the_page_its_scripts_and_licences(house, tmp_path):
    out = tmp_path / "site"
    r = tour_cli("web", house, "-o", out, "--face-size", "16", "--title", "A <b>house</b>")
    assert r.returncode == 0, r.stderr
    files = sorted(tree(out))
    assert {"index.html", "tour-web.js", "tour-web.css", "vendor/psv.js", "vendor/psv.css",
            "LICENSES.txt", "plans.js", ".tour-web.json"} <= set(files)
    cfg = page_config(out / "index.html")
    assert "<title>A &lt;b&gt;house&lt;/b&gt;</title>" in (out / "index.html").read_text()
    assert cfg["start"] == "g1" and set(cfg["nodes"]) == {"g1", "g2", "g3"}
    for nid, node in cfg["nodes"].items():
        faces = faces_of(out / node["script"])
        assert sorted(faces) == sorted(["left", "front", "right", "back", "top", "bottom"])
        assert all(f.shape == (16, 16, 3) for f in faces.values())
    licences = (out / "LICENSES.txt").read_text("utf-8")
    assert "Photo Sphere Viewer" in licences and "three.js" in licences
    # PSV's core, its map and markers plugins, three.js: one MIT text each
    assert licences.count("Permission is hereby granted") == 4
    assert "=== Photo Sphere Viewer map-plugin ===" in licences
    # Classic scripts only, nothing fetched from elsewhere.
    page = (out / "index.html").read_text()
    assert 'type="module"' not in page and "http" not in page.split("window.TOUR")[0]


def test_a_folder_of_other_files_is_refused_without_force(house, tmp_path):
    out = tmp_path / "mine"
    out.mkdir()
    (out / "notes.txt").write_text("keep me")
    before = tree(tmp_path)
    line = one_line(tour_cli("web", house, "-o", out, "--face-size", "16"))
    assert "--force" in line and str(out) in line
    assert tree(tmp_path) == before
    r = tour_cli("web", house, "-o", out, "--face-size", "16", "--force")
    assert r.returncode == 0, r.stderr
    assert (out / "notes.txt").read_text() == "keep me" and (out / "index.html").is_file()


def test_exporting_again_replaces_our_own_files_only(house, tmp_path):
    out = tmp_path / "site"
    web(house, out, face_size=16, progress=False)
    stale = out / "nodes" / "009-gone.js"     # as if an earlier export had a node more
    stale.write_text("tourFaces('gone', {});")
    listing = json.loads((out / ".tour-web.json").read_text())
    listing["files"].append("nodes/009-gone.js")
    (out / ".tour-web.json").write_text(json.dumps(listing))
    (out / "notes.txt").write_text("mine")
    web(house, out, face_size=16, progress=False)
    assert not stale.exists() and (out / "notes.txt").exists()


def test_a_listing_cannot_delete_outside_the_folder(house, tmp_path):
    out = tmp_path / "site"
    web(house, out, face_size=16, progress=False)
    victim = tmp_path / "victim.txt"
    victim.write_text("precious")
    listing = json.loads((out / ".tour-web.json").read_text())
    listing["files"] += ["../victim.txt", str(victim)]
    (out / ".tour-web.json").write_text(json.dumps(listing))
    web(house, out, face_size=16, progress=False)
    assert victim.read_text() == "precious"


@pytest.mark.parametrize("args, words", [
    (["--face-size", "3"], "--face-size"),
    (["--quality", "0"], "--quality"),
])
def test_bad_options_one_line(house, tmp_path, args, words):
    line = one_line(tour_cli("web", house, "-o", tmp_path / "site", *args))
    assert words in line
    assert not (tmp_path / "site").exists()


def test_an_output_that_is_a_file_is_refused(house, tmp_path):
    (tmp_path / "site").write_text("x")
    line = one_line(tour_cli("web", house, "-o", tmp_path / "site", "--face-size", "16"))
    assert "is a file" in line


def test_serve_on_a_port_in_use_is_one_line_before_any_work(house):
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        port = s.getsockname()[1]
        line = one_line(tour_cli("serve", house, "--port", port))
    assert f"port {port}" in line and "in use" in line


def test_hdr_faces_are_tone_mapped_and_equirect_photographs_become_cubes(tmp_path):
    # issue 10 §6: HDR faces tone-mapped with the given exposure (as tour
    # snapshot does), a photograph given as one equirect file made a cube.
    from scenes import photo_cube, photo_equirect

    from tour import CubeMap
    from tour.images import tone_map
    from tour.model import Node, Tour
    from tour.tourfile import save

    hdr = CubeMap({f: (a / 255.0 * 4).astype(np.float32) for f, a in photo_cube(64).faces.items()})
    (tmp_path / "hdr").mkdir()
    hdr.save(tmp_path / "hdr" / "{face}.hdr")
    pano = photo_equirect(256)
    (tmp_path / "photo").mkdir()
    Image.fromarray(pano).save(tmp_path / "photo" / "pano.png")
    t = Tour(name="mixed", start="h", nodes={
        "h": Node(id="h", x=0, y=0, faces=tmp_path / "hdr" / "{face}.hdr"),
        "p": Node(id="p", x=2, y=0, faces=tmp_path / "photo" / "pano.png", yaw_offset=30)})
    path = save(t, tmp_path / "tour.yaml")
    out = tmp_path / "site"
    web(path, out, quality=100, exposure=1.0, progress=False)
    cfg = page_config(out / "index.html")
    h = faces_of(out / cfg["nodes"]["h"]["script"])
    want = tone_map(CubeMap.load(tmp_path / "hdr" / "{face}.hdr")["py"], 1.0)
    assert np.abs(h["front"].astype(int) - want).mean() < 3
    p = faces_of(out / cfg["nodes"]["p"]["script"])
    from tour.export.projections import world_cube
    from tour.export.snapshot import _to_8bit

    cube = world_cube(load(path).nodes["p"].load_cube(), 30)
    assert p["front"].shape[:2] == (cube.size, cube.size)
    # the exposure applies to 8-bit faces too, in linear light (as tour snapshot's)
    assert np.abs(p["front"].astype(int) - _to_8bit(cube["py"], 1.0)).mean() < 3


def test_a_node_whose_faces_cannot_be_read_leaves_no_page(house, tmp_path):
    # g3's faces broken: one line naming the file, and no index.html or node
    # script left in the new folder (nothing pointing at faces it lacks).
    folder = house.parent
    broken = tmp_path / "tour"
    import shutil

    shutil.copytree(folder, broken)
    (broken / "g3" / "pz.png").write_bytes(b"not a png")
    out = tmp_path / "site"
    line = one_line(tour_cli("web", broken / "house.yaml", "-o", out, "--face-size", "16"))
    assert "pz.png" in line
    assert not out.exists()
