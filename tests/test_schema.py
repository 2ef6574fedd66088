"""The JSON Schema of tour files: valid draft 2020-12, accepts good tours,
refuses bad ones, and agrees with the loader (both come from tour.schema's
one description of the format)."""

import json
import subprocess
import sys
from pathlib import Path

import jsonschema
import pytest
import yaml

from tour import tourfile
from tour.schema import schema
from tours import HOUSE

ROOT = Path(__file__).resolve().parent.parent
BAD = Path(__file__).resolve().parent / "bad"
validator = jsonschema.Draft202012Validator(schema())

GOOD = [
    HOUSE,
    "name: minimal\nnodes:\n  - {id: a, position: [0, 0]}\n",
    "name: ids as numbers\nstart: 2\nnodes:\n  - {id: 1, position: [0, 0], links: [2]}\n"
    "  - {id: 2, position: [1, 0, 1.7], faces: hall.cross.png, layout: cross}\n",
]


def test_schema_is_draft_2020_12_with_descriptions():
    s = schema()
    jsonschema.Draft202012Validator.check_schema(s)
    assert s["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    node = s["$defs"]["node"]
    assert set(node["properties"]) >= {"id", "position", "faces", "links", "view", "yaw_offset"}
    assert all("description" in p for p in node["properties"].values())
    assert node["additionalProperties"] is False


def test_cli_prints_it():
    r = subprocess.run([sys.executable, "-m", "tour", "schema"], cwd=ROOT, capture_output=True,
                       text=True, env={"PYTHONPATH": str(ROOT), "PATH": ""})
    assert r.returncode == 0 and json.loads(r.stdout) == schema()


@pytest.mark.parametrize("text", GOOD)
def test_good_tours_validate(text):
    validator.validate(yaml.safe_load(text))


# Documents with key or type mistakes (what a schema can say).
STRUCTURE = [
    "nodes: [{id: a, position: [0, 0]}]",
    "name: x\nnodes: []",
    "name: x\nnodes: {a: 1}",
    "name: 3\nnodes: [{id: a, position: [0, 0]}]",
    "name: x\ncolour: red\nnodes: [{id: a, position: [0, 0]}]",
    "name: x\nnodes: [{id: a, position: [0]}]",
    "name: x\nnodes: [{id: a, position: [0, 0, 0, 0]}]",
    "name: x\nnodes: [{id: a, position: ['1', 0]}]",
    "name: x\nnodes: [{id: a, position: [true, 0]}]",
    "name: x\nnodes: [{id: a}]",
    "name: x\nnodes: [{position: [0, 0]}]",
    "name: x\nnodes: [{id: [a], position: [0, 0]}]",
    "name: x\nnodes: [{id: a, position: [0, 0], titel: t}]",
    "name: x\nnodes: [{id: a, position: [0, 0], links: b}]",
    "name: x\nnodes: [{id: a, position: [0, 0], links: [{to: b, one_way: 1}]}]",
    "name: x\nnodes: [{id: a, position: [0, 0], links: [{one_way: true}]}]",
    "name: x\nnodes: [{id: a, position: [0, 0], faces: [a, b]}]",
    "name: x\nnodes: [{id: a, position: [0, 0], faces: ''}]",
    "name: x\nnodes: [{id: a, position: [0, 0], view: {fov: 180}}]",
    "name: x\nnodes: [{id: a, position: [0, 0], view: {pitch: 91}}]",
    "name: x\nnodes: [{id: a, position: [0, 0], view: {zoom: 2}}]",
    "name: x\neye_height: 0\nnodes: [{id: a, position: [0, 0]}]",
    "name: x\nfloors: {g: {plan: p.png}}\nnodes: [{id: a, position: [0, 0]}]",
    "name: x\nfloors: {g: {extent: [0, 0, 1]}}\nnodes: [{id: a, position: [0, 0]}]",
    "name: x\nfloors: [g]\nnodes: [{id: a, position: [0, 0]}]",
    "- name: x",
]
# Documents a schema accepts but the loader refuses for what they mean.
MEANING = [
    "name: x\nnodes: [{id: a, position: [0, 0]}, {id: a, position: [1, 0]}]",
    "name: x\nnodes: [{id: a, position: [0, 0], links: [a]}]",
    "name: x\nnodes: [{id: a, position: [0, 0], links: [b]}]",
    "name: x\nstart: b\nnodes: [{id: a, position: [0, 0]}]",
    "name: x\nnodes: [{id: a, position: [0, 0], floor: g}]",
    "name: x\nfloors: {g: {extent: [1, 0, 0, 1]}}\nnodes: [{id: a, position: [0, 0]}]",
]


@pytest.mark.parametrize("text", STRUCTURE)
def test_loader_and_schema_agree_on_structure(tmp_path, text):
    p = tmp_path / "t.yaml"
    p.write_text(text + "\n")
    assert tourfile.read(p).problems, "the loader accepts it"
    assert list(validator.iter_errors(yaml.safe_load(text))), "the schema accepts it"


@pytest.mark.parametrize("text", GOOD + MEANING)
def test_schema_accepts_what_loader_checks_beyond_it(tmp_path, text):
    p = tmp_path / "t.yaml"
    p.write_text(text + "\n")
    assert not list(validator.iter_errors(yaml.safe_load(text)))
    assert bool(tourfile.read(p).problems) == (text in MEANING)


def test_corpus_structure_cases_fail_the_schema_too():
    cases = ["unknown_key", "unknown_top_key", "missing_name", "empty_nodes", "wrong_type_links",
             "wrong_type_position", "position_too_short", "quoted_number", "id_is_list",
             "fov_out_of_range", "five_faces", "plan_without_extent", "nodes_not_list"]
    for case in cases:
        doc = yaml.safe_load((BAD / case / "tour.yaml").read_text())
        assert list(validator.iter_errors(doc)), case
