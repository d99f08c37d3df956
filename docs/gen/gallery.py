"""Generates the gallery's figures (gallery/<name>.png) at build time: each Python example of examples/ runs its
shortened check, which asserts its expectation, and writes its figure; each model-file example
(examples/NAME/NAME.toml) runs as its file says, and its figures are drawn (``flexmbd.report.gallery``: NAME.png and
NAME_*.png). All copied into the site (some seconds; the catenary's passage more than a minute). A figure already
made by the tests from their run of the example (``tests/test_gallery.py``, ``tests/test_examples.py``, into
``FLEXMBD_GALLERY`` as ``.ci/run`` sets it) is taken as it is, so that CI runs each example once."""

import importlib.util
import os
import sys
import tempfile
from pathlib import Path

import mkdocs_gen_files
from flexmbd.io.model_file import load_model_file
from flexmbd.report.gallery import example_figures

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
GALLERY = tuple(sorted(p.stem for p in EXAMPLES.glob("*/*.py") if p.stem == p.parent.name))  # examples/NAME/NAME.py

sys.dont_write_bytecode = True  # no __pycache__ in examples/
MADE = Path(os.environ.get("FLEXMBD_GALLERY", "/nonexistent"))  # the figures the tests made

with tempfile.TemporaryDirectory() as scratch:
    for name in GALLERY:
        if (MADE / f"{name}.png").is_file():
            with mkdocs_gen_files.open(f"gallery/{name}.png", "wb") as page:
                page.write((MADE / f"{name}.png").read_bytes())
            continue
        spec = importlib.util.spec_from_file_location(f"gallery_{name}", EXAMPLES / name / f"{name}.py")
        assert spec is not None and spec.loader is not None
        module = importlib.util.module_from_spec(spec)
        sys.modules[spec.name] = module  # for its dataclasses
        spec.loader.exec_module(module)
        figure = module.main(Path(scratch), short=True)
        with mkdocs_gen_files.open(f"gallery/{name}.png", "wb") as page:
            page.write(figure.read_bytes())
    for toml in sorted(p for p in EXAMPLES.glob("*/*.toml") if p.stem == p.parent.name):
        made = sorted(MADE.glob(f"{toml.stem}.png")) + sorted(MADE.glob(f"{toml.stem}_*.png"))
        drawn = made or example_figures(load_model_file(toml).simulate(), Path(scratch), toml.stem)
        for figure in drawn:
            with mkdocs_gen_files.open(f"gallery/{figure.name}", "wb") as page:
                page.write(figure.read_bytes())
