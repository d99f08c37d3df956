"""Fatigue: cycle counting, S–N curves, mean stress and damage.

The module ``flexmbd.post.fatigue``, importable as ``flexmbd.fatigue`` too (``from flexmbd.fatigue import …``): one
module object under both names."""

import importlib
import sys

sys.modules[__name__] = importlib.import_module("flexmbd.post.fatigue")
