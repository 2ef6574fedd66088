"""Inject known faults into a copy of the code, one at a time, and check that a
test fails for each (issue 16): a fault no test catches is a claim no test protects.

    python tools/inject_faults.py            # every fault; exit 1 if any survives
    python tools/inject_faults.py e f l-px   # only these (names or prefixes)
    python tools/inject_faults.py --list

Each fault is a small source patch (an exact text replaced, so a patch that no
longer applies is an error, not a silent pass) applied to a temporary copy of
tour/ and tests/; the named test files run there with PYTHONPATH at the copy
(pytest -x: the first failing test kills the fault). Before the faults, the
same test files run once on the unpatched copy and must pass, or the table
would mean nothing. It lives in tools/ because it checks the tests, it
measures nothing (bench/ holds benchmarks).
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


@dataclass
class Fault:
    name: str
    what: str
    patches: list[tuple[str, str, str]]  # (file, old text, new text)
    tests: list[str]


def _turned_face(face: str, how: str) -> Fault:
    change = {"turned": "np.rot90(a)", "mirrored": "a[:, ::-1]"}[how]
    return Fault(
        f"l-{face}-{how}", f"face {face} of every loaded node {how} (the snapshot/movie scene)",
        [("tour/model.py",
          "        return CubeMap.load(self.faces, naming=self.naming, layout=self.layout,\n"
          "                            convention=self.convention)\n",
          "        cube = CubeMap.load(self.faces, naming=self.naming, layout=self.layout,\n"
          "                            convention=self.convention)\n"
          "        import numpy as np\n"
          f"        return CubeMap({{f: ({change} if f == {face!r} else a)\n"
          "                        for f, a in cube.faces.items()})\n")],
        ["tests/test_export_snapshot.py", "tests/test_export_movie.py"])


SKY = "tour/viewer/skybox.py"
SNAP = "tour/export/snapshot.py"
CLI = "tour/cli.py"
ATOMIC = "tour/atomic.py"
WEB = "tour/web/site.py"

FAULTS = [
    Fault("a", "viewer texture coordinates shifted by half a texel",
          [(SKY, "np.stack([col / m, 1 - row / m]", "np.stack([(col + 0.5) / m, 1 - row / m]")],
          ["tests/test_viewer_fidelity.py"]),
    Fault("k", "viewer texture coordinates two texels off",
          [(SKY, "np.stack([col / m, 1 - row / m]", "np.stack([(col + 2) / m, 1 - row / m]")],
          ["tests/test_viewer_fidelity.py"]),
    Fault("b", "POV-Ray's camera for the bottom face nz turned 180°",
          [("tour/conventions.py",
            "    return tuple(POVRAY_WORLD @ np.asarray(v) for v in g.FRAMES[face])\n",
            "    f, r, u = (POVRAY_WORLD @ np.asarray(v) for v in g.FRAMES[face])\n"
            "    return (f, -r, -u) if face == 'nz' else (f, r, u)\n")],
          ["tests/test_renderer_povray.py", "tests/test_conventions.py"]),
    Fault("b2", "POV-Ray's camera for the side face ny mirrored",
          [("tour/conventions.py",
            "    return tuple(POVRAY_WORLD @ np.asarray(v) for v in g.FRAMES[face])\n",
            "    f, r, u = (POVRAY_WORLD @ np.asarray(v) for v in g.FRAMES[face])\n"
            "    return (f, -r, u) if face == 'ny' else (f, r, u)\n")],
          ["tests/test_renderer_povray.py"]),
    Fault("b3", "the vtk renderer's bottom face nz turned 180°",
          [("tour/renderers/base.py", "        return self.view(eye, forward, up, 90.0, (n, n))\n",
            "        if face == 'nz':\n"
            "            up = -up\n"
            "        return self.view(eye, forward, up, 90.0, (n, n))\n")],
          ["tests/test_renderer_vtk.py"]),
    Fault("b4", "the vtk renderer's side face ny mirrored",
          [("tour/renderers/base.py", "        return self.view(eye, forward, up, 90.0, (n, n))\n",
            "        image = self.view(eye, forward, up, 90.0, (n, n))\n"
            "        return image[:, ::-1] if face == 'ny' else image\n")],
          ["tests/test_renderer_vtk.py"]),
    Fault("c", "write_atomic writes in place: no temporary file, no rename",
          [(ATOMIC,
            "    with replacing(path) as tmp:\n"
            "        with open(tmp, \"wb\") as f:\n",
            "    if True:\n"
            "        with open(path, \"wb\") as f:\n")],
          ["tests/test_atomic.py", "tests/test_tourfile.py"]),
    Fault("d", "the ACES tone map replaced by Reinhard",
          [("tour/images.py",
            "        num /= den\n        np.clip(num, 0, 1, out=num)\n",
            "        num = x / (1 + x)\n        np.clip(num, 0, 1, out=num)\n")],
          ["tests/test_images.py"]),
    Fault("e", "tour snapshot --projection equirect turned 90° in yaw",
          [(SNAP, "image = projections.equirect(cube, _even(size[0]), yaw_offset=offset)",
            "image = projections.equirect(cube, _even(size[0]), yaw_offset=offset + 90)")],
          ["tests/test_export_snapshot.py"]),
    Fault("f", "tour snapshot --projection cross mirrored",
          [(SNAP, 'image = join(world.resized(max(1, size[0] // 4)), "cross")',
            'image = join(world.resized(max(1, size[0] // 4)), "cross")[:, ::-1]')],
          ["tests/test_export_snapshot.py"]),
    Fault("g", "the fisheye dome master turned 90°",
          [(SNAP, 'yaw=view["yaw"] if looking else 0.0', 'yaw=view["yaw"] if looking else 90.0')],
          ["tests/test_export_snapshot.py"]),
    Fault("g2", "the fisheye dome master mirrored (in export/projections.py)",
          [("tour/export/projections.py", "    out = cube.sample(g.turn_yaw(d, -yaw_offset))\n",
            "    out = cube.sample(g.turn_yaw(d, -yaw_offset))[:, ::-1]\n")],
          ["tests/test_export_snapshot.py"]),
    Fault("h", "tour snapshot --overlays ignored by the command line",
          [(CLI, "projection=a.projection, overlays=a.overlays,",
            "projection=a.projection, overlays=False,")],
          ["tests/test_export_snapshot.py"]),
    Fault("i", "tour bake --force ignored by the command line",
          [(CLI, "force=a.force, options=a.option", "force=False, options=a.option")],
          ["tests/test_cli_options.py"]),
    Fault("j", "tour movie --path ignored by the command line",
          [(CLI, "movie(a.tour, a.output, node=a.node, path=a.path,",
            "movie(a.tour, a.output, node=a.node, path=None,")],
          ["tests/test_export_movie.py"]),
    Fault("n", "snapshot --exposure on 8-bit faces returns linear float (the old bug)",
          [(SNAP, "        return np.rint(srgb_encode(linear) * 255).astype(np.uint8)\n",
            "        return srgb_encode(linear)\n")],
          ["tests/test_export_snapshot.py"]),
    Fault("o", "tour bake --scheduler ignored by the command line",
          [(CLI, "renderer=a.renderer, up=a.up, workers=a.workers, scheduler=a.scheduler,\n",
            "renderer=a.renderer, up=a.up, workers=a.workers, scheduler=None,\n")],
          ["tests/test_cli_options.py"]),
    Fault("p", "tour convert --convention ignored by the command line",
          [(CLI, "convention=a.convention, to_convention", "convention=None, to_convention")],
          ["tests/test_cli_options.py"]),
    # The faults that the repaired assertions (issue 16, "cannot fail") now catch:
    Fault("q", "the plan's grid drawn every 2 m instead of every metre",
          [("tour/viewer/shapes.py", "    a = lines(segs, (0.32, 0.32, 0.36))\n",
            "    a = lines(segs[::2], (0.32, 0.32, 0.36))\n")],
          ["tests/test_viewer_mouse.py"]),
    Fault("r", "HDR faces read as float64",
          [("tour/images.py", "    return cv2.cvtColor(a, cv2.COLOR_BGR2RGB)\n",
            "    return cv2.cvtColor(a, cv2.COLOR_BGR2RGB).astype(np.float64)\n")],
          ["tests/test_faceio.py"]),
    Fault("s", "the viewer's screenshot() includes the HUD text",
          [("tour/viewer/viewer.py", "        out = self.scene.capture(chrome=chrome)\n",
            "        out = self.scene.capture(chrome=True)\n")],
          ["tests/test_viewer_api.py"]),
    *[_turned_face(f, how) for f in ("px", "nx", "py", "ny", "pz", "nz")
      for how in ("turned", "mirrored")],
    Fault("m-rename", "a failed write renamed into place anyway (a partial file)",
          [(ATOMIC, "        yield tmp\n        os.replace(tmp, path)\n    finally:\n",
            "        yield tmp\n    finally:\n        os.replace(tmp, path)\n")],
          ["tests/test_atomic.py"]),
    Fault("m-tour", "the tour file written in place (partial on a failed write)",
          [("tour/tourfile.py", '    write_atomic(path, text.encode("utf-8"))\n',
            '    path.write_bytes(text.encode("utf-8"))\n')],
          ["tests/test_atomic.py"]),
    Fault("m-manifest", "the bake manifest written in place (partial on a failed write)",
          [("tour/bake/manifest.py", "        write_atomic(self.path, text.encode())\n",
            "        self.path.write_bytes(text.encode())\n")],
          ["tests/test_atomic.py"]),
    Fault("m-image", "images written in place (partial on a failed write)",
          [("tour/images.py", "        with replacing(path, \".hdr\" if suffix in HDR_SUFFIXES else suffix) as tmp:\n"
            "            _encode(path, tmp, image, suffix, quality)\n",
            "        _encode(path, str(path), image, suffix, quality)\n")],
          ["tests/test_atomic.py"]),
    Fault("w-keys", "the keys 1-9 take the links in reverse (another order than the menu's)",
          [("tour/viewer/actions.py", "    links = v.tour.neighbours(v.node)\n    k = int",
            "    links = v.tour.neighbours(v.node)[::-1]\n    k = int")],
          ["tests/test_neighbour_walk.py"]),
    Fault("w-info", "tour info numbers the links in reverse",
          [("tour/info.py", "for i, target in enumerate(graph[nid], 1)]",
            "for i, target in enumerate(graph[nid][::-1], 1)]")],
          ["tests/test_neighbour_walk.py"]),
    Fault("w-walk", "the ways back come before a node's own links",
          [("tour/model.py", "list(dict.fromkeys(own[nid] + back[nid]))",
            "list(dict.fromkeys(back[nid] + own[nid]))")],
          ["tests/test_neighbour_walk.py"]),
    Fault("h-decode", "tour info decodes every face to learn its size",
          [("tour/info.py", "size = str(facesize.face_size(node.faces, node.naming, node.layout))",
            "size = str(node.load_cube().size)")],
          ["tests/test_headers.py"]),
    Fault("h-window", "an EXR header's size ignores the data window's origin",
          [("tour/headers.py", "width, height = xmax - xmin + 1, ymax - ymin + 1",
            "width, height = xmax + 1, ymax + 1")],
          ["tests/test_headers.py"]),
    Fault("w-bottom", "tour web: PSV's bottom face not turned 180°",
          [("tour/conventions.py", '"bottom": (-Y, X, -Z)}', '"bottom": (-Y, -X, Z)}')],
          ["tests/test_web_export.py"]),
    Fault("w-stairs", "tour web: a hotspot to the floor above at half the eye height down",
          [(WEB, "centre[2] = -t.eye_height", "centre[2] = -t.eye_height / 2")],
          ["tests/test_web_export.py"]),
    Fault("w-offset", "tour web: a photograph's yaw_offset left out of its faces",
          [(WEB, "cube = world_cube(cube, node.yaw_offset)", "cube = world_cube(cube, 0)")],
          ["tests/test_web_export.py"]),
    Fault("w-listing", "tour web: files listed by an earlier export removed without the inside check",
          [("tour/web/__init__.py", '            path = inside(out, out / name, "the output folder")',
            "            path = out / name")],
          ["tests/test_web_export.py"]),
    Fault("w-deeplink", "the web page ignores the deep link's yaw",
          [("tour/web/viewer.js", "goto(id, { yaw: h.yaw !== undefined ? h.yaw : v.yaw",
            "goto(id, { yaw: v.yaw")],
          ["tests/test_web_chromium.py"]),
    Fault("q-shadows", "bake --quality good: no shadow maps",
          [("tour/renderers/vtk.py", '"good": {"sky": True, "shadows": True,',
            '"good": {"sky": True, "shadows": False,')],
          ["tests/test_bake_quality.py"]),
    Fault("q-sky", "bake --quality good: a flat background instead of the sky",
          [("tour/renderers/vtk.py", '"good": {"sky": True,', '"good": {"sky": False,')],
          ["tests/test_bake_quality.py"]),
    Fault("q-env", "bake --environment ignored: the procedural sky instead",
          [("tour/renderers/vtk.py", "skybox(environment_faces(self.environment))",
            "skybox(environment_faces(None))")],
          ["tests/test_bake_quality.py"]),
    Fault("q-camera-lights", "bake --quality good: lights follow each face's camera",
          [("tour/renderers/vtk.py", "            light.SetLightTypeToSceneLight()",
            "            light.SetLightTypeToCameraLight()")],
          ["tests/test_bake_quality.py"]),
    Fault("q-doors", "bake --open leaves nothing out",
          [("tour/renderers/vtk_scene.py",
            "actors = [a for a in actors if not inside_any(a.GetBounds(), boxes)]",
            "actors = list(actors)")],
          ["tests/test_bake_coverage.py"]),
    Fault("q-rad-materials", "radiance: a model's MTL colours dropped (all white)",
          [("tour/renderers/radiance_model.py",
            'out.append(f"void plastic {name} 0 0 5 {r:.4f} {g:.4f} {b:.4f} 0 0")',
            'out.append(f"void plastic {name} 0 0 5 0.7 0.7 0.7 0 0")')],
          ["tests/test_renderer_radiance.py"]),
    Fault("o-tilt", "object nodes: the orbit camera looks up where it should look down",
          [("tour/orbit.py", "    forward, _, up = g.view_basis(pan, -tilt)\n",
            "    forward, _, up = g.view_basis(pan, tilt)\n")],
          ["tests/test_object_bake.py"]),
    Fault("o-cut", "object nodes: --cut keeps what is above the height, not below",
          [("tour/renderers/vtk.py", "plane.SetNormal(0.0, 0.0, -1.0)", "plane.SetNormal(0.0, 0.0, 1.0)")],
          ["tests/test_object_bake.py"]),
    Fault("o-drag", "object nodes: a drag rounds frames instead of truncating",
          [("tour/viewer/object_node.py", "            whole = math.trunc(self._carry[i])",
            "            whole = round(self._carry[i])")],
          ["tests/test_object_viewer.py"]),
    Fault("o-spots", "object nodes: hotspots drawn at the window's left edge of a letterboxed frame",
          [("tour/viewer/object_node.py", "left=(W - w) // 2, top=(H - h) // 2",
            "left=0, top=(H - h) // 2")],
          ["tests/test_object_viewer.py"]),
]


VTK, RAD, DEPTH_EXACT = "tour/renderers/vtk.py", "tour/renderers/radiance.py", "tests/test_depth_exact.py"
FAULTS += [  # depth in the bake (issue 11)
    Fault("z-linear", "vtk depth: the z-buffer value taken as the distance (not linearised)",
          [(VTK, "    axis = projection[2, 3] / (ndc + projection[2, 2])\n",
            "    axis = window_z\n")], [DEPTH_EXACT]),
    Fault("z-axis", "vtk depth: the distance along the view axis, not along the ray",
          [(VTK, "    out = axis * np.sqrt(1 + sx[None, :] ** 2 + sy[:, None] ** 2)",
            "    out = axis * np.ones((h, w))")], [DEPTH_EXACT]),
    Fault("z-half", "vtk depth: rays through the pixels' corners, half a pixel off their centres",
          [(VTK, "    sx = (2 * (np.arange(w) + 0.5) / w - 1) / projection[0, 0]",
            "    sx = (2 * np.arange(w) / w - 1) / projection[0, 0]")], [DEPTH_EXACT]),
    Fault("z-offset", "vtk depth read with the actors' depth offsets on (they move the z-buffer)",
          [(VTK, "        vtkMapper.SetResolveCoincidentTopologyToOff()\n",
            "        vtkMapper.SetResolveCoincidentTopologyToPolygonOffset()\n")], [DEPTH_EXACT]),
    Fault("z-flip", "radiance depth: rpict's -z rows taken bottom first",
          [(RAD, "        depth = data.reshape(h, w)\n", "        depth = data.reshape(h, w)[::-1]\n")],
          [DEPTH_EXACT]),
    Fault("z-jitter", "radiance depth: the user's pixel jitter and sampling (-pj, -ps) kept",
          [(RAD, 'DEPTH_ARGS = ["-ps", "1", "-pj", "0", "-ab", "0"]',
            'DEPTH_ARGS = ["-ab", "0"]')],
          [DEPTH_EXACT]),
    Fault("z-miss", "radiance depth: a ray that hits nothing keeps rpict's 1e10",
          [(RAD, "np.where(depth < MISSED, depth, np.inf)", "depth")], [DEPTH_EXACT]),
    Fault("z-resume", "bake: the depth face not among a face's files (a lost depth file stays lost)",
          [("tour/bake/__init__.py", "            if depth_size:\n                files.append(",
            "            if False:\n                files.append(")],
          ["tests/test_bake_depth.py"]),
    Fault("z-nodrop", "bake --no-depth leaves the depth files it had baked",
          [("tour/bake/manifest.py",
            "        self._remove({rel: d for rel, d in old.items() if rel not in files})\n", "")],
          ["tests/test_bake_depth.py"]),
    Fault("z-values", "validate: a NaN depth taken for a distance",
          [("tour/depth.py", "        bad = ~(a > 0)  # NaN, zero, negative and -inf alike",
            "        bad = a <= 0")], ["tests/test_bake_depth.py"]),
]

def make_copy(into: Path) -> Path:
    """A copy of tour/ and tests/ (what faults patch), the rest linked."""
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc")
    for name in ("tour", "tests"):
        shutil.copytree(ROOT / name, into / name, ignore=ignore)
    for name in ("README.md", "pyproject.toml", "tours", "assets", "docs", "bench"):
        if (ROOT / name).exists():
            (into / name).symlink_to(ROOT / name)
    return into


def apply(copy: Path, fault: Fault) -> None:
    for file, old, new in fault.patches:
        path = copy / file
        text = path.read_text()
        if text.count(old) != 1:
            raise SystemExit(f"fault {fault.name}: {file} holds the text to patch "
                             f"{text.count(old)} times, not once; update the fault")
        path.write_text(text.replace(old, new))


def run_tests(copy: Path, tests: list[str]) -> tuple[int, float, str]:
    """pytest's exit status, the seconds it took and the first failing test."""
    env = {**os.environ, "PYTHONPATH": str(copy), "PYTHONDONTWRITEBYTECODE": "1"}
    start = time.monotonic()
    r = subprocess.run([sys.executable, "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider",
                        "-o", "addopts=", "-rfE", *tests], cwd=copy, env=env,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    failed = [line.split()[1] for line in r.stdout.splitlines()
              if line.startswith(("FAILED ", "ERROR ")) and len(line.split()) > 1]
    return r.returncode, time.monotonic() - start, (failed[0] if failed else "")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("only", nargs="*", help="fault names or prefixes (default: all)")
    p.add_argument("--list", action="store_true", help="list the faults and exit")
    p.add_argument("--no-baseline", action="store_true", help="skip the unpatched run")
    a = p.parse_args(argv)
    faults = [f for f in FAULTS if not a.only or any(f.name == o or f.name.startswith(o + "-")
                                                     for o in a.only)]
    if a.list or not faults:
        for f in FAULTS:
            print(f"{f.name:14} {f.what}  [{' '.join(Path(t).name for t in f.tests)}]")
        return 0 if faults else 2
    with tempfile.TemporaryDirectory(prefix="tour-faults-") as tmp:
        if not a.no_baseline:
            tests = sorted({t for f in faults for t in f.tests})
            rc, secs, first = run_tests(make_copy(Path(tmp) / "base"), tests)
            print(f"{'baseline':14} {'passed' if rc == 0 else 'FAILED':8} {secs:6.1f} s  "
                  f"unpatched: {' '.join(Path(t).name for t in tests)}", flush=True)
            if rc != 0:
                print(f"the tests fail without any fault ({first}): fix them first",
                      file=sys.stderr)
                return 2
        survived = []
        for k, fault in enumerate(faults):
            copy = make_copy(Path(tmp) / f"f{k}")
            apply(copy, fault)
            rc, secs, first = run_tests(copy, fault.tests)
            # pytest: 1 = a test failed; 2-4 = errors (collection, usage); 5 = no tests
            verdict = "killed" if rc in (1, 2, 3) else "SURVIVED"
            if verdict == "SURVIVED":
                survived.append(fault.name)
            print(f"{fault.name:14} {verdict:8} {secs:6.1f} s  {fault.what}"
                  + (f"\n{'':24}by {first}" if first else ""), flush=True)
            shutil.rmtree(copy, ignore_errors=True)
    print(f"{len(faults) - len(survived)} of {len(faults)} faults killed"
          + (f"; survived: {' '.join(survived)}" if survived else ""))
    return 1 if survived else 0


if __name__ == "__main__":
    sys.exit(main())
