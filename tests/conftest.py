"""Tests bake at the draft preset unless they say otherwise: `tour bake`'s
default (good) is for people, and several times slower."""

import os

os.environ.setdefault("TOUR_QUALITY", "draft")
