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

Quality presets (PRESETS, ``--quality``) add a world-fixed sky or HDR
environment (vtk_environment.py), a sun with shadow maps and sky fills, SSAO
and filmic tone mapping; all of them are per pixel of what it sees, so the
faces still meet without seams. The shadow maps are baked from the whole
model (no culling) at every view, so a face does not depend on what the
renderer drew before it.
"""

from __future__ import annotations

import contextlib
import math

import cv2
import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkFloatArray
from vtkmodules.vtkRenderingCore import vtkLight, vtkMapper, vtkRenderer
from vtkmodules.vtkRenderingOpenGL2 import (vtkCameraPass, vtkRenderPassCollection,
                                            vtkRenderStepsPass, vtkSequencePass,
                                            vtkShadowMapBakerPass, vtkShadowMapPass,
                                            vtkSSAOPass, vtkToneMappingPass)

from ..render_window import render_window, window_pixels
from .base import Renderer, parse_options
from .vtk_environment import (BOUNCE, GROUND, HORIZON, SKY_COLOUR, SUN, SUN_COLOUR, ZENITH,
                              environment_faces, skybox, sun_and_sky, directional_light)
from .vtk_scene import load_actors, vtk_messages

DEFAULTS = {
    "ssaa": 2,          # supersampling factor per axis
    "ssao": False,      # screen-space ambient occlusion
    "ssao_radius": 0.4,  # metres
    "shadows": False,   # shadow maps from the scene lights
    "ambient": 0.45,    # ambient share of each material's colour
    "background": "0.78,0.85,0.93",
    "guard": 8,         # guard-band pixels (at face size) when SSAO is on
    "sky": False,       # the environment as a skybox, seen through windows
    "sun": 1.1,         # with the sky: the sun's intensity ...
    "sky_lights": 4,    # ... and the directional lights standing for the sky
    "sky_share": 0.6,   # ... which share this intensity
    "shadow_size": 2048,  # shadow-map pixels per side
    "tone": False,      # filmic tone mapping (renders in floating point)
    "exposure": 1.0,    # its exposure
    "open": "",         # parts left out (opened doors): a name pattern, `tour bake --open`
}

#: --quality presets: settings that differ from DEFAULTS (draft is DEFAULTS;
#: --option key=value still wins). good: a sky through the windows, a sun
#: casting shadow maps, four sky fill lights, tone mapping, 2x2 supersampling;
#: best: eight fill lights, finer shadow maps without light leaking along wall
#: bases (shadow_exponent), and SSAO (about 7x slower).
PRESETS = {
    "draft": {},
    "good": {"sky": True, "shadows": True, "tone": True, "ambient": 0.3},
    "best": {"sky": True, "shadows": True, "tone": True, "ambient": 0.3, "ssao": True,
             "sky_lights": 8, "shadow_size": 4096},
}

#: settings added after the demo was baked at good, with their defaults (what
#: VTK drew before them) and the presets that change them; they enter the
#: fingerprint only of those presets' faces (preset_fingerprint), so the faces
#: baked at draft and good keep their keys.
#: shadow_exponent: VTK's shadow maps are exponential, and light leaks where a
#: receiver is near its occluder (a bright band along a sunny wall's inner
#: base, fading over a metre: the test room's floor 0.05 m from the west wall
#: had 1.6x the shadowed floor's luminance at VTK's 11, none at 60; exp(88)
#: would overflow a float)
LATER = {"shadow_exponent": 11.0}
LATER_PRESETS = {"best": {"shadow_exponent": 60.0}}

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

    def __init__(self, scene, up: str = "z", options=(), **more):
        super().__init__(scene, up, options, **more)
        self.config, rest = parse_options(
            options, {**DEFAULTS, **LATER, **PRESETS[self.preset],
                      **LATER_PRESETS.get(self.preset, {})}, f"{self.scene}")
        if rest:
            from ..errors import TourError

            raise TourError(f"{self.scene}: the vtk renderer has no option "
                            f"{rest[0]!r}; it knows {', '.join(k + '=' for k in {**DEFAULTS, **LATER})}")
        actors, lights = load_actors(self.scene, up, self.config["open"] or None)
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
        c = self.config
        bounds = self.renderer.ComputeVisiblePropBounds()
        if c["sky"] or self.environment:  # an --environment shows at every preset
            self.renderer.AddActor(skybox(environment_faces(self.environment)))
            if not lights:
                centre = [(bounds[i] + bounds[i + 1]) / 2 for i in (0, 2, 4)]
                reach = 100.0 * (math.dist(bounds[0::2], bounds[1::2]) or 1.0)
                lights = sun_and_sky(c["sun"], c["sky_lights"], c["sky_share"], centre, reach)
        for light in lights or _default_lights():
            light.SetLightTypeToSceneLight()
            self.renderer.AddLight(light)
        if c["shadows"]:
            # the shadow maps VTK bakes depend on which props the camera
            # culled (a narrow view of the sun patch was 55 dB from the middle
            # of a wide view of it); unculled, they hold the whole model
            # whatever the camera
            self.renderer.GetCullers().RemoveAllItems()
        self.passes = None
        if c["shadows"] or c["tone"]:
            # kept, with the chain without tone mapping that untoned() swaps in
            self.passes = (_passes(c), _passes({**c, "tone": False}) if c["tone"] else None)
            self.renderer.SetPass(self.passes[0])
        elif c["ssao"]:
            self.renderer.UseSSAOOn()
            self.renderer.SetSSAORadius(c["ssao_radius"])
            self.renderer.SetSSAOBias(0.01)
            self.renderer.SetSSAOKernelSize(64)
            self.renderer.SSAOBlurOn()
        self.window = render_window()
        self.window.AddRenderer(self.renderer)
        self.extent = math.dist(bounds[0::2], bounds[1::2]) or 1.0
        self.corners = np.array([(x, y, z) for x in bounds[0:2] for y in bounds[2:4]
                                 for z in bounds[4:6]], float)

    @classmethod
    def fingerprint(cls) -> dict:
        return {"defaults": DEFAULTS, "presets": PRESETS, "lights": DEFAULT_LIGHTS,
                "sky": [ZENITH, HORIZON, GROUND, SUN, SUN_COLOUR, SKY_COLOUR, BOUNCE], "near": NEAR,
                "layers": [LAYER_OFFSET, LAYER_LEVELS], "far": "fitted"}

    @classmethod
    def preset_fingerprint(cls, preset: str) -> dict:
        return LATER_PRESETS.get(preset, {})

    def view(self, eye, forward, up, fov: float, size: tuple[int, int]) -> np.ndarray:
        w, h = size
        k = max(1, int(self.config["ssaa"]))
        guard = int(self.config["guard"]) if self.config["ssao"] else 0
        # Widen the aperture so the window is (w + 2 guard) x (h + 2 guard)
        # pixels of the same angular grid; the crop gives back exactly w x h.
        t = math.tan(math.radians(fov) / 2) * (h + 2 * guard) / h
        wide = math.degrees(2 * math.atan(t))
        W, H = k * (w + 2 * guard), k * (h + 2 * guard)
        self._aim(eye, forward, up, wide)
        self.window.SetSize(W, H)
        if self.config["shadows"]:
            # VTK re-bakes its shadow maps only when a light or prop changes,
            # so a face had the maps of the view before it: its culling and
            # its window's aspect ratio (ny after px was 24 dB from ny
            # alone, after a 2:1 view 17 dB); bake them for each view
            self.renderer.GetLights().Modified()
        # the offsets take effect only in polygon-offset mode, a process-wide
        # setting: switch it on for this render and restore it
        mode = vtkMapper.GetResolveCoincidentTopology()
        vtkMapper.SetResolveCoincidentTopologyToPolygonOffset()
        try:
            # SSAO over shadow maps makes VTK warn about draw buffers on every
            # frame (harmless: the pixels are right); keep them off stderr
            with vtk_messages():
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

    def view_depth(self, eye, forward, up, fov: float, size: tuple[int, int]) -> np.ndarray:
        """The ray distance at each pixel centre, from the z-buffer of a render
        at exactly ``size`` (no supersampling: averaging depth across an edge
        would invent a surface), with no depth offsets (they move the z-buffer
        values, see ``_layer_by_size``), and without the SSAO and shadow
        passes (the z-buffer is right with them too; they only cost time)."""
        w, h = size
        self._aim(eye, forward, up, fov)
        self.window.SetSize(w, h)
        ssao, passes = self.renderer.GetUseSSAO(), self.renderer.GetPass()
        mode = vtkMapper.GetResolveCoincidentTopology()
        self.renderer.UseSSAOOff()
        self.renderer.SetPass(None)
        vtkMapper.SetResolveCoincidentTopologyToOff()
        try:
            self.window.Render()
            matrix = self.renderer.GetActiveCamera().GetProjectionTransformMatrix(w / h, -1, 1)
            buffer = vtkFloatArray()
            self.window.GetZbufferData(0, 0, w - 1, h - 1, buffer)
        finally:
            vtkMapper.SetResolveCoincidentTopology(mode)
            self.renderer.SetUseSSAO(ssao)
            self.renderer.SetPass(passes)
        window_z = vtk_to_numpy(buffer).reshape(h, w)[::-1].astype(np.float64)
        projection = np.array([[matrix.GetElement(i, j) for j in range(4)] for i in range(4)])
        return ray_distance(window_z, projection)

    def _aim(self, eye, forward, up, fov: float) -> None:
        """Point the camera (vertical aperture ``fov``) and fit the clipping
        range to the model around ``eye``: the far plane just past the model's
        farthest bounding-box corner from this eye."""
        camera = self.renderer.GetActiveCamera()
        eye = np.asarray(eye, float)
        camera.SetPosition(*eye)
        camera.SetFocalPoint(*(eye + np.asarray(forward, float)))
        camera.SetViewUp(*np.asarray(up, float))
        camera.SetViewAngle(fov)
        far = float(np.linalg.norm(self.corners - eye, axis=1).max()) * 1.01 + 0.1
        camera.SetClippingRange(NEAR, max(far, 2 * NEAR))

    @contextlib.contextmanager
    def untoned(self):
        """Renders inside draw without the tone-mapping pass, which draws into
        a framebuffer of its own and leaves the window's z-buffer empty (all
        1.0): for reading depth. Shadows and SSAO stay as they are."""
        if self.passes is None or self.passes[1] is None:
            yield
            return
        self.renderer.SetPass(self.passes[1])
        try:
            yield
        finally:
            self.renderer.SetPass(self.passes[0])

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
        # passes hold GL objects: free them while the context lives
        for chain in self.passes or ():
            if chain is not None:
                chain.ReleaseGraphicsResources(self.window)
        self.renderer.SetPass(None)
        self.passes = None
        self.window.Finalize()


def ray_distance(window_z: np.ndarray, projection: np.ndarray) -> np.ndarray:
    """Window depth (0 near .. 1 far, row 0 at the top) to the distance along
    each pixel centre's ray, float32, ``inf`` where nothing was drawn (1).
    The perspective ``projection`` (OpenGL, eye looking down -z) gives the
    distance along the view axis, a = P23 / (z_ndc + P22); the ray through the
    centre of pixel (i, j) leaves the axis with slopes x_ndc / P00 and
    y_ndc / P11, so it is sqrt(1 + sx² + sy²) times longer."""
    h, w = window_z.shape
    ndc = 2.0 * window_z - 1.0
    axis = projection[2, 3] / (ndc + projection[2, 2])
    sx = (2 * (np.arange(w) + 0.5) / w - 1) / projection[0, 0]
    sy = (1 - 2 * (np.arange(h) + 0.5) / h) / projection[1, 1]
    out = axis * np.sqrt(1 + sx[None, :] ** 2 + sy[:, None] ** 2)
    out[~(window_z < 1.0)] = np.inf
    return out.astype(np.float32)


def _default_lights() -> list[vtkLight]:
    return [directional_light(toward, intensity, colour) for toward, intensity, colour in DEFAULT_LIGHTS]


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


def _passes(config):
    """The render passes of the presets: shadow maps (every scene light casts
    its own), screen-space ambient occlusion over them, filmic tone mapping
    last; each pixel's result depends only on what it sees, so faces match
    at their edges."""
    steps = vtkRenderPassCollection()
    if config["shadows"]:
        baker = vtkShadowMapBakerPass()
        baker.SetResolution(int(config["shadow_size"]))
        baker.SetExponentialConstant(config["shadow_exponent"])
        shadows = vtkShadowMapPass()
        shadows.SetShadowMapBakerPass(baker)
        steps.AddItem(baker)
        steps.AddItem(shadows)
    else:
        steps.AddItem(vtkRenderStepsPass())
    seq = vtkSequencePass()
    seq.SetPasses(steps)
    top = vtkCameraPass()
    top.SetDelegatePass(seq)
    if config["ssao"]:
        ssao = vtkSSAOPass()
        ssao.SetRadius(config["ssao_radius"])
        ssao.SetBias(0.01)
        ssao.SetKernelSize(64)
        ssao.BlurOn()
        ssao.SetDelegatePass(top)
        top = ssao
    if config["tone"]:
        tone = vtkToneMappingPass()
        tone.SetToneMappingType(vtkToneMappingPass.GenericFilmic)
        tone.SetGenericFilmicDefaultPresets()
        tone.SetExposure(config["exposure"])
        tone.SetDelegatePass(top)
        top = tone
    return top
