"""`tour bake --object`: an object node's frames are the model seen from the
orbit the node describes (equal to a direct VTK render from a camera worked
out here from the documented pan and tilt, ≥ 35 dB across the grid), a 3D
point lands where tour.orbit projects it in every frame, the cut leaves out
what is above it, and a re-run renders only what is missing or changed."""

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import vtk

import tour
from scene_models import (_coloured, boxes_obj, psnr, walls_boxes, walls_model,
                          write_vtp)
from tour import orbit
from tour.bake.objects import ROOM_SPACING, bake_object, room_of
from tour.images import read_image

SIZE = (160, 120)
#: the marker: a small red sphere, and a green one across the centre from it
#: at the same height (never in line with it from a tilted camera)
MARKER = np.array([0.6, 0.3, 0.4])
MARKER_RADIUS = 0.04


def rendered(out) -> list[tuple[str, str]]:
    log = Path(out) / "bake.log"
    return [tuple(line.split()[1:3]) for line in log.read_text().splitlines()] if log.exists() else []


@pytest.fixture(scope="module")
def walls(tmp_path_factory):
    return walls_model(tmp_path_factory.mktemp("scene") / "walls.obj")


@pytest.fixture(scope="module")
def marker(tmp_path_factory):
    append = vtk.vtkAppendPolyData()
    for centre, radius, rgb in ((MARKER, MARKER_RADIUS, (255, 0, 0)),
                                ((-0.5, -0.4, 0.4), 0.1, (0, 200, 0))):
        s = vtk.vtkSphereSource()
        s.SetCenter(*centre)
        s.SetRadius(radius)
        s.SetThetaResolution(32)
        s.SetPhiResolution(32)
        append.AddInputData(_coloured(s, rgb))
    append.Update()
    return write_vtp(append.GetOutput(), tmp_path_factory.mktemp("marker") / "marker.vtp")


@pytest.fixture(scope="module")
def baked_walls(walls, tmp_path_factory):
    out = tmp_path_factory.mktemp("walls-object")
    path = bake_object(walls, out, "doll", columns=8, rows=3, tilt=(60, -20), size=SIZE,
                       cut=2.0, workers=1, progress=False)
    return out, tour.load(path).nodes["doll"]


def documented_camera(node, column, row):
    """The camera of frame (column, row) as the docs state it, worked out
    independently of tour.orbit: pan clockwise from north, tilt down from
    above, the eye `distance` back from the centre along the view."""
    o = node.object
    pan = math.radians(o.pan[0] + column * o.pan[1])
    tilt = math.radians(o.tilt[0] + row * o.tilt[1])
    forward = np.array([math.sin(pan) * math.cos(tilt), math.cos(pan) * math.cos(tilt),
                        -math.sin(tilt)])
    up = np.array([math.sin(pan) * math.sin(tilt), math.cos(pan) * math.sin(tilt),
                   math.cos(tilt)])
    return np.array(o.center) - o.distance * forward, forward, up


def test_the_tour_file_holds_the_object_node(baked_walls):
    out, node = baked_walls
    o = node.object
    assert node.kind == "object"
    assert (o.columns, o.rows, o.pan, o.tilt) == (8, 3, (0.0, 45.0), (60.0, -40.0))
    assert o.center == pytest.approx((4.0, 2.0, 0.9))
    assert sorted(p.name for p in (out / "objects" / "doll").iterdir()) == sorted(
        f"{r}_{c}.jpg" for r in range(3) for c in range(8))


@pytest.mark.parametrize("column,row", [(0, 0), (3, 1), (7, 2), (5, 0), (2, 2)])
def test_a_frame_equals_a_direct_render_from_the_documented_camera(walls, baked_walls, column, row):
    from tour.renderers.vtk import VTKRenderer

    _, node = baked_walls
    r = VTKRenderer(walls)
    try:
        r.cut_above(2.0)
        eye, forward, up = documented_camera(node, column, row)
        direct = r.view(eye, forward, up, node.object.fov, SIZE)
    finally:
        r.close()
    frame = read_image(node.object.path(column, row))
    assert frame.shape == (SIZE[1], SIZE[0], 3)
    assert psnr(direct, frame) >= 35, psnr(direct, frame)


@pytest.mark.parametrize("column,row", [(0, 0), (3, 1)])
def test_the_cut_leaves_out_what_is_above_it(baked_walls, tmp_path, column, row):
    """Seen from above, the model cut at 2 m looks as a model built only of
    what lies below 2 m (its walls end there), not as the whole model."""
    from tour.renderers.vtk import VTKRenderer

    _, node = baked_walls
    frame = read_image(node.object.path(column, row))
    low = boxes_obj([b[:5] + (min(b[5], 2.0),) for b in walls_boxes() if b[4] < 2.0],
                    tmp_path / "low.obj")
    seen = {}
    for name, model in (("low", low), ("whole", walls_model(tmp_path / "whole.obj"))):
        r = VTKRenderer(model)
        try:
            seen[name] = psnr(r.view(*documented_camera(node, column, row), node.object.fov,
                                     SIZE), frame)
        finally:
            r.close()
    # (the cut walls are open at the top where the low model's are capped: 27 dB)
    assert seen["low"] >= 27 and seen["whole"] < seen["low"] - 6, seen


def red_centre(image, near=None):
    """Centre of the red pixels (within 15 px of ``near`` if given: the
    POV-Ray scene has other reddish markers)."""
    r, g, b = (image[..., i].astype(int) for i in range(3))
    red = (r > 60) & (r > 2 * g) & (r > 2 * b) if near is None else \
        (r > g + 50) & (r > b + 50) & (np.abs(g - b) < 30)   # not orange, not pink
    ys, xs = np.nonzero(red)
    if near is not None:
        keep = np.hypot(xs - near[0], ys - near[1]) < 15
        xs, ys = xs[keep], ys[keep]
    assert len(xs) >= 3, "the red marker is not in the frame"
    return xs.mean(), ys.mean()


def test_a_3d_point_lands_where_orbit_projects_it_in_every_frame(marker, tmp_path):
    path = bake_object(marker, tmp_path, "m", columns=12, rows=3, tilt=(60, -20),
                       size=(240, 180), workers=1, progress=False)
    node = tour.load(path).nodes["m"]
    worst = 0.0
    for row in range(3):
        for column in range(12):
            seen = red_centre(read_image(node.object.path(column, row)))
            x, y = orbit.project(node.object, column, row, (240, 180), MARKER)
            worst = max(worst, math.hypot(seen[0] - x, seen[1] - y))
    assert worst <= 2.0, worst


def test_a_rerun_renders_only_what_is_missing_or_changed(walls, tmp_path):
    args = dict(columns=4, rows=2, tilt=(45, 0), size=(64, 48), workers=1, progress=False)
    bake_object(walls, tmp_path, "d", **args)
    assert len(rendered(tmp_path)) == 8
    bake_object(walls, tmp_path, "d", **args)
    assert len(rendered(tmp_path)) == 8                     # all done already
    (tmp_path / "objects" / "d" / "1_2.jpg").unlink()
    bake_object(walls, tmp_path, "d", **args)
    assert rendered(tmp_path)[8:] == [("d", "1_2")]
    bake_object(walls, tmp_path, "d", **dict(args, columns=2))
    # a changed grid: new cameras, and the frames beyond it are gone
    assert sorted(p.name for p in (tmp_path / "objects" / "d").iterdir()) == \
        ["0_0.jpg", "0_1.jpg", "1_0.jpg", "1_1.jpg"]
    assert tour.load(tmp_path / "tour.yaml").nodes["d"].object.columns == 2


def test_added_to_a_tour_it_links_the_start_and_has_a_hotspot_per_room(walls, tmp_path):
    from tour.bake import bake

    path = bake(walls, tmp_path, grid=1.5, size=16, workers=1, progress=False)
    before = tour.load(path)
    bake_object(walls, tmp_path, "doll", columns=4, rows=1, tilt=(50, 50), size=(64, 48),
                cut=2.0, workers=1, progress=False)
    t = tour.load(path)
    node = t.nodes["doll"]
    assert set(t.nodes) == set(before.nodes) | {"doll"}
    assert t.neighbours(t.start)[-1] == "doll" and t.neighbours("doll") == [t.start]
    targets = [h.target for h in node.object.hotspots]
    assert targets and set(targets) <= set(before.nodes)
    points = np.array([h.point for h in node.object.hotspots])
    gaps = [np.hypot(*(a - b)[:2]) for i, a in enumerate(points) for b in points[i + 1:]]
    assert min(gaps) >= ROOM_SPACING
    # both rooms of the walls model (x < 4 and x > 4) have one
    assert {p[0] < 4 for p in points} == {True, False}
    from tour.validate import validate

    assert [p for p in validate(path) if "doll" in p] == []


def test_a_pov_ray_scene_bakes_frames_from_the_orbit(tmp_path):
    """Every back-end takes a general camera: POV-Ray's frames show the marker
    spheres where tour.orbit projects them (here the +x marker, red)."""
    from scene_models import EYE, MARKER_DISTANCE, marker_pov

    scene = marker_pov(tmp_path / "m.pov")
    path = bake_object(scene, tmp_path / "o", "m", center=tuple(EYE), radius=12.0,
                       columns=4, rows=1, tilt=(20, 20), size=(320, 240), workers=1,
                       progress=False)
    node = tour.load(path).nodes["m"]
    red = EYE + MARKER_DISTANCE * np.array([1.0, 0.0, 0.0])
    for column in range(4):   # seen from the south, west, north and east
        x, y = orbit.project(node.object, column, 0, (320, 240), red)
        seen = red_centre(read_image(node.object.path(column, 0)), near=(x, y))
        assert math.hypot(seen[0] - x, seen[1] - y) <= 2.0, (column, seen, (x, y))


@pytest.mark.parametrize("args,message", [
    (["--object", "d", "--grid", "1"], "leave out --tour and --grid"),
    (["--object", "d", "--cut", "-9"], "lies below the whole model"),
    (["--object", "d", "--radius", "0"], "--radius must be a positive"),
    (["--object", "../d"], "--object '../d'"),
    (["--object", "d", "--renderer", "povray"], "cannot read a .obj"),
    (["--grid", "1", "--size", "64x32"], "faces are square"),
    (["--object", "d", "--size", "0"], "--size must be a positive frame size"),
    # radiance reads OBJ models (through obj2rad) but measures no bounding box
    (["--object", "d", "--renderer", "radiance"], "give --center X Y Z and --radius R"),
])
def test_bad_object_bakes_are_one_line_and_exit_2(walls, tmp_path, args, message):
    r = subprocess.run([sys.executable, "-m", "tour", "bake", walls, "-o", str(tmp_path / "o"),
                        *args], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2, r.stderr
    assert r.stderr.count("\n") == 1 and message in r.stderr, r.stderr
    assert not (tmp_path / "o").exists()


def test_a_storey_cut_above_its_floor_has_hotspots_for_that_storey_only(walls, tmp_path):
    from viewer_tours import write_tour

    path = write_tour(tmp_path / "t", n=16, two_floors=True)   # d upstairs (z 3)
    bake_object(walls, tmp_path / "out", "upper", columns=2, rows=1, tilt=(50, 50),
                size=(32, 24), cut=4.5, tour_file=path, workers=1, progress=False)
    node = tour.load(path).nodes["upper"]
    assert node.floor == "upper"
    assert [h.target for h in node.object.hotspots] == ["d"]
    bake_object(walls, tmp_path / "out", "ground", columns=2, rows=1, tilt=(50, 50),
                size=(32, 24), cut=2.0, tour_file=path, workers=1, progress=False)
    node = tour.load(path).nodes["ground"]
    assert node.floor == "ground"
    assert [h.target for h in node.object.hotspots] == ["a", "b", "c"]


def test_with_room_titles_each_room_gets_one_hotspot_at_its_middle_node(walls, tmp_path):
    from tour.bake import bake
    from tour.tourfile import save

    path = bake(walls, tmp_path, grid=1.5, size=16, workers=1, progress=False)
    t = tour.load(path)
    for i, n in enumerate(t.nodes.values()):  # two rooms, numbered as the bake titles them
        n.title = f"{'West' if n.x < 4 else 'East'} {i + 1}"
    save(t, path)
    bake_object(walls, tmp_path, "doll", columns=4, rows=1, tilt=(50, 50), size=(64, 48),
                cut=2.0, workers=1, progress=False)
    t = tour.load(path)
    spots = t.nodes["doll"].object.hotspots
    assert sorted(room_of(t.nodes[h.target].title) for h in spots) == ["East", "West"]
    assert sorted(h.title for h in spots) == ["East", "West"]  # labelled by the room
    for h in spots:
        room = [n for n in t.nodes.values()
                if room_of(n.title) == room_of(t.nodes[h.target].title)]
        middle = np.mean([(n.x, n.y) for n in room], axis=0)
        nearest = min(np.hypot(n.x - middle[0], n.y - middle[1]) for n in room)
        here = t.nodes[h.target]
        assert np.hypot(here.x - middle[0], here.y - middle[1]) == nearest
