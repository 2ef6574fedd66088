"""Seconds per node for each renderer and preset, one worker against two, in
the same run; and the demo house at a preset, for the re-bake's estimate.

    PYTHONPATH=. python bench/bench_bake.py [--nodes 4] [--size 256]
        [--draft-nodes 16] [--draft-size 512]
        [--renderers vtk,povray,radiance] [--presets draft,good] [--house-size 1024]

vtk bakes the first N grid nodes of the FZK-Haus (doors open), POV-Ray and
Radiance the test rooms of tests/scene_models.py, each into a temporary
folder with --workers 1 and --workers 2 (forced, so nothing is skipped),
and prints seconds per node (wall clock, start-up included), the CPU
seconds our processes used, and the speed-up. Timings on a shared machine
are noisy: the load average is printed with them.

The draft preset bakes more and larger faces (--draft-nodes, --draft-size):
at 4 nodes of 256² a vtk draft node renders in 0.15 s, so the two workers'
start-up (about a second to import, a second to load the FZK-Haus, each)
was all that bench measured. ``--draft-nodes 4 --draft-size 256`` is the
old setting.
"""

from __future__ import annotations

import argparse
import os
import resource
import sys
import tempfile
import time
from pathlib import Path

import yaml
from machine import describe  # bench/ is on the path: the script's own folder

from tour.bake import bake

HOUSE = Path("/usr/share/assimp/models/IFC/AC14-FZK-Haus.ifc")
DOORS = "IfcDoor*"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--nodes", type=int, default=4)
    ap.add_argument("--size", type=int, default=256)
    ap.add_argument("--draft-nodes", type=int, default=16,
                    help="nodes for the draft preset (its nodes are cheap; 4 was the old setting)")
    ap.add_argument("--draft-size", type=int, default=512,
                    help="face size for the draft preset (256 was the old setting)")
    ap.add_argument("--renderers", default="vtk,povray,radiance")
    ap.add_argument("--presets", default="draft,good")
    ap.add_argument("--house-size", type=int, default=0,
                    help="also time 2 demo nodes at this face size, good preset, 2 workers")
    a = ap.parse_args()
    print("machine:", describe())
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        scenes = {"vtk": (HOUSE, "y", house_nodes),
                  "povray": (_scene(tmp, "fidelity_pov", "room.pov"), "z", room_nodes),
                  "radiance": (_scene(tmp, "fidelity_rad", "room.rad"), "z", room_nodes)}
        for name in a.renderers.split(","):
            scene, up, make_nodes = scenes[name]
            for preset in a.presets.split(","):
                count, size = (a.draft_nodes, a.draft_size) if preset == "draft" else (a.nodes, a.size)
                nodes = make_nodes(tmp, count)
                per, cpus = {}, {}
                for workers in (1, 2):
                    out = tmp / f"{name}-{preset}-w{workers}"
                    wall, cpu = timed(lambda: bake(
                        scene, out, tour=nodes, size=size, up=up, renderer=name,
                        workers=workers, force=True, progress=False, preset=preset,
                        open_doors=DOORS if name == "vtk" else None))
                    per[workers], cpus[workers] = wall / count, cpu
                    print(f"{name:8} {preset:5} workers {workers}: {per[workers]:6.2f} s per node "
                          f"(cpu {cpu / count:6.2f} s; six {size}² faces, {count} nodes; "
                          f"load {os.getloadavg()[0]:.1f})", flush=True)
                # on a loaded machine the wall clock says little; the CPU seconds
                # say how much work two workers repeat: on two free cores the
                # speed-up would be about 2 x cpu1 / cpu2 (less the start-up)
                print(f"{name:8} {preset:5} speed-up 1 -> 2 workers: {per[1] / per[2]:.2f}x "
                      f"(work 1 -> 2: {cpus[2] / cpus[1]:.2f}x the CPU seconds)", flush=True)
        if a.house_size:
            nodes = house_nodes(tmp, 2)
            wall, _ = timed(lambda: bake(HOUSE, tmp / "house", tour=nodes, size=a.house_size,
                                         up="y", workers=2, force=True, progress=False,
                                         preset="good", open_doors=DOORS))
            print(f"demo re-bake estimate: {wall / 2:.1f} s per node at good, "
                  f"{a.house_size}², 2 workers (2 nodes)")


def timed(fn) -> tuple[float, float]:
    """(wall seconds, CPU seconds of this process and its finished children)."""
    def cpu():
        own = resource.getrusage(resource.RUSAGE_SELF)
        kids = resource.getrusage(resource.RUSAGE_CHILDREN)
        return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime
    c0, t0 = cpu(), time.perf_counter()
    fn()
    return time.perf_counter() - t0, cpu() - c0


def house_nodes(tmp: Path, n: int) -> Path:
    """A tour file with the first n nodes of the house's 2 m grid, doors open."""
    from tour.bake.placement import grid_nodes
    from tour.renderers.vtk_scene import load_mesh

    _, nodes = grid_nodes(load_mesh(HOUSE, "y", DOORS), 2.0)
    return _tour(tmp / f"house-{n}.yaml", [k.eye for k in nodes[:n]])


def room_nodes(tmp: Path, n: int) -> Path:
    """n eyes around the test room's EYE, 0.2 m apart: rows of four along x."""
    from scene_models import EYE

    return _tour(tmp / f"room-{n}.yaml", [(EYE[0] + 0.2 * (k % 4), EYE[1] + 0.2 * (k // 4), EYE[2])
                                          for k in range(n)])


def _tour(path: Path, eyes) -> Path:
    doc = {"name": "bench", "nodes": [{"id": f"n{k}", "position": [float(v) for v in e]}
                                      for k, e in enumerate(eyes)]}
    path.write_text(yaml.safe_dump(doc))
    return path


def _scene(tmp: Path, maker: str, name: str) -> Path:
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))
    import scene_models

    return Path(getattr(scene_models, maker)(tmp / name))


if __name__ == "__main__":
    main()
