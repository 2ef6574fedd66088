"""The unit of work of a bake: render some faces of one node. It runs in a
pool process or on a Dask worker, so it takes and returns plain values, and
keeps one open renderer per process (a model is loaded once, not per node).
The caller writes the files, so workers need no shared disk."""

from __future__ import annotations

import time
from dataclasses import dataclass, field

from ..renderers.base import open_renderer

_OPEN: dict = {}
#: threads one render may use in this process: None (all cores) unless this
#: is one of a pool's workers, which render with one thread each
THREADS: int | None = None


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
    #: the depth faces' size; 0: no depth
    depth_size: int = 0
    preset: str = "draft"
    environment: str | None = None
    #: a folder the bake's local workers share (caches), not part of the settings
    shared: str | None = None
    #: an object node's frames instead of faces: name -> (eye, forward, up,
    #: fov, (w, h)), rendered with the model cut above ``cut`` metres if set
    views: dict | None = None
    cut: float | None = None


def render_node(job: NodeJob) -> dict:
    """Render ``job.faces``: {"node", "faces": {face or frame name: array},
    "depth": {face: float32 array of ray distances} (empty without depth or
    for an object node's frames), "seconds"}."""
    key = (job.renderer, job.scene, job.up, tuple(job.options), job.allow_commands,
           job.preset, job.environment, job.shared, job.cut)
    if key not in _OPEN:
        close_renderers()
        _OPEN[key] = open_renderer(job.scene, job.renderer, job.up, job.options,
                                   job.allow_commands, job.preset, THREADS, job.environment,
                                   job.shared)
        if job.cut is not None:
            _OPEN[key].cut_above(job.cut)
    renderer = _OPEN[key]
    start = time.perf_counter()
    if job.views is not None:
        faces = {name: renderer.view(*job.views[name]) for name in job.faces}
        depth = {}
    else:
        faces = {face: renderer.face(job.eye, face, job.size) for face in job.faces}
        depth = {face: renderer.face_depth(job.eye, face, job.depth_size)
                 for face in job.faces} if job.depth_size else {}
    return {"node": job.node, "faces": faces, "depth": depth,
            "seconds": time.perf_counter() - start}


def close_renderers() -> None:
    """Close this process's open renderer (its temporary folder goes): at the
    end of a bake, and when a worker process exits or is terminated."""
    while _OPEN:
        _OPEN.popitem()[1].close()
