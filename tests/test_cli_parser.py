"""The command line as a user meets it: each command's --help, word for word, and
what argparse makes of a full command line, of the defaults and of the lines it
must refuse, all against files under tests/golden/cli/ (kept in the repository,
reviewed like code).

After a deliberate change to the options or their help, write the files again and
read the diff before committing it:

    python tests/test_cli_parser.py --write

Fast on purpose (parsing only, nothing runs): mutation testing of `tour.cli.parser`
runs this file for every mutant (tools/mutation.py cli-parser).
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import os
import sys
from pathlib import Path

import pytest

from tour import cli

GOLDEN = Path(__file__).parent / "golden" / "cli"
#: argparse wraps help to the terminal's width: fixed here, so the files do not depend on it
COLUMNS = "100"


def commands() -> dict[str, argparse.ArgumentParser]:
    return cli.parser()._subparsers._group_actions[0].choices


def help_text(argv: list[str]) -> str:
    out = io.StringIO()
    old = os.environ.get("COLUMNS")
    os.environ["COLUMNS"] = COLUMNS
    try:
        with contextlib.redirect_stdout(out), pytest.raises(SystemExit) as e:
            cli.parser().parse_args(argv)
    finally:
        if old is None:
            del os.environ["COLUMNS"]
        else:
            os.environ["COLUMNS"] = old
    assert e.value.code == 0
    return out.getvalue()


def namespace(argv: list[str]) -> dict:
    """What argparse makes of argv, as JSON would keep it (tuples as lists, and
    the types told apart: 5 is not 5.0)."""
    got = vars(cli.parser().parse_args(argv))
    return json.loads(json.dumps({k: got[k] for k in sorted(got)}))


def refused(argv: list[str]) -> bool:
    with contextlib.redirect_stderr(io.StringIO()), pytest.raises(SystemExit) as e:
        cli.parser().parse_args(argv)
    return e.value.code == 2


# ---- the golden files ----------------------------------------------------------------

def _value(action: argparse.Action) -> list[str]:
    """A value a user would type for an option, of its type, not its default."""
    if action.choices:
        return [list(action.choices)[-1]]
    if isinstance(action.nargs, int):
        return ["2.5"] * action.nargs if action.type is cli._number else ["3"] * action.nargs
    if action.type is cli._number:
        return ["2.5"]
    if action.type is int:
        return ["3"]
    if action.type in (cli._size, cli._bake_size):
        return ["640x360"]
    if action.type is cli._frame:
        return ["3,1"]
    return [f"{action.dest}-value"]


def _full_line(name: str, sub: argparse.ArgumentParser) -> list[str]:
    """Every option of a command once (one of each exclusive pair), then the positionals."""
    argv, taken = [name], set()
    for group in sub._mutually_exclusive_groups:
        taken.update(a.dest for a in group._group_actions[1:])
    for a in sub._actions:
        if isinstance(a, argparse._HelpAction) or a.dest in taken or not a.option_strings:
            continue
        flag = a.option_strings[-1]
        if a.nargs == 0:
            argv.append(flag)
        elif isinstance(a, argparse._AppendAction):
            argv += [flag, "first", flag, "second"]
        else:
            argv += [flag, *_value(a)]
    for a in sub._actions:
        if not a.option_strings:
            argv += ["in-a", "in-b"] if a.nargs == "+" else [f"{a.dest}-arg"]
    return argv


def _required_line(sub: argparse.ArgumentParser, name: str) -> list[str]:
    argv = [name]
    for a in sub._actions:
        if a.option_strings and a.required:
            argv += [a.option_strings[-1], *_value(a)]
        elif not a.option_strings:
            argv.append(f"{a.dest}-arg")
    return argv


def golden() -> dict:
    """What the parser does today, in the shape of the golden files."""
    lines = {}
    for name, sub in commands().items():
        least = _required_line(sub, name)
        full = _full_line(name, sub)
        refusals = []
        for group in sub._mutually_exclusive_groups:  # both of an exclusive pair
            a, b = group._group_actions[:2]
            refusals.append(least + [a.option_strings[-1], *([] if a.nargs == 0 else _value(a)),
                                     b.option_strings[-1], *([] if b.nargs == 0 else _value(b))])
        for a in sub._actions:  # a required option or positional left out
            if a.required or (not a.option_strings and a.nargs != "?"):
                keep = [x for x in least if x not in (a.option_strings[-1:] + _value(a))] \
                    if a.option_strings else [x for x in least if x != f"{a.dest}-arg"]
                refusals.append(keep)
            if a.choices:  # a value outside the choices
                refusals.append(least + [a.option_strings[-1], "not-a-choice"])
        lines[name] = {"least": {"argv": least, "namespace": namespace(least)},
                       "full": {"argv": full, "namespace": namespace(full)},
                       "refused": refusals}
    helps = {"tour": help_text(["--help"])}
    helps.update({name: help_text([name, "--help"]) for name in commands()})
    return {"lines": lines, "help": helps}


#: argparse's layout of --help changes between Python versions (3.13 did): the help
#: files are compared on the version that wrote them
WRITTEN_ON = GOLDEN / "python-version.txt"


def write() -> None:
    GOLDEN.mkdir(parents=True, exist_ok=True)
    now = golden()
    WRITTEN_ON.write_text("%d.%d\n" % sys.version_info[:2], encoding="utf-8")
    (GOLDEN / "lines.json").write_text(json.dumps(now["lines"], indent=1, ensure_ascii=False)
                                       + "\n", encoding="utf-8")
    for name, text in now["help"].items():
        (GOLDEN / f"help-{name}.txt").write_text(text, encoding="utf-8")


# ---- the tests -------------------------------------------------------------------------

def _lines() -> dict:
    return json.loads((GOLDEN / "lines.json").read_text(encoding="utf-8"))


def test_the_golden_files_cover_every_command():
    names = sorted(commands())
    assert sorted(_lines()) == names
    assert sorted(p.name for p in GOLDEN.glob("help-*.txt")) == sorted(
        [f"help-{n}.txt" for n in names] + ["help-tour.txt"])


@pytest.mark.parametrize("name", ["tour", *commands()])
def test_help_is_as_reviewed(name):
    written = WRITTEN_ON.read_text(encoding="utf-8").strip()
    if written != "%d.%d" % sys.version_info[:2]:
        pytest.skip(f"the help files were written on Python {written}, whose argparse lays "
                    "help out differently: run python tests/test_cli_parser.py --write here")
    argv = ["--help"] if name == "tour" else [name, "--help"]
    assert help_text(argv) == (GOLDEN / f"help-{name}.txt").read_text(encoding="utf-8")


def test_the_least_and_the_fullest_command_lines_parse_as_reviewed():
    for name, case in _lines().items():
        for kind in ("least", "full"):
            assert namespace(case[kind]["argv"]) == case[kind]["namespace"], (name, kind)


def test_the_lines_a_user_gets_wrong_are_refused():
    count = 0
    for name, case in _lines().items():
        for argv in case["refused"]:
            assert refused(argv), argv
            count += 1
    assert count >= 20


def test_a_command_is_required():
    assert refused([]) and refused(["--yaw", "3"])


def test_version_prints_the_package_version():
    out = io.StringIO()
    with contextlib.redirect_stdout(out), pytest.raises(SystemExit) as e:
        cli.parser().parse_args(["--version"])
    from importlib.metadata import version

    assert (e.value.code, out.getvalue()) == (0, f"tour {version('tour')}\n")


def _number_options():
    for name, sub in commands().items():
        for a in sub._actions:
            if a.type is cli._number:
                yield name, sub, a


def test_every_number_option_refuses_nan_and_infinity_in_one_line():
    options = list(_number_options())
    assert len(options) >= 19
    for name, sub, a in options:
        least = _required_line(sub, name)
        n = a.nargs if isinstance(a.nargs, int) else 1
        got = namespace(least + [a.option_strings[-1], *["2.5"] * n])[a.dest]
        assert got == (2.5 if n == 1 and a.nargs is None else [2.5] * n), (name, a.dest)
        for bad in ("nan", "inf", "-inf", "NaN", "ten"):
            flag = a.option_strings[-1]
            given = [f"{flag}={bad}"] if n == 1 else [flag, *[bad] * n]
            if bad == "-inf" and n > 1:
                continue   # argparse reads it as an option there
            err = io.StringIO()
            with contextlib.redirect_stderr(err), pytest.raises(SystemExit) as e:
                cli.parser().parse_args(least + given)
            last = err.getvalue().strip().splitlines()[-1]
            word = "a number" if bad == "ten" else "a finite number"
            assert (e.value.code, last) == (2, f"tour {name}: error: argument "
                                               f"{'/'.join(a.option_strings)}: give {word}, not {bad!r}")


def test_the_golden_lines_are_what_the_generator_makes_today():
    """The recorded command lines themselves are still the ones the options call
    for (a new option without a new golden file fails here)."""
    assert golden()["lines"] == _lines()


if __name__ == "__main__":
    if sys.argv[1:] != ["--write"]:
        sys.exit("usage: python tests/test_cli_parser.py --write")
    write()
    print(f"wrote {GOLDEN}")
