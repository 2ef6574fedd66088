"""Equirect 4096×2048 ⇄ six 1024² faces: tour against py360convert, same run;
then `tour convert` of a 2048² HDR cube to an 8-bit cross and panorama, and
`tour info` on a node of those faces.

    python bench/bench_convert.py [--repeat 30] [--hdr-only]

Both libraries get the same uint8 RGB image and bilinear sampling; both cache
their sampling maps, so the first call of each, with every cache cleared, is
reported apart ("cold") and the figure compared is the median of the warm
calls. Warm calls alternate between the two libraries so that load from other
processes on this shared machine falls on both alike. py360convert uses
OpenCV when it is installed, its fastest path, as it is here.

The HDR cases run the command line in a child process (reading six Radiance
faces, tone mapping, encoding the PNG) and report its wall and CPU time and
peak memory beside the figures issue 9 measured before the change.
"""

import argparse
import functools
import inspect
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import cv2
import numpy as np
import py360convert

from machine import describe  # bench/ is on the path: the script's own folder

import tour.atlas
import tour.cubemap
import tour.facewise
from tour import CubeMap, images
from tour import geometry as g

# py360convert's dict keys for our faces (see tour.conventions).
PY360 = {"F": "py", "R": "px", "B": "ny", "L": "nx", "U": "pz", "D": "nz"}


def clear_caches(*modules):
    """Empty every functools cache of these modules, their classes' included."""
    for module in modules:
        for obj in vars(module).values():
            members = vars(obj).values() if inspect.isclass(obj) else [obj]
            for m in members:
                m = getattr(m, "__func__", m)
                if isinstance(m, functools._lru_cache_wrapper):
                    m.cache_clear()


def cold(fn, *modules):
    clear_caches(*modules)
    t = time.perf_counter()
    fn()
    return time.perf_counter() - t


def warm(fns, repeat):
    """Median and minimum wall seconds, and median CPU seconds (all threads),
    of each function, called in turn."""
    times = [([], []) for _ in fns]
    for _ in range(repeat):
        for fn, (wall, cpu) in zip(fns, times):
            t, c = time.perf_counter(), time.process_time()
            fn()
            wall.append(time.perf_counter() - t)
            cpu.append(time.process_time() - c)
    return [(statistics.median(w), min(w), statistics.median(c)) for w, c in times]


def photo_like(w, h):
    """A panorama with gradients, edges and fine texture (random noise would
    make both libraries equally cache-hostile, which no photograph is)."""
    rng = np.random.default_rng(1)
    y, x = np.mgrid[0:h, 0:w].astype(np.float32)
    img = np.stack([128 + 100 * np.sin(x / 97), 128 + 100 * np.cos(y / 53),
                    128 + 60 * np.sin((x + y) / 31)], -1)
    img += rng.normal(0, 12, img.shape)
    return np.clip(img, 0, 255).astype(np.uint8)


#: `tour convert` of six 2048² .hdr faces: (output, what, previous seconds,
#: previous peak MB or None): the figures issue 9 measured, then those of the
#: code before tour.png (Pillow's PNG encoder at level 6).
HDR_CASES = [("out.cross.png", "HDR cube → 8-bit cross", [((19, 19), 3400), ((4.99, 4.99), 758)]),
             ("out.png", "HDR cube → 8192×4096 PNG", [((27, 36), None), ((9.6, 9.6), 1270)])]


def hdr_faces(folder: Path, n: int = 2048) -> str:
    """Six n² Radiance faces of a sky with a sun; returns their {face} pattern."""
    y, x = np.mgrid[0:n, 0:n].astype(np.float32)
    for i, f in enumerate(g.FACES):
        a = np.stack([0.5 + 0.4 * np.sin(x / 97 + i), 0.5 + 0.4 * np.cos(y / 53),
                      0.3 + 0.2 * np.sin((x + y) / 31)], -1) * np.float32(2.0 ** (i - 2))
        if f == "pz":
            a[n // 2:n // 2 + 8, n // 2:n // 2 + 8] = 5e4
        images.write_image(folder / f"sky_{f}.hdr", a)
    return str(folder / "sky_{face}.hdr")


#: Run in the child before tour's command line: at exit it writes its own
#: peak resident memory (VmHWM, of the process as it runs after exec; the
#: rusage ru_maxrss of a child also counts the parent's pages it was forked
#: with, this script's included) to the file named by the first argument.
_PEAK = ("import atexit, sys\n"
         "def peak(path=sys.argv.pop(1)):\n"
         "    line = next(l for l in open('/proc/self/status') if l.startswith('VmHWM'))\n"
         "    open(path, 'w').write(line.split()[1])\n"
         "atexit.register(peak)\n"
         "from tour.cli import main\n"
         "sys.exit(main(sys.argv[1:]))\n")


def run_measured(args, quiet: bool = False) -> tuple[float, float, float]:
    """Wall seconds, CPU seconds and peak resident MB of one child process
    running ``tour ARGS`` (its output thrown away if ``quiet``)."""
    with tempfile.NamedTemporaryFile("r", suffix=".peak") as peak:
        t = time.perf_counter()
        child = subprocess.Popen([sys.executable, "-c", _PEAK, peak.name, *args],
                                 stdout=subprocess.DEVNULL if quiet else None)
        _, status, usage = os.wait4(child.pid, 0)
        wall = time.perf_counter() - t
        if os.waitstatus_to_exitcode(status):
            raise SystemExit(f"tour {' '.join(args)} failed with {os.waitstatus_to_exitcode(status)}")
        return wall, usage.ru_utime + usage.ru_stime, int(peak.read()) / 1024


def _against(wall: float, peak: float, seconds: tuple, mb) -> str:
    """'19 s: 2.6× faster, 3400 MB: 5.8× less' for one previous figure."""
    lo, hi = seconds
    before = f"{lo:g} s" if lo == hi else f"{lo:g}–{hi:g} s"
    ratio = f"{lo / wall:.1f}×" if lo == hi else f"{lo / wall:.1f}–{hi / wall:.1f}×"
    memory = f", {mb} MB: {mb / peak:.1f}× less" if mb else ""
    return f"{before}: {ratio} faster{memory}"


def bench_hdr() -> None:
    print(f"load average before: {', '.join(f'{v:.2f}' for v in os.getloadavg())}")
    print(f"{'tour convert':26} {'wall s':>7} {'cpu s':>6} {'peak MB':>8}   "
          "previous: issue 9; before tour.png")
    with tempfile.TemporaryDirectory(prefix="bench-hdr-") as tmp:
        source = hdr_faces(Path(tmp))
        for out, what, previous in HDR_CASES:
            wall, cpu, peak = run_measured(["convert", source, "-o", str(Path(tmp) / out)])
            print(f"{what:26} {wall:7.2f} {cpu:6.2f} {peak:8.0f}   "
                  + "; ".join(_against(wall, peak, *p) for p in previous))
        # `tour info` reads the faces' headers for their size, not the faces
        tour = Path(tmp) / "sky.yaml"
        tour.write_text(f"name: sky\nstart: a\nnodes:\n- id: a\n  position: [0, 0]\n"
                        f"  faces: {source}\n")
        wall, cpu, peak = run_measured(["info", str(tour)], quiet=True)
        print(f"{'tour info, HDR node':26} {wall:7.2f} {cpu:6.2f} {peak:8.0f}   "
              + _against(wall, peak, (2.5, 2.5), 455) + " (target 0.3 s)")
    print(f"load average after: {', '.join(f'{v:.2f}' for v in os.getloadavg())} "
          f"(shared machine: wall time grows with load, CPU time much less)")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=30)
    ap.add_argument("--hdr-only", action="store_true", help="only the HDR convert cases")
    a = ap.parse_args()
    if a.hdr_only:
        print(f"machine: {describe()}")
        bench_hdr()
        return
    eq = photo_like(4096, 2048)
    cube = CubeMap.from_equirect(eq, 1024)
    faces = {f: np.ascontiguousarray(a) for f, a in cube.faces.items()}
    theirs = {k: faces[v] for k, v in PY360.items()}

    # py360convert's fastest cube format: "list" skips its dict and dice
    # rearrangements (checked: dict, dice and horizon are each slower).
    as_list = [theirs[k] for k in "FRBLUD"]
    rows = [
        ("equirect → cube",
         lambda: CubeMap.from_equirect(eq, 1024),
         lambda: py360convert.e2c(eq, 1024, mode="bilinear", cube_format="list")),
        ("cube → equirect",
         lambda: CubeMap(faces).to_equirect(4096),
         lambda: py360convert.c2e(as_list, 2048, 4096, mode="bilinear", cube_format="list")),
    ]
    print(f"machine: {describe()}")
    print(f"opencv {cv2.__version__} ({cv2.getNumThreads()} threads), "
          f"py360convert {getattr(py360convert, '__version__', '?')}, numpy {np.__version__}")
    ours_m = (tour.cubemap, tour.atlas, tour.facewise)
    theirs_m = [m for name, m in sys.modules.items() if name.startswith("py360convert")]
    print(f"{'conversion':18} {'tour ms':>9} {'py360 ms':>9} {'ratio':>6}   (median warm, "
          "alternating; fastest; CPU time of all threads; cold first call, caches cleared)")
    for name, ours, other in rows:
        oc, pc = cold(ours, *ours_m), cold(other, *theirs_m)
        (om, omin, ocpu), (pm, pmin, pcpu) = warm([ours, other], a.repeat)
        print(f"{name:18} {1e3 * om:9.1f} {1e3 * pm:9.1f} {pm / om:5.1f}×   "
              f"(min {1e3 * omin:.1f} vs {1e3 * pmin:.1f} ms {pmin / omin:.1f}×; "
              f"cpu {1e3 * ocpu:.0f} vs {1e3 * pcpu:.0f} ms {pcpu / ocpu:.1f}×; "
              f"cold {1e3 * oc:.0f} vs {1e3 * pc:.0f} ms)")
    print(f"load average after: {', '.join(f'{v:.2f}' for v in os.getloadavg())}")
    bench_hdr()


if __name__ == "__main__":
    main()
