"""The gallery's Python examples (examples/<name>/<name>.py), each run in its shortened form: its ``check`` asserts
the result against the expectation stated in its docstring, and its figure is written into a temporary directory."""

from __future__ import annotations

import importlib.util
import os
import shutil
import sys
from pathlib import Path
from types import ModuleType

import pytest

EXAMPLES = Path(__file__).parents[1] / "examples"
GALLERY = tuple(sorted(p.stem for p in EXAMPLES.glob("*/*.py") if p.stem == p.parent.name))  # examples/NAME/NAME.py


def example(name: str) -> ModuleType:
    """The example's script imported as a module (the examples are not a package)."""
    spec = importlib.util.spec_from_file_location(f"gallery_{name}", EXAMPLES / name / f"{name}.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # for its dataclasses
    monkey = pytest.MonkeyPatch()
    with monkey.context() as patch:
        patch.setattr(sys, "dont_write_bytecode", True)  # no __pycache__ in the repository
        spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize("name", GALLERY)
def test_the_example_meets_its_expectation(name: str, tmp_path: Path) -> None:
    """With ``FLEXMBD_GALLERY`` set (by ``.ci/run``), the figure is kept there for the documentation's gallery,
    which then takes it instead of running the example a second time."""
    module = example(name)
    assert module.__doc__ and "SI units" in module.__doc__
    figure = module.main(tmp_path, short=True)
    assert figure == tmp_path / f"{name}.png" and figure.stat().st_size > 10_000
    if os.environ.get("FLEXMBD_GALLERY"):
        kept = Path(os.environ["FLEXMBD_GALLERY"])
        kept.mkdir(parents=True, exist_ok=True)
        shutil.copy(figure, kept / figure.name)
