"""Exports made headless: still views (`snapshot`) and pans or walks (`movie`)."""

from .movie import movie, movie_frames
from .snapshot import snapshot, snapshot_command

__all__ = ["snapshot", "snapshot_command", "movie", "movie_frames"]
