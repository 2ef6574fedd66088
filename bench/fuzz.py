"""The long fuzz campaign: mutated tour files, images and output patterns
through the real command line, by the thousand.

    nice python bench/fuzz.py [--tours 2000] [--images 300] [--patterns 200]
                              [--jobs 2] [--seed 0] [--failures DIR] [--log FILE]

Cases come from the strategies in tests/hostile.py (the ones tests/test_fuzz.py
runs a few hundred of in CI), drawn with a fixed seed so a campaign can be run
again; each runs as `python -m tour ...` in a fresh folder with a 20 s limit.
The summary counts exit statuses, tracebacks, runs over the limit, files
written outside the output folder and every other broken rule, and lists the
slowest cases. With --failures, each failing case is written to
DIR/NNNN-kind/ with a command.sh that runs it again and result.txt.
"""

import argparse
import collections
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from hypothesis import HealthCheck, given, seed, settings

HERE = Path(__file__).resolve().parent
sys.path[:0] = [str(HERE.parent / "tests"), str(HERE.parent)]

import fuzzing as fz  # noqa: E402  (tests/ is put on the path above)
import hostile  # noqa: E402
from machine import describe  # noqa: E402


def draw(strategy, count: int, at: int) -> list:
    """``count`` cases from a strategy, the same ones for the same seed."""
    cases = []

    @settings(max_examples=count, database=None, deadline=None, print_blob=False,
              suppress_health_check=list(HealthCheck), phases=["generate"])
    @seed(at)
    @given(strategy)
    def collect(case):
        cases.append(case)

    collect()
    return cases[:count]


def main(argv=None) -> int:
    a = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    a.add_argument("--tours", type=int, default=2000, help="tour-file cases (default 2000)")
    a.add_argument("--images", type=int, default=300, help="image cases (default 300)")
    a.add_argument("--patterns", type=int, default=200, help="output-pattern and id cases (default 200)")
    a.add_argument("--jobs", type=int, default=2, help="cases run at once (default 2)")
    a.add_argument("--seed", type=int, default=0)
    a.add_argument("--timeout", type=float, default=fz.TIMEOUT, help="seconds a run may take (default 20)")
    a.add_argument("--failures", type=Path, help="write a reproducer of each failing case here")
    a.add_argument("--log", type=Path, help="append one line per case here (progress)")
    args = a.parse_args(argv)

    print(f"machine: {describe()}")
    started = time.monotonic()
    groups = [("tour", hostile.tour_cases(), args.tours), ("image", hostile.image_cases(), args.images),
              ("pattern", hostile.pattern_cases(), args.patterns)]
    cases = [(group, c) for group, strategy, n in groups if n > 0 for c in draw(strategy, n, args.seed)]
    print(f"drew {len(cases)} cases in {time.monotonic() - started:.0f} s; running {args.jobs} at a time")
    log = open(args.log, "a", buffering=1) if args.log else None

    def one(item):
        index, (group, case) = item
        outcome = fz.run_case(case, timeout=args.timeout)
        if log:
            log.write(f"{index} {group} {case.command} exit={outcome.returncode} "
                      f"{outcome.seconds:.2f}s {','.join(outcome.kinds) or 'ok'}\n")
        return index, group, case, outcome

    with ThreadPoolExecutor(args.jobs) as pool:
        results = list(pool.map(one, enumerate(cases)))

    print(f"ran {len(results)} cases in {time.monotonic() - started:.0f} s\n")
    exits = collections.Counter((g, c.command, o.returncode) for _, g, c, o in results)
    print("exit statuses (group, command, status: runs):")
    for key, n in sorted(exits.items(), key=str):
        print(f"  {key[0]:8} {key[1]:9} {key[2]}: {n}")
    kinds = collections.Counter(k for *_, o in results for k in set(o.kinds))
    failing = [r for r in results if r[3].failures]
    print("\nbroken rules (runs):")
    for kind in ("traceback", "timeout", "outside write", "memory", "exit status", "lines",
                 "silent", "noise", "raw character", "temporary left"):
        print(f"  {kind:15} {kinds.get(kind, 0)}")
    print(f"  {'any':15} {len(failing)} of {len(results)}")

    causes = collections.Counter((k, d.split(': ', 1)[0][:120] if k == "outside write" else d[:120])
                                 for *_, o in results for k, d in o.failures)
    print("\ndistinct failures (kind: detail, runs):")
    for (kind, detail), n in causes.most_common(60):
        print(f"  {n:5}  {kind}: {detail}")

    print("\nslowest runs:")
    for index, group, case, o in sorted(results, key=lambda r: -r[3].seconds)[:10]:
        print(f"  {o.seconds:6.2f} s  #{index} {group} {' '.join(case.argv)[:70]!r}  [{case.note[:60]}]")

    if args.failures and failing:
        for index, group, case, o in failing:
            fz.write_reproducer(case, o, args.failures / f"{index:04d}-{o.kinds[0].replace(' ', '-')}")
        print(f"\n{len(failing)} reproducers in {args.failures}/ (each: sh command.sh)")
    print(f"\ntotal {time.monotonic() - started:.0f} s")
    return 1 if failing else 0


if __name__ == "__main__":
    sys.exit(main())
