"""Turning by hand draws the cube from the level below (quicker frames) and
the first frame after is the level needed, exactly: offscreen, real VTK."""

import numpy as np

from tour.viewer import Viewer
from viewer_tours import four_node_tour, smooth_cube


def psnr(a, b) -> float:
    mse = ((a.astype(float) - b.astype(float)) ** 2).mean()
    return float("inf") if mse == 0 else 10 * np.log10(255 ** 2 / mse)


def test_a_turn_draws_the_level_below_and_the_still_frame_after_is_exact():
    cube = smooth_cube(512, seed=3)
    v = Viewer(four_node_tour(), size=(640, 360), offscreen=True, transition="none",
               loader=lambda _: cube)
    try:
        v.settle()
        while v.idle():            # the idle ticks upload the level below
            pass
        still = v.screenshot()
        sky = v.scene.sky
        full = [a.GetTexture() for a in sky.actors]
        assert v.scene.set_moving(True)
        turning = v.screenshot()
        assert sky.drafted and not v.full_resolution
        assert [d[1] for d in sky.drawn] == [sky.level + 1] * 6
        assert not np.array_equal(turning, still) and psnr(turning, still) > 30
        v.look(yaw=v.state.yaw + 3.0)          # frames while turning upload nothing
        v.render()
        assert sky.drafted and all(t in v.scene.textures.on_screen() for t in full)
        v.look(yaw=v.state.yaw - 3.0)
        assert v.scene.set_moving(False)
        assert v.full_resolution and not sky.drafted
        assert np.array_equal(v.screenshot(), still)
    finally:
        v.close()

