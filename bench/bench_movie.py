"""A 1920×1080, 300-frame 360° pan written to MP4: `tour movie` against the
same frames made with py360convert's perspective function (e2p, from the
node's equirectangular panorama) and the same encoder, in the same run.

    python bench/bench_movie.py [--tour tours/house.yaml] [--node ID] [--frames 300]
"""

import argparse
import tempfile
import time
from pathlib import Path

import py360convert

from machine import describe  # bench/ is on the path: the script's own folder

import tour
from tour import geometry as g
from tour.export.video import open_writer

ROOT = Path(__file__).resolve().parent.parent


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tour", default=str(ROOT / "tours" / "house.yaml"))
    ap.add_argument("--node")
    ap.add_argument("--frames", type=int, default=300)
    ap.add_argument("--fps", type=float, default=30.0)
    a = ap.parse_args()
    size = (1920, 1080)
    t = tour.load(a.tour)
    node = a.node or t.start
    fov = 90.0
    seconds = a.frames / a.fps
    print(f"machine: {describe()}")
    with tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        tour.movie(t, Path(tmp) / "ours.mp4", node=node, seconds=seconds, fps=a.fps,
                   size=size, view={"yaw": 0, "pitch": 0, "fov": fov})
        ours = time.perf_counter() - start

        cube = t.node(node).load_cube()
        start = time.perf_counter()
        pano = cube.to_equirect(4 * cube.size)
        hfov = g.horizontal_fov(fov, *size)
        with open_writer(Path(tmp) / "theirs.mp4", size, a.fps) as w:
            for k in range(a.frames):
                yaw = 360.0 * k / a.frames
                frame = py360convert.e2p(pano, fov_deg=(hfov, fov), u_deg=yaw, v_deg=0,
                                         out_hw=(size[1], size[0]), mode="bilinear")
                w.write(frame)
        theirs = time.perf_counter() - start
    print(f"{a.frames} frames {size[0]}×{size[1]} → MP4 (H.264, same encoder settings), "
          f"node {node} of {a.tour}, faces {cube.size}²")
    print(f"tour movie:         {ours:6.1f} s  ({a.frames / ours:5.1f} frames/s)")
    print(f"py360convert e2p:   {theirs:6.1f} s  ({a.frames / theirs:5.1f} frames/s)")
    print(f"ratio:              {theirs / ours:6.1f}×   (target: ours ≤ 30 s)")


if __name__ == "__main__":
    main()
