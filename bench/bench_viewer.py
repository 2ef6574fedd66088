"""Viewer speed on this machine, quiet and with a CPU burner on both cores in
the same run: frames per second while turning, the first frame of a jump to
a preloaded neighbour and to a node not decoded yet, and resident memory at
rest, on the demo house (tours/house.yaml); then the fly transition's fps
beside the static view's and its first frame (bench_flight.py).

    PYTHONPATH=. python bench/bench_viewer.py            # full
    PYTHONPATH=. python bench/bench_viewer.py --quick    # fewer frames and jumps

Offscreen (EGL) windows throughout. Frame times include glFinish, so they
are what the GPU (here Mesa llvmpipe on the CPU) really spent. Compared in
the same run: a bare vtkSkybox without anti-aliasing (turning), the full
decode a cold jump would wait for without the 1/8 preview, and the old
default --cache-mb 1024 (memory). The 1-minute load average is printed
beside each part: on a shared machine "quiet" is not quiet. So the jumps
and a turning frame are also given in process CPU time (every thread: the
decoders and llvmpipe's), which other people's load inflates far less.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np
import psutil
import vtk
from machine import describe  # bench/ is on the path: the script's own folder

from tour import CubeMap
from tour import geometry as g
from tour.render_window import render_window
from tour.viewer import Viewer
from tour.viewer.skybox import Pyramid

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from burners import cpu_burners  # noqa: E402  (tests/burners.py: one spinning process a core)

WINDOW = (1280, 720)
HOUSE = Path(__file__).resolve().parents[1] / "tours" / "house.yaml"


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


def turning(render, frames: int, budget_s: float, cpu: list | None = None) -> float:
    """Median fps over up to ``frames`` frames of ``render(i)`` (and the
    median process CPU ms of a frame appended to ``cpu``)."""
    times, cpus, t_end = [], [], time.perf_counter() + budget_s
    for i in range(frames):
        t, c = time.perf_counter(), time.process_time()
        render(i)
        times.append(time.perf_counter() - t)
        cpus.append(time.process_time() - c)
        if time.perf_counter() > t_end and len(times) >= 3:
            break
    if cpu is not None:
        cpu.append(1000 * statistics.median(cpus[1:] if len(cpus) > 2 else cpus))
    return 1.0 / statistics.median(times[1:] if len(times) > 2 else times)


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


def load() -> str:
    return f"load {os.getloadavg()[0]:.1f}"


def house_viewer(cache_mb=None):
    """The demo house as `tour run` opens it (fade, hotspots, plan), offscreen."""
    import tour

    kw = {} if cache_mb is None else {"cache_mb": cache_mb}
    return Viewer(tour.load(HOUSE), size=WINDOW, offscreen=True, transition="fade", **kw)


def house_turning(v, by_hand: bool = False):
    """Turning frames through the API (the level the fov needs), or as a
    held key or a drag turns in the window (``by_hand``: Scene.set_moving,
    the level below)."""
    win = v.scene.window

    def frame(i):
        v.scene.set_moving(by_hand)
        v.look(yaw=i * 1.5, pitch=10 * np.sin(i / 20))
        v.render()
        win.WaitForCompletion()
    return frame


def quiet_decoders(v, timeout=60.0) -> None:
    """Wait until no decode is queued or running (a truly cold start next)."""
    v.cache.prefetch([])
    end = time.perf_counter() + timeout
    while v.cache.decoding and time.perf_counter() < end:
        time.sleep(0.01)


def jumps(v, rounds: int) -> tuple[float, ...]:
    """Median ms from goto() to the first frame drawn: to a neighbour decoded
    and preloaded (what the window's idle ticks leave; and to its second
    frame, the fade's first blend, where the neighbour starts to show), and to a node not
    decoded (its 1/8 JPEG preview); the median ms of the full decode that
    a cold jump would wait for without the preview; and the process CPU ms
    of each jump and of a turning frame (all threads: decoders, llvmpipe),
    which a shared machine's load does not inflate as it does the wall time."""
    t = v.tour
    warm, warm2, cold, full, warm_cpu, cold_cpu, turn_cpu = [], [], [], [], [], [], []
    cubes = {n for n, node in t.nodes.items() if node.kind != "object"}  # not the dollhouse
    far = sorted(cubes)
    for i in range(rounds):
        v.settle()
        near = [n for n in t.neighbours(v.state.node) if n in cubes]
        v.cache.load_now(near[0])
        quiet_decoders(v)                # as for the cold jump: no decoder running
        while v.idle():
            pass
        v.render()
        s, c = time.perf_counter(), time.process_time()
        v.goto(near[0])
        v.render()
        v.scene.window.WaitForCompletion()
        warm.append(time.perf_counter() - s)
        warm_cpu.append(time.process_time() - c)
        v.render()
        v.scene.window.WaitForCompletion()
        warm2.append(time.perf_counter() - s)
        v.settle()
        quiet_decoders(v)
        v.render()
        c = time.process_time()          # a turning frame, no decoder running
        v.look(yaw=v.state.yaw + 1.0)
        v.render()
        v.scene.window.WaitForCompletion()
        turn_cpu.append(time.process_time() - c)
        here = set(v.cache.ids()) | {v.state.node}
        target = next(n for n in far[i::3] + far if n not in here)
        s, c = time.perf_counter(), time.process_time()
        v.goto(target)
        v.render()
        v.scene.window.WaitForCompletion()
        cold.append(time.perf_counter() - s)
        cold_cpu.append(time.process_time() - c)
        assert v.scene.sky.pyramid.preview
        s = time.perf_counter()
        Pyramid(t.nodes[target].load_cube())
        full.append(time.perf_counter() - s)
    return tuple(1000 * statistics.median(x)
                 for x in (warm, warm2, cold, full, warm_cpu, cold_cpu, turn_cpu))


def rest_memory(cache_mb: int, walk: bool) -> None:
    """Print RSS at rest on the demo house (after opening, or after a walk
    through every node) with this --cache-mb: a fresh process each."""
    v = house_viewer(cache_mb)
    proc = psutil.Process()
    try:
        v.render()
        if walk:
            for node in sorted(v.tour.nodes):
                v.goto(node)
                v.render()
                v.settle()
        v.settle()
        end = time.perf_counter() + 120
        while time.perf_counter() < end:
            if not v.cache.decoding and not v.idle():
                break
            v.render()
            time.sleep(0.01)
        time.sleep(1.0)
        print(f"{proc.memory_info().rss / 2**20:.0f} {v.cache.nbytes / 2**20:.0f} "
              f"{v.scene.textures.nbytes / 2**20:.0f} {len(v.cache.ids())}")
    finally:
        v.close()


def memory_at_rest(cache_mb: int, walk: bool) -> tuple[float, str]:
    import subprocess

    out = subprocess.run([sys.executable, __file__, "--rest", str(cache_mb)] + (["--walk"] if walk else []),
                         check=True, capture_output=True, text=True).stdout.split()
    rss, cache, pool, nodes = out[-4:]
    return float(rss), f"cache {cache} MB ({nodes} nodes), textures {pool} MB"


def main(argv=None) -> int:
    a = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    a.add_argument("--quick", action="store_true", help="fewer frames and jumps")
    a.add_argument("--rest", type=int, help=argparse.SUPPRESS)
    a.add_argument("--walk", action="store_true", help=argparse.SUPPRESS)
    args = a.parse_args(argv)
    if args.rest is not None:     # in a fresh process, so nothing else is resident
        rest_memory(args.rest, args.walk)
        return 0
    from tour.viewer.cache import DEFAULT_CACHE_MB

    frames, rounds = (40, 3) if args.quick else (120, 7)
    v = house_viewer()
    print(f"demo house (46 nodes, six 1024² JPEG faces each, and a dollhouse), window {WINDOW[0]}×{WINDOW[1]} "
          f"offscreen (EGL); machine: {machine(v.scene.window)}")
    v.render()
    v.settle()
    while v.idle():                  # the level below, for turning by hand
        pass
    ours, hand = house_turning(v), house_turning(v, by_hand=True)
    bare_frame, bare_window = bare_skybox(v.tour.nodes[v.state.node].load_cube())
    rows = {}
    for label, burning in (("quiet", 0), ("burners on both cores", 2)):
        with cpu_burners(burning) if burning else _nothing():
            time.sleep(0.5 if burning else 0)
            before = load()
            a, b, c, hand_cpu = [], [], [], []
            for _ in range(4):               # interleaved, so all see the same load
                a.append(turning(ours, frames // 4, 15))
                c.append(turning(hand, frames // 4, 15, hand_cpu))
                b.append(turning(bare_frame, frames // 4, 15))
            v.scene.set_moving(False)
            turned = load()
            warm, warm2, cold, full, warm_cpu, cold_cpu, turn_cpu = jumps(v, rounds)
            rows[label] = dict(fps=statistics.median(a), hand=statistics.median(c),
                               bare=statistics.median(b), warm=warm, warm2=warm2,
                               cold=cold, full=full, warm_cpu=warm_cpu, cold_cpu=cold_cpu,
                               turn_cpu=turn_cpu, hand_cpu=statistics.median(hand_cpu), load=f"{before} → {turned} → {load()}")
    v.close()
    bare_window.Finalize()
    q, l = rows["quiet"], rows["burners on both cores"]
    print(f"{'':44s}{'quiet':>12s}{'burners':>12s}  burners/quiet")
    for key, name, unit in (("hand", "fps turning by hand (held key, drag)", "fps"),
                            ("fps", "fps turning by the API (level needed)", "fps"),
                            ("bare", "fps turning, bare vtkSkybox (alternative)", "fps"),
                            ("warm", "jump to a preloaded neighbour, first frame", "ms"),
                            ("warm2", "  and its second frame (first blend)", "ms"),
                            ("cold", "jump to a node not decoded, first frame", "ms"),
                            ("full", "its full decode (what the preview saves)", "ms"),
                            ("turn_cpu", "CPU of a turning frame (all threads)", "ms"),
                            ("hand_cpu", "  of one turning by hand", "ms"),
                            ("warm_cpu", "CPU of the preloaded jump + first frame", "ms"),
                            ("cold_cpu", "CPU of the cold jump + first frame", "ms")):
        print(f"  {name:42s}{q[key]:9.1f} {unit:3s}{l[key]:9.1f} {unit:3s} {l[key] / q[key]:6.2f}")
    print(f"  ours/bare: quiet {q['fps'] / q['bare']:.2f}, burners {l['fps'] / l['bare']:.2f}; "
          f"cold first frame / full decode: quiet {q['cold'] / q['full']:.2f}, "
          f"burners {l['cold'] / l['full']:.2f}")
    print(f"  targets under burners: ≥ 30 fps (aim ≥ 40), cold first frame ≤ 150 ms, "
          f"preloaded first frame ≤ 50 ms (the fly transition's); load averages (1 min) "
          f"before → after turning → after jumps: quiet {q['load']}, burners {l['load']}")
    print("resident memory at rest (fresh process each; RSS):")
    for walk in (False, True):
        new, new_what = memory_at_rest(DEFAULT_CACHE_MB, walk)
        old, old_what = memory_at_rest(1024, walk)
        when = "after a walk through all 46 nodes" if walk else "after opening and settling"
        print(f"  {when}: --cache-mb {DEFAULT_CACHE_MB} (default) {new:.0f} MB [{new_what}]; "
              f"--cache-mb 1024 (the old default) {old:.0f} MB [{old_what}]; new/old {new / old:.2f}  ({load()})")
    from bench_flight import run as flight  # the fly transition, in the same run

    flight(args.quick)
    return 0


class _nothing:
    def __enter__(self):
        return []

    def __exit__(self, *exc):
        return False


if __name__ == "__main__":
    sys.exit(main())
