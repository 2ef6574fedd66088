"""Viewer performance on this machine: frames per second while turning,
jump latency, and memory over a long tour.

    PYTHONPATH=. python bench/bench_viewer.py            # full: 1280×720, 2048² faces
    PYTHONPATH=. python bench/bench_viewer.py --quick    # smaller, for a smoke run

Offscreen (EGL) windows throughout. Frame times include glFinish, so they
are what the GPU (here Mesa llvmpipe on the CPU) really spent. Compared in
the same run: a naive pyvista skybox (pv.cubemap_from_filenames + to_skybox in
a default Plotter, which multisamples) and a bare vtkSkybox without
anti-aliasing.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import psutil
import vtk
from machine import describe  # bench/ is on the path: the script's own folder
from PIL import Image

from tour import CubeMap
from tour import geometry as g
from tour.model import Link, Node, Tour
from tour.render_window import render_window
from tour.viewer import Viewer
from tour.viewer.actions import look_toward

WINDOW = (1280, 720)


def machine(window) -> str:
    window.Render()                # capabilities are known once a context exists
    caps = window.ReportCapabilities() or ""
    gl = next((ln.split(":", 1)[1].strip() for ln in caps.splitlines()
               if "renderer string" in ln), "unknown")
    return f"{describe()}; GL renderer: {gl}; VTK {vtk.vtkVersion.GetVTKVersion()}"


def procedural_cube(n: int, seed: int) -> CubeMap:
    """Smooth but structured faces (a few hundred waves), uint8."""
    rng = np.random.default_rng(seed)
    waves = rng.normal(size=(3, 6, 3)) * 6
    faces = {}
    for f in g.FACES:
        d = g.face_directions(f, n).astype(np.float32)
        d /= np.linalg.norm(d, axis=-1, keepdims=True)
        out = np.zeros((n, n, 3), np.float32)
        for c in range(3):
            for k, w in enumerate(waves[c]):
                out[..., c] += np.sin(d @ w.astype(np.float32) + k)
        faces[f] = np.clip(128 + 20 * out, 0, 255).astype(np.uint8)
    return CubeMap(faces)


def save_jpegs(cube: CubeMap, folder: Path) -> str:
    folder.mkdir(parents=True, exist_ok=True)
    for f, a in cube.faces.items():
        Image.fromarray(a).save(folder / f"{f}.jpg", quality=90)
    return str(folder / "{face}.jpg")


def turning(render, frames: int, budget_s: float) -> float:
    """Median fps over up to ``frames`` frames of ``render(i)``."""
    times, t_end = [], time.perf_counter() + budget_s
    for i in range(frames):
        t = time.perf_counter()
        render(i)
        times.append(time.perf_counter() - t)
        if time.perf_counter() > t_end and len(times) >= 3:
            break
    return 1.0 / statistics.median(times[1:] if len(times) > 2 else times)


def ours(cube, overlays: bool):
    """A frame function turning our viewer (with or without the plan inset
    and two hotspots), and the viewer to close."""
    links = [Link("b"), Link("c")] if overlays else []
    nodes = {"a": Node("a", 0, 0, links=links), "b": Node("b", 3, 1), "c": Node("c", -2, 3)}
    tour = Tour("bench", nodes, "a")
    v = Viewer(tour, size=WINDOW, offscreen=True, transition="none", loader=lambda _: cube)
    v.scene.plan.set_visible(overlays)
    win = v.scene.window
    if not overlays:
        print("  machine:", machine(win))

    def frame(i):
        v.look(yaw=i * 1.5, pitch=10 * np.sin(i / 20))
        v.render()
        win.WaitForCompletion()
    return frame, v


def _cube_texture(cube) -> vtk.vtkTexture:
    from tour.viewer.textures import image_data

    t = vtk.vtkTexture()
    t.CubeMapOn()
    t.InterpolateOn()
    t.MipmapOff()
    for i, f in enumerate(g.FACES):
        t.SetInputDataObject(i, image_data(cube[f]))
    return t


def bare_skybox(cube):
    win = render_window()
    win.SetSize(*WINDOW)
    ren = vtk.vtkRenderer()
    win.AddRenderer(ren)
    sky = vtk.vtkSkybox()
    sky.SetTexture(_cube_texture(cube))
    ren.AddActor(sky)
    cam = ren.GetActiveCamera()
    cam.SetViewAngle(90)

    def frame(i):
        cam.SetPosition(0, 0, 0)
        cam.SetFocalPoint(*g.direction(i * 1.5, 10 * np.sin(i / 20)))
        cam.SetViewUp(0, 0, 1)
        win.Render()
        win.WaitForCompletion()
    return frame, win


def fps_pyvista(cube, folder: Path, frames) -> float:
    import pyvista as pv

    paths = []
    for f in g.FACES:
        p = folder / f"pv_{f}.png"
        Image.fromarray(cube[f]).save(p)
        paths.append(str(p))
    texture = pv.cubemap_from_filenames(paths)
    pl = pv.Plotter(off_screen=True, window_size=list(WINDOW))
    pl.add_actor(texture.to_skybox())
    pl.set_background("black")
    pl.camera.position = (0, 0, 0)
    pl.camera.view_angle = 90
    pl.show(auto_close=False)

    def frame(i):
        pl.camera.focal_point = tuple(g.direction(i * 1.5, 10 * np.sin(i / 20)))
        pl.camera.up = (0, 0, 1)
        pl.render()
        pl.ren_win.WaitForCompletion()
    fps = turning(frame, frames, 30)
    samples = pl.ren_win.GetMultiSamples()
    pl.close()
    print(f"  pyvista Plotter multisamples: {samples}")
    return fps


def jump_latency(cube, pattern, rounds) -> tuple[float, float]:
    """Median ms from a hotspot click to the first frame: a prefetched
    neighbour, and a cold node of six JPEG faces (first, low-resolution frame)."""
    nodes = {"a": Node("a", 0, 0, links=[Link("b")]), "b": Node("b", 4, 0)}
    for i in range(rounds):
        # Unlinked, so nothing prefetches them; the jump is goto(), what a click calls.
        nodes[f"cold{i}"] = Node(f"cold{i}", 0, 4 + i, faces=pattern)
    tour = Tour("bench", nodes, "a")
    cubes = {"a": cube, "b": procedural_cube(cube.size, 9)}
    from tour.viewer.cache import jpeg_preview

    v = Viewer(tour, size=WINDOW, offscreen=True, transition="none", cache_mb=4096,
               loader=lambda nid: cubes[nid] if nid in cubes else tour.nodes[nid].load_cube(),
               preview=lambda nid: None if nid in cubes else jpeg_preview(tour.nodes[nid]))
    win = v.scene.window
    v.cache.load_now("b")
    warm = []
    for i in range(rounds):
        target = "b" if v.state.node == "a" else "a"
        look_toward(v, target)
        v.look(pitch=-20)
        v.render()
        v.cache.load_now(target)
        while v.idle():           # what the window's timer does while you look around
            pass
        x, y = v.hotspot_pixel(target)
        t = time.perf_counter()
        v.click(x, y)
        v.render()
        win.WaitForCompletion()
        warm.append(time.perf_counter() - t)
        assert v.state.node == target
    cold = []
    for i in range(rounds):
        v.goto("a")
        v.settle()
        v.cache.prefetch([])          # nothing else queued: a truly cold start
        t = time.perf_counter()
        v.goto(f"cold{i}")
        v.render()
        win.WaitForCompletion()
        cold.append(time.perf_counter() - t)
        assert v.scene.sky.pyramid.preview
        v.settle()
    v.close()
    return 1000 * statistics.median(warm), 1000 * statistics.median(cold)


def memory(n, folder: Path, nodes=200, jumps=1000, budget_mb=128) -> None:
    """RSS over a long tour: base after the first node, then every 100 jumps."""
    patterns = [save_jpegs(procedural_cube(n, s), folder / f"mem{s}") for s in range(4)]
    side = 20
    tour_nodes = {}
    for k in range(nodes):
        x, y = k % side, k // side
        links = [Link(f"n{k + 1}")] if x < side - 1 and k + 1 < nodes else []
        links += [Link(f"n{k + side}")] if k + side < nodes else []
        tour_nodes[f"n{k}"] = Node(f"n{k}", 3.0 * x, 3.0 * y, faces=patterns[k % 4], links=links)
    tour = Tour("memory", tour_nodes, "n0")
    v = Viewer(tour, size=(640, 360), offscreen=True, transition="none", cache_mb=budget_mb)
    proc = psutil.Process()
    rng = np.random.default_rng(0)
    v.render()
    v.settle()
    base = proc.memory_info().rss
    per_node = v.cache.get(v.state.node).nbytes
    samples = []
    for j in range(1, jumps + 1):
        v.goto(str(rng.choice(tour.neighbours(v.state.node))))
        v.render()
        if j % 100 == 0:
            time.sleep(0.2)
            samples.append(proc.memory_info().rss)
    v.close()
    mb = lambda b: b / 2**20  # noqa: E731
    print(f"  {nodes} nodes of 6×{n}² JPEG, {jumps} random jumps, --cache-mb {budget_mb} "
          f"({mb(per_node):.1f} MB per node's pyramid)")
    print(f"  RSS after the first node (base): {mb(base):.0f} MB")
    print("  RSS every 100 jumps (MB): " + " ".join(f"{mb(s):.0f}" for s in samples))
    pool = max(32, budget_mb // 4)
    print(f"  max over base: {mb(max(samples) - base):.0f} MB (cache budget {budget_mb} MB "
          f"+ texture pool {pool} MB = {budget_mb + pool} MB); "
          f"growth over the second half of the jumps: {mb(samples[-1] - samples[len(samples) // 2 - 1]):+.0f} MB")


def main(argv=None) -> int:
    a = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    a.add_argument("--quick", action="store_true", help="512² faces, fewer frames and jumps")
    a.add_argument("--memory-only", action="store_true", help=argparse.SUPPRESS)
    a.add_argument("--cache-mb", type=int, help="cache budget of the memory run (default 128)")
    args = a.parse_args(argv)
    if args.memory_only:     # in a fresh process, so the base is not the other parts' leftovers
        with tempfile.TemporaryDirectory() as tmp:
            memory(256 if args.quick else 512, Path(tmp), jumps=300 if args.quick else 1000,
                   budget_mb=args.cache_mb or (64 if args.quick else 128))
        return 0
    n = 512 if args.quick else 2048
    frames = 60 if args.quick else 240
    print(f"faces {n}², window {WINDOW[0]}×{WINDOW[1]} offscreen (EGL), turning continuously")
    t = time.perf_counter()
    cube = procedural_cube(n, 1)
    print(f"  (made the test cube in {time.perf_counter() - t:.1f} s)")
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        # Interleaved blocks, so both see the same load on this shared machine.
        ours_frame, viewer = ours(cube, overlays=False)
        full_frame, full_viewer = ours(cube, overlays=True)
        bare_frame, bare_window = bare_skybox(cube)
        a, b, c = [], [], []
        for _ in range(8):
            a.append(turning(ours_frame, frames // 8, 10))
            c.append(turning(full_frame, frames // 8, 10))
            b.append(turning(bare_frame, frames // 8, 10))
        ours_fps, full_fps, bare = statistics.median(a), statistics.median(c), statistics.median(b)
        drawn = viewer.scene.sky.drawn_size
        viewer.close()
        full_viewer.close()
        bare_window.Finalize()
        naive = fps_pyvista(cube, tmp, 10)
        print(f"  (median over {len(a)} interleaved blocks of {frames // 8} frames; the quietest "
              f"block, as the machine is shared: ours {max(a):.1f}, with overlays {max(c):.1f}, "
              f"bare {max(b):.1f} fps)")
        print(f"  ours (atlas cube, pyramid level {drawn}², filtered):  {ours_fps:7.1f} fps median")
        print(f"  ours with the plan inset and two hotspots:            {full_fps:7.1f} fps")
        print(f"  bare vtkSkybox, no anti-aliasing (level 0 only):      {bare:7.1f} fps  "
              f"ours/bare = {ours_fps / bare:.2f}")
        print(f"  naive pyvista skybox (default Plotter):               {naive:7.2f} fps  "
              f"ours/naive = {ours_fps / naive:.0f}")
        pattern = save_jpegs(cube, tmp / "cold")
        warm, cold = jump_latency(cube, pattern, 5 if args.quick else 9)
        print("jump latency, click to first frame (median; transition none):")
        print(f"  to a prefetched neighbour:                 {warm:6.1f} ms (target ≤ 30)")
        print(f"  to a cold node of six {n}² JPEGs (1/8 draft): {cold:6.1f} ms (target ≤ 150)")
    print("memory:", flush=True)
    import subprocess

    subprocess.run([sys.executable, __file__, "--memory-only"] + (["--quick"] if args.quick else []),
                   check=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
