"""tour import / tour export (issue 13): each web format out and back in
gives the same graph, the same faces and the same link bearings; positions
are recovered where a format keeps none; bad sources are one line, exit 2,
nothing written."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from scene_models import psnr
from tour.cli import main
from tour.formats import export_tour, import_tour
from tour.formats.hotspots import link_hotspots
from tour.formats.positions import solve
from tour.tourfile import load
from tours import make_tour, write_house

WEB = ("pannellum", "marzipano", "krpano", "psv")
#: Formats that keep our positions; the others have them solved.
KEEPS_POSITIONS = ("krpano", "psv")


@pytest.fixture(scope="module")
def tours(tmp_path_factory):
    """A row of direction-coloured rooms, and a small house with a
    photographic node turned by yaw_offset 90 and one-way link."""
    root = tmp_path_factory.mktemp("sources")
    return {"rooms": make_tour(root / "rooms", count=3, n=32),
            "house": write_house(root / "house", n=32)}


def aligned(a: dict, b: dict) -> float:
    """Largest distance between two sets of 2D positions after the best
    rotation and translation of ``b`` onto ``a``."""
    ids = sorted(a)
    pa = np.array([a[i] for i in ids], float)
    pb = np.array([b[i] for i in ids], float)
    ca, cb = pa - pa.mean(0), pb - pb.mean(0)
    u, _, vt = np.linalg.svd(cb.T @ ca)
    r = u @ np.diag([1, np.sign(np.linalg.det(u @ vt))]) @ vt
    return float(np.linalg.norm(cb @ r - ca, axis=1).max())


def frame_bearing(t, i: str, j: str) -> float:
    """The bearing of link i -> j in node i's own frame (degrees)."""
    a, b = t.nodes[i], t.nodes[j]
    return math.degrees(math.atan2(b.x - a.x, b.y - a.y)) - a.yaw_offset


def assert_same_tour(original, back, fmt: str, tolerance: float = 0.2):
    ta, tb = load(original), load(back)
    assert list(tb.nodes) == list(ta.nodes) and tb.start == ta.start
    assert tb.adjacency() == ta.adjacency()
    lossless = fmt != "marzipano"  # its tiles are always JPEG
    for nid in ta.nodes:
        ca, cb = ta.nodes[nid].load_cube(), tb.nodes[nid].load_cube()
        for f in ca.faces:
            if lossless:
                assert np.array_equal(ca.faces[f], cb.faces[f]), (fmt, nid, f)
            else:
                assert psnr(cb.faces[f], ca.faces[f]) >= 40, (fmt, nid, f)
        for j in ta.neighbours(nid):
            d = (frame_bearing(tb, nid, j) - frame_bearing(ta, nid, j) + 180) % 360 - 180
            assert abs(d) < 0.5, (fmt, nid, j, d)
    pa = {n: (v.x, v.y) for n, v in ta.nodes.items()}
    pb = {n: (v.x, v.y) for n, v in tb.nodes.items()}
    if fmt in KEEPS_POSITIONS:
        assert pb == pa
        assert {n: v.yaw_offset for n, v in tb.nodes.items()} == \
               {n: v.yaw_offset for n, v in ta.nodes.items()}
    else:
        assert aligned(pa, pb) < tolerance, fmt


@pytest.mark.parametrize("fmt", WEB)
@pytest.mark.parametrize("which", ["rooms", "house"])
def test_export_then_import_gives_back_the_tour(tours, tmp_path, fmt, which):
    site = export_tour(tours[which], fmt, tmp_path / "site")
    back, report = import_tour(site, tmp_path / "back.yaml")
    assert_same_tour(tours[which], back, fmt)
    assert (len(report) == len(load(back).nodes)) == (fmt not in KEEPS_POSITIONS)


@pytest.mark.parametrize("fmt", WEB)
def test_import_then_export_gives_back_the_same_config(tours, tmp_path, fmt):
    first = import_tour(export_tour(tours["house"], fmt, tmp_path / "a"), tmp_path / "a.yaml")[0]
    second = import_tour(export_tour(first, fmt, tmp_path / "b"), tmp_path / "b.yaml")[0]
    assert_same_tour(first, second, fmt, tolerance=1e-3)


def test_the_format_is_named_when_detection_is_not_wanted(tours, tmp_path):
    site = export_tour(tours["rooms"], "pannellum", tmp_path / "site")
    assert main(["import", str(site / "tour.json"), "-o", str(tmp_path / "t.yaml"),
                 "--from", "pannellum"]) == 0
    assert load(tmp_path / "t.yaml").nodes["n1"].convention == "pannellum"


def test_positions_of_the_demo_house_are_recovered_from_its_hotspots():
    # What a Marzipano or Pannellum export of tours/house.yaml holds: each
    # link's hotspot in its node's frame, no positions, no north.
    t = load("tours/house.yaml")
    ids = list(t.nodes)
    links = [(n, target, yaw, pitch) for n in ids for target, yaw, pitch in link_hotspots(t, n)]
    sol = solve(ids, links, None, t.eye_height)
    assert aligned({n: (t.nodes[n].x, t.nodes[n].y) for n in ids}, sol.positions) < 0.2
    assert np.median(list(sol.residuals.values())) < 1.0


def test_a_stair_hotspot_seen_steeply_does_not_shorten_the_link():
    # floor1-04 looks down the stairs at floor0-11's floor, 4.3 m below its
    # eye: taken as 1.6 m that would put the two 0.7 m apart, not 2 m.
    t = load("tours/house.yaml")
    ids = ["floor0-11", "floor1-04"]
    links = [(n, target, yaw, pitch) for n in ids for target, yaw, pitch in link_hotspots(t, n)
             if target in ids]
    sol = solve(ids, links, None, t.eye_height)
    (x0, y0), (x1, y1) = sol.positions["floor0-11"], sol.positions["floor1-04"]
    assert math.hypot(x1 - x0, y1 - y0) == pytest.approx(2.0, abs=0.01)


def nothing_written(tmp_path, before: set) -> bool:
    return {p.name for p in tmp_path.iterdir()} == before


def refused(capsys, tmp_path, source, *more) -> str:
    before = {p.name for p in tmp_path.iterdir()}
    code = main(["import", str(source), "-o", str(tmp_path / "out.yaml"), *more])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "Traceback" not in err, err
    assert nothing_written(tmp_path, before)
    return err


def test_a_marzipano_data_js_with_a_missing_tile_is_refused(tours, tmp_path, capsys):
    site = export_tour(tours["rooms"], "marzipano", tmp_path / "site")
    (site / "tiles" / "n1" / "0" / "u" / "0" / "0.jpg").unlink()
    err = refused(capsys, tmp_path, site)
    assert "scene n1" in err and "0.jpg is missing" in err


def test_a_krpano_hotspot_running_an_action_is_refused(tours, tmp_path, capsys):
    site = export_tour(tours["rooms"], "krpano", tmp_path / "site")
    xml = site / "tour.xml"
    text = xml.read_text().replace('linkedscene="n1" onclick="loadscene(n1, null, MERGE, BLEND(0.4));"',
                                   'onclick="lookto(90, 0); openurl(\'x.html\');"')
    xml.write_text(text)
    err = refused(capsys, tmp_path, xml)
    assert "scene n0" in err and "lookto" in err


@pytest.mark.parametrize("image, said", [
    ('<cube url="t/%s/l%l/%v/l%l_%s_%v_%h.jpg" multires="512,big"/>',
     "multires='512,big' is not a list of whole numbers"),
    ('<cube url="t/%s/l%l/%v/l%l_%s_%v_%h.jpg" multires="512"/>', "names no level size"),
    ('<cube url="t/%s/l%l/%0v/l%l_%s_%0v_%0h.jpg" multires="512,640"/>',
     "needs %s, %v and %h and no other placeholder"),
    ('<cube url="t/%s/l%l/%v/l%l_%s_%v_%h.jpg" multires="512,640"/>',
     "t/l/l1/1/l1_l_1_1.jpg is missing; make the tour again with all its tiles")])
def test_a_krpano_multires_image_that_cannot_be_read_is_one_line(tmp_path, capsys, image, said):
    xml = tmp_path / "tour.xml"
    xml.write_text(f'<krpano><scene name="a" title="a"><image>{image}</image></scene></krpano>')
    err = refused(capsys, tmp_path, xml)
    assert "scene a" in err and said in err, err


def multires(folder, tour_file, drop=None):
    """A Pannellum multires scene (two levels of 16-pixel tiles) made from a
    node's faces, as generate.py lays them out."""
    from tour.conventions import get

    t = load(tour_file)
    faces = get("pannellum").from_ours(t.nodes["n0"].load_cube().faces)
    from PIL import Image

    for level, size in ((1, 16), (2, 32)):
        for key, letter in zip(("front", "right", "back", "left", "up", "down"), "frblud"):
            a = np.asarray(Image.fromarray(np.ascontiguousarray(faces[key])).resize((size, size)))
            if size == 32:
                a = faces[key]
            for y in range(size // 16):
                for x in range(size // 16):
                    p = folder / "tiles" / str(level) / f"{letter}{y}_{x}.png"
                    p.parent.mkdir(parents=True, exist_ok=True)
                    if (level, letter, y, x) != drop:
                        Image.fromarray(np.ascontiguousarray(a[y * 16:(y + 1) * 16, x * 16:(x + 1) * 16])).save(p)
    doc = {"default": {"firstScene": "n0"}, "scenes": {"n0": {"type": "multires", "multiRes": {
        "basePath": "tiles", "path": "/%l/%s%y_%x", "extension": "png", "tileResolution": 16,
        "maxLevel": 2, "cubeResolution": 32}}}}
    import json

    (folder / "tour.json").write_text(json.dumps(doc))
    return folder / "tour.json"


def test_a_pannellum_multires_scene_is_read_from_its_top_level(tours, tmp_path):
    source = multires(tmp_path / "site", tours["rooms"])
    back, _ = import_tour(source, tmp_path / "t.yaml")
    want = load(tours["rooms"]).nodes["n0"].load_cube()
    got = load(back).nodes["n0"].load_cube()
    assert all(np.array_equal(want.faces[f], got.faces[f]) for f in want.faces)


def test_a_pannellum_multires_with_a_missing_level_is_refused(tours, tmp_path, capsys):
    source = multires(tmp_path / "site", tours["rooms"], drop=(2, "u", 1, 0))
    err = refused(capsys, tmp_path, source)
    assert "scene n0" in err and "level 2" in err


def test_export_refuses_a_folder_of_other_files_and_an_unknown_format(tours, tmp_path, capsys):
    (tmp_path / "site").mkdir()
    (tmp_path / "site" / "mine.txt").write_text("keep")
    assert main(["export", str(tours["rooms"]), "--to", "pannellum", "-o", str(tmp_path / "site")]) == 2
    assert main(["export", str(tours["rooms"]), "--to", "quicktime", "-o", str(tmp_path / "q")]) == 2
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 2 and "not made by tour export" in err[0] and "pannellum" in err[1]
    assert [p.name for p in tmp_path.iterdir()] == ["site"]
    assert [p.name for p in (tmp_path / "site").iterdir()] == ["mine.txt"]


def test_import_never_overwrites(tours, tmp_path, capsys):
    site = export_tour(tours["rooms"], "psv", tmp_path / "site")
    (tmp_path / "out.yaml").write_text("mine")
    refused(capsys, tmp_path, site)
    assert (tmp_path / "out.yaml").read_text() == "mine"


@pytest.mark.parametrize("fmt", ["marzipano", "pannellum"])
def test_positions_of_the_demo_house_come_back_from_its_export(tmp_path, fmt):
    # tours/house.yaml as it is (read only), its faces swapped for small
    # direction rooms so that the export is quick: through the real files.
    from tour.tourfile import save
    from tours import direction_room

    t = load("tours/house.yaml")
    room = tmp_path / "room"
    room.mkdir()
    direction_room(16).save(room / "{face}.png")
    for n in t.nodes.values():
        if n.kind != "object":
            n.faces = room / "{face}.png"
    for f in t.floors.values():
        f.plan = None
    house = save(t, tmp_path / "house.yaml")
    back, report = import_tour(export_tour(house, fmt, tmp_path / "site"), tmp_path / "back.yaml")
    got = load(back)
    # the dollhouse (an object node) is left out: no web format holds one
    assert set(got.nodes) == {n for n, v in t.nodes.items() if v.kind != "object"}
    t.nodes = {n: v for n, v in t.nodes.items() if v.kind != "object"}
    assert aligned({n: (v.x, v.y) for n, v in t.nodes.items()},
                   {n: (v.x, v.y) for n, v in got.nodes.items()}) < 0.2
    residuals = [float(line.split("within ")[1].split("°")[0]) for line in report]
    assert len(residuals) == len(t.nodes) and np.median(residuals) < 1.0


def test_a_failed_export_leaves_nothing_behind(tours, tmp_path, capsys):
    from tour.tourfile import save

    t = load(tours["rooms"])
    t.nodes["n2"].faces = tmp_path / "gone" / "{face}.png"  # the last node's faces are missing
    broken = save(t, tmp_path / "broken.yaml")
    assert main(["export", str(broken), "--to", "krpano", "-o", str(tmp_path / "site")]) == 2
    assert capsys.readouterr().err.count("\n") == 1
    assert not (tmp_path / "site").exists()


def test_a_pannellum_equirectangular_scene_is_copied_as_it_is(tours, tmp_path):
    import json

    cube = load(tours["rooms"]).nodes["n0"].load_cube()
    (tmp_path / "site").mkdir()
    from PIL import Image

    Image.fromarray(cube.to_equirect(128)).save(tmp_path / "site" / "pano.png")
    (tmp_path / "site" / "tour.json").write_text(json.dumps(
        {"default": {"firstScene": "a"}, "scenes": {"a": {"type": "equirectangular",
                                                          "panorama": "pano.png"}}}))
    back, _ = import_tour(tmp_path / "site", tmp_path / "t.yaml")
    node = load(back).nodes["a"]
    assert node.layout == "equirect"
    assert (Path(node.faces).read_bytes() == (tmp_path / "site" / "pano.png").read_bytes())
    got = node.load_cube()
    assert psnr(got.resized(32).faces["py"], cube.faces["py"]) > 25


def test_krpano_xml_follows_its_documented_form(tours, tmp_path):
    # No krpano viewer can be had (it is commercial; nothing on PyPI, Debian
    # or npm): the XML is checked against krpano's documentation instead.
    # <scene name> with <view hlookat vlookat fovtype fov>, <image><cube
    # url="…%s…"> whose %s is l f r b u d, <hotspot ath atv linkedscene>.
    import xml.etree.ElementTree as ET

    from PIL import Image

    from tours import decode

    site = export_tour(tours["rooms"], "krpano", tmp_path / "site")
    root = ET.parse(site / "tour.xml").getroot()
    assert root.tag == "krpano"
    names = [s.get("name") for s in root.iter("scene")]
    assert names == ["n0", "n1", "n2"]
    for scene in root.iter("scene"):
        view = scene.find("view")
        assert view.get("fovtype") == "VFOV" and float(view.get("hlookat")) == 90.0
        url = scene.find("image/cube").get("url")
        assert url.count("%s") == 1
        faces = {k: np.asarray(Image.open(site / url.replace("%s", k))) for k in "lfrbud"}
        n = faces["f"].shape[0]

        def centre(a):
            return decode(a[n // 2 - 1:n // 2 + 1, n // 2 - 1:n // 2 + 1].mean((0, 1)))[0]

        def edge(a, row):
            return decode(a[row, n // 2 - 1:n // 2 + 1].mean(0))[0]

        # Each side face looks where its letter says (front: north, the view at
        # hlookat 0), up and down look up and down.
        for k, want in zip("lfrbud", [(-1, 0, 0), (0, 1, 0), (1, 0, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]):
            assert np.allclose(centre(faces[k]), want, atol=0.05), k
        # The up face's lower edge and the down face's upper edge meet the front face.
        assert edge(faces["u"], -1)[1] > 0.6 and edge(faces["d"], 0)[1] > 0.6
        for h in scene.iter("hotspot"):
            assert h.get("linkedscene") in names
            ath, atv = float(h.get("ath")), float(h.get("atv"))
            assert atv > 0  # below the horizon, krpano's atv positive downward
            assert abs(ath) == 90.0  # the rooms are in a row along +x: east and west


def test_a_marzipano_tile_of_the_wrong_size_is_refused(tours, tmp_path, capsys):
    from PIL import Image

    site = export_tour(tours["rooms"], "marzipano", tmp_path / "site")
    Image.new("RGB", (20, 20)).save(site / "tiles" / "n0" / "0" / "b" / "0" / "0.jpg")
    err = refused(capsys, tmp_path, site)
    assert "scene n0" in err and "20×20, not 32×32" in err


def test_krpano_lat_lng_give_positions(tours, tmp_path):
    # A krpano tour made elsewhere: scenes with lat/lng (the maps plugin's
    # attributes) and no tour_x: positions from the coordinates, in metres.
    site = export_tour(tours["rooms"], "krpano", tmp_path / "site")
    xml = site / "tour.xml"
    text = xml.read_text()
    for k, lng in enumerate((10.0, 10.0 + 2 / 111319.49, 10.0 + 4 / 111319.49)):
        text = text.replace(f'tour_x="{2.0 * k}" tour_y="0.0"', f'lat="0.0" lng="{lng!r}"')
    xml.write_text(text)
    assert "tour_x" not in text
    back, report = import_tour(xml, tmp_path / "t.yaml")
    got = load(back)
    assert report == []
    assert [round(n.x - got.nodes["n0"].x, 3) for n in got.nodes.values()] == [0, 2, 4]


def test_a_krpano_tour_as_its_tools_write_it_with_empty_lat_lng_heading_is_read(tours, tmp_path):
    # krpano's vtour tools write lat="" lng="" heading="" on every scene (as in
    # the real tour.xml that PyPI's krpano-xml 0.1.0, MIT, keeps as a golden):
    # empty is absent; positions are then solved from the hotspots.
    import re

    site = export_tour(tours["rooms"], "krpano", tmp_path / "site")
    xml = site / "tour.xml"
    text = re.sub(r'heading="[^"]*" tour_x="[^"]*" tour_y="[^"]*" (tour_z="[^"]*")?',
                  'lat="" lng="" heading="" ', xml.read_text())
    xml.write_text(text)
    assert text.count('lat="" lng="" heading=""') == 3 and "tour_x" not in text
    back, report = import_tour(xml, tmp_path / "t.yaml")
    got = load(back)
    assert len(report) == 3 and all(n.yaw_offset == 0 for n in got.nodes.values())
    want = load(tours["rooms"])
    assert [round(n.x - got.nodes["n0"].x, 1) for n in got.nodes.values()] == [
        round(n.x - want.nodes["n0"].x, 1) for n in want.nodes.values()]


@pytest.mark.parametrize("fmt", ["pannellum", "marzipano", "psv"])
def test_the_export_page_loads_only_files_it_holds_with_the_viewers_licence(tmp_path, fmt):
    # A hostile tour name must stay text: no </script> or markup gets through.
    import re

    from format_views import rooms

    site = export_tour(rooms(tmp_path, 2, n=16, name="</script><b>x</b>&"), fmt, tmp_path / "site")
    page = (site / "index.html").read_text()
    assert "<b>" not in page and page.count("</script") == page.count("<script")
    assert "<title>&lt;/script&gt;&lt;b&gt;x&lt;/b&gt;&amp;</title>" in page
    loaded = re.findall(r'(?:src|href)="([^"]+)"', page)
    assert f"vendor/{fmt}/{fmt}.js" in loaded and all((site / u).is_file() for u in loaded), loaded
    licence = {"pannellum": "COPYING", "marzipano": "LICENSE", "psv": "LICENSES.txt"}[fmt]
    assert "Permission is hereby granted" in (site / "vendor" / fmt / licence).read_text() \
        or "Apache License" in (site / "vendor" / fmt / licence).read_text()
    faces = (site / "tour-faces.js").read_text()
    images = [p for p in site.rglob("*") if p.suffix in (".png", ".jpg") and "vendor" not in p.parts
              and p.name != "plan.png"]  # PSV's plan is not shown by its page
    assert len(images) == 12 and all(str(p.relative_to(site)) in faces for p in images)


def test_krpano_keeps_a_node_id_that_is_no_krpano_name(tours, tmp_path):
    # krpano scene names are a-z, 0-9 and _ (its documentation); the demo's
    # ids (floor0-01) are not: the scene is renamed and the id kept as tour_id.
    import re
    import xml.etree.ElementTree as ET

    from tour.tourfile import save

    t = load(tours["rooms"])
    new = {"n0": "hall-1", "n1": "n1", "n2": "room.2"}
    t.nodes = {new[k]: v for k, v in t.nodes.items()}
    for k, v in t.nodes.items():
        v.id = k
        for link in v.links:
            link.target = new[link.target]
    t.start = "room.2"
    renamed = save(t, tours["rooms"].parent / "renamed.yaml")
    site = export_tour(renamed, "krpano", tmp_path / "site")
    scenes = list(ET.parse(site / "tour.xml").getroot().iter("scene"))
    assert all(re.fullmatch(r"[A-Za-z0-9_]+", s.get("name")) for s in scenes)
    assert [s.get("tour_id") for s in scenes] == ["hall-1", None, "room.2"]
    back = load(import_tour(site, tmp_path / "back.yaml")[0])
    assert list(back.nodes) == ["hall-1", "n1", "room.2"] and back.start == "room.2"
    assert back.adjacency() == t.adjacency()


def test_marzipano_opens_at_the_start_its_first_scene(tours, tmp_path):
    # Marzipano's data.js has no start but its first scene (the Tool's page
    # opens scenes[0]): the export writes the start first.
    from format_views import rooms

    site = export_tour(rooms(tmp_path, 3, n=16, start="n1"), "marzipano", tmp_path / "site")
    assert load(import_tour(site, tmp_path / "back.yaml")[0]).start == "n1"


def test_an_import_to_a_relative_path_writes_paths_from_the_tour_file(tours, tmp_path, monkeypatch):
    # -o sub/t.yaml from the folder above: the faces' and the plan's paths in
    # t.yaml are relative to sub/, where the tour file is (they were relative
    # to the working folder, "sub/t-faces/...", and nothing could be read)
    site = export_tour(tours["rooms"], "marzipano", tmp_path / "site")
    (tmp_path / "sub").mkdir()
    monkeypatch.chdir(tmp_path)
    import_tour(site, Path("sub") / "t.yaml")
    text = (tmp_path / "sub" / "t.yaml").read_text()
    assert "sub/" not in text and "t-faces/" in text
    monkeypatch.chdir(tmp_path / "sub")
    t = load("t.yaml")
    assert all(n.load_cube() is not None for n in t.nodes.values())
    assert main(["validate", "t.yaml"]) == 0
