"""The built-in back-end: any model VTK reads, rendered offscreen with VTK.

Quality without seams: lights are fixed in the world (never the camera's
light kit, which would light each face differently), lighting is two-sided
and back faces take the front colour, anti-aliasing is supersampling (render
k times larger, area-average down; window multisampling is very slow on
llvmpipe). Screen-space ambient occlusion is optional; it is computed over a
guard band a few pixels wider than the face so its edges match the next face.

Coincident surfaces (the FZK-Haus rafters sit inside the roof slab, their
undersides flush with its underside) would z-fight into stripes: each actor
gets a depth offset by its size, so a smaller part is drawn over a larger
one it is flush with, and the clipping range is fitted to the model around
each eye for the best depth precision.
"""

from __future__ import annotations

import math

import cv2
import numpy as np
from vtkmodules.vtkRenderingCore import vtkLight, vtkMapper, vtkRenderer
from vtkmodules.vtkRenderingOpenGL2 import (vtkCameraPass, vtkRenderPassCollection,
                                            vtkSequencePass, vtkShadowMapBakerPass,
                                            vtkShadowMapPass)

from ..render_window import render_window, window_pixels
from .base import Renderer, parse_options
from .vtk_scene import load_actors

DEFAULTS = {
    "ssaa": 2,          # supersampling factor per axis
    "ssao": False,      # screen-space ambient occlusion
    "ssao_radius": 0.4,  # metres
    "shadows": False,   # shadow maps from the scene lights
    "ambient": 0.45,    # ambient share of each material's colour
    "background": "0.78,0.85,0.93",
    "guard": 8,         # guard-band pixels (at face size) when SSAO is on
}

#: default world lights (direction *toward* the light, intensity) for files
#: that bring none: a sun-like key from above, a cool fill, a weak bounce
#: from below so ceilings are not flat.
DEFAULT_LIGHTS = (((-0.35, -0.55, 0.76), 0.5, (1.0, 0.96, 0.88)),
                  ((0.6, 0.45, 0.35), 0.25, (0.88, 0.92, 1.0)),
                  ((0.1, 0.2, -1.0), 0.3, (1.0, 1.0, 1.0)))
NEAR = 0.05  # metres: the near clipping plane (eyes keep 0.3 m from surfaces)
#: depth offset (slope factor, units) per size level: an actor is one level
#: nearer for each halving of its bounding-box diagonal below the largest's
#: (levels are fractional, so parts of any two sizes differ; at most LAYER_LEVELS)
LAYER_OFFSET = (-1.0, -2.0)
LAYER_LEVELS = 4.0


class VTKRenderer(Renderer):
    """Offscreen VTK rendering of a model file; see DEFAULTS for ``--option
    key=value`` settings."""

    name = "vtk"

    def __init__(self, scene, up: str = "z", options=()):
        super().__init__(scene, up, options)
        self.config, rest = parse_options(options, DEFAULTS, f"{self.scene}")
        if rest:
            from ..errors import TourError

            raise TourError(f"{self.scene}: the vtk renderer has no option "
                            f"{rest[0]!r}; it knows {', '.join(k + '=' for k in DEFAULTS)}")
        actors, lights = load_actors(self.scene, up)
        self.actors = actors
        self.renderer = vtkRenderer()
        self.renderer.AutomaticLightCreationOff()
        self.renderer.SetLightFollowCamera(False)
        self.renderer.TwoSidedLightingOn()
        bg = [float(v) for v in self.config["background"].split(",")]
        self.renderer.SetBackground(*bg)
        for actor in actors:
            _material(actor, self.config["ambient"])
            self.renderer.AddActor(actor)
        _layer_by_size(actors)
        for light in lights or _default_lights():
            light.SetLightTypeToSceneLight()
            self.renderer.AddLight(light)
        if self.config["ssao"]:
            self.renderer.UseSSAOOn()
            self.renderer.SetSSAORadius(self.config["ssao_radius"])
            self.renderer.SetSSAOBias(0.01)
            self.renderer.SetSSAOKernelSize(64)
            self.renderer.SSAOBlurOn()
        if self.config["shadows"]:
            _shadow_passes(self.renderer)
        self.window = render_window()
        self.window.AddRenderer(self.renderer)
        bounds = self.renderer.ComputeVisiblePropBounds()
        self.extent = math.dist(bounds[0::2], bounds[1::2]) or 1.0
        self.corners = np.array([(x, y, z) for x in bounds[0:2] for y in bounds[2:4]
                                 for z in bounds[4:6]], float)

    @classmethod
    def fingerprint(cls) -> dict:
        return {"defaults": DEFAULTS, "lights": DEFAULT_LIGHTS, "near": NEAR,
                "layers": [LAYER_OFFSET, LAYER_LEVELS], "far": "fitted"}

    def view(self, eye, forward, up, fov: float, size: tuple[int, int]) -> np.ndarray:
        w, h = size
        k = max(1, int(self.config["ssaa"]))
        guard = int(self.config["guard"]) if self.config["ssao"] else 0
        # Widen the aperture so the window is (w + 2 guard) x (h + 2 guard)
        # pixels of the same angular grid; the crop gives back exactly w x h.
        t = math.tan(math.radians(fov) / 2) * (h + 2 * guard) / h
        wide = math.degrees(2 * math.atan(t))
        W, H = k * (w + 2 * guard), k * (h + 2 * guard)
        camera = self.renderer.GetActiveCamera()
        eye = np.asarray(eye, float)
        camera.SetPosition(*eye)
        camera.SetFocalPoint(*(eye + np.asarray(forward, float)))
        camera.SetViewUp(*np.asarray(up, float))
        camera.SetViewAngle(wide)
        # far: just past the model's farthest bounding-box corner from this eye
        far = float(np.linalg.norm(self.corners - eye, axis=1).max()) * 1.01 + 0.1
        camera.SetClippingRange(NEAR, max(far, 2 * NEAR))
        self.window.SetSize(W, H)
        # the offsets take effect only in polygon-offset mode, a process-wide
        # setting: switch it on for this render and restore it
        mode = vtkMapper.GetResolveCoincidentTopology()
        vtkMapper.SetResolveCoincidentTopologyToPolygonOffset()
        try:
            self.window.Render()
        finally:
            vtkMapper.SetResolveCoincidentTopology(mode)
        image = window_pixels(self.window)
        if k > 1:
            image = cv2.resize(image, (image.shape[1] // k, image.shape[0] // k),
                               interpolation=cv2.INTER_AREA)
        if guard:
            image = image[guard:guard + h, guard:guard + w]
        return np.ascontiguousarray(image)

    def cut_above(self, z: float) -> None:
        """Clip every actor at height ``z``: what lies above is not drawn."""
        from vtkmodules.vtkCommonDataModel import vtkPlane

        plane = vtkPlane()
        plane.SetOrigin(0.0, 0.0, z)
        plane.SetNormal(0.0, 0.0, -1.0)  # keeps the side the normal points to
        for actor in self.actors:
            actor.GetMapper().AddClippingPlane(plane)
        self.corners[:, 2] = np.minimum(self.corners[:, 2], z)

    def close(self) -> None:
        self.window.Finalize()


def _default_lights() -> list[vtkLight]:
    lights = []
    for toward, intensity, colour in DEFAULT_LIGHTS:
        light = vtkLight()
        light.SetPositional(False)
        light.SetFocalPoint(0, 0, 0)
        light.SetPosition(*toward)
        light.SetIntensity(intensity)
        light.SetColor(*colour)
        lights.append(light)
    return lights


def _material(actor, ambient: float) -> None:
    """Ambient light takes the material's own colour; back faces look like
    front faces (two-sided lighting lights them, no dark backface colour)."""
    p = actor.GetProperty()
    p.SetAmbientColor(p.GetDiffuseColor())
    p.SetAmbient(ambient)  # importers often set 1, which washes everything out
    p.BackfaceCullingOff()
    p.SetInterpolationToGouraud()


def _layer_by_size(actors) -> None:
    """Give each actor a depth offset by its size (see LAYER_OFFSET), so a
    part flush with a larger surface (a rafter in a roof slab, a frame in a
    wall) is drawn over it instead of z-fighting with it."""
    sizes = [math.dist(a.GetBounds()[0::2], a.GetBounds()[1::2]) for a in actors]
    largest = max(sizes, default=0.0)
    for actor, size in zip(actors, sizes):
        level = 0.0
        if size > 0 and largest > 0:
            level = min(LAYER_LEVELS, math.log2(largest / size))
        factor, units = LAYER_OFFSET
        actor.GetMapper().SetRelativeCoincidentTopologyPolygonOffsetParameters(
            factor * level, units * level)


def _shadow_passes(renderer) -> None:
    baker = vtkShadowMapBakerPass()
    shadows = vtkShadowMapPass()
    shadows.SetShadowMapBakerPass(baker)
    passes = vtkRenderPassCollection()
    passes.AddItem(baker)
    passes.AddItem(shadows)
    seq = vtkSequencePass()
    seq.SetPasses(passes)
    camera_pass = vtkCameraPass()
    camera_pass.SetDelegatePass(seq)
    renderer.SetPass(camera_pass)
