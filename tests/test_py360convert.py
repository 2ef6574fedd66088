"""Cross-checks against py360convert (>= 1.0), a test-only dependency.

py360convert's faces are F R B L U D of a y-up world whose yaw u =
atan2(x, z): our (x, z, y) (tour.conventions "py360convert"). Its dice and
horizon layouts are our "dice" and "horizon". What we found: its face grids
are np.linspace(-0.5, 0.5, N), which puts the outer pixel centres on the
face edges instead of half a pixel inside, so its faces are stretched by
N/(N-1) about the centre: right at the centre, half a pixel off at the
edges. Its c2e reads our faces with the same grid, so its panoramas are
0.76 px off on average (1.4 px at worst) against the exact directions.
"""

import numpy as np
import pytest

import py360convert  # noqa: E402  (a test extra: pip install -e '.[test]')

from directions import angle, direction_cube, direction_equirect, unit  # noqa: E402
from tour import CubeMap, conventions, layouts  # noqa: E402
from tour import geometry as g  # noqa: E402

N = 32


def err_px(faces, n):
    return max(angle(faces[f], g.face_directions(f, n)).max() for f in g.FACES) / (np.pi / 2 / n)


def centre_err_px(faces, n):
    c = slice(n // 2 - 1, n // 2 + 1)
    return max(angle(faces[f][c, c], g.face_directions(f, n)[c, c]).max()
               for f in g.FACES) / (np.pi / 2 / n)


@pytest.mark.parametrize("fmt", ["dice", "horizon", "list", "dict"])
def test_our_reading_of_py360convert_faces_matches_py360convert(fmt):
    out = py360convert.e2c(direction_equirect(8 * N), face_w=N, mode="bilinear", cube_format=fmt)
    if fmt in ("dice", "horizon"):
        faces = layouts.split(np.asarray(out), fmt)
    else:
        faces = conventions.get("py360convert").to_ours(out)
    # Every face in the right place and orientation (a wrong turn or swap
    # costs ~N pixels); the edges off by py360convert's stretched grid.
    assert err_px(faces, N) < 0.75
    assert centre_err_px(faces, N) < 0.1


def test_py360convert_reads_our_dice_as_the_same_panorama():
    dice = layouts.join(direction_cube(N).faces, "dice")
    pano = py360convert.c2e(dice, h=2 * N, w=4 * N, mode="bilinear", cube_format="dice")
    truth = direction_equirect(4 * N)
    theirs = angle(pano, truth) / (np.pi / 2 / N)
    ours = angle(direction_cube(N).to_equirect(4 * N), truth) / (np.pi / 2 / N)
    # Right place and orientation (a wrong turn costs ~N pixels), but
    # py360convert's c2e is offset by its face grid: we measured a median
    # of 0.76 px and a maximum of 1.4 px, where our own is exact.
    assert theirs.max() < 1.5 and np.median(theirs) < 1.0
    assert ours.max() < 0.1


def scene(d):
    """A photograph-like world, as a function of direction: a smooth sky, a
    textured ground, sharp dark posts and fine text-like detail."""
    d = unit(d)
    x, y, z = d[..., 0], d[..., 1], d[..., 2]
    yaw = np.degrees(np.arctan2(x, y))
    pitch = np.degrees(np.arcsin(np.clip(z, -1, 1)))
    sky = np.stack([0.55 + 0.4 * z, 0.7 + 0.25 * z, np.full_like(z, 0.95)], -1)
    with np.errstate(divide="ignore", invalid="ignore"):
        gx, gy = x / np.minimum(z, -1e-3), y / np.minimum(z, -1e-3)
    tex = 0.5 + 0.25 * np.sin(3 * gx) * np.cos(3 * gy) + 0.1 * np.sin(11 * gx + 5 * gy)
    ground = np.stack([0.45 * tex + 0.1, 0.35 * tex + 0.08, 0.2 * tex], -1)
    img = np.where((z > 0)[..., None], sky, ground)
    for post in (-150, -100, -35, 20, 75, 130):
        on = (np.abs((yaw - post + 180) % 360 - 180) < 1.5) & (pitch < 25)
        img[on] = (0.08, 0.06, 0.05)
    text = (np.abs(pitch - 8) < 4) & (np.abs(yaw) < 60)
    glyph = (np.sin(np.radians(yaw) * 180) > 0.3) ^ (np.sin(np.radians(pitch) * 120) > 0)
    img[text & glyph] = (0.95, 0.95, 0.9)
    return (np.clip(img, 0, 1) * 255).round().astype(np.uint8)


def psnr(a, b):
    mse = np.mean((np.asarray(a, float) - np.asarray(b, float)) ** 2)
    return 10 * np.log10(255 ** 2 / mse)


def stack(faces):
    return np.concatenate([faces[f] for f in g.FACES])


def test_equirect_to_cube_against_py360convert_on_a_photograph_like_image():
    n, w = 256, 1024
    pano = scene(g.equirect_directions(w))
    truth = stack({f: scene(g.face_directions(f, n)) for f in g.FACES})
    ours = stack(CubeMap.from_equirect(pano, n).faces)
    theirs_list = py360convert.e2c(pano, face_w=n, mode="bilinear", cube_format="list")
    theirs = stack(conventions.get("py360convert").to_ours(theirs_list))
    ours_db, theirs_db, between_db = psnr(ours, truth), psnr(theirs, truth), psnr(ours, theirs)
    print(f"PSNR vs truth: ours {ours_db:.1f} dB, py360convert {theirs_db:.1f} dB; "
          f"ours vs py360convert {between_db:.1f} dB")
    # The two agree and ours is the closer to the truth (py360convert's
    # stretched grid). This scene does not prove orientation (its sky is the
    # same under any turn of pz, and a mirrored nx costs little overall): the
    # direction-coloured tests above do, to a fraction of a pixel per face.
    assert between_db > 25
    assert ours_db > 30
    assert ours_db > theirs_db + 0.5
