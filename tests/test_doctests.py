"""The docstring examples of every sb3_vic module, run as doctests on the installed package.

Only modules that have examples are test cases: a module without any would run zero examples and pass.
"""

import doctest
import importlib
import pkgutil

import pytest

import sb3_vic

ALL_MODULES = sorted(name for _, name, _ in pkgutil.walk_packages(sb3_vic.__path__, "sb3_vic.")
                     if not name.endswith("__main__"))


def example_count(name: str) -> int:
    return sum(len(test.examples) for test in doctest.DocTestFinder().find(importlib.import_module(name)))


MODULES = [name for name in ALL_MODULES if example_count(name) > 0]


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    result = doctest.testmod(importlib.import_module(name), optionflags=doctest.ELLIPSIS)
    assert result.attempted > 0 and result.failed == 0, f"{result.failed} of {result.attempted} failed in {name}"


def test_the_examples_are_found():
    # the wrappers', envs', config's, registration's and actuators' examples at least
    assert {"sb3_vic.wrappers.control", "sb3_vic.config", "sb3_vic.registration", "sb3_vic.envs.actuators"} <= set(
        MODULES)
