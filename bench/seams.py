"""Seam diagnosis on big faces: it reads only the faces' borders, so it costs
a small fraction of decoding the faces, which validate must do anyway.

Prints, per face size: decoding six PNG faces (tour.faceio.load_cube), the
seam diagnosis of a correct cube and of one with a turned face, and the
ratio decode / diagnose.

    PYTHONPATH=. python bench/seams.py [N ...]
"""

import os
import platform
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))

from scenes import photo_cube  # noqa: E402
from tour import seams  # noqa: E402
from tour.faceio import load_cube  # noqa: E402
from tours import write_faces  # noqa: E402


def best(f, repeat=3):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        out = f()
        times.append(time.perf_counter() - t)
    return min(times), out


def main(sizes):
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
          f"python {platform.python_version()}, numpy {np.__version__}")
    for n in sizes:
        cube = photo_cube(n)
        with tempfile.TemporaryDirectory() as d:
            write_faces(Path(d), faces=cube.faces)
            t_load, loaded = best(lambda: load_cube(d), 2)
        t_clean, found = best(lambda: seams.diagnose(loaded))
        assert found == [], found
        turned = dict(loaded.faces, py=np.rot90(loaded.faces["py"]))
        t_bad, found = best(lambda: seams.diagnose(turned))
        assert found == ["face py looks rotated by 90° counter-clockwise: turn it 90° clockwise"]
        print(f"N={n:5d}  decode six PNGs {t_load * 1e3:8.1f} ms   seams (correct cube) "
              f"{t_clean * 1e3:6.1f} ms   seams (turned face, 57 candidates) {t_bad * 1e3:6.1f} ms"
              f"   decode/seams {t_load / t_bad:5.1f}x")


if __name__ == "__main__":
    main([int(a) for a in sys.argv[1:]] or [256, 1024, 2048])
