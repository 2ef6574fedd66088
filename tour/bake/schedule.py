"""Where node jobs run: a local process pool (spawned, so each worker opens
its own renderer and GL context) or an existing Dask distributed cluster.
Both yield results as they finish, in any order.

Renderers are closed (their temporary folders removed) when the jobs are
done, fail or are interrupted: SIGTERM is turned into KeyboardInterrupt in
the bake, and a terminated pool worker closes its renderer and exits."""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import signal
import threading
from typing import Iterable, Iterator

from ..errors import TourError
from ..renderers import scratch
from . import work
from .work import NodeJob, close_renderers, render_node


def run_local(jobs: list[NodeJob], workers: int | None = None) -> Iterator[dict]:
    """Render on ``workers`` local processes (default: all cores)."""
    workers = workers or os.cpu_count() or 1
    if workers < 1:
        raise TourError(f"--workers needs at least 1 process, not {workers}")
    if not jobs:
        return
    with _sigterm_interrupts():
        if workers == 1:
            try:
                for job in jobs:
                    yield render_node(job)
            finally:
                close_renderers()
            return
        ctx = multiprocessing.get_context("spawn")
        procs = min(workers, len(jobs))
        with _sigint_ignored():  # inherited: the workers start deaf to Ctrl-C
            pool = ctx.Pool(procs, initializer=_start_worker)
        # on an error or interrupt, leaving the block terminates the workers
        with pool:
            yield from pool.imap_unordered(render_node, jobs, chunksize=1)
            pool.close()  # done: let the workers exit on their own
            pool.join()


def _start_worker() -> None:
    """Each worker renders with one thread, so K workers keep K cores busy
    without fighting over them: Mesa's llvmpipe would start a rendering
    thread per core in every process (LP_NUM_THREADS, read when the first GL
    context is made, which is later, in the worker's first job; a value the
    user set is kept), and POV-Ray a thread per core per render (work.THREADS).
    Terminated, the worker removes its renderer's temporary folder first."""
    os.environ.setdefault("LP_NUM_THREADS", "1")
    work.THREADS = 1
    signal.signal(signal.SIGTERM, _exit)


def _exit(signum, frame):
    # not SystemExit: raised inside a __del__ it would be ignored, and the
    # worker would wait for tasks forever while the pool waits for it
    scratch.close_all()
    os._exit(128 + signum)


def _interrupt(signum, frame):
    raise KeyboardInterrupt


@contextlib.contextmanager
def _sigterm_interrupts():
    """SIGTERM as KeyboardInterrupt while jobs run, so cleanup code runs."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    old = signal.signal(signal.SIGTERM, _interrupt)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, old)


@contextlib.contextmanager
def _sigint_ignored():
    """Ctrl-C ignored while the pool's workers start. A terminal sends it to
    the whole process group; a worker that took it would print its own
    traceback. Ignored at their start, Python leaves it ignored in them, and
    the bake alone answers it, terminating them (SIGTERM: they clean up)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    old = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, old)


def run_dask(jobs: list[NodeJob], address) -> Iterator[dict]:
    """Send the same jobs to a Dask cluster at ``address`` (or a Client)."""
    try:
        from distributed import Client, as_completed
    except ImportError:
        from ..extras import install

        raise TourError(f"--scheduler needs Dask: {install('dask')}") from None
    if not jobs:
        return
    own = not isinstance(address, Client)
    try:
        client = Client(address, timeout="20s") if own else address
    except OSError as e:
        raise TourError(f"cannot reach the Dask scheduler at {address} ({e}); "
                        "check the address and that the scheduler runs") from None
    except ValueError as e:  # Dask's words for an address it cannot parse
        raise TourError(f"--scheduler {address}: not a Dask scheduler address ({e}); "
                        "give one like tcp://host:8786") from None
    try:
        with _sigterm_interrupts():
            futures = client.map(render_node, jobs, pure=False)
            for future in as_completed(futures):
                yield future.result()
    finally:
        with contextlib.suppress(Exception):
            client.run(close_renderers)  # the workers' temporary folders
        if own:
            client.close()


def run(jobs: list[NodeJob], workers: int | None = None, scheduler=None) -> Iterable[dict]:
    """Results of all jobs, from Dask when ``scheduler`` is given."""
    return run_dask(jobs, scheduler) if scheduler else run_local(jobs, workers)
