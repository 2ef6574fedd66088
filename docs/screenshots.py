"""Make the README screenshots: a small furnished room modelled in VTK,
its faces rendered at three eye positions and its plan from above, then the
viewer showing it with hotspots and the plan inset; and the demo house as
``tour run tours/house.yaml`` opens it (as ``tour snapshot --overlays`` writes it).

    PYTHONPATH=. python docs/screenshots.py     # writes docs/viewer-*.png, docs/house-start.png
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

import numpy as np
import vtk
from PIL import Image

from tour import geometry as g
from tour.model import Floor, Link, Node, Tour, View
from tour.render_window import render_window, window_pixels
from tour.viewer import Viewer
from tour.viewer.actions import look_toward

HERE = Path(__file__).parent
ROOM = (0.0, 0.0, 10.0, 7.0)      # xmin ymin xmax ymax, metres
EYE = 1.6


def box(renderer, lo, hi, color):
    src = vtk.vtkCubeSource()
    src.SetBounds(lo[0], hi[0], lo[1], hi[1], lo[2], hi[2])
    m = vtk.vtkPolyDataMapper()
    m.SetInputConnection(src.GetOutputPort())
    a = vtk.vtkActor()
    a.SetMapper(m)
    a.GetProperty().SetColor(*color)
    a.GetProperty().SetAmbient(0.35)
    a.GetProperty().SetDiffuse(0.7)
    renderer.AddActor(a)


def room(renderer):
    x0, y0, x1, y1 = ROOM
    for i in range(10):             # floor tiles
        for j in range(7):
            c = (0.78, 0.72, 0.62) if (i + j) % 2 else (0.66, 0.58, 0.48)
            box(renderer, (i, j, -0.05), (i + 1, j + 1, 0.0), c)
    box(renderer, (x0 - 0.2, y0, 0), (x0, y1, 3), (0.85, 0.85, 0.8))       # walls
    box(renderer, (x1, y0, 0), (x1 + 0.2, y1, 3), (0.75, 0.8, 0.85))
    box(renderer, (x0, y0 - 0.2, 0), (x1, y0, 3), (0.8, 0.75, 0.7))
    box(renderer, (x0, y1, 0), (x1, y1 + 0.2, 3), (0.7, 0.78, 0.72))
    box(renderer, (x0, y0, 3), (x1, y1, 3.2), (0.95, 0.95, 0.95))           # ceiling
    box(renderer, (4.8, 5.2, 0), (5.2, 7.0, 3), (0.85, 0.85, 0.8))          # a dividing wall
    box(renderer, (1.0, 5.0, 0), (3.5, 6.0, 0.8), (0.55, 0.3, 0.2))         # sofa
    box(renderer, (1.5, 3.2, 0), (2.7, 4.0, 0.45), (0.3, 0.3, 0.35))        # table
    box(renderer, (7.0, 1.0, 0), (9.5, 2.0, 0.9), (0.9, 0.9, 0.92))         # kitchen counter
    box(renderer, (8.8, 5.5, 0), (9.6, 6.6, 2.0), (0.2, 0.45, 0.6))         # cupboard
    box(renderer, (6.0, 5.0, 0), (6.5, 5.5, 1.2), (0.2, 0.6, 0.3))          # plant
    light = vtk.vtkLight()
    light.SetLightTypeToSceneLight()
    light.SetPosition(5, 3, 2.8)
    light.SetPositional(True)
    light.SetConeAngle(180)
    renderer.AddLight(light)


def room_window(size, background):
    """An offscreen window showing the room; returns it and its camera."""
    win = render_window()
    win.SetSize(*size)
    ren = vtk.vtkRenderer()
    ren.SetBackground(*background)
    win.AddRenderer(ren)
    room(ren)
    return win, ren.GetActiveCamera()


def render_faces(eye, n=512):
    win, cam = room_window((n, n), (0.6, 0.7, 0.9))
    cam.SetViewAngle(90)
    faces = {}
    for f in g.FACES:
        fwd, _, up = g.frame(f)
        cam.SetPosition(*eye)
        cam.SetFocalPoint(*(np.asarray(eye) + fwd))
        cam.SetViewUp(*up)
        cam.SetClippingRange(0.05, 50)
        win.Render()
        faces[f] = window_pixels(win)
    win.Finalize()
    return faces


def render_plan(width=500):
    x0, y0, x1, y1 = ROOM
    h = int(width * (y1 - y0 + 1) / (x1 - x0 + 1))
    win, cam = room_window((width, h), (1, 1, 1))
    cam.ParallelProjectionOn()
    cam.SetPosition((x0 + x1) / 2, (y0 + y1) / 2, 2.9)
    cam.SetFocalPoint((x0 + x1) / 2, (y0 + y1) / 2, 0)
    cam.SetViewUp(0, 1, 0)
    cam.SetParallelScale((y1 - y0 + 1) / 2)
    cam.SetClippingRange(0.01, 10)
    win.Render()
    img = window_pixels(win)
    win.Finalize()
    return img, (x0 - 0.5, y0 - 0.5, x1 + 0.5, y1 + 0.5)


def main() -> int:
    from tour import CubeMap

    spots = {"living": (2.5, 2.0, "Living room"), "sofa": (3.0, 4.6, "By the sofa"),
             "kitchen": (7.5, 3.0, "Kitchen"), "corner": (8.0, 5.2, "Cupboard corner")}
    links = {"living": ["sofa", "kitchen"], "sofa": ["kitchen"], "kitchen": ["corner"]}
    cubes = {k: CubeMap(render_faces((x, y, EYE))) for k, (x, y, _) in spots.items()}
    plan, extent = render_plan()
    with tempfile.TemporaryDirectory() as tmp:
        plan_path = Path(tmp) / "plan.png"
        Image.fromarray(plan).save(plan_path)
        nodes = {k: Node(k, x, y, floor="ground", title=t,
                         links=[Link(o) for o in links.get(k, [])], view=View(yaw=60))
                 for k, (x, y, t) in spots.items()}
        tour = Tour("Demo flat", nodes, "living", EYE,
                    {"ground": Floor("ground", "Ground floor", plan_path, extent, 0.0)})
        v = Viewer(tour, size=(1280, 720), offscreen=True, transition="none",
                   loader=lambda nid: cubes[nid])
        look_toward(v, "kitchen")
        v.look(yaw=v.state.yaw - 25, pitch=-12, fov=95)
        x, y = v.hotspot_pixel("kitchen")
        v.hover(x, y)
        Image.fromarray(v.screenshot(chrome=True)).save(HERE / "viewer-hotspots-plan.png")
        v.press("c")
        v.press("h")
        Image.fromarray(v.screenshot(chrome=True)).save(HERE / "viewer-help-construction.png")
        v.press("h")
        v.press("c")
        v.click(360, 160, button="right")
        Image.fromarray(v.screenshot(chrome=True)).save(HERE / "viewer-menu.png")
        v.close()
    house_start()
    print("wrote", *sorted(p.name for p in HERE.glob("viewer-*.png")), "house-start.png")
    return 0


def house_start() -> None:
    """The demo house's start view without the HUD, as `tour snapshot
    tours/house.yaml --overlays` writes it (the README's caption)."""
    import tour

    v = Viewer(tour.load(HERE.parent / "tours" / "house.yaml"), size=(1280, 720),
               offscreen=True, transition="none")
    v.settle()
    Image.fromarray(v.screenshot()).save(HERE / "house-start.png")
    v.close()


if __name__ == "__main__":
    sys.exit(main())
