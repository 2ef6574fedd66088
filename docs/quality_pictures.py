"""Before and after: one node of the FZK-Haus baked at each --quality preset
(six faces rendered as the bake renders them, not the demo's faces), and
the same view of each, side by side, into docs/quality-presets.jpg.

    PYTHONPATH=. python docs/quality_pictures.py [--renderers vtk] [--size 512] [--out FILE]
    PYTHONPATH=. python docs/quality_pictures.py --scene room \
        --renderers radiance,povray --presets draft,good --out docs/quality-room.jpg

The node is the demo's start (Wohnen 1, the living room) with its first view;
with ``--scene room``, the test room of tests/quality_scenes.py (POV-Ray: its
.pov twin) from its EYE toward the north-west corner.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import cv2
import numpy as np

from tour import CubeMap
from tour import geometry as g
from tour.images import tone_map
from tour.renderers.base import open_renderer

HOUSE = "/usr/share/assimp/models/IFC/AC14-FZK-Haus.ifc"
EYE = (5.0, 1.0, 1.6)
VIEW = {"yaw": 140, "pitch": -10, "roll": 0, "fov": 90}
OUT = Path(__file__).resolve().parent / "quality-presets.jpg"


_KEEP: list = []
SCENE_ARGS = {"house": {"up": "y", "options": ["open=IfcDoor*"]}, "room": {}}


def scene_and_view(which: str, renderer: str):
    """(scene file, eye, view) of the house's start node or the test room."""
    if which == "house":
        return HOUSE, EYE, VIEW
    import tempfile

    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))
    import quality_scenes as q

    folder = tempfile.TemporaryDirectory(prefix="tour-quality-room-")
    _KEEP.append(folder)  # until the process ends
    scene = (q.quality_room_pov if renderer == "povray" else q.quality_room)(folder.name)
    return scene, q.EYE, {"yaw": -47, "pitch": -20, "roll": 0, "fov": 90}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--renderers", default="vtk", help="vtk, radiance (slow at good)")
    ap.add_argument("--presets", default="draft,good,best")
    ap.add_argument("--size", type=int, default=512)
    ap.add_argument("--out", default=str(OUT))
    ap.add_argument("--scene", choices=("house", "room"), default="house")
    a = ap.parse_args()
    tiles = []
    for name in a.renderers.split(","):
        for preset in a.presets.split(","):
            scene, eye, view = scene_and_view(a.scene, name)
            r = open_renderer(scene, name, preset=preset, **SCENE_ARGS[a.scene])
            try:
                faces = {f: r.face(eye, f, a.size) for f in g.FACES}
            finally:
                r.close()
            if r.hdr:
                faces = {f: tone_map(v) for f, v in faces.items()}
            view = CubeMap(faces).view(**view, size=(480, 360), interpolation="bicubic")
            view = np.ascontiguousarray(view[..., ::-1])
            cv2.putText(view, f"{name} {preset}", (12, 30), cv2.FONT_HERSHEY_SIMPLEX, 0.8,
                        (255, 255, 255), 2, cv2.LINE_AA)
            tiles.append(view)
            print(f"{name} {preset} done", file=sys.stderr, flush=True)
    cv2.imwrite(a.out, np.hstack(tiles), [cv2.IMWRITE_JPEG_QUALITY, 88])
    print(a.out)


if __name__ == "__main__":
    main()
