"""Nothing is written or deleted outside the output the user named: unsafe
node ids are refused (by the schema and the loader), `tour bake --tour`,
`tour snapshot --all` and the viewer's `s` key stay inside their folders, a
crafted manifest is refused rather than followed, and a bake keeps the
user's own hidden files."""

import json
import re
from pathlib import Path

import jsonschema
import pytest

from cli_runs import one_line, tour_cli, tree, without
from scene_models import walls_model
from tour.bake import bake
from tour.errors import TourError
from tour.export.snapshot import snapshot_command
from tour.model import Node, Tour
from tour.schema import id_problem, schema
from tour.tourfile import load, read
from tours import make_tour
from viewer_tours import loader, smooth_cube

BAD_IDS = ["../../x", "a/b", "/tmp/tour-escape", ".hidden", "a..b", "x" * 65, "a\\b",
           "a\u202eb", "a b", "-x", "é"]
GOOD_IDS = ["g1", "floor0-05", "a.b_c-D", "7", "x" * 64]


def tour_with_id(path: Path, node_id: str) -> Path:
    path.write_text("name: t\nnodes:\n  - id: " + json.dumps(node_id) + "\n"
                    "    position: [1, 1]\n    faces: a/\n", encoding="utf-8")
    return path


@pytest.fixture(scope="module")
def walls(tmp_path_factory):
    return walls_model(tmp_path_factory.mktemp("scene") / "walls.obj")


# --- the id rule -------------------------------------------------------------------


@pytest.mark.parametrize("node_id", BAD_IDS)
def test_an_unsafe_id_is_one_line_naming_file_line_and_the_rule(tmp_path, node_id):
    problems = read(tour_with_id(tmp_path / "t.yaml", node_id)).problems
    assert len(problems) == 1, problems
    line = problems[0]
    assert line.startswith(f"{tmp_path / 't.yaml'}:3: ")
    assert repr(node_id if len(node_id) <= 40 else node_id[:37] + "...") in line
    assert "letters, digits" in line and "at most 64" in line
    assert "\u202e" not in line and "\n" not in line


@pytest.mark.parametrize("node_id", GOOD_IDS)
def test_safe_ids_load(tmp_path, node_id):
    assert list(load(tour_with_id(tmp_path / "t.yaml", node_id)).nodes) == [node_id]


def test_floor_ids_and_links_keep_the_same_rule(tmp_path):
    path = tmp_path / "t.yaml"
    path.write_text("name: t\nfloors:\n  ../up: {z: 3}\nnodes:\n  - id: a\n"
                    "    position: [1, 1]\n    faces: a/\n    links: [/etc/x]\n")
    problems = read(path).problems
    assert len(problems) == 2
    assert ":3: " in problems[0] and "'../up'" in problems[0]
    assert ":8: " in problems[1] and "'/etc/x'" in problems[1]


def test_the_schema_says_the_rule_and_agrees_with_the_loader():
    ids = schema()["$defs"]["node"]["properties"]["id"]["anyOf"][0]
    assert ids["maxLength"] == 64
    validator = jsonschema.Draft202012Validator({"type": "string", **ids},
                                                format_checker=None)
    for node_id in BAD_IDS + GOOD_IDS + ["a.", "a-", "_a", "a_", "..", "a/"]:
        assert validator.is_valid(node_id) == (id_problem(node_id) is None), node_id
        assert (re.search(ids["pattern"], node_id) is not None) == (id_problem(node_id) is None)


# --- bake --tour, snapshot --all, the viewer's s ----------------------------------------


@pytest.mark.parametrize("node_id", ["../../escaped", "a/b", "ABSOLUTE"])
def test_bake_refuses_an_unsafe_id_before_writing_anything(walls, tmp_path, node_id):
    node_id = str(tmp_path / "abs" / "x") if node_id == "ABSOLUTE" else node_id
    (tmp_path / "work").mkdir()
    path = tour_with_id(tmp_path / "work" / "t.yaml", node_id)
    before = tree(tmp_path)
    line = one_line(tour_cli("bake", walls, "--tour", path, "-o", tmp_path / "work" / "out",
                             "--size", "8", "--workers", "1"))
    assert "t.yaml:3:" in line and "letters, digits" in line
    assert tree(tmp_path) == before


@pytest.mark.parametrize("node_id", ["../../escaped", "a/b", "ABSOLUTE"])
def test_snapshot_all_refuses_an_unsafe_id_before_writing_anything(tmp_path, node_id):
    node_id = str(tmp_path / "abs" / "x") if node_id == "ABSOLUTE" else node_id
    (tmp_path / "work").mkdir()
    path = tour_with_id(tmp_path / "work" / "t.yaml", node_id)
    before = tree(tmp_path)
    line = one_line(tour_cli("snapshot", path, "--all", "--projection", "cross",
                             "--size", "64x64", "-o", tmp_path / "work" / "shots"))
    assert "t.yaml:3:" in line
    assert tree(tmp_path) == before


@pytest.mark.parametrize("pattern", ["shots/{node:>99999999}.png", "shots/{nodes}.png",
                                     "shots/{node}/../../../x{node}.png", "shots/{}{node}.png"])
def test_snapshot_all_refuses_patterns_that_are_not_plain_node_substitution(tmp_path, pattern):
    path = make_tour(tmp_path / "t", count=2, n=16)
    before = tree(tmp_path)
    one_line(tour_cli("snapshot", path, "--all", "--projection", "cross", "--size", "64x64",
                      "-o", pattern, cwd=tmp_path))
    assert tree(tmp_path) == before


def test_snapshot_all_keeps_stray_braces_as_text(tmp_path):
    path = make_tour(tmp_path / "t", count=2, n=16)
    r = tour_cli("snapshot", path, "--all", "--projection", "cross", "--size", "64x64",
                 "-o", "shots/a{b/{node}}.png", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert sorted(p.name for p in (tmp_path / "shots" / "a{b").iterdir()) == ["n0}.png", "n1}.png"]


def test_snapshot_all_of_a_tour_built_in_python_stays_in_its_folder(tmp_path):
    t = load(make_tour(tmp_path / "t", count=2, n=16))
    for old, new in (("n0", "../escaped"), ("n1", str(tmp_path / "abs"))):
        node = t.nodes.pop(old)
        node.id = new
        t.nodes[new] = node
    t.start = "../escaped"
    shots = tmp_path / "shots"
    shots.mkdir()
    before = tree(tmp_path)
    with pytest.raises(TourError, match="outside the folder"):
        snapshot_command(t, shots, every=True, projection="cross", size=(64, 64))
    assert tree(tmp_path) == before
    del t.nodes["../escaped"]
    t.start = str(tmp_path / "abs")
    written = snapshot_command(t, shots, every=True, projection="cross", size=(64, 64))
    assert len(written) == 1 and shots in written[0].parents  # "shots/" + "/tmp/…/abs.png"
    assert without(tree(tmp_path), tmp_path, shots) == without(before, tmp_path, shots)


@pytest.mark.parametrize("node_id", ["../../escaped", "ABSOLUTE"])
def test_the_viewer_s_key_saves_only_inside_its_folder(tmp_path, node_id):
    from tour.viewer import Viewer

    node_id = str(tmp_path / "abs") if node_id == "ABSOLUTE" else node_id
    t = Tour("t", {node_id: Node(node_id, 0.0, 0.0)}, node_id)
    shots = tmp_path / "a" / "b" / "shots"
    shots.mkdir(parents=True)
    before = tree(tmp_path)
    v = Viewer(t, size=(64, 48), offscreen=True, transition="none",
               loader=loader({node_id: smooth_cube(16)}), snapshots=shots)
    try:
        v.press("s")
        assert "snapshot not saved" in v.message and "outside" in v.message
        with pytest.raises(TourError, match="outside the snapshots folder"):
            v.save_snapshot()
    finally:
        v.close()
    assert tree(tmp_path) == before


# --- the manifest ------------------------------------------------------------------------


def one_node_tour(path: Path, node_id: str = "a", x: float = 1.0) -> Path:
    path.write_text(f"name: t\nnodes:\n  - id: {node_id}\n    position: [{x}, 1]\n")
    return path


@pytest.mark.parametrize("victim", ["ABSOLUTE", "../x", "nodes/../../x"])
def test_a_crafted_manifest_is_refused_not_followed(walls, tmp_path, victim):
    out = tmp_path / "out"
    bake(walls, out, tour=one_node_tour(tmp_path / "a.yaml"), size=8, workers=1)
    target = tmp_path / "x"
    target.write_text("the user's")
    rel = str(target) if victim == "ABSOLUTE" else victim
    manifest = json.loads((out / "manifest.json").read_text())
    manifest["faces"]["gone/px"] = {"settings": "0" * 16, "files": {rel: "0" * 64}}
    (out / "manifest.json").write_text(json.dumps(manifest))
    before = tree(tmp_path)
    line = one_line(tour_cli("bake", walls, "--tour", tmp_path / "a.yaml", "-o", out,
                             "--size", "8", "--workers", "1"))
    assert "manifest" in line and "--force" in line and "delete it" in line
    assert tree(tmp_path) == before
    r = tour_cli("bake", walls, "--tour", tmp_path / "a.yaml", "-o", out, "--size", "8",
                 "--workers", "1", "--force")
    assert r.returncode == 0, r.stderr
    assert without(tree(tmp_path), tmp_path, out) == without(before, tmp_path, out)
    assert target.read_text() == "the user's"


def test_a_manifest_entry_through_a_symlink_out_of_the_output_is_refused(walls, tmp_path):
    out = tmp_path / "out"
    bake(walls, out, tour=one_node_tour(tmp_path / "a.yaml"), size=8, workers=1)
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    (elsewhere / "px.jpg").write_bytes((out / "nodes" / "a" / "px.jpg").read_bytes())
    manifest = json.loads((out / "manifest.json").read_text())
    manifest["faces"]["gone/px"] = {**manifest["faces"]["a/px"],
                                    "files": {"nodes/gone/px.jpg":
                                              manifest["faces"]["a/px"]["files"]["nodes/a/px.jpg"]}}
    (out / "manifest.json").write_text(json.dumps(manifest))
    (out / "nodes" / "gone").symlink_to(elsewhere)
    before = tree(tmp_path)
    line = one_line(tour_cli("bake", walls, "--tour", tmp_path / "a.yaml", "-o", out,
                             "--size", "8", "--workers", "1"))
    assert "outside" in line
    assert tree(tmp_path) == before


def test_hidden_files_stay_across_a_bake_and_a_smaller_rebake(walls, tmp_path):
    out = tmp_path / "out"
    mine = {"nodes/.gitkeep": b"", "plans/.keep": b"", ".notes": b"mine",
            "nodes/b/.mine": b"kept", "nodes/a/.px.jpg.swp": b"editor"}
    for rel, data in mine.items():
        (out / rel).parent.mkdir(parents=True, exist_ok=True)
        (out / rel).write_bytes(data)
    two = tmp_path / "two.yaml"
    two.write_text("name: t\nnodes:\n  - id: a\n    position: [1, 1]\n    links: [b]\n"
                   "  - id: b\n    position: [2, 1]\n")
    bake(walls, out, tour=two, size=8, workers=1)
    assert (out / "nodes" / "b" / "px.jpg").exists()
    changed = out / "nodes" / "b" / "nz.jpg"
    changed.write_bytes(b"edited by hand")
    leftover = out / "nodes" / "a" / ".py.jpg.k3x9q2ab.tour-tmp.jpg"  # a killed bake's
    leftover.write_bytes(b"half")
    unmarked = out / "plans" / ".floor0.png.k3x9q2ab.png"  # of a bake before the mark
    unmarked.write_bytes(b"half")
    bake(walls, out, tour=one_node_tour(tmp_path / "a.yaml"), size=8, workers=1)
    for rel, data in mine.items():
        assert (out / rel).read_bytes() == data, rel
    assert not leftover.exists() and not unmarked.exists()
    assert changed.read_bytes() == b"edited by hand"  # not what the bake wrote: kept
    assert sorted(p.name for p in (out / "nodes" / "b").iterdir()) == [".mine", "nz.jpg"]
    assert "nodes/b/px" not in (out / "manifest.json").read_text()


def test_relative_outputs_are_relative_to_the_current_folder(walls, tmp_path):
    r = tour_cli("bake", walls, "--tour", one_node_tour(tmp_path / "a.yaml"), "-o", "out",
                 "--size", "8", "--workers", "1", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    t = load(tmp_path / "out" / "tour.yaml")
    assert t.nodes["a"].load_cube().size == 8
    r = tour_cli("snapshot", "out/tour.yaml", "--all", "--projection", "cross",
                 "--size", "32x32", "-o", "shots/{node}.png", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert [p.name for p in (tmp_path / "shots").iterdir()] == ["a.png"]
