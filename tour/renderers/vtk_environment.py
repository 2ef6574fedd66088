"""The surroundings of a model for the vtk renderer: a procedural sky over a
ground, or an equirectangular HDR panorama the user gives, as a world-fixed
vtkSkybox (seen through windows and doors, drawn at infinity, the same from
every face), and the sun and sky lights that go with it.

The skybox is a cube-map texture: our canonical faces reach VTK's slots
through the ``vtk`` convention (conventions.py), so its north is our +y.
"""

from __future__ import annotations

import math

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkRenderingCore import vtkLight, vtkSkybox, vtkTexture

from .. import geometry as g
from ..conventions import CONVENTIONS
from ..errors import TourError

#: linear RGB of the procedural sky: zenith, horizon, ground
ZENITH = (0.20, 0.36, 0.78)
HORIZON = (0.78, 0.86, 0.96)
GROUND = (0.30, 0.28, 0.24)
#: direction toward the sun (the key light of DEFAULT_LIGHTS, a spring
#: afternoon from the south-west) and its colour
SUN = (-0.35, -0.55, 0.76)
SUN_COLOUR = (1.0, 0.95, 0.86)
SKY_COLOUR = (0.82, 0.89, 1.0)
#: intensity of the fill from below (light bounced off the floors)
BOUNCE = 0.3
#: face size of the sky's cube map (a smooth gradient needs few pixels)
SKY_FACE = 128


def sky(directions: np.ndarray) -> np.ndarray:
    """Linear RGB of the procedural sky along unit ``directions`` (..., 3):
    horizon to zenith above, a plain ground below, a soft glow toward the sun."""
    z = directions[..., 2:3]
    t = np.sqrt(np.clip(z, 0.0, 1.0))
    above = np.asarray(HORIZON) * (1 - t) + np.asarray(ZENITH) * t
    sun = np.asarray(SUN) / np.linalg.norm(SUN)
    glow = np.clip(directions @ sun, 0.0, 1.0)[..., None] ** 32 * 0.6
    rgb = np.where(z >= 0, above + glow, np.asarray(GROUND))
    return rgb.astype(np.float32)


def environment_faces(path=None, size: int = SKY_FACE) -> dict[str, np.ndarray]:
    """Six float32 linear faces of the surroundings: the HDR panorama at
    ``path`` (2:1), or the procedural sky."""
    if path is None:
        return {f: sky(g.face_directions(f, size)) for f in g.FACES}
    from ..cubemap import CubeMap
    from ..images import read_image

    image = read_image(path)
    if image.ndim != 3 or image.shape[1] != 2 * image.shape[0]:
        raise TourError(f"{path}: an --environment is an equirectangular panorama, "
                        f"2:1; this one is {image.shape[1]}×{image.shape[0]}")
    if image.dtype == np.uint8:  # an 8-bit panorama is sRGB: make it linear
        image = (image.astype(np.float32) / 255.0) ** 2.2
    n = max(16, min(1024, image.shape[1] // 4))
    return CubeMap.from_equirect(image.astype(np.float32), n).faces


def skybox(faces: dict[str, np.ndarray]) -> vtkSkybox:
    """A world-fixed vtkSkybox showing ``faces`` (canonical, float linear)."""
    slots = CONVENTIONS["vtk"].from_ours(faces)
    texture = vtkTexture()
    texture.CubeMapOn()
    texture.InterpolateOn()
    texture.MipmapOff()  # the stock skybox samples level 0 only
    texture.SetColorModeToDirectScalars()  # float RGB as it is, not through a colour table
    for i, key in enumerate(CONVENTIONS["vtk"].keys):
        face = np.ascontiguousarray(slots[key], dtype=np.float32)
        n = face.shape[0]
        image = vtkImageData()
        image.SetDimensions(n, n, 1)
        values = numpy_to_vtk(face.reshape(-1, 3), deep=True)
        image.GetPointData().SetScalars(values)
        texture.SetInputDataObject(i, image)
    box = vtkSkybox()
    box.SetTexture(texture)
    box.GammaCorrectOff()
    return box


def sun_and_sky(sun: float, sky_lights: int, sky_share: float, centre,
                reach: float) -> list[vtkLight]:
    """A sun (directional, intensity ``sun``: with shadow maps it casts the
    shadows, and lights the floor through the windows) and ``sky_lights``
    fill lights round the sky at 50° elevation sharing ``sky_share`` (and a
    weak one from below for light bounced off the floors), which cast none: without bounced light a closed room would be black. The fills
    are omni point lights ``reach`` beyond ``centre`` (nearly parallel over
    the model), because VTK's shadow maps skip exactly such lights."""
    lights = [directional_light(SUN, sun, SUN_COLOUR)]
    for k in range(sky_lights):
        a = math.radians(45 + 360 * k / sky_lights)
        e = math.radians(50)
        toward = np.array((math.cos(a) * math.cos(e), math.sin(a) * math.cos(e), math.sin(e)))
        fill = directional_light(np.asarray(centre) + reach * toward, sky_share / sky_lights, SKY_COLOUR)
        fill.SetPositional(True)
        fill.SetConeAngle(180.0)  # omni: no shadow map (vtkShadowMapBakerPass)
        fill.SetFocalPoint(*centre)
        fill.SetAttenuationValues(1.0, 0.0, 0.0)
        lights.append(fill)
    # light bounced off the floors, so that ceilings are not black
    bounce = directional_light(np.asarray(centre) - reach * np.array((0.1, 0.2, 1.0)), BOUNCE, (1.0, 0.97, 0.92))
    bounce.SetPositional(True)
    bounce.SetConeAngle(180.0)
    bounce.SetFocalPoint(*centre)
    bounce.SetAttenuationValues(1.0, 0.0, 0.0)
    lights.append(bounce)
    return lights


def directional_light(toward, intensity: float, colour) -> vtkLight:
    """A light from direction ``toward`` (a point at infinity), fixed in the world."""
    light = vtkLight()
    light.SetPositional(False)
    light.SetFocalPoint(0, 0, 0)
    light.SetPosition(*toward)
    light.SetIntensity(intensity)
    light.SetColor(*colour)
    return light
