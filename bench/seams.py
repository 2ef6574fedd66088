"""Seam diagnosis on big faces: it reads only the faces' borders, so it costs
a small fraction of decoding the faces, which validate must do anyway.

Prints, per face size: decoding six PNG faces (tour.faceio.load_cube), the
seam diagnosis of a correct cube and of one with a turned face, and the
ratio decode / diagnose.

    PYTHONPATH=. python bench/seams.py [N ...]

With ``--sweep`` it instead breaks real and synthetic cubes in every single
way a user can (each face turned 90/180/270°, mirrored four ways, each pair
of files exchanged; changes that alter no pixel are left out) and runs what
``tour validate`` runs on each (tour.validate.seam_problems). The cubes:
photograph-like synthetic cubes (tests/scenes.py photo_cube) of 16 to 64 px,
seeds 0-5; the real sky boxes of tests/assets/engines read in their engines'
conventions, and the real py360convert's cube of a real panorama (Debian's
assimp-testmodels); and the demo house's 46 nodes (1024 px). It prints how each
broken cube was reported, and for every one called clean why: the edges
that disagree by the plain score (residual above the agreement limit), the
ones of those forgiven as a scene edge, and how near the worst edge came to
disagreeing (its residual over the limit, 1 = disagreeing).

    PYTHONPATH=. nice -n 10 python bench/seams.py --sweep [--no-demo]

Last run (24 Dec 11:06, main, load 2-3): 5237 broken cubes in 1371 s; none called
clean. One is named instead as a face its seams cannot check: vrml/sunset with
sunset_bottom.png mirrored top-bottom (a nearly black ground, at most 15 of 255, which
meets its neighbours as well either way); the correct sunset gets the same note, and no
other correct cube does (demo 0 of 46, photo 0 of 30, engines 1 of 15). The printed fix
makes 99.3 % of the photo cubes, 847 of the engines' 848, all 57 of the earth's and
93.9 % of the demo's clean, the rest named "seams disagree".
"""

import itertools
import os
import platform
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))

from scenes import photo_cube  # noqa: E402
from tour import seams  # noqa: E402
from tour.faceio import load_cube  # noqa: E402
from tours import write_faces  # noqa: E402


def best(f, repeat=3):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        out = f()
        times.append(time.perf_counter() - t)
    return min(times), out


def main(sizes):
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
          f"python {platform.python_version()}, numpy {np.__version__}")
    for n in sizes:
        cube = photo_cube(n)
        with tempfile.TemporaryDirectory() as d:
            write_faces(Path(d), faces=cube.faces)
            t_load, loaded = best(lambda: load_cube(d), 2)
        t_clean, found = best(lambda: seams.diagnose(loaded))
        assert found == [], found
        turned = dict(loaded.faces, py=np.rot90(loaded.faces["py"]))
        t_bad, found = best(lambda: seams.diagnose(turned))
        assert found == ["face py looks rotated by 90° counter-clockwise: turn it 90° clockwise"]
        print(f"N={n:5d}  decode six PNGs {t_load * 1e3:8.1f} ms   seams (correct cube) "
              f"{t_clean * 1e3:6.1f} ms   seams (turned face, 57 candidates) {t_bad * 1e3:6.1f} ms"
              f"   decode/seams {t_load / t_bad:5.1f}x")


def _mistakes(files: dict):
    """(what, files) for every single change to the files that alters a pixel."""
    for label, a in files.items():
        for t, f in seams.TRANSFORMS.items():
            b = f(a)
            if t != "identity" and not np.array_equal(a, b):
                yield f"{t} {label}", {**files, label: np.ascontiguousarray(b)}
    for a, b in itertools.combinations(files, 2):
        if not np.array_equal(files[a], files[b]):
            yield f"exchange {a} {b}", {**files, a: files[b], b: files[a]}


def _bases(demo: bool):
    """(name, Sources) of every correct cube the sweep breaks."""
    from tour import faceio
    from tour import geometry as g

    def ours(faces, suffix=".png"):
        return faceio.Sources({f: faces[f] for f in g.FACES}, {f: f + suffix for f in g.FACES},
                              "ours", [Path(f + suffix) for f in g.FACES])

    for n in (16, 24, 32, 48, 64):
        for seed in range(6):
            yield f"photo {n}px seed {seed}", ours(photo_cube(n, seed).faces)
    from test_engine_assets import CASES, EARTH, earth_cube, sources
    for folder, convention in CASES.items():
        yield folder, sources(folder, convention)
    if EARTH.exists():
        yield "py360convert/earth (made by e2c)", earth_cube()
    if demo:
        from PIL import Image
        root = Path(__file__).resolve().parent.parent / "assets" / "house" / "nodes"
        for node in sorted(p.name for p in root.iterdir() if (p / "px.jpg").exists()):
            yield f"demo {node}", ours({f: np.asarray(Image.open(root / node / f"{f}.jpg")
                                                      .convert("RGB")) for f in g.FACES}, ".jpg")


def _why_clean(s) -> tuple[int, int, float]:
    """For a cube called clean: (edges disagreeing by the plain score between
    faces that are not uniform, how many of those are forgiven as scene
    edges, the worst edge's residual over its agreement limit)."""
    faces = s.cube().faces
    strips = seams._Strips(faces)
    flat = {f for f in faces if seams._spread(strips, f) < seams.UNIFORM}
    sc = seams.score(faces, strips=strips)
    plain, forgiven = seams._judged(sc, flat, faces["px"].shape[0])
    worst = max(sc.residual[e] / (seams.AGREE_STEPS * sc.inner[e]
                                  + seams.AGREE_CONTRAST * sc.contrast) for e in seams.EDGES)
    return len(plain), len(forgiven), worst


def sweep(demo: bool = True):
    from collections import Counter

    from test_engine_assets import by_label, clean, with_files
    from tour.validate import seam_problems

    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
          f"load {os.getloadavg()[0]:.1f}")
    outcome, called_clean, t0 = Counter(), [], time.perf_counter()
    noted = Counter()  # correct cubes with a face named as one its seams cannot check
    for name, s in _bases(demo):
        assert clean(s), (name, seam_problems(s))
        group = name.split(" ")[0] if " " in name else "engine"
        noted[group] += any(p.transform for p in seam_problems(s))
        noted[group, "cubes"] += 1
        files = by_label(s)
        for what, wrong in _mistakes(files):
            broken = with_files(s, wrong)
            everything = seam_problems(broken)
            found = [p for p in everything if p.kind != "unchecked"]
            changed = {label for label in files if wrong[label] is not files[label]}
            if not found:
                moved = max(float(np.abs(seams._signal(wrong[k]) - seams._signal(files[k])).mean())
                            for k in changed)
                if any(p.transform and set(p.files) <= changed for p in everything):
                    outcome[group, "named as a face its seams cannot check"] += 1
                elif moved < seams.UNSEEN:
                    outcome[group, "called clean, a change under UNSEEN (a symmetric face)"] += 1
                else:
                    outcome[group, "called clean"] += 1
                    called_clean.append((name, what, *_why_clean(broken)))
                continue
            p = found[0]
            if p.kind == "convention":
                after = with_files(s, wrong, convention=p.files[0])
            elif p.kind in ("turn", "exchange"):
                after = with_files(s, p.apply(wrong))
            else:
                outcome[group, "seams disagree"] += 1
                continue
            outcome[group, "fixed by the printed fix" if clean(after)
                    else "named, but its fix leaves seams disagreeing"] += 1
    total = sum(outcome.values())
    print(f"{total} broken cubes in {time.perf_counter() - t0:.0f} s")
    for group in sorted({g for g, _ in outcome}):
        n = sum(v for (g, _), v in outcome.items() if g == group)
        print(f"  {group:7s} {n:5d}: " + ", ".join(
            f"{k} {v} ({100 * v / n:.1f} %)" for (g, k), v in sorted(outcome.items()) if g == group))
    print("correct cubes with a face named as one its seams cannot check: " + ", ".join(
        f"{g} {noted[g]} of {noted[g, 'cubes']}" for g in sorted({k for k in noted if isinstance(k, str)})))
    plain = [c for c in called_clean if c[2]]
    print(f"called clean: {len(called_clean)}; with an edge disagreeing by the plain score: "
          f"{len(plain)} (of those forgiven as scene edges: {sum(c[3] > 0 for c in plain)})")
    if called_clean:
        print(f"  worst edge of a broken cube called clean: {max(c[4] for c in called_clean):.2f}"
              " of the agreement limit")
    for name, what, n_plain, n_forgiven, worst in called_clean:
        print(f"  {name}: {what}: {n_plain} disagreeing, {n_forgiven} forgiven, "
              f"worst edge {worst:.2f} of its limit")


if __name__ == "__main__":
    if "--sweep" in sys.argv:
        sweep(demo="--no-demo" not in sys.argv)
    else:
        main([int(a) for a in sys.argv[1:]] or [256, 1024, 2048])
