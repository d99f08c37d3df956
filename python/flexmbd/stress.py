"""Stress methods: strain, section forces and fibre stress of beams.

The module ``flexmbd.post.stress``, importable as ``flexmbd.stress`` too (``from flexmbd.stress import …``): one
module object under both names."""

import importlib
import sys

sys.modules[__name__] = importlib.import_module("flexmbd.post.stress")
