"""The commands a Radiance scene would run: ``!`` lines in its .rad files
(``!xform``, ``!genbox``, any shell command), found without running them.

oconv reads a scene as Radiance's readobj does: between objects, ``#``
starts a comment and ``!`` a command (to the end of the line, ``\\``
continuing it), anything else an object: modifier, type, identifier, then
counted string, integer and real arguments (``alias`` takes one word). This
scanner walks the same tokens, so a ``!`` word inside an object (a string
argument) is not taken for a command, and one after an object on the same
line is. It stops where oconv would stop with an error. Octrees (``.oct``
given as the scene, or ``instance`` arguments) name the scene files rpict
reads again unless they are frozen; those are scanned too.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

#: Radiance's MAXSTR: longer words are cut there, the rest is the next word
MAXSTR = 128


@dataclass
class Command:
    """A command a scene would run: where it is and its text."""

    file: Path
    line: int
    text: str


class _Words:
    """Radiance's fgetword over a file's text, with line numbers."""

    def __init__(self, text: str):
        self.text, self.i, self.line = text, 0, 1

    def _getc(self) -> str:
        if self.i >= len(self.text):
            return ""
        c = self.text[self.i]
        self.i += 1
        if c == "\n":
            self.line += 1
        return c

    def _ungetc(self, c: str) -> None:
        if c:
            self.i -= 1
            if c == "\n":
                self.line -= 1

    def skip_space(self) -> str:
        """The next non-space character, left unread ("" at the end)."""
        while True:
            c = self._getc()
            if not c.isspace() or not c:
                self._ungetc(c)
                return c

    def rest_of_line(self) -> str:
        """To the end of the line, joining lines that end with a backslash."""
        out = []
        while True:
            c = self._getc()
            if c in ("", "\n"):
                return "".join(out).rstrip("\r")
            if c == "\\" and self.text[self.i:self.i + 1] == "\n":
                self._getc()
                out.append(" ")
                continue
            out.append(c)

    def word(self) -> str | None:
        c = self.skip_space()
        if not c:
            return None
        self._getc()
        quote = c if c in "\"'" else ""
        if quote:
            c = self._getc()
            if not c:
                return None
        out = [c]
        while len(out) < MAXSTR - 1:
            c = self._getc()
            if not c or c == quote:
                break
            if not quote and c.isspace():
                self._ungetc(c)
                break
            out.append(c)
        return "".join(out)


def _count(words: _Words, number) -> int | None:
    w = words.word()
    try:
        return max(int(number(w)), 0)
    except (TypeError, ValueError):
        return None


def rad_commands(path, cwd, seen=None) -> list[Command]:
    """The commands oconv would run reading the .rad file ``path``, and those
    of the octrees its ``instance`` objects name (relative to ``cwd``, where
    the tools run)."""
    path = Path(path)
    seen = set() if seen is None else seen
    if path.resolve() in seen:
        return []
    seen.add(path.resolve())
    words = _Words(path.read_text(errors="replace"))
    found = []
    while True:
        c = words.skip_space()
        if not c:
            return found
        if c == "#":
            words.rest_of_line()
            continue
        if c == "!":
            line = words.line
            found.append(Command(path, line, words.rest_of_line()))
            continue
        head = [words.word() for _ in range(3)]  # modifier, type, identifier
        if None in head:
            return found
        if head[1] == "alias":
            if words.word() is None:
                return found
            continue
        args = []
        for number in (int, int, float):
            n = _count(words, number)
            if n is None:
                return found  # oconv stops here: bad arguments
            group = [words.word() for _ in range(n)]
            if None in group:
                return found
            args.append(group)
        if head[1] == "instance" and args[0]:
            found += octree_commands(Path(cwd) / args[0][0], cwd, seen)


def octree_files(path) -> list[str]:
    """The scene files an octree names (none when it is frozen, ``oconv -f``)."""
    data = Path(path).read_bytes()
    end = data.find(b"\n\n")
    if end < 0:
        return []
    strings = data[end + 2 + 2:].split(b"\0")  # after the header and the magic number
    names = []
    for s in strings[4:]:  # after the cube's origin and size
        if not s:
            break
        names.append(s.decode(errors="replace"))
    return names


def octree_commands(path, cwd, seen=None) -> list[Command]:
    """The commands rpict would run loading the octree ``path``: scene files
    that are commands, and the commands in the scene files it reads again."""
    path = Path(path)
    found = []
    if not path.is_file():
        return found  # rpict reports a missing octree itself
    names = octree_files(path)
    for name in names:
        if name.startswith("!"):
            found.append(Command(path, 0, name[1:]))
        else:
            target = Path(cwd) / name
            if target.is_file():
                found += rad_commands(target, cwd, seen)
    return found


def scene_commands(scene) -> list[Command]:
    """The commands baking ``scene`` (.rad or .oct) would run; the tools run
    in the scene's folder."""
    scene = Path(scene)
    if scene.suffix.lower() == ".oct":
        return octree_commands(scene, scene.parent)
    return rad_commands(scene, scene.parent)
