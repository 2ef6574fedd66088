"""The frame files of object nodes, checked as ``tour validate`` and ``tour
info`` need: every frame of the grid present and readable, all of one size,
and no frame file beyond the grid (a grid that does not match the files)."""

from __future__ import annotations

from .errors import TourError


def frame_problems(grid, decode: bool = True) -> tuple[tuple[int, int] | None, list[str]]:
    """(the frames' (width, height) or None, problems as "what: fix" texts).
    ``decode`` reads every frame's pixels, not only its header."""
    from . import headers

    problems: list[str] = []
    missing = []
    sizes: dict[tuple[int, int], tuple[int, int]] = {}
    for row in range(grid.rows):
        for column in range(grid.columns):
            path = grid.path(column, row)
            if not path.is_file():
                missing.append((column, row, path))
                continue
            try:
                size = headers.image_size(path)
                if decode:  # images (numpy, OpenCV) only then: tour info reads headers
                    from .images import read_image

                    read_image(path)
            except TourError as e:
                problems.append(f"frame ({column}, {row}): {e}")
                continue
            sizes.setdefault(tuple(size), (column, row))
    if missing:
        column, row, path = missing[0]
        more = f" and {len(missing) - 1} more" if len(missing) > 1 else ""
        problems.append(f"frame ({column}, {row}) {path} is missing{more}: bake the object "
                        "(tour bake SCENE --object ID) or fix object.frames")
    if len(sizes) > 1:
        (a, fa), (b, fb) = list(sizes.items())[:2]
        problems.append(f"frames differ in size: frame {fa} is {a[0]}×{a[1]}, frame {fb} is "
                        f"{b[0]}×{b[1]}: give every frame one size")
    for column, row in ((grid.columns, 0), (0, grid.rows)):
        beyond = grid.path(column, row)
        if beyond != grid.path(0, 0) and beyond.is_file():
            what = "columns" if column else "rows"
            problems.append(f"{beyond} exists, a frame beyond the grid of {grid.columns} columns "
                            f"and {grid.rows} rows: fix object.{what} (or remove the file)")
    size = next(iter(sizes), None)
    return size, problems
