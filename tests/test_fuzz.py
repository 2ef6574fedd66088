"""The fuzzer in CI: mutated tour files, images and output patterns (see
tests/hostile.py) through tour's loaders in-process and through the real
command line, with a fixed seed. Each run must end with exit 0 or 2, one
line, no traceback, within 20 s, and nothing written outside its output.
bench/fuzz.py runs the same cases by the thousand."""

import sys

import pytest
from hypothesis import HealthCheck, given, settings

import fuzzing as fz
import hostile

#: Fixed seed, no example database: every run tries the same cases.
FIXED = dict(derandomize=True, database=None, deadline=None, print_blob=False,
             suppress_health_check=list(HealthCheck))


def explain(case, failures) -> str:
    return "; ".join(f"{kind}: {detail}" for kind, detail in failures) + f"  [{case.note}]"


@pytest.fixture(scope="module")
def worker():
    w = fz.Worker()
    yield w
    w.close()


ISSUE = hostile.issue_cases()


@pytest.mark.slow
@pytest.mark.parametrize("name", ISSUE)
def test_each_input_issue_14_names(name):
    case = ISSUE[name]
    outcome = fz.run_case(case)
    assert not outcome.failures, explain(case, outcome.failures)


@pytest.mark.slow
@settings(max_examples=300, **FIXED)
@given(case=hostile.tour_cases(heavy=False))
def test_loaders_raise_only_tour_errors(worker, case):
    failures = fz.run_in_process(case, worker, ("load", "validate"))
    assert not failures, explain(case, failures)


@pytest.mark.slow
@settings(max_examples=150, **FIXED)
@given(case=hostile.image_cases(heavy=False))
def test_image_readers_raise_only_tour_errors(worker, case):
    failures = fz.run_in_process(case, worker, ("image_size", "read_image"), target=case.image)
    assert not failures, explain(case, failures)


@pytest.mark.slow
@settings(max_examples=60, **FIXED)
@given(case=hostile.tour_cases(heavy=False))
def test_commands_on_tour_files(case):
    outcome = fz.run_case(case)
    assert not outcome.failures, explain(case, outcome.failures)


@pytest.mark.slow
@settings(max_examples=30, **FIXED)
@given(case=hostile.image_cases(heavy=False))
def test_commands_on_images(case):
    outcome = fz.run_case(case)
    assert not outcome.failures, explain(case, outcome.failures)


@pytest.mark.slow
@settings(max_examples=30, **FIXED)
@given(case=hostile.pattern_cases())
def test_output_patterns_and_ids(case):
    outcome = fz.run_case(case)
    assert not outcome.failures, explain(case, outcome.failures)


# --- the judge itself: it must see what it is there to see ------------------------------


def test_a_write_beside_the_output_is_seen(tmp_path):
    before = {"work/tour.yaml": ("file", 1, 0, "a")}
    after = dict(before, **{"work/out/x.png": ("file", 2, 0, "b"), "beside/x": ("file", 1, 0, "c"),
                            "work/outside.png": ("file", 1, 0, "d")})
    assert fz.outside_changes(before, after, "out") == ["created beside/x", "created work/outside.png"]
    assert fz.outside_changes(before, {}, None) == ["deleted work/tour.yaml"]


def test_a_traceback_or_a_second_line_is_seen():
    case = hostile.Case({}, ["info", "tour.yaml"])
    o = fz.Outcome(1, "", "Traceback (most recent call last):\n  File \"x\"\nValueError: boom\n", 0.1)
    fz.judge(case, o, None)
    assert ("traceback", "ValueError: boom") in o.failures and "exit status" in o.kinds
    o = fz.Outcome(2, "", "tour info: bad\nand more\n", 0.1)
    fz.judge(case, o, None)
    assert o.kinds == ["lines"]
    o = fz.Outcome(2, "", "tour info: a raw \x1b[2J escape\n", 0.1)
    fz.judge(case, o, None)
    assert o.kinds == ["raw character"]


def test_a_hang_and_a_write_outside_are_seen_in_a_real_run():
    case = hostile.Case({"tmp": hostile.Dir(), "beside/keep.txt": b"x"}, ["info", "tour.yaml"], None)
    sleeper = [sys.executable, "-c", "import time; time.sleep(30)"]
    outcome = fz.run_case(case, timeout=1.0, program=sleeper)
    assert outcome.kinds == ["timeout"] and outcome.seconds < 5
    writer = [sys.executable, "-c", "open('../beside/keep.txt', 'w').write('mine')"]
    outcome = fz.run_case(case, program=writer)
    assert outcome.failures == [("outside write", "changed beside/keep.txt")]
