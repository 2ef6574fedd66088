"""Write a tour file with one node at the midpoint eye of each pair of nodes:
the references of tests/test_viewer_flight.py's mid-flight test on the demo,
baked as tests/assets/midflight/README.md says:

    python tools/midpoint_tour.py tours/house.yaml floor0-02:floor0-03,floor1-02:floor1-03 -o /tmp/mid.yaml

Node ``A_B`` sits at (A's eye + B's eye) / 2, its z given explicitly.
"""

from __future__ import annotations

import argparse
import sys

import tour
from tour.errors import TourError
from tour.model import Node, Tour
from tour.tourfile import save


def midpoint_tour(path, pairs, output):
    t = tour.load(path)
    nodes = {}
    for a, b in pairs:
        t.node(a), t.node(b)                      # a TourError naming the nodes there are
        (ax, ay, az), (bx, by, bz) = t.eye(a), t.eye(b)
        node_id = f"{a}_{b}"
        nodes[node_id] = Node(node_id, (ax + bx) / 2, (ay + by) / 2, z=(az + bz) / 2,
                              floor=t.nodes[a].floor)
    out = Tour(f"{t.name}: midpoints", nodes, next(iter(nodes)), t.eye_height, dict(t.floors))
    return save(out, output)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("tour")
    p.add_argument("pairs", help="A:B,C:D,…")
    p.add_argument("-o", "--output", required=True)
    a = p.parse_args(argv)
    pairs = [tuple(x.split(":")) for x in a.pairs.split(",")]
    if not all(len(pair) == 2 and all(pair) for pair in pairs):
        print(f"midpoint_tour: pairs are A:B,C:D,…, not {a.pairs!r}", file=sys.stderr)
        return 2
    try:
        print(midpoint_tour(a.tour, pairs, a.output))
    except TourError as e:
        print(f"midpoint_tour: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
