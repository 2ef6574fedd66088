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
#: the floor within 0.3 m of the west and north walls: (centre (x, y), half side)
CORNER_BAND = ((0.15, 4.85), 0.15)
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


#: the sun of the POV-Ray room: the direction toward it (vtk_environment.SUN)
#: and the sky's colours at the zenith and the horizon, and the ground's
POV_SUN = (-0.35, -0.55, 0.76)
POV_SKY = ((0.20, 0.36, 0.78), (0.78, 0.86, 0.96), (0.30, 0.28, 0.24))
#: how much brighter than that the sky shines (an 8-bit picture of a room lit
#: by one window is nearly black otherwise: POV-Ray has no exposure)
SKY_GAIN = 6.0


def quality_room_pov(folder) -> str:
    """The same room as a POV-Ray scene (room.pov): the boxes and colours of
    ROOM, a parallel sun from POV_SUN and a sky sphere, no ambient light, so
    that only radiosity (the good preset) lights what the sun does not reach."""
    folder = Path(folder)

    def pov(x, y, z):  # our (x, y, z) is POV-Ray's <x, z, y>
        return f"<{x!r}, {z!r}, {y!r}>"

    def rgb(c, gain=1.0):
        return "rgb <%.3f, %.3f, %.3f>" % tuple(gain * v for v in c)

    zenith, horizon, ground = POV_SKY
    sun = pov(*(100.0 * v for v in POV_SUN))
    lines = [f"light_source {{ {sun} color {rgb((1.0, 0.95, 0.86), 8)} parallel point_at <0, 0, 0> }}",
             "sky_sphere { pigment { gradient y color_map { "
             f"[0.0 color {rgb(ground, SKY_GAIN)}] [0.5 color {rgb(ground, SKY_GAIN)}] "
             f"[0.5 color {rgb(horizon, SKY_GAIN)}] [1.0 color {rgb(zenith, SKY_GAIN)}] }} "
             "translate -0.5 scale 2 } }"]
    for name, (x0, x1, y0, y1, z0, z1), material in ROOM:
        lines.append(f"box {{ {pov(x0, y0, z0)}, {pov(x1, y1, z1)} "
                     f"pigment {{ {rgb(MATERIALS[material])} }} finish {{ ambient 0 diffuse 0.9 }} }}"
                     f"  // {name}")
    (folder / "room.pov").write_text("\n".join(lines) + "\n")
    return str(folder / "room.pov")
