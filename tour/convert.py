"""`tour convert`: one cube map from any layout, naming, convention or format
to any other (tour.faceio does the reading and writing).

Quiet on success; a progress bar on stderr when the work is large; on error
a TourError and nothing written.
"""

from __future__ import annotations

import sys

from tqdm import tqdm

from . import faceio, images, layouts
from .errors import TourError

#: Pixels (in and out) above which a progress bar is worth showing.
PROGRESS_PIXELS = 16 * 1024 * 1024


def convert(inputs, output, from_layout: str | None = None, to_layout: str | None = None,
            size: int | None = None, naming: str | None = None, to_naming: str | None = None,
            convention: str | None = None, to_convention: str | None = None,
            exposure: float = 0.0, interpolation: str = "bilinear") -> list:
    """Read ``inputs`` (a folder, a pattern with {face}, six files or one
    image) and write ``output`` (a folder, a pattern or one image file).
    Returns the paths written."""
    inputs = [inputs] if isinstance(inputs, (str, bytes)) or not hasattr(inputs, "__len__") \
        else list(inputs)
    if len(inputs) not in (1, 6):
        raise TourError(f"give one source (a folder, a pattern with {{face}} or one image) "
                        f"or six face files, not {len(inputs)}")
    if from_layout is not None:
        if len(inputs) != 1:
            raise TourError("--from names the layout of one image; six files need none")
        layouts.check_name(from_layout, "--from")
    if to_layout is not None:
        layouts.check_name(to_layout, "--to")
    if size is not None and size < 1:
        raise TourError(f"--size must be a positive face size, not {size}")
    if str(output) in map(str, inputs):
        raise TourError(f"{output}: the output is also an input; write somewhere else")
    source = inputs if len(inputs) == 6 else inputs[0]
    # A bar only for big work, and only on a terminal (tqdm's disable=None):
    # scripts see nothing on success and one line on error.
    show = None if _pixels(source) + 6 * (size or 0) ** 2 > PROGRESS_PIXELS else True
    with tqdm(total=3, desc="convert", unit="step", file=sys.stderr, leave=False,
              disable=show) as bar:
        bar.set_postfix_str("read")
        cube = faceio.load_cube(source, naming=naming, layout=from_layout,
                                convention=convention, interpolation=interpolation, size=size)
        bar.update()
        if size is not None and size != cube.size:
            bar.set_postfix_str("resize")
            cube = cube.resized(size)
        bar.update()
        bar.set_postfix_str("write")
        written = faceio.save_cube(cube, output, layout=to_layout, naming=to_naming,
                                   convention=to_convention, exposure=exposure,
                                   width=4 * cube.size, interpolation=interpolation)
        bar.update()
    return written


def _pixels(source) -> int:
    """Pixels to read, from the headers (0 when that is not known cheaply)."""
    paths = source if isinstance(source, list) else [source]
    try:
        w, h = images.image_size(paths[0])
    except TourError:
        return 0  # a folder or a pattern: six files of unknown size; or bad input
    return w * h * len(paths)
