"""flexmbd: planar flexible multibody dynamics with ANCF beams — motion, dynamic stress and fatigue from one
simulation. SI units throughout (m, kg, s, N, Pa, rad)."""

from ._core import __version__
from .errors import (
    FlexmbdError,
    InternalError,
    ModelError,
    OptionsError,
    OutputError,
    QualityWarning,
    ResultsFileError,
    ResultsWriteError,
    SolverError,
    UnfinishedRunWarning,
)
from .markers import BeamPoint, BodyPoint, Ground
from .model import Model
from .options import NewtonSettings, SolverOptions, StaticOptions
from .results import ModalResult, SimulationResult, StaticResult
from .results_file import read_results
from .sections import Material, Section, circular_section, hollow_circular_section, rectangular_section
from .time_functions import Constant, Harmonic, Ramp, Tabulated

__all__ = [
    "BeamPoint",
    "BodyPoint",
    "Constant",
    "FlexmbdError",
    "Ground",
    "Harmonic",
    "InternalError",
    "Material",
    "ModalResult",
    "Model",
    "ModelError",
    "NewtonSettings",
    "OptionsError",
    "OutputError",
    "QualityWarning",
    "Ramp",
    "ResultsFileError",
    "ResultsWriteError",
    "Section",
    "SimulationResult",
    "SolverError",
    "SolverOptions",
    "StaticOptions",
    "StaticResult",
    "Tabulated",
    "UnfinishedRunWarning",
    "__version__",
    "circular_section",
    "hollow_circular_section",
    "read_results",
    "rectangular_section",
]
