"""How a GL-slot convention is built: each named face takes the frame of the
OpenGL slot it is uploaded to (conventions._gl runs at import, so the tables in
test_conventions.py alone cannot show a mistake in it to tools/mutation.py)."""

import numpy as np

from tour import conventions as c


def test_a_gl_convention_gives_each_face_the_frame_of_its_slot():
    keys = ("front", "right", "back", "left", "up", "down")
    slots = ("+z", "+x", "-z", "-x", "+y", "-y")
    world = [[1, 0, 0], [0, 0, 1], [0, 1, 0]]
    made = c._gl("pannellum-again", keys, slots, world, "rebuilt here")
    assert made.name == "pannellum-again" and made.source == "rebuilt here"
    assert made.keys == keys
    assert list(made.frames) == list(keys)
    for key, slot in zip(keys, slots):
        assert made.frames[key] is c.GL_SLOTS[slot]
    assert isinstance(made.world, np.ndarray)
    np.testing.assert_array_equal(made.world, world)
    # and it is the same convention as the registered one
    ours = c.CONVENTIONS["pannellum"]
    for key in keys:
        np.testing.assert_array_equal(made.frame_in_ours(key), ours.frame_in_ours(key))
