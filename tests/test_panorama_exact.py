"""continued_equirect: a panorama grown by exactly PAD rows over each pole it
touches, each continued row the mirror row from the far side of the pole."""

import numpy as np

from tour.atlas import PAD
from tour.panorama import continued_equirect, equirect_coords


def pano(w=16):
    return np.arange(w // 2 * w * 3, dtype=np.float32).reshape(w // 2, w, 3)


def test_both_poles_are_continued_by_pad_rows_from_the_far_side():
    image = pano()
    h, w = image.shape[:2]
    out = continued_equirect(image)
    assert out.shape == (h + 2 * PAD, w, 3)
    np.testing.assert_array_equal(out[PAD:PAD + h], image)
    for i in range(PAD):
        # i rows above the top row: row i at the column half a turn away
        np.testing.assert_array_equal(out[PAD - 1 - i], np.roll(image[i], w // 2, axis=0))
        np.testing.assert_array_equal(out[PAD + h + i], np.roll(image[h - 1 - i], w // 2, axis=0))


def test_a_band_grows_only_over_the_pole_it_touches():
    image = pano()
    h = image.shape[0]
    top = continued_equirect(image, slice(0, 3))
    assert top.shape[0] == 3 + PAD
    np.testing.assert_array_equal(top[PAD:], image[:3])
    bottom = continued_equirect(image, slice(h - 3, h))
    assert bottom.shape[0] == 3 + PAD
    np.testing.assert_array_equal(bottom[:3], image[h - 3:])
    middle = continued_equirect(image, slice(2, 5))
    np.testing.assert_array_equal(middle, image[2:5])


def test_coords_point_into_the_continued_band():
    d = np.array([[0.0, 1.0, 0.0]])          # the horizon, looking north
    col, row = equirect_coords(d, 16, 8)
    assert col.dtype == np.float32 and row.dtype == np.float32
    assert col[0] == 7.5 and row[0] == 3.5 + PAD
    col, row = equirect_coords(d, 16, 8, slice(2, 6))
    assert row[0] == 1.5
