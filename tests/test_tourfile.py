"""Reading and writing tour files: the format of common.md, line-numbered
errors, safe YAML only, atomic saves."""

import os
from pathlib import Path

import pytest

import tour
from tour import tourfile
from tour.errors import TourError
from tour.model import Link, View
from tours import HOUSE, write_house


def test_load_reads_every_field(tmp_path):
    t = tour.load(write_house(tmp_path))
    assert t.name == "Test house" and t.start == "g1" and t.eye_height == 1.6
    ground = t.floors["ground"]
    assert ground.name == "Ground floor" and ground.extent == (-1.0, -2.0, 13.0, 11.0)
    assert ground.plan == tmp_path / "plans" / "ground.png"
    g1 = t.node("g1")
    assert (g1.x, g1.y, g1.z, g1.floor, g1.title) == (2.5, 3.0, None, "ground", "Living room")
    assert g1.faces == tmp_path / "g1" / "{face}.png"
    assert g1.view == View(10, -5, 0, 80)
    assert g1.links == [Link("g2"), Link("g3", one_way=True)]
    assert t.node("g2").yaw_offset == 90 and t.node("g2").faces == tmp_path / "g2"
    assert t.node("g3").faces == [tmp_path / "g3" / f"{f}.png" for f in tour.FACES]
    assert t.eye("g3") == (5.0, 6.0, 1.75) and t.eye("g1") == (2.5, 3.0, 1.6)
    assert t.neighbours("g3") == ["g2"]  # g1 → g3 is one way


def test_loaded_faces_open(tmp_path):
    t = tour.load(write_house(tmp_path, n=16))
    assert all(n.load_cube().size == 16 for n in t.nodes.values())


def test_defaults(tmp_path):
    p = tmp_path / "t.yaml"
    p.write_text("name: x\nfloors: {only: {}}\nnodes:\n  - id: 7\n    position: [0, 1]\n")
    t = tour.load(p)
    assert t.start == "7" and t.eye_height == 1.6
    assert t.node("7").floor == "only"  # the one floor there is
    assert t.node("7").faces is None and t.node("7").view is None


def test_save_round_trip(tmp_path):
    t = tour.load(write_house(tmp_path))
    out = tmp_path / "copy" / "again.yaml"
    out.parent.mkdir()
    tourfile.save(t, out)
    again = tour.load(out)
    assert again.nodes == t.nodes and again.floors == t.floors
    assert (again.name, again.start, again.eye_height) == (t.name, t.start, t.eye_height)
    text = out.read_text()
    assert "../g1/{face}.png" in text and str(tmp_path) not in text  # relative paths
    assert os.listdir(out.parent) == ["again.yaml"]  # no temporary file left


def test_save_refuses_nan_and_leaves_nothing(tmp_path):
    t = tour.load(write_house(tmp_path))
    t.node("g1").x = float("nan")
    out = tmp_path / "out.yaml"
    with pytest.raises(TourError, match="finite"):
        tourfile.save(t, out)
    assert not out.exists() and not list(tmp_path.glob(".out.yaml*"))


def test_anchors_and_merge_keys_are_plain_yaml(tmp_path):
    p = tmp_path / "t.yaml"
    p.write_text("name: x\nnodes:\n  - &base {id: a, position: [0, 0], view: &v {fov: 70}}\n"
                 "  - {<<: *base, id: b, view: *v, links: [a]}\n")
    t = tour.load(p)
    assert t.node("b").view.fov == 70 and t.node("b").links == [Link("a")]


@pytest.mark.parametrize("change, message", [
    (("    title: Kitchen\n", "    title: Kitchen\n    titel: x\n"),
     "house.yaml:22: node g2: unknown key 'titel': did you mean 'title'?"),
    (("position: [5.0, 6.0, 1.75]", "position: [5.0, .nan, 1.75]"),
     "house.yaml:26: node g3: position[1] is nan, not a finite number"),
    (("    links: [g3]\n", "    links: [g3, g4]\n"),
     "house.yaml:24: node g2: links to g4, which is not a node"),
    (("start: g1", "start: g0"), "house.yaml:2: start g0 is not a node: use one of g1, g2, g3"),
    (("  - id: g3", "  - id: g2"), "house.yaml:25: node g2: the id g2 is used twice (also line 18)"),
    (("    floor: ground\n    faces: [", "    floor: attic\n    faces: ["),
     "house.yaml:27: node g3: floor attic is not declared: use one of ground"),
    (("extent: [-1.0, -2.0, 13.0, 11.0]", "extent: [-1.0, 12.0, 13.0, 11.0]"),
     "house.yaml:9: floor ground: extent [-1.0, 12.0, 13.0, 11.0] is empty"),
    (("{yaw: 10, pitch: -5, roll: 0, fov: 80}", "{yaw: 10, pitch: -95}"),
     "house.yaml:16: node g1: view.pitch is -95, out of range: use -90 ≤ value ≤ 90"),
    (("{to: g3, one_way: true}", "{to: g3, one_way: 1}"),
     "house.yaml:17: node g1: links[1].one_way must be true or false, not the number 1"),
])
def test_errors_name_file_line_node_and_fix(tmp_path, change, message):
    write_house(tmp_path, n=4, text=HOUSE.replace(*change))
    with pytest.raises(TourError) as e:
        tour.load(tmp_path / "house.yaml")
    assert message in str(e.value)
    assert str(e.value).startswith(str(tmp_path / "house.yaml"))
    assert "\n" not in str(e.value)


def test_read_collects_every_problem(tmp_path):
    p = tmp_path / "t.yaml"
    p.write_text("name: x\nnodes:\n  - {id: a, position: [0, 0], links: [a, zz]}\n"
                 "  - {id: b, position: [inf, 0], colour: red}\n")
    r = tourfile.read(p)
    assert len(r.problems) == 4, r.problems
    assert list(r.tour.nodes) == ["a"]  # b is left out, a is kept


def test_python_tags_are_refused(tmp_path):
    p = tmp_path / "t.yaml"
    p.write_text("name: !!python/object/apply:os.system ['touch pwned']\nnodes: []\n")
    with pytest.raises(TourError, match="tag !!python/object/apply:os.system is not allowed"):
        tour.load(p)
    assert not (tmp_path / "pwned").exists() and not Path("pwned").exists()


def test_alias_bomb_is_refused_quickly(tmp_path):
    lines = ["a: &a [x, x, x, x, x, x, x, x, x, x]"]
    lines += [f"{c}: &{c} [{', '.join([f'*{p}'] * 10)}]" for p, c in zip("abcdefgh", "bcdefghi")]
    p = tmp_path / "t.yaml"
    p.write_text("\n".join(lines) + "\nname: x\nnodes: []\n")
    with pytest.raises(TourError, match="alias bomb"):
        tour.load(p)


def test_saved_tour_file_is_readable_by_others(tmp_path):
    """Not the private 0600 a temporary file is made with."""
    t = tour.load(write_house(tmp_path))
    mask = os.umask(0o022)
    try:
        out = tourfile.save(t, tmp_path / "again.yaml")
    finally:
        os.umask(mask)
    assert out.stat().st_mode & 0o777 == 0o644
