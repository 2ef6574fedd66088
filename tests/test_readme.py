"""The README's reference stays true to the code it describes."""

import re
from pathlib import Path

import pytest

from tour import conventions, layouts, naming
from tour.schema import schema

README = (Path(__file__).resolve().parent.parent / "README.md").read_text()


def _keys(node):
    for key, value in node.get("properties", {}).items():
        yield key
        yield from _keys(value)


def test_every_tour_file_key_is_documented():
    s = schema()
    keys = set(_keys(s))
    for sub in s.get("$defs", {}).values():
        keys |= set(_keys(sub))
    missing = [k for k in sorted(keys) if f"`{k}`" not in README]
    assert not missing, f"README lacks tour-file keys: {missing}"


def test_every_layout_naming_and_convention_is_documented():
    names = list(layouts.LAYOUTS) + list(conventions.CONVENTIONS) + list(naming.NAMINGS)
    missing = [n for n in names if f"`{n}`" not in README]
    assert not missing, f"README lacks: {missing}"


def test_every_command_is_documented():
    from tour.cli import parser

    commands = parser()._subparsers._group_actions[0].choices
    missing = [c for c in commands if f"`tour {c}" not in README]
    assert not missing, f"README lacks commands: {missing}"


def test_every_key_is_documented():
    from tour.viewer.keys import BINDINGS, MOUSE_HELP

    missing = [label for _, label, _, _ in BINDINGS
               if not all(f"`{part}`" in README for part in label.split())]
    missing += [what for what, _ in MOUSE_HELP if f"| {what} |" not in README]
    assert not missing, f"README lacks keys: {missing}"


@pytest.mark.slow
def test_the_python_examples_run_as_written(tmp_path, monkeypatch):
    root = Path(__file__).resolve().parent.parent
    # The examples read tours/house.yaml from the repository's root and write
    # beside it: run them in a scratch folder that sees the same tour.
    for name in ("tours", "assets"):
        (tmp_path / name).symlink_to(root / name)
    monkeypatch.chdir(tmp_path)
    blocks = re.findall(r"```python\n(.*?)```", README, flags=re.S)
    assert len(blocks) >= 3
    scope: dict = {}
    for block in blocks:
        exec(compile(block, "README.md", "exec"), scope)
    assert (tmp_path / "out" / "hall.cross.png").exists()
    assert (tmp_path / "pan.mp4").stat().st_size > 0 and (tmp_path / "walk.gif").exists()
