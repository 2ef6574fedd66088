"""Decoded faces of the nodes near you, ready before you jump.

A FaceCache decodes nodes in a background thread pool (Pillow and OpenCV
release the GIL) into display pyramids, and keeps them within a byte budget,
evicting the least recently used. The decoder threads run at a lower
priority than the window's, so on a busy machine the frames come first. A node not yet decoded can be shown at once
from a quick low-resolution decode (JPEG draft mode decodes at 1/8 scale).
"""

from __future__ import annotations

import sys
import threading
from collections import OrderedDict
from concurrent.futures import Future, ThreadPoolExecutor
from typing import Callable

from ..cubemap import CubeMap
from ..errors import TourError
from .skybox import Pyramid


def return_large_buffers(threshold: int = 1 << 20) -> None:
    """Have glibc give freed face buffers back to the system at once.

    glibc raises its mmap threshold each time a large block is freed, after
    which face-sized arrays come from the heap, where evicted ones leave holes
    that decoder threads fragment: resident memory then creeps past the cache
    budget over a long tour. A fixed threshold (which also stops the raising)
    keeps every buffer over 1 MB mapped on its own. Elsewhere: a no-op.
    """
    import ctypes
    import ctypes.util

    name = ctypes.util.find_library("c")
    try:
        libc = ctypes.CDLL(name) if name else None
        if libc is not None and hasattr(libc, "mallopt"):
            libc.mallopt(-3, threshold)  # M_MMAP_THRESHOLD
    except OSError:
        pass


#: Longest a held decode waits for the frame it gives way to, seconds.
HOLD_SECONDS = 0.25


#: Bytes of quick previews kept, decoded in the background for every node
#: (the demo house's 33 nodes take 13 MB): a jump anywhere, from the menu or
#: the plan, finds its first picture ready instead of decoding it first.
PREVIEW_BYTES = 32 * 2**20


#: Default --cache-mb: the demo house holds a node and up to eight
#: neighbours of 1024² faces (25 MB a pyramid), 230 MB; 256 keeps them all
#: decoded, and no more than that at rest.
DEFAULT_CACHE_MB = 256


def texture_mb(cache_mb: int) -> int:
    """The texture pool's budget beside a cache: the node shown at full
    resolution and its neighbours' preloads at the level below (a quarter
    each) take about a quarter of what the cache holds."""
    return max(32, cache_mb // 4)


#: How much nicer than the window's threads a decoder thread runs: at nice 5
#: the kernel gives it a third of a nice-0 thread's share, so under load the
#: frames come first and a full decode still lands (at 10, a tenth: seconds).
DECODER_NICENESS = 5


def background_priority() -> None:
    """Lower the calling thread's priority by DECODER_NICENESS (Linux: a
    thread's nice value is its own). A decode that waits costs a later full
    resolution; a frame that waits is a stutter while turning. Elsewhere, or
    if refused: nothing."""
    import os

    if not sys.platform.startswith("linux"):
        return
    try:
        tid = threading.get_native_id()
        os.setpriority(os.PRIO_PROCESS, tid, os.getpriority(os.PRIO_PROCESS, tid) + DECODER_NICENESS)
    except OSError:
        pass


class FaceCache:
    """Pyramids by node id within ``budget`` bytes.

    ``load(node_id)`` returns the node's CubeMap (it may raise TourError or
    OSError); ``preview(node_id)`` returns a small CubeMap quickly, or None
    when the node's files allow no quick decode.
    """

    def __init__(self, load: Callable[[str], CubeMap], budget: int,
                 preview: Callable[[str], CubeMap | None] | None = None, workers: int = 2):
        self._load, self._preview = load, preview
        self.budget = int(budget)
        self._ready: OrderedDict[str, Pyramid] = OrderedDict()
        self._pending: dict[str, Future] = {}
        self._errors: dict[str, str] = {}
        self._lock = threading.Lock()
        self._pool = ThreadPoolExecutor(max_workers=workers, thread_name_prefix="tour-decode",
                                        initializer=background_priority)
        self.pinned: set[str] = set()
        self._previews: dict[str, Pyramid] = {}
        self._closed = False
        self._go = threading.Event()    # cleared by hold: decodes wait for release
        self._go.set()
        return_large_buffers()

    # --- queries ----------------------------------------------------------

    def get(self, node_id: str) -> Pyramid | None:
        """The full-resolution pyramid if decoded (marks it recently used)."""
        with self._lock:
            p = self._ready.get(node_id)
            if p is not None:
                self._ready.move_to_end(node_id)
            return p

    def error(self, node_id: str) -> str | None:
        """Why the node failed to decode, if it did."""
        with self._lock:
            return self._errors.get(node_id)

    @property
    def nbytes(self) -> int:
        with self._lock:
            return sum(p.nbytes for p in self._ready.values())

    @property
    def decoding(self) -> int:
        """How many decodes are queued or running."""
        with self._lock:
            return len(self._pending)

    def ids(self) -> list[str]:
        with self._lock:
            return list(self._ready)

    # --- work -------------------------------------------------------------

    def fetch(self, node_id: str) -> Future:
        """Start decoding a node in the background (once); a future of its pyramid."""
        with self._lock:
            if node_id in self._ready:
                f: Future = Future()
                f.set_result(self._ready[node_id])
                return f
            if node_id in self._pending:
                return self._pending[node_id]
            self._errors.pop(node_id, None)
            f = self._pool.submit(self._decode, node_id)
            self._pending[node_id] = f
            return f

    def load_now(self, node_id: str) -> Pyramid:
        """The full pyramid, decoding in the caller's time if needed (TourError on failure)."""
        p = self.get(node_id)
        if p is not None:
            return p
        self.release()                     # the caller waits for it: no reason to hold
        p = self.fetch(node_id).result()   # may be evicted already; the caller holds it
        if p is None:
            raise TourError(self.error(node_id) or f"node {node_id}: faces could not be decoded")
        return p

    def preview(self, node_id: str) -> Pyramid | None:
        """A quick low-resolution pyramid, or None (TourError if the files are bad)."""
        if self._preview is None:
            return None
        with self._lock:
            ready = self._previews.get(node_id)
        if ready is not None:
            return ready
        try:
            cube = self._preview(node_id)
        except (TourError, OSError, ValueError) as e:
            raise TourError(_message(node_id, e)) from None
        return None if cube is None else Pyramid(cube, preview=True)

    def prefetch(self, node_ids: list[str], fit: bool = True) -> None:
        """Decode these nodes in the background, in order, as many as fit the budget."""
        per_node = max((p.nbytes for p in list(self._ready.values())), default=0)
        room = len(node_ids) if not fit or not per_node else max(0, self.budget // per_node - 1)
        wanted = set(node_ids[:room])
        with self._lock:   # drop queued decodes nobody wants any more (not yet started)
            for node_id, f in list(self._pending.items()):
                if node_id not in wanted and node_id not in self.pinned and f.cancel():
                    del self._pending[node_id]
        for node_id in node_ids[:room]:
            if self.error(node_id) is None:
                self.fetch(node_id)

    def prefetch_previews(self, node_ids: list[str]) -> None:
        """Decode these nodes' quick previews in the background, in order,
        while they fit PREVIEW_BYTES (a node whose files fail is skipped:
        ``preview`` reports it when asked)."""
        if self._preview is not None:
            self._pool.submit(self._decode_previews, list(node_ids))

    def _decode_previews(self, node_ids: list[str]) -> None:
        total = 0
        for node_id in node_ids:
            self._go.wait(HOLD_SECONDS)
            if self._closed or total >= PREVIEW_BYTES:
                return
            try:
                cube = self._preview(node_id)
                pyramid = None if cube is None else Pyramid(cube, preview=True)
            except Exception:  # noqa: BLE001 - reported by preview() on a jump there
                continue
            if pyramid is not None and total + pyramid.nbytes <= PREVIEW_BYTES:
                total += pyramid.nbytes
                with self._lock:
                    self._previews[node_id] = pyramid

    def hold(self) -> None:
        """Have decodes wait before they start (at most HOLD_SECONDS) until
        ``release``: the viewer holds them while it draws a jump's first
        frame, which they would otherwise slow on a busy machine."""
        self._go.clear()

    def release(self) -> None:
        self._go.set()

    def close(self) -> None:
        self._closed = True
        self._go.set()
        self._pool.shutdown(wait=True, cancel_futures=True)

    def _decode(self, node_id: str) -> Pyramid | None:
        self._go.wait(HOLD_SECONDS)
        try:
            pyramid = Pyramid(self._load(node_id))
        except Exception as e:  # noqa: BLE001 - any failure is this node's, shown in the HUD
            # (a cv2.error or a bug must not leave a failed future pending for ever)
            with self._lock:
                self._errors[node_id] = _message(node_id, e)
                self._pending.pop(node_id, None)
            return None
        with self._lock:
            self._ready[node_id] = pyramid
            self._ready.move_to_end(node_id)
            self._pending.pop(node_id, None)
            self._evict()
        return pyramid

    def _evict(self) -> None:
        total = sum(p.nbytes for p in self._ready.values())
        for node_id in list(self._ready):
            if total <= self.budget:
                break
            if node_id in self.pinned or len(self._ready) == 1:
                continue
            total -= self._ready.pop(node_id).nbytes


def _message(node_id: str, e: Exception) -> str:
    text = str(e)
    return text if text.startswith("node ") else f"node {node_id}: {text}"


def tour_cache(tour, cache_mb: int, loader=None, preview=None) -> FaceCache:
    """A cache over a tour's nodes: faces read from their files (with JPEG
    previews) unless a ``loader`` (node id -> CubeMap) is given."""
    load = loader or (lambda nid: tour.nodes[nid].load_cube())
    if preview is None and loader is None:
        preview = lambda nid: jpeg_preview(tour.nodes[nid])  # noqa: E731
    return FaceCache(load, cache_mb * 2**20, preview=preview)


def jpeg_preview(node, scale: int = 8) -> CubeMap | None:
    """A node's six JPEG faces decoded at 1/scale with Pillow's draft mode
    (a few milliseconds for 2048² faces), or None when its faces are not six
    JPEG files (one layout image, PNG, HDR…): then the full decode comes first.

    Files are found as tour.faceio.load_cube finds them (list, ``{face}``
    pattern, folder with any naming) and turned to our convention."""
    import os
    from pathlib import Path

    import numpy as np
    from PIL import Image

    from .. import conventions, naming as namings

    src, convention = node.faces, node.convention
    if isinstance(src, (list, tuple)) and len(src) == 6:
        paths = dict(zip(("px", "nx", "py", "ny", "pz", "nz"), map(Path, src)))
    elif isinstance(src, (str, os.PathLike)) and "{face}" in os.fspath(src):
        n = namings.get(node.naming)
        paths = {k: Path(os.fspath(src).replace("{face}", name)) for k, name in zip(n.keys, n.names)}
        convention = convention or n.convention
    elif isinstance(src, (str, os.PathLike)) and Path(src).is_dir():
        n, paths = namings.detect(Path(src), node.naming, convention)
        convention = convention or n.convention
    else:
        return None
    if any(p.suffix.lower() not in (".jpg", ".jpeg") for p in paths.values()):
        return None
    faces = {}
    for key, path in paths.items():
        try:
            with Image.open(path) as im:
                n = im.size[0]
                im.draft("RGB", (max(1, n // scale), max(1, n // scale)))
                faces[key] = np.asarray(im.convert("RGB"))
        except OSError as e:
            raise TourError(f"{path}: cannot read this JPEG ({e}); re-export the face") from None
    return CubeMap(conventions.to_ours(faces, convention))
