"""numpy images to VTK textures without copying more than once."""

from __future__ import annotations

import numpy as np
import vtk
from vtk.util import numpy_support


def image_data(image: np.ndarray, bottom_up: bool = False) -> vtk.vtkImageData:
    """A vtkImageData of an (h, w[, c]) uint8 image, row 0 at the top.

    VTK's images start at the bottom row, so the rows are flipped (copied)
    here, unless the image is already ``bottom_up`` and contiguous: then VTK
    shares its memory.
    """
    image = np.asarray(image)
    if image.ndim == 2:
        image = image[..., None]
    h, w, c = image.shape
    flat = np.ascontiguousarray(image if bottom_up else image[::-1]).reshape(-1, c)
    data = vtk.vtkImageData()
    data.SetDimensions(w, h, 1)
    array = numpy_support.numpy_to_vtk(flat, deep=0)
    data.GetPointData().SetScalars(array)
    data._numpy = flat  # keep the buffer alive as long as the image
    return data


def texture(image: np.ndarray, interpolate: bool = True, bottom_up: bool = False) -> vtk.vtkTexture:
    """A clamped, linearly filtered texture with no mipmaps and no anisotropy
    (both are ruinously slow on Mesa llvmpipe)."""
    t = vtk.vtkTexture()
    t.SetInputData(image_data(image, bottom_up))
    t.SetInterpolate(bool(interpolate))
    t.MipmapOff()
    t.RepeatOff()
    t.EdgeClampOn()
    return t


def to_uint8(image: np.ndarray) -> np.ndarray:
    """Display values: uint8 passes through, HDR is tone mapped as
    ``tour convert`` writes it at exposure 0 (tour.images.tone_map)."""
    from ..images import tone_map

    image = np.asarray(image)
    out = image if image.dtype == np.uint8 else tone_map(image)
    if out.ndim == 2:
        out = out[..., None]
    if out.shape[2] == 1:
        out = np.repeat(out, 3, axis=2)
    return out[..., :3]
