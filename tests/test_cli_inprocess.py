"""`tour.cli.main` called in-process, each flag typed as a user types it and
checked by what it changes in the output, on tiny tours (so mutation testing
of cli.py sees which tests reach it: a `python -m tour` subprocess hides that)."""

import contextlib
import errno
import json
import os
import re
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import tour
from scene_models import walls_model
from test_bake_run import rendered
from test_run_e2e import display, xdotool  # noqa: F401 (display: Xvfb's, a fixture)
from tours import direction_room, make_tour, node_of
from tour import cli, conventions
from tour import geometry as g
from tour.images import read_image, write_image
from tour.info import info
from tour.validate import validate

ONE_NODE = "name: t\nnodes:\n  - id: a\n    position: [1, 1]\n    faces: a/\n"


def run(capsys, *args):
    """(exit status, stdout, stderr) of ``tour ARGS``."""
    status = cli.main([str(a) for a in args])
    out, err = capsys.readouterr()
    return status, out, err


def refused(capsys, command, *args):
    """The one line of a command that must exit 2 (TourError, OSError…)."""
    status, out, err = run(capsys, command, *args)
    assert status == 2 and out == "", (status, out, err)
    assert err.count("\n") == 1 and err.startswith(f"tour {command}: "), err
    return err


def usage_error(capsys, *args):
    """argparse's refusal: exit 2 with the usage and the message on stderr."""
    with pytest.raises(SystemExit) as e:
        cli.main([str(a) for a in args])
    assert e.value.code == 2
    out, err = capsys.readouterr()
    assert out == "" and "usage: tour" in err, err
    return err


def image(path) -> np.ndarray:
    return np.asarray(Image.open(path).convert("RGB"))


@pytest.fixture(scope="module")
def rooms(tmp_path_factory):
    """Three direction rooms of 16² faces in a row, n0 n1 n2."""
    return make_tour(tmp_path_factory.mktemp("rooms"), count=3, n=16)


# ---- the parser: --version, sizes, defaults -------------------------------------------

def test_version_prints_the_package_version(capsys):
    with pytest.raises(SystemExit) as e:
        cli.main(["--version"])
    assert e.value.code == 0
    assert capsys.readouterr().out == f"tour {tour.__version__}\n"


def test_a_command_is_required(capsys):
    assert "COMMAND" in usage_error(capsys)


@pytest.mark.parametrize("text, size", [("64x48", (64, 48)), ("64X48", (64, 48)),
                                        ("1x1", (1, 1))])
def test_a_size_is_width_x_height(text, size):
    assert cli.parser().parse_args(["snapshot", "t", "--size", text, "-o", "o.png"]).size == size


@pytest.mark.parametrize("text, why", [
    ("64", "size must be WIDTHxHEIGHT, like 1280x720, not '64'"),
    ("64x48x2", "size must be WIDTHxHEIGHT, like 1280x720, not '64x48x2'"),
    ("wide", "size must be WIDTHxHEIGHT, like 1280x720, not 'wide'"),
    ("0x48", "size must be positive, not '0x48'"),
    ("64x0", "size must be positive, not '64x0'"),
])
def test_a_bad_size_is_refused_by_the_parser(capsys, text, why):
    for command in ("run", "snapshot", "movie"):
        err = usage_error(capsys, command, "t", "--size", text, "-o", "o")
        assert err.endswith(f"argument --size: {why}\n"), err


def test_the_parser_defaults_are_the_ones_help_names(capsys):
    p = cli.parser()
    a = p.parse_args(["run", "t"])
    # --cache-mb: None, the viewer's DEFAULT_CACHE_MB (256), which the help names
    assert (a.size, a.step, a.transition, a.cache_mb) == ((1280, 720), 5.0, "fly", None)
    from tour.viewer.cache import DEFAULT_CACHE_MB

    cache = next(x for x in p._subparsers._group_actions[0].choices["run"]._actions
                 if x.dest == "cache_mb")
    assert f"(default {DEFAULT_CACHE_MB}:" in cache.help
    assert (a.node, a.yaw, a.pitch, a.roll, a.fov) == (None,) * 5
    assert not a.fullscreen and not a.construction
    a = p.parse_args(["bake", "s.obj", "-o", "out"])
    # --size: None, 1024 for faces and 1024x768 for --object frames, as the help names
    assert (a.eye, a.size, a.up, a.option, a.renderer) == (1.6, None, "z", [], None)
    assert not a.force and not a.allow_scene_commands
    a = p.parse_args(["snapshot", "t", "-o", "o.png"])
    assert (a.size, a.projection, a.exposure, a.overlays, a.all) == (
        (1920, 1080), "rectilinear", 0.0, False, False)
    a = p.parse_args(["movie", "t", "-o", "o.mp4"])
    assert (a.turns, a.seconds, a.fps, a.size) == (1.0, 12.0, 30.0, (1280, 720))
    a = p.parse_args(["convert", "in", "-o", "out"])
    assert (a.exposure, a.interpolation, a.size) == (0.0, "bilinear", None)


def shown(value) -> str:
    """A default as help writes it: 1280x720, 5, 1.6, z."""
    if isinstance(value, tuple):
        return "x".join(map(str, value))
    return f"{value:g}" if isinstance(value, float) else str(value)


def test_help_names_the_default_the_parser_uses(capsys):

    commands = cli.parser()._subparsers._group_actions[0].choices
    named = 0
    for name, sub in commands.items():
        for action in sub._actions:
            said = re.search(r"\(default ([^):]+?)(?: m)?\)", action.help or "")
            if said and action.default is not None:  # None: the function decides
                assert said.group(1) == shown(action.default), (name, action.help)
                named += 1
        with pytest.raises(SystemExit) as e:
            cli.main([name, "--help"])
        assert e.value.code == 0
        text = " ".join(capsys.readouterr().out.split())
        assert all(" ".join((a.help or "").split()) in text for a in sub._actions), name
    # run: size, step; bake: eye, up, columns, rows, frame-fov; snapshot: at;
    # web, serve: quality (run's --cache-mb and bake's --size default to None:
    # checked above)
    assert named == 10


@pytest.mark.parametrize("args", [
    ["bake", "s.obj", "-o", "o", "--tour", "t.yaml", "--grid", "2"],
    ["bake", "s.obj", "-o", "o", "--workers", "2", "--scheduler", "tcp://h:8786"],
    ["snapshot", "t", "--node", "a", "--all", "-o", "o"],
    ["movie", "t", "--node", "a", "--path", "a,b", "-o", "o"],
    ["convert", "in"],
    ["run", "t", "--transition", "slide"],
    ["snapshot", "t", "--projection", "mercator", "-o", "o.png"],
    ["bake", "s.obj", "-o", "o", "--up", "x"],
])
def test_contradictory_or_missing_options_are_usage_errors(capsys, args):
    usage_error(capsys, *args)


# ---- validate, info, schema -----------------------------------------------------------

def test_validate_is_quiet_on_a_clean_tour(capsys, rooms):
    assert run(capsys, "validate", rooms) == (0, "", "")


def test_validate_prints_each_problem_and_exits_2(capsys, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: t\nnodes:\n  - id: a\n    position: [1, 1]\n    faces: gone/\n"
                   "    links: [b]\n")
    status, out, err = run(capsys, "validate", bad)
    assert status == 2 and out == ""
    lines = err.splitlines()
    assert lines == validate(bad) and len(lines) >= 2, lines
    assert all(line.startswith(str(bad)) for line in lines), lines


def test_validate_prints_its_notes_and_still_exits_0(capsys, tmp_path):
    """A uniform face among structured ones (a black floor) cannot be checked at its
    seams: a note on stderr, not a problem."""
    (tmp_path / "a").mkdir()
    direction_room(16).save(tmp_path / "a" / "{face}.png")
    write_image(tmp_path / "a" / "nz.png", np.zeros((16, 16, 3), np.uint8))
    path = tmp_path / "t.yaml"
    path.write_text(ONE_NODE)
    notes: list = []
    assert validate(path, notes) == [] and len(notes) == 1, notes
    assert run(capsys, "validate", path) == (0, "", notes[0] + "\n")


def test_info_prints_the_tour_with_control_characters_escaped(capsys, rooms, tmp_path):
    status, out, err = run(capsys, "info", rooms)
    assert (status, err) == (0, "") and out == info(rooms) + "\n"
    assert out.count("\n") > 3
    text = Path(rooms).read_text().replace("name: test tour", 'name: "evil\\e[2Jtour"')
    evil = Path(rooms).with_name("evil.yaml")
    evil.write_text(text)
    status, out, err = run(capsys, "info", evil)
    assert status == 0 and "\x1b" not in out and "evil" in out and "tour" in out, out
    assert out.count("\n") == info(evil).count("\n") + 1


def test_schema_prints_the_json_schema_indented(capsys):
    from tour.schema import schema

    status, out, err = run(capsys, "schema")
    assert (status, err) == (0, "") and json.loads(out) == schema()
    assert out == json.dumps(schema(), indent=2) + "\n"


# ---- convert ----------------------------------------------------------------------------

@pytest.fixture(scope="module")
def faces16(tmp_path_factory):
    """A folder of six 16² direction-room faces px.png … nz.png."""
    folder = tmp_path_factory.mktemp("faces")
    direction_room(16).save(folder / "{face}.png")
    return folder


def read_faces(pattern) -> dict:
    return {f: read_image(str(pattern).replace("{face}", f)) for f in g.FACES}


def test_convert_writes_the_faces_and_says_nothing(capsys, faces16, tmp_path):
    assert run(capsys, "convert", faces16, "-o", tmp_path / "{face}.png") == (0, "", "")
    assert all(np.array_equal(v, direction_room(16).faces[f])
               for f, v in read_faces(tmp_path / "{face}.png").items())


def test_convert_to_and_size_choose_the_output(capsys, faces16, tmp_path):
    for layout, shape in (("cross", (24, 32)), ("hstrip", (8, 48)), ("equirect", (16, 32))):
        out = tmp_path / f"{layout}.png"
        assert run(capsys, "convert", faces16, "-o", out, "--to", layout, "--size", "8")[0] == 0
        assert read_image(out).shape[:2] == shape, layout
    assert "--to" in refused(capsys, "convert", faces16, "-o", tmp_path / "x.png", "--to", "star")
    assert "--size" in refused(capsys, "convert", faces16, "-o", tmp_path / "y", "--size", "0")


def test_convert_from_names_the_layout_of_one_image(capsys, faces16, tmp_path):
    cross = tmp_path / "c.png"
    assert run(capsys, "convert", faces16, "-o", cross, "--to", "cross")[0] == 0
    strip = tmp_path / "s.png"   # a 6N×N strip read as a 4N×3N cross cannot be
    assert run(capsys, "convert", faces16, "-o", strip, "--to", "hstrip")[0] == 0
    for name in "ab":
        (tmp_path / name).mkdir()
    assert run(capsys, "convert", cross, "--from", "cross", "-o", tmp_path / "a/{face}.png")[0] == 0
    assert all(np.array_equal(v, direction_room(16).faces[f])
               for f, v in read_faces(tmp_path / "a/{face}.png").items())
    err = refused(capsys, "convert", strip, "--from", "cross", "-o", tmp_path / "b/{face}.png")
    assert "cross" in err and list((tmp_path / "b").iterdir()) == []
    assert "--from" in refused(capsys, "convert", cross, "--from", "star", "-o", tmp_path / "d")


def test_convert_naming_and_to_naming(capsys, faces16, tmp_path):
    out = tmp_path / "posx"
    assert run(capsys, "convert", faces16, "-o", out, "--to-naming", "posx")[0] == 0
    assert sorted(p.stem for p in out.iterdir()) == sorted(
        ("posx", "negx", "posy", "negy", "posz", "negz"))
    back = tmp_path / "back"
    assert run(capsys, "convert", out, "--naming", "posx", "-o", back)[0] == 0
    assert all(np.array_equal(v, direction_room(16).faces[f])
               for f, v in read_faces(back / "{face}.png").items())
    assert "unknown naming 'cubic'" in refused(capsys, "convert", out, "--naming", "cubic",
                                               "-o", tmp_path / "c")
    assert "unknown naming" in refused(capsys, "convert", faces16, "--to-naming", "cubic",
                                       "-o", tmp_path / "d")


def test_convert_convention_and_to_convention(capsys, faces16, tmp_path):
    ours = direction_room(16).faces
    three = conventions.get("threejs").from_ours(ours)
    for name in "to":
        (tmp_path / name).mkdir()
    assert run(capsys, "convert", faces16, "-o", tmp_path / "t/{face}.png",
               "--to-convention", "threejs")[0] == 0
    written = read_faces(tmp_path / "t/{face}.png")
    assert all(np.array_equal(written[f], three[f]) for f in g.FACES)
    assert run(capsys, "convert", tmp_path / "t", "--convention", "threejs",
               "-o", tmp_path / "o/{face}.png")[0] == 0
    back = read_faces(tmp_path / "o/{face}.png")
    assert all(np.array_equal(back[f], ours[f]) for f in g.FACES)


def test_convert_exposure_brightens_hdr_written_as_8_bits(capsys, tmp_path):
    src = tmp_path / "hdr"
    src.mkdir()
    for f in g.FACES:
        write_image(src / f"{f}.hdr", np.full((8, 8, 3), 0.2, np.float32))
    means = {}
    for ev in ("0", "1", "-1"):
        (tmp_path / ev).mkdir()
        out = tmp_path / ev / "{face}.png"
        assert run(capsys, "convert", src, "-o", out, "--exposure", ev)[0] == 0
        means[ev] = read_image(str(out).replace("{face}", "px")).mean()
    assert means["-1"] < means["0"] < means["1"], means


def test_convert_interpolation_decides_the_resampled_pixels(capsys, faces16, tmp_path):
    outs = {}
    for how in ("nearest", "bilinear", "bicubic"):
        out = tmp_path / f"{how}.png"
        assert run(capsys, "convert", faces16, "-o", out, "--to", "equirect",
                   "--interpolation", how)[0] == 0
        outs[how] = read_image(out).astype(int)
    default = tmp_path / "default.png"
    assert run(capsys, "convert", faces16, "-o", default, "--to", "equirect")[0] == 0
    assert np.array_equal(read_image(default), outs["bilinear"])
    assert not np.array_equal(outs["nearest"], outs["bilinear"])
    assert not np.array_equal(outs["bicubic"], outs["bilinear"])


# ---- snapshot -------------------------------------------------------------------------

def test_snapshot_writes_what_tour_snapshot_gives(capsys, rooms, tmp_path):
    out = tmp_path / "v.png"
    assert run(capsys, "snapshot", rooms, "-o", out, "--size", "48x32") == (0, "", "")
    shot = image(out)
    assert shot.shape == (32, 48, 3) and node_of(shot) == 0   # the start, n0
    assert np.array_equal(shot, tour.snapshot(str(rooms), size=(48, 32)))


def test_snapshot_node_and_view_options(capsys, rooms, tmp_path):
    out = tmp_path / "v.png"
    args = ("--yaw", "30", "--pitch", "-10", "--roll", "5", "--fov", "70")
    assert run(capsys, "snapshot", rooms, "--node", "n1", *args, "-o", out,
               "--size", "48x32")[0] == 0
    expect = tour.snapshot(str(rooms), node="n1", yaw=30, pitch=-10, roll=5, fov=70,
                           size=(48, 32))
    assert np.array_equal(image(out), expect) and node_of(expect) == 1
    for one, value in zip(args[::2], args[1::2]):   # each alone changes the view
        alone = tmp_path / f"{one[2:]}.png"
        assert run(capsys, "snapshot", rooms, "--node", "n1", one, value, "-o", alone,
                   "--size", "48x32")[0] == 0
        kw = {one[2:]: float(value)}
        assert np.array_equal(image(alone), tour.snapshot(str(rooms), node="n1",
                                                          size=(48, 32), **kw)), one
        assert not np.array_equal(image(alone), tour.snapshot(str(rooms), node="n1",
                                                              size=(48, 32))), one


def test_snapshot_projection(capsys, rooms, tmp_path):
    for projection, shape in (("equirect", (24, 48, 3)), ("fisheye", (32, 32, 3)),
                              ("cross", (48, 64, 3))):
        out = tmp_path / f"{projection}.png"
        assert run(capsys, "snapshot", rooms, "--node", "n2", "--projection", projection,
                   "-o", out, "--size", "48x32")[0] == 0
        expect = tour.snapshot(str(rooms), node="n2", projection=projection, size=(48, 32))
        assert expect.shape == image(out).shape, (projection, expect.shape)
        assert np.array_equal(image(out), expect), projection


def test_snapshot_overlays_draw_the_plan_inset_and_hotspots(capsys, rooms, tmp_path):
    plain, drawn = tmp_path / "plain.png", tmp_path / "drawn.png"
    assert run(capsys, "snapshot", rooms, "-o", plain, "--size", "160x120")[0] == 0
    assert run(capsys, "snapshot", rooms, "-o", drawn, "--size", "160x120", "--overlays")[0] == 0
    assert np.array_equal(image(drawn), tour.snapshot(str(rooms), size=(160, 120), overlays=True))
    assert (image(drawn) != image(plain)).any(axis=-1).mean() > 0.01


def test_snapshot_exposure_brightens(capsys, rooms, tmp_path):
    means = {}
    for ev in ("-1", "0", "1"):
        out = tmp_path / f"{ev}.png"
        assert run(capsys, "snapshot", rooms, "-o", out, "--size", "32x24", "--exposure", ev)[0] == 0
        means[ev] = image(out).mean()
    assert means["-1"] < means["0"] < means["1"], means


def test_snapshot_all_writes_one_file_per_node(capsys, rooms, tmp_path):
    assert run(capsys, "snapshot", rooms, "--all", "-o", tmp_path / "all",
               "--size", "32x24")[0] == 0
    names = sorted(p.name for p in (tmp_path / "all").iterdir())
    assert names == ["n0.png", "n1.png", "n2.png"]
    assert [node_of(image(tmp_path / "all" / n)) for n in names] == [0, 1, 2]


def test_snapshot_refusals_are_one_line(capsys, rooms, tmp_path):
    assert "n9" in refused(capsys, "snapshot", rooms, "--node", "n9", "-o", tmp_path / "a.png")
    assert "--all" in refused(capsys, "snapshot", rooms, "-o", tmp_path)
    assert list(tmp_path.iterdir()) == []


# ---- movie ------------------------------------------------------------------------------

def frames(folder) -> list[np.ndarray]:
    return [image(p) for p in sorted(Path(folder).iterdir())]


def test_movie_pan_options(capsys, rooms, tmp_path):
    out = tmp_path / "pan"
    assert run(capsys, "movie", rooms, "--node", "n1", "--turns", "0.5", "--seconds", "2",
               "--fps", "2", "--size", "32x24", "--yaw", "20", "--pitch", "10", "--fov", "60",
               "--roll", "3", "-o", str(out) + "/") == (0, "", "")
    got = frames(out)
    expect = tour.movie(str(rooms), str(tmp_path / "api") + "/", node="n1", turns=0.5,
                        seconds=2, fps=2, size=(32, 24),
                        view={"yaw": 20, "pitch": 10, "fov": 60, "roll": 3})
    assert len(got) == 4 and all(f.shape == (24, 32, 3) for f in got)
    assert all(np.array_equal(a, b) for a, b in zip(got, frames(expect)))
    assert all(node_of(f) == 1 for f in got)
    # frame k looks along yaw 20 + 45 k: half a turn in four frames
    assert np.array_equal(got[2], tour.snapshot(str(rooms), node="n1", yaw=110, pitch=10,
                                                fov=60, roll=3, size=(32, 24)))


def test_movie_defaults_pan_once_at_the_start(capsys, rooms, tmp_path):
    out = tmp_path / "pan"
    assert run(capsys, "movie", rooms, "--seconds", "1", "--fps", "4", "--size", "32x24",
               "-o", str(out) + "/")[0] == 0
    got = frames(out)
    assert len(got) == 4 and all(node_of(f) == 0 for f in got)
    start = tour.snapshot(str(rooms), size=(32, 24))   # the start's view, yaw 90
    assert np.array_equal(got[0], start)
    assert np.array_equal(got[1], tour.snapshot(str(rooms), yaw=180, size=(32, 24)))


def test_movie_path_walks_along_the_nodes(capsys, rooms, tmp_path):
    out = tmp_path / "walk"
    assert run(capsys, "movie", rooms, "--path", "n0,n1,n2", "--seconds", "2", "--fps", "6",
               "--size", "32x24", "-o", str(out) + "/")[0] == 0
    nodes = [node_of(f) for f in frames(out)]
    assert nodes[0] == 0 and nodes[-1] == 2 and 1 in nodes and nodes == sorted(nodes), nodes
    assert "n7" in refused(capsys, "movie", rooms, "--path", "n0,n7", "-o", str(tmp_path / "w") + "/")


def test_movie_refuses_a_bad_output(capsys, rooms, tmp_path):
    refused(capsys, "movie", rooms, "-o", tmp_path / "pan.avi")
    assert list(tmp_path.iterdir()) == []


# ---- run: what happens before the window ---------------------------------------------------

@pytest.mark.parametrize("args, words", [
    (("--cache-mb", "8"), "--cache-mb 8 is too small; give at least 16 (MB)"),
    (("--step", "0"), "--step 0.0 must be a positive number of degrees"),
    (("--fov", "200"), "--fov 200 is outside"),
    (("--pitch", "95"), "--pitch 95 is outside -90..90 degrees"),
    (("--node", "n9"), "n9"),
])
def test_run_refuses_bad_options_before_any_window(capsys, rooms, args, words):
    assert words in refused(capsys, "run", rooms, *args)


def test_run_without_a_display_is_one_line(capsys, rooms, monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    for args in ((), ("--node", "n2", "--cache-mb", "16", "--step", "1", "--fov", "30",
                      "--pitch", "-90", "--size", "64x48", "--fullscreen", "--construction",
                      "--transition", "none")):
        said = refused(capsys, "run", rooms, *args)
        # the tour is not what is wrong: not named; the way out is
        assert "needs a display and DISPLAY is not set" in said and "xvfb-run -a" in said
        assert str(rooms) not in said.split("tour run:", 1)[-1]


def test_run_reads_the_start_nodes_faces_before_any_window(capsys, rooms):
    broken = Path(rooms).with_name("broken.yaml")
    broken.write_text(Path(rooms).read_text().replace("faces: n1/", "faces: gone/"))
    assert "gone/" in broken.read_text()
    assert "gone" in refused(capsys, "run", broken, "--node", "n1")


# ---- bake -------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def walls(tmp_path_factory):
    return walls_model(tmp_path_factory.mktemp("scene") / "walls.obj")


@pytest.fixture
def plan(tmp_path):
    path = tmp_path / "plan.yaml"
    path.write_text(ONE_NODE)
    return path


def test_bake_tour_size_force_and_tour_file(capsys, walls, plan, tmp_path):
    out, tour_file = tmp_path / "o", tmp_path / "elsewhere" / "walk.yaml"
    args = ("bake", walls, "-o", out, "--tour", plan, "--size", "8", "--workers", "1",
            "--tour-file", tour_file, "--renderer", "vtk", "--eye", "1.2")
    for extra, renders in (((), 6), ((), 6), (("--force",), 12)):
        assert run(capsys, *args, *extra)[:2] == (0, ""), extra
        assert len(rendered(out)) == renders, extra
    assert not (out / "tour.yaml").exists()
    t = tour.load(tour_file)
    assert list(t.nodes) == ["a"]
    assert read_image(out / "nodes" / "a" / "px.jpg").shape == (8, 8, 3)


def test_bake_up_and_option_change_the_faces(capsys, walls, plan, tmp_path):
    out = tmp_path / "o"
    base = ("bake", walls, "-o", out, "--tour", plan, "--size", "8", "--workers", "1")
    assert run(capsys, *base)[0] == 0
    z = read_image(out / "nodes" / "a" / "px.jpg")
    assert run(capsys, *base, "--up", "y")[0] == 0       # a new setting: all six again
    assert len(rendered(out)) == 12
    assert not np.array_equal(read_image(out / "nodes" / "a" / "px.jpg"), z)
    assert run(capsys, *base, "--up", "y", "--option", "ssaa=1")[0] == 0
    assert len(rendered(out)) == 18
    assert "option 'ssaa=two' needs a int value" in refused(capsys, *base, "--option", "ssaa=two")


def test_bake_grid_puts_the_eyes_at_the_height_asked(capsys, walls, tmp_path):
    out = tmp_path / "grid"
    assert run(capsys, "bake", walls, "-o", out, "--grid", "1", "--eye", "1.2", "--size", "8",
               "--workers", "1")[:2] == (0, "")
    t = tour.load(out / "tour.yaml")
    assert len(t.nodes) > 1 and {t.eye(n)[2] for n in t.nodes} == {1.2}   # not 1.6


def test_bake_refusals_name_the_option(capsys, walls, plan, tmp_path):
    out = tmp_path / "o"
    assert "--grid needs a positive spacing in metres, not 0.0" in refused(
        capsys, "bake", walls, "-o", out, "--grid", "0")
    assert "say where the eyes go" in refused(capsys, "bake", walls, "-o", out)
    assert "--size must be a positive face size in pixels, not 0" in refused(
        capsys, "bake", walls, "-o", out, "--tour", plan, "--size", "0")
    assert refused(capsys, "bake", walls, "-o", out, "--tour", plan, "--renderer", "povray")
    assert not out.exists()
    assert "--workers needs at least 1 process, not -1" in refused(
        capsys, "bake", walls, "-o", out, "--tour", plan, "--workers", "-1")
    for wxh in ("96x64", "96X64"):   # a frame size, read as one in either case
        assert "--size 96x64: faces are square; give one number N" in refused(
            capsys, "bake", walls, "-o", out, "--tour", plan, "--size", wxh)
    assert "size must be N or WIDTHxHEIGHT, not '96y64'" in usage_error(
        capsys, "bake", walls, "-o", out, "--tour", plan, "--size", "96y64")


def test_bake_scheduler_sends_the_work_to_that_dask_cluster(capsys, walls, plan, tmp_path):
    """An in-process cluster (threads): its scheduler runs the node's job, and the
    faces are the local bake's."""
    import distributed

    from test_bake_run import face_bytes

    local, remote = tmp_path / "local", tmp_path / "remote"
    args = ("--tour", plan, "--size", "8")
    assert run(capsys, "bake", walls, "-o", local, *args, "--workers", "1")[0] == 0
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster:
        assert run(capsys, "bake", walls, "-o", remote, *args,
                   "--scheduler", cluster.scheduler_address)[:2] == (0, "")
        assert "render_node" in cluster.scheduler.task_prefixes
    assert face_bytes(remote) and face_bytes(remote) == face_bytes(local)


def test_bake_scene_commands_run_only_when_allowed(capsys, plan, tmp_path):
    marker = tmp_path / "marker"
    scene = tmp_path / "s.rad"
    scene.write_text("void glow red\n0\n0\n4 1 0 0 0\nred sphere ball\n0\n0\n4 0 3 1.6 1\n"
                     f"!echo made > {marker}\n")
    args = ("bake", scene, "-o", tmp_path / "o", "--tour", plan, "--size", "8", "--workers", "1")
    assert "--allow-scene-commands" in refused(capsys, *args)
    assert not marker.exists()
    assert run(capsys, *args, "--allow-scene-commands")[0] == 0
    assert marker.read_text() == "made\n"
    assert (tmp_path / "o" / "nodes" / "a" / "px.hdr").exists()


# ---- operating-system errors: one line with the fix -------------------------------------

@pytest.mark.parametrize("code, fix", [
    (errno.ENOSPC, "free space on that disk or choose another output, then run it again"),
    (errno.EDQUOT, "free space on that disk or choose another output, then run it again"),
    (errno.ENAMETOOLONG, "use a shorter file or folder name"),
    (errno.EACCES, "choose a file or folder you may read and write"),
    (errno.EPERM, "choose a file or folder you may read and write"),
    (errno.EROFS, "the disk is read-only: choose an output on a writable disk"),
    (errno.ENOENT, "check that the path exists"),
    (errno.ENOTDIR, "a part of the path is a file, not a folder: check the path"),
    (errno.EIO, "check the path and the disk, then run the command again"),
])
def test_each_os_error_has_its_fix(code, fix):
    assert cli._os_fix(OSError(code, os.strerror(code), "x")) == fix


def test_an_os_error_is_one_line_with_the_file_and_the_fix(capsys, tmp_path):
    folder = tmp_path / "faces"
    folder.mkdir()
    direction_room(8).save(folder / "{face}.png")
    long = tmp_path / ("x" * 300) / "{face}.png"
    err = refused(capsys, "convert", folder, "-o", long)
    assert err == (f"tour convert: {long.parent}: File name too long; "
                   "use a shorter file or folder name\n"), err


def test_a_full_disk_under_stdout_is_one_line_without_a_file_name(capsys, monkeypatch):
    """`tour schema > /dev/full`: the write fails with ENOSPC and no file name."""
    full = open("/dev/full", "w", buffering=1)
    monkeypatch.setattr("sys.stdout", full)
    assert cli.main(["schema"]) == 2
    assert capsys.readouterr().err == ("tour schema: No space left on device; free space on "
                                       "that disk or choose another output, then run it again\n")
    with contextlib.suppress(OSError):
        full.close()


@pytest.mark.parametrize("projection, size, shape", [
    ("equirect", "3000000x10", "3000000×1500000"), ("rectilinear", "20000x20000", "20000×20000"),
    ("cross", "40000x10", "40000×30000"), ("fisheye", "17000x16500", "16500×16500")],
    ids=["equirect", "rectilinear", "cross", "fisheye"])  # ASCII ids: mutmut needs them
def test_a_size_beyond_the_pixel_limit_is_refused_before_any_work(
        capsys, rooms, tmp_path, projection, size, shape):
    err = refused(capsys, "snapshot", rooms, "--projection", projection, "--size", size,
                  "-o", tmp_path / "huge.png")
    assert err == (f"tour snapshot: --size gives a {projection} image of {shape} pixels, more "
                   "than the 268435456 tour writes or reads; give a smaller --size (or raise "
                   "TOUR_MAX_PIXELS if you mean it)\n")
    assert list(tmp_path.iterdir()) == []


def test_running_out_of_memory_is_one_line(rooms, tmp_path):
    """A real MemoryError (the address space capped at 1.5 GB, the pixel limit raised)."""
    import resource
    import subprocess
    import sys

    def cap():
        resource.setrlimit(resource.RLIMIT_AS, (1500 << 20, 1500 << 20))

    env = dict(os.environ, TOUR_MAX_PIXELS=str(10 ** 12))
    env.pop("MUTANT_UNDER_TEST", None)   # under mutmut: the child runs tour as it is
    done = subprocess.run(
        [sys.executable, "-m", "tour", "snapshot", str(rooms), "--projection", "fisheye",
         "--size", "100000x100000", "-o", str(tmp_path / "huge.png")],
        capture_output=True, text=True, env=env, preexec_fn=cap, timeout=120)
    assert (done.returncode, done.stdout) == (2, "")
    assert done.stderr == "tour snapshot: out of memory; use smaller images or a smaller --size\n"
    assert list(tmp_path.iterdir()) == []


def test_opencv_running_out_of_memory_is_one_line_too(capsys, rooms, tmp_path):
    """OpenCV's allocation failure is a cv2.error, not a MemoryError."""
    faces = rooms.parent / "n0"
    err = refused(capsys, "convert", faces, "-o", tmp_path / "{face}.png", "--size", "3000000")
    assert err == "tour convert: out of memory; use smaller images or a smaller --size\n"
    assert list(tmp_path.iterdir()) == []


def test_ctrl_c_is_one_line_and_exit_130(rooms, tmp_path):
    """A real SIGINT to a running `tour movie`, in a child process: sent in-process it
    could reach pytest itself (seen in a clean-clone CI run, which it ended). Raised
    inside a Python observer VTK calls, it made VTK end the process (exit 1, its
    frames left): the movie holds it back to between frames (DeferredInterrupt)."""
    import signal
    import subprocess
    import sys
    import time

    child = subprocess.Popen(
        [sys.executable, "-m", "tour", "movie", str(rooms), "--seconds", "600", "--fps", "30",
         "--size", "32x24", "-o", str(tmp_path / "long") + "/"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        end = time.monotonic() + 120   # until its first frame, in the hidden folder that
        while child.poll() is None and time.monotonic() < end:   # becomes long/ at the end:
            if any(any(p.iterdir()) for p in tmp_path.glob(".long.*")):   # past the imports (a
                break                                # fixed 5 s was not, at a load of 12)
            time.sleep(0.1)
        assert child.poll() is None, child.communicate()
        child.send_signal(signal.SIGINT)
        out, err = child.communicate(timeout=60)
    finally:
        child.kill()
    assert (child.returncode, out, err) == (130, "", "tour movie: interrupted\n")
    assert list(tmp_path.iterdir()) == []   # neither long/ nor its frames so far


def test_a_reader_that_went_away_is_no_error(capsys, tmp_path, monkeypatch):
    """`tour schema | head -1`: the pipe closes under print; exit 0, stderr closed, quiet."""
    read, write = os.pipe()
    os.close(read)
    pipe = open(write, "w", buffering=1)
    log = open(tmp_path / "stderr.txt", "w")
    monkeypatch.setattr("sys.stdout", pipe)
    monkeypatch.setattr("sys.stderr", log)
    assert cli.main(["schema"]) == 0
    assert log.closed and (tmp_path / "stderr.txt").read_text() == ""
    with contextlib.suppress(BrokenPipeError):   # what is left in its buffer
        pipe.close()


def test_out_of_memory_is_memoryerror_or_opencvs_allocation_failure():
    import cv2

    assert cli._out_of_memory(MemoryError()) is True
    assert cli._out_of_memory(ValueError("Insufficient memory")) is False
    for text in ("OpenCV(4.10) error: (-4:Insufficient memory) Failed to allocate 9 bytes",
                 "(-4:Insufficient memory) in function 'OutOfMemoryError'",
                 "Failed to allocate 27000000000000 bytes"):
        assert cli._out_of_memory(cv2.error(text)) is True, text
    assert cli._out_of_memory(cv2.error("(-215:Assertion failed) !ssize.empty()")) is False


def test_web_passes_every_option_through(capsys, tmp_path):
    """`tour web` with every option set writes what web() writes with them."""
    from tour.web import web

    rooms = make_tour(tmp_path / "t", count=2, n=32)   # --face-size 16 halves them

    opts = {"face_size": 16, "quality": 40, "title": "A <b>title</b>", "exposure": 1.5,
            "transition": "none"}
    web(rooms, tmp_path / "api", progress=False, **opts)
    (tmp_path / "cli").mkdir()
    (tmp_path / "cli" / "mine.txt").write_text("not tour's")  # --force: a folder not ours
    status, out, err = run(capsys, "web", rooms, "-o", tmp_path / "cli", "--face-size", "16",
                           "--quality", "40", "--title", "A <b>title</b>", "--exposure", "1.5",
                           "--transition", "none", "--force")
    assert (status, out) == (0, "")
    api = {p.relative_to(tmp_path / "api"): p.read_bytes()
           for p in sorted((tmp_path / "api").rglob("*")) if p.is_file()}
    got = {p.relative_to(tmp_path / "cli"): p.read_bytes()
           for p in sorted((tmp_path / "cli").rglob("*")) if p.is_file()}
    assert got.pop(Path("mine.txt")) == b"not tour's"
    assert got == api
    default = tmp_path / "default"
    web(rooms, default, progress=False)
    assert (default / "index.html").read_bytes() != api[Path("index.html")]


def test_serve_serves_the_site_of_web_until_ctrl_c(capsys, tmp_path, monkeypatch):
    """`tour serve --port P` with every option, in this process: its one line reaches a
    pipe at once (flushed, the folder's control characters escaped), it serves over HTTP
    the files web() writes with those options, and Ctrl-C (a real SIGINT) ends it with
    status 0 and its temporary folder gone."""
    import select
    import signal
    import socket
    import tempfile
    import threading
    import time
    import urllib.request

    from tour.errors import printable
    from tour.web import web

    rooms = make_tour(tmp_path / "t", count=2, n=32)
    options = ("--face-size", "16", "--quality", "40", "--title", "A <b>title</b>",
               "--exposure", "1.5", "--transition", "none")
    web(rooms, tmp_path / "api", progress=False, face_size=16, quality=40,
        title="A <b>title</b>", exposure=1.5, transition="none")
    expect = {p.relative_to(tmp_path / "api").as_posix(): p.read_bytes()
              for p in sorted((tmp_path / "api").rglob("*")) if p.is_file()}
    with socket.socket() as s:   # a free port, asked for by number (not 0, the default 8000)
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    temp = tmp_path / "temp\x1b[2J"   # where serve's temporary folder goes
    temp.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(temp))
    read, write = os.pipe()
    piped = open(write, "w")   # block-buffered, as stdout is when piped
    monkeypatch.setattr("sys.stdout", piped)
    serving, said, got = threading.Event(), [], {}

    def ctrl_c(signum, frame):
        if serving.is_set():   # a late signal must never reach pytest's own handler
            raise KeyboardInterrupt

    def answers(url) -> bool:
        try:
            with urllib.request.urlopen(url, timeout=0.5):
                return True
        except OSError:
            return False

    def user():
        """Waits for serve's line (or for its page: the line comes before it), fetches
        each file, then presses Ctrl-C."""
        try:
            deadline = time.monotonic() + 120   # or until main() returned (a failure)
            while not said and time.monotonic() < deadline and serving.is_set():
                if select.select([read], [], [], 0.2)[0]:
                    said.append(os.read(read, 4096).decode())
                elif answers(f"http://127.0.0.1:{port}/"):   # serving: the line was said
                    if select.select([read], [], [], 1)[0]:
                        said.append(os.read(read, 4096).decode())
                    break
            for name in expect:
                with urllib.request.urlopen(f"http://127.0.0.1:{port}/{name}",
                                            timeout=30) as answer:
                    got[name] = answer.read()
        except OSError as e:   # a refused connection: got misses the file
            got["error"] = repr(e)
        finally:
            os.kill(os.getpid(), signal.SIGINT)

    before = signal.signal(signal.SIGINT, ctrl_c)
    helper = threading.Thread(target=user)
    serving.set()
    try:
        helper.start()
        status = cli.main(["serve", str(rooms), "--port", str(port), *options])
    finally:
        serving.clear()
        helper.join()
        time.sleep(0.05)   # the signal handled (by ctrl_c) before pytest's handler is back
        signal.signal(signal.SIGINT, before)
        monkeypatch.undo()
        piped.close()
        os.close(read)
    err = capsys.readouterr().err
    assert status == 0 and "Traceback" not in err and "interrupted" not in err, (status, err)
    assert len(said) == 1, said
    line = re.fullmatch(rf"serving http://127\.0\.0\.1:{port}/ from {re.escape(printable(temp))}"
                        r"/(tour-web-\w+)/site \(Ctrl-C stops\)\n", said[0])
    assert line and "\x1b" not in said[0], said
    assert got == expect
    assert not (temp / line.group(1)).exists() and list(temp.iterdir()) == []


def test_run_opens_the_window_asked_for_and_q_closes_it(capsys, rooms, tmp_path, monkeypatch,
                                                        display):
    """`tour run` in this process under Xvfb, as a person types it: the window has the
    --size asked for and draws the --node and view asked for with construction lines
    (its `s` snapshot is the offscreen scene's), the window's viewer jumps with the
    --transition asked for (fly, none), and q ends it with status 0; with --fullscreen
    it fills the screen."""
    import gc
    import signal
    import subprocess
    import threading
    import time

    from tour.viewer import Viewer

    ghost = Viewer(tour.load(rooms), size=(96, 64), offscreen=True, node="n1",
                   view={"yaw": 30, "pitch": -10, "fov": 70}, construction=True,
                   transition="none")
    expect = ghost.screenshot()
    ghost.close()
    monkeypatch.setenv("DISPLAY", display)
    monkeypatch.chdir(tmp_path)
    env = dict(os.environ, DISPLAY=display)
    seen: dict = {}
    running, returned = threading.Event(), threading.Event()

    def ctrl_c(signum, frame):
        if running.is_set():   # never pytest's own handler
            raise KeyboardInterrupt

    def person(snapshot: bool):
        """Finds the window, reads its size, saves a snapshot (s), quits (q); Ctrl-C
        if no window came."""
        try:
            end, window = time.monotonic() + 180, None
            while window is None and time.monotonic() < end and not returned.is_set():
                with contextlib.suppress(subprocess.TimeoutExpired):
                    window = subprocess.run(
                        ["xdotool", "search", "--sync", "--name", "^tour: test tour - "],
                        env=env, check=True, capture_output=True, text=True,
                        timeout=5).stdout.split()[0]
            seen["title"] = xdotool(env, "getwindowname", window).strip()
            # --transition leaves no mark on a picture that does not time a jump: it is
            # read off the window's own Viewer (the one on screen, not the test's ghost)
            (shown,) = [o for o in gc.get_objects()
                        if isinstance(o, Viewer) and not o.offscreen and not o.closed]
            seen["transition"] = (shown.flight.mode, shown.scene.fade.mode)
            geometry = xdotool(env, "getwindowgeometry", window)
            seen["size"] = tuple(map(int, geometry.split("Geometry:")[1].split()[0].split("x")))
            if snapshot:
                xdotool(env, "key", "--window", window, "s")
                end = time.monotonic() + 60
                while not list(tmp_path.glob("*.png")) and time.monotonic() < end:
                    time.sleep(0.1)
                time.sleep(0.5)   # written whole
            # not checked: the window may close between q's press and its release, which
            # xdotool then reports as an error; main() returning 0 shows that q worked
            subprocess.run(["xdotool", "key", "--window", window, "q"], env=env, timeout=30,
                           capture_output=True)
            if not returned.wait(60):
                raise AssertionError("q did not close the window")
        except Exception as e:   # noqa: BLE001 - the test reads it below
            seen["error"] = repr(e)
            os.kill(os.getpid(), signal.SIGINT)

    def run_window(*extra, snapshot=False, transition="none"):
        seen.clear()
        returned.clear()
        before = signal.signal(signal.SIGINT, ctrl_c)
        helper = threading.Thread(target=person, args=(snapshot,))
        running.set()
        try:
            helper.start()
            status = cli.main(["run", str(rooms), "--node", "n1", "--yaw", "30", "--pitch",
                               "-10", "--fov", "70", *extra, "--transition", transition])
        finally:
            returned.set()
            running.clear()
            helper.join()
            time.sleep(0.05)   # a late signal handled by ctrl_c before pytest's is back
            signal.signal(signal.SIGINT, before)
            gc.collect()   # the window's last objects closed while Xvfb runs (else, closed
            # later, they find it gone: "XIO: fatal IO error", and the process exits 1)
        assert status == 0 and "error" not in seen, (extra, seen, capsys.readouterr())
        assert seen["title"] == "tour: test tour - n1", seen
        assert seen["transition"] == {"none": ("none", "none"), "fly": ("fly", "fade"),
                                      "fade": ("fade", "fade")}[transition], seen

    run_window("--fullscreen", transition="fly")
    assert seen["size"] == (1600, 1000), seen   # Xvfb's screen
    run_window("--size", "96x64", "--construction", snapshot=True)
    assert seen["size"] == (96, 64), seen
    (saved,) = tmp_path.glob("*.png")
    mse = ((image(saved).astype(float) - expect) ** 2).mean()
    assert mse <= 255 ** 2 / 10 ** 4, mse                    # PSNR ≥ 40 dB


def test_ctrl_c_in_this_process_is_one_line_and_exit_130(capsys, monkeypatch):
    """A real SIGINT while `tour schema` writes (sent from its stdout's write): main()
    says so in one line and exits 130 (as the child-process test above)."""
    import io
    import signal

    armed = [True]

    def ctrl_c(signum, frame):
        if armed[0]:   # once, and never pytest's own handler
            armed[0] = False
            raise KeyboardInterrupt

    class Terminal(io.StringIO):
        def write(self, text):
            if armed[0]:
                os.kill(os.getpid(), signal.SIGINT)
            return super().write(text)

    before = signal.signal(signal.SIGINT, ctrl_c)
    try:
        monkeypatch.setattr("sys.stdout", Terminal())
        status = cli.main(["schema"])
    finally:
        armed[0] = False
        signal.signal(signal.SIGINT, before)
    assert (status, capsys.readouterr().err) == (130, "tour schema: interrupted\n")


def test_a_frame_is_column_comma_row_from_zero(capsys):
    """snapshot --frame C,R as typed: two whole numbers from 0, else argparse's line."""
    a = cli.parser().parse_args(["snapshot", "t.yaml", "-o", "o.png", "--frame", "3,1"])
    assert a.frame == (3, 1)
    assert cli.parser().parse_args(["snapshot", "t.yaml", "-o", "o.png",
                                    "--frame", "0,0"]).frame == (0, 0)
    for text, why in [("3;1", "a frame is COLUMN,ROW, like 3,1, not '3;1'"),
                      ("3,1,2", "a frame is COLUMN,ROW, like 3,1, not '3,1,2'"),
                      ("-1,0", "a frame counts from 0, not '-1,0'"),
                      ("0,-1", "a frame counts from 0, not '0,-1'")]:
        err = usage_error(capsys, "snapshot", "t.yaml", "-o", "o.png", f"--frame={text}")
        assert err.endswith(f"tour snapshot: error: argument --frame: {why}\n"), err
