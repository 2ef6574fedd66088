"""Seconds per node (six 1024² faces) for the vtk renderer on the demo house,
one worker against two, in the same run.

    PYTHONPATH=. python bench/bench_bake.py [--nodes 8] [--size 1024]

Bakes the first N grid nodes of the FZK-Haus into temporary folders with
--workers 1 and --workers 2 (forced, so nothing is skipped) and prints the
machine, seconds per node for each, and the speed-up.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import yaml
from machine import describe  # bench/ is on the path: the script's own folder

from tour.bake import bake

HOUSE = Path("/usr/share/assimp/models/IFC/AC14-FZK-Haus.ifc")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--nodes", type=int, default=8)
    ap.add_argument("--size", type=int, default=1024)
    a = ap.parse_args()
    print("machine:", describe())
    with tempfile.TemporaryDirectory() as tmp:
        # place the nodes once, keep the first N as a --tour for both runs
        placed = bake_nodes(Path(tmp), a.nodes)
        per_node = {}
        for workers in (1, 2):
            out = Path(tmp) / f"w{workers}"
            start = time.perf_counter()
            bake(HOUSE, out, tour=placed, size=a.size, up="y", workers=workers, force=True,
                 progress=False)
            per_node[workers] = (time.perf_counter() - start) / a.nodes
            print(f"workers {workers}: {per_node[workers]:.2f} s per node "
                  f"(six {a.size}² faces, {a.nodes} nodes, wall clock incl. start-up)")
    print(f"speed-up 1 -> 2 workers: {per_node[1] / per_node[2]:.2f}x")


def bake_nodes(tmp: Path, n: int) -> Path:
    """A tour file with the first n nodes of the house's 2 m grid."""
    from tour.bake.placement import grid_nodes
    from tour.renderers.vtk_scene import load_mesh

    _, nodes = grid_nodes(load_mesh(HOUSE, "y"), 2.0)
    doc = {"name": "bench", "nodes": [{"id": k.id, "position": list(k.eye)} for k in nodes[:n]]}
    path = tmp / "nodes.yaml"
    path.write_text(yaml.safe_dump(doc))
    return path


if __name__ == "__main__":
    main()
