"""Jumps always finish: goto() + settle() + screenshot() is the destination's
final view (never a blend of two nodes), on a loaded machine too; and the
held-key timing that keeps input from queueing (held.py)."""

import numpy as np
import pytest

import tour
from burners import cpu_burners
from tour.viewer import Viewer
from tour.viewer.held import HOLD_DELAY, REPEAT_GAP, Held
from viewer_tours import write_tour

SIZE = (320, 180)


def psnr(a, b) -> float:
    mse = ((a.astype(float) - b.astype(float)) ** 2).mean()
    return float("inf") if mse == 0 else 10 * np.log10(255 ** 2 / mse)


def test_goto_settle_screenshot_is_the_static_view_under_load(tmp_path):
    t = tour.load(write_tour(tmp_path / "house", n=128, two_floors=True))
    rng = np.random.default_rng(8)
    plan = [(str(rng.choice(list("abcd"))), float(rng.choice([0.0, 90.0, -135.0])))
            for _ in range(100)]
    static = {}
    for node, yaw in set(plan):            # each view as a viewer opened on it draws it
        ref = Viewer(t, size=SIZE, offscreen=True, node=node, view=dict(yaw=yaw),
                     transition="none")
        try:
            ref.settle()
            static[node, yaw] = ref.screenshot()
        finally:
            ref.close()
    v = Viewer(t, size=SIZE, offscreen=True, transition="fade")
    worst = []
    try:
        with cpu_burners(2):
            for node, yaw in plan:
                v.look(yaw=yaw)
                v.goto(node)
                v.settle()
                worst.append(psnr(v.screenshot(), static[node, yaw]))
                assert not v.scene.fade.active and v.full_resolution
    finally:
        v.close()
    print(f"worst of {len(worst)}: {min(worst):.1f} dB")
    bad = [(i, plan[i], round(s, 1)) for i, s in enumerate(worst) if s < 45]
    assert not bad, bad


def test_a_tap_is_one_step_and_a_held_key_turns_by_time():
    h = Held()
    assert h.press("Right", False, 0.0)                  # new: the caller turns a step
    h.release("Right", 0.1)
    assert h.advance(0.1 + REPEAT_GAP) == [] and not h.busy     # a tap: nothing more
    assert h.press("Right", False, 1.0)
    assert h.advance(1.0 + HOLD_DELAY) == []             # not yet held
    [(key, shift, seconds)] = h.advance(1.0 + HOLD_DELAY + 0.5)
    assert (key, shift) == ("Right", False) and seconds == pytest.approx(0.5)


def test_auto_repeat_pairs_are_coalesced_and_the_release_stops_the_turn():
    h = Held()
    h.press("Left", True, 0.0)
    turned, t = 0.0, 0.0
    while t < 2.0:                                       # X repeats at 25 Hz
        t += 0.04
        h.release("Left", t)
        turned += sum(s for _, _, s in h.advance(t + 0.001))    # a tick in the pair
        assert not h.press("Left", True, t + 0.002)      # a repeat: nothing queued
        turned += sum(s for _, _, s in h.advance(t + 0.003))
    let_go = t + 0.01
    h.release("Left", let_go)
    turned += sum(s for _, _, s in h.advance(let_go + REPEAT_GAP / 2))  # stops at once
    assert turned == pytest.approx(let_go - HOLD_DELAY) and h.busy     # perhaps a repeat yet
    turned += sum(s for _, _, s in h.advance(let_go + 2 * REPEAT_GAP))   # let go: up to the release
    assert turned == pytest.approx(let_go - HOLD_DELAY)
    assert h.advance(let_go + 1) == [] and not h.busy
