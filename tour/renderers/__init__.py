"""Bake back-ends behind one small interface (see base.py): ``vtk`` for
models, ``povray`` for .pov scenes, ``radiance`` for .rad scenes and octrees."""

from .base import REGISTRY, Renderer, open_renderer, renderer_name

__all__ = ["REGISTRY", "Renderer", "open_renderer", "renderer_name"]
