"""The fly transition's speed at 1280×720 with 1024² faces: frames per second
while flying beside the static view's (same views, same run), and the first
flight frame of a jump to a prefetched neighbour (target ≤ 50 ms).

    PYTHONPATH=. python bench/bench_flight.py [--quick] [--tour TOUR --pair A:B]
    PYTHONPATH=. python bench/bench_flight.py --against /work/main [--rounds 3]

On the demo house when its nodes have depth, else on the traced box room of
tests/depth_rooms.py (1024² faces, 256² depth) written to a temporary folder.
Beside the wall-clock figures it prints the CPU time per frame (all the
process's threads, llvmpipe's included), which a loaded machine disturbs
less. ``--against DIR`` runs the same figures for the code in DIR (another
checkout) and for this one in turns, in child processes, and prints the
ratios: a comparison that holds on a loaded machine.
bench_viewer.py runs it after its own figures.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

WINDOW = (1280, 720)
HOUSE = Path(__file__).resolve().parents[1] / "tours" / "house.yaml"


def _median_fps(frame, count: int) -> tuple[float, float]:
    """Frames per second (wall clock) and CPU ms per frame, medians."""
    times, cpu = [], []
    for i in range(count):
        t, c = time.perf_counter(), time.process_time()
        frame(i)
        times.append(time.perf_counter() - t)
        cpu.append(time.process_time() - c)
    return 1.0 / statistics.median(times[1:]), 1000 * statistics.median(cpu[1:])


def flight_figures(t, a: str, b: str, frames: int = 60, rounds: int = 5) -> dict:
    """fps flying a→b (the eye held at evenly spread fractions of the way),
    fps of the static view at the same angles, and the median ms from goto()
    to the first flight frame drawn, the neighbour decoded and prepared;
    CPU ms per frame beside each."""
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
        fps_static, cpu_static = _median_fps(static, frames)
        first, first_cpu = [], []
        for _ in range(rounds):
            for here, there in ((a, b), (b, a)):
                v.settle()
                v.cache.load_now(there)
                while v.idle():
                    pass
                v.render()
                s, c = time.perf_counter(), time.process_time()
                v.goto(there)
                v.render()
                win.WaitForCompletion()
                first.append(time.perf_counter() - s)
                first_cpu.append(time.process_time() - c)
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
        fps_flying, cpu_flying = _median_fps(flying, frames)
        v.flight.finish()
        return dict(static=fps_static, flying=fps_flying, first=1000 * statistics.median(first),
                    cpu_static=cpu_static, cpu_flying=cpu_flying,
                    cpu_first=1000 * statistics.median(first_cpu))
    finally:
        v.close()


def _room():
    from depth_rooms import room_tour

    folder = Path(tempfile.mkdtemp(prefix="bench-flight-"))
    return room_tour(folder, n=1024), ("a", "b")


def figures(quick: bool = False, tour_path=None, pair=None) -> tuple[dict, str, tuple, int]:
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
    return f, where, pair, t.nodes[pair[0]].load_cube().size


def run(quick: bool = False, tour_path=None, pair=None) -> None:
    f, where, pair, size = figures(quick, tour_path, pair)
    print(f"flight {pair[0]} → {pair[1]} on {where}, {WINDOW[0]}×{WINDOW[1]}, {size}² faces:")
    print(f"  fps static view {f['static']:.1f}, fps flying {f['flying']:.1f} "
          f"(flying/static {f['flying'] / f['static']:.2f}; target ≥ 30)")
    print(f"  first flight frame of a jump to a prefetched neighbour: {f['first']:.1f} ms "
          "(target ≤ 50 ms)")
    print(f"  CPU ms per frame: static {f['cpu_static']:.1f}, flying {f['cpu_flying']:.1f}, "
          f"first flight frame {f['cpu_first']:.1f}")


KEYS = ("static", "flying", "first", "cpu_static", "cpu_flying", "cpu_first")


def against(other: str, rounds: int, quick: bool, tour_path=None, pair=None) -> None:
    """The figures of the code in ``other`` and of this checkout, measured in
    turns (child processes), and this one's over the other's."""
    here = str(Path(__file__).resolve().parents[1])
    args = [sys.executable, str(Path(__file__).resolve()), "--json"] + (["--quick"] if quick else [])
    args += ["--tour", tour_path] if tour_path else []
    args += ["--pair", ":".join(pair)] if pair else []
    runs: dict = {other: [], here: []}
    for _ in range(rounds):
        for code in (other, here):
            env = dict(os.environ, PYTHONPATH=code)
            out = subprocess.run(args, env=env, cwd=code, capture_output=True, text=True, check=True)
            runs[code].append(json.loads(out.stdout.strip().splitlines()[-1]))
    med = {code: {k: statistics.median(r[k] for r in rs) for k in KEYS} for code, rs in runs.items()}
    print(f"flight figures, medians of {rounds} runs each, taken in turns (load {os.getloadavg()[0]:.1f}):")
    print(f"  {'':28}{'fps static':>11}{'fps flying':>11}{'first ms':>10}"
          f"{'cpu static':>11}{'cpu flying':>11}{'cpu first':>10}")
    for name, code in (("other: " + other, other), ("this: " + here, here)):
        m = med[code]
        print(f"  {name[:28]:28}{m['static']:11.1f}{m['flying']:11.1f}{m['first']:10.1f}"
              f"{m['cpu_static']:11.1f}{m['cpu_flying']:11.1f}{m['cpu_first']:10.1f}")
    a, b = med[other], med[here]
    print(f"  this/other: fps flying ×{b['flying'] / a['flying']:.2f}, first frame ms "
          f"×{b['first'] / a['first']:.2f}, CPU per flying frame ×{b['cpu_flying'] / a['cpu_flying']:.2f}, "
          f"per first frame ×{b['cpu_first'] / a['cpu_first']:.2f}; flying/static "
          f"{a['flying'] / a['static']:.2f} → {b['flying'] / b['static']:.2f}")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--quick", action="store_true")
    p.add_argument("--tour")
    p.add_argument("--pair", help="A:B, two linked nodes with depth")
    p.add_argument("--against", metavar="DIR", help="compare with the code of another checkout")
    p.add_argument("--rounds", type=int, default=3, help="runs of each with --against")
    p.add_argument("--json", action="store_true", help=argparse.SUPPRESS)
    a = p.parse_args(argv)
    pair = tuple(a.pair.split(":")) if a.pair else None
    if a.against:
        against(a.against, a.rounds, a.quick, a.tour, pair)
    elif a.json:
        print(json.dumps(figures(a.quick, a.tour, pair)[0]))
    else:
        run(a.quick, a.tour, pair)
    return 0


if __name__ == "__main__":
    sys.exit(main())
