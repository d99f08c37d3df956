"""The examples in the package's docstrings run as doctests and give what they show."""

from __future__ import annotations

import doctest
import importlib
import pkgutil

import flexmbd
import pytest


def _modules() -> list[str]:
    names = [m.name for m in pkgutil.walk_packages(flexmbd.__path__, "flexmbd.") if not m.name.endswith("__main__")]
    # an alias module (flexmbd.fatigue for flexmbd.post.fatigue) is the same module under a second name
    return [name for name in names if importlib.import_module(name).__name__ == name]


MODULES = _modules()


def test_the_docstrings_hold_examples() -> None:
    """A floor on the examples, so that losing them (or not finding them) fails."""
    finder = doctest.DocTestFinder()
    examples = sum(len(t.examples) for name in MODULES for t in finder.find(importlib.import_module(name)))
    assert examples >= 15, examples


@pytest.mark.parametrize("name", MODULES)
def test_the_examples_of_the_module_run(name: str) -> None:
    failed, _ = doctest.testmod(importlib.import_module(name), optionflags=doctest.ELLIPSIS, verbose=False)
    assert failed == 0, f"{failed} example(s) of {name} failed (run python -m doctest -v on it)"
