"""A test room for the quality presets: a window in the south wall, a table
by the north wall and coloured materials (OBJ + MTL), with the points whose
brightness the tests compare (open floor, a corner, under the table) and the
view out of the window."""

from __future__ import annotations

from pathlib import Path

#: (name, (xmin, xmax, ymin, ymax, zmin, zmax), material)
ROOM = [
    ("floor", (-0.2, 6.2, -0.2, 5.2, -0.2, 0.0), "oak"),
    ("ceiling", (-0.2, 6.2, -0.2, 5.2, 3.0, 3.2), "plaster"),
    ("wall_w", (-0.2, 0.0, -0.2, 5.2, 0.0, 3.0), "plaster"),
    ("wall_e", (6.0, 6.2, -0.2, 5.2, 0.0, 3.0), "plaster"),
    ("wall_n", (-0.2, 6.2, 5.0, 5.2, 0.0, 3.0), "plaster"),
    # the south wall around a window 2 m wide, sill at 0.9 m, head at 2.4 m
    ("wall_s_w", (-0.2, 2.0, -0.2, 0.0, 0.0, 3.0), "plaster"),
    ("wall_s_e", (4.0, 6.2, -0.2, 0.0, 0.0, 3.0), "plaster"),
    ("wall_s_sill", (2.0, 4.0, -0.2, 0.0, 0.0, 0.9), "plaster"),
    ("wall_s_head", (2.0, 4.0, -0.2, 0.0, 2.4, 3.0), "plaster"),
    ("table_top", (3.6, 5.4, 3.6, 4.6, 0.72, 0.78), "walnut"),
    ("table_leg1", (3.65, 3.75, 3.65, 3.75, 0.0, 0.72), "walnut"),
    ("table_leg2", (5.25, 5.35, 3.65, 3.75, 0.0, 0.72), "walnut"),
    ("table_leg3", (3.65, 3.75, 4.45, 4.55, 0.0, 0.72), "walnut"),
    ("table_leg4", (5.25, 5.35, 4.45, 4.55, 0.0, 0.72), "walnut"),
]
MATERIALS = {"oak": (0.62, 0.48, 0.33), "plaster": (0.85, 0.84, 0.8),
             "walnut": (0.36, 0.24, 0.16)}

#: the eye of the test node, the middle of the room
EYE = (3.0, 2.2, 1.6)
#: floor points (x, y): open floor in the middle, in the sun that comes through
#: the window (vtk_environment.SUN), the north-west corner, under the table
OPEN_FLOOR = (2.6, 3.0)
SUNLIT_FLOOR = (3.4, 1.4)
CORNER = (0.08, 4.92)
UNDER_TABLE = (4.5, 4.1)
#: the window's middle, seen from EYE
WINDOW = (3.0, 0.0, 1.65)


def quality_room(folder) -> str:
    """Write room.obj and room.mtl into ``folder``; returns the OBJ's path."""
    folder = Path(folder)
    corners = [(0, 2, 4), (1, 2, 4), (1, 3, 4), (0, 3, 4), (0, 2, 5), (1, 2, 5), (1, 3, 5),
               (0, 3, 5)]
    quads = [(1, 4, 3, 2), (5, 6, 7, 8), (1, 2, 6, 5), (2, 3, 7, 6), (3, 4, 8, 7), (4, 1, 5, 8)]
    lines, base = ["mtllib room.mtl"], 1
    for name, b, material in ROOM:
        lines += [f"o {name}", f"usemtl {material}"]
        lines += ["v %g %g %g" % (b[c[0]], b[c[1]], b[c[2]]) for c in corners]
        lines += ["f " + " ".join(str(base + i - 1) for i in q) for q in quads]
        base += 8
    (folder / "room.obj").write_text("\n".join(lines) + "\n")
    (folder / "room.mtl").write_text("".join(
        f"newmtl {m}\nKd {r} {g} {b}\nKa 0 0 0\nKs 0 0 0\nillum 1\n\n"
        for m, (r, g, b) in MATERIALS.items()))
    return str(folder / "room.obj")
