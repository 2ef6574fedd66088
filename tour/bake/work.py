"""The unit of work of a bake: render some faces of one node. It runs in a
pool process or on a Dask worker, so it takes and returns plain values, and
keeps one open renderer per process (a model is loaded once, not per node).
The caller writes the files, so workers need no shared disk."""

from __future__ import annotations

import time
from dataclasses import dataclass, field

from ..renderers.base import open_renderer

_OPEN: dict = {}


@dataclass
class NodeJob:
    """Which faces of which node to render, and how."""

    node: str
    eye: tuple[float, float, float]
    faces: list[str]
    size: int
    scene: str
    renderer: str
    up: str = "z"
    options: list[str] = field(default_factory=list)
    allow_commands: bool = False
    #: an object node's frames instead of faces: name -> (eye, forward, up,
    #: fov, (w, h)), rendered with the model cut above ``cut`` metres if set
    views: dict | None = None
    cut: float | None = None


def render_node(job: NodeJob) -> dict:
    """Render ``job.faces``: {"node", "faces": {face: array}, "seconds"}."""
    key = (job.renderer, job.scene, job.up, tuple(job.options), job.allow_commands, job.cut)
    if key not in _OPEN:
        close_renderers()
        _OPEN[key] = open_renderer(job.scene, job.renderer, job.up, job.options,
                                   job.allow_commands)
        if job.cut is not None:
            _OPEN[key].cut_above(job.cut)
    renderer = _OPEN[key]
    start = time.perf_counter()
    if job.views is not None:
        faces = {name: renderer.view(*job.views[name]) for name in job.faces}
    else:
        faces = {face: renderer.face(job.eye, face, job.size) for face in job.faces}
    return {"node": job.node, "faces": faces, "seconds": time.perf_counter() - start}


def close_renderers() -> None:
    """Close this process's open renderer (its temporary folder goes): at the
    end of a bake, and when a worker process exits or is terminated."""
    while _OPEN:
        _OPEN.popitem()[1].close()
