"""The bake manifest: for each face, the settings it was rendered with and
the hash of the file written, so a re-run redoes only what is missing,
changed or damaged.

The manifest is JSON in the output folder, rewritten atomically after every
face. A face counts as done when its entry's settings equal the current ones
and the file on disk still has the recorded SHA-256. The manifest is also
the list of what a bake may delete: only files it recorded writing, inside
the output, and only while they still hold what was written; an entry that
names anything else is refused, never followed.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import stat
from pathlib import Path

from .. import geometry as g
from ..atomic import is_temporary, write_atomic
from ..errors import TourError
from ..outputs import inside
from ..schema import id_problem

NAME = "manifest.json"
#: a face's files: its colour (.jpg, .hdr) and its depth (.depth.exr)
_FILE = re.compile(r"nodes/([^/]+)/([a-z]{2})(?:\.[a-z]{3}|\.depth\.exr)")
#: an object node's frame (row_column), under objects/ID/ (see tour.bake.objects)
_FRAME_FILE = re.compile(r"objects/([^/]+)/([0-9]{1,4}_[0-9]{1,4})\.[a-z]{3}")
_FRAME_NAME = re.compile(r"[0-9]{1,4}_[0-9]{1,4}")
_DIGEST = re.compile(r"[0-9a-f]{64}")
#: Temporaries of bakes before the mark (``tour.atomic.MARK``): named after
#: the faces, plans and manifest they were to become.
_UNMARKED = re.compile(r"\.((px|nx|py|ny|pz|nz)\.(jpg|hdr)\.[a-z0-9_]{8}\.\3"
                       r"|[A-Za-z0-9][A-Za-z0-9_.-]*\.png\.[a-z0-9_]{8}\.png"
                       r"|manifest\.json\.[a-z0-9_]{8}\.tmp)")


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
    """Delete the temporary files a killed bake left behind in the output
    (recognised by name, see ``tour.atomic.is_temporary``; the user's own
    hidden files such as ``.gitkeep`` stay); returns how many."""
    folder = Path(folder)
    stale = [folder / name for name in _listing(folder)]
    for sub in ("nodes", "plans"):
        top = folder / sub
        if top.is_dir() and not top.is_symlink():
            for where, dirs, names in os.walk(top):  # does not follow links
                stale += [Path(where, n) for n in names]
    stale = [p for p in stale if (is_temporary(p.name) or _UNMARKED.fullmatch(p.name))
             and _regular(p)]
    for p in stale:
        inside(folder, p)
        p.unlink(missing_ok=True)
    return len(stale)


def _listing(folder: Path) -> list[str]:
    try:
        return os.listdir(folder)
    except OSError:
        return []


def _regular(p: Path) -> bool:
    try:
        return stat.S_ISREG(os.lstat(p).st_mode)
    except OSError:
        return False


class Manifest:
    """Face records of one output folder: ``"node/face" -> {"settings": key,
    "files": {relative path: sha256}}`` (a JPEG, an HDR for HDR back-ends, and
    the depth face when the bake makes depth).
    ``ignore_damaged`` (``--force``) starts afresh from a manifest that cannot
    be used instead of refusing it."""

    def __init__(self, folder, ignore_damaged: bool = False):
        self.folder = Path(folder)
        self.path = self.folder / NAME
        self.faces: dict[str, dict] = {}
        if self.path.exists():
            try:
                self.faces = self._checked(self.path.read_bytes())
            except TourError:
                if not ignore_damaged:
                    raise

    def _checked(self, data: bytes) -> dict:
        """The face records of a manifest's bytes, each proved to be of our
        shape and to name only face files inside the output."""
        try:
            faces = json.loads(data)["faces"]
        except (ValueError, KeyError, TypeError, RecursionError):
            raise self._damaged("it is not the JSON tour bake writes") from None
        if not isinstance(faces, dict):
            raise self._damaged("'faces' is not a mapping")
        for key, entry in faces.items():
            node, _, face = key.partition("/")
            frame = _FRAME_NAME.fullmatch(face) is not None
            if id_problem(node) or not (face in g.FACES or frame):
                raise self._damaged(f"the entry {_short(key)} is not a node/face")
            if (not isinstance(entry, dict) or not isinstance(entry.get("settings"), str)
                    or not isinstance(entry.get("files"), dict)):
                raise self._damaged(f"the entry {_short(key)} is not of settings and files")
            for rel, digest in entry["files"].items():
                pattern = _FRAME_FILE if frame else _FILE
                m = pattern.fullmatch(rel) if isinstance(rel, str) else None
                if m is None or m.groups() != (node, face):
                    raise self._damaged(f"the entry {_short(key)} names {_short(rel)}, not a "
                                        f"face of that node inside {self.folder}")
                if not isinstance(digest, str) or not _DIGEST.fullmatch(digest):
                    raise self._damaged(f"the entry {_short(key)} has no file hash")
        return faces

    def _damaged(self, why: str) -> TourError:
        return TourError(f"{self.path}: the bake manifest is damaged or was not written by "
                         f"tour bake ({why}); nothing it names is followed: delete it, or "
                         "use --force to render everything again")

    def done(self, node: str, face: str, settings: str, files: list[Path]) -> bool:
        """True when this face was written with these settings and every one
        of its files is present and intact."""
        entry = self.faces.get(f"{node}/{face}")
        if not entry or entry.get("settings") != settings:
            return False
        return _intact(files, entry.get("files", {}), self.relative)

    def adopt(self, node: str, face: str, settings: str, files: list[Path],
              logged: tuple[str, dict] | None) -> bool:
        """Record a face the bake log says was written with these settings
        (a bake killed after renaming it into place and logging it, before
        the manifest noted it), when its files still have the logged hashes."""
        if logged is None or logged[0] != settings:
            return False
        if not _intact(files, logged[1], self.relative):
            return False
        self.record(node, face, settings, files, logged[1])
        return True

    def record(self, node: str, face: str, settings: str, files: list[Path],
               digests: dict | None = None) -> None:
        """Note a face as done (after its files are renamed into place);
        ``digests`` by relative path, when the caller has them already."""
        digests = digests or {}
        files = {(rel := self.relative(f)): digests.get(rel) or file_digest(f) for f in files}
        old = self.faces.get(f"{node}/{face}", {}).get("files", {})
        self.faces[f"{node}/{face}"] = {"settings": settings, "files": files}
        self.save()
        # a file the face had and has no more (its depth, baked now with
        # --no-depth) goes, if it still holds what was recorded
        self._remove({rel: d for rel, d in old.items() if rel not in files})

    def forget_nodes(self, keep: set[str]) -> None:
        """Delete the faces of nodes an earlier bake made that are not in
        ``keep`` (the grid moved), so the folder holds only this tour. Only
        files still holding what was recorded go; a file changed since is
        the user's and stays."""
        gone = [k for k in self.faces if k.split("/")[0] not in keep
                and k.split("/")[1] in g.FACES]  # object frames: see forget_frames
        for key in gone:
            self._remove(self.faces.pop(key).get("files", {}))
        for node in {k.split("/")[0] for k in gone}:
            d = self.folder / "nodes" / node
            if d.is_dir() and not d.is_symlink() and not any(d.iterdir()):
                inside(self.folder, d)
                d.rmdir()
        if gone:
            self.save()

    def _remove(self, recorded: dict) -> None:
        """Delete recorded files (relative path: sha256) that still hold what
        was recorded; a file changed since is the user's and stays."""
        for rel, digest in recorded.items():
            path = self.folder / rel
            inside(self.folder, path)
            if _regular(path) and file_digest(path) == digest:
                path.unlink()

    def forget_frames(self, node: str, keep: set[str]) -> None:
        """Delete the frames an earlier bake of object ``node`` made that are
        not in ``keep`` (the grid changed); as forget_nodes, only files still
        holding what was recorded."""
        gone = [k for k in self.faces if k.split("/")[0] == node
                and k.split("/")[1] not in g.FACES and k.split("/")[1] not in keep]
        for key in gone:
            self._remove(self.faces.pop(key).get("files", {}))
        if gone:
            self.save()

    def relative(self, file) -> str:
        """A file's path as the manifest names it: relative to the output, with /."""
        return Path(os.path.relpath(Path(file).resolve(), self.folder.resolve())).as_posix()

    def save(self) -> None:
        text = json.dumps({"faces": self.faces}, indent=1, sort_keys=True)
        try:
            write_atomic(self.path, text.encode())
        except OSError as e:  # a write error names no file; this one is worth naming
            raise OSError(e.errno, e.strerror, e.filename or str(self.path)) from None


def _intact(files: list[Path], recorded: dict, relative) -> bool:
    for f in files:
        rel = relative(f)
        if rel not in recorded or not f.exists() or file_digest(f) != recorded[rel]:
            return False
    return True


def _short(value) -> str:
    text = str(value)
    return repr(text if len(text) <= 40 else text[:37] + "...")
