"""Tests bake at the draft preset unless they say otherwise: `tour bake`'s
default (good) is for people, and several times slower.

Ctrl-C reaches the commands the tests start as it does in a terminal: a run
of the suite started in the background (``pytest &``, nohup, a job runner)
inherits SIGINT ignored, and so would every child, which then never hears
the SIGINT the tests send (a bake runs to its end, `tour serve` never stops).
A handler here, unlike "ignored", is not passed on: the children start with
SIGINT's default, as from a terminal."""

import os
import signal

os.environ.setdefault("TOUR_QUALITY", "draft")
if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
    signal.signal(signal.SIGINT, signal.default_int_handler)
