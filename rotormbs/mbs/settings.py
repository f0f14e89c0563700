"""Solver settings of every multibody transient: one builder of Exudyn's SimulationSettings.

Everything that integrates an Exudyn system in this package (run-ups, kicked transients,
the verification cases) gets its ``exudyn.SimulationSettings`` from
:func:`simulation_settings`, so the names Exudyn renames between minor versions
(``solution.file.*``, ``solution.sensors.writePeriod``, ``linearSolver.solverType`` in 1.13)
are written in one place.

Why the defaults (Exudyn 1.13.6, measured; DESIGN.md field notes): generalised-alpha with
spectral radius 0.9; Newton's relative tolerance 1e-6 and absolute tolerance 1e-4 (the
library default 1e-8 makes stiff beam rotors halve their steps endlessly, and a start
from rest wants the absolute tolerance); the sparse linear solver (about 20 % faster than
the dense one on the Friswell beam rotor, 200 coordinates).
"""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import AnalysisError
from ..model import RotorModel

__all__ = ["IntegratorSettings", "newton_defaults", "simulation_settings"]


@dataclass(frozen=True)
class IntegratorSettings:
    """Generalised-alpha settings of a rotor transient.

    ``None`` for the relative tolerance and for Newton's variant means
    :func:`newton_defaults` of the model.

    Parameters
    ----------
    step
        Fixed time step (s).
    spectral_radius
        Generalised-alpha spectral radius at infinite frequency (1: no numerical damping).
    relative_tolerance, absolute_tolerance
        Newton's tolerances.
    modified_newton
        Keep the Jacobian while Newton converges (True) or update it every iteration.
    sparse_solver
        Sparse (Eigen) or dense linear solver.
    """

    step: float
    spectral_radius: float = 0.9
    relative_tolerance: float | None = None
    absolute_tolerance: float = 1e-4
    modified_newton: bool | None = None
    sparse_solver: bool = True

    def __post_init__(self):
        if not self.step > 0:
            raise AnalysisError(f"step must be positive, got {self.step:g} s")


def newton_defaults(model: RotorModel) -> tuple[float, bool]:
    """Newton's relative tolerance and whether to use modified Newton, for ``model``.

    Rotors without blades: 1e-6 and modified Newton (fastest, measured; 1e-8 costs 15 %
    on the Friswell and Jeffcott run-ups for identical orbits). With blade rows: 1e-8 and
    full Newton. The blades' axial and lag modes (10-30 kHz) under centrifugal load collect
    the error a looser tolerance leaves: on the pump model at 36,000 rpm the orbit of the
    balanced rotor jumped from 1e-9 m to 2e-6 m after about 80 steps with 1e-6 or 1e-7
    and stayed at 5e-11 m over 600 steps with 1e-8; modified Newton, even at 2000 rad/s,
    left a spurious 1.8e-6 m orbit where full Newton gave 5e-10 m.
    """
    if model.blade_rows:
        return 1e-8, False
    return 1e-6, True


def simulation_settings(
    end_time: float,
    step: float,
    *,
    spectral_radius: float = 0.9,
    relative_tolerance: float = 1e-6,
    absolute_tolerance: float = 1e-4,
    modified_newton: bool = True,
    sparse_solver: bool = True,
    sensor_period: float | None = None,
    solution_file: str | None = None,
    solution_period: float | None = None,
    verbose: int = 0,
):
    """Generalised-alpha ``exudyn.SimulationSettings`` for ``end_time`` s in steps of ``step``.

    Parameters
    ----------
    end_time, step
        Simulated time and fixed step (s).
    spectral_radius
        Generalised-alpha spectral radius at infinite frequency.
    relative_tolerance, absolute_tolerance
        Newton's tolerances.
    modified_newton
        Modified Newton (Jacobian kept while it converges) or full Newton.
    sparse_solver
        Exudyn's sparse (Eigen) linear solver; False keeps its dense default.
    sensor_period
        Sampling period (s) of sensors with internal storage; default: every step.
    solution_file
        Path of a binary solution file (positions only: the replay needs no more, and the
        pump's 1.5 s run-up file was 117 MB with velocities and accelerations); None: none.
    solution_period
        Write period of the solution file (s); default: the step.
    verbose
        Exudyn's ``verboseMode``.
    """
    import exudyn as exu

    if not (end_time > 0.0 and step > 0.0):
        raise AnalysisError(f"simulation settings: end time {end_time:g} s and step "
                            f"{step:g} s must be positive")
    settings = exu.SimulationSettings()
    integration = settings.timeIntegration
    integration.endTime = float(end_time)
    integration.numberOfSteps = max(1, int(round(end_time / step)))
    integration.verboseMode = int(verbose)
    integration.newton.useModifiedNewton = bool(modified_newton)
    integration.newton.relativeTolerance = float(relative_tolerance)
    integration.newton.absoluteTolerance = float(absolute_tolerance)
    integration.generalizedAlpha.spectralRadius = float(spectral_radius)
    if sparse_solver:
        settings.linearSolver.solverType = exu.LinearSolverType.EigenSparse
    settings.solution.sensors.writePeriod = float(step if sensor_period is None
                                                  else sensor_period)
    settings.solution.file.write = solution_file is not None
    if solution_file is not None:
        settings.solution.file.binary = True
        settings.solution.file.name = str(solution_file)
        settings.solution.file.writePeriod = float(step if solution_period is None
                                                   else solution_period)
        export = settings.solution.file.export
        export.velocities = export.accelerations = export.algebraicCoordinates = False
    settings.show.computationTime = False
    return settings
