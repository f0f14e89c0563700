"""Benchmark of the flexible FFRF shaft: mesh, reduction, accuracy and steps per second.

Run ``python -m rotormbs.mbs.ffrf_benchmark [--fine]``. It prints one line per measurement
(the numbers quoted in ``docs/notes/ffrf.md``); nothing is asserted here, the accuracy
checks live in ``tests/test_ffrf.py``. The case: steel shaft L = 1 m, D = 0.05 m, bearings
of 1e6 N/m (300 N s/m) at z = 0.1 and 0.9 m, 2 g unbalance on the rim at midspan, constant
spin 25 Hz.
"""

from __future__ import annotations

import argparse
import math
import time

import exudyn as exu
import exudyn.itemInterface as items
import numpy as np
import scipy.sparse.linalg as sla

from rotormbs.mbs.ffrf import (
    add_bearing_to_ground,
    add_flexible_body,
    add_interface_marker,
    add_spin_drive,
    add_unbalance_mass,
    integrator_settings,
    reduce_shaft,
)
from rotormbs.solid import SolidMaterial, assemble_solid, revolved_hex_mesh

STEEL = SolidMaterial(youngs_modulus=2.1e11, poissons_ratio=0.3, density=7850.0)
BEARING_PLANES = (0.1, 0.9)
BEARING_STIFFNESS, BEARING_DAMPING = 1.0e6, 300.0
SPIN_SPEED = 2.0 * math.pi * 25.0
UNBALANCE_MASS = 2e-3


def _report(label: str, value) -> None:
    print(f"{label:58s} {value}")


def _spinning_run(reduced, *, node_count, modified_newton, step_size, end_time):
    """Constant-spin unbalance transient; returns (steps per second, Newton iterations per
    step, Jacobians per step, steady orbit radius at the second bearing in m)."""
    container = exu.SystemContainer()
    mbs = container.AddSystem()
    body = add_flexible_body(mbs, reduced, angular_velocity=(0.0, 0.0, SPIN_SPEED),
                             stiffness_proportional_damping=2e-5)
    for z in BEARING_PLANES:
        add_bearing_to_ground(mbs, body, z, [BEARING_STIFFNESS] * 3, [BEARING_DAMPING] * 3,
                              node_count=node_count)
    add_spin_drive(mbs, body, SPIN_SPEED, stiffness=1e4, damping=10.0)
    add_unbalance_mass(mbs, body, 0.5, 0.025, UNBALANCE_MASS, spin_speed=SPIN_SPEED)
    marker = add_interface_marker(mbs, body, BEARING_PLANES[1], rigid=False)
    sensor = mbs.AddSensor(items.SensorMarker(
        markerNumber=marker, outputVariableType=exu.OutputVariableType.Position,
        storeInternal=True))
    mbs.Assemble()
    settings = integrator_settings(end_time, step_size, modified_newton=modified_newton,
                                   spectral_radius=0.8)
    start = time.perf_counter()
    mbs.SolveDynamic(settings, solverType=exu.DynamicSolverType.GeneralizedAlpha)
    elapsed = time.perf_counter() - start
    steps = settings.timeIntegration.numberOfSteps
    iterations = mbs.sys["dynamicSolver"].it
    data = mbs.GetSensorStoredData(sensor)
    steady = data[:, 0] > 0.7 * end_time
    orbit = float(np.hypot(data[steady, 1], data[steady, 2]).mean())
    return (steps / elapsed, iterations.newtonStepsCount / steps,
            iterations.newtonJacobiCount / steps, orbit)


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fine", action="store_true",
                        help="N = 16, dz = 0.02 m (11,169 DOF) instead of N = 8, dz = 0.025 m")
    parser.add_argument("--eigenmodes", type=int, default=12)
    arguments = parser.parse_args(argv)
    divisions, axial = (16, 0.02) if arguments.fine else (8, 0.025)

    start = time.perf_counter()
    mesh = revolved_hex_mesh([(0.0, 1.0, 0.0, 0.025)], STEEL, axial_element_size=axial,
                             circumferential_divisions=divisions,
                             axial_planes=[*BEARING_PLANES, 0.5])
    _report("mesh: nodes / elements / DOF", (len(mesh.nodes), len(mesh.elements),
                                             mesh.number_of_dofs))
    _report("mesh time (s)", round(time.perf_counter() - start, 3))
    start = time.perf_counter()
    matrices = assemble_solid(mesh)
    _report("assembly time, incompatible-mode Hex8 (s)", round(time.perf_counter() - start, 3))
    full = sla.eigsh(matrices.stiffness, 14, matrices.mass, sigma=-10.0,
                     return_eigenvectors=False)
    full = np.sort(np.sqrt(np.abs(full))) / (2.0 * math.pi)
    _report("full mesh free-free bending (Hz)", np.round(full[6:12], 3).tolist())

    for label, radius in (("whole planes", None), ("innermost ring", float(mesh.ring_radii[0]))):
        start = time.perf_counter()
        reduced = reduce_shaft(mesh, matrices, BEARING_PLANES, arguments.eigenmodes,
                               interface_radius=radius)
        _report(f"HCB ({label}): modes / time (s)",
                (reduced.number_of_modes, round(time.perf_counter() - start, 3)))
        container = exu.SystemContainer()
        mbs = container.AddSystem()
        add_flexible_body(mbs, reduced)
        mbs.Assemble()
        frequencies, _ = mbs.ComputeODE2Eigenvalues(convert2Frequencies=True)
        frequencies = np.sort(frequencies)
        _report(f"free-free error vs full mesh, pairs 1-3 ({label}) (%)",
                np.round(100.0 * (frequencies[6:12:2] / full[6:12:2] - 1.0), 4).tolist())

    # Marker cost: bearings on 4 rim nodes against all N rim nodes of the interface plane
    # (whole-plane interfaces, so that every rim node belongs to the rigid interface).
    reduced = reduce_shaft(mesh, matrices, BEARING_PLANES, arguments.eigenmodes)
    for node_count in (4, divisions):
        for modified in (True, False):
            rate, newton, jacobians, orbit = _spinning_run(
                reduced, node_count=node_count, modified_newton=modified, step_size=2.5e-4,
                end_time=0.3)
            _report(f"spin 25 Hz, {node_count:2d}-node bearing markers, "
                    f"{'modified' if modified else 'full'} Newton",
                    f"{rate:7.0f} steps/s, {newton:.2f} it/step, {jacobians:.2f} jac/step, "
                    f"orbit {orbit:.9e} m")


if __name__ == "__main__":
    main()
