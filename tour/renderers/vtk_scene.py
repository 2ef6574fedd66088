"""A 3D model as VTK actors in our world frame (z up, metres), and the same
model as one triangle mesh for placing nodes and cutting plans.

Importers keep the file's materials and textures: glTF/GLB, OBJ+MTL, 3DS,
VRML; readers bring plain geometry: PLY, STL, VTP, legacy VTK. Formats only
the Open Asset Import Library reads (IFC, DAE, FBX, ...) go through
``assimp export`` to OBJ+MTL first.
"""

from __future__ import annotations

import shutil
import subprocess
import tempfile
from contextlib import contextmanager
from pathlib import Path

import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (registers the OpenGL back-end)
from vtkmodules.vtkCommonCore import vtkLogger, vtkOutputWindow, vtkPoints, vtkStringOutputWindow
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkCommonMath import vtkMatrix4x4
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersCore import vtkAppendPolyData, vtkCleanPolyData, vtkTriangleFilter
from vtkmodules.vtkFiltersGeneral import vtkTransformFilter
from vtkmodules.vtkIOGeometry import vtkSTLReader
from vtkmodules.vtkIOImport import (vtk3DSImporter, vtkGLTFImporter, vtkOBJImporter,
                                    vtkVRMLImporter)
from vtkmodules.vtkIOLegacy import vtkPolyDataReader
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer

from ..errors import TourError
from ..render_window import render_window

IMPORTERS = {".gltf": vtkGLTFImporter, ".glb": vtkGLTFImporter, ".obj": vtkOBJImporter,
             ".3ds": vtk3DSImporter, ".wrl": vtkVRMLImporter, ".vrml": vtkVRMLImporter}
READERS = {".ply": vtkPLYReader, ".stl": vtkSTLReader, ".vtp": vtkXMLPolyDataReader,
           ".vtk": vtkPolyDataReader}
#: formats handed to ``assimp export`` (Debian's assimp-utils)
ASSIMP = {".ifc", ".dae", ".fbx", ".blend", ".x", ".off", ".lwo", ".ase", ".dxf", ".3mf"}

#: the colour of surfaces whose file gives none
PLAIN = (0.8, 0.79, 0.76)

SUPPORTED = sorted(set(IMPORTERS) | set(READERS) | ASSIMP)


def up_matrix(up: str) -> vtkMatrix4x4:
    """Model frame -> world frame: identity for z-up, a quarter turn about x
    for y-up models, so our (x, y, z) is the model's (x, -z, y)."""
    t = vtkTransform()
    if up == "y":
        t.RotateX(90)
    return t.GetMatrix()


def load_actors(path, up: str = "z", open_parts: str | None = None) -> tuple[list[vtkActor], list]:
    """The model's actors, each with its full placement in our world frame
    in its user matrix, and the lights the file declares (often none).
    ``open_parts`` (a shell pattern such as ``IfcDoor*``) leaves out the
    meshes of the named parts of a model assimp reads: opened doors."""
    path = Path(path)
    suffix = path.suffix.lower()
    if open_parts and suffix not in ASSIMP:
        raise TourError(f"{path}: --open finds parts by name in models assimp reads "
                        f"({' '.join(sorted(ASSIMP))}); a {suffix} file keeps no part names")
    if suffix in ASSIMP:
        with tempfile.TemporaryDirectory(prefix="tour-assimp-") as tmp:
            actors, lights = load_actors(_assimp_to_obj(path, Path(tmp)), up)
        if open_parts:
            from .model_parts import inside_any, part_boxes

            turn = up_matrix(up)
            boxes = [(name, _turned(box, turn)) for name, box in part_boxes(path, open_parts)]
            actors = [a for a in actors if not inside_any(a.GetBounds(), boxes)]
        return actors, lights
    if suffix in READERS:
        reader = READERS[suffix]()
        reader.SetFileName(str(path))
        reader.Update()
        data = reader.GetOutput()
        if data.GetNumberOfCells() == 0:
            raise TourError(f"{path}: the file holds no geometry VTK can read")
        mapper = vtkPolyDataMapper()
        mapper.SetInputData(data)
        if data.GetPointData().GetScalars() is None:
            mapper.ScalarVisibilityOff()
        actor = vtkActor()
        actor.SetMapper(mapper)
        actor.GetProperty().SetColor(*PLAIN)
        actors, lights = [actor], []
    elif suffix in IMPORTERS:
        actors, lights = _import(path, IMPORTERS[suffix]())
        if suffix == ".obj" and not path.with_suffix(".mtl").exists():
            for actor in actors:  # the importer's default is shiny pure white
                actor.GetProperty().SetColor(*PLAIN)
                actor.GetProperty().SetSpecular(0.0)
    else:
        raise TourError(f"{path}: unknown model format {suffix!r}; the vtk renderer reads "
                        f"{' '.join(SUPPORTED)}")
    turn = up_matrix(up)
    for actor in actors:
        m = vtkMatrix4x4()
        vtkMatrix4x4.Multiply4x4(turn, actor.GetMatrix(), m)
        actor.SetPosition(0, 0, 0)
        actor.SetOrientation(0, 0, 0)
        actor.SetScale(1, 1, 1)
        actor.SetOrigin(0, 0, 0)
        actor.SetUserMatrix(m)
    for light in lights:
        light.SetTransformMatrix(turn)
    return actors, lights


def _turned(box, matrix):
    """A model-frame box [[min], [max]] as the world-frame box around it."""
    import numpy as np

    corners = np.array([(x, y, z) for x in box[:, 0] for y in box[:, 1] for z in box[:, 2]])
    m = np.array([[matrix.GetElement(i, j) for j in range(4)] for i in range(4)])
    world = corners @ m[:3, :3].T + m[:3, 3]
    return np.array([world.min(axis=0), world.max(axis=0)])


@contextmanager
def vtk_messages():
    """Keep VTK's warnings and errors off stderr (importers complain about
    harmless things, like a material the .mtl lacks); yields a function
    returning the lines held back, for an error message that needs them."""
    window = vtkStringOutputWindow()
    previous = vtkOutputWindow.GetInstance()
    cutoff = vtkLogger.GetCurrentVerbosityCutoff()
    vtkOutputWindow.SetInstance(window)
    vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
    try:
        yield lambda: [line.strip() for line in window.GetOutput().splitlines() if line.strip()]
    finally:
        vtkLogger.SetStderrVerbosity(cutoff)
        vtkOutputWindow.SetInstance(previous)


def _import(path: Path, importer) -> tuple[list, list]:
    window = render_window()
    renderer = vtkRenderer()
    window.AddRenderer(renderer)
    if isinstance(importer, vtkOBJImporter):
        importer.SetFileName(str(path))
        mtl = path.with_suffix(".mtl")
        if mtl.exists():
            importer.SetFileNameMTL(str(mtl))
        importer.SetTexturePath(str(path.parent))
    else:
        importer.SetFileName(str(path))
    importer.SetRenderWindow(window)
    with vtk_messages() as messages:
        importer.Update()
    actors = list(renderer.GetActors())
    lights = list(renderer.GetLights())
    if not actors:
        why = " ".join(line for line in messages() if not line.startswith("ERROR: In "))
        raise TourError(f"{path}: the file holds no geometry VTK can import"
                        + (f" ({why[:200]})" if why else ""))
    for a in actors:
        renderer.RemoveActor(a)
    return actors, lights


def _assimp_to_obj(path: Path, tmp: Path) -> Path:
    exe = shutil.which("assimp")
    if exe is None:
        raise TourError(f"{path}: reading {path.suffix} needs the assimp command; "
                        "install it (Debian: apt-get install assimp-utils)")
    out = tmp / (path.stem + ".obj")
    run = subprocess.run([exe, "export", str(path), str(out)], capture_output=True, text=True)
    if run.returncode != 0 or not out.exists():
        last = (run.stderr or run.stdout).strip().splitlines()[-1:] or ["no output"]
        raise TourError(f"{path}: assimp could not convert it to OBJ ({last[0]})")
    return out


def world_mesh(actors) -> vtkPolyData:
    """All actors' surfaces as one triangle mesh in world coordinates."""
    append = vtkAppendPolyData()
    for actor in actors:
        data = actor.GetMapper().GetInput()
        if data is None or data.GetNumberOfCells() == 0:
            continue
        t = vtkTransform()
        t.SetMatrix(actor.GetMatrix())
        moved = vtkTransformFilter()
        moved.SetInputData(data)
        moved.SetTransform(t)
        tri = vtkTriangleFilter()
        tri.SetInputConnection(moved.GetOutputPort())
        tri.PassLinesOff()
        tri.PassVertsOff()
        tri.Update()
        append.AddInputData(tri.GetOutput())
    append.Update()
    clean = vtkCleanPolyData()
    clean.SetInputData(append.GetOutput())
    clean.Update()
    mesh = clean.GetOutput()
    if mesh.GetNumberOfCells() == 0:
        mesh = vtkPolyData()
        mesh.SetPoints(vtkPoints())
    return mesh


def load_mesh(path, up: str = "z", open_parts: str | None = None) -> vtkPolyData:
    """The model at ``path`` as one world-frame triangle mesh."""
    return world_mesh(load_actors(path, up, open_parts)[0])
