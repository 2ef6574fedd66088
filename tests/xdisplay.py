"""A fresh X display under Xvfb for tests that open real windows (`tour run`,
view3dscene, geomview): the one fixture they share, ``display`` (":N")."""

from __future__ import annotations

import os
import shutil
import subprocess

import pytest


@pytest.fixture
def display():
    """Xvfb on a display it picks itself (-displayfd), 1600×1000×24, no TCP;
    stopped after the test."""
    if not shutil.which("Xvfb"):
        pytest.fail("needs Xvfb: apt-get install xvfb")
    r, w = os.pipe()
    xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(w), "-screen", "0", "1600x1000x24",
                             "-nolisten", "tcp"], pass_fds=(w,), stderr=subprocess.DEVNULL)
    os.close(w)
    with os.fdopen(r) as f:
        number = f.readline().strip()   # Xvfb picks a free display and tells us
    try:
        yield f":{number}"
    finally:
        xvfb.terminate()
        xvfb.wait(10)
