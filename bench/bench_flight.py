"""The fly transition's speed at 1280×720 with 1024² faces: frames per second
while flying beside the static view's (same views, same run), and the first
flight frame of a jump to a prefetched neighbour (target ≤ 50 ms).

    PYTHONPATH=. python bench/bench_flight.py [--quick] [--tour TOUR --pair A:B]

On the demo house when its nodes have depth, else on the traced box room of
tests/depth_rooms.py (1024² faces, 256² depth) written to a temporary folder.
bench_viewer.py runs it after its own figures.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

WINDOW = (1280, 720)
HOUSE = Path(__file__).resolve().parents[1] / "tours" / "house.yaml"


def _median_fps(frame, count: int) -> float:
    times = []
    for i in range(count):
        t = time.perf_counter()
        frame(i)
        times.append(time.perf_counter() - t)
    return 1.0 / statistics.median(times[1:])


def flight_figures(t, a: str, b: str, frames: int = 60, rounds: int = 5) -> dict:
    """fps flying a→b (the eye held at evenly spread fractions of the way),
    fps of the static view at the same angles, and the median ms from goto()
    to the first flight frame drawn, the neighbour decoded and prepared."""
    from tour.viewer import Viewer

    v = Viewer(t, size=WINDOW, offscreen=True, node=a, transition="fly")
    win = v.scene.window
    try:
        v.look(yaw=float(np.degrees(np.arctan2(*np.subtract(t.eye(b), t.eye(a))[:2]))))
        v.settle()
        v.render()

        def static(i):
            v.look(yaw=v.state.yaw + 0.5)
            v.render()
            win.WaitForCompletion()
        fps_static = _median_fps(static, frames)
        first = []
        for _ in range(rounds):
            for here, there in ((a, b), (b, a)):
                v.settle()
                v.cache.load_now(there)
                while v.idle():
                    pass
                v.render()
                s = time.perf_counter()
                v.goto(there)
                v.render()
                win.WaitForCompletion()
                first.append(time.perf_counter() - s)
        v.settle()
        v.goto(a)
        v.settle()
        v.flight.hold = 0.05
        v.goto(b)
        v.flight.hold = None
        v.settle()

        def flying(i):
            v.flight.paused = 0.05 + 0.9 * (i % 20) / 19
            v.look(yaw=v.state.yaw + 0.5)
            v.render()
            win.WaitForCompletion()
        fps_flying = _median_fps(flying, frames)
        v.flight.finish()
        return dict(static=fps_static, flying=fps_flying, first=1000 * statistics.median(first))
    finally:
        v.close()


def _room():
    from depth_rooms import room_tour

    folder = Path(tempfile.mkdtemp(prefix="bench-flight-"))
    return room_tour(folder, n=1024), ("a", "b")


def run(quick: bool = False, tour_path=None, pair=None) -> None:
    import tour

    where = "the demo house"
    t = tour.load(tour_path or HOUSE)
    if pair is None:
        a = t.start
        pair = (a, t.neighbours(a)[0]) if t.neighbours(a) else None
    if pair is None or any(t.nodes[n].depth is None for n in pair):
        path, pair = _room()
        t, where = tour.load(path), "the traced box room (the demo house has no depth yet)"
    f = flight_figures(t, *pair, frames=30 if quick else 90, rounds=2 if quick else 5)
    print(f"flight {pair[0]} → {pair[1]} on {where}, {WINDOW[0]}×{WINDOW[1]}, "
          f"{t.nodes[pair[0]].load_cube().size}² faces:")
    print(f"  fps static view {f['static']:.1f}, fps flying {f['flying']:.1f} "
          f"(flying/static {f['flying'] / f['static']:.2f}; target ≥ 30)")
    print(f"  first flight frame of a jump to a prefetched neighbour: {f['first']:.1f} ms "
          "(target ≤ 50 ms)")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--quick", action="store_true")
    p.add_argument("--tour")
    p.add_argument("--pair", help="A:B, two linked nodes with depth")
    a = p.parse_args(argv)
    run(a.quick, a.tour, tuple(a.pair.split(":")) if a.pair else None)
    return 0


if __name__ == "__main__":
    sys.exit(main())
