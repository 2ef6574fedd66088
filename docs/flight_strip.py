"""The README's strip of a flight in the demo house: the eye at 0, ¼, ½, ¾ and
all of the way from floor0-02 (the kitchen) to floor0-03 (the living room,
its spiral stair ahead), looking along the walk, each frame by tour.snapshot.

    PYTHONPATH=. python docs/flight_strip.py      # writes docs/flight-strip.png
"""

from pathlib import Path

import numpy as np

import tour
from tour.images import write_image

ROOT = Path(__file__).resolve().parents[1]
A, B = "floor0-02", "floor0-03"
LOOK = dict(yaw=90.0, pitch=-8.0, fov=80.0, size=(384, 216))
STEPS = (0.0, 0.25, 0.5, 0.75, 1.0)
GAP = 4


def main() -> None:
    house = ROOT / "tours" / "house.yaml"
    frames = [tour.snapshot(house, node=A, toward=B, at=t, **LOOK) for t in STEPS]
    h, w, _ = frames[0].shape
    strip = np.full((h, len(frames) * (w + GAP) - GAP, 3), 255, np.uint8)
    for i, f in enumerate(frames):
        strip[:, i * (w + GAP):i * (w + GAP) + w] = f
    write_image(ROOT / "docs" / "flight-strip.png", strip)


if __name__ == "__main__":
    main()
