"""The report's figures.

The module ``flexmbd.report.figures``, importable as ``flexmbd.figures`` too (``from flexmbd.figures import …``): one
module object under both names."""

import importlib
import sys

sys.modules[__name__] = importlib.import_module("flexmbd.report.figures")
