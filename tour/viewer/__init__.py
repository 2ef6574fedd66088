"""The interactive viewer (`tour run`) and the scene it draws, which
snapshots and movies reuse."""

from .scene import Scene
from .viewer import State, Viewer
from .run import run

__all__ = ["Viewer", "Scene", "State", "run"]
