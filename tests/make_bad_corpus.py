"""Writes the bad-input corpus under tests/bad/ (committed; run again to
regenerate). Each case is a folder with the tour file ``tour.yaml`` (or what
``target`` names, relative to the case folder), the assets it needs, and
``expect``: a phrase the error must contain."""

import shutil
import struct
import zlib
from pathlib import Path

import numpy as np
from PIL import Image

HERE = Path(__file__).parent / "bad"
FACES = ("px", "nx", "py", "ny", "pz", "nz")

GOOD_NODE = """\
  - id: a
    position: [0, 0]
    faces: ../_assets/good/{face}.png
"""


def png_chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def bomb_png(width=100_000, height=100_000) -> bytes:
    """A valid PNG header claiming width×height pixels, with one tiny IDAT."""
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", ihdr)
            + png_chunk(b"IDAT", zlib.compress(b"\x00" * 64)) + png_chunk(b"IEND", b""))


def face_png(path: Path, w: int, h: int, value: int = 120):
    path.parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(np.full((h, w, 3), value, np.uint8)).save(path)


def case(name: str, expect: str, text: str | bytes | None = None, target: str | None = None):
    folder = HERE / name
    folder.mkdir(parents=True)
    (folder / "expect").write_text(expect + "\n")
    if text is not None:
        mode = "wb" if isinstance(text, bytes) else "w"
        with open(folder / "tour.yaml", mode) as f:
            f.write(text)
    if target is not None:
        (folder / "target").write_text(target + "\n")
    return folder


def node_tour(nodes: str, head: str = "name: bad\n") -> str:
    return head + "nodes:\n" + nodes


def main():
    if HERE.exists():
        shutil.rmtree(HERE)
    for f in FACES:
        face_png(HERE / "_assets" / "good" / f"{f}.png", 8, 8)

    # --- the file itself ------------------------------------------------------
    case("missing_tour_file", "no such file", target="nowhere.yaml")
    case("directory_as_tour", "is a folder", target=".")
    case("empty_file", "empty", "")
    case("non_utf8", "not UTF-8", "name: caf\xe9\nnodes: []\n".encode("latin-1"))
    case("binary_file", "NUL", b"\x00\x00\x00\x01name: bad\x00\x02")
    case("broken_yaml", "not valid YAML", node_tour(GOOD_NODE + "    links: [b, c\n"))
    case("tabs", "tab", "name: bad\nnodes:\n\t- id: a\n")
    case("python_tag", "tag", "name: !!python/object/apply:os.system ['echo owned > owned']\n"
         "nodes:\n" + GOOD_NODE)
    case("custom_tag", "tag", node_tour(GOOD_NODE, "name: !secret bad\n"))
    case("billion_laughs", "alias", "a: &a [x, x, x, x, x, x, x, x, x, x]\n"
         + "".join(f"{chr(98 + i)}: &{chr(98 + i)} [" + ", ".join([f"*{chr(97 + i)}"] * 10) + "]\n"
                   for i in range(8)) + "name: bad\nnodes:\n" + GOOD_NODE)
    case("recursive_alias", "alias", node_tour(GOOD_NODE, "name: &n [*n]\n").replace(
        "name: &n [*n]", "name: bad\nloop: &n [1, *n]"))
    case("multiple_documents", "second YAML document", node_tour(GOOD_NODE) + "---\nname: two\n")
    case("duplicate_key", "appears twice", node_tour(GOOD_NODE.replace(
        "    faces:", "    position: [1, 1]\n    faces:")))
    case("top_not_mapping", "must be a mapping", "- name: bad\n- nodes: []\n")
    # --- keys and types ----------------------------------------------------------
    case("unknown_key", "did you mean 'title'", node_tour(GOOD_NODE + "    titel: Hall\n"))
    case("unknown_top_key", "did you mean 'nodes'", "name: bad\nnode:\n" + GOOD_NODE)
    case("missing_name", "'name' is missing", "nodes:\n" + GOOD_NODE)
    case("missing_nodes", "'nodes' is missing", "name: bad\n")
    case("empty_nodes", "nodes is empty", "name: bad\nnodes: []\n")
    case("nodes_not_list", "nodes must be a list", "name: bad\nnodes: {a: 1}\n")
    case("wrong_type_position", "position must be a list",
         node_tour(GOOD_NODE.replace("[0, 0]", "here")))
    case("quoted_number", "drop any quotes", node_tour(GOOD_NODE.replace("[0, 0]", "['1.5', 0]")))
    case("position_too_short", "position has 1 items", node_tour(GOOD_NODE.replace("[0, 0]", "[3]")))
    case("wrong_type_links", "links must be a list", node_tour(GOOD_NODE + "    links: 7\n"))
    case("id_is_list", "id must be an id", node_tour(GOOD_NODE.replace("id: a", "id: [a, b]")))
    case("nan_coordinate", "not a finite number", node_tour(GOOD_NODE.replace("[0, 0]", "[.nan, 0]")))
    case("inf_coordinate", "not a finite number", node_tour(GOOD_NODE.replace("[0, 0]", "[0, -.inf]")))
    case("huge_float", "not a finite number", node_tour(GOOD_NODE.replace("[0, 0]", "[1.0e+400, 0]")))
    case("number_as_text", "decimal point", node_tour(GOOD_NODE.replace("[0, 0]", "[1e3, 0]")))
    case("huge_integer", "not a finite number",
         node_tour(GOOD_NODE.replace("[0, 0]", "[" + "9" * 400 + ", 0]")))
    case("fov_out_of_range", "out of range", node_tour(GOOD_NODE + "    view: {fov: 200}\n"))
    case("five_faces", "faces has 5 items", node_tour(GOOD_NODE.replace(
        "../_assets/good/{face}.png", "[" + ", ".join(f"../_assets/good/{f}.png" for f in FACES[:5]) + "]")))
    case("plan_without_extent", "'plan' needs 'extent'",
         "name: bad\nfloors:\n  g:\n    plan: plan.png\nnodes:\n" + GOOD_NODE)
    # --- meaning -----------------------------------------------------------------
    second = GOOD_NODE.replace("id: a", "id: b")
    case("duplicate_ids", "used twice", node_tour(GOOD_NODE + GOOD_NODE))
    case("link_unknown", "links to zz, which is not a node",
         node_tour(GOOD_NODE + "    links: [zz]\n"))
    case("self_link", "links to itself", node_tour(GOOD_NODE + "    links: [a]\n"))
    case("duplicate_link", "twice", node_tour(GOOD_NODE + "    links: [b, {to: b}]\n" + second))
    case("unknown_start", "start zz is not a node", node_tour(GOOD_NODE, "name: bad\nstart: zz\n"))
    case("unknown_floor", "floor up is not declared", node_tour(GOOD_NODE + "    floor: up\n"))
    case("bad_extent", "extent",
         "name: bad\nfloors:\n  g:\n    extent: [5, 0, 1, 4]\nnodes:\n" + GOOD_NODE)
    # --- assets --------------------------------------------------------------------
    case("missing_images", "no such", node_tour(GOOD_NODE.replace("../_assets/good/", "nothere/")))
    case("missing_plan_image", "no such image",
         "name: bad\nfloors:\n  g:\n    plan: plans/none.png\n"
         "    extent: [-1, -1, 1, 1]\nnodes:\n" + GOOD_NODE)
    def faces_case(name, expect, change):
        d = case(name, expect, node_tour(GOOD_NODE.replace("../_assets/good/{face}.png",
                                                           "faces/{face}.png")))
        (d / "faces").mkdir()
        for f in FACES:
            shutil.copy(HERE / "_assets" / "good" / f"{f}.png", d / "faces" / f"{f}.png")
        change(d / "faces")

    faces_case("corrupt_image", "not a readable image", lambda p: (p / "pz.png").write_bytes(
        bytes(np.random.default_rng(1).integers(0, 256, 300, np.uint8))))
    def truncated(p):
        noise = np.random.default_rng(2).integers(0, 256, (8, 8, 3), np.uint8)
        Image.fromarray(noise).save(p / "nx.png")
        data = (p / "nx.png").read_bytes()
        (p / "nx.png").write_bytes(data[: len(data) // 2])
    faces_case("truncated_png", "not a readable image", truncated)
    faces_case("decompression_bomb", "decompression bomb", lambda p: (p / "py.png").write_bytes(bomb_png()))
    faces_case("text_as_png", "not a readable image",
               lambda p: (p / "ny.png").write_text("this is not a picture\n"))

    def dir_face(p):
        (p / "px.png").unlink()
        (p / "px.png").mkdir()
        (p / "px.png" / ".keep").write_text("")
    faces_case("directory_as_image", "is a folder", dir_face)
    faces_case("non_square_face", "not square", lambda p: face_png(p / "pz.png", 8, 6))
    faces_case("mismatched_faces", "differ in size", lambda p: face_png(p / "nz.png", 16, 16))


if __name__ == "__main__":
    main()
