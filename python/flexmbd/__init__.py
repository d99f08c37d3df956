"""flexmbd: planar flexible multibody dynamics with ANCF beams — motion, dynamic stress and fatigue from one
simulation. SI units throughout (m, kg, s, N, Pa, rad)."""

from flexmbd._core import __version__
from flexmbd.errors import (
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
from flexmbd.io.results_file import read_results
from flexmbd.model.handles import Beam, Joint, Load, RigidBody, Sensor, Spring
from flexmbd.model.markers import BeamPoint, BodyPoint, Ground
from flexmbd.model.model import Model
from flexmbd.model.options import NewtonSettings, SolverOptions, StaticOptions
from flexmbd.model.sections import Material, Section, circular_section, hollow_circular_section, rectangular_section
from flexmbd.model.time_functions import Constant, Harmonic, Integral, Linear, Ramp, Tabulated
from flexmbd.post.results import ModalResult, SimulationResult, StaticResult

__all__ = [
    "Beam",
    "BeamPoint",
    "BodyPoint",
    "Constant",
    "FlexmbdError",
    "Ground",
    "Harmonic",
    "Integral",
    "InternalError",
    "Joint",
    "Linear",
    "Load",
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
    "RigidBody",
    "Section",
    "Sensor",
    "SimulationResult",
    "SolverError",
    "SolverOptions",
    "Spring",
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
