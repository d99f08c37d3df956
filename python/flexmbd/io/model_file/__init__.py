"""Model files (TOML): everything the Python API can build, plus the solver, report and fatigue settings of a run.

Plain numbers are SI (m, kg, s, N, Pa, rad); a value may carry its unit as a string ("207 GPa", "1 mm", "20 g",
"90 deg"), converted with pint (``flexmbd.units``). The model's items are the core's, checked by the core as they
are declared (``items``); the run's settings are the tables of ``settings``. Every error names the file, the line,
the field, the bad value and what is allowed (``ModelFileError``). ``docs/model_files.md`` describes every
table; ``examples/seed/seed.toml`` is a complete example.

Named items are tables keyed by their name: ``[material.steel]``, ``[section.wire]``, ``[beam.FB]``,
``[rigid_body.RB]``, ``[joint.clamp]``, ``[load.push]``, ``[spring.k1]``, ``[sensor.tip]``. A point on the model
(a *marker*) is an inline table: ``{ ground = [x, y] }``, ``{ body = "RB", local = [x, y] }``,
``{ beam = "FB", arc_length = 0.2 }`` (or ``"start"``/``"end"``) or ``{ beam = "FB", element = 0, xi = 0.5 }`` (local
coordinate ξ ∈ [0, 1] of an element numbered from 0 along the beam).
"""

from flexmbd.errors import ModelFileError
from flexmbd.io.model_file.fields import COLLECTIONS
from flexmbd.io.model_file.loading import LoadedModel, load_model_file, read_toml
from flexmbd.io.model_file.locations import SourceLines, validation_error
from flexmbd.io.model_file.overrides import apply_override
from flexmbd.io.model_file.settings import FatigueTable, ModelFile, ReportTable, StaticTable

__all__ = [
    "COLLECTIONS",
    "FatigueTable",
    "LoadedModel",
    "ModelFile",
    "ModelFileError",
    "ReportTable",
    "SourceLines",
    "StaticTable",
    "apply_override",
    "load_model_file",
    "read_toml",
    "validation_error",
]
