"""Object nodes: bake time per dollhouse frame of the FZK-Haus, against one
cube face of the same model, and the frame rate while turning the dollhouse
in the viewer, against turning at a cube node of the demo, in one run.

    PYTHONPATH=. python bench/bench_objects.py [--frames 12] [--size 1024x768]

Bakes a dollhouse (the ground floor cut at 2.2 m) of ``--frames`` frames
into a temporary copy of the demo tour, reads the seconds per frame from the
bake log (rendering only; the model's load is printed apart), then opens a
1280×720 offscreen viewer and steps round the dollhouse one frame per drawn
frame (each a decode, a compose and an upload: no frame is cached twice),
and turns at the start node by the same number of frames.
"""

from __future__ import annotations

import argparse
import shutil
import tempfile
import time
from pathlib import Path

from machine import describe  # bench/ is on the path: the script's own folder

import tour
from tour.bake.objects import bake_object
from tour.renderers.vtk import VTKRenderer

ROOT = Path(__file__).resolve().parents[1]
HOUSE = Path("/usr/share/assimp/models/IFC/AC14-FZK-Haus.ifc")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=12, help="columns baked (one row)")
    ap.add_argument("--size", default="1024x768")
    ap.add_argument("--turns", type=int, default=120, help="frames drawn while turning")
    a = ap.parse_args()
    w, h = (int(v) for v in a.size.split("x"))
    print("machine:", describe())
    with tempfile.TemporaryDirectory() as tmp:
        demo = Path(tmp)
        shutil.copytree(ROOT / "assets", demo / "assets")
        (demo / "tours").mkdir()
        shutil.copy(ROOT / "tours" / "house.yaml", demo / "tours")
        start = time.perf_counter()
        bake_object(HOUSE, demo / "assets" / "house", "dollhouse", columns=a.frames, rows=1,
                    tilt=(45, 45), size=(w, h), cut=2.2, up="y", workers=1,
                    tour_file=demo / "tours" / "house.yaml", progress=False)
        wall = time.perf_counter() - start
        log = (demo / "assets" / "house" / "bake.log").read_text().split("\n")
        seconds = [float(l.split()[3].rstrip("s")) for l in log if " dollhouse " in l]
        per_frame = sum(seconds) / len(seconds)
        print(f"dollhouse bake: {per_frame:.2f} s a {w}x{h} frame (rendering; {len(seconds)} "
              f"frames), {wall:.1f} s wall clock with the model's load")
        r = VTKRenderer(HOUSE, up="y")
        try:
            t0 = time.perf_counter()
            for face in ("px", "ny", "nx"):
                r.face((6.0, 5.0, 1.6), face, 1024)
            per_face = (time.perf_counter() - t0) / 3
        finally:
            r.close()
        print(f"a cube face of 1024² of the same model: {per_face:.2f} s "
              f"(a frame costs {per_frame / per_face:.2f}x a face)")
        t = tour.load(demo / "tours" / "house.yaml")
        v = tour.Viewer(t, size=(1280, 720), offscreen=True, node="dollhouse", transition="none")
        try:
            v.render()
            t0 = time.perf_counter()
            for _ in range(a.turns):
                v.press("Right")
                v.render()
            object_fps = a.turns / (time.perf_counter() - t0)
            v.goto(t.start)
            v.settle()
            v.render()
            t0 = time.perf_counter()
            for _ in range(a.turns):
                v.press("Right")
                v.render()
            cube_fps = a.turns / (time.perf_counter() - t0)
        finally:
            v.close()
        print(f"turning the dollhouse (1280x720, a new frame each draw, {a.frames} frames "
              f"cached): {object_fps:.1f} fps; turning at a cube node: {cube_fps:.1f} fps "
              f"({object_fps / cube_fps:.2f}x)")


if __name__ == "__main__":
    main()
