"""The tour-file format, described once: the loader checks keys and types
against this description and ``schema()`` turns it into a JSON Schema
(draft 2020-12) for editors, so the two cannot drift apart.

Each kind of value knows how to describe itself as JSON Schema (``json``) and
how to check and convert a value read from YAML (``check``), reporting what
is wrong and how to fix it. Values read by ``tour.tourfile`` carry line
numbers (``YamlMap`` and ``YamlList``); the checks keep them.
"""

from __future__ import annotations

import difflib
import math

SCHEMA_ID = "https://tour.invalid/schema/tour.json"

#: Returned by ``check`` for a value that could not be used.
INVALID = object()


class YamlMap(dict):
    """A mapping read from YAML: ``line`` is where it starts and
    ``lines[key]`` the line of each key (1-based)."""

    line: int | None = None

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.lines: dict = {}


class YamlList(list):
    """A sequence read from YAML: ``line`` where it starts, ``lines[i]`` the
    line of each item (1-based)."""

    line: int | None = None

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.lines: list = []


class Report:
    """Problems found while reading one tour file, each with its line and
    the node it belongs to."""

    def __init__(self):
        self.problems: list[tuple[int | None, str | None, str]] = []
        self.node: str | None = None

    def add(self, line: int | None, text: str, node: str | None = None) -> None:
        self.problems.append((line, node if node is not None else self.node, text))


def describe(value) -> str:
    """How a wrong value reads in a message: its YAML type and a short repr."""
    if value is None:
        return "nothing"
    if isinstance(value, bool):
        return f"the boolean {str(value).lower()}"
    if isinstance(value, (int, float)):
        return f"the number {value!r}" if abs(value) < 1e15 else "a huge number"
    if isinstance(value, str):
        text = value if len(value) <= 40 else value[:37] + "..."
        return f"the text {text!r}"
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, (list, tuple)):
        return "a list"
    return f"a {type(value).__name__}"


def _line(value, fallback):
    return getattr(value, "line", None) or fallback


class Kind:
    """A kind of value in the tour file."""

    what = "a value"

    def __init__(self, doc: str):
        self.doc = doc

    def accepts(self, value) -> bool:
        """Whether the value has this kind's YAML shape (for ``Either``)."""
        raise NotImplementedError

    def json(self, defs: dict) -> dict:
        raise NotImplementedError

    def check(self, value, name: str, line, report: Report):
        raise NotImplementedError

    def _wrong(self, value, name, line, report, hint=""):
        fix = hint or f"write {self.what}"
        name = name or "the tour file"
        if value is None:
            report.add(line, f"{name} has no value: {fix} or remove the key")
        else:
            report.add(line, f"{name} must be {self.what}, not {describe(value)}: {fix}")
        return INVALID


class Text(Kind):
    what = "text"

    def accepts(self, value):
        return isinstance(value, str)

    def json(self, defs):
        return {"type": "string", "description": self.doc}

    def check(self, value, name, line, report):
        if not isinstance(value, str):
            hint = "put it in quotes" if isinstance(value, (int, float)) else ""
            return self._wrong(value, name, line, report, hint)
        return value


class FilePath(Text):
    what = "a path (text)"

    def json(self, defs):
        return {"type": "string", "minLength": 1, "description": self.doc}

    def check(self, value, name, line, report):
        value = super().check(value, name, line, report)
        if value == "":
            report.add(line, f"{name} is empty: give a path relative to the tour file")
            return INVALID
        return value


#: Ids name files and folders (a node's faces, a floor's plan, snapshots), so
#: they keep to characters that are safe in a file name on every system.
ID_MAX = 64
ID_PATTERN = f"^(?!.*\\.\\.)[A-Za-z0-9][A-Za-z0-9_.-]{{0,{ID_MAX - 1}}}$"
ID_RULE = (f"letters, digits, _ - and . (not first, no '..'), at most {ID_MAX} characters, "
           "like g1 or floor0-05")


def id_problem(text: str) -> str | None:
    """What makes ``text`` unusable as a node or floor id, or None."""
    if len(text) > ID_MAX:
        return f"is {len(text)} characters long"
    if ".." in text:
        return "contains '..'"
    for i, ch in enumerate(text):
        if not (ch.isascii() and (ch.isalnum() or (i and ch in "_.-"))):
            return f"starts with {ch!r}" if i == 0 else f"contains {ch!r}"
    return None


def shown_id(value) -> str:
    """An id as messages name it: as it is when valid, else quoted with escapes
    and cut short (an id may hold anything before it is checked)."""
    text = str(value)
    if not id_problem(text) and text:
        return text
    return repr(text if len(text) <= 40 else text[:37] + "...")


class Id(Kind):
    """A node or floor id: text, or an integer (read as its text), from the
    safe set of ``ID_RULE``."""

    what = "an id (text)"

    def accepts(self, value):
        return isinstance(value, str) or (isinstance(value, int) and not isinstance(value, bool))

    def json(self, defs):
        return {"anyOf": [{"type": "string", "pattern": ID_PATTERN, "maxLength": ID_MAX},
                          {"type": "integer", "minimum": 0, "maximum": 10 ** ID_MAX - 1}],
                "description": f"{self.doc} Allowed: {ID_RULE}."}

    def check(self, value, name, line, report):
        if not self.accepts(value):
            return self._wrong(value, name, line, report)
        if isinstance(value, int) and (value < 0 or value >= 10 ** ID_MAX):
            report.add(line, f"{name} is {describe(value)}: an id that is a number is "
                             f"0 or more, at most {ID_MAX} digits; or write it as text")
            return INVALID
        value = str(value)
        if not value.strip():
            report.add(line, f"{name} is empty: give it a name, like g1")
            return INVALID
        problem = id_problem(value)
        if problem:
            report.add(line, f"{name} {shown_id(value)} {problem}: ids name files and "
                             f"folders, so use {ID_RULE}")
            return INVALID
        return value


class Number(Kind):
    what = "a number"

    def __init__(self, doc, minimum=None, maximum=None, above=None, below=None):
        super().__init__(doc)
        self.minimum, self.maximum, self.above, self.below = minimum, maximum, above, below

    def accepts(self, value):
        return isinstance(value, (int, float)) and not isinstance(value, bool)

    def json(self, defs):
        out = {"type": "number", "description": self.doc}
        for key, v in (("minimum", self.minimum), ("maximum", self.maximum),
                       ("exclusiveMinimum", self.above), ("exclusiveMaximum", self.below)):
            if v is not None:
                out[key] = v
        return out

    def range_text(self) -> str:
        lo = f"{self.minimum} ≤ " if self.minimum is not None else (
            f"{self.above} < " if self.above is not None else "")
        hi = f" ≤ {self.maximum}" if self.maximum is not None else (
            f" < {self.below}" if self.below is not None else "")
        return f"{lo}value{hi}"

    def check(self, value, name, line, report):
        if not self.accepts(value):
            if isinstance(value, str) and _numeric(value):
                if not math.isfinite(float(value)):
                    report.add(line, f"{name} is {value}, not a finite number: "
                                     "write an ordinary number")
                    return INVALID
                hint = ("YAML reads it as text: drop any quotes and write it with a "
                        "decimal point, like 1.5 or 1.0e+3")
            else:
                hint = ""
            return self._wrong(value, name, line, report, hint)
        try:
            x = float(value)
        except OverflowError:
            x = math.inf
        if not math.isfinite(x):
            shown = "a huge number" if isinstance(value, int) else value
            report.add(line, f"{name} is {shown}, not a finite number: write an ordinary number")
            return INVALID
        if ((self.minimum is not None and x < self.minimum)
                or (self.maximum is not None and x > self.maximum)
                or (self.above is not None and x <= self.above)
                or (self.below is not None and x >= self.below)):
            report.add(line, f"{name} is {value}, out of range: use {self.range_text()}")
            return INVALID
        return x


def _numeric(text: str) -> bool:
    try:
        float(text)
        return True
    except ValueError:
        return False


class Whole(Number):
    """A whole number (a count or an index), read as an int."""

    what = "a whole number"

    def json(self, defs):
        return {**super().json(defs), "type": "integer"}

    def check(self, value, name, line, report):
        x = super().check(value, name, line, report)
        if x is INVALID:
            return x
        if not float(x).is_integer():
            report.add(line, f"{name} is {value}, not a whole number: write one like 36")
            return INVALID
        return int(x)


class Word(Text):
    """One of a few words."""

    def __init__(self, doc, words: tuple[str, ...]):
        super().__init__(doc)
        self.words = words
        self.what = "one of " + ", ".join(words)

    def json(self, defs):
        return {"type": "string", "enum": list(self.words), "description": self.doc}

    def check(self, value, name, line, report):
        if value not in self.words:
            return self._wrong(value, name, line, report, f"write {self.what}")
        return value


class Flag(Kind):
    what = "true or false"

    def accepts(self, value):
        return isinstance(value, bool)

    def json(self, defs):
        return {"type": "boolean", "description": self.doc}

    def check(self, value, name, line, report):
        return value if isinstance(value, bool) else self._wrong(value, name, line, report)


class ListOf(Kind):
    def __init__(self, doc, item: Kind, min_items=0, max_items=None, what=None,
                 partial=False):
        super().__init__(doc)
        self.item, self.min_items, self.max_items = item, min_items, max_items
        # partial: a list of independent items (nodes, links) keeps its good
        # items when some are bad, so that validation can go on with them.
        self.partial = partial
        self.what = what or "a list"

    def accepts(self, value):
        return isinstance(value, list)

    def json(self, defs):
        out = {"type": "array", "description": self.doc, "items": self.item.json(defs)}
        if self.min_items:
            out["minItems"] = self.min_items
        if self.max_items is not None:
            out["maxItems"] = self.max_items
        return out

    def count_text(self):
        if self.max_items == self.min_items:
            return f"exactly {self.min_items} items"
        if self.max_items is None:
            return f"at least {self.min_items} item{'s' if self.min_items > 1 else ''}"
        return f"{self.min_items} to {self.max_items} items"

    def check(self, value, name, line, report):
        if not isinstance(value, list):
            return self._wrong(value, name, line, report)
        line = _line(value, line)
        n = len(value)
        if n < self.min_items or (self.max_items is not None and n > self.max_items):
            if n == 0:
                report.add(line, f"{name} is empty: give {self.count_text()}")
            else:
                report.add(line, f"{name} has {n} items: give {self.count_text()}")
            return INVALID
        out = YamlList()
        out.line = line
        lines = getattr(value, "lines", [])
        ok = True
        for i, item in enumerate(value):
            at = lines[i] if i < len(lines) else line
            checked = self.item.check(item, f"{name}[{i}]", at, report)
            if checked is INVALID:
                ok = False
                continue
            out.append(checked)
            out.lines.append(at)
        return out if ok or self.partial else INVALID


class Field:
    """One key of a ``Record``."""

    def __init__(self, kind: Kind, required: bool = False):
        self.kind, self.required = kind, required


class Record(Kind):
    """A mapping with known keys; unknown keys are refused with a
    did-you-mean. ``label`` names the key whose value names the record in
    messages (a node's id); ``needs`` lists keys that require others."""

    what = "a mapping (key: value lines)"

    def __init__(self, doc, fields: dict[str, Field], ref: str | None = None,
                 label: str | None = None, needs: dict[str, list[str]] | None = None,
                 title: str | None = None):
        super().__init__(doc)
        self.fields, self.ref, self.label = fields, ref, label
        self.needs = needs or {}
        self.title = title

    def accepts(self, value):
        return isinstance(value, dict)

    def body(self, defs) -> dict:
        out = {"type": "object", "description": self.doc,
               "properties": {k: f.kind.json(defs) for k, f in self.fields.items()},
               "additionalProperties": False}
        if self.title:
            out["title"] = self.title
        required = [k for k, f in self.fields.items() if f.required]
        if required:
            out["required"] = required
        if self.needs:
            out["dependentRequired"] = self.needs
        return out

    def json(self, defs):
        if self.ref is None:
            return self.body(defs)
        if self.ref not in defs:
            defs[self.ref] = None  # reserve the name first: records may nest
            defs[self.ref] = self.body(defs)
        return {"$ref": f"#/$defs/{self.ref}", "description": self.doc}

    def check(self, value, name, line, report):
        if not isinstance(value, dict):
            return self._wrong(value, name, line, report)
        line = _line(value, line)
        lines = getattr(value, "lines", {})
        saved = report.node
        if self.label is not None:
            label = value.get(self.label)
            report.node = shown_id(label) if Id("").accepts(label) else name
        out = YamlMap()
        out.line = line
        for key, item in value.items():
            at = lines.get(key, line)
            where = key if self.label is not None or not name else f"{name}.{key}"
            if key not in self.fields:
                report.add(at, _unknown_key(key, list(self.fields),
                                            name if self.label is None else ""))
                continue
            checked = self.fields[key].kind.check(item, where, at, report)
            if checked is not INVALID:
                out[key] = checked
                out.lines[key] = at
        for key, f in self.fields.items():
            if f.required and key not in value:
                where = f"{name}: " if name and self.label is None else ""
                report.add(line, f"{where}'{key}' is missing: add '{key}:' ({f.kind.doc.split('.')[0].lower()})")
        for key, wanted in self.needs.items():
            for other in wanted:
                if key in value and other not in value:
                    where = f"{name}: " if name and self.label is None else ""
                    report.add(line, f"{where}'{key}' needs '{other}': add '{other}:' "
                                     f"({self.fields[other].kind.doc.split('.')[0].lower()})")
        report.node = saved
        return out


def _unknown_key(key, known, parent) -> str:
    text = str(key)
    close = difflib.get_close_matches(text, known, n=1, cutoff=0.6)
    if not isinstance(key, str):
        text = describe(key)
    inside = f" in {parent}" if parent else ""
    fix = f"did you mean '{close[0]}'?" if close else f"known keys are {', '.join(known)}"
    return f"unknown key '{text}'{inside}: {fix}"


class MapOf(Kind):
    """A mapping from ids to values of one kind (the floors)."""

    what = "a mapping (id: value lines)"

    def __init__(self, doc, value: Kind):
        super().__init__(doc)
        self.value = value

    def accepts(self, value):
        return isinstance(value, dict)

    def json(self, defs):
        return {"type": "object", "description": self.doc,
                "additionalProperties": self.value.json(defs)}

    def check(self, value, name, line, report):
        if not isinstance(value, dict):
            return self._wrong(value, name, line, report)
        out = YamlMap()
        out.line = _line(value, line)
        lines = getattr(value, "lines", {})
        for key, item in value.items():
            at = lines.get(key, out.line)
            k = Id("").check(key, f"a key of {name}", at, report)
            if k is INVALID:
                continue
            checked = self.value.check(item, f"{name}.{k}", at, report)
            if checked is not INVALID:  # keep the good ones, as for nodes
                out[k] = checked
                out.lines[k] = at
        return out


class Either(Kind):
    """One of several kinds, told apart by their YAML shape."""

    def __init__(self, doc, *kinds: Kind, what: str):
        super().__init__(doc)
        self.kinds, self.what = kinds, what

    def accepts(self, value):
        return any(k.accepts(value) for k in self.kinds)

    def json(self, defs):
        return {"description": self.doc, "anyOf": [k.json(defs) for k in self.kinds]}

    def check(self, value, name, line, report):
        for kind in self.kinds:
            if kind.accepts(value):
                return kind.check(value, name, line, report)
        return self._wrong(value, name, line, report)


# --- the format --------------------------------------------------------------

VIEW = Record(
    "The initial view at this node, in degrees.",
    {
        "yaw": Field(Number("Degrees clockwise from north (+y) seen from above; 90 looks along +x.")),
        "pitch": Field(Number("Degrees up from the horizon.", minimum=-90, maximum=90)),
        "roll": Field(Number("Degrees; positive turns the camera's up toward its right.")),
        "fov": Field(Number("Vertical field of view in degrees.", above=0, below=180)),
    },
    ref="view")

LINK = Either(
    "A node this node links to: its id, or {to: id, one_way: true}.",
    Id("Id of the linked node; the link works both ways."),
    Record("A link with options.", {
        "to": Field(Id("Id of the linked node."), required=True),
        "one_way": Field(Flag("True: only this node leads to the other, not back.")),
    }, ref="link"),
    what="a node id or a mapping {to: id, one_way: true}")

FACES_SOURCE = Either(
    "The six faces: a folder (names detected), a pattern with {face} such as "
    "g1/{face}.jpg, a list of six files px nx py ny pz nz, or one layout image. "
    "Paths are relative to the tour file.",
    FilePath("A folder, a pattern containing {face}, or one layout image."),
    ListOf("Six image files in the order px nx py ny pz nz.",
           FilePath("An image file."), min_items=6, max_items=6, what="a list of six paths"),
    what="a path or a list of six paths")

DEPTH_SOURCE = Either(
    "Depth faces (metres from the eye along each pixel's ray; inf where nothing is hit), "
    "single-channel EXR: a folder holding px.depth.exr ..., a pattern with {face} such as "
    "g1/{face}.depth.exr, or a list of six files px nx py ny pz nz. tour bake writes them.",
    FilePath("A folder or a pattern containing {face}."),
    ListOf("Six depth files in the order px nx py ny pz nz.",
           FilePath("An EXR file."), min_items=6, max_items=6, what="a list of six paths"),
    what="a path or a list of six paths")


def _pair(doc):
    return ListOf(doc, Number("Degrees."), min_items=2, max_items=2,
                  what="a list [first, step]")


OBJECT_HOTSPOT = Record("A spot on the object that leads to a node.", {
    "to": Field(Id("Id of the node the spot leads to."), required=True),
    "point": Field(ListOf("The spot's world position [x, y, z] in metres.",
                          Number("A coordinate in metres."), min_items=3, max_items=3,
                          what="a list [x, y, z]"), required=True),
    "title": Field(Text("A name shown beside the spot (default: the node's title).")),
}, ref="object_hotspot")

OBJECT = Record(
    "The frames of an object node: a grid of views over pan and tilt, all looking "
    "at the centre from the same distance (as QuickTime VR object movies).",
    {
        "frames": Field(FilePath("Pattern of the frame files with {column} and {row}, such "
                                 "as house/{row}_{column}.jpg, relative to the tour file."),
                        required=True),
        "columns": Field(Whole("Frames around (pan steps).", minimum=1, maximum=720),
                         required=True),
        "rows": Field(Whole("Frames up and down (tilt steps).", minimum=1, maximum=180),
                      required=True),
        "center": Field(ListOf("The point every frame looks at, [x, y, z] in metres.",
                               Number("A coordinate in metres."), min_items=3, max_items=3,
                               what="a list [x, y, z]"), required=True),
        "distance": Field(Number("Metres from the centre to the camera.", above=0),
                          required=True),
        "pan": Field(_pair("Pan of column 0 and the step per column, in degrees "
                           "(default [0, 360/columns]); pan 90 stands west looking east.")),
        "tilt": Field(_pair("Tilt of row 0 and the step per row, in degrees (default "
                            "[30, 0]); positive tilt looks down from above.")),
        "wrap": Field(Flag("True (default): turning past the last column comes back to the "
                           "first.")),
        "frame": Field(ListOf("The initial frame [column, row] (default [0, 0]).",
                              Whole("An index from 0.", minimum=0), min_items=2, max_items=2,
                              what="a list [column, row]")),
        "fov": Field(Number("Vertical field of view of the frames in degrees (default 40).",
                            above=0, below=180)),
        "hotspots": Field(ListOf("Spots on the object that lead into the tour.", OBJECT_HOTSPOT,
                                 what="a list of hotspots", partial=True)),
    },
    ref="object")

NODE = Record(
    "An eye position and the six faces seen from it.",
    {
        "id": Field(Id("Unique id of the node, used by links and start."), required=True),
        "position": Field(ListOf("Position [x, y] on the plan in metres, or [x, y, z] "
                                 "with z the absolute eye height.", Number("A coordinate in metres."),
                                 min_items=2, max_items=3, what="a list [x, y] or [x, y, z]"),
                          required=True),
        "floor": Field(Id("Id of the floor (under floors:) the node stands on.")),
        "title": Field(Text("A name shown to the viewer, like Living room.")),
        "faces": Field(FACES_SOURCE),
        "depth": Field(DEPTH_SOURCE),
        "naming": Field(Text("Force a file naming of the faces (default: detected), like px or posx.")),
        "layout": Field(Text("Force the layout of a single face image, like cross or equirect.")),
        "convention": Field(Text("The orientation convention the faces follow (default: ours).")),
        "view": Field(VIEW),
        "yaw_offset": Field(Number("World yaw, in degrees, that the faces' own yaw 0 looks along.")),
        "links": Field(ListOf("Nodes reachable from here; links work both ways unless one_way.",
                              LINK, what="a list of node ids", partial=True)),
        "kind": Field(Word("cube (default): six faces seen from the eye; object: a grid of "
                           "frames of an object turned in front of you (under object:).",
                           ("cube", "object"))),
        "object": Field(OBJECT),
    },
    ref="node", label="id", needs={"object": ["kind"]})

FLOOR = Record(
    "A storey: its height and an optional plan image with the world extent it covers.",
    {
        "name": Field(Text("A name shown to the viewer, like Ground floor.")),
        "z": Field(Number("Height of the floor in metres.")),
        "plan": Field(FilePath("Plan image (north up), relative to the tour file.")),
        "extent": Field(ListOf("The world rectangle [xmin, ymin, xmax, ymax] in metres that "
                               "the plan image covers.", Number("A coordinate in metres."),
                               min_items=4, max_items=4, what="a list [xmin, ymin, xmax, ymax]")),
    },
    ref="floor", needs={"plan": ["extent"]})

TOUR = Record(
    "A tour: a graph of eye positions, each with six cube-map faces.",
    {
        "name": Field(Text("Name of the tour."), required=True),
        "start": Field(Id("Id of the node the tour starts at (default: the first node).")),
        "eye_height": Field(Number("Eye height in metres above the floor (default 1.6).", above=0)),
        "floors": Field(MapOf("Floors by id.", FLOOR)),
        "opened": Field(ListOf("Parts of the model left out when it was baked (tour bake "
                               "--open): the doors opened, by name.",
                               Text("A part's name in the model."), what="a list of names")),
        "nodes": Field(ListOf("The nodes; ids must be unique.", NODE, min_items=1,
                              what="a list of nodes", partial=True), required=True),
    },
    title="tour file")


def schema() -> dict:
    """The JSON Schema (draft 2020-12) of tour files, with descriptions."""
    defs: dict = {}
    body = TOUR.json(defs)
    return {"$schema": "https://json-schema.org/draft/2020-12/schema", "$id": SCHEMA_ID,
            **body, "$defs": defs}
