"""Depth faces measured exactly against analytic ray casts: a box room open
to the sky with two spheres in it, rendered by VTK (z-buffer converted to ray
distance) and by rpict (-z). At every pixel centre whose neighbourhood sees
one surface, the depth is within 0.5 % of the distance along that centre's
ray, border and corner pixels of each face included, and ``inf`` exactly
where the ray leaves through the open ceiling."""

import math

import numpy as np
import pytest

from tour import geometry as g
from tour.renderers.base import open_renderer

#: the room (x, y, z bounds) has a floor and four walls, no ceiling
ROOM = ((-3.0, 3.0), (-2.5, 3.5), (0.0, 3.0))
#: (centre, radius)
SPHERES = (((1.2, 1.8, 1.0), 0.6), ((-1.6, -1.0, 2.1), 0.45))
#: one eye in the open, one 0.3 m from a wall and a corner (grazing rays at
#: the face edges), one 0.3 m under a sphere and 0.1 m above the floor
EYES = ((0.2, -0.4, 1.4), (2.7, -2.2, 1.6), (1.1, 1.7, 0.1))
TOLERANCE = 0.005
N = 32
#: offset of the probe rays around each pixel centre, in pixels
PROBE = 0.15


def cast(eye, dirs):
    """(distance along each ray, id of what it hits: 0 sky, 1-5 floor and
    walls, 6+ spheres) for directions ``dirs`` (..., 3), not normalised."""
    eye = np.asarray(eye, float)
    length = np.linalg.norm(dirs, axis=-1)
    unit = dirs / length[..., None]
    best = np.full(dirs.shape[:-1], np.inf)
    what = np.zeros(dirs.shape[:-1], int)
    lo, hi = np.array([b[0] for b in ROOM]), np.array([b[1] for b in ROOM])
    planes = [(0, lo[0]), (0, hi[0]), (1, lo[1]), (1, hi[1]), (2, lo[2])]
    for k, (axis, value) in enumerate(planes, 1):
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (value - eye[axis]) / unit[..., axis]
        point = eye + t[..., None] * unit
        within = np.all((point >= lo - 1e-9) & (point <= hi + 1e-9), axis=-1)
        hit = (t > 0) & within & (t < best)
        best, what = np.where(hit, t, best), np.where(hit, k, what)
    for k, (centre, radius) in enumerate(SPHERES, 6):
        oc = eye - np.asarray(centre)
        b = (unit * oc).sum(-1)
        disc = b * b - (oc @ oc - radius * radius)
        with np.errstate(invalid="ignore"):
            t = -b - np.sqrt(disc)
        hit = (disc > 0) & (t > 0) & (t < best)
        best, what = np.where(hit, t, best), np.where(hit, k, what)
    return best, what


def face_rays(face, n, du=0.0, dv=0.0):
    """Directions through the pixel centres of a face, moved by (du, dv) pixels."""
    forward, right, up = (np.asarray(v, float) for v in g.frame(face))
    a = g.face_coords(n) + 2 * du / n
    b = g.face_coords(n) + 2 * dv / n
    return forward + a[None, :, None] * right - b[:, None, None] * up


def expected(eye, face, n):
    """Analytic depth of a face, and the mask of pixels whose probes around
    the centre all hit the same surface (away from silhouettes)."""
    dist, what = cast(eye, face_rays(face, n))
    clean = np.ones(dist.shape, bool)
    for du, dv in ((PROBE, 0), (-PROBE, 0), (0, PROBE), (0, -PROBE)):
        clean &= cast(eye, face_rays(face, n, du, dv))[1] == what
    return dist, clean


def sphere_obj(path, rings=96, segments=192):
    """ROOM (wound inward, no ceiling) and SPHERES as one OBJ (and its MTL),
    the spheres fine enough to lie within 0.05 % of their radius of the true ones."""
    (x0, x1), (y0, y1), (z0, z1) = ROOM
    v = [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0),
         (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]
    f = [(1, 2, 3, 4), (1, 5, 6, 2), (2, 6, 7, 3), (3, 7, 8, 4), (4, 8, 5, 1)]
    for centre, radius in SPHERES:
        # vertices on a slightly larger sphere, so that the facets' middles
        # lie as far outside the true sphere as their corners lie inside
        r = radius * 2 / (1 + math.cos(math.pi / rings) * math.cos(math.pi / segments))
        base = len(v) + 1
        v += [tuple(np.asarray(centre) + r * np.array(
            [math.sin(math.pi * i / rings) * math.cos(2 * math.pi * j / segments),
             math.sin(math.pi * i / rings) * math.sin(2 * math.pi * j / segments),
             math.cos(math.pi * i / rings)])) for i in range(rings + 1) for j in range(segments)]
        for i in range(rings):
            for j in range(segments):
                a, b = base + i * segments + j, base + i * segments + (j + 1) % segments
                f.append((a, b, b + segments, a + segments))
    # two materials: the room and the spheres are actors of different sizes,
    # which the vtk renderer draws with different depth offsets
    faces = ["f " + " ".join(map(str, q)) + "\n" for q in f]
    path.with_suffix(".mtl").write_text("newmtl room\nKd 0.7 0.7 0.7\nnewmtl ball\nKd 0.8 0.3 0.2\n")
    path.write_text(f"mtllib {path.with_suffix('.mtl').name}\n"
                    + "".join("v %r %r %r\n" % tuple(map(float, p)) for p in v)
                    + "usemtl room\n" + "".join(faces[:5]) + "usemtl ball\n" + "".join(faces[5:]))
    return path


def sphere_rad(path):
    """The same room and spheres as a Radiance scene (true spheres)."""
    (x0, x1), (y0, y1), (z0, z1) = ROOM
    quads = [[(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0)],
             [(x0, y0, z0), (x0, y0, z1), (x1, y0, z1), (x1, y0, z0)],
             [(x1, y0, z0), (x1, y0, z1), (x1, y1, z1), (x1, y1, z0)],
             [(x1, y1, z0), (x1, y1, z1), (x0, y1, z1), (x0, y1, z0)],
             [(x0, y1, z0), (x0, y1, z1), (x0, y0, z1), (x0, y0, z0)]]
    lines = ["void plastic grey 0 0 5 .5 .5 .5 0 0"]
    lines += [f"grey polygon w{k} 0 0 12 " + " ".join("%r %r %r" % p for p in q)
              for k, q in enumerate(quads)]
    lines += [f"grey sphere s{k} 0 0 4 %r %r %r %r" % (*c, r) for k, (c, r) in enumerate(SPHERES)]
    path.write_text("\n".join(lines) + "\n")
    return path


@pytest.fixture(scope="module")
def renderers(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("depth")
    made = {"vtk": open_renderer(sphere_obj(tmp / "room.obj")),
            "vtk-ssao": open_renderer(tmp / "room.obj", options=["ssao=1", "shadows=1"]),
            # the good preset: a skybox seen through the open ceiling, tone mapping
            "vtk-good": open_renderer(tmp / "room.obj", preset="good"),
            "radiance": open_renderer(sphere_rad(tmp / "room.rad")),
            # the picture's jitter and sampling between pixels are not the depth's
            "radiance-user": open_renderer(tmp / "room.rad", options=["-pj", ".9", "-ps", "4"])}
    yield made
    for r in made.values():
        r.close()


def check_cube(renderer, eye, n=N):
    """Every face's depth against the analytic one; returns the number of
    pixels compared and the largest relative error."""
    compared, worst = 0, 0.0
    for face in g.FACES:
        got = renderer.face_depth(eye, face, n)
        assert got.shape == (n, n) and got.dtype == np.float32
        want, clean = expected(eye, face, n)
        sky = clean & np.isinf(want)
        assert np.isinf(got[sky]).all(), f"{face}: a ray to the sky hit something"
        hit = clean & np.isfinite(want)
        assert np.isfinite(got[hit]).all(), f"{face}: a ray that hits a surface got inf"
        error = np.abs(got[hit] / want[hit] - 1)
        bad = np.argwhere(hit)[error > TOLERANCE]
        assert not len(bad), (f"{face}: {len(bad)} pixels off by more than 0.5 %, the "
                              f"worst {error.max():.4%}, at {bad[:3].tolist()}")
        border = np.zeros((n, n), bool)
        border[[0, -1], :] = border[:, [0, -1]] = True
        assert (clean & border).sum() > 3 * n, f"{face}: too few border pixels checked"
        assert clean.mean() > 0.8, f"{face}: most pixels must be away from silhouettes"
        compared += int(hit.sum())
        worst = max(worst, float(error.max(initial=0.0)))
    return compared, worst


@pytest.mark.parametrize("name", ["vtk", "vtk-ssao", "vtk-good", "radiance", "radiance-user"])
@pytest.mark.parametrize("eye", EYES)
def test_depth_is_the_distance_along_each_pixel_centres_ray(renderers, name, eye):
    compared, worst = check_cube(renderers[name], eye)
    print(f"{name} eye {eye}: {compared} pixels, worst {worst:.5%}")
    assert compared > 4 * N * N


def test_the_open_ceiling_is_inf_and_the_floor_is_not(renderers):
    eye = EYES[0]
    for name in ("vtk", "vtk-good", "radiance"):
        up = renderers[name].face_depth(eye, "pz", N)
        down = renderers[name].face_depth(eye, "nz", N)
        assert np.isinf(up[N // 4:3 * N // 4, N // 4:3 * N // 4]).all()
        assert np.isfinite(down).all()
        # straight down from the eye: its height above the floor
        assert abs(down[N // 2, N // 2] / math.hypot(eye[2], *(2 * 0.5 / N * np.ones(2)) * eye[2])
                   - 1) < 1e-3


@pytest.mark.parametrize("name", ["vtk", "radiance"])
def test_a_non_square_view_has_the_depth_of_its_own_rays(renderers, name):
    forward, up = np.array([0.6, 0.8, -0.1]), np.array([0.0, 0.0, 1.0])
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, up)
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    w, h, fov = 40, 24, 50.0
    got = renderers[name].view_depth(EYES[0], forward, up, fov, (w, h))
    assert got.shape == (h, w)
    t = math.tan(math.radians(fov) / 2)
    a = (2 * (np.arange(w) + 0.5) / w - 1) * t * w / h
    b = (1 - 2 * (np.arange(h) + 0.5) / h) * t
    want, _ = cast(EYES[0], forward + a[None, :, None] * right + b[:, None, None] * up)
    ok = np.isfinite(want)
    assert ok.mean() > 0.9
    error = np.abs(got[ok] / want[ok] - 1)
    assert np.percentile(error, 95) < TOLERANCE and np.isinf(got[~ok]).all()
