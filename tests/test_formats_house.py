"""The demo house (tours/house.yaml, read only: 46 cube nodes of 1024-pixel
JPEG faces, and the dollhouse, which no web format holds) through each of
the four web formats and back (issue 13): export then import gives back the
same graph, positions, link bearings (within 0.5°, as the hotspots the
export wrote are) and faces (≥ 40 dB: every face is a JPEG re-encoded), and
import then export (the format's tour read in and written out again) gives
back the same. One export of each format, shared by its assertions; slow."""

from __future__ import annotations

import math

import numpy as np
import pytest

from test_formats import aligned, frame_bearing
from tour.formats import cubes_only, export_tour, import_tour, module
from tour.tourfile import load

HOUSE = "tours/house.yaml"
WEB = ("pannellum", "marzipano", "krpano", "psv")
#: Formats that keep our positions and yaw offsets; the others have them solved.
KEEPS_POSITIONS = ("krpano", "psv")


@pytest.fixture(scope="module")
def house():
    """The demo as the web formats can hold it: without its dollhouse (an
    object node, which each export leaves out and says so)."""
    return cubes_only(load(HOUSE), "a web format")


@pytest.fixture(scope="module")
def trips(tmp_path_factory, request):
    """Per format: the demo exported and imported (``back``), that exported
    and imported again (``again``), the import's report of solved positions.
    The four formats' trips run two at a time (the exports wait on fsync and
    Pillow lets go of the GIL), only those of the tests selected; each
    export removed once imported (the import copies what it keeps)."""
    import shutil
    from concurrent.futures import ThreadPoolExecutor

    root = tmp_path_factory.mktemp("house-trips")

    def trip(fmt: str):
        site = export_tour(HOUSE, fmt, root / fmt)
        # the link hotspots as the export wrote them (krpano and PSV keep
        # positions too, which import then takes instead)
        hotspots = [(s.id, h.target, h.yaw) for s in module(fmt, False).read(site).scenes
                    for h in s.hotspots]
        back, report = import_tour(site, root / f"{fmt}.yaml")
        shutil.rmtree(site)
        site = export_tour(back, fmt, root / f"{fmt}-again")
        again, _ = import_tour(site, root / f"{fmt}-again.yaml")
        shutil.rmtree(site)
        return load(back), load(again), report, hotspots

    with ThreadPoolExecutor(2) as pool:
        wanted = {item.callspec.params["fmt"] for item in request.session.items
                  if item.module is request.module and hasattr(item, "callspec")}
        made = {fmt: pool.submit(trip, fmt) for fmt in WEB if fmt in wanted}
        yield lambda fmt: made[fmt].result()


def psnr(a: np.ndarray, b: np.ndarray) -> float:
    """PSNR of two 8-bit faces in dB (inf when equal)."""
    assert a.shape == b.shape and a.dtype == b.dtype == np.uint8, (a.shape, b.shape, a.dtype)
    d = a.astype(np.int16) - b
    mse = float(np.mean(d.astype(np.int32) ** 2))
    return math.inf if mse == 0 else 10 * math.log10(255.0 ** 2 / mse)


def same_graph(a, b, fmt: str, tolerance: float) -> float:
    """Same nodes, start, links and positions (kept exactly or, solved,
    within ``tolerance`` after the best rigid alignment); the largest link
    bearing difference, degrees."""
    # (Marzipano has no start but its first scene: the export writes it first)
    assert sorted(b.nodes) == sorted(a.nodes) and b.start == a.start, fmt
    # the same links from each node (their order aside)
    assert {n: set(v) for n, v in b.adjacency().items()} == \
           {n: set(v) for n, v in a.adjacency().items()}, fmt
    pa = {n: (v.x, v.y) for n, v in a.nodes.items()}
    pb = {n: (v.x, v.y) for n, v in b.nodes.items()}
    if fmt in KEEPS_POSITIONS:
        assert pb == pa, fmt
        assert {n: v.yaw_offset for n, v in b.nodes.items()} == \
               {n: v.yaw_offset for n, v in a.nodes.items()}, fmt
    else:
        assert aligned(pa, pb) < tolerance, fmt
    return max(abs((frame_bearing(b, i, j) - frame_bearing(a, i, j) + 180) % 360 - 180)
               for i in a.nodes for j in a.neighbours(i))


@pytest.mark.slow
@pytest.mark.parametrize("fmt", WEB)
def test_the_demo_house_through_each_web_format_and_back(house, trips, fmt):
    back, again, report, hotspots = trips(fmt)
    # every link's hotspot in the export points along the link
    assert len(hotspots) == sum(len(house.neighbours(n)) for n in house.nodes)
    assert max(abs((yaw - frame_bearing(house, n, target) + 180) % 360 - 180)
               for n, target, yaw in hotspots) < 0.5, fmt
    assert (len(report) == len(back.nodes)) == (fmt not in KEEPS_POSITIONS)
    # where positions were solved, each node's hotspots agree with them
    residuals = [float(line.split("within ")[1].split("°")[0]) for line in report]
    assert max(residuals, default=0.0) < 0.5, report
    # export then import: the demo; import then export: the format's tour again
    assert same_graph(house, back, fmt, tolerance=0.2) < 0.5
    assert same_graph(back, again, fmt, tolerance=1e-3) < 0.5
    worst = {"export-import": math.inf, "import-export": math.inf}
    for nid in house.nodes:
        ours, b, c = (t.nodes[nid].load_cube().faces for t in (house, back, again))
        for f in ours:
            worst["export-import"] = min(worst["export-import"], psnr(ours[f], b[f]))
            worst["import-export"] = min(worst["import-export"], psnr(b[f], c[f]))
    assert min(worst.values()) >= 40, (fmt, worst)
