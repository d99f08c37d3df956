"""flexmbd: planar flexible multibody dynamics with ANCF beams — motion, dynamic stress and fatigue from one
simulation. SI units throughout (m, kg, s, N, Pa, rad).

The model-building API is here; the rest is reached as attributes, imported on first use: ``flexmbd.fatigue``
(counting, S–N curves, damage), ``flexmbd.stress`` (stress methods), ``flexmbd.figures`` (the report's figures),
and the subpackages ``model``, ``post``, ``io``, ``report``, ``study``, ``examples``."""

import importlib
from types import ModuleType

from flexmbd._core import __version__
from flexmbd.errors import (
    FatigueInputError,
    FlexmbdError,
    InternalError,
    ModelError,
    ModelFileError,
    OptionsError,
    OutputError,
    QualityWarning,
    ResultsFileError,
    ResultsWriteError,
    SettingsWarning,
    SolverError,
    UnfinishedRunWarning,
)
from flexmbd.io.results_file import read_results
from flexmbd.model.catenary import Droppers, Support, Wire
from flexmbd.model.contact import BeamSurface, Circle, Friction, Line
from flexmbd.model.handles import Beam, Contact, Joint, Load, RigidBody, Sensor, Spring
from flexmbd.model.markers import BeamPoint, BodyPoint, Ground
from flexmbd.model.model import Model
from flexmbd.model.options import NewtonSettings, SolverOptions, StaticOptions
from flexmbd.model.paths import arc, smooth
from flexmbd.model.sections import Material, Section, circular_section, hollow_circular_section, rectangular_section
from flexmbd.model.time_functions import (
    Constant,
    Expression,
    Harmonic,
    Integral,
    Linear,
    Ramp,
    Spline,
    Tabulated,
    UserFunction,
)
from flexmbd.post.contact_force import ContactForceStatistics, contact_force_statistics
from flexmbd.post.fatigue import HotSpot
from flexmbd.post.passage import Passage, passage
from flexmbd.post.results import ModalResult, SimulationResult, StaticResult
from flexmbd.post.stress import MaxStress

__all__ = [
    "Beam",
    "BeamPoint",
    "BeamSurface",
    "BodyPoint",
    "Circle",
    "Constant",
    "Contact",
    "ContactForceStatistics",
    "Droppers",
    "Expression",
    "FatigueInputError",
    "FlexmbdError",
    "Friction",
    "Ground",
    "Harmonic",
    "HotSpot",
    "Integral",
    "InternalError",
    "Joint",
    "Line",
    "Linear",
    "Load",
    "Material",
    "MaxStress",
    "ModalResult",
    "Model",
    "ModelError",
    "ModelFileError",
    "NewtonSettings",
    "OptionsError",
    "OutputError",
    "Passage",
    "QualityWarning",
    "Ramp",
    "ResultsFileError",
    "ResultsWriteError",
    "RigidBody",
    "Section",
    "Sensor",
    "SettingsWarning",
    "SimulationResult",
    "SolverError",
    "SolverOptions",
    "Spline",
    "Spring",
    "StaticOptions",
    "StaticResult",
    "Support",
    "Tabulated",
    "UnfinishedRunWarning",
    "UserFunction",
    "Wire",
    "__version__",
    "arc",
    "circular_section",
    "contact_force_statistics",
    "hollow_circular_section",
    "passage",
    "read_results",
    "rectangular_section",
    "smooth",
]

#: attribute → module, imported on first use (the figures bring matplotlib, the studies dask)
_SUBMODULES = {
    "fatigue": "flexmbd.post.fatigue",
    "stress": "flexmbd.post.stress",
    "figures": "flexmbd.report.figures",
    "model": "flexmbd.model",
    "post": "flexmbd.post",
    "io": "flexmbd.io",
    "report": "flexmbd.report",
    "study": "flexmbd.study",
    "examples": "flexmbd.examples",
}


def __getattr__(name: str) -> ModuleType:
    if name in _SUBMODULES:
        return importlib.import_module(_SUBMODULES[name])
    raise AttributeError(f"module 'flexmbd' has no attribute {name!r}")
