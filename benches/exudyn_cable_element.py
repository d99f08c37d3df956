"""Exudyn's spatial ANCF cable element at deformed states: the reference values of the spatial cable's test.

One ``ObjectANCFCable`` (Exudyn 1.13.6, on two ``NodePointSlope1`` nodes) of length 0.05 m, the steel wire of
1 mm diameter (E = 2.07e11 Pa, A = 785.4e-9 m², I = 4.909e-14 m⁴, rho = 7957.7 kg/m³; SI units throughout),
straight along +x in its reference configuration, default Gauss orders (9 for the axial term, 5 for bending: 5 and 3
points), is put into three deformed states drawn from a seeded generator; for each the script prints the nodal
coordinates e = [r_A, r'_A, r_B, r'_B] and Exudyn's ODE2 right-hand side, -Q (Q the elastic force), both at full
precision. ``crates/flexmbd-core/src/element/ancf_cable_3d/tests.rs`` holds them (``EXUDYN_CABLE``) and checks
``AncfCable3d``'s force against them.

Usage: python benches/exudyn_cable_element.py   (needs the ``bench`` extra: pip install -e ".[bench]")
"""

import warnings

import exudyn as exu
import numpy as np
from exudyn.itemInterface import NodePointSlope1, ObjectANCFCable

LENGTH = 0.05
E, AREA, SECOND_MOMENT, DENSITY = 2.07e11, 785.4e-9, 4.909e-14, 7957.7


def right_hand_side(displacement: np.ndarray) -> np.ndarray:
    """Exudyn's ODE2 right-hand side of the one-element cable displaced by ``displacement`` from its reference."""
    container = exu.SystemContainer()
    mbs = container.AddSystem()
    nodes = [mbs.AddNode(NodePointSlope1(referenceCoordinates=[x, 0.0, 0.0, 1.0, 0.0, 0.0])) for x in (0.0, LENGTH)]
    mbs.AddObject(
        ObjectANCFCable(
            nodeNumbers=nodes,
            length=LENGTH,
            massPerLength=DENSITY * AREA,
            bendingStiffness=E * SECOND_MOMENT,
            axialStiffness=E * AREA,
        )
    )
    mbs.Assemble()
    settings = exu.SimulationSettings()
    settings.solutionSettings.writeSolutionToFile = False  # no solution/coordinatesSolution.txt
    solver = exu.MainSolverStatic()
    solver.InitializeSolver(mbs, settings)
    mbs.systemData.SetODE2Coordinates(list(displacement), configuration=exu.ConfigurationType.Current)
    solver.ComputeODE2RHS(mbs)
    return np.array(solver.GetSystemResidual())


def main() -> None:
    warnings.simplefilter("ignore", DeprecationWarning)
    rng = np.random.default_rng(7)
    reference = np.array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0, LENGTH, 0.0, 0.0, 1.0, 0.0, 0.0])
    for k in range(3):
        a = 0.01 * (k + 1)  # positions moved by up to a·L, slopes by up to 5a
        scale = np.repeat([a * LENGTH, 5 * a, a * LENGTH, 5 * a], 3)
        displacement = rng.uniform(-1.0, 1.0, 12) * scale
        rhs = right_hand_side(displacement)
        print("state", ", ".join(repr(float(x)) for x in reference + displacement))
        print("rhs  ", ", ".join(repr(float(x)) for x in rhs))


if __name__ == "__main__":
    main()
