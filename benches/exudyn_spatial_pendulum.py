"""Exudyn's spatial ANCF cable as a swinging pendulum: the reference values of the spatial pendulum's test.

A steel wire (E = 2.1e11 Pa, rho = 7850 kg/m³, 2 mm diameter: A = pi·1e-6 m², I = pi·1e-12/4 m⁴; SI units
throughout) of 1 m, straight along +x, meshed with 8 ``ObjectANCFCable`` elements (Exudyn 1.13.6; default Gauss
orders: 5 axial, 3 bending points; engineering strain, material curvature), is pinned at x = 0 (three
``CoordinateConstraint`` on the first node's position) and released at rest under gravity (0, -9.81, 0) with a
constant force (0, 0, 0.02) N at its free end, so that it swings out of its plane. Generalized-α (index 3,
rho_inf = 0.9, initial accelerations computed), fixed step 1e-3 s, full Newton, its increments to 1e-10. The
script prints the tip's position at t = 0.1 … 0.5 s at full precision; ``tests/test_spatial.py`` holds them
(``EXUDYN_TIP``) and runs the same model in flexmbd.

Usage: python benches/exudyn_spatial_pendulum.py   (needs the ``bench`` extra: pip install -e ".[bench]")
"""

import math
import warnings

import exudyn as exu
from exudyn.itemInterface import (
    LoadForceVector,
    LoadMassProportional,
    MarkerBodyMass,
    MarkerNodeCoordinate,
    MarkerNodePosition,
    NodePointGround,
    NodePointSlope1,
    ObjectANCFCable,
    ObjectConnectorCoordinate,
    SensorNode,
)

LENGTH, ELEMENTS = 1.0, 8
E, DENSITY = 2.1e11, 7850.0
AREA, SECOND_MOMENT = math.pi * 1e-6, math.pi * 1e-12 / 4
TIP_FORCE = 0.02
T_END, DT = 0.5, 1e-3
RHO_INF = 0.9


def add_wire(mbs: exu.MainSystem, elements: int) -> list[int]:
    """Adds the wire of ``elements`` cables, its pin, gravity and tip force to ``mbs``; returns its nodes."""
    element_length = LENGTH / elements
    nodes = [
        mbs.AddNode(NodePointSlope1(referenceCoordinates=[i * element_length, 0.0, 0.0, 1.0, 0.0, 0.0]))
        for i in range(elements + 1)
    ]
    for i in range(elements):
        cable = mbs.AddObject(
            ObjectANCFCable(
                nodeNumbers=[nodes[i], nodes[i + 1]],
                length=element_length,
                massPerLength=DENSITY * AREA,
                bendingStiffness=E * SECOND_MOMENT,
                axialStiffness=E * AREA,
            )
        )
        mass = mbs.AddMarker(MarkerBodyMass(bodyNumber=cable))
        mbs.AddLoad(LoadMassProportional(markerNumber=mass, loadVector=[0.0, -9.81, 0.0]))
    ground = mbs.AddNode(NodePointGround(referenceCoordinates=[0.0, 0.0, 0.0]))
    ground_coordinate = mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=ground, coordinate=0))
    for coordinate in range(3):
        node_coordinate = mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=nodes[0], coordinate=coordinate))
        mbs.AddObject(ObjectConnectorCoordinate(markerNumbers=[ground_coordinate, node_coordinate]))
    tip = mbs.AddMarker(MarkerNodePosition(nodeNumber=nodes[-1]))
    mbs.AddLoad(LoadForceVector(markerNumber=tip, loadVector=[0.0, 0.0, TIP_FORCE]))
    return nodes


def simulation_settings(t_end: float, dt: float, tol: float, *, modified: bool) -> exu.SimulationSettings:
    """Generalized-α (index 3, rho_inf = 0.9, initial accelerations computed) at the fixed step ``dt`` [s] to
    ``t_end`` [s], full or modified Newton with Exudyn's increment test (as in benches/exudyn_seed.py): |Δq| ≤ ``tol``
    of the first increment or ``tol``·L [m]; no solution file."""
    settings = exu.SimulationSettings()
    integration = settings.timeIntegration
    integration.endTime = t_end
    integration.numberOfSteps = round(t_end / dt)
    integration.adaptiveStep = False
    integration.automaticStepSize = False
    integration.verboseMode = 0
    integration.generalizedAlpha.useNewmark = False
    integration.generalizedAlpha.spectralRadius = RHO_INF
    integration.generalizedAlpha.useIndex2Constraints = False
    integration.generalizedAlpha.computeInitialAccelerations = True
    integration.newton.useModifiedNewton = modified
    integration.newton.residualMode = 1
    integration.newton.adaptInitialResidual = True
    integration.newton.relativeTolerance = tol
    integration.newton.absoluteTolerance = tol * LENGTH
    settings.solution.file.write = False
    return settings


def main() -> None:
    warnings.simplefilter("ignore", DeprecationWarning)
    container = exu.SystemContainer()
    mbs = container.AddSystem()
    nodes = add_wire(mbs, ELEMENTS)
    sensor = mbs.AddSensor(
        SensorNode(nodeNumber=nodes[-1], outputVariableType=exu.OutputVariableType.Position, storeInternal=True)
    )
    mbs.Assemble()
    settings = simulation_settings(T_END, DT, 1e-10, modified=False)
    settings.solution.sensors.writePeriod = 0.1
    mbs.SolveDynamic(settings)
    for row in mbs.GetSensorStoredData(sensor)[1:]:
        print(f"    ({float(row[0])!r}, [{float(row[1])!r}, {float(row[2])!r}, {float(row[3])!r}]),")


if __name__ == "__main__":
    main()
