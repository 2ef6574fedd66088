"""Where node jobs run: a local process pool (spawned, so each worker opens
its own renderer and GL context) or an existing Dask distributed cluster.
Both yield results as they finish, in any order."""

from __future__ import annotations

import multiprocessing
import os
from typing import Iterable, Iterator

from ..errors import TourError
from .work import NodeJob, render_node


def run_local(jobs: list[NodeJob], workers: int | None = None) -> Iterator[dict]:
    """Render on ``workers`` local processes (default: all cores)."""
    workers = workers or os.cpu_count() or 1
    if workers < 1:
        raise TourError(f"--workers needs at least 1 process, not {workers}")
    if not jobs:
        return
    if workers == 1:
        for job in jobs:
            yield render_node(job)
        return
    ctx = multiprocessing.get_context("spawn")
    procs = min(workers, len(jobs))
    threads = max(1, (os.cpu_count() or 1) // procs)
    with ctx.Pool(procs, initializer=_share_cores, initargs=(threads,)) as pool:
        yield from pool.imap_unordered(render_node, jobs, chunksize=1)


def _share_cores(threads: int) -> None:
    """Mesa's llvmpipe starts a rendering thread per core in every process;
    with several workers, give each its share (unless the user chose)."""
    os.environ.setdefault("LP_NUM_THREADS", str(threads))


def run_dask(jobs: list[NodeJob], address) -> Iterator[dict]:
    """Send the same jobs to a Dask cluster at ``address`` (or a Client)."""
    try:
        from distributed import Client, as_completed
    except ImportError:
        raise TourError("--scheduler needs Dask: pip install 'tour[dask]'") from None
    if not jobs:
        return
    own = not isinstance(address, Client)
    try:
        client = Client(address, timeout="20s") if own else address
    except OSError as e:
        raise TourError(f"cannot reach the Dask scheduler at {address} ({e}); "
                        "check the address and that the scheduler runs") from None
    try:
        futures = client.map(render_node, jobs, pure=False)
        for future in as_completed(futures):
            yield future.result()
    finally:
        if own:
            client.close()


def run(jobs: list[NodeJob], workers: int | None = None, scheduler=None) -> Iterable[dict]:
    """Results of all jobs, from Dask when ``scheduler`` is given."""
    return run_dask(jobs, scheduler) if scheduler else run_local(jobs, workers)
