"""A pytest plugin for tools/mutation.py: empties tour's functools caches before
each test, so that a mutant in a function reached only through a cached one
(atlas borders, face plans) runs instead of the answer cached before the fork."""

import sys


def pytest_runtest_setup(item):
    for name, module in list(sys.modules.items()):
        if name == "tour" or name.startswith("tour."):
            for value in list(vars(module).values()):
                if callable(getattr(value, "cache_clear", None)) and hasattr(value, "cache_info"):
                    value.cache_clear()
