"""The commands and flags of `tour` that only a `python -m tour` subprocess ran
before (invisible to mutation testing): `tour bake --object` and each argument it
passes on, `tour bake`'s --quality, --depth-size, --no-depth, --environment and
--open, `tour import`, `tour export`, and `tour snapshot`'s --toward, --at and
--frame, all through `tour.cli.main` in this process on tiny scenes."""

from pathlib import Path

import numpy as np
import pytest
import yaml
from PIL import Image

import tour
from object_tours import write_object_tour
from test_bake_run import rendered
# walls: two rooms side by side (x -0.2..8.2, y -0.2..4.2, z -0.2..2.8), a door off
# centre; plan: one node a at (1, 1); rooms: three direction rooms of 16² faces, n0 n1 n2
from test_cli_inprocess import image, plan, refused, rooms, run, walls  # noqa: F401 (fixtures)
from tour import depth
from tour.formats import export_tour, import_tour
from tour.images import read_image


def grid_of(tour_file, node="m") -> dict:
    """The object grid of node ``node`` as the tour file says it."""
    nodes = {n["id"]: n for n in yaml.safe_load(Path(tour_file).read_text())["nodes"]}
    assert nodes[node]["kind"] == "object"
    return nodes[node]


def frame_sizes(out, node="m") -> dict:
    return {p.name: Image.open(p).size for p in sorted(Path(out, "objects", node).glob("*.jpg"))}


# ---- bake --object ----------------------------------------------------------------------

#: an object bake of 2 frames at 32x24, quick with the vtk renderer
SMALL = ("--object", "m", "--columns", "2", "--rows", "1", "--size", "32x24", "--workers", "1")


@pytest.mark.parametrize("where", [("--tour", "PLAN"), ("--grid", "2")])
def test_object_refuses_tour_and_grid(capsys, walls, plan, tmp_path, where):
    where = [str(plan) if w == "PLAN" else w for w in where]
    out = tmp_path / "o"
    assert refused(capsys, "bake", walls, "-o", out, *SMALL, *where) == (
        "tour bake: --object bakes one object node: leave out --tour and --grid\n")
    assert not out.exists()


def test_object_frames_are_1024x768_unless_asked(capsys, walls, tmp_path):
    out = tmp_path / "o"
    assert run(capsys, "bake", walls, "-o", out, "--object", "m", "--columns", "1",
               "--rows", "1", "--workers", "1") == (0, "", "")
    assert frame_sizes(out) == {"0_0.jpg": (1024, 768)}
    node = grid_of(out / "tour.yaml")
    assert node["position"] == [4, 2] and node["title"] == "m"
    # the model's box centre; the defaults: 40°, the first tilt 60° down
    grid = node["object"]
    assert (grid["center"], grid["fov"], grid["tilt"]) == ([4, 2, 1.3], 40, [60, 0])
    assert (grid["columns"], grid["rows"]) == (1, 1)


def test_object_passes_on_what_the_user_asked(capsys, walls, tmp_path):
    out, elsewhere = tmp_path / "o", tmp_path / "else" / "walk.yaml"
    assert run(capsys, "bake", walls, "-o", out, "--object", "m", "--columns", "2",
               "--rows", "2", "--size", "32x24", "--center", "3", "1", "1.2", "--radius", "9",
               "--tilt", "30", "10", "--frame-fov", "50", "--renderer", "vtk", "--up", "z",
               "--tour-file", elsewhere, "--workers", "1") == (0, "", "")
    assert frame_sizes(out) == {f"{r}_{c}.jpg": (32, 24) for r in (0, 1) for c in (0, 1)}
    assert not (out / "tour.yaml").exists()
    grid = grid_of(elsewhere)["object"]
    assert (grid["center"], grid["distance"], grid["columns"], grid["rows"]) == (
        [3, 1, 1.2], 9, 2, 2)
    assert (grid["tilt"], grid["fov"], grid["pan"]) == ([30, -20], 50, [0, 180])
    # the same frames as the library's, asked for in its own words
    again = tmp_path / "again"
    tour.bake.objects.bake_object(walls, again, "m", center=(3, 1, 1.2), radius=9, columns=2,
                                  rows=2, tilt=(30, 10), size=(32, 24), fov=50, workers=1)
    for name in frame_sizes(out):
        assert np.array_equal(image(out / "objects" / "m" / name),
                              image(again / "objects" / "m" / name)), name


def test_object_size_n_is_a_square_frame(capsys, walls, tmp_path):
    out = tmp_path / "o"
    assert run(capsys, "bake", walls, "-o", out, *SMALL, "--size", "16") == (0, "", "")
    assert frame_sizes(out) == {"0_0.jpg": (16, 16), "0_1.jpg": (16, 16)}


def test_object_cut_and_up_move_the_box_centre(capsys, walls, tmp_path):
    """--cut 1.5 leaves out the model above 1.5 m (the box's z: -0.2..1.5) and names
    the node a dollhouse; --up y stands the model's y axis up (its z: -0.2..4.2)."""
    cut, up = tmp_path / "cut", tmp_path / "up"
    assert run(capsys, "bake", walls, "-o", cut, *SMALL, "--cut", "1.5") == (0, "", "")
    node = grid_of(cut / "tour.yaml")
    assert node["title"] == "Dollhouse" and node["object"]["center"] == [4, 2, 0.65]
    assert run(capsys, "bake", walls, "-o", up, *SMALL, "--up", "y") == (0, "", "")
    assert grid_of(up / "tour.yaml")["object"]["center"][2] == 2


def test_object_refusals_of_what_it_passes_on(capsys, walls, tmp_path):
    out = tmp_path / "o"
    args = ("bake", walls, "-o", out, *SMALL)
    assert refused(capsys, *args, "--renderer", "povray") == (
        f"tour bake: {walls}: the povray renderer cannot read a .obj file; use --renderer vtk, "
        "or leave --renderer out\n")
    assert refused(capsys, *args, "--option", "ssaa=two") == (
        f"tour bake: {walls}: option 'ssaa=two' needs a int value\n")
    no_workers = args[:-2]
    assert SMALL[-2:] == ("--workers", "1")
    assert refused(capsys, *no_workers, "--workers", "-1") == (
        "tour bake: --workers needs at least 1 process, not -1\n")
    err = refused(capsys, *no_workers, "--scheduler", "bogus://h:1")
    assert err.startswith("tour bake: --scheduler bogus://h:1: not a Dask scheduler address "
                          "(unknown address scheme 'bogus'"), err
    assert err.endswith("; give one like tcp://host:8786\n"), err
    assert frame_sizes(out) == {}


def test_a_scheduler_address_dask_cannot_read_is_one_line_for_faces_too(capsys, walls, plan,
                                                                          tmp_path):
    err = refused(capsys, "bake", walls, "-o", tmp_path / "o", "--tour", plan, "--size", "8",
                  "--scheduler", "inproc")
    assert err.startswith("tour bake: --scheduler inproc: not a Dask scheduler address ("), err
    assert err.endswith("); give one like tcp://host:8786\n"), err


def test_object_force_renders_the_frames_again(capsys, walls, tmp_path):
    out = tmp_path / "o"
    args = ("bake", walls, "-o", out, *SMALL)
    assert run(capsys, *args) == (0, "", "")
    assert run(capsys, *args) == (0, "", "")
    assert len(rendered(out)) == 2          # done: nothing again
    frame = out / "objects" / "m" / "0_1.jpg"
    first = image(frame)
    Image.fromarray(np.zeros_like(first)).save(frame)   # a frame spoilt by hand
    assert run(capsys, *args, "--force") == (0, "", "")
    assert len(rendered(out)) == 4
    assert np.array_equal(image(frame), first)


def test_object_scene_commands_run_only_when_allowed(capsys, tmp_path):
    marker = tmp_path / "marker"
    scene = tmp_path / "s.rad"
    scene.write_text("void glow red\n0\n0\n4 1 0 0 0\nred sphere ball\n0\n0\n4 0 3 1.6 1\n"
                     f"!echo made > {marker}\n")
    args = ("bake", scene, "-o", tmp_path / "o", *SMALL, "--center", "0", "3", "1.6",
            "--radius", "5")
    assert refused(capsys, *args) == (
        f"tour bake: {scene}:9: the scene runs the command '!echo made > {marker}'; pass "
        "--allow-scene-commands to run scene commands; they run programs through the shell "
        "with your permissions\n")
    assert not marker.exists()
    assert run(capsys, *args, "--allow-scene-commands") == (0, "", "")
    assert marker.read_text() == "made\n"
    assert (tmp_path / "o" / "objects" / "m" / "0_1.hdr").exists()


# ---- bake: quality, depth, environment, open -----------------------------------------

def test_bake_quality_is_the_flag_else_tour_quality_else_good(capsys, walls, plan, tmp_path,
                                                             monkeypatch):
    """A bake done again with the same preset renders nothing; another one, all six."""
    out = tmp_path / "o"
    args = ("bake", walls, "-o", out, "--tour", plan, "--size", "8", "--workers", "1",
            "--no-depth")
    monkeypatch.delenv("TOUR_QUALITY")
    assert run(capsys, *args) == (0, "", "")
    assert run(capsys, *args, "--quality", "good") == (0, "", "")
    assert len(rendered(out)) == 6                 # good: as without --quality
    monkeypatch.setenv("TOUR_QUALITY", "best")
    assert run(capsys, *args, "--quality", "good") == (0, "", "")
    assert len(rendered(out)) == 6                 # the flag before the variable
    assert run(capsys, *args) == (0, "", "")
    assert len(rendered(out)) == 12                # best, from the variable
    assert run(capsys, *args, "--quality", "best") == (0, "", "")
    assert len(rendered(out)) == 12
    monkeypatch.setenv("TOUR_QUALITY", "bogus")
    assert refused(capsys, *args) == (
        "tour bake: --quality must be one of draft, good, best, not 'bogus'\n")


def test_bake_depth_faces_default_size_and_none(capsys, walls, plan, tmp_path):
    """Depth faces a quarter of --size unless --depth-size; none with --no-depth; and
    1024 px faces unless --size."""
    args = ("bake", walls, "--tour", plan, "--workers", "1")
    for extra, n, d in ((("--size", "16"), 16, 4), (("--size", "16", "--depth-size", "8"), 16, 8),
                        (("--no-depth",), 1024, None)):
        out = tmp_path / "-".join(extra)
        assert run(capsys, *args, "-o", out, *extra) == (0, "", ""), extra
        assert read_image(out / "nodes" / "a" / "px.jpg").shape == (n, n, 3), extra
        t = tour.load(out / "tour.yaml")
        if d is None:
            assert t.nodes["a"].depth is None and not list(out.rglob("*.depth.*")), extra
        else:
            assert depth.face_size(out / "nodes" / "a" / "px.depth.exr") == (d, d), extra


def test_bake_environment_and_open_reach_the_bake(capsys, walls, plan, tmp_path):
    args = ("bake", walls, "-o", tmp_path / "o", "--tour", plan, "--size", "8")
    sky = tmp_path / "sky.hdr"
    assert refused(capsys, *args, "--environment", sky) == (
        f"tour bake: {sky}: no such environment image; give an equirectangular .hdr, .exr, "
        ".png or .jpg file\n")
    assert refused(capsys, *args, "--open", "IfcDoor*") == (
        f"tour bake: {walls}: --open finds parts by name in models assimp reads (.3mf .ase "
        ".blend .dae .dxf .fbx .ifc .lwo .off .x); a .obj file keeps no part names\n")


# ---- snapshot --toward --at --frame ----------------------------------------------------

def test_snapshot_toward_and_at_draw_that_frame_of_the_flight(capsys, rooms, tmp_path):
    size = (32, 24)
    shots = {}
    for at in ("0.2", "0.7"):
        out = tmp_path / f"{at}.png"
        assert run(capsys, "snapshot", rooms, "--node", "n0", "--toward", "n1", "--at", at,
                   "--size", "32x24", "-o", out) == (0, "", "")
        shots[at] = image(out)
        assert np.array_equal(shots[at], tour.snapshot(str(rooms), node="n0", toward="n1",
                                                       at=float(at), size=size)), at
    assert not np.array_equal(shots["0.2"], shots["0.7"])
    assert not np.array_equal(shots["0.2"], tour.snapshot(str(rooms), node="n0", size=size))
    assert not np.array_equal(shots["0.2"], tour.snapshot(str(rooms), node="n0", toward="n1",
                                                          size=size))   # at 0.5


def test_snapshot_frame_picks_the_object_frame(capsys, tmp_path):
    path = write_object_tour(tmp_path, size=(64, 48), columns=4, rows=3, faces=16)
    out = tmp_path / "f.png"
    assert run(capsys, "snapshot", path, "--node", "obj", "--frame", "3,2", "--size", "64x48",
               "-o", out) == (0, "", "")
    expect = tour.snapshot(str(path), node="obj", frame=(3, 2), size=(64, 48))
    assert np.array_equal(image(out), expect)
    assert not np.array_equal(expect, tour.snapshot(str(path), node="obj", size=(64, 48)))


# ---- import, export -------------------------------------------------------------------

def files(folder) -> dict:
    return {p.relative_to(folder).as_posix(): p.read_bytes()
            for p in sorted(Path(folder).rglob("*")) if p.is_file()}


def test_export_writes_the_site_export_tour_writes(capsys, rooms, tmp_path):
    site = tmp_path / "site"
    assert run(capsys, "export", rooms, "--to", "pannellum", "-o", site) == (0, "", "")
    mine = files(site)
    assert mine and mine == files(export_tour(rooms, "pannellum", tmp_path / "lib"))


def test_import_prints_its_report_and_writes_the_tour(capsys, rooms, tmp_path):
    site = export_tour(rooms, "pannellum", tmp_path / "site")
    lib = tmp_path / "lib" / "t.yaml"
    lib.parent.mkdir()
    _, report = import_tour(site, lib)
    assert report
    mine = tmp_path / "cli" / "t.yaml"
    mine.parent.mkdir()
    status, out, err = run(capsys, "import", site, "-o", mine, "--from", "pannellum")
    assert (status, err) == (0, "")
    assert out == "".join(f"{line}\n" for line in report).replace(str(lib.parent),
                                                                   str(mine.parent))
    assert sorted(tour.load(mine).nodes) == ["n0", "n1", "n2"]
    # --from reaches import_tour, which tells the format the site is in
    assert refused(capsys, "import", site, "-o", tmp_path / "x.yaml", "--from", "marzipano") == (
        f"tour import: {site}: is a pannellum tour, not a marzipano one: give --from pannellum, "
        "or leave --from out\n")
    assert not (tmp_path / "x.yaml").exists()
