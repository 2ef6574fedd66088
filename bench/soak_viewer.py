"""Viewer soak: thousands of random events on a tour of large faces, narrow views included.

    PYTHONPATH=. python bench/soak_viewer.py                      # 10,000 events at --cache-mb 16, 128, 1024
    PYTHONPATH=. python bench/soak_viewer.py --events 500 --cache-mb 16 128 --faces 1024

Keys, clicks on hotspots, on the plan and anywhere, the right-click menu,
drags, the wheel, typed views, jumps and views with apertures down to 10°
go through the offscreen Viewer API (what the window's callbacks call), a
frame rendered after each. Checked throughout: nothing raises, and after
every jump (and settle()) the node is drawn at full resolution, at the
pyramid level its fov needs, and stays so through every later event. Each
cache size runs in a fresh process, so its RSS series starts from its own
base; one line of RSS every 1,000 events (or tenth of the run).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import psutil

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))   # bench_viewer.py and machine.py, when imported from a test

from bench_viewer import procedural_cube  # noqa: E402
from machine import describe  # noqa: E402

from tour.model import Floor, Link, Node, Tour, View  # noqa: E402

#: Apertures the soak jumps to: narrow ones need the full-resolution level.
FOVS = (10.0, 20.0, 20.0, 30.0, 45.0, 75.0, 90.0, 120.0)

#: Keys pressed at random (never q or Escape outside a menu or prompt: they quit).
KEYS = ("Left", "Right", "Up", "Down", "less", "greater", "plus", "minus", "r", "c", "p",
        "Prior", "Next", "1", "2", "3", "4", "BackSpace", "h", "F", "s", "f")


def write_tour(folder: Path, n: int = 2048, nodes: int = 8, files: bool = True) -> Tour:
    """``nodes`` nodes on two floors, a 4-wide grid of links (stairs between
    the floors), each node's six n² JPEG faces tinted apart, a plan per floor;
    with ``files`` False only the Tour over files written before."""
    from PIL import Image

    base = procedural_cube(n, 0) if files else None
    folder.mkdir(parents=True, exist_ok=True)
    tints = [(1.0, 0.8, 0.8), (0.8, 1.0, 0.8), (0.8, 0.8, 1.0), (1.0, 1.0, 0.7)]
    half = (nodes + 1) // 2
    floors = {"ground": Floor("ground", "Ground floor", None, (-2.0, -2.0, 11.0, 5.0), 0.0),
              "upper": Floor("upper", "Upper floor", None, (-2.0, -2.0, 11.0, 5.0), 3.0)}
    for fl in floors.values():
        plan = np.full((70, 130, 3), 230, np.uint8)
        plan[::10] = 160
        plan[:, ::10] = 160
        fl.plan = folder / f"{fl.id}.png"
        if files:
            Image.fromarray(plan).save(fl.plan)
    tour_nodes = {}
    for k in range(nodes):
        floor = "ground" if k < half else "upper"
        i = k if k < half else k - half
        x, y = 3.0 * (i % 4), 3.0 * (i // 4)
        nid = f"n{k}"
        face_dir = folder / nid
        if files:
            face_dir.mkdir(parents=True, exist_ok=True)
            tint = np.array(tints[k % len(tints)], np.float32)
            for f, a in base.faces.items():
                Image.fromarray((a * tint).astype(np.uint8)).save(face_dir / f"{f}.jpg", quality=88)
        links = []
        same = [j for j in range(nodes) if (j < half) == (k < half)]
        for j in (k + 1, k + 4):
            if j in same and (j - k == 4 or (i % 4) < 3):
                links.append(Link(f"n{j}"))
        if k == half - 1 and half < nodes:
            links.append(Link(f"n{half}"))                        # the stairs
        tour_nodes[nid] = Node(nid, x, y, faces=str(face_dir / "{face}.jpg"), floor=floor,
                               title=f"Room {k}", links=links, yaw_offset=30.0 * k,
                               view=View(yaw=15.0 * k, pitch=-10.0, fov=90.0))
    return Tour("Soak", tour_nodes, "n0", 1.6, floors)


def random_event(v, rng, jumps: float = 0.1) -> str:
    """Do one random thing to the viewer, as the window would; its kind.
    About a ``jumps`` share of events are ones that move to another node
    (a hotspot, the plan, a link key, Backspace, a menu link, goto)."""
    w, h = v.size
    s = v.state
    jump = rng.random() < jumps
    if s.prompt is not None:            # the view prompt (v): type, then Enter or Escape
        v.press(str(rng.choice(["1", "2", "0", "minus", "space", "period", "BackSpace",
                                "Return", "Return", "Escape", "x"])))
        return "prompt"
    if s.menu:                          # the right-click menu: pick an item, or close it
        items = v.scene.menu.items
        allowed = [i for i, (_, a) in enumerate(items)
                   if a != "quit" and (a.startswith("goto:") or a == "back") == jump]
        if not allowed or rng.random() < 0.15:
            v.press("Escape")
        else:
            v.click(*v.scene.menu.item_centre(int(rng.choice(allowed))))
        return "menu"
    if jump:
        return _jump_event(v, rng)
    r = rng.random()
    if r < 0.33:
        v.press(str(rng.choice(KEYS)), shift=bool(rng.random() < 0.2))
        return "key"
    if r < 0.37:
        v.press("v")
        return "key"
    if r < 0.41:                        # the plan: empty places, tabs, the inset's edge
        v.click(float(rng.uniform(0, w)), float(rng.uniform(0, h)))
        return "click"
    if r < 0.45:
        v.click(float(rng.uniform(0, w)), float(rng.uniform(0, h)), button="right")
        return "menu"
    if r < 0.63:
        p0 = (float(rng.uniform(0, w)), float(rng.uniform(0, h)))
        p1 = (p0[0] + float(rng.normal(0, w / 6)), p0[1] + float(rng.normal(0, h / 6)))
        v.drag(p0, p1, button="middle" if rng.random() < 0.15 else "left")
        return "drag"
    if r < 0.75:
        v.scroll(int(rng.choice([-3, -1, 1, 1, 2])))
        return "wheel"
    if r < 0.82:
        v.hover(float(rng.uniform(0, w)), float(rng.uniform(0, h)))
        return "hover"
    v.look(yaw=float(rng.uniform(-180, 180)), pitch=float(rng.uniform(-60, 60)),
           fov=float(rng.choice(FOVS)))
    return "view"


def _jump_event(v, rng) -> str:
    from tour.viewer.actions import look_toward

    r = rng.random()
    links = v.tour.neighbours(v.state.node)
    if r < 0.4 and links:
        target = str(rng.choice(links))
        if v.hotspot_pixel(target) is None:   # turn toward it: hotspots lie on the floor
            look_toward(v, target)
            v.look(pitch=-30.0)
        if v.hotspot_pixel(target) is not None:
            v.click(*v.hotspot_pixel(target))
        return "hotspot"
    if r < 0.65:
        shown = [n for n in v.tour.nodes if v.plan_pixel(n) is not None]
        if shown:
            v.click(*v.plan_pixel(str(rng.choice(shown))))
        else:
            v.press("p")                      # the plan was hidden: show it for next time
        return "plan"
    if r < 0.8:
        v.press(str(rng.choice(["1", "2", "3", "BackSpace"])))
        return "key"
    if r < 0.9:
        w, h = v.size
        v.click(float(rng.uniform(0, w)), float(rng.uniform(0, h)), button="right")
        return "menu"
    v.goto(str(rng.choice(list(v.tour.nodes))))
    return "jump"


def soak(tour: Tour, cache_mb: int, events: int, seed: int = 0, size=(640, 360),
         every: int = 1000, snapshots: Path | None = None, jumps: float = 0.1,
         log=print) -> dict:
    """Run ``events`` random events; raise AssertionError at the first node not
    at full resolution after settle(). Returns counts, jumps and RSS (MB)."""
    from tour.viewer import Viewer

    if snapshots is not None:
        snapshots.mkdir(parents=True, exist_ok=True)
    proc = psutil.Process()
    rng = np.random.default_rng(seed)
    v = Viewer(tour, size=size, offscreen=True, transition="fade", cache_mb=cache_mb,
               snapshots=snapshots or ".")
    kinds: dict[str, int] = {}
    moved, levels = 0, set()
    try:
        v.settle()
        v.render()
        rss = [proc.memory_info().rss / 2**20]
        log(f"  {0:6d} events  {0:6.0f} s  RSS {rss[0]:6.0f} MB  (base: the first node shown)",
            flush=True)
        t0 = time.perf_counter()
        for i in range(1, events + 1):
            before = v.state.node
            kind = random_event(v, rng, jumps)
            kinds[kind] = kinds.get(kind, 0) + 1
            if v.state.node != before:
                moved += 1
                v.settle()
            v.render()
            if not v.full_resolution:
                sky = v.scene.sky
                raise AssertionError(
                    f"event {i} ({kind}): node {v.state.node} at fov {v.state.fov:.1f} is drawn "
                    f"from {'the preview' if sky.pyramid.preview else 'the full decode'} at "
                    f"{sky.drawn_size}², not full resolution; HUD: {v.message!r}")
            if "internal error" in v.message:
                raise AssertionError(f"event {i} ({kind}): {v.message}")
            levels.add(v.scene.sky.drawn_size)
            if i % every == 0 or i == events:
                rss.append(proc.memory_info().rss / 2**20)
                log(f"  {i:6d} events  {time.perf_counter() - t0:6.0f} s  RSS {rss[-1]:6.0f} MB"
                    f"  jumps {moved}", flush=True)
    finally:
        v.close()
    return {"cache_mb": cache_mb, "events": events, "jumps": moved, "kinds": kinds,
            "levels": sorted(levels), "rss_mb": [round(x) for x in rss]}


def main(argv=None) -> int:
    a = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    a.add_argument("--events", type=int, default=10_000)
    a.add_argument("--cache-mb", type=int, nargs="+", default=[16, 128, 1024])
    a.add_argument("--faces", type=int, default=2048, help="face size of the generated tour")
    a.add_argument("--nodes", type=int, default=8)
    a.add_argument("--seed", type=int, default=0)
    a.add_argument("--jumps", type=float, default=0.03,
                   help="share of events that move to another node (each waits for the full decode)")
    a.add_argument("--tour-dir", help=argparse.SUPPRESS)   # the child run: a tour already written
    args = a.parse_args(argv)
    if args.tour_dir:
        folder = Path(args.tour_dir)
        tour = write_tour(folder, args.faces, args.nodes, files=False)
        out = soak(tour, args.cache_mb[0], args.events, args.seed,
                   every=max(1, min(1000, args.events // 10)), snapshots=folder / "shots",
                   jumps=args.jumps)
        print("RESULT " + json.dumps(out), flush=True)
        return 0
    print(f"viewer soak: {args.events} events ({args.jumps:.0%} of them jumps), {args.nodes} "
          f"nodes of 6×{args.faces}² JPEG faces, window 640×360 offscreen, fade on, "
          f"--cache-mb {' '.join(map(str, args.cache_mb))}")
    print(f"  machine: {describe()}")
    results = []
    with tempfile.TemporaryDirectory(prefix="tour-soak-") as tmp:
        t = time.perf_counter()
        write_tour(Path(tmp), args.faces, args.nodes)
        print(f"  (wrote the tour in {time.perf_counter() - t:.0f} s)", flush=True)
        for mb in args.cache_mb:
            print(f"--cache-mb {mb}:", flush=True)
            child = subprocess.Popen([sys.executable, __file__, "--tour-dir", tmp,
                                      "--cache-mb", str(mb), "--events", str(args.events),
                                      "--faces", str(args.faces), "--nodes", str(args.nodes),
                                      "--seed", str(args.seed), "--jumps", str(args.jumps)],
                                     stdout=subprocess.PIPE, text=True)
            result = None
            for line in child.stdout:     # the series as it comes, the result kept
                if line.startswith("RESULT "):
                    result = json.loads(line[7:])
                else:
                    print(line, end="", flush=True)
            if child.wait() != 0 or result is None:
                print(f"  FAILED at --cache-mb {mb} (exit {child.returncode})")
                return 1
            results.append(result)
    print("summary (RSS in MB: the base after the first node, then every "
          f"{max(1, min(1000, args.events // 10))} events):")
    for r in results:
        rss = r["rss_mb"]
        print(f"  --cache-mb {r['cache_mb']:5d}: {r['jumps']} jumps, levels drawn "
              f"{'/'.join(map(str, r['levels']))}, all at full resolution after settle; "
              f"RSS {' '.join(map(str, rss))}; peak {max(rss)}, "
              f"last-half growth {rss[-1] - rss[len(rss) // 2]:+d}")
        print(f"      events by kind: {r['kinds']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
