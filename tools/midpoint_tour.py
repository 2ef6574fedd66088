"""Write a tour file with one node at the midpoint eye of each pair of nodes,
for baking the references of tests/test_viewer_flight.py's mid-flight test:

    python tools/midpoint_tour.py tours/house.yaml floor0-09:floor0-10,floor1-02:floor1-03 -o /tmp/mid.yaml
    python -m tour bake /usr/share/assimp/models/IFC/AC14-FZK-Haus.ifc --tour /tmp/mid.yaml \
        -o /tmp/mid --tour-file /tmp/mid/tour.yaml --up y --size 1024     # as CREDIT.md
    TOUR_FLIGHT_TOUR=tours/house.yaml TOUR_FLIGHT_PAIRS=floor0-09:floor0-10,... \\
        TOUR_FLIGHT_MID=/tmp/mid/tour.yaml python -m pytest -s tests/test_viewer_flight.py -k mid_flight

Node ``A~B`` sits at (A's eye + B's eye) / 2, its z given explicitly.
"""

from __future__ import annotations

import argparse
import sys

import tour
from tour.model import Node, Tour
from tour.tourfile import save


def midpoint_tour(path, pairs, output):
    t = tour.load(path)
    nodes = {}
    for a, b in pairs:
        (ax, ay, az), (bx, by, bz) = t.eye(a), t.eye(b)
        node_id = f"{a}~{b}"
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
    print(midpoint_tour(a.tour, pairs, a.output))
    return 0


if __name__ == "__main__":
    sys.exit(main())
