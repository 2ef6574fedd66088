"""Debian's Chromium, headless, driven through the DevTools protocol by Playwright:
the exported web page opened as a person opens it, with every console message
and every request it makes recorded."""

from __future__ import annotations

import io
import os
import signal
import subprocess
import sys
import time
from contextlib import contextmanager
from pathlib import Path

import numpy as np
from PIL import Image

ROOT = Path(__file__).resolve().parents[1]
CHROMIUM = "/usr/bin/chromium"
#: --no-sandbox: Chromium as root has none; SwiftShader: WebGL on the CPU
#: (headless Chromium has no GPU here); the rest keeps it from calling home.
ARGS = ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
        "--disable-background-networking", "--disable-component-update", "--disable-sync",
        "--no-first-run", "--disable-default-apps", "--disable-extensions"]
#: Everything the page draws over the panorama, hidden when pixels are compared.
OVERLAYS = ".psv-navbar, .psv-map, .psv-markers, #caption, #floors, #nodes-toggle, #nodes " \
           "{display: none !important}"


@contextmanager
def chromium():
    """One headless browser (Playwright's own browsers are not used)."""
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=ARGS, headless=True)
        try:
            yield browser
        finally:
            browser.close()


class TourPage:
    """A page of the exported tour with what it logged and asked for."""

    def __init__(self, browser, base: str, size=(960, 640)):
        self.base = base
        self.page = browser.new_page(viewport={"width": size[0], "height": size[1]})
        self.errors: list[str] = []
        self.requests: list[str] = []
        self.page.on("console", lambda m: m.type == "error" and self.errors.append(m.text))
        self.page.on("pageerror", lambda e: self.errors.append(f"uncaught: {e}"))
        self.page.on("requestfailed", lambda r: self.errors.append(f"failed: {r.url}"))
        self.page.on("request", lambda r: self.requests.append(r.url))

    def open(self, fragment: str = "", timeout: float = 60) -> "TourPage":
        """Open index.html (with ``#fragment``) and wait for its node's full
        frame and the view the fragment asks for: on the page already open,
        only the address's fragment changes, and the page turns to it on its
        hashchange event, after the node shown meets wait_node."""
        self.page.goto(self.base + "index.html" + (f"#{fragment}" if fragment else ""))
        self.wait_node(None, timeout)
        asked = {k: float(v) for k, v in (kv.split("=", 1) for kv in fragment.split("&") if "=" in kv)
                 if k in ("yaw", "pitch", "fov")}
        if asked:
            self.page.wait_for_function(
                "asked => { const v = window.tourWeb.view();"
                " const off = (k, a, b) => k === 'yaw' ? Math.abs(((a - b + 540) % 360) - 180) : Math.abs(a - b);"
                " return Object.keys(asked).every(k => off(k, v[k], asked[k]) < 0.01); }",
                arg=asked, timeout=timeout * 1000)
            self.frame()
        return self

    def wait_node(self, node: str | None, timeout: float = 60) -> "TourPage":
        """Wait until ``node`` (any when None) is shown and the address says so."""
        want = "null" if node is None else repr(node)
        self.page.wait_for_function(
            f"(want => document.body.dataset.node && !document.body.dataset.loading && "
            f"(want === null || document.body.dataset.node === want) && "
            f"location.hash.indexOf('node=' + encodeURIComponent(document.body.dataset.node)) > 0)"
            f"({want})", timeout=timeout * 1000)
        self.frame()
        return self

    def frame(self) -> None:
        """Wait for two animation frames: what was asked is now drawn."""
        self.page.evaluate("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")

    def hash(self) -> dict:
        """The deep link in the address, as a dict (numbers as floats)."""
        text = self.page.evaluate("location.hash").lstrip("#")
        out = dict(kv.split("=", 1) for kv in text.split("&") if "=" in kv)
        from urllib.parse import unquote

        return {k: (unquote(v) if k == "node" else float(v)) for k, v in out.items()}

    def pixels(self, selector: str | None = None) -> np.ndarray:
        shot = self.page.locator(selector).screenshot() if selector else self.page.screenshot()
        return np.asarray(Image.open(io.BytesIO(shot)).convert("RGB"))

    def outside(self) -> list[str]:
        """Requests that left the folder (data: and blob: URIs stay inside the page)."""
        return [u for u in self.requests if not u.startswith((self.base, "data:", "blob:"))]

    def close(self) -> None:
        self.page.close()


@contextmanager
def served(tour_file, *options):
    """`tour serve TOUR --port 0` running; yields (address, folder served).
    Stopped by Ctrl-C (SIGINT), which must end it with status 0, no
    traceback, and the temporary folder gone."""
    # -X faulthandler: SIGABRT prints every thread's stack, should Ctrl-C not stop it
    proc = subprocess.Popen([sys.executable, "-X", "faulthandler", "-m", "tour", "serve",
                             str(tour_file), "--port", "0",
                             *map(str, options)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, env={**os.environ, "PYTHONPATH": str(ROOT)})
    folder = None
    try:
        line = proc.stdout.readline()
        assert line.startswith("serving http://127.0.0.1:"), (line, proc.stderr.read())
        words = line.split()
        folder = Path(words[3])
        yield words[1], folder
    finally:
        if proc.poll() is None:
            proc.send_signal(signal.SIGINT)
        try:
            out, err = proc.communicate(timeout=20)
        except subprocess.TimeoutExpired:
            proc.send_signal(signal.SIGABRT)
            out, err = proc.communicate(timeout=20)
            raise AssertionError(f"tour serve did not stop on Ctrl-C within 20 s; where it was:\n{err}")
    assert proc.returncode == 0 and "Traceback" not in err, (proc.returncode, err)
    assert not folder.exists(), f"tour serve left {folder} behind"


def wait(predicate, timeout: float = 10.0, step: float = 0.05):
    """Poll ``predicate`` until it returns a true value (returned) or time runs out."""
    end = time.monotonic() + timeout
    while True:
        value = predicate()
        if value or time.monotonic() > end:
            return value
        time.sleep(step)
