"""`tour export --to vrml|geomview|radiance` checked in the real programs
(issue 13): view3dscene (Debian) under Xvfb for VRML97, geomview (Debian) for
OOGL, Radiance's rpict (pyradiance) for the colorpict sky. Direction-coloured
faces: at each of six views the picture shows the directions it should."""

from __future__ import annotations

import math
import os
import shutil
import subprocess

import numpy as np
import pytest
from PIL import Image

from tour.formats import export_tour
from tour.model import View
from format_views import FOV, SIZE, VIEWS, one_room, shown_errors
from xdisplay import display  # noqa: F401  (the fixture)


@pytest.mark.slow
def test_view3dscene_shows_the_vrml_background_where_it_should(tmp_path, display):
    if not shutil.which("view3dscene"):
        pytest.fail("needs view3dscene: apt-get install view3dscene")
    for k, (yaw, pitch) in enumerate(VIEWS):
        # The world's Viewpoint is the node's initial view: one export per view.
        site = export_tour(one_room(tmp_path / f"v{k}", view=View(yaw=yaw, pitch=pitch, fov=FOV)),
                           "vrml", tmp_path / f"site{k}")
        shot = tmp_path / f"shot{k}.png"
        run = subprocess.run(["view3dscene", str(site / "000-n0.wrl"), "--screenshot", "0",
                              str(shot), "--geometry", f"{SIZE}x{SIZE}"],
                             env={**os.environ, "DISPLAY": display}, capture_output=True,
                             text=True, timeout=120)
        assert run.returncode == 0 and shot.is_file(), run.stderr
        image = np.asarray(Image.open(shot).convert("RGB"))
        assert image.shape[:2] == (SIZE, SIZE)
        err = shown_errors(image, yaw, pitch)
        assert err.max() < 3.0, (yaw, pitch, err.round(1))


GEOMVIEW_COMMANDS = """(progn
 (new-camera shot)
 (normalization allgeoms none)
 (bbox-draw allgeoms no)
 (merge camera shot {{ perspective 1 fov {fov} near 0.01 far 100 }})
 (merge window shot {{ size {size} {size} }})
{shots}
 (exit))
"""


def camera_transform(yaw: float, pitch: float) -> str:
    """Geomview's camera-to-world transform (row vectors: the camera's x, y,
    z and origin) for a camera looking at (yaw, pitch) of ours; a Geomview
    camera looks along its -z with +y up."""
    y, p = math.radians(yaw), math.radians(pitch)
    f = np.array([math.sin(y) * math.cos(p), math.cos(y) * math.cos(p), math.sin(p)])
    r = np.array([math.cos(y), -math.sin(y), 0.0])
    u = np.cross(r, f)
    rows = [*r, 0, *u, 0, *(-f), 0, 0, 0, 0, 1]
    return "{ " + " ".join(f"{v:.9f}" for v in rows) + " }"


@pytest.mark.slow
def test_geomview_shows_the_cube_where_it_should(tmp_path, display):
    if not shutil.which("geomview"):
        pytest.fail("needs geomview: apt-get install geomview")
    path = one_room(tmp_path, yaw_offset=30.0)  # the OOGL cube is turned into world directions
    site = export_tour(path, "geomview", tmp_path / "site")
    shots = "\n".join(f" (xform-set shot {camera_transform(yaw, pitch)})\n"
                      f" (redraw shot)\n (snapshot shot {tmp_path / f'shot{k}.ppm'} ppmscreen)"
                      for k, (yaw, pitch) in enumerate(VIEWS))
    (tmp_path / "shots.gcl").write_text(GEOMVIEW_COMMANDS.format(fov=FOV, size=SIZE, shots=shots))
    run = subprocess.run(["geomview", "-nopanels", "000-n0.oogl", "-c", str(tmp_path / "shots.gcl")],
                         cwd=site, env={**os.environ, "DISPLAY": display}, capture_output=True,
                         text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    for k, (yaw, pitch) in enumerate(VIEWS):
        image = np.asarray(Image.open(tmp_path / f"shot{k}.ppm").convert("RGB"))
        assert image.shape[:2] == (SIZE, SIZE)
        err = shown_errors(image, yaw, pitch, yaw_offset=30.0)
        assert err.max() < 3.0, (yaw, pitch, err.round(1))


@pytest.mark.slow
def test_rpict_sees_the_colorpict_sky_where_it_should(tmp_path):
    from tour.images import read_image, srgb_encode
    from tour.renderers.radiance import _env, _tool

    path = one_room(tmp_path, yaw_offset=30.0)  # passed to cube.cal: the sky is in world directions
    site = export_tour(path, "radiance", tmp_path / "site")
    with open(tmp_path / "sky.oct", "wb") as f:
        subprocess.run([_tool("oconv"), "000-n0.rad"], cwd=site, stdout=f, check=True,
                       env=_env(), timeout=60)
    for k, (yaw, pitch) in enumerate(VIEWS):
        y, p = math.radians(yaw), math.radians(pitch)
        d = (math.sin(y) * math.cos(p), math.cos(y) * math.cos(p), math.sin(p))
        up = (0, 0, 1) if abs(pitch) < 80 else (math.sin(y), math.cos(y), 0)
        if pitch > 80:
            up = tuple(-v for v in up)  # looking up, the top of the picture is behind
        shot = tmp_path / f"view{k}.hdr"
        with open(shot, "wb") as f:
            run = subprocess.run([_tool("rpict"), "-vtv", "-vp", "0", "0", "0", "-vd", *map(str, d),
                                  "-vu", *map(str, up), "-vh", str(FOV), "-vv", str(FOV),
                                  "-x", str(SIZE), "-y", str(SIZE), "-ps", "1", "-pj", "0",
                                  "-pa", "0", "-dj", "0", str(tmp_path / "sky.oct")],
                                 cwd=site, stdout=f, stderr=subprocess.PIPE, env=_env(), timeout=120)
        assert run.returncode == 0, run.stderr
        image = srgb_encode(np.clip(read_image(shot)[..., :3], 0, 1)) * 255
        err = shown_errors(image, yaw, pitch, yaw_offset=30.0)
        assert err.max() < 3.0, (yaw, pitch, err.round(1))
