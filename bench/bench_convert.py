"""Equirect 4096×2048 ⇄ six 1024² faces: tour against py360convert, same run.

    python bench/bench_convert.py [--repeat 15]

Both libraries get the same uint8 RGB image and bilinear sampling; both cache
their sampling maps, so the first call of each is reported apart ("cold") and
the figure compared is the median of the warm calls. py360convert uses OpenCV
when it is installed, its fastest path, as it is here.
"""

import argparse
import statistics
import sys
import time
from pathlib import Path

import cv2
import numpy as np
import py360convert

sys.path.insert(0, str(Path(__file__).resolve().parent))
from machine import describe  # noqa: E402

from tour import CubeMap  # noqa: E402

# py360convert's dict keys for our faces (see tour.conventions).
PY360 = {"F": "py", "R": "px", "B": "ny", "L": "nx", "U": "pz", "D": "nz"}


def timed(fn, repeat):
    t = time.perf_counter()
    fn()
    cold = time.perf_counter() - t
    warm = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        warm.append(time.perf_counter() - t)
    return cold, statistics.median(warm), min(warm)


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
    ap.add_argument("--repeat", type=int, default=15)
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
    print(f"{'conversion':18} {'tour ms':>9} {'py360 ms':>9} {'ratio':>6}   (median warm; cold first call)")
    for name, ours, other in rows:
        oc, om, _ = timed(ours, a.repeat)
        pc, pm, _ = timed(other, a.repeat)
        print(f"{name:18} {1e3 * om:9.1f} {1e3 * pm:9.1f} {pm / om:5.1f}×   "
              f"(cold: {1e3 * oc:.0f} vs {1e3 * pc:.0f} ms)")


if __name__ == "__main__":
    main()
