"""Reading and writing tour files (YAML) as ``tour.model.Tour``.

Only YAML's safe subset is read (PyYAML's SafeLoader: no tags that build
objects), with line numbers kept so that every problem names the file, the
line, the node and the fix. Keys and types are checked against the one
description of the format in ``tour.schema``; this module adds what a schema
cannot say (unique ids, links to real nodes, declared floors, sane extents).
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from . import readable
from .atomic import write_atomic
from .errors import TourError
from .model import Floor, Link, Node, ObjectGrid, ObjectHotspot, Tour, View
from .schema import INVALID, TOUR, Id, Report, YamlList, YamlMap, shown_id

#: Tour files larger than this are refused unread (a tour of 10 000 nodes is ~2 MB).
MAX_BYTES = 16 * 2**20
#: Limit on YAML nodes after expanding aliases (stops "billion laughs").
MAX_VALUES = 1_000_000
#: Limit on nesting (a tour file needs six levels).
MAX_DEPTH = 50
#: Limit on the text of all values after expanding aliases, in bytes: the
#: node count alone lets one long string aliased many times cost gigabytes.
MAX_TEXT_BYTES = 16 * 2**20
#: Longest number, in digits, that a tour file may hold (Python refuses to
#: read integers of over 4,300 digits; no coordinate needs a tenth of this).
MAX_DIGITS = 400


@dataclass
class Reading:
    """What reading a tour file gave: the tour (None when unusable), every
    problem as one line, and the line of each node and floor for later
    messages."""

    tour: Tour | None
    problems: list[str]
    node_lines: dict[str, int] = field(default_factory=dict)
    floor_lines: dict[str, int] = field(default_factory=dict)
    shown: str = ""

    def where(self, node: str | None = None, floor: str | None = None) -> str:
        """The "file:line: node id: " prefix of a message about a node or floor."""
        if node is not None:
            line = self.node_lines.get(node)
            return f"{self.shown}{f':{line}' if line else ''}: node {node}: "
        if floor is not None:
            line = self.floor_lines.get(floor)
            return f"{self.shown}{f':{line}' if line else ''}: floor {floor}: "
        return f"{self.shown}: "

    def relative(self, error) -> str:
        """An error's text with paths inside the tour's folder made relative."""
        text = str(error)
        if self.tour is not None and self.tour.path is not None:
            text = text.replace(str(Path(os.path.abspath(self.tour.path)).parent) + os.sep, "")
        return text


def load(path) -> Tour:
    """Read a tour file; the first problem found raises TourError."""
    reading = read(path)
    if reading.problems:
        raise TourError(reading.problems[0])
    return reading.tour


def read(path) -> Reading:
    """Read a tour file, collecting every problem rather than stopping at the
    first. Nodes and links with problems are left out of the tour."""
    shown = str(path)
    try:
        doc = parse(path)
    except TourError as e:
        return Reading(None, [str(e)], shown=shown)
    report = Report()
    top = TOUR.check(doc, "", 1, report)
    reading = Reading(None, [], shown=shown)
    if top is not INVALID and "nodes" in top:
        reading.tour = _build(top, doc, Path(path), report, reading)
    # In the order found: keys and types first, then what they mean.
    reading.problems = [_render(shown, p) for p in report.problems]
    return reading


def _render(shown: str, problem) -> str:
    line, node, text = problem
    where = f"{shown}:{line}" if line else shown
    return f"{where}: node {node}: {text}" if node else f"{where}: {text}"


# --- YAML with line numbers ----------------------------------------------------


class _Loader(yaml.SafeLoader):
    """SafeLoader whose mappings and sequences remember their lines."""


def _construct_map(loader: _Loader, node: yaml.MappingNode) -> YamlMap:
    explicit = {id(k) for k, _ in node.value}
    loader.flatten_mapping(node)  # merge keys (<<): merged pairs come first
    out = YamlMap()
    out.line = node.start_mark.line + 1
    merged = set()
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=True)
        line = key_node.start_mark.line + 1
        try:
            hash(key)
        except TypeError:
            raise TourError(f"{loader.shown}:{line}: a key must be plain text, not a "
                            "list or mapping: write 'key: value'") from None
        if id(key_node) not in explicit:
            merged.add(key)
        elif key in merged:
            merged.discard(key)  # an explicit key overrides a merged one
        elif key in out:
            raise TourError(f"{loader.shown}:{line}: the key '{key}' appears twice in one "
                            f"mapping (also line {out.lines[key]}): keep one")
        out[key] = loader.construct_object(value_node, deep=True)
        out.lines[key] = line
    return out


def _construct_list(loader: _Loader, node: yaml.SequenceNode) -> YamlList:
    out = YamlList(loader.construct_object(n, deep=True) for n in node.value)
    out.line = node.start_mark.line + 1
    out.lines = [n.start_mark.line + 1 for n in node.value]
    return out


_Loader.add_constructor("tag:yaml.org,2002:map", _construct_map)
_Loader.add_constructor("tag:yaml.org,2002:seq", _construct_list)

#: Tour files up to this size are scanned by libyaml when PyYAML has it
#: (ten times quicker: most of `tour info`'s time on the demo went to
#: PyYAML's pure-Python scanner). Larger ones, and any file libyaml refuses,
#: go through the pure-Python loader, whose messages are the ones we word
#: (and whose recursion stops at Python's limit, where libyaml's C recursion
#: is bounded only by the file's size).
C_LOADER_BYTES = 64 * 2**10

if getattr(yaml, "__with_libyaml__", False):
    class _CLoader(yaml.CSafeLoader):
        """libyaml's scanner and parser, with _Loader's constructors."""

    _CLoader.add_constructor("tag:yaml.org,2002:map", _construct_map)
    _CLoader.add_constructor("tag:yaml.org,2002:seq", _construct_list)
else:  # pragma: no cover - PyYAML built without libyaml
    _CLoader = None


def parse(path):
    """The YAML document of a tour file, as plain values (YamlMap, YamlList,
    str, int, float, bool, None); TourError for a file that is not one."""
    shown = str(path)
    text = _read_text(Path(path), shown)
    if _CLoader is not None and len(text) <= C_LOADER_BYTES:
        loader = _CLoader(text)
        loader.shown = shown
        try:
            root = loader.get_single_node()
            if root is not None:
                _check_size(root, shown)
                return loader.construct_document(root)
        except (yaml.YAMLError, RecursionError):
            pass                 # worded below, as the pure-Python loader finds it
        finally:
            loader.dispose()
    loader = _Loader(text)  # the text is checked: YAML's reader accepts every character
    loader.shown = shown
    try:
        root = loader.get_single_node()
        if root is None:
            raise TourError(f"{shown}: the file is empty: write a tour (name:, nodes:); "
                            "see 'tour schema'")
        _check_size(root, shown)
        return loader.construct_document(root)
    except yaml.MarkedYAMLError as e:
        raise TourError(_yaml_message(shown, e, text)) from None
    except yaml.YAMLError as e:
        raise TourError(f"{shown}: not valid YAML ({e}): fix the syntax") from None
    except RecursionError:
        raise TourError(f"{shown}: nested too deeply to be a tour file: "
                        "see 'tour schema' for the format") from None
    finally:
        loader.dispose()


def _read_text(path: Path, shown: str) -> str:
    st = readable.regular_file(path, "no such file: check the path of the tour file",
                               "is a folder, not a tour file: give the .yaml file inside it")
    if st.st_size > MAX_BYTES:
        raise TourError(f"{shown}: is {st.st_size / 2**20:.0f} MB, too big for a tour file "
                        f"(the limit is {MAX_BYTES // 2**20} MB): is this the right file?")
    try:
        with readable.open_regular(path, "no such file", "is a folder") as f:
            data = f.read(MAX_BYTES + 1)
    except OSError as e:
        raise TourError(f"{shown}: cannot be read ({e.strerror}): check its permissions") from None
    if len(data) > MAX_BYTES:
        raise TourError(f"{shown}: too big for a tour file: is this the right file?")
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        line = data.count(b"\n", 0, e.start) + 1
        raise TourError(f"{shown}:{line}: not UTF-8 text (byte 0x{data[e.start]:02x}): "
                        "save the tour file as UTF-8") from None
    bad = _NOT_YAML.search(text)
    if bad is not None:
        line = text.count("\n", 0, bad.start()) + 1
        column = bad.start() - (text.rfind("\n", 0, bad.start()) + 1) + 1
        if bad.group() == "\x00":
            raise TourError(f"{shown}:{line}: contains a NUL byte, so it is not a text file: "
                            "give the tour's .yaml file")
        raise TourError(f"{shown}:{line}: column {column} holds the control character "
                        f"U+{ord(bad.group()):04X}, which YAML does not allow: delete it "
                        "(write it as an escape such as \\x07 inside double quotes)")
    return text


#: Characters YAML 1.1 does not allow in a file (its "printable" set inverted).
_NOT_YAML = re.compile("[^\x09\x0a\x0d\x20-\x7e\x85\xa0-\ud7ff\ue000-\ufffd"
                       "\U00010000-\U0010ffff]")


def _check_size(root, shown: str) -> None:
    """Refuse documents that aliases blow up (in values or in bytes of text),
    cycles, absurd nesting, numbers no float holds and text that is no
    Unicode, before anything is built from them."""
    sizes: dict[int, tuple[int, int]] = {}
    busy: set[int] = set()

    def size(node, depth) -> tuple[int, int]:
        key = id(node)
        if key in sizes:
            return sizes[key]
        line = node.start_mark.line + 1
        if key in busy:
            raise TourError(f"{shown}:{line}: an alias refers to itself: remove the loop")
        if depth > MAX_DEPTH:
            raise TourError(f"{shown}:{line}: nested too deeply to be a tour file: "
                            "see 'tour schema' for the format")
        busy.add(key)
        values, text = 1, 0
        if isinstance(node, yaml.ScalarNode):
            text = len(node.value.encode("utf-8", "surrogatepass"))
            _check_scalar(node, shown, line)
        else:
            children = node.value if isinstance(node, yaml.SequenceNode) else \
                [n for pair in node.value for n in pair]
            for child in children:
                v, t = size(child, depth + 1)
                values, text = values + v, text + t
        busy.discard(key)
        if values > MAX_VALUES:
            raise TourError(f"{shown}:{line}: aliases expand to over {MAX_VALUES:,} values "
                            "(an alias bomb?): write the values out or use fewer aliases")
        if text > MAX_TEXT_BYTES:
            raise TourError(f"{shown}:{line}: aliases expand to over {MAX_TEXT_BYTES // 2**20} MB "
                            "of text (an alias bomb?): write the values out or use fewer aliases")
        sizes[key] = (values, text)
        return values, text

    size(root, 0)


_SURROGATE = re.compile("[\ud800-\udfff]")


def _check_scalar(node: yaml.ScalarNode, shown: str, line: int) -> None:
    """A lone surrogate (from an escape such as "\\udc80") is no character: it
    cannot be printed, saved as UTF-8 or name a file. A number longer than
    MAX_DIGITS is refused before Python turns it into an integer (a plain
    scalar's style is None from PyYAML, "" from libyaml)."""
    bad = _SURROGATE.search(node.value)
    if bad is not None:
        raise TourError(f"{shown}:{line}: the text holds \\u{ord(bad.group()):04x}, half of "
                        "a UTF-16 surrogate pair and no character: write the character "
                        "itself (the file is UTF-8) or remove the escape")
    if not node.style and len(node.value) > MAX_DIGITS \
            and node.tag == "tag:yaml.org,2002:int" or (
            node.tag == "tag:yaml.org,2002:float" and len(node.value) > 4 * MAX_DIGITS):
        digits = sum(c.isalnum() for c in node.value)
        raise TourError(f"{shown}:{line}: a number of {digits:,} digits, not a finite number "
                        "a tour can use: write an ordinary number")


def _yaml_message(shown: str, e: yaml.MarkedYAMLError, text: str) -> str:
    mark = e.problem_mark or e.context_mark
    line = mark.line + 1 if mark else None
    where = f"{shown}:{line}" if line else shown
    problem = (e.problem or e.context or "").strip()
    if "another document" in problem:
        return f"{where}: a second YAML document ('---') starts here: a tour file holds one; remove it"
    if isinstance(e, yaml.constructor.ConstructorError) and "tag" in problem:
        tag = problem.split("tag", 1)[1].strip(" '")
        tag = tag.replace("tag:yaml.org,2002:", "!!")
        return (f"{where}: the tag {tag} is not allowed (tour files are plain YAML and are "
                "read safely): remove it")
    source_line = text.splitlines()[mark.line] if mark and mark.line < len(text.splitlines()) else ""
    if "\t" in source_line[: len(source_line) - len(source_line.lstrip())] or "'\\t'" in problem:
        return f"{where}: a tab in the indentation: YAML indents with spaces; replace the tab"
    return f"{where}: not valid YAML ({problem}): fix the syntax there"


# --- from checked values to the model --------------------------------------------


def _absolute(base: Path, text: str) -> Path:
    p = Path(os.path.expanduser(text))
    return Path(os.path.normpath(p if p.is_absolute() else base / p))


def _source(base: Path, value):
    """A ``faces`` or ``depth`` value with its paths made absolute (None stays None)."""
    if isinstance(value, list):
        return [_absolute(base, f) for f in value]
    return None if value is None else _absolute(base, value)


def _build(top: YamlMap, doc, path: Path, report: Report, reading: Reading) -> Tour | None:
    base = Path(os.path.abspath(path)).parent
    floors = {}
    for fid, f in top.get("floors", {}).items():
        line = top["floors"].lines[fid]
        reading.floor_lines[fid] = line
        extent = f.get("extent")
        if extent is not None:
            xmin, ymin, xmax, ymax = extent
            if not (xmin < xmax and ymin < ymax):
                report.add(f.lines.get("extent", line),
                           f"floor {fid}: extent {list(extent)} is empty: write "
                           "[xmin, ymin, xmax, ymax] with xmin < xmax and ymin < ymax")
                extent = None
            else:
                extent = tuple(extent)
        floors[fid] = Floor(id=fid, name=f.get("name", ""), z=f.get("z", 0.0),
                            plan=_absolute(base, f["plan"]) if "plan" in f else None,
                            extent=extent)

    # Ids first: links are checked against every id the file declares, even
    # of nodes that have other problems (those already have a message).
    raw_nodes = doc.get("nodes") if isinstance(doc, dict) else None
    declared: dict[str, int] = {}
    for i, raw in enumerate(raw_nodes if isinstance(raw_nodes, list) else []):
        if isinstance(raw, dict) and Id("").accepts(raw.get("id")):
            nid = str(raw["id"])
            line = getattr(raw, "line", None)
            if nid in declared:
                report.add(line, f"the id {shown_id(nid)} is used twice (also line "
                                 f"{declared[nid]}): give every node its own id",
                           node=shown_id(nid))
            else:
                declared[nid] = line

    nodes: dict[str, Node] = {}
    for n in top["nodes"]:
        node = _node(n, base, floors, declared, report)
        if node is not None and node.id not in nodes:
            nodes[node.id] = node
            reading.node_lines[node.id] = n.line
    # Nodes that failed their checks still count as declared, for link checks,
    # but never reach the tour.
    if "nodes" not in top or not nodes:
        return None
    start = top.get("start")
    if start is not None and start not in declared:
        report.add(top.lines["start"], f"start {start} is not a node: use one of "
                                       f"{_some(declared)}")
    if start is None or start not in nodes:
        start = next(iter(nodes))
    return Tour(name=top.get("name", ""), nodes=nodes, start=start,
                eye_height=top.get("eye_height", 1.6), floors=floors, path=path,
                opened=list(top.get("opened") or []))


def _some(ids) -> str:
    ids = list(ids)
    return ", ".join(ids[:8]) + (f" ({len(ids)} nodes)" if len(ids) > 8 else "")


def _node(n: YamlMap, base: Path, floors: dict, declared: dict, report: Report) -> Node | None:
    """A Node from checked values, or None when its id or position is unusable
    (its floor and links are checked all the same)."""
    if "id" not in n:
        return None
    nid = n["id"]
    report.node = nid
    try:
        floor = n.get("floor")
        if floor is not None and floor not in floors:
            known = f"use one of {', '.join(floors)}" if floors else "declare it under floors:"
            report.add(n.lines["floor"], f"floor {floor} is not declared: {known}")
            floor = None
        if floor is None and "floor" not in n and len(floors) == 1:
            floor = next(iter(floors))
        links, seen = [], set()
        for i, link in enumerate(n.get("links", [])):
            line = n["links"].lines[i]
            if isinstance(link, dict):
                if "to" not in link:
                    continue  # already reported as missing
                target, one_way = link["to"], link.get("one_way", False)
            else:
                target, one_way = link, False
            if target == nid:
                report.add(line, f"links to itself: remove {nid} from its links")
            elif target not in declared:
                report.add(line, f"links to {target}, which is not a node: use one of "
                                 f"{_some(declared)} or add node {target}")
            elif target in seen:
                report.add(line, f"links to {target} twice: remove one of the two")
            else:
                seen.add(target)
                links.append(Link(target, one_way))
        faces, depth = _source(base, n.get("faces")), _source(base, n.get("depth"))
        view = View(**n["view"]) if "view" in n else None
        kind = n.get("kind", "cube")
        grid = _object(n, base, declared, report) if kind == "object" else None
        if "position" not in n:
            return None
        position = n["position"]
        return Node(id=nid, x=position[0], y=position[1],
                    z=position[2] if len(position) > 2 else None, faces=faces,
                    title=n.get("title", ""), view=view, yaw_offset=n.get("yaw_offset", 0.0),
                    floor=floor, links=links, naming=n.get("naming"), layout=n.get("layout"),
                    convention=n.get("convention"), depth=depth, kind=kind, object=grid)
    finally:
        report.node = None


def _object(n: YamlMap, base: Path, declared: dict, report: Report) -> ObjectGrid | None:
    """The frames of a ``kind: object`` node, or None (reported) when unusable."""
    line = n.line
    if "faces" in n:
        report.add(n.lines["faces"], "an object node has frames, not faces: remove 'faces:' "
                                     "(the frames go under object:)")
    if "object" not in n:
        report.add(line, "'kind: object' needs 'object:' (its frames: frames, columns, rows, "
                         "center, distance)")
        return None
    o = n["object"]
    if not all(k in o for k in ("frames", "columns", "rows", "center", "distance")):
        return None  # the missing key is reported already
    at = o.lines
    problem = frame_pattern_problem(o["frames"], o["columns"], o["rows"])
    if problem:
        report.add(at.get("frames", line), f"object.frames {o['frames']!r} {problem}")
        return None
    frame = tuple(o.get("frame", (0, 0)))
    if not (frame[0] < o["columns"] and frame[1] < o["rows"]):
        report.add(at.get("frame", line), f"object.frame {list(frame)} lies outside the grid of "
                                          f"{o['columns']} columns and {o['rows']} rows: "
                                          "count from 0")
        frame = (0, 0)
    hotspots = []
    for i, h in enumerate(o.get("hotspots", [])):
        if "to" not in h or "point" not in h:
            continue
        if h["to"] not in declared:
            report.add(o["hotspots"].lines[i], f"object.hotspots[{i}] leads to {h['to']}, which "
                                               f"is not a node: use one of {_some(declared)}")
            continue
        hotspots.append(ObjectHotspot(h["to"], tuple(h["point"]), h.get("title", "")))
    return ObjectGrid(frames=str(_absolute(base, o["frames"])), columns=o["columns"],
                      rows=o["rows"], center=tuple(o["center"]), distance=o["distance"],
                      pan=tuple(o.get("pan", (0.0, 360.0 / o["columns"]))),
                      tilt=tuple(o.get("tilt", (30.0, 0.0))), wrap=o.get("wrap", True),
                      frame=frame, fov=o.get("fov", 40.0), hotspots=hotspots)


def frame_pattern_problem(pattern: str, columns: int, rows: int) -> str | None:
    """What makes ``pattern`` unable to name a grid's frames, or None: only
    {column} and {row} fields, each present when the grid has more than one
    of them."""
    import string

    braces = ("is not a pattern of {column} and {row} (a format such as {column:02d} is "
              "allowed): fix the braces")
    try:
        fields = {f for _, f, _, _ in string.Formatter().parse(pattern) if f is not None}
    except ValueError:
        return braces
    other = fields - {"column", "row"}
    if other:
        return (f"has the field {{{sorted(other)[0]}}}: a frame pattern knows only {{column}} "
                "and {row}")
    if len(pattern) > 1024 or any(len(spec or "") > 8 for _, _, spec, _ in
                                  string.Formatter().parse(pattern)):
        return "is too long a pattern: write a file name such as {row}_{column:02d}.jpg"
    try:
        pattern.format(column=0, row=0)
    except (ValueError, KeyError, IndexError, AttributeError, TypeError):
        return braces
    for name, count in (("column", columns), ("row", rows)):
        if count > 1 and name not in fields:
            return (f"has no {{{name}}} but the grid has {count} {name}s: put {{{name}}} in "
                    "the file name")
    return None


# --- writing -----------------------------------------------------------------------


def to_document(tour: Tour, path) -> dict:
    """The tour as plain values in the tour-file format, paths relative to ``path``'s folder."""
    base = Path(os.path.abspath(path)).parent

    def rel(p) -> str:
        p = Path(p)
        if not p.is_absolute():
            return p.as_posix()
        try:
            return Path(os.path.relpath(p, base)).as_posix()
        except ValueError:  # another drive
            return p.as_posix()

    def num(x):
        x = float(x)
        if not math.isfinite(x):
            raise TourError(f"{path}: cannot write {x}: tour files hold finite numbers only")
        return int(x) if x.is_integer() and abs(x) < 2**53 else x

    doc: dict = {"name": tour.name, "start": tour.start}
    if tour.eye_height != 1.6:
        doc["eye_height"] = num(tour.eye_height)
    if tour.floors:
        doc["floors"] = {}
        for fid, f in tour.floors.items():
            out: dict = {}
            if f.name:
                out["name"] = f.name
            out["z"] = num(f.z)
            if f.plan is not None:
                out["plan"] = rel(f.plan)
            if f.extent is not None:
                out["extent"] = [num(v) for v in f.extent]
            doc["floors"][fid] = out
    if tour.opened:
        doc["opened"] = list(tour.opened)
    doc["nodes"] = []
    for n in tour.nodes.values():
        out = {"id": n.id, "position": [num(n.x), num(n.y)] + ([num(n.z)] if n.z is not None else [])}
        if n.floor is not None:
            out["floor"] = n.floor
        if n.title:
            out["title"] = n.title
        for key in ("faces", "depth"):
            source = getattr(n, key)
            if source is not None:
                out[key] = [rel(p) for p in source] if isinstance(source, list) else rel(source)
        for key in ("naming", "layout", "convention"):
            if getattr(n, key):
                out[key] = getattr(n, key)
        if n.view is not None:
            out["view"] = {k: num(getattr(n.view, k)) for k in ("yaw", "pitch", "roll", "fov")}
        if n.yaw_offset:
            out["yaw_offset"] = num(n.yaw_offset)
        if n.links:
            out["links"] = [{"to": l.target, "one_way": True} if l.one_way else l.target
                            for l in n.links]
        if n.kind == "object" and n.object is not None:
            out["kind"] = "object"
            out["object"] = _object_document(n.object, rel, num)
        doc["nodes"].append(out)
    return doc


def _object_document(o: ObjectGrid, rel, num) -> dict:
    out = {"frames": rel(o.frames), "columns": o.columns, "rows": o.rows,
           "center": [num(v) for v in o.center], "distance": num(o.distance),
           "pan": [num(v) for v in o.pan], "tilt": [num(v) for v in o.tilt],
           "wrap": bool(o.wrap), "frame": [int(v) for v in o.frame], "fov": num(o.fov)}
    if o.hotspots:
        out["hotspots"] = [{"to": h.target, "point": [num(v) for v in h.point],
                            **({"title": h.title} if h.title else {})} for h in o.hotspots]
    return out


def save(tour: Tour, path) -> Path:
    """Write a tour file atomically (a temporary file, then a rename), paths
    relative to the file's folder. Returns the path written."""
    path = Path(path)
    text = yaml.safe_dump(to_document(tour, path), sort_keys=False, allow_unicode=True,
                          default_flow_style=None, width=100)
    folder = path.parent if str(path.parent) else Path(".")
    if not folder.is_dir():
        raise TourError(f"{path}: the folder {folder} does not exist: create it first")
    write_atomic(path, text.encode("utf-8"))
    return path
