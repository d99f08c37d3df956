"""Seed case solved with Exudyn, the peer code of the flexmbd benchmark.

Model (SI units): a steel wire of length L = 0.4 m (d = 1 mm, A = 785.4e-9 m², I = 4.909e-14 m⁴,
rho = 7957.7 kg/m³, beam mass 0.0025 kg, E = 2.07e11 Pa) lies straight along +x from the origin, at rest,
under gravity g = (0, -9.81) m/s². It is discretised into N equal gradient-deficient ANCF cable elements
(``ObjectANCFCable2D`` on ``NodePoint2DSlope1`` nodes, axial strain and bending, default Gauss integration,
``bendingDamping = axialDamping = 0``; these are the names of the former ``physicsBendingDamping`` and
``physicsAxialDamping``). Gravity acts through one ``LoadMassProportional`` per element and one on the body.

Clamp at x = 0: three ``CoordinateConstraint`` (``ObjectConnectorCoordinate``) between a ground coordinate
and coordinates 0, 1 (position) and 3 (y component of the slope) of the first node; coordinate 2, the stretch
of the slope, stays free, so position and slope direction are fixed.

Weld at x = L: a rigid body (``NodeRigidBody2D`` + ``ObjectRigidBody2D``, m = 0.02 kg, J = 1.58e-6 kg·m²
about its centre of mass, centre of mass at (L, 0)) is joined to the last cable element by an
``ObjectJointGeneric`` between a ``MarkerBodyRigid`` at the element's end (its frame follows the cable
position and slope direction there) and a ``MarkerBodyRigid`` at the body's centre, with
``constrainedAxes = [1, 1, 0, 0, 0, 1]``: both in-plane translations and the rotation about z are locked,
so the tip position equals the body's centre and the tip slope angle equals the body's rotation.
A revolute joint (``ObjectJointRevolute2D``) would only lock the translations; the generic joint gives
position and orientation coupling in one index-3 constraint.

Solver: implicit generalized-alpha (``exu.SolveDynamic``), index 3, consistent initial accelerations, fixed
step size, full or modified Newton, Eigen sparse LU (or a dense LU: ``linear_solver``), no visualization, no
solution file, no Python callbacks; the tip node position is stored internally by a ``SensorNode`` every ``sample_dt``.

Newton tolerance: flexmbd stops when the coordinate increments are below atol + rtol·|q_i|. Exudyn's
default test is residual based (‖r‖₂ / ‖r₀‖₂ ≤ relativeTolerance or ‖r‖₂ ≤ absoluteTolerance, r in N and m
mixed); with relativeTolerance = 1e-8 it asks for residuals below the round-off level of the cable forces
(≈ 2e-7 N for N = 512, while ‖r₀‖ ≈ 15 N in the first step), so Newton does not converge. Here Exudyn's increment
test is used instead (``newton.residualMode = 1``, ``adaptInitialResidual`` on): an iteration has converged
when the L2 norm of the coordinate increment Δq (m, 1, rad) is ≤ ``newton_tol``·‖Δq of the first iteration‖
(``relativeTolerance = newton_tol``) or ≤ ``newton_tol``·L (``absoluteTolerance``, in m), which matches
flexmbd's rtol·|q| with |q| ≈ L for the positions. flexmbd also bounds the constraint residual separately;
Exudyn's increment test has no such extra check.

Exudyn is an optional, benchmark-only dependency (``pip install exudyn``); it is imported inside
``simulate_seed_exudyn``.

Usage: ``python benches/exudyn_seed.py --elements 8 --t-end 3 --dt 1e-4 --rho-inf 0.9 --newton-tol 1e-8``.
"""

from __future__ import annotations

import argparse
import time
from typing import Any

import numpy as np

LENGTH = 0.4
AREA = 785.4e-9
SECOND_MOMENT = 4.909e-14
DENSITY = 7957.7
YOUNGS_MODULUS = 2.07e11
GRAVITY = -9.81
TIP_MASS = 0.02
TIP_INERTIA = 1.58e-6


def _import_exudyn() -> tuple[Any, Any]:
    """Return the modules exudyn and exudyn.itemInterface, with a clear message if Exudyn is missing."""
    try:
        import exudyn
        import exudyn.itemInterface
    except ImportError as err:
        raise ImportError(
            "the Exudyn comparison needs the optional benchmark dependency exudyn: pip install exudyn"
        ) from err
    return exudyn, exudyn.itemInterface


def build_seed_model(mbs: Any, elements: int, stiffness_scale: float = 1.0, gravity_scale: float = 1.0) -> dict:
    """Add the seed case to the Exudyn system ``mbs``; return the item indices needed for output.

    ``stiffness_scale`` multiplies E and ``gravity_scale`` multiplies g (both 1 for the seed case).
    """
    if elements < 1:
        raise ValueError(f"elements must be >= 1, got {elements}")
    _, eii = _import_exudyn()

    element_length = LENGTH / elements
    youngs_modulus = YOUNGS_MODULUS * stiffness_scale
    gravity = [0.0, GRAVITY * gravity_scale, 0.0]

    nodes = [
        mbs.AddNode(eii.NodePoint2DSlope1(referenceCoordinates=[i * element_length, 0.0, 1.0, 0.0]))
        for i in range(elements + 1)
    ]
    cables = []
    for i in range(elements):
        cable = mbs.AddObject(
            eii.ObjectANCFCable2D(
                length=element_length,
                massPerLength=DENSITY * AREA,
                bendingStiffness=youngs_modulus * SECOND_MOMENT,
                axialStiffness=youngs_modulus * AREA,
                bendingDamping=0.0,
                axialDamping=0.0,
                nodeNumbers=[nodes[i], nodes[i + 1]],
            )
        )
        cables.append(cable)
        mass_marker = mbs.AddMarker(eii.MarkerBodyMass(bodyNumber=cable))
        mbs.AddLoad(eii.LoadMassProportional(markerNumber=mass_marker, loadVector=gravity))

    ground_node = mbs.AddNode(eii.NodePointGround(referenceCoordinates=[0.0, 0.0, 0.0]))
    ground_coordinate = mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=ground_node, coordinate=0))
    for coordinate in (0, 1, 3):
        node_coordinate = mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=nodes[0], coordinate=coordinate))
        mbs.AddObject(eii.ObjectConnectorCoordinate(markerNumbers=[ground_coordinate, node_coordinate]))

    body_node = mbs.AddNode(eii.NodeRigidBody2D(referenceCoordinates=[LENGTH, 0.0, 0.0]))
    body = mbs.AddObject(eii.ObjectRigidBody2D(mass=TIP_MASS, inertia=TIP_INERTIA, nodeNumber=body_node))
    body_mass = mbs.AddMarker(eii.MarkerBodyMass(bodyNumber=body))
    mbs.AddLoad(eii.LoadMassProportional(markerNumber=body_mass, loadVector=gravity))

    tip_frame = mbs.AddMarker(eii.MarkerBodyRigid(bodyNumber=cables[-1], localPosition=[element_length, 0.0, 0.0]))
    body_frame = mbs.AddMarker(eii.MarkerBodyRigid(bodyNumber=body, localPosition=[0.0, 0.0, 0.0]))
    mbs.AddObject(eii.ObjectJointGeneric(markerNumbers=[tip_frame, body_frame], constrainedAxes=[1, 1, 0, 0, 0, 1]))

    return {"tip_node": nodes[-1], "body_node": body_node, "nodes": nodes}


def simulate_seed_exudyn(
    elements: int,
    t_end: float = 3.0,
    dt: float = 1e-4,
    rho_inf: float = 0.9,
    newton_tol: float = 1e-8,
    sample_dt: float = 1e-3,
    modified_newton: bool = False,
    linear_solver: str = "EigenSparse",
    *,
    stiffness_scale: float = 1.0,
    gravity_scale: float = 1.0,
) -> dict:
    """Simulate the seed case with Exudyn and return timing, tip samples and solver counters.

    ``linear_solver`` names an ``exudyn.LinearSolverType`` (``EigenSparse``, ``EXUdense`` or ``EigenDense``).

    ``wall_s`` is the time spent in ``SolveDynamic`` only (model building and assembly excluded).
    """
    exu, eii = _import_exudyn()

    steps = round(t_end / dt)
    if steps < 1 or abs(steps * dt - t_end) > 1e-9 * max(t_end, 1.0):
        raise ValueError(f"t_end = {t_end} must be a positive multiple of dt = {dt}")

    system_container = exu.SystemContainer()
    mbs = system_container.AddSystem()
    items = build_seed_model(mbs, elements, stiffness_scale=stiffness_scale, gravity_scale=gravity_scale)
    tip_sensor = mbs.AddSensor(
        eii.SensorNode(
            nodeNumber=items["tip_node"],
            outputVariableType=exu.OutputVariableType.Position,
            storeInternal=True,
            writeToFile=False,
        )
    )
    mbs.Assemble()

    settings = exu.SimulationSettings()
    integration = settings.timeIntegration
    integration.startTime = 0.0
    integration.endTime = t_end
    integration.numberOfSteps = steps
    integration.adaptiveStep = False
    integration.automaticStepSize = False
    integration.verboseMode = 0
    integration.generalizedAlpha.useNewmark = False
    integration.generalizedAlpha.spectralRadius = rho_inf
    integration.generalizedAlpha.useIndex2Constraints = False
    integration.generalizedAlpha.computeInitialAccelerations = True
    integration.newton.useModifiedNewton = modified_newton
    integration.newton.residualMode = 1
    integration.newton.adaptInitialResidual = True
    integration.newton.relativeTolerance = newton_tol
    integration.newton.absoluteTolerance = newton_tol * LENGTH
    settings.linearSolver.solverType = getattr(exu.LinearSolverType, linear_solver)
    settings.parallel.numberOfThreads = 1
    settings.solution.file.write = False
    settings.solution.sensors.writePeriod = sample_dt

    start = time.perf_counter()
    success = mbs.SolveDynamic(settings, storeSolver=True)
    wall_s = time.perf_counter() - start
    if not success:
        raise RuntimeError(f"Exudyn SolveDynamic failed (elements={elements}, dt={dt})")

    iterations = mbs.sys["dynamicSolver"].it
    samples = mbs.GetSensorStoredData(tip_sensor)
    used = {
        "exudyn_version": exu.__version__,
        "elements": elements,
        "solverType": str(integration.solverType),
        "endTime": t_end,
        "numberOfSteps": steps,
        "stepSize": dt,
        "adaptiveStep": integration.adaptiveStep,
        "automaticStepSize": integration.automaticStepSize,
        "generalizedAlpha.spectralRadius": rho_inf,
        "generalizedAlpha.useIndex2Constraints": integration.generalizedAlpha.useIndex2Constraints,
        "generalizedAlpha.computeInitialAccelerations": integration.generalizedAlpha.computeInitialAccelerations,
        "newton.useModifiedNewton": integration.newton.useModifiedNewton,
        "newton.residualMode": integration.newton.residualMode,
        "newton.adaptInitialResidual": integration.newton.adaptInitialResidual,
        "newton.relativeTolerance": integration.newton.relativeTolerance,
        "newton.absoluteTolerance": integration.newton.absoluteTolerance,
        "newton.maxIterations": integration.newton.maxIterations,
        "linearSolver.solverType": str(settings.linearSolver.solverType),
        "parallel.numberOfThreads": settings.parallel.numberOfThreads,
        "solution.file.write": settings.solution.file.write,
        "solution.sensors.writePeriod": sample_dt,
        "stiffness_scale": stiffness_scale,
        "gravity_scale": gravity_scale,
    }
    return {
        "wall_s": wall_s,
        "t": samples[:, 0].copy(),
        "tip_x": samples[:, 1].copy(),
        "tip_y": samples[:, 2].copy(),
        "steps": iterations.currentStepIndex - 1,
        "newton_iterations": iterations.newtonStepsCount,
        "jacobian_updates": iterations.newtonJacobiCount,
        "settings": used,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description="Time the seed case (clamped ANCF wire with tip body) in Exudyn.")
    parser.add_argument("--elements", type=int, required=True, help="number of ANCF cable elements N")
    parser.add_argument("--t-end", type=float, default=3.0, help="end time [s]")
    parser.add_argument("--dt", type=float, default=1e-4, help="fixed step size [s]")
    parser.add_argument("--rho-inf", type=float, default=0.9, help="generalized-alpha spectral radius")
    parser.add_argument("--newton-tol", type=float, default=1e-8, help="Newton relative tolerance")
    parser.add_argument("--modified-newton", action="store_true", help="use Exudyn's modified Newton")
    parser.add_argument("--linear-solver", default="EigenSparse", help="EigenSparse, EXUdense or EigenDense")
    parser.add_argument("--csv", help="write the samples (t, tip_x, tip_y) to this CSV file")
    args = parser.parse_args()

    result = simulate_seed_exudyn(
        args.elements,
        t_end=args.t_end,
        dt=args.dt,
        rho_inf=args.rho_inf,
        newton_tol=args.newton_tol,
        modified_newton=args.modified_newton,
        linear_solver=args.linear_solver,
    )
    steps = result["steps"]
    print(
        f"exudyn n={args.elements} dt={args.dt:g} steps={steps} wall_s={result['wall_s']:.3f} "
        f"us_per_step={1e6 * result['wall_s'] / steps:.1f}"
    )
    if args.csv:
        table = np.column_stack([result["t"], result["tip_x"], result["tip_y"]])
        np.savetxt(args.csv, table, delimiter=",", header="t,tip_x,tip_y", comments="", fmt="%.12g")


if __name__ == "__main__":
    main()
