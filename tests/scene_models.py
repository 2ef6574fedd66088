"""Small 3D test scenes written as real model files (VTP, OBJ), and the
measurements tests make on renderings of them.

The marker scene: small coloured spheres at known world directions from
EYE. The fidelity room: a closed room with smooth-shaded, colour-graded
objects. The walls model: two rooms side by side, a wall between them with
one door.
"""

from __future__ import annotations

import numpy as np
import vtk
from vtkmodules.util.numpy_support import numpy_to_vtk

from tour import geometry as g

EYE = np.array([1.0, 2.0, 1.5])
MARKER_DISTANCE = 4.0
MARKER_RADIUS = 0.1
#: direction from EYE -> colour; the axes, then one off-axis marker on every
#: face, near an edge or a corner and off both diagonals, so any turn or
#: mirror of any face moves it (px, py, pz, nx, ny, nz in that order).
MARKERS = [
    ((1, 0, 0), (255, 0, 0)), ((-1, 0, 0), (0, 255, 0)), ((0, 1, 0), (0, 0, 255)),
    ((0, -1, 0), (255, 255, 0)), ((0, 0, 1), (255, 0, 255)), ((0, 0, -1), (0, 255, 255)),
    ((1, 0.75, 0.4), (255, 128, 0)), ((-0.6, 1, -0.8), (128, 0, 255)),
    ((0.3, -0.78, 1), (0, 128, 255)), ((-1, -0.8, 0.1), (255, 0, 128)),
    ((0.55, -1, -0.25), (128, 255, 0)), ((0.7, -0.35, -1), (0, 255, 128)),
]


def unit(d):
    d = np.asarray(d, float)
    return d / np.linalg.norm(d)


def marker_centres():
    return [EYE + MARKER_DISTANCE * unit(d) for d, _ in MARKERS]


def _coloured(source, rgb) -> vtk.vtkPolyData:
    source.Update()
    data = source.GetOutput()
    n = data.GetNumberOfPoints()
    colours = numpy_to_vtk(np.tile(np.array(rgb, np.uint8), (n, 1)), deep=1)
    colours.SetName("colours")
    data.GetPointData().SetScalars(colours)
    return data


def write_vtp(data, path) -> str:
    w = vtk.vtkXMLPolyDataWriter()
    w.SetFileName(str(path))
    w.SetInputData(data)
    w.Write()
    return str(path)


def marker_scene(path, up: str = "z") -> str:
    """The marker spheres as a VTP file; with up="y" the file is written in a
    y-up frame (our (x, y, z) stored as (x, z, -y))."""
    append = vtk.vtkAppendPolyData()
    for centre, (_, rgb) in zip(marker_centres(), MARKERS):
        s = vtk.vtkSphereSource()
        c = centre if up == "z" else np.array([centre[0], centre[2], -centre[1]])
        s.SetCenter(*c)
        s.SetRadius(MARKER_RADIUS)
        s.SetThetaResolution(32)
        s.SetPhiResolution(32)
        append.AddInputData(_coloured(s, rgb))
    append.Update()
    return write_vtp(append.GetOutput(), path)


def expected_markers(n: int) -> list[tuple[str, float, float]]:
    """(face, column, row) where each marker's centre should appear."""
    out = []
    for d, _ in MARKERS:
        index, a, b = g.face_of(unit(d))
        col, row = g.face_pixel(a, b, n)
        out.append((g.FACES[int(index)], float(col), float(row)))
    return out


def found_markers(faces: dict, n: int) -> list[tuple[str, float, float] | None]:
    """(face, column, row) of the centroid of each marker's colour, found by
    chromaticity (shading changes brightness, not hue); None if absent."""
    out = []
    for _, rgb in MARKERS:
        want = np.array(rgb, float) / max(sum(rgb), 1)
        best = None
        for face, image in faces.items():
            a = np.asarray(image, float)[..., :3]
            s = a.sum(-1, keepdims=True)
            chroma = a / np.maximum(s, 1e-9)
            saturated = (a.max(-1) - a.min(-1)) > 0.25 * a.max(-1).clip(1e-9) + 1e-9
            near = (np.abs(chroma - want).sum(-1) < 0.12) & saturated & (s[..., 0] > 0)
            count = int(near.sum())
            if count and (best is None or count > best[0]):
                rows, cols = np.nonzero(near)
                best = (count, face, float(cols.mean()), float(rows.mean()))
        out.append(None if best is None else best[1:])
    return out


def marker_errors(faces: dict, n: int) -> list[tuple[str, float]]:
    """Per marker: (face seen, error in pixels); face '-' when it is missing or
    on the wrong face (error inf)."""
    out = []
    for want, got in zip(expected_markers(n), found_markers(faces, n)):
        if got is None or got[0] != want[0]:
            out.append((got[0] if got else "-", float("inf")))
        else:
            out.append((got[0], float(np.hypot(got[1] - want[1], got[2] - want[2]))))
    return out


def _smooth(source) -> vtk.vtkPolyData:
    source.Update()
    normals = vtk.vtkPolyDataNormals()
    normals.SetInputData(source.GetOutput())
    normals.SetFeatureAngle(60)
    normals.Update()
    return normals.GetOutput()


def _graded(data, base) -> vtk.vtkPolyData:
    """Colour the points by a smooth gradient over height and x, around ``base``."""
    pts = np.array([data.GetPoint(i) for i in range(data.GetNumberOfPoints())])
    z = (pts[:, 2] - pts[:, 2].min()) / max(np.ptp(pts[:, 2]), 1e-9)
    x = (pts[:, 0] - pts[:, 0].min()) / max(np.ptp(pts[:, 0]), 1e-9)
    rgb = np.array(base, float)[None] * (0.6 + 0.4 * z[:, None]) + 40 * x[:, None]
    colours = numpy_to_vtk(np.clip(rgb, 0, 255).astype(np.uint8), deep=1)
    colours.SetName("colours")
    data.GetPointData().SetScalars(colours)
    return data


def _patterned(source) -> vtk.vtkPolyData:
    """Smooth colour waves (period 0.6 m) over a finely tessellated surface."""
    source.Update()
    data = source.GetOutput()
    p = np.array([data.GetPoint(i) for i in range(data.GetNumberOfPoints())])
    w = 2 * np.pi / 0.6
    rgb = np.stack([150 + 60 * np.sin(w * p[:, 0]) * np.cos(w * p[:, 2]),
                    130 + 50 * np.sin(w * p[:, 1] + 1.0),
                    110 + 60 * np.cos(w * (p[:, 0] + p[:, 1] + p[:, 2]))], axis=1)
    colours = numpy_to_vtk(np.clip(rgb, 0, 255).astype(np.uint8), deep=1)
    colours.SetName("colours")
    data.GetPointData().SetScalars(colours)
    return data


def fidelity_room(path) -> str:
    """A 6 x 5 x 3 m room around EYE with smooth objects, as VTP."""
    append = vtk.vtkAppendPolyData()
    x0, x1, y0, y1, z0, z1 = -2, 4, -1, 4, 0, 3
    walls = [((x0, y0, z0), (x1, y0, z0), (x0, y1, z0)), ((x0, y0, z1), (x1, y0, z1), (x0, y1, z1)),
             ((x0, y0, z0), (x1, y0, z0), (x0, y0, z1)), ((x0, y1, z0), (x1, y1, z0), (x0, y1, z1)),
             ((x0, y0, z0), (x0, y1, z0), (x0, y0, z1)), ((x1, y0, z0), (x1, y1, z0), (x1, y0, z1))]
    for origin, p1, p2 in walls:
        plane = vtk.vtkPlaneSource()
        plane.SetOrigin(*origin)
        plane.SetPoint1(*p1)
        plane.SetPoint2(*p2)
        size1, size2 = np.linalg.norm(np.subtract(p1, origin)), np.linalg.norm(np.subtract(p2, origin))
        plane.SetResolution(int(size1 / 0.04), int(size2 / 0.04))
        append.AddInputData(_patterned(plane))
    objects = [((3.0, 3.0, 1.0), 0.7, (200, 60, 50)), ((-1.0, 3.2, 0.6), 0.6, (60, 160, 80)),
               ((3.2, 0.0, 2.2), 0.5, (70, 90, 200)), ((-1.2, -0.2, 2.0), 0.55, (210, 180, 40)),
               ((1.0, 2.0, 0.4), 0.35, (180, 80, 190)), ((1.5, 3.3, 2.6), 0.4, (60, 180, 190))]
    for centre, radius, rgb in objects:
        s = vtk.vtkSphereSource()
        s.SetCenter(*centre)
        s.SetRadius(radius)
        s.SetThetaResolution(64)
        s.SetPhiResolution(48)
        append.AddInputData(_graded(_smooth(s), rgb))
    c = vtk.vtkCylinderSource()
    c.SetResolution(64)
    c.SetRadius(0.3)
    c.SetHeight(3.0)
    t = vtk.vtkTransform()  # a column standing on the floor (sources are along y)
    t.Translate(3.2, 3.5, 1.5)
    t.RotateX(90)
    tf = vtk.vtkTransformFilter()
    tf.SetInputConnection(c.GetOutputPort())
    tf.SetTransform(t)
    append.AddInputData(_graded(_smooth(tf), (150, 150, 160)))
    append.Update()
    return write_vtp(append.GetOutput(), path)


def walls_boxes(levels: int = 1) -> list[tuple]:
    """The walls model's boxes (xmin, xmax, ymin, ymax, zmin, zmax); storeys
    are stacked 2.8 m apart."""
    one = [
        (-0.2, 8.2, -0.2, 4.2, -0.2, 0.0),    # floor slab
        (-0.2, 8.2, -0.2, 4.2, 2.6, 2.8),     # ceiling slab
        (-0.2, 0.0, -0.2, 4.2, 0.0, 2.6),     # west wall
        (8.0, 8.2, -0.2, 4.2, 0.0, 2.6),      # east wall
        (-0.2, 8.2, -0.2, 0.0, 0.0, 2.6),     # south wall
        (-0.2, 8.2, 4.0, 4.2, 0.0, 2.6),      # north wall
        (3.9, 4.1, 0.0, 1.5, 0.0, 2.6),       # inner wall, south of the door
        (3.9, 4.1, 2.5, 4.0, 0.0, 2.6),       # inner wall, north of the door
        (3.9, 4.1, 1.5, 2.5, 2.1, 2.6),       # lintel over the door
    ]
    return [(b[0], b[1], b[2], b[3], b[4] + 2.8 * k, b[5] + 2.8 * k)
            for k in range(levels) for b in one]


def walls_model(path, levels: int = 1) -> str:
    """Two rooms (x 0..4 and 4..8, y 0..4, z 0..2.6) with floor and ceiling,
    outer walls and one inner wall at x = 4 with a door (y 1.5..2.5, 2.1 m
    high), written as OBJ; ``levels`` storeys. Slabs are boxes 0.2 m thick,
    faces wound outward."""
    return boxes_obj(walls_boxes(levels), path)


def boxes_obj(boxes, path) -> str:
    """Boxes (xmin, xmax, ymin, ymax, zmin, zmax) as an OBJ, faces wound outward."""
    lines, base = [], 1
    corners = [(0, 2, 4), (1, 2, 4), (1, 3, 4), (0, 3, 4), (0, 2, 5), (1, 2, 5), (1, 3, 5), (0, 3, 5)]
    quads = [(1, 4, 3, 2), (5, 6, 7, 8), (1, 2, 6, 5), (2, 3, 7, 6), (3, 4, 8, 7), (4, 1, 5, 8)]
    for b in boxes:
        for c in corners:
            lines.append("v %g %g %g" % (b[c[0]], b[c[1]], b[c[2]]))
        for q in quads:
            lines.append("f " + " ".join(str(base + i - 1) for i in q))
        base += 8
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return str(path)


HALL_DOOR = (1.3, 2.3)  # x range of the door from the hall into the closet


def hall_boxes() -> list[tuple]:
    """A long hall (x 0..10, y 0..3) and a closet north of its west end
    (x 0..3, y 3.2..5) through a door; rooms 2.6 m high, slabs 0.2 m."""
    d0, d1 = HALL_DOOR
    return [
        (-0.2, 10.2, -0.2, 3.2, -0.2, 0.0), (-0.2, 10.2, -0.2, 3.2, 2.6, 2.8),  # hall slabs
        (-0.2, 3.2, 3.2, 5.2, -0.2, 0.0), (-0.2, 3.2, 3.2, 5.2, 2.6, 2.8),     # closet slabs
        (-0.2, 10.2, -0.2, 0.0, 0.0, 2.6),    # south wall
        (-0.2, 0.0, -0.2, 5.2, 0.0, 2.6),     # west wall
        (10.0, 10.2, -0.2, 3.2, 0.0, 2.6),    # east wall
        (3.0, 10.2, 3.0, 3.2, 0.0, 2.6),      # hall north wall east of the closet
        (3.0, 3.2, 3.2, 5.2, 0.0, 2.6),       # closet east wall
        (-0.2, 3.2, 5.0, 5.2, 0.0, 2.6),      # closet north wall
        (0.0, d0, 3.0, 3.2, 0.0, 2.6), (d1, 3.0, 3.0, 3.2, 0.0, 2.6),  # wall with the door
        (d0, d1, 3.0, 3.2, 2.1, 2.6),         # lintel
    ]


def psnr(a, b) -> float:
    a = np.asarray(a, float)
    b = np.asarray(b, float)
    mse = np.mean((a - b) ** 2)
    return float("inf") if mse == 0 else float(10 * np.log10(255.0 ** 2 / mse))


#: views for fidelity: a face centre, across an edge, into a corner, and an
#: arbitrary rolled one (yaw, pitch, roll).
FIDELITY_VIEWS = [(0.0, 0.0, 0.0), (45.0, 0.0, 0.0), (45.0, 35.26, 0.0), (123.0, -20.0, 10.0),
                  (-135.0, 60.0, 0.0)]


def assert_faces_match_direct_views(renderer, face_size: int, view_size: int, bound: float,
                                    to_8bit=lambda image: image) -> None:
    """The fidelity claim: each FIDELITY_VIEWS view rendered directly (fov 60)
    equals the same view reprojected from the renderer's six baked faces."""
    from tour import CubeMap
    from tour import geometry as g

    cube = CubeMap({f: renderer.face(EYE, f, face_size) for f in g.FACES})
    size = (view_size, view_size)
    for yaw, pitch, roll in FIDELITY_VIEWS:
        forward, _, up = g.view_basis(yaw, pitch, roll)
        direct = to_8bit(renderer.view(EYE, forward, up, 60.0, size))
        baked = to_8bit(cube.view(yaw=yaw, pitch=pitch, roll=roll, fov=60, size=size,
                                  interpolation="bicubic"))
        assert psnr(direct, baked) >= bound, (yaw, pitch, roll, psnr(direct, baked))


# --- POV-Ray and Radiance versions of the scenes -----------------------------
# POV-Ray is y-up and left-handed: our (x, y, z) is written as <x, z, y>.


def _pv(p) -> str:
    return "<%r, %r, %r>" % (float(p[0]), float(p[2]), float(p[1]))


def marker_pov(path) -> str:
    """The marker spheres as a POV-Ray scene, self-lit, plus a decoy camera
    (ours must override it)."""
    lines = ["// marker spheres at known directions from EYE (tests/scene_models.py)",
             "camera { location <0, 0, 0> look_at <0, 0, 1> }",
             "background { rgb <0.5, 0.5, 0.5> }"]
    for centre, (_, rgb) in zip(marker_centres(), MARKERS):
        c = np.array(rgb) / 255
        lines.append("sphere { %s, %r pigment { rgb <%r, %r, %r> } finish { ambient 1 diffuse 0 } }"
                     % (_pv(centre), MARKER_RADIUS, *map(float, c)))
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return str(path)


FIDELITY_SPHERES = [((3.0, 3.0, 1.0), 0.7, (0.8, 0.25, 0.2)), ((-1.0, 3.2, 0.6), 0.6, (0.25, 0.65, 0.3)),
                    ((3.2, 0.0, 2.2), 0.5, (0.3, 0.35, 0.8)), ((-1.2, -0.2, 2.0), 0.55, (0.85, 0.7, 0.15)),
                    ((1.0, 2.0, 0.4), 0.35, (0.7, 0.3, 0.75)), ((1.5, 3.3, 2.6), 0.4, (0.25, 0.7, 0.75))]


def fidelity_pov(path) -> str:
    """The fidelity room for POV-Ray: a box room with smooth wave pigments,
    smooth spheres, one point light."""
    lines = ["camera { location <0, 1, 0> look_at <1, 1, 1> }",
             "global_settings { ambient_light rgb <1, 1, 1> }",
             "light_source { %s color rgb <1, 1, 1> }" % _pv((1.5, 1.0, 2.6)),
             "box { %s, %s hollow" % (_pv((-2, -1, 0)), _pv((4, 4, 3))),
             "  pigment { gradient <1, 0.6, 0.3> color_map { [0 rgb <0.8, 0.6, 0.4>]"
             " [0.5 rgb <0.4, 0.55, 0.7>] [1 rgb <0.8, 0.6, 0.4>] } scale 1.3 }",
             "  finish { ambient 0.3 diffuse 0.7 } }"]
    for centre, radius, rgb in FIDELITY_SPHERES:
        lines.append("sphere { %s, %r pigment { rgb <%r, %r, %r> } finish { ambient 0.25 diffuse 0.75 } }"
                     % (_pv(centre), radius, *rgb))
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return str(path)


def marker_rad(path) -> str:
    """The marker spheres as a Radiance scene (already z-up): glowing spheres."""
    lines = []
    for k, (centre, (_, rgb)) in enumerate(zip(marker_centres(), MARKERS)):
        c = np.array(rgb) / 255
        lines += [f"void glow m{k}", "0", "0", "4 %r %r %r 0" % tuple(map(float, c)),
                  f"m{k} sphere s{k}", "0", "0", "4 %r %r %r %r" % (*map(float, centre), MARKER_RADIUS)]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return str(path)


def fidelity_rad(path) -> str:
    """The fidelity room for Radiance: plastic walls with a smooth colour
    pattern (a brightfunc-free colorfunc), coloured spheres, a light."""
    lines = ["void colorfunc waves", "4 wr wg wb .", "0", "0",
             "waves plastic wall", "0", "0", "5 .7 .7 .7 0 0",
             "void light lamp", "0", "0", "3 1500 1500 1500",
             "lamp sphere bulb", "0", "0", "4 1.5 1.0 2.6 0.1"]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    # the room as six inward-facing polygons
    x0, x1, y0, y1, z0, z1 = -2, 4, -1, 4, 0, 3
    quads = [[(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0)],
             [(x0, y0, z1), (x0, y1, z1), (x1, y1, z1), (x1, y0, z1)],
             [(x0, y0, z0), (x0, y0, z1), (x1, y0, z1), (x1, y0, z0)],
             [(x0, y1, z0), (x1, y1, z0), (x1, y1, z1), (x0, y1, z1)],
             [(x0, y0, z0), (x0, y1, z0), (x0, y1, z1), (x0, y0, z1)],
             [(x1, y0, z0), (x1, y0, z1), (x1, y1, z1), (x1, y1, z0)]]
    out = []
    for k, q in enumerate(quads):
        out += [f"wall polygon w{k}", "0", "0", "12 " + " ".join("%r %r %r" % p for p in q)]
    for k, (centre, radius, rgb) in enumerate(FIDELITY_SPHERES):
        out += [f"void plastic p{k}", "0", "0", "5 %r %r %r 0 0" % rgb,
                f"p{k} sphere b{k}", "0", "0", "4 %r %r %r %r" % (*centre, radius)]
    # the colour waves: defined inline with a .cal file beside the scene
    cal = str(path) + ".cal"
    with open(cal, "w") as f:
        f.write("wr = .55 + .25*sin(2*PI*Px/1.3);\n"
                "wg = .5 + .2*sin(2*PI*(Py+Pz)/1.1);\n"
                "wb = .45 + .25*cos(2*PI*(Px+Py)/1.5);\n")
    text = "\n".join(lines).replace("4 wr wg wb .", "4 wr wg wb " + cal) + "\n" + "\n".join(out) + "\n"
    with open(path, "w") as f:
        f.write(text)
    return str(path)


#: the flush-roof model: a sloping slab (two triangles) with three battens
#: (each two triangles of their own) flush with its underside, as the
#: FZK-Haus rafters lie in its roof; colours of the slab and the battens.
ROOF_RGB = (0.8, 0.3, 0.1)
BATTEN_RGB = (0.1, 0.3, 0.9)
BATTENS = (-1.6, 0.1, 1.7)  # batten centres along x (m), each 0.3 m wide


def flush_roof(path) -> str:
    """An OBJ+MTL (one importer actor per material) of the slab under
    z = 2.5 + 0.5 y over x, y in [-4, 4], and battens along y flush with it."""
    path = str(path)
    mtl = path[:-4] + ".mtl"
    with open(mtl, "w") as f:
        for name, rgb in (("roof", ROOF_RGB), ("batten", BATTEN_RGB)):
            f.write(f"newmtl {name}\nKd {rgb[0]} {rgb[1]} {rgb[2]}\nKa 0 0 0\nKs 0 0 0\n")
    z = lambda y: 2.5 + 0.5 * y  # noqa: E731
    quads = [("roof", (-4, 4, -4, 4))] + [("batten", (c - 0.15, c + 0.15, -3.7, 3.9))
                                         for c in BATTENS]
    lines = [f"mtllib {mtl.rsplit('/', 1)[-1]}"]
    v = 0
    for name, (x0, x1, y0, y1) in quads:
        lines.append(f"usemtl {name}")
        for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
            lines.append(f"v {x} {y} {z(y)}")
        # wound to face down, toward the eye below
        lines += [f"f {v + 1} {v + 3} {v + 2}", f"f {v + 1} {v + 4} {v + 3}"]
        v += 4
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path
