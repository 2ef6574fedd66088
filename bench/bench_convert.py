"""Equirect 4096×2048 ⇄ six 1024² faces: tour against py360convert, same run.

    python bench/bench_convert.py [--repeat 30]

Both libraries get the same uint8 RGB image and bilinear sampling; both cache
their sampling maps, so the first call of each, with every cache cleared, is
reported apart ("cold") and the figure compared is the median of the warm
calls. Warm calls alternate between the two libraries so that load from other
processes on this shared machine falls on both alike. py360convert uses
OpenCV when it is installed, its fastest path, as it is here.
"""

import argparse
import functools
import inspect
import os
import statistics
import sys
import time

import cv2
import numpy as np
import py360convert

from machine import describe  # bench/ is on the path: the script's own folder

import tour.atlas
import tour.cubemap
import tour.facewise
from tour import CubeMap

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


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=30)
    a = ap.parse_args()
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


if __name__ == "__main__":
    main()
