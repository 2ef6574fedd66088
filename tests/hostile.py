"""Hostile inputs for `tour`, as Hypothesis strategies: a valid tour (real
small faces, a plan, links of both kinds) mutated in its YAML, its ids, its
paths, its images and the output patterns given to it; each drawn as a Case,
plain data (files and an argv) that tests/fuzzing.py runs and judges.

The classes of input are those of issue 14: control characters, surrogates
and bidi in the YAML and in ids, huge numbers, deep nesting, aliases and alias
bombs, path-like ids, long names, folders, pipes and devices where files
should be, links out of the folder, truncated and bit-flipped images, headers
claiming huge sizes, PNG text chunks that inflate, wrong suffixes, stray
braces and format specs in -o patterns.
"""

from __future__ import annotations

import io
import json
import math
import os
import re
import struct
import tempfile
import zlib
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from hypothesis import strategies as st

FACES = ("px", "nx", "py", "ny", "pz", "nz")
#: Stands for the case's root folder in paths and arguments (absolute paths).
HERE = "@ROOT@"

# --- what a case is ---------------------------------------------------------------


@dataclass(frozen=True)
class Dir:
    """An empty folder where a file is expected (or a folder a case needs)."""


@dataclass(frozen=True)
class Fifo:
    """A named pipe: opening it for reading blocks until someone writes."""


@dataclass(frozen=True)
class Symlink:
    """A symbolic link; ``target`` may use HERE for the case's root."""
    target: str


@dataclass
class Case:
    """Files under a fresh root (paths relative to it: ``work/`` is the tour's
    folder and the working directory, ``beside/`` a folder next to it that no
    command may touch), the arguments of ``python -m tour``, and the folder
    under ``work/`` the command may write (None: nothing at all)."""

    files: dict
    argv: list
    output: str | None = None
    note: str = ""
    image: str | None = None  # the mutated image, relative to work/ (image cases)

    @property
    def command(self) -> str:
        return self.argv[0]

    def __repr__(self) -> str:
        """The argv and the files that differ from the valid tour (falsifying
        examples are printed: a 500 KB alias bomb is shown cut)."""
        base = base_files()
        extra = {k: (v[:600] + b"..." if isinstance(v, bytes) and len(v) > 600 else v)
                 for k, v in self.files.items() if base.get(k) != v}
        return f"Case(argv={self.argv!r}, output={self.output!r}, note={self.note!r}, files={extra!r})"

    def _repr_pretty_(self, p, cycle):  # Hypothesis prints examples with this
        p.text(repr(self))


# --- valid material ---------------------------------------------------------------


def _png(width: int, height: int, value=120, mode="RGB") -> bytes:
    import numpy as np
    from PIL import Image

    shape = (height, width, 3) if mode in ("RGB",) else (height, width)
    a = np.full(shape, value, np.uint8)
    im = Image.fromarray(a)
    if mode != "RGB":
        im = im.convert(mode)
    buf = io.BytesIO()
    im.save(buf, "PNG")
    return buf.getvalue()


@lru_cache(maxsize=None)
def image_bytes(kind: str, width: int = 8, height: int = 8) -> bytes:
    """A small valid image in a format tour reads: png, png-rgba, png-p, png-16,
    jpg, hdr or exr (written by tour's own writer where it has one)."""
    import numpy as np
    from PIL import Image

    from tour import images

    if kind == "png-rgba":
        return _png(width, height, mode="RGBA")
    if kind == "png-p":
        return _png(width, height, mode="P")
    if kind == "png-16":
        buf = io.BytesIO()
        Image.fromarray(np.full((height, width), 30000, np.uint16)).save(buf, "PNG")
        return buf.getvalue()
    suffix = {"png": ".png", "jpg": ".jpg", "hdr": ".hdr", "exr": ".exr", "exr-inf": ".exr"}[kind]
    pixels = np.full((height, width, 3), 120, np.uint8)
    if kind == "exr-inf":  # a valid EXR of infinite and NaN pixels
        pixels = np.full((height, width, 3), np.inf, np.float32)
        pixels[0, 0] = np.nan
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / f"x{suffix}"
        images.write_image(path, pixels)
        return path.read_bytes()


IMAGE_KINDS = ("png", "png-rgba", "png-p", "png-16", "jpg", "hdr", "exr", "exr-inf")
SUFFIX = {"png": ".png", "png-rgba": ".png", "png-p": ".png", "png-16": ".png",
          "jpg": ".jpg", "hdr": ".hdr", "exr": ".exr", "exr-inf": ".exr"}


def base_document() -> dict:
    """The valid tour every tour case starts from: three nodes with faces given
    as a pattern, a folder and six files, one floor with a plan, links of both kinds."""
    return {
        "name": "Fuzz house",
        "start": "a",
        "eye_height": 1.6,
        "floors": {"ground": {"name": "Ground", "z": 0.0, "plan": "plans/ground.png",
                              "extent": [-1.0, -1.0, 3.0, 3.0]}},
        "nodes": [
            {"id": "a", "position": [0.0, 0.0], "floor": "ground", "title": "Hall",
             "faces": "a/{face}.png", "view": {"yaw": 10, "pitch": -5, "roll": 0, "fov": 80},
             "links": ["b", {"to": "c", "one_way": True}]},
            {"id": "b", "position": [1.0, 0.0], "faces": "b", "yaw_offset": 90, "links": ["c"]},
            {"id": "c", "position": [2.0, 0.0, 1.7], "faces": [f"c/{f}.png" for f in FACES]},
        ],
    }


def base_files() -> dict:
    """The valid tour's assets, and the folder beside it."""
    face, plan = image_bytes("png"), image_bytes("png", 16, 16)
    files = {f"work/{n}/{f}.png": face for n in "abc" for f in FACES}
    files["work/plans/ground.png"] = plan
    files["beside/keep.txt"] = b"not yours\n"
    files["beside/.hidden"] = b""
    files["beside/face.png"] = face
    files["home/.profile"] = b"# a home dotfile\n"
    files["tmp"] = Dir()
    return files


# --- YAML text from a document -------------------------------------------------------


@dataclass(frozen=True)
class Raw:
    """YAML written as it is: numbers too big for Python's str(), tags, aliases, flows."""
    text: str


def _scalar(value, ascii_only: bool) -> str:
    if isinstance(value, Raw):
        return value.text
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return ".nan"
        if math.isinf(value):
            return ".inf" if value > 0 else "-.inf"
        return repr(value)
    text = str(value)
    if re.fullmatch(r"[A-Za-z_][A-Za-z0-9_.\-]*", text) and text.lower() not in (
            "yes", "no", "on", "off", "true", "false", "null", "y", "n"):
        return text
    # JSON's double-quoted strings are YAML's; with ensure_ascii, lone
    # surrogates become \udc80 escapes, which YAML turns back into them.
    return json.dumps(text, ensure_ascii=ascii_only)


def to_yaml(value, ascii_only: bool = True, indent: int = 0) -> str:
    """Block-style YAML for a document of dicts, lists and scalars (and Raw)."""
    pad = " " * indent
    if isinstance(value, dict):
        if not value:
            return pad + "{}\n"
        out = []
        for k, v in value.items():
            key = _scalar(k, ascii_only)
            if isinstance(v, (dict, list)) and v:
                out.append(f"{pad}{key}:\n" + to_yaml(v, ascii_only, indent + 2))
            else:
                out.append(f"{pad}{key}: " + to_yaml(v, ascii_only, 0).lstrip())
        return "".join(out)
    if isinstance(value, list):
        if not value:
            return pad + "[]\n"
        out = []
        for v in value:
            body = to_yaml(v, ascii_only, indent + 2)
            out.append(f"{pad}- " + body.lstrip(" ") if body.strip() else f"{pad}- ''\n")
        return "".join(out)
    return pad + _scalar(value, ascii_only) + "\n"


# --- hostile values ---------------------------------------------------------------

#: Characters that have broken terminals, readers and file systems.
NASTY_CHARS = ["\x00", "\x01", "\x07", "\x08", "\t", "\n", "\r", "\x0b", "\x0c", "\x1b", "\x1b[2J",
               "\x7f", "\x80", "\x85", "\x9b", "\xa0", "\u200b", "\u200f", "\u202e", "\u2066",
               "\u2028", "\u2029", "\ufeff", "\ufffd", "\ufffe", "\ud800", "\udc80", "\udfff",
               "\U0010ffff", "é", "ﬁ", "日本", "🙂", "e\u0301", "'", '"', "\\", ":", "#", "&", "*",
               "!", "|", ">", "%", "@", "`", "{", "}", "[", "]", ",", "?", "-", " "]

PATH_LIKE = ["../x", "../../x", "../../../../../../tmp/x", "/abs", "/etc/passwd", "a/b", "a\\b",
             ".", "..", "", " ", "~", "~/x", "~root/x", "{face}", "{node}", "{0}", "{}", "{",
             "}", "{node:>99999999}", "%s", "%n", "$HOME", "con", "nul", "aux.png", "-rf",
             "--all", ".hidden", "x" * 255, "x" * 256, "y" * 300, "a" * 5000,
             "/".join(["d"] * 200), "beside", "../beside/keep.txt", "out", "out/x"]

nasty_text = st.one_of(
    st.text(max_size=20),
    st.lists(st.sampled_from(NASTY_CHARS), min_size=1, max_size=6).map("".join),
    st.tuples(st.text(max_size=5), st.sampled_from(NASTY_CHARS), st.text(max_size=5)).map("".join),
    st.sampled_from(PATH_LIKE),
    st.integers(100, 20000).map(lambda n: "é" * n),
)

RAW_VALUES = ["1e999", "-1e999", ".inf", "-.inf", ".nan", ".NaN", "0x7fffffffffffffff", "0o777",
              "0b101", "1_000", "+12", "-0", "1e-400", "~", "null", "yes", "no", "on", "'1'",
              "!!binary aGVsbG8=", "!!python/name:os.system", "!!python/object/apply:os.system ['id']",
              "!!set {a, b}", "!!omap [a: 1]", "!!timestamp 2001-12-14", "2001-12-14t21:59:43.10-05:00",
              "!!float 1", "!!int '7'", "!!str 3", "!custom x", "*undefined", "&anchor 5",
              "{a: [b, {c: d}]}", "[[[[[]]]]]", "? complex\n: key", "|\n  block\n  text",
              ">-\n  folded", "'unterminated", "\"unterminated", "[1, 2", "{a: 1"]


def huge_int(digits: int, sign: str = "") -> Raw:
    return Raw(sign + "9" * digits)


def deep(levels: int, kind: str = "[") -> Raw:
    close = "]" if kind == "[" else "}"
    inner = "" if kind == "[" else "a: 1"
    opening = "[" * levels if kind == "[" else "{a: " * levels
    return Raw(opening + ("1" if kind == "[" else inner) + close * levels)


scalars = st.one_of(
    st.integers(),
    st.sampled_from([0, -1, -2**31, 2**31, 2**63, -2**63, 2**64, 10**30, -10**30]),
    st.integers(4000, 9000).map(huge_int),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, -0.0, -1.0, 1e308, -1e308, 5e-324, 1e-300, 360.0, 1e9]),
    st.booleans(),
    st.none(),
    nasty_text,
    st.sampled_from(RAW_VALUES).map(Raw),
    st.integers(40, 3000).map(deep),
    st.integers(40, 3000).map(lambda n: deep(n, "{")),
)

values = st.recursive(
    scalars,
    lambda inner: st.one_of(st.lists(inner, max_size=5),
                            st.dictionaries(st.one_of(nasty_text, st.integers()), inner, max_size=4)),
    max_leaves=12,
)


def hostile_path(draw, kind: str) -> tuple[str, dict]:
    """A path for faces or a plan that the product must refuse (or read) in
    one line, and the files it needs: (the text in the tour, files to add)."""
    choice = draw(st.sampled_from([
        "missing", "folder", "fifo", "dev", "symlink-dev", "symlink-out", "symlink-loop",
        "symlink-dangling", "long", "deep", "absolute", "nul", "like", "pattern", "empty-folder",
        "fifo-in-folder", "tour-itself"]))
    files: dict = {}
    if choice == "missing":
        return "nothere/{face}.png" if kind == "faces" else "nothere.png", files
    if choice == "folder":
        files["work/emptydir"] = Dir()
        return "emptydir" if kind == "plan" else "emptydir/{face}.png", files
    if choice == "fifo":
        if kind == "faces":
            files.update({f"work/p/{f}.png": image_bytes("png") for f in FACES})
            files[f"work/p/{draw(st.sampled_from(FACES))}.png"] = Fifo()
            return "p/{face}.png", files
        files["work/plans/pipe.png"] = Fifo()
        return "plans/pipe.png", files
    if choice == "dev":
        return draw(st.sampled_from(["/dev/zero", "/dev/urandom", "/dev/null", "/dev/stdin",
                                     "/proc/self/mem", "/dev/zero/{face}"])), files
    if choice.startswith("symlink"):
        target = {"symlink-dev": draw(st.sampled_from(["/dev/zero", "/dev/urandom", "/dev/tty"])),
                  "symlink-out": draw(st.sampled_from([f"{HERE}/beside/face.png", "../../beside/keep.txt",
                                                       "/etc/hostname", f"{HERE}/beside"])),
                  "symlink-loop": "loop.png", "symlink-dangling": "../nowhere.png"}[choice]
        if kind == "plan":
            files["work/plans/link.png"] = Symlink("link.png" if choice == "symlink-loop" else target)
            return "plans/link.png", files
        files.update({f"work/s/{f}.png": image_bytes("png") for f in FACES})
        if choice == "symlink-loop":
            files["work/s/px.png"] = Symlink("loop.png")
            files["work/s/loop.png"] = Symlink("px.png")
        else:
            files[f"work/s/{draw(st.sampled_from(FACES))}.png"] = Symlink(target)
        return "s/{face}.png", files
    if choice == "long":
        n = draw(st.sampled_from([255, 256, 300, 1000, 5000]))
        return ("x" * n) + ("/{face}.png" if kind == "faces" else ".png"), files
    if choice == "deep":
        n = draw(st.integers(50, 3000))
        return "/".join(["d"] * n) + "/{face}.png", files
    if choice == "absolute":
        return draw(st.sampled_from(["/", "/etc", "/etc/passwd", f"{HERE}/beside/face.png",
                                     "/proc/self/fd/0", "~/.profile", "~/{face}.png"])), files
    if choice == "nul":
        return "a\x00/{face}.png" if kind == "faces" else "plan\x00.png", files
    if choice == "like":
        return draw(nasty_text), files
    if choice == "pattern":
        return draw(st.sampled_from(["a/{face}{face}.png", "a/{}.png", "a/{0}.png", "a/{face!r}.png",
                                     "a/{face:>99999999}.png", "a/{{face}}.png", "a/{face.upper}.png",
                                     "a/{face[0]}.png", "a/{nope}.png", "a/%s.png", "a/{face"])), files
    if choice == "empty-folder":
        files["work/hollow"] = Dir()
        return "hollow", files
    if choice == "fifo-in-folder":
        files["work/pf"] = Dir()
        files["work/pf/px.png"] = Fifo()
        return "pf", files
    return "tour.yaml", files  # the tour file read as an image


# --- mutating a document ------------------------------------------------------------


def rarely(draw, n: int) -> bool:
    """True about once in ``n`` draws. (Hypothesis draws the ends of a range
    far more often than the middle, so the test is on a middle value.)"""
    return draw(st.integers(0, n + 1)) == n // 2 + 1


def _slots(value, out=None):
    """Every (container, key) pair in a document, to pick one to change."""
    out = [] if out is None else out
    if isinstance(value, dict):
        for k, v in value.items():
            out.append((value, k))
            _slots(v, out)
    elif isinstance(value, list):
        for i, v in enumerate(value):
            out.append((value, i))
            _slots(v, out)
    return out


@st.composite
def tour_documents(draw):
    """A mutated tour document, the extra files it needs, and what was done."""
    doc, files, notes = base_document(), {}, []
    for _ in range(draw(st.integers(1, 4))):
        what = draw(st.sampled_from([
            "set", "set", "delete", "add", "id", "id", "faces", "faces", "plan", "many",
            "duplicate", "wrap", "top"]))
        notes.append(what)
        nodes = doc.get("nodes") if isinstance(doc, dict) else None
        nodes = nodes if isinstance(nodes, list) and nodes and all(isinstance(n, dict) for n in nodes) else None
        if what == "set":
            slots = _slots(doc)
            if slots:
                container, key = draw(st.sampled_from(slots))
                container[key] = draw(values)
        elif what == "delete":
            slots = [(c, k) for c, k in _slots(doc) if isinstance(c, dict)]
            if slots:
                container, key = draw(st.sampled_from(slots))
                del container[key]
        elif what == "add":
            slots = [c for c, _ in _slots(doc) if isinstance(c, dict)] or [doc]
            target = draw(st.sampled_from(slots))
            if isinstance(target, dict):
                target[draw(st.one_of(nasty_text, st.sampled_from(
                    ["id", "faces", "plan", "links", "<<", "nodes"])))] = draw(values)
        elif what == "id" and nodes:
            node = draw(st.sampled_from(nodes))
            new = draw(st.one_of(nasty_text, st.sampled_from(PATH_LIKE)))
            old = node.get("id")
            node["id"] = new
            if draw(st.booleans()):  # keep the tour consistent: the start and links follow
                if doc.get("start") == old:
                    doc["start"] = new
                for other in nodes:
                    links = other.get("links")
                    if isinstance(links, list):
                        other["links"] = [new if l == old else
                                          ({**l, "to": new} if isinstance(l, dict) and l.get("to") == old else l)
                                          for l in links]
        elif what == "faces" and nodes:
            node = draw(st.sampled_from(nodes))
            text, extra = hostile_path(draw, "faces")
            node["faces"] = text if draw(st.integers(0, 4)) else [text] * 6
            files.update(extra)
        elif what == "plan" and isinstance(doc, dict) and isinstance(doc.get("floors"), dict):
            for floor in doc["floors"].values():
                if isinstance(floor, dict):
                    text, extra = hostile_path(draw, "plan")
                    floor["plan"] = text
                    files.update(extra)
        elif what == "many" and nodes:
            count = draw(st.integers(2, 60))
            template = nodes[0]
            for i in range(count):
                nodes.append({**template, "id": f"m{i}", "links": [f"m{i + 1}"] if i + 1 < count else []})
        elif what == "duplicate" and nodes:
            nodes.append(dict(draw(st.sampled_from(nodes))))
        elif what == "wrap":
            slots = _slots(doc)
            if slots:
                container, key = draw(st.sampled_from(slots))
                for _ in range(draw(st.integers(1, 80))):
                    container[key] = [container[key]] if draw(st.booleans()) else {"v": container[key]}
        elif what == "top":
            doc = draw(values)
    return doc, files, notes


@st.composite
def tour_texts(draw):
    """The bytes of a mutated tour file, its extra files, and what was done."""
    doc, files, notes = draw(tour_documents())
    text = to_yaml(doc, ascii_only=not rarely(draw, 4))
    for _ in range(draw(st.integers(0, 2))):
        what = draw(st.sampled_from([
            "char", "char", "delete", "dupline", "truncate", "bom", "document", "tabs",
            "alias-bomb", "laughs", "anchors", "merge", "longline", "crlf", "latin1"]))
        notes.append(what)
        n = len(text)
        if what == "char":
            i = draw(st.integers(0, n))
            text = text[:i] + draw(st.sampled_from(NASTY_CHARS)) + text[i:]
        elif what == "delete" and n:
            i = draw(st.integers(0, n - 1))
            text = text[:i] + text[i + draw(st.integers(1, 20)):]
        elif what == "dupline":
            lines = text.splitlines(True)
            if lines:
                i = draw(st.integers(0, len(lines) - 1))
                lines.insert(i, lines[i])
                text = "".join(lines)
        elif what == "truncate":
            text = text[:draw(st.integers(0, n))]
        elif what == "bom":
            text = "\ufeff" + text
        elif what == "document":
            text += draw(st.sampled_from(["---\nname: two\n", "...\n", "--- |\n  x\n", "%YAML 1.1\n---\n"]))
        elif what == "tabs":
            text = text.replace("  ", "\t", draw(st.integers(1, 5)))
        elif what == "alias-bomb":
            # One long string aliased many times: few YAML nodes, many bytes.
            size, count = draw(st.integers(1000, 500_000)), draw(st.integers(10, 2000))
            uses = "[" + ", ".join(["*s"] * count) + "]"
            text = f"x-bomb: &s \"{'A' * size}\"\n" + (
                f"x-uses: {uses}\n" + text if draw(st.booleans())
                else re.sub(r"(?m)^(name|  - id|    title): .*$", lambda m: f"{m.group(1)}: {uses}", text, count=1))
        elif what == "laughs":
            width, levels = draw(st.integers(2, 12)), draw(st.integers(2, 9))
            lines = ["l0: &l0 [lol]"]
            for k in range(1, levels):
                lines.append(f"l{k}: &l{k} [" + ", ".join([f"*l{k - 1}"] * width) + "]")
            text = "\n".join(lines) + "\n" + text
        elif what == "anchors":
            text = text.replace("Hall", "&h Hall", 1).replace("Fuzz house", "*h", 1)
        elif what == "merge":
            text = "base: &b {id: z, position: [0, 0]}\n" + text.replace("- id: b", "- <<: *b\n    id: b", 1)
        elif what == "longline":
            text += "title_" + "x" * draw(st.integers(10_000, 2_000_000)) + ": 1\n"
        elif what == "crlf":
            text = text.replace("\n", "\r\n")
        elif what == "latin1":
            pass  # "Hall" becomes Latin-1 bytes once encoded (below)
    data = text.encode("utf-8", "surrogatepass")
    if "latin1" in notes:
        data = data.replace(b"Hall", b"H\xe4ll", 1)
    return data, files, notes


# --- output patterns ----------------------------------------------------------------

PATTERN_PIECES = ["{node}", "{node}", "{face}", "{", "}", "{{", "}}", "{node:>99999999}", "{node:>20}",
                  "{node!r}", "{node!s}", "{0}", "{}", "{node.real}", "{node[0]}", "{node.__class__}",
                  "{nodes}", "%s", "%(node)s", "..", "/", "//", "sub/", "sub/../", "./", "x", "-",
                  "é", "\u202e", "\n", "\x1b", " ", "~", "*", "?", "[a]", "$HOME", "\\"]


def output_root(pattern: str, kind: str) -> str:
    """The folder a pattern names, relative to work/: where the command may write."""
    cut = pattern.index("{") if "{" in pattern else None
    if kind == "snapshot-all" and "{node}" not in pattern:
        return os.path.normpath(pattern)  # a folder: one file per node inside it
    if kind == "convert" and cut is None and not Path(pattern).suffix:
        return os.path.normpath(pattern)  # a folder of six faces
    prefix = pattern if cut is None else pattern[:cut]
    return os.path.normpath(os.path.dirname(prefix) or ".")


def _inside_out(root: str) -> bool:
    return root == "out" or root.startswith("out/")


@st.composite
def output_patterns(draw, kind: str):
    """An output pattern under out/ (text, as given, and the folder it names):
    stray braces, format specs, dots and separators, an absolute form."""
    body = "".join(draw(st.lists(st.sampled_from(PATTERN_PIECES), max_size=5)))
    suffix = draw(st.sampled_from([".png", ".png", ".jpg", ".exr", ".hdr", ".cross.png", "", "/",
                                   ".txt", ".PNG", ".png/"]))
    if kind == "snapshot-all" and draw(st.booleans()):
        body += "{node}"
    for pattern in ("out/" + body + suffix, "out/sub/" + body + suffix,
                    "out/" + body.replace("..", "") + suffix):
        root = output_root(pattern, kind)
        if _inside_out(root):  # the folder the user names is always under out/
            break
    shown = f"{HERE}/work/{pattern}" if rarely(draw, 5) else pattern
    return shown, root


# --- tour cases -------------------------------------------------------------------


@st.composite
def tour_cases(draw, heavy: bool = True):
    """A whole case: a mutated tour file, maybe a hostile tour path, and one
    command over it (validate, info, or a snapshot; with ``heavy`` also
    rectilinear snapshots through VTK, about 2 s each)."""
    data, extra, notes = draw(tour_texts())
    files = base_files()
    files.update(extra)
    files["work/tour.yaml"] = data
    tour = "tour.yaml"
    if rarely(draw, 20):
        special = draw(st.sampled_from(["fifo", "dir", "dev", "missing", "long", "symlink-dev"]))
        notes.append(f"tour-{special}")
        if special == "fifo":
            files["work/pipe.yaml"] = Fifo()
            tour = "pipe.yaml"
        elif special == "dir":
            tour = "a"
        elif special == "dev":
            tour = draw(st.sampled_from(["/dev/zero", "/dev/urandom", "/dev/null", "/dev/stdin"]))
        elif special == "missing":
            tour = "nowhere.yaml"
        elif special == "long":
            tour = "t" * draw(st.sampled_from([255, 256, 300, 4097])) + ".yaml"
        else:
            files["work/zero.yaml"] = Symlink("/dev/zero")
            tour = "zero.yaml"
    commands = ["validate", "validate", "info", "info", "equirect", "cross-all"]
    if heavy:
        commands.append("rectilinear-all")
    which = draw(st.sampled_from(commands))
    if which in ("validate", "info"):
        return Case(files, [which, tour], None, " ".join(notes))
    if which == "equirect":
        return Case(files, ["snapshot", tour, "--projection", "equirect", "--size", "32x16",
                            "-o", "out/pano.png"], "out", " ".join(notes))
    pattern, root = draw(output_patterns("snapshot-all"))
    files["work/out"] = Dir()
    projection = ["--projection", "cross"] if which == "cross-all" else ["--size", "48x32"]
    return Case(files, ["snapshot", tour, "--all", *projection, "-o", pattern], root,
                " ".join(notes + [f"pattern {pattern!r}"]))


@st.composite
def pattern_cases(draw):
    """A valid tour whose node ids may be hostile (the start and links follow
    them), written by ``snapshot --all`` or ``convert`` through a hostile -o."""
    doc, files = base_document(), base_files()
    ids = draw(st.lists(st.one_of(st.sampled_from(PATH_LIKE), nasty_text), max_size=3))
    for node, new in zip(doc["nodes"], ids):
        old, node["id"] = node["id"], new
        doc["start"] = new if doc["start"] == old else doc["start"]
        for other in doc["nodes"]:
            other["links"] = [new if l == old else ({**l, "to": new} if isinstance(l, dict) and l["to"] == old
                                                   else l) for l in other.get("links", [])]
    files["work/tour.yaml"] = to_yaml(doc).encode("utf-8", "surrogatepass")
    files["work/out"] = Dir()
    if rarely(draw, 4):
        pattern, root = draw(output_patterns("convert"))
        return Case(files, ["convert", "a/{face}.png", "-o", pattern], root, f"convert -o {pattern!r}")
    pattern, root = draw(output_patterns("snapshot-all"))
    return Case(files, ["snapshot", "tour.yaml", "--all", "--projection", "cross", "-o", pattern], root,
                f"ids {ids!r} pattern {pattern!r}")


# --- images -----------------------------------------------------------------------


def _png_chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


@lru_cache(maxsize=None)
def _inflating(size: int) -> bytes:
    return zlib.compress(b"\0" * size, 9)


def png_with_chunk(png: bytes, kind: str, inflated: int) -> bytes:
    """A PNG with a text or profile chunk inserted after IHDR, compressed to
    inflate to ``inflated`` bytes (zTXt, iTXt, iCCP) or plain (tEXt)."""
    if kind == "zTXt":
        body = b"Comment\0\0" + _inflating(inflated)
    elif kind == "iTXt":
        body = b"Comment\0\1\0\0\0" + _inflating(inflated)
    elif kind == "iCCP":
        body = b"icc\0\0" + _inflating(inflated)
    else:
        body = b"Comment\0" + b"x" * min(inflated, 1 << 20)
    at = 8 + 25  # signature and IHDR
    return png[:at] + _png_chunk(kind.encode(), body) + png[at:]


def with_dimensions(data: bytes, kind: str, width: int, height: int) -> bytes:
    """The image's header claiming width×height (the pixel data unchanged)."""
    if kind.startswith("png") and data[12:16] == b"IHDR":
        ihdr = struct.pack(">II", width, height) + data[24:29]
        return data[:8] + _png_chunk(b"IHDR", ihdr) + data[33:]
    if kind == "jpg":
        for marker in (b"\xff\xc0", b"\xff\xc2", b"\xff\xc1"):
            i = data.find(marker)
            if i >= 0:
                return (data[:i + 5] + struct.pack(">HH", height & 0xFFFF, width & 0xFFFF)
                        + data[i + 9:])
        return data
    if kind == "hdr":
        return re.sub(rb"\n-Y \d+ \+X \d+\n", f"\n-Y {height} +X {width}\n".encode(), data, count=1)
    if kind.startswith("exr"):
        i = data.find(b"dataWindow\0box2i\0")
        if i >= 0:
            j = i + len(b"dataWindow\0box2i\0") + 4
            box = struct.pack("<iiii", 0, 0, min(width, 2**31 - 1) - 1, min(height, 2**31 - 1) - 1)
            return data[:j] + box + data[j + 16:]
    return data


@st.composite
def image_files(draw, width: int = 8, height: int = 8):
    """A mutated image: (bytes, the format it came from, what was done)."""
    kind = draw(st.sampled_from(IMAGE_KINDS))
    data = image_bytes(kind, width, height)
    notes = [kind]
    for _ in range(draw(st.integers(1, 2))):
        what = draw(st.sampled_from([
            "truncate", "truncate", "flip", "flip-header", "flip-header", "dimensions", "dimensions",
            "dimensions", "chunk", "chunk", "chunk", "zero", "bmp", "garbage", "text", "append",
            "none", "none"]))
        notes.append(what)
        if what == "truncate":
            data = data[:draw(st.integers(0, max(len(data) - 1, 0)))]
        elif what in ("flip", "flip-header") and data:
            limit = min(len(data), 64) if what == "flip-header" else len(data)
            b = bytearray(data)
            for _ in range(draw(st.integers(1, 4))):
                b[draw(st.integers(0, limit - 1))] ^= 1 << draw(st.integers(0, 7))
            data = bytes(b)
        elif what == "dimensions":
            w, h = draw(st.one_of(
                st.tuples(st.sampled_from([0, 1, 7, 9, 16384, 30000, 65500, 2**31 - 1, 2**32 - 1]),
                          st.sampled_from([0, 1, 8, 16384, 30000, 65500, 2**31 - 1])),
                # at and just under the pixel limit: a small file that would decode to GBs
                st.sampled_from([(16384, 16384), (16383, 16384), (16384, 8192), (65535, 4096)])))
            data = with_dimensions(data, kind, w, h)
            notes[-1] = f"dimensions {w}x{h}"
        elif what == "chunk" and kind.startswith("png"):
            chunk = draw(st.sampled_from(["zTXt", "iTXt", "iCCP", "tEXt"]))
            size = draw(st.sampled_from([1000, 1 << 20, 50 << 20]))
            data = png_with_chunk(data, chunk, size)
            notes[-1] = f"{chunk} {size}"
        elif what == "zero":
            data = b""
        elif what == "bmp":
            data = b"BM" + draw(st.binary(min_size=0, max_size=120))
        elif what == "garbage":
            data = draw(st.binary(min_size=1, max_size=300))
        elif what == "text":
            data = draw(st.sampled_from([b"not an image\n", b"#?RADIANCE\n", b"#?RADIANCE\n\n-Y 9 +X 9\n",
                                         b"\x89PNG\r\n\x1a\n", b"\xff\xd8\xff", b"v/1\x01\x02\0\0"]))
        elif what == "append":
            data += draw(st.binary(min_size=1, max_size=200))
    return data, kind, " ".join(notes)


@st.composite
def image_cases(draw, heavy: bool = True):
    """A tour (or a convert) whose one image is mutated: a face, the plan,
    or a single panorama; named with its own suffix or a wrong one."""
    where = draw(st.sampled_from(["face", "face", "plan", "pano", "cross", "convert", "convert-six"]))
    shape = {"pano": (32, 16), "cross": (32, 24), "plan": (16, 16)}.get(
        where if where != "convert" else "pano", (8, 8))
    data, kind, note = draw(image_files(*shape))
    suffix = draw(st.sampled_from([SUFFIX[kind]] * 3 + [".png", ".jpg", ".jpeg", ".hdr", ".exr",
                                                         ".bmp", ".gif", ".tif", ""]))
    files = base_files()
    doc = base_document()
    note = f"{where} {note} as {suffix or 'no suffix'}"
    if where == "face":
        name = f"work/a/px{suffix}"
        doc["nodes"][0]["faces"] = [f"a/px{suffix}"] + [f"a/{f}.png" for f in FACES[1:]]
    elif where == "plan":
        name = f"work/plans/ground{suffix}"
        doc["floors"]["ground"]["plan"] = f"plans/ground{suffix}"
    elif where in ("pano", "cross"):
        base = "pano" if where == "pano" else "pano.cross"
        name = f"work/a/{base}{suffix}"
        doc["nodes"][0]["faces"] = f"a/{base}{suffix}"
    elif where == "convert":
        name = f"work/in/pano{suffix}"
    else:
        name = f"work/six/px{suffix}"
        files.update({f"work/six/{f}.png": image_bytes("png") for f in FACES[1:]})
    files[name] = data
    files["work/tour.yaml"] = to_yaml(doc).encode()
    image = name[len("work/"):]
    if where.startswith("convert"):
        source = [image] if where == "convert" else [image] + [f"six/{f}.png" for f in FACES[1:]]
        out, root = draw(st.sampled_from([("out/", "out"), ("out/{face}.jpg", "out"),
                                          ("out/x.cross.png", "out"), ("out/pano.exr", "out"),
                                          ("out/c.quarters.hdr", "out"), ("out/f/{face}.png", "out/f")]))
        files["work/out"] = Dir()
        return Case(files, ["convert", *source, "-o", out], root, note, image)
    commands = ["validate", "validate", "info", "equirect"] + (["rectilinear"] if heavy else [])
    which = draw(st.sampled_from(commands))
    if which in ("validate", "info"):
        return Case(files, [which, "tour.yaml"], None, note, image)
    size = ["--projection", "equirect", "--size", "32x16"] if which == "equirect" else ["--size", "48x32"]
    return Case(files, ["snapshot", "tour.yaml", "--node", "a", *size, "-o", "out/view.png"], "out",
                note, image)


# --- the inputs issue 14 names, one case each ----------------------------------------


def _tour_case(argv, text: str | bytes | None = None, output=None, doc=None, files=None) -> Case:
    """The valid tour with its YAML (``text``, or ``doc`` written out) and
    ``files`` (paths under work/) replaced, running ``argv``."""
    all_files = base_files()
    data = text if text is not None else to_yaml(doc if doc is not None else base_document())
    all_files["work/tour.yaml"] = data.encode("utf-8", "surrogatepass") if isinstance(data, str) else data
    all_files.update({"work/" + k: v for k, v in (files or {}).items()})
    all_files["work/out"] = Dir()
    return Case(all_files, argv, output, " ".join(argv))


def _with(change) -> dict:
    doc = base_document()
    change(doc)
    return doc


def _node_a(**values):
    return _with(lambda d: d["nodes"][0].update(values))


def _plan(path):
    return _with(lambda d: d["floors"]["ground"].update(plan=path))


def _ids(*ids):
    def change(doc):
        for node, new in zip(doc["nodes"], ids):
            old, node["id"] = node["id"], new
            doc["start"] = new if doc["start"] == old else doc["start"]
            for other in doc["nodes"]:
                other["links"] = [new if l == old else {**l, "to": new} if isinstance(l, dict) and l["to"] == old
                                  else l for l in other.get("links", [])]
    return _with(change)


def issue_cases() -> dict:
    """Each hostile input issue 14 reports, as a case (name -> Case)."""
    png, face = image_bytes("png"), lambda **kw: _node_a(faces=["a/bad" + kw.get("suffix", ".png")]
                                                              + [f"a/{f}.png" for f in FACES[1:]])
    snap_all = ["snapshot", "tour.yaml", "--all", "--projection", "cross", "-o"]
    hdr, exr = image_bytes("hdr"), image_bytes("exr")
    bomb = to_yaml(_node_a(title=Raw("[" + ", ".join(["*s"] * 2000) + "]"))).replace(
        "name: \"Fuzz house\"", 'name: &s "' + "A" * 500_000 + '"', 1)
    cases = {
        "yaml control character": _tour_case(["validate", "tour.yaml"], "name: t\x80\x1b\nnodes: []\n"),
        "integer of 4,301 digits": _tour_case(["info", "tour.yaml"], doc=_node_a(position=[huge_int(4301), 0])),
        "300-character tour path": _tour_case(["info", "t" * 300 + ".yaml"]),
        "300-character faces path": _tour_case(["validate", "tour.yaml"], doc=_node_a(faces="x" * 300 + "/{face}.png")),
        "surrogate in an id (info)": _tour_case(["info", "tour.yaml"], doc=_ids("a\ud800")),
        "surrogate in an id (snapshot --all)": _tour_case(snap_all + ["out/"], doc=_ids("a\ud800"), output="out"),
        "control and bidi characters in an id": _tour_case(
            ["validate", "tour.yaml"], doc=_with(lambda d: d["nodes"][0]["links"].append("x\x1b[2J\r\n\u202ey"))),
        "NUL in an id (snapshot --all)": _tour_case(snap_all + ["out/"], doc=_ids("a\x00"), output="out"),
        "alias bomb of bytes (1 MB string aliased 2,000 times)": _tour_case(
            ["validate", "tour.yaml"], bomb),
        "-o with a stray brace": _tour_case(snap_all + ["out/}{node}.png"], output="out"),
        "-o with {node:>99999999}": _tour_case(snap_all + ["out/{node:>99999999}.png"], output="out"),
        "-o with {} and {face}": _tour_case(snap_all + ["out/{}{face}{node}.png"], output="out"),
        "id ../x in snapshot --all": _tour_case(snap_all + ["out/{node}.png"], doc=_ids("../x"), output="out"),
        "id ../x into a named folder": _tour_case(snap_all + ["out/shots/"], doc=_ids("../x"), output="out/shots"),
        "absolute id in snapshot --all": _tour_case(snap_all + ["out/"], doc=_ids(f"{HERE}/beside/x"), output="out"),
        "named pipe as the tour file": _tour_case(["validate", "pipe.yaml"], files={"pipe.yaml": Fifo()}),
        "named pipe as a face": _tour_case(["validate", "tour.yaml"], doc=face(), files={"a/bad.png": Fifo()}),
        "named pipe as the plan": _tour_case(["info", "tour.yaml"], doc=_plan("plans/pipe.png"),
                                             files={"plans/pipe.png": Fifo()}),
        "/dev/zero as the plan": _tour_case(["validate", "tour.yaml"], doc=_plan("/dev/zero")),
        "JPEG claiming 16384² pixels": _tour_case(
            ["validate", "tour.yaml"], doc=face(suffix=".jpg"),
            files={"a/bad.jpg": with_dimensions(image_bytes("jpg"), "jpg", 16384, 16384)}),
        "corrupt HDR face": _tour_case(["validate", "tour.yaml"], doc=face(suffix=".hdr"),
                                       files={"a/bad.hdr": hdr[:len(hdr) // 2 + 10]}),
        "corrupt EXR face": _tour_case(["info", "tour.yaml"], doc=face(suffix=".exr"),
                                       files={"a/bad.exr": with_dimensions(exr, "exr", 1, 30000)}),
        "EXR of infinite pixels": _tour_case(["convert", "in/pano.exr", "-o", "out/pano.png"], output="out",
                                             files={"in/pano.exr": image_bytes("exr-inf", 32, 16)}),
        "plan with a bomb header": _tour_case(["validate", "tour.yaml"],
                                              files={"plans/ground.png": with_dimensions(png, "png", 100_000, 100_000)}),
        "plan of garbage BMP": _tour_case(["validate", "tour.yaml"], doc=_plan("plans/ground.bmp"),
                                          files={"plans/ground.bmp": b"BM" + bytes(range(256)) * 2}),
    }
    for chunk in ("zTXt", "iTXt", "iCCP"):
        cases[f"PNG {chunk} chunk inflating to 50 MB"] = _tour_case(
            ["validate", "tour.yaml"], doc=face(), files={"a/bad.png": png_with_chunk(png, chunk, 50 << 20)})
    return cases
