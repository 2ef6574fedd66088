"""Mutation testing of the modules whose mistakes are silent, one module at a time.

Each module's mutants (made by mutmut 3) run against only the test files that cover
that module, listed in MODULES; mutmut narrows further to the tests that call the
mutated function. Mutants that cannot change behaviour are named, each with its reason,
in tools/equivalent_mutants.txt. Prints per module: mutants, killed, survived,
equivalent and score = killed / (mutants - equivalent).

    pip install -e '.[mutation]'
    nice -n 19 python tools/mutation.py geometry layouts      # some modules
    nice -n 19 python tools/mutation.py                       # all of them (long)
    python tools/mutation.py --list                           # modules and their tests
    python tools/mutation.py --recount seams                  # score the last run again
    nice -n 19 python tools/mutation.py --timeouts seams      # its timed-out mutants again
    nice -n 19 python tools/mutation.py --survivors cli       # and its survivors (new tests)
    nice -n 19 python tools/mutation.py skybox --only 'xǁSkyboxǁshow' _fill   # some functions

mutmut leaves decorated functions (@lru_cache, @property) unmutated; the functions they
call are mutated, and tools/mutation_fresh_caches.py empties the caches before each test
so those mutants run. Work happens in .mutation/<module>/ (ignored by git): the survivors' diffs are written
to .mutation/<module>/survivors.txt. The exit status is 1 when a module scores under
--bound (default 90 %), so the run can gate a change.
"""

from __future__ import annotations

import argparse
import fnmatch
import json
import os
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
WORK = ROOT / ".mutation"
EQUIVALENTS = Path(__file__).resolve().parent / "equivalent_mutants.txt"
#: what the tests read besides tour/ and tests/ (mutmut copies tests/ and pyproject.toml)
ALSO_COPY = ["README.md", "assets", "tours"]


@dataclass(frozen=True)
class Module:
    path: str                      # the source file, relative to the repository
    tests: tuple[str, ...]         # the test files that cover it
    functions: tuple[str, ...] = ()  # mutmut name globs when only some functions count
    #: pytest -k expression of tests left out of the run: only tests whose work happens in
    #: a subprocess (mutmut cannot see what they reach, and they can break its clean run)
    skip: str = ""


#: module -> what is mutated and which test files may kill its mutants
MODULES: dict[str, Module] = {
    "geometry": Module("tour/geometry.py", (
        "tests/test_geometry.py", "tests/test_conventions.py", "tests/test_layouts.py",
        "tests/test_seams.py", "tests/test_cubemap.py", "tests/test_export_projections.py",
        "tests/test_geometry_exact.py")),
    "conventions": Module("tour/conventions.py", (
        "tests/test_conventions.py", "tests/test_faceio.py", "tests/test_py360convert.py",
        "tests/test_conventions_exact.py")),
    "atlas": Module("tour/atlas.py", (
        "tests/test_cubemap.py", "tests/test_atlas_exact.py", "tests/test_hdr_sampling_exact.py")),
    "layouts": Module("tour/layouts.py", (
        "tests/test_layouts.py", "tests/test_py360convert.py", "tests/test_layouts_exact.py")),
    "seams": Module("tour/seams.py", ("tests/test_seams.py", "tests/test_seams_exact.py",
                                      "tests/test_seams_scene_edges.py",
                                      "tests/test_seams_mutants.py")),
    "panorama": Module("tour/panorama.py", (
        "tests/test_cubemap.py", "tests/test_py360convert.py",
        "tests/test_export_projections.py", "tests/test_panorama_exact.py",
        "tests/test_hdr_sampling_exact.py")),
    "facewise": Module("tour/facewise.py", (
        "tests/test_cubemap.py", "tests/test_export_projections.py",
        "tests/test_py360convert.py", "tests/test_facewise_exact.py",
        "tests/test_hdr_sampling_exact.py")),
    "atomic": Module("tour/atomic.py", (
        "tests/test_tourfile.py", "tests/test_images.py", "tests/test_atomic_exact.py")),
    "images": Module("tour/images.py", (
        "tests/test_images.py", "tests/test_tone_map_exact.py"),
        ("tour.images.x_tone_map__mutmut_*", "tour.images.x_srgb_encode__mutmut_*",
         "tour.images.x_srgb_decode__mutmut_*", "tour.images.x__srgb_levels__mutmut_*",
         "tour.images.x__srgb_decode64__mutmut_*", "tour.images.x_exposure_scale__mutmut_*")),
    "projections": Module("tour/export/projections.py", (
        "tests/test_export_projections.py", "tests/test_projections_exact.py")),
    "snapshot": Module("tour/export/snapshot.py", (
        "tests/test_export_snapshot.py", "tests/test_snapshot_exact.py",
        # --toward (the flight's frames) and --frame (an object node's) are
        # tested where flights and object nodes are, and the command's
        # refusals through tour.cli.main in this process
        "tests/test_viewer_flight.py", "tests/test_object_viewer.py",
        "tests/test_cli_inprocess.py",
        # --toward, --frame, exposure, the shared --all scene and the refusals' lines
        "tests/test_snapshot_paths.py"),
        # its `tour snapshot --all` child timed out (120 s) in mutmut's stats run at a load
        # of 13; test_snapshot_exact runs --all in this process
        skip="test_all_rectilinear_shares_one_scene_and_equals_single_snapshots"
             " or test_running_out_of_memory_is_one_line"
             # the same code as the room's mid-flight test, a minute longer
             " or test_mid_flight_frames_in_the_demo_house_beat_the_cross_fade"),
    "skybox": Module("tour/viewer/skybox.py", (
        "tests/test_viewer_fidelity.py", "tests/test_viewer_cache.py",
        "tests/test_skybox_exact.py", "tests/test_viewer_draft.py")),
    # [bprv]*: not sandbox.py (nor scratch.py), which runs as a script under `python -I -S`
    # where mutmut's trampolines cannot be imported
    "renderers": Module("tour/renderers/[bprv]*.py", (
        "tests/test_renderer_vtk.py", "tests/test_renderer_povray.py",
        "tests/test_renderer_radiance.py", "tests/test_renderer_cameras.py",
        "tests/test_renderers_exact.py"),
        ("tour.renderers.base.xǁRendererǁface__mutmut_*",
         "tour.renderers.radiance.x__rpict_error__mutmut_*",
         "tour.renderers.povray.xǁPovRayRendererǁview__mutmut_*",
         "tour.renderers.radiance.xǁRadianceRendererǁview__mutmut_*",
         "tour.renderers.vtk.xǁVTKRendererǁview__mutmut_*",
         # the camera set-up view() and view_depth() share, and rpict's run, out of view()
         "tour.renderers.vtk.xǁVTKRendererǁ_aim__mutmut_*",
         "tour.renderers.radiance.xǁRadianceRendererǁ_rpict__mutmut_*")),
    # in-process tests only: a `python -m tour` subprocess is invisible to mutmut's
    # record of which tests reach a function, so its mutants would read "no tests".
    # parser() and _view_options() (739 mutants, mostly option declarations and help
    # text) are left out: every test runs them, so each of their mutants costs a run
    # of the whole file (about two hours here); cli-parser scores them on its own,
    # against the fast tests/test_cli_parser.py (golden --help and command lines).
    "cli": Module("tour/cli.py", ("tests/test_cli_inprocess.py", "tests/test_cli_paths.py"),
                  ("tour.cli.x_dispatch__mutmut_*", "tour.cli.x_main__mutmut_*",
                   "tour.cli.x__os_fix__mutmut_*", "tour.cli.x__size__mutmut_*",
                   "tour.cli.x__view_args__mutmut_*", "tour.cli.x__version__mutmut_*",
                   "tour.cli.x__out_of_memory__mutmut_*", "tour.cli.x__bake_size__mutmut_*",
                   "tour.cli.x__frame__mutmut_*"),
                  # child processes: invisible to mutmut, and its clean run failed on each
                  # (the capped one; Ctrl-C reached the other while it imported, at a load of 12)
                  skip="test_running_out_of_memory_is_one_line"
                       " or test_ctrl_c_is_one_line_and_exit_130"),
    "cli-parser": Module("tour/cli.py", ("tests/test_cli_parser.py",),
                         ("tour.cli.x_parser__mutmut_*", "tour.cli.x__view_options__mutmut_*",
                          "tour.cli.x__number__mutmut_*")),
}

SHOWN = 60   # survivors whose diffs survivors.txt shows (mutmut show takes a second each)
#: exit codes that are kills: a test failed, pytest error, timeout, type check, and a
#: crash (-11: OpenCV handed None segfaults the test run); 35, mutmut failing to run
#: the tests, is not a kill
KILLED = {1, 3, 36, 24, -24, 152, 255, 37, -11}
#: the kills that are timeouts (wall time 5x the clean run, or CPU time): under a heavy load
#: they mean nothing, so they are counted apart and can be run again (--timeouts)
TIMEOUTS = {36, 24, -24, 152, 255}


def equivalents() -> dict[str, str]:
    """mutant name -> why it cannot change behaviour, from EQUIVALENTS."""
    found = {}
    for line in EQUIVALENTS.read_text(encoding="utf-8").splitlines():
        if line.strip() and not line.startswith("#"):
            name, _, reason = line.partition(" ")
            found[name] = reason.strip()
    return found


def prepare(name: str, module: Module) -> Path:
    """A fresh work folder for ``name`` holding links to the code and mutmut's setup.cfg."""
    work = WORK / name
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    for entry in ["tour", "tests", "pyproject.toml", *ALSO_COPY]:
        (work / entry).symlink_to(ROOT / entry)
    tests = [t for t in module.tests if (ROOT / t).exists()]
    lines = ["[mutmut]", "source_paths = tour", "only_mutate =", f"    {module.path}",
             "pytest_add_cli_args_test_selection ="]
    lines += [f"    {t}" for t in tests]
    lines += ["also_copy ="] + [f"    {a}" for a in ALSO_COPY]
    # a mutant that loops or grows an array forever is a kill; do not wait 15x for it
    # forkserver: each mutant's process is forked from one that ran no test, so it holds
    # no thread pool (tour.remap keeps one; a fork of it would hang) and no cached maps
    lines += ["process_isolation = forkserver"]
    lines += ["use_git_change_detection = false", "timeout_multiplier = 5",
              "pytest_add_cli_args =", "    -p", "    mutation_fresh_caches"]
    if module.skip:
        lines += ["    -k", f"    not ({module.skip})"]
    lines += [""]
    (work / "setup.cfg").write_text("\n".join(lines), encoding="utf-8")
    # made before Python starts: an import tried while a PYTHONPATH folder is missing
    # caches it as absent, and tour would then come from the installed copy
    (work / "mutants").mkdir()
    return work


def results(work: Path, module: Module) -> dict[str, int]:
    """mutant name -> mutmut exit code, for the mutants of ``module`` that count."""
    codes: dict[str, int] = {}
    for meta in (work / "mutants").glob(module.path.replace(".py", ".py.meta")):
        codes.update(json.loads(meta.read_text(encoding="utf-8"))["exit_code_by_key"])
    if module.functions:
        codes = {k: v for k, v in codes.items()
                 if any(fnmatch.fnmatch(k, f) for f in module.functions)}
    return codes


def rerun(work: Path, module: Module, children: int, env: dict, survivors: bool) -> list[str]:
    """Run the mutants that timed out (and, with ``survivors``, those that survived) in
    the last run of ``module`` again, keeping every other mutant's result: mutmut resets
    them on a run by name or after a test file changed (a kill stays a kill as long as
    no test was weakened)."""
    metas = list((work / "mutants").glob(module.path.replace(".py", ".py.meta")))
    saved = {meta: json.loads(meta.read_text(encoding="utf-8")) for meta in metas}
    timed = sorted(k for k, v in results(work, module).items()
                   if v in TIMEOUTS or (survivors and v not in KILLED))
    if timed:
        cmd = [sys.executable, "-m", "mutmut", "run", "--max-children", str(children), *timed]
        with open(work / "mutmut-again.log", "w") as log:
            subprocess.run(cmd, cwd=work, env=env, stdout=log, stderr=subprocess.STDOUT)
        for meta, old in saved.items():
            new = json.loads(meta.read_text(encoding="utf-8"))["exit_code_by_key"]
            for k in timed:
                if k in old["exit_code_by_key"] and new.get(k) is not None:
                    old["exit_code_by_key"][k] = new[k]
            meta.write_text(json.dumps(old), encoding="utf-8")
    return timed


def only_these(name: str, module: Module, functions: list[str]) -> Module:
    """``module`` narrowed to some of its functions, named as mutmut names them less the
    module and the number ("x_dispatch", "xǁSkyboxǁshow"; "_fill" for x__fill), for a run
    after a change to those functions only: the others keep the results of their last
    full run (tests were only added since), and this run's figures count only these.
    A name with a dot is taken as a whole mutmut glob ("tour.renderers.vtk.x_f__mutmut_*")."""
    dotted = module.path.removesuffix(".py").replace("/", ".")
    globs = []
    for f in functions:
        if "." in f:
            globs.append(f)
            continue
        if "*" in dotted or "[" in dotted:
            raise SystemExit(f"{name}: its files are {module.path}: give --only whole globs")
        f = f if f.startswith(("x_", "xǁ")) else "x_" + f
        globs.append(f"{dotted}.{f}__mutmut_*")
    return Module(module.path, module.tests, tuple(globs), module.skip)


def run(name: str, module: Module, children: int, again: bool = True,
        timeouts: bool = False, survivors: bool = False) -> dict:
    """Run (or, with again=False, only report the last run of; with timeouts=True, run
    the timed-out mutants of the last run again, and with survivors=True the survivors
    too) one module's mutants."""
    work = WORK / name
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(work / "mutants"), str(ROOT / "tools")])}
    seconds = float("nan")
    show = again or timeouts or survivors   # a recount keeps the run's diffs
    if timeouts or survivors:
        if not (work / "mutants").is_dir():
            raise SystemExit(f"{name}: not run yet (no {work / 'mutants'})")
        start = time.monotonic()
        rerun(work, module, children, env, survivors)
        seconds = time.monotonic() - start
        again = False
    if again:
        prepare(name, module)
        cmd = [sys.executable, "-m", "mutmut", "run", "--max-children", str(children),
               *module.functions]
        start = time.monotonic()
        with open(work / "mutmut.log", "w") as log:
            done = subprocess.run(cmd, cwd=work, env=env, stdout=log, stderr=subprocess.STDOUT)
        seconds = time.monotonic() - start
        # mutmut hands pytest's node ids back to it, and pytest does not find ids that it
        # escaped (a parameter id such as "4N×2N"): keep such test files out of MODULES
        if done.returncode != 0:
            raise SystemExit(f"{name}: mutmut failed, see {work / 'mutmut.log'}")
    elif not (work / "mutants").is_dir():
        raise SystemExit(f"{name}: not run yet (no {work / 'mutants'})")
    codes = results(work, module)
    named = equivalents()
    survivors = sorted(k for k, v in codes.items() if v not in KILLED)
    equivalent = [k for k in survivors if k in named]
    stale = sorted(k for k in named if k in codes and codes[k] in KILLED)
    if show:
        with open(work / "survivors.txt", "w", encoding="utf-8") as out:
            for k in survivors[:SHOWN]:
                shown = subprocess.run([sys.executable, "-m", "mutmut", "show", k], cwd=work,
                                       env=env, capture_output=True, text=True)
                mark = f"equivalent: {named[k]}" if k in named else "SURVIVED"
                out.write(f"## {k}  ({mark})\n{shown.stdout}\n")
    total = len(codes)
    killed = total - len(survivors)
    counted = total - len(equivalent)
    return {"module": name, "mutants": total, "killed": killed,
            "timeouts": sum(v in TIMEOUTS for v in codes.values()),
            "survived": len(survivors) - len(equivalent), "equivalent": len(equivalent),
            "score": killed / counted if counted else 1.0, "seconds": seconds,
            "stale": stale, "survivors": [k for k in survivors if k not in named]}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("modules", nargs="*", help=f"some of: {' '.join(MODULES)}")
    parser.add_argument("--children", type=int, default=2, help="mutants run at once")
    parser.add_argument("--bound", type=float, default=0.90, help="lowest passing score")
    parser.add_argument("--list", action="store_true", help="print the modules and their tests")
    parser.add_argument("--recount", action="store_true",
                        help="run nothing: score the last run again (after naming equivalents)")
    parser.add_argument("--timeouts", action="store_true",
                        help="run the mutants that timed out in the last run again, keep the rest")
    parser.add_argument("--survivors", action="store_true",
                        help="as --timeouts, and the survivors too (after adding tests)")
    parser.add_argument("--only", nargs="+", metavar="FUNCTION",
                        help="only these functions' mutants (x_name or xǁClassǁname), for one "
                             "module whose other functions did not change since its last run")
    args = parser.parse_args(argv)
    if args.list:
        for name, m in MODULES.items():
            print(f"{name:12} {m.path:28} {' '.join(m.tests)}")
        return 0
    unknown = [m for m in args.modules if m not in MODULES]
    if unknown:
        parser.error(f"unknown module(s) {' '.join(unknown)}; choose from {' '.join(MODULES)}")
    if args.only and len(args.modules) != 1:
        parser.error("--only names functions of one module")
    rows = []
    print(f"{'module':12} {'mutants':>7} {'killed':>7} {'timeouts':>8} {'survived':>8} "
          f"{'equiv':>6} {'score':>7} {'seconds':>8} {'load':>5}", flush=True)
    for name in args.modules or list(MODULES):
        module = only_these(name, MODULES[name], args.only) if args.only else MODULES[name]
        r = run(name, module, args.children, again=not args.recount,
                timeouts=args.timeouts, survivors=args.survivors)
        rows.append(r)
        print(f"{name:12} {r['mutants']:7} {r['killed']:7} {r['timeouts']:8} {r['survived']:8} "
              f"{r['equivalent']:6} {100 * r['score']:6.1f}% {r['seconds']:8.0f} "
              f"{os.getloadavg()[0]:5.1f}", flush=True)
        for k in r["survivors"][:20]:
            print(f"    survived: {k}")
        if len(r["survivors"]) > 20:
            print(f"    ... and {len(r['survivors']) - 20} more: {WORK / name / 'survivors.txt'}")
        for k in r["stale"]:
            print(f"    listed as equivalent but killed (remove it): {k}")
    return 0 if all(r["score"] >= args.bound for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
