"""The bake manifest: for each face, the settings it was rendered with and
the hash of the file written, so a re-run redoes only what is missing,
changed or damaged.

The manifest is JSON in the output folder, rewritten atomically after every
face. A face counts as done when its entry's settings equal the current ones
and the file on disk still has the recorded SHA-256.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path

from ..atomic import write_atomic
from ..errors import TourError

NAME = "manifest.json"


def file_digest(path) -> str:
    """SHA-256 of a file's bytes: a face's identity in the manifest, a
    scene's in the settings."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def settings_key(settings: dict) -> str:
    """A short stable hash of a settings dict (what the manifest compares)."""
    return hashlib.sha256(json.dumps(settings, sort_keys=True).encode()).hexdigest()[:16]


def remove_stale_temporaries(folder: Path) -> int:
    """Delete the temporary files a killed bake left behind (hidden files:
    image writers and the manifest write ``.name.XXXX`` beside the target);
    returns how many."""
    folder = Path(folder)
    stale = list(folder.glob(f".{NAME}.*.tmp"))
    for sub in ("nodes", "plans"):
        stale += [p for p in (folder / sub).rglob(".*") if p.is_file()]
    for p in stale:
        p.unlink(missing_ok=True)
    return len(stale)


class Manifest:
    """Face records of one output folder: ``"node/face" -> {"settings": key,
    "files": {relative path: sha256}}`` (a JPEG, and an HDR for HDR back-ends)."""

    def __init__(self, folder):
        self.folder = Path(folder)
        self.path = self.folder / NAME
        self.faces: dict[str, dict] = {}
        if self.path.exists():
            try:
                self.faces = json.loads(self.path.read_text())["faces"]
            except (ValueError, KeyError, TypeError):
                raise TourError(f"{self.path}: the bake manifest is damaged; delete it "
                                "(or use --force) to render everything again") from None

    def done(self, node: str, face: str, settings: str, files: list[Path]) -> bool:
        """True when this face was written with these settings and every one
        of its files is present and intact."""
        entry = self.faces.get(f"{node}/{face}")
        if not entry or entry.get("settings") != settings:
            return False
        recorded = entry.get("files", {})
        for f in files:
            rel = self._relative(f)
            if rel not in recorded or not f.exists() or file_digest(f) != recorded[rel]:
                return False
        return True

    def record(self, node: str, face: str, settings: str, files: list[Path]) -> None:
        """Note a face as done (after its files are renamed into place)."""
        self.faces[f"{node}/{face}"] = {
            "settings": settings,
            "files": {self._relative(f): file_digest(f) for f in files}}
        self.save()

    def forget_nodes(self, keep: set[str], nodes_folder: Path) -> None:
        """Delete the faces of nodes an earlier bake made that are not in
        ``keep`` (the grid moved), so the folder holds only this tour."""
        gone = [k for k in self.faces if k.split("/")[0] not in keep]
        for key in gone:
            for rel in self.faces.pop(key).get("files", {}):
                (self.folder / rel).unlink(missing_ok=True)
        for folder in {k.split("/")[0] for k in gone}:
            d = Path(nodes_folder) / folder
            if d.is_dir() and not any(d.iterdir()):
                d.rmdir()
        if gone:
            self.save()

    def _relative(self, file) -> str:
        return Path(os.path.relpath(Path(file).resolve(), self.folder.resolve())).as_posix()

    def save(self) -> None:
        text = json.dumps({"faces": self.faces}, indent=1, sort_keys=True)
        write_atomic(self.path, text.encode())
