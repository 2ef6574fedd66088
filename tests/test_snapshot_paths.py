"""`tour snapshot`'s paths in this process (so mutation testing sees them):
the flight's frame (``--toward``/``--at``), an object node's frame
(``--frame C,R``), exposure passed on to both, the one scene ``--all``
shares, and every refusal's exact line, each checked against what it
changes in the image written: the flight's frame is the viewer's own
``frame_toward``, a frame is the frame's own picture, exposure is the same
frame of a tour whose faces were exposed by 2**EV beforehand."""

import dataclasses
import importlib
import shutil

import numpy as np
import pytest
from PIL import Image

import tour
from depth_rooms import room_tour
from object_tours import decode as frame_shown
from object_tours import frame_image, write_object_tour
from tour import TourError
from tour.images import read_image, srgb_decode, srgb_encode
from tour.tourfile import load, save
from tour.viewer.flight import frame_toward
from tours import make_tour, node_of

s = importlib.import_module("tour.export.snapshot")

SIZE = (64, 48)
LOOK = {"yaw": 70.0, "pitch": -5.0, "fov": 80.0}


@pytest.fixture(scope="module")
def room(tmp_path_factory):
    """Nodes a (the start), b and c of the traced box room, with depth."""
    return room_tour(tmp_path_factory.mktemp("room"), n=64)


@pytest.fixture(scope="module")
def bright(tmp_path_factory, room):
    """The room with every face exposed by +1 EV (in linear light) beforehand."""
    folder = tmp_path_factory.mktemp("bright")
    shutil.copytree(room.parent, folder, dirs_exist_ok=True)
    for png in folder.rglob("*.png"):
        a = np.asarray(Image.open(png).convert("RGB"))
        lit = np.clip(srgb_decode(a) * np.float32(2.0), 0, 1)
        Image.fromarray(np.rint(srgb_encode(lit) * 255).astype(np.uint8)).save(png)
    return folder / room.name


@pytest.fixture(scope="module")
def objects(tmp_path_factory):
    """The four-node test house and an object node "obj" (initial frame (0, 1))
    whose 64×48 frames tell their (column, row), with its hotspots (which a
    snapshot without --overlays leaves out: a frame's picture is the frame's
    file pixel for pixel)."""
    return write_object_tour(tmp_path_factory.mktemp("obj"), size=SIZE, faces=32)


def flight(path, node, toward, at, look=LOOK, overlays=False):
    """The viewer's own frame of the flight (not through snapshot.py's functions)."""
    t = load(path)
    with s.offscreen_viewer(t, SIZE, node, overlays, transition="fly") as v:
        v.look(**look)
        return frame_toward(v, toward, at)


def still(path, node, look=LOOK):
    t = load(path)
    with s.offscreen_viewer(t, SIZE, node) as v:
        v.look(**look)
        v.settle()
        return v.screenshot()


def message(call, *args, **kwargs) -> str:
    with pytest.raises(TourError) as caught:
        call(*args, **kwargs)
    return str(caught.value)


# --- --toward / --at ---------------------------------------------------------

def test_a_flight_s_frame_is_the_viewer_s_and_neither_end(room, tmp_path):
    want = flight(room, "b", "a", 0.3)
    ends = still(room, "b"), still(room, "a")
    assert not np.array_equal(want, ends[0]) and not np.array_equal(want, ends[1])
    shot = tour.snapshot(room, node="b", toward="a", at=0.3, size=SIZE, **LOOK)
    assert np.array_equal(shot, want)
    out = tmp_path / "new" / "deep" / "fly.png"
    written = s.snapshot_command(room, out, node="b", toward="a", at=0.3, view=LOOK, size=SIZE)
    assert written == [out] and np.array_equal(read_image(out), want)
    # into a folder that exists now
    again = s.snapshot_command(room, out.with_name("again.png"), node="b", toward="a", at=0.3,
                               view=dict(LOOK), size=SIZE)
    assert again == [out.with_name("again.png")] and np.array_equal(read_image(again[0]), want)


def test_the_flight_starts_at_the_start_node_by_default_and_half_way(room, tmp_path):
    want = flight(room, "a", "c", 0.5)
    assert not np.array_equal(want, flight(room, "a", "c", 0.3))
    assert np.array_equal(tour.snapshot(room, toward="c", size=SIZE, **LOOK), want)
    (out,) = s.snapshot_command(room, tmp_path / "mid.png", toward="c", view=LOOK, size=SIZE)
    assert np.array_equal(read_image(out), want)


def test_a_flight_s_frame_is_the_fly_transition_s_not_the_fade_s(room):
    fly = flight(room, "b", "a", 0.5)
    a, b = still(room, "a").astype(float), still(room, "b").astype(float)
    fade = np.rint(0.5 * a + 0.5 * b)
    assert np.abs(fly - fade).mean() > 3
    assert np.array_equal(tour.snapshot(room, node="b", toward="a", size=SIZE, **LOOK), fly)


def test_exposure_changes_the_flight_s_frame_as_2_to_the_ev_would(room, bright, tmp_path):
    want = flight(bright, "b", "a", 0.3)
    assert not np.array_equal(want, flight(room, "b", "a", 0.3))
    shot = tour.snapshot(room, node="b", toward="a", at=0.3, size=SIZE, exposure=1.0, **LOOK)
    assert np.array_equal(shot, want)
    (out,) = s.snapshot_command(room, tmp_path / "lit.png", node="b", toward="a", at=0.3,
                                view=LOOK, size=SIZE, exposure=1.0)
    assert np.array_equal(read_image(out), want)


def test_overlays_are_drawn_on_the_flight_s_frame(room, tmp_path):
    want = flight(room, "b", "a", 0.3, overlays=True)
    assert not np.array_equal(want, flight(room, "b", "a", 0.3))
    (out,) = s.snapshot_command(room, tmp_path / "o.png", node="b", toward="a", at=0.3,
                                view=LOOK, size=SIZE, overlays=True)
    assert np.array_equal(read_image(out), want)


def test_a_flight_away_from_the_start_never_reads_the_start_s_faces(room, tmp_path):
    folder = tmp_path / "t"
    shutil.copytree(room.parent, folder)
    (folder / "a" / "py.png").unlink()
    path = folder / room.name
    want = flight(room, "b", "c", 0.4)
    assert np.array_equal(tour.snapshot(path, node="b", toward="c", at=0.4, size=SIZE, **LOOK),
                          want)
    # and a still of another node neither
    assert np.array_equal(tour.snapshot(path, node="c", size=SIZE, **LOOK), still(room, "c"))


def test_a_flight_toward_a_node_that_cannot_be_read_is_one_line(room, tmp_path):
    folder = tmp_path / "t"
    shutil.copytree(room.parent, folder)
    (folder / "c" / "px.png").unlink()
    text = message(s.snapshot_command, folder / room.name, tmp_path / "x.png", node="a",
                   toward="c", view=LOOK, size=SIZE)
    assert text.startswith("node c: cannot go to c: ") and "px.png" in text, text
    assert "\n" not in text and not (tmp_path / "x.png").exists()


@pytest.mark.parametrize("at, shown", [(1.5, "1.5"), (-0.25, "-0.25"), (float("nan"), "nan"),
                                       (2.0, "2")])
def test_at_outside_0_to_1_is_refused_in_one_line(room, tmp_path, at, shown):
    want = (f"--at {shown} is outside 0..1 (0: at b, 1: at a); choose one inside")
    assert message(tour.snapshot, room, node="b", toward="a", at=at, size=SIZE) == want
    assert message(s.snapshot_command, room, tmp_path / "x.png", node="b", toward="a", at=at,
                   size=SIZE) == want
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("projection", ["fisheye", "equirect", "cross"])
def test_toward_with_another_projection_is_refused(room, tmp_path, projection):
    want = (f"--toward draws a flight's frame as the viewer does: a rectilinear view, not "
            f"{projection}; leave out --projection")
    assert message(tour.snapshot, room, node="b", toward="a", projection=projection,
                   size=SIZE) == want
    assert message(s.snapshot_command, room, tmp_path / "x.png", node="b", toward="a",
                   projection=projection, size=SIZE) == want
    assert list(tmp_path.iterdir()) == []


def test_toward_with_all_is_refused(room, tmp_path):
    assert message(s.snapshot_command, room, tmp_path / "all", every=True, toward="a",
                   size=SIZE) == "--toward draws one flight's frame: give --node, not --all"
    assert list(tmp_path.iterdir()) == []


# --- --frame C,R at object nodes -----------------------------------------------

def test_a_frame_is_that_frame_s_picture(objects, tmp_path):
    shot = tour.snapshot(objects, node="obj", frame=(2, 1), size=SIZE)
    assert np.array_equal(shot, frame_image(2, 1, SIZE))
    out = tmp_path / "f" / "obj.png"
    assert s.snapshot_command(objects, out, node="obj", frame=(2, 1), size=SIZE) == [out]
    assert np.array_equal(read_image(out), frame_image(2, 1, SIZE))
    (other,) = s.snapshot_command(objects, tmp_path / "g.png", node="obj", frame=[5, 2],
                                  size=SIZE)
    assert frame_shown(read_image(other)) == (5, 2)
    assert not np.array_equal(read_image(other), read_image(out))


def test_an_object_node_s_hotspots_are_drawn_only_with_overlays(objects):
    # as at a cube node: --overlays adds the hotspots, without it the frame's own picture
    path = objects
    assert load(path).nodes["obj"].object.hotspots
    bare = tour.snapshot(path, node="obj", frame=(2, 1), size=SIZE)
    assert np.array_equal(bare, frame_image(2, 1, SIZE))
    drawn = tour.snapshot(path, node="obj", frame=(2, 1), size=SIZE, overlays=True)
    assert (np.abs(drawn.astype(int) - bare).max(-1) > 40).mean() > 0.005


def test_without_frame_the_node_s_initial_frame(objects, tmp_path):
    assert np.array_equal(tour.snapshot(objects, node="obj", size=SIZE), frame_image(0, 1, SIZE))
    (out,) = s.snapshot_command(objects, tmp_path / "i.png", node="obj", size=SIZE)
    assert np.array_equal(read_image(out), frame_image(0, 1, SIZE))


def test_all_shows_the_object_node_at_its_initial_frame(objects, tmp_path):
    written = s.snapshot_command(objects, tmp_path / "all", every=True, size=SIZE)
    assert [p.name for p in written] == ["a.png", "b.png", "c.png", "d.png", "obj.png"]
    assert np.array_equal(read_image(written[-1]), frame_image(0, 1, SIZE))


def test_frame_with_all_is_refused(objects, tmp_path):
    assert message(s.snapshot_command, objects, tmp_path / "all", every=True, frame=(2, 1),
                   size=SIZE) == "--frame picks a frame of one object node: give --node, not --all"
    assert list(tmp_path.iterdir()) == []


def test_frame_at_a_cube_node_is_refused(objects, tmp_path):
    want = "node b is a cube node: --frame picks a frame of an object node; leave it out"
    assert message(tour.snapshot, objects, node="b", frame=(2, 1), size=SIZE) == want
    assert message(s.snapshot_command, objects, tmp_path / "x.png", node="b", frame=(2, 1),
                   size=SIZE) == want
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("projection", ["fisheye", "equirect", "cross"])
def test_an_object_node_has_no_cube_to_project(objects, tmp_path, projection):
    want = (f"node obj is an object node: it has frames, not a cube to project as {projection}; "
            "use --projection rectilinear (and --frame C,R)")
    assert message(tour.snapshot, objects, node="obj", projection=projection, size=SIZE) == want
    assert message(s.snapshot_command, objects, tmp_path / "x.png", node="obj",
                   projection=projection, size=SIZE) == want
    assert list(tmp_path.iterdir()) == []


def test_all_stops_at_an_object_node_whose_frame_cannot_be_read(objects, tmp_path):
    folder = tmp_path / "t"
    shutil.copytree(objects.parent, folder)
    (folder / "obj" / "1_00.png").unlink()
    text = message(s.snapshot_command, folder / objects.name, tmp_path / "all", every=True,
                   size=SIZE)
    assert text.startswith("node obj: ") and "1_00.png" in text and "cannot go to" not in text, text
    assert "\n" not in text
    assert sorted(p.name for p in (tmp_path / "all").iterdir()) == ["a.png", "b.png", "c.png",
                                                                   "d.png"]


# --- the one scene --all shares ------------------------------------------------

@pytest.fixture
def scenes(monkeypatch):
    """The nodes each offscreen scene made opened at, in order."""
    import tour.viewer as viewer

    made = []

    class Counted(viewer.Viewer):
        def __init__(self, *args, **kwargs):
            made.append(kwargs.get("node"))
            super().__init__(*args, **kwargs)

    monkeypatch.setattr(viewer, "Viewer", Counted)
    return made


def test_all_makes_one_scene_at_the_first_node_for_every_rectilinear_view(tmp_path, scenes):
    path = make_tour(tmp_path / "t", count=3, n=32)
    t = load(path)
    written = s.snapshot_command(path, tmp_path / "all", every=True, size=SIZE, view={"yaw": 20.0})
    assert scenes == ["n0"]
    for k, p in enumerate(written):
        assert node_of(read_image(p)) == k
    # two nodes are "more than one" too
    two = make_tour(tmp_path / "two", count=2, n=32)
    scenes.clear()
    s.snapshot_command(two, tmp_path / "two-all", every=True, size=SIZE)
    assert scenes == ["n0"]
    # the other projections need no scene
    scenes.clear()
    s.snapshot_command(path, tmp_path / "domes", every=True, size=SIZE, projection="fisheye")
    assert scenes == []
    # nor does one view need a second
    s.snapshot_command(path, tmp_path / "one.png", node="n1", size=SIZE)
    assert scenes == ["n1"]
    assert t.start == "n0"


def test_all_opens_its_scene_at_the_first_node_not_the_start(tmp_path):
    path = make_tour(tmp_path / "t", count=3, n=32)
    t = load(path)
    save(dataclasses.replace(t, start="n2"), path)
    (tmp_path / "t" / "n2" / "py.png").unlink()
    text = message(s.snapshot_command, path, tmp_path / "all", every=True, size=SIZE)
    assert text.startswith("node n2: ") and "py.png" in text and text.count("node n2") == 1, text
    # the nodes before it are written, each as its own snapshot
    assert sorted(p.name for p in (tmp_path / "all").iterdir()) == ["n0.png", "n1.png"]
    for k in (0, 1):
        assert node_of(read_image(tmp_path / "all" / f"n{k}.png")) == k


def test_all_writes_the_nodes_before_one_that_cannot_be_read(tmp_path):
    path = make_tour(tmp_path / "t", count=3, n=32)
    (tmp_path / "t" / "n1" / "py.png").unlink()
    text = message(s.snapshot_command, path, tmp_path / "all", every=True, size=SIZE)
    assert text.startswith("node n1: ") and "py.png" in text
    assert [p.name for p in (tmp_path / "all").iterdir()] == ["n0.png"]


def test_all_says_why_the_viewer_could_not_show_a_node_whose_files_read_well(tmp_path, monkeypatch):
    # The viewer's own decode fails (memory running out, a file changed
    # between two reads), reproduced by failing it for n1: the files read
    # well, so the line is the viewer's reason, with the node named.
    from tour.viewer.cache import FaceCache

    path = make_tour(tmp_path / "t", count=3, n=32)
    get, load_now, preview = FaceCache.get, FaceCache.load_now, FaceCache.preview

    def failing(self, node_id):
        raise TourError(f"node {node_id}: out of memory while decoding its faces")

    monkeypatch.setattr(FaceCache, "get", lambda self, n: None if n == "n1" else get(self, n))
    monkeypatch.setattr(FaceCache, "preview", lambda self, n: None if n == "n1" else preview(self, n))
    monkeypatch.setattr(FaceCache, "load_now",
                        lambda self, n: failing(self, n) if n == "n1" else load_now(self, n))
    text = message(s.snapshot_command, path, tmp_path / "all", every=True, size=SIZE)
    assert text.startswith("node n1: cannot go to ") and text.endswith(
        "node n1: out of memory while decoding its faces"), text
    assert [p.name for p in (tmp_path / "all").iterdir()] == ["n0.png"]


# --- output_size ---------------------------------------------------------------

def test_the_cross_of_a_tiny_width_has_faces_of_one_pixel():
    assert s.output_size("cross", (4, 3)) == (4, 3)
    assert s.output_size("cross", (7, 3)) == (4, 3)
    assert s.output_size("cross", (3, 3)) == (4, 3)
    assert s.output_size("cross", (8, 3)) == (8, 6)


# --- exposure's bounds -----------------------------------------------------------

@pytest.mark.parametrize("ev, shown", [(float("nan"), "nan"), (float("inf"), "inf"),
                                       (float("-inf"), "-inf")])
def test_an_exposure_that_is_not_finite_is_one_line(room, tmp_path, ev, shown):
    """It was a black picture for nan (and a warning), white or black for ±inf."""
    want = f"--exposure {shown} is not a number of stops; give a finite EV such as 1 or -0.5"
    assert message(tour.snapshot, room, size=SIZE, exposure=ev) == want
    assert message(tour.snapshot, room, node="b", toward="a", size=SIZE, exposure=ev) == want
    for projection in ("rectilinear", "equirect"):
        assert message(s.snapshot_command, room, tmp_path / "x.png", size=SIZE, exposure=ev,
                       projection=projection) == want
    assert list(tmp_path.iterdir()) == []


def test_a_huge_exposure_is_white_wherever_the_faces_are_not_black(room, tmp_path):
    """2**2000 overflowed a float: a traceback for the projections, 'node a: (34,
    'Numerical result out of range')' for a view. Any EV from 12 on makes the
    darkest non-black 8-bit value white, so 2000 is 40 is white."""
    plain = tour.snapshot(room, projection="equirect", size=SIZE)
    (out,) = s.snapshot_command(room, tmp_path / "pano.png", projection="equirect", size=SIZE,
                                exposure=2000.0)
    assert np.array_equal(read_image(out), np.where(plain > 0, 255, 0).astype(np.uint8))
    white = tour.snapshot(room, node="b", size=SIZE, exposure=40.0, **LOOK)
    (view,) = s.snapshot_command(room, tmp_path / "view.png", node="b", size=SIZE,
                                 exposure=2000.0, view=LOOK)
    assert np.array_equal(read_image(view), white)
    assert np.array_equal(tour.snapshot(room, node="b", toward="a", size=SIZE, exposure=2000.0,
                                        **LOOK),
                          tour.snapshot(room, node="b", toward="a", size=SIZE, exposure=40.0,
                                        **LOOK))
    # and as far down: black
    assert not tour.snapshot(room, projection="cross", size=SIZE, exposure=-2000.0).any()


def test_the_command_line_refuses_it_as_it_parses_the_options(room, tmp_path, capsys):
    # Every number option refuses nan and inf (tour.cli._number) before any
    # work; snapshot()'s own refusal is for callers of the API.
    from tour import cli

    with pytest.raises(SystemExit) as e:
        cli.main(["snapshot", str(room), "--exposure", "nan", "-o", str(tmp_path / "x.png")])
    out, err = capsys.readouterr()
    assert (e.value.code, out, err.splitlines()[-1]) == (
        2, "", "tour snapshot: error: argument --exposure: give a finite number, not 'nan'")
    assert list(tmp_path.iterdir()) == []
