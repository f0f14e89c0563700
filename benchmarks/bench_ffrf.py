"""FFRF body benchmark: mesh, reduction, free-free accuracy and steps per second.

    python benchmarks/bench_ffrf.py [--fine] [--eigenmodes 12]

The case: steel shaft L = 1 m, D = 0.05 m; free-free bending of the reduced body against
scipy's eigensolution of the full mesh (interfaces at z = 0.1 and 0.9 m as whole planes or
as the innermost ring); then, through the one multibody builder (``shaft = "ffrf"``), the
shaft on bearings of 1e6 N/m (300 N s/m) at those planes with a 2 g unbalance on the rim at
midspan, spinning at 25 Hz: steps per second, Newton iterations and Jacobians per step
with modified and full Newton, and the steady orbit at the second bearing. Prints one line
per measurement (the numbers quoted in docs/notes/ffrf.md); nothing is asserted (the
accuracy checks live in tests/test_ffrf.py and tests/test_mbs_ffrf.py).
"""

from __future__ import annotations

import argparse
import math
import time

import exudyn as exu
import numpy as np
import scipy.sparse.linalg as sla

from rotormbs.mbs.bodies.reduction import add_flexible_body, reduce_shaft
from rotormbs.mbs.options import MultibodyOptions
from rotormbs.mbs.runup import IntegratorSettings, simulate_runup
from rotormbs.model import Bearing, Material, RotorModel, ShaftSection, Unbalance
from rotormbs.profiles import SpeedProfile
from rotormbs.solid import SolidMaterial, assemble_solid, revolved_hex_mesh

STEEL = SolidMaterial(youngs_modulus=2.1e11, poissons_ratio=0.3, density=7850.0)
BEARING_PLANES = (0.1, 0.9)
SPIN_SPEED = 2.0 * math.pi * 25.0


def _report(label: str, value) -> None:
    print(f"{label:58s} {value}")


def _spinning_shaft() -> RotorModel:
    steel = Material.from_any_two("steel", rho=7850.0, E=2.1e11, nu=0.3)
    return RotorModel(
        name="benchmark shaft", materials=(steel,),
        shaft=(ShaftSection(length=1.0, outer_diameter=0.05, material=steel, elements=20),),
        bearings=tuple(Bearing(position=z, kxx=1e6, kyy=1e6, cxx=300.0, cyy=300.0)
                       for z in BEARING_PLANES),
        unbalances=(Unbalance(position=0.5, mass_eccentricity=2e-3 * 0.025),))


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
        mbs = exu.SystemContainer().AddSystem()
        add_flexible_body(mbs, reduced)
        mbs.Assemble()
        frequencies, _ = mbs.ComputeODE2Eigenvalues(convert2Frequencies=True)
        frequencies = np.sort(frequencies)
        _report(f"free-free error vs full mesh, pairs 1-3 ({label}) (%)",
                np.round(100.0 * (frequencies[6:12:2] / full[6:12:2] - 1.0), 4).tolist())

    model = _spinning_shaft()
    options = MultibodyOptions(shaft="ffrf", ffrf_circumferential_divisions=divisions,
                               ffrf_axial_element_size=axial,
                               ffrf_eigenmodes=arguments.eigenmodes,
                               ffrf_stiffness_damping=2e-5)
    profile = SpeedProfile(kind="ramp", final_speed=SPIN_SPEED, start_speed=SPIN_SPEED,
                           ramp_time=1e-9)
    for modified in (True, False):
        result = simulate_runup(model, profile, 0.3,
                                IntegratorSettings(step=2.5e-4, spectral_radius=0.8,
                                                   modified_newton=modified),
                                stations=BEARING_PLANES, options=options, progress=False)
        k = int(np.argmin(np.abs(result.stations - BEARING_PLANES[1])))
        orbit = float(result.orbit_radius[result.time > 0.21, k].mean())
        _report(f"spin 25 Hz through the builder, {'modified' if modified else 'full'} Newton",
                f"{result.steps / result.wall_time:7.0f} steps/s, "
                f"{result.newton_iterations_per_step:.2f} it/step, "
                f"{result.jacobians_per_step:.2f} jac/step, orbit {orbit:.9e} m")


if __name__ == "__main__":
    main()
