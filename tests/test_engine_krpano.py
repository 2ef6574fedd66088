"""krpano's cube faces and tiles on a real asset made for krpano: krpano is closed and
cannot be had here, so the asset is made by a tool written to cut panoramas
for it, npm's @krpano/js-tools 1.1.18 (MIT, vendored unmodified under
tests/vendor/krpano-js-tools: "its cutting, thumbnails and previews follow
krpano's own"), run in Debian's headless Chromium on a real panorama (the
Earth of Debian's assimp-testmodels, BSD-3-clause). It writes krpano's
pano_l … pano_d faces, two levels of tiles and the <scene> code of a krpano
tour; that tour, imported (faces or tiles), reads in the krpano convention
as our own cube of the same panorama, meets on every edge, and every single mistake in its files is
reported (as for the engines' sky boxes in test_engine_assets.py)."""

from __future__ import annotations

import base64
import io
import zipfile
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from cli_runs import tour_cli as cli
from scene_models import psnr
from test_engine_assets import EARTH, clean, every_single_mistake_is_reported_and_fixed
from tour import faceio, seams
from tour import geometry as g

TOOL = Path(__file__).resolve().parent / "vendor" / "krpano-js-tools" / "index.umd.js"
#: The tool renders faces 0 and 3 in two workers and chains the other four
#: only on Windows (its U(): "win32"/"win64" in navigator.userAgent); on
#: macOS it renders all six at once, and elsewhere it never finishes. So the
#: page says it is a Mac.
MAC = ("Mozilla/5.0 (Macintosh; Intel Mac OS X 10_15_7) AppleWebKit/537.36 "
       "(KHTML, like Gecko) Chrome/120.0 Safari/537.36")
CUT = """async () => {
    const blob = await (await fetch('earth.jpg')).blob();
    const file = new File([blob], 'earth.jpg', {type: 'image/jpeg'});
    const late = new Promise((_, no) => setTimeout(() => no(new Error(
        'the tool gave no cube in 120 s')), 120000));
    const r = await Promise.race([new KrpanoTool().makeCubeAndTiles(file), late]);
    const bytes = new Uint8Array(await r.content.arrayBuffer());
    let s = '';
    for (let i = 0; i < bytes.length; i += 0x8000)
        s += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
    return {zip: btoa(s), scene: r.code.scene, levels: r.code.tileImage,
            short: r.code.shortTileImage};
}"""

pytestmark = [pytest.mark.slow,
              pytest.mark.skipif(not EARTH.exists(), reason="needs Debian's assimp-testmodels")]


@pytest.fixture(scope="module")
def site(tmp_path_factory) -> Path:
    """The tool's krpano tour of the Earth (4096 px wide: two tile levels):
    panos/…/pano_%s.jpg and the tiles; tour.xml, its <scene> code as it gives
    it (the six faces), inside <krpano>; levels.xml and short.xml, the same
    scene with the <image> the tool gives for its tiles, in its <level> and
    its multires="512,640,1280" forms."""
    from test_formats_viewers import http_folder
    from web_pages import chromium

    folder = tmp_path_factory.mktemp("krpano-tool")
    page_dir = folder / "page"
    page_dir.mkdir()
    (page_dir / "index.umd.js").write_bytes(TOOL.read_bytes())
    (page_dir / "index.html").write_text('<!doctype html><script src="index.umd.js"></script>')
    Image.open(EARTH).convert("RGB").resize((4096, 2048), Image.LANCZOS).save(
        page_dir / "earth.jpg", quality=95)
    with http_folder(page_dir) as base, chromium() as browser:
        page = browser.new_page(user_agent=MAC)
        page.goto(base + "index.html")
        out = page.evaluate(CUT)
    out_dir = folder / "site"
    (out_dir / "panos").mkdir(parents=True)
    zipfile.ZipFile(io.BytesIO(base64.b64decode(out["zip"]))).extractall(out_dir / "panos")
    assert 'cube url="panos/' in out["scene"] and "%s" in out["scene"]
    for name, image in (("tour", None), ("levels", out["levels"]), ("short", out["short"])):
        scene = out["scene"]
        if image is not None:
            start, end = scene.index("<image"), scene.index("</image>") + len("</image>")
            scene = scene[:start] + image.strip() + scene[end:]
        (out_dir / f"{name}.xml").write_text(f'<krpano version="1.21">\n{scene}\n</krpano>\n')
    assert "<level " in (out_dir / "levels.xml").read_text()
    assert 'multires="512,640,1280"' in (out_dir / "short.xml").read_text()
    return out_dir


def faces(site: Path) -> dict:
    """The tool's six faces, by krpano's letters."""
    (tiles,) = (site / "panos").iterdir()
    return {k: np.asarray(Image.open(tiles / f"pano_{k}.jpg").convert("RGB")) for k in "lfrbud"}


def imported(site: Path, name: str, folder: Path):
    """The cube `tour import` reads from the tool's ``name``.xml, validated."""
    import tour

    folder.mkdir()
    r = cli("import", site / f"{name}.xml", "-o", folder / "t.yaml")
    assert r.returncode == 0, r.stderr
    r = cli("validate", folder / "t.yaml")
    assert (r.returncode, r.stderr) == (0, ""), r.stderr
    t = tour.load(folder / "t.yaml")
    return t.nodes[t.start].load_cube()


@pytest.mark.parametrize("name", ["tour", "levels"])
def test_the_tools_tour_imports_as_our_own_cube_of_the_same_panorama(site, tmp_path, name):
    # its six faces, and its largest tile level put together from its tiles
    theirs = imported(site, name, tmp_path / "t")
    n = theirs.size
    assert n == (1280 if name == "levels" else 2048)
    pano = site.parent / "page" / "earth.jpg"
    r = cli("convert", pano, "-o", tmp_path / "{face}.png", "--size", str(n))
    assert r.returncode == 0, r.stderr
    ours = faceio.load_cube(str(tmp_path / "{face}.png"))
    for f in g.FACES:
        assert psnr(theirs.faces[f], ours.faces[f]) >= 38, f
    # a turn or a mirror of any face would show: these scores could fail
    for f in ("px", "pz"):
        assert psnr(theirs.faces[f], np.rot90(ours.faces[f])) < 25
        assert psnr(theirs.faces[f], ours.faces[f][:, ::-1]) < 25


def test_both_forms_of_the_tools_multires_image_read_the_same_tiles(site, tmp_path):
    levels = imported(site, "levels", tmp_path / "levels")
    short = imported(site, "short", tmp_path / "short")
    assert all(np.array_equal(levels.faces[f], short.faces[f]) for f in g.FACES)


def test_the_tools_faces_meet_in_krpanos_convention_and_every_mistake_is_reported(site):
    import cv2

    small = {k: cv2.resize(a, (64, 64), interpolation=cv2.INTER_AREA)
             for k, a in faces(site).items()}
    s = faceio.Sources(small, {k: f"pano_{k}.jpg" for k in small}, "krpano",
                       [site / f"pano_{k}.jpg" for k in small])
    assert not seams.score(s.cube().faces).disagreeing()
    assert clean(s)
    assert seams.score(s.cube("ours").faces).disagreeing()
    assert every_single_mistake_is_reported_and_fixed(s) == []
