"""The docstring examples of every sb3_vic module, run as doctests on the installed package."""

import doctest
import importlib
import pkgutil

import pytest

import sb3_vic

MODULES = sorted(name for _, name, _ in pkgutil.walk_packages(sb3_vic.__path__, "sb3_vic.")
                 if not name.endswith("__main__"))


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    result = doctest.testmod(importlib.import_module(name), optionflags=doctest.ELLIPSIS)
    assert result.failed == 0, f"{result.failed} of {result.attempted} examples failed in {name}"


def test_the_examples_are_found():
    attempted = sum(doctest.testmod(importlib.import_module(name)).attempted for name in MODULES)
    assert attempted >= 10  # the wrappers', envs', config's, registration's and actuators' examples
