"""Object nodes in tour files: written and read back unchanged, described
by the JSON Schema, and every mistake one line naming the file, line, node
and fix; `tour validate` finds missing, odd-sized and extra frames, and
`tour info` names the grid."""

import re
import shlex
from pathlib import Path

import jsonschema
import numpy as np
import pytest
import yaml
from PIL import Image

import tour
from object_tours import write_object_tour
from tour.info import info
from tour.schema import schema
from tour.tourfile import read
from tour.validate import validate


@pytest.fixture
def object_tour(tmp_path):
    return write_object_tour(tmp_path, columns=4, rows=2)


def edited(path: Path, change) -> Path:
    """The tour file with its object node's mapping changed by ``change``."""
    doc = yaml.safe_load(path.read_text())
    node = next(n for n in doc["nodes"] if n["id"] == "obj")
    change(node)
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


def test_an_object_node_is_written_and_read_back_unchanged(object_tour, tmp_path):
    t = tour.load(object_tour)
    again = tour.load(tour.tourfile.save(t, object_tour.parent / "again.yaml"))
    assert again.nodes["obj"] == t.nodes["obj"]
    o = t.nodes["obj"].object
    assert (o.columns, o.rows, o.frame, o.wrap) == (4, 2, (0, 1), True)
    assert o.path(3, 1) == object_tour.parent / "obj" / "1_03.png"


def test_the_json_schema_takes_it(object_tour):
    jsonschema.Draft202012Validator(schema()).validate(yaml.safe_load(object_tour.read_text()))


def test_a_clean_object_tour_validates(object_tour):
    assert validate(object_tour) == []


def test_info_names_the_grid(object_tour):
    line = next(l for l in info(object_tour).split("\n") if l.startswith("node obj "))
    fields = dict(f.split("=", 1) for f in shlex.split(line)[2:])
    assert fields["kind"] == "object" and fields["grid"] == "4x2"
    assert fields["frame_size"] == "160x120" and fields["hotspots"] == "3"
    assert fields["pan"] == "0,90" and fields["tilt"] == "50,-25" and fields["wrap"] == "yes"


def problems(path):
    return [p for p in read(path).problems] or validate(path)


@pytest.mark.parametrize("change,pattern", [
    (lambda n: n.pop("object"), r"node obj: 'kind: object' needs 'object:'"),
    (lambda n: n.pop("kind"), r"node obj: 'object' needs 'kind'"),
    (lambda n: n["object"].update(frames="obj/{row}.png"),
     r"node obj: object.frames 'obj/\{row\}.png' has no \{column\} but the grid has 4 columns"),
    (lambda n: n["object"].update(frames="obj/{row}_{col}.png"),
     r"has the field \{col\}: a frame pattern knows only \{column\} and \{row\}"),
    (lambda n: n["object"].update(frames="obj/{row_{column}.png"), r"fix the braces"),
    (lambda n: n["object"].update(columns=2.5), r"columns is 2.5, not a whole number"),
    (lambda n: n["object"].update(frame=[4, 0]), r"object.frame \[4, 0\] lies outside the grid"),
    (lambda n: n["object"]["hotspots"][0].update(to="x"),
     r"object.hotspots\[0\] leads to x, which is not a node"),
    (lambda n: n.update(faces="obj"), r"an object node has frames, not faces"),
    (lambda n: n.update(kind="thing"), r"kind must be one of cube, object"),
    (lambda n: n["object"].pop("distance"), r"'distance' is missing"),
])
def test_a_mistake_is_one_line_naming_the_node(object_tour, change, pattern):
    found = problems(edited(object_tour, change))
    assert len(found) == 1 and re.search(pattern, found[0]), found
    assert re.match(rf"{re.escape(str(object_tour))}:\d+: ", found[0]), found


def test_validate_finds_a_missing_frame(object_tour):
    (object_tour.parent / "obj" / "1_02.png").unlink()
    assert validate(object_tour) == [
        f"{object_tour}:{line_of(object_tour)}: node obj: frame (2, 1) obj/1_02.png is missing: bake the "
        "object (tour bake SCENE --object ID) or fix object.frames"]


def test_validate_finds_frames_of_two_sizes(object_tour):
    odd = np.zeros((100, 100, 3), np.uint8)
    Image.fromarray(odd).save(object_tour.parent / "obj" / "0_01.png")
    found = validate(object_tour)
    assert len(found) == 1 and "frames differ in size: frame (0, 0) is 160×120, frame (1, 0) " \
        "is 100×100: give every frame one size" in found[0], found


def test_validate_finds_frames_beyond_the_grid(object_tour):
    Image.fromarray(np.zeros((120, 160, 3), np.uint8)).save(object_tour.parent / "obj" / "0_04.png")
    found = validate(object_tour)
    assert len(found) == 1 and re.search(r"0_04.png exists, a frame beyond the grid of 4 columns "
                                         r"and 2 rows: fix object.columns", found[0]), found


def test_validate_finds_an_unreadable_frame(object_tour):
    (object_tour.parent / "obj" / "0_02.png").write_bytes(b"not a png")
    found = validate(object_tour)
    assert len(found) == 1 and "node obj: frame (2, 0): " in found[0], found


def line_of(path) -> int:
    lines = path.read_text().splitlines()
    return next(i for i, l in enumerate(lines, 1) if l.strip() == "- id: obj")


@pytest.mark.parametrize("frames", ["obj/{column:999999999d}{row}.png",
                                    "obj/{row}{column[0]}.png", "obj/{row}{column.real}.png",
                                    "obj/{row}{column:s}.png"])
def test_a_hostile_frame_pattern_is_one_line(object_tour, frames):
    found = problems(edited(object_tour, lambda n: n["object"].update(frames=frames)))
    assert len(found) == 1 and "node obj: object.frames" in found[0], found


def test_far_away_numbers_draw_nothing_and_break_nothing(object_tour):
    def far(n):
        n["object"].update(distance=1e300, center=[1e300, -1e300, 0.0])
        n["object"]["hotspots"][0]["point"] = [1e308, 1e308, -1e308]
    t = tour.load(edited(object_tour, far))
    from tour.viewer import Viewer

    v = Viewer(t, size=(160, 120), offscreen=True, node="obj", transition="none")
    try:
        v.drag((10, 10), (50, 10))
        v.screenshot()
        assert v.state.frame == (1, 1)
    finally:
        v.close()
