"""Every model format the README promises bakes: the walls model written as
VTP, PLY, STL, OBJ, glTF and GLB (VTK's writers, Debian's assimp), the
README's Python bake example on a y-up GLB, and its `tour bake` command on
the IFC house through assimp."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import vtk

import tour
from scene_models import boxes_obj, walls_boxes
from tour import geometry as g
from tour.bake import bake

ROOT = Path(__file__).resolve().parents[1]
IFC = Path("/usr/share/assimp/models/IFC/AC14-FZK-Haus.ifc")
ONE_NODE = "name: t\nnodes:\n  - id: a\n    position: [2.0, 1.2]\n    faces: a/\n"

# assimp-utils and assimp-testmodels are required (.ci/run installs them).
assert shutil.which("assimp"), "these tests need assimp: apt-get install assimp-utils"


def furnished():
    """The walls model with a beam under the ceiling and a chest on the floor
    of the west room, so that no face of its node is a plain colour."""
    return walls_boxes() + [(1.0, 1.3, -0.2, 4.2, 2.3, 2.6), (2.5, 3.2, 0.3, 0.8, 0.0, 0.7)]


def y_up(boxes):
    """Boxes stored in a y-up frame: our (x, y, z) is the file's (x, z, -y)."""
    return [(x0, x1, z0, z1, -y1, -y0) for x0, x1, y0, y1, z0, z1 in boxes]


def write_model(folder: Path, fmt: str, up: str = "z") -> Path:
    """The walls model as a file of format ``fmt``."""
    obj = Path(boxes_obj(furnished() if up == "z" else y_up(furnished()),
                         folder / f"walls-{up}.obj"))
    path = folder / f"walls-{up}.{fmt}"
    if fmt == "obj":
        return obj
    if fmt in ("gltf", "glb"):
        r = subprocess.run(["assimp", "export", str(obj), str(path), f"-f{fmt}2"],
                           capture_output=True, text=True)
        assert r.returncode == 0 and path.exists(), r.stdout + r.stderr
        return path
    reader = vtk.vtkOBJReader()
    reader.SetFileName(str(obj))
    writer = {"vtp": vtk.vtkXMLPolyDataWriter, "ply": vtk.vtkPLYWriter,
              "stl": vtk.vtkSTLWriter}[fmt]()
    triangles = vtk.vtkTriangleFilter()
    triangles.SetInputConnection(reader.GetOutputPort())
    writer.SetInputConnection(triangles.GetOutputPort())
    writer.SetFileName(str(path))
    assert writer.Write() == 1
    return path


def luminance(image) -> np.ndarray:
    return np.asarray(image, float)[..., :3] @ [0.2126, 0.7152, 0.0722]


def correlation(a, b) -> float:
    a, b = luminance(a).ravel(), luminance(b).ravel()
    return float(np.corrcoef(a, b)[0, 1])


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The one-node bake of the walls model as VTP: the faces every format must give."""
    folder = tmp_path_factory.mktemp("formats")
    plan = folder / "t.yaml"
    plan.write_text(ONE_NODE)
    path = bake(write_model(folder, "vtp"), folder / "vtp", tour=plan, size=32, workers=1)
    return folder, plan, tour.load(path).node("a").load_cube()


@pytest.mark.parametrize("fmt", ["ply", "stl", "obj", "gltf", "glb"])
def test_each_format_bakes_the_same_room(reference, fmt):
    folder, plan, want = reference
    path = bake(write_model(folder, fmt), folder / fmt, tour=plan, size=32, workers=1)
    got = tour.load(path).node("a").load_cube()
    for f in g.FACES:
        # Materials differ by format (none, assimp's default): compare the
        # shading's pattern, not its level. A turned or mirrored room scores < 0.5.
        assert got.faces[f].std() > 2, (fmt, f)
        assert correlation(got.faces[f], want.faces[f]) > 0.9, (fmt, f)


def test_the_readmes_bake_example_on_a_y_up_glb(tmp_path):
    glb = write_model(tmp_path, "glb", up="y")
    shutil.copy(glb, tmp_path / "model.glb")
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        # README: bake("model.glb", "out/", grid=1.5, size=1024, up="y"), smaller faces
        path = bake("model.glb", "out/", grid=1.5, size=16, up="y")
    finally:
        os.chdir(cwd)
    assert (tmp_path / path).resolve() == (tmp_path / "out" / "tour.yaml").resolve()
    t = tour.load(tmp_path / "out" / "tour.yaml")
    z_up = tour.load(bake(write_model(tmp_path, "obj"), tmp_path / "z", grid=1.5, size=16,
                          workers=1))
    # The y-up file turned upright places the same nodes as the z-up one.
    assert sorted((n.x, n.y) for n in t.nodes.values()) == \
        sorted((n.x, n.y) for n in z_up.nodes.values())
    compared = 0
    for k in t.nodes:
        got, want = t.node(k).load_cube(), z_up.node(k).load_cube()
        for f in g.FACES:
            # A plain ceiling or floor has no pattern to compare (assimp's
            # default material shades walls and slabs alike, the MTL-less OBJ not).
            if min(want.faces[f].std(), got.faces[f].std()) > 5:
                assert correlation(got.faces[f], want.faces[f]) > 0.9, (k, f)
                compared += 1
    assert compared >= 2 * len(t.nodes)


@pytest.mark.slow
def test_the_readmes_bake_command_on_the_ifc_house(tmp_path):
    assert IFC.exists(), "needs Debian's assimp-testmodels"
    out = tmp_path / "house"
    tour_file = tmp_path / "house.yaml"
    # README: tour bake …/AC14-FZK-Haus.ifc -o assets/house --tour-file tours/house.yaml
    #         --grid 2 --up y --size 1024 --open 'IfcDoor*' --depth-size 128 (here
    #         8-pixel faces, the tests' draft preset, and no depth)
    r = subprocess.run([sys.executable, "-m", "tour", "bake", str(IFC), "-o", str(out),
                        "--tour-file", str(tour_file), "--grid", "2", "--up", "y",
                        "--size", "8", "--open", "IfcDoor*", "--no-depth"],
                       capture_output=True, text=True, timeout=900,
                       env={**os.environ, "PYTHONPATH": str(ROOT)})
    assert r.returncode == 0, r.stderr
    t = tour.load(tour_file)
    assert len(t.floors) == 2 and len(t.nodes) >= 20
    shipped = tour.load(ROOT / "tours" / "house.yaml")
    cubes = {n for n, v in shipped.nodes.items() if v.kind != "object"}  # not the dollhouse
    assert set(t.nodes) == cubes
    assert [n.title for n in t.nodes.values()] == [shipped.nodes[n].title for n in t.nodes]
    cube = t.node(t.start).load_cube()
    assert cube.size == 8 and all(cube.faces[f].std() > 0 for f in g.FACES)
