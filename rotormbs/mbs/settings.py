"""Solver settings of every multibody transient: one builder of Exudyn's SimulationSettings.

Everything that integrates an Exudyn system in this package (run-ups, kicked transients,
the verification cases) gets its ``exudyn.SimulationSettings`` from
:func:`simulation_settings`, so the names Exudyn renames between minor versions
(``solution.file.*``, ``solution.sensors.writePeriod``, ``linearSolver.solverType`` in 1.13)
are written in one place.

Why the defaults (Exudyn 1.13.6, measured; DESIGN.md field notes): generalised-alpha with
spectral radius 0.5 for run-ups (0.9 on rotors all of beams on Lie-group nodes, the
bladed rotors' default: :func:`runup_spectral_radius`) and 0.9 for the identification
transients of the validation (:data:`RUNUP_SPECTRAL_RADIUS`,
:data:`IDENTIFICATION_SPECTRAL_RADIUS`, and :func:`largest_rotation_per_step` for the step
limit each one sets); Newton's relative
tolerance 1e-6 and absolute tolerance 1e-4 (the library default 1e-8 makes stiff beam
rotors halve their steps endlessly, and a start from rest wants the absolute tolerance);
the sparse linear solver (about 20 % faster than the dense one on the Friswell beam rotor,
200 coordinates).

The spectral radius and the rotation per step
---------------------------------------------
A spinning flexible rotor integrated with generalised-alpha has a stability limit in the
rotation per step Omega h that the spectral radius rho_inf sets: the modes that the step
does not resolve (axial, torsional and joint modes of 10-40 kHz, the FFRF bodies'
elastic modes) are left almost undamped at rho_inf = 0.9, and above some Omega h the spin
feeds them. Measured on the pump (``models/mstmp.toml`` without blade rows, every
combination of shaft and turbo formulation, 0.02 s at constant speed from t = 0, orbit
against the linear steady orbit of about 1e-6 m at the turbo flange):

======== ===================================== =========================================
rho_inf  stable at Omega h (rad)               diverged (orbit of mm to m) at Omega h
======== ===================================== =========================================
0.9      0.10 (FFRF turbo, 12,000 rpm, 80 us),  0.15 (FFRF turbo, 18,000 rpm, 80 us),
         0.11 (FFRF turbo, 18,000 rpm, 60 us)   0.19 (beam shaft and turbo, 36,000 rpm,
                                                50 us), 0.23 (every FFRF combination)
0.5      0.30 (36,000 rpm, 80 us: beam shaft     0.45 (FFRF shaft: 0.4 mm),
         and turbo, FFRF shaft, FFRF turbo;      0.60 (beam shaft and turbo; FFRF turbo)
         both FFRF measured at 0.15 and 0.23)
======== ===================================== =========================================

So the run-ups use rho_inf = 0.5, whose limit (0.30) is twice the default step's rotation
(1/40 revolution, 0.157 rad): with rho_inf = 0.9 the default step was at the limit, and
an FFRF turbo diverged at 18,000 rpm in 80 us steps (it had been taken for a flaw of the
FFRF turbo). The cost in accuracy is small where the step resolves the motion: the
Friswell run-up's peak orbit (0 to 4000 rpm in 3 s, 375 us steps) was 2.8817e-5 m with
0.9 and 2.8791e-5 m with 0.5, against 2.8838e-5 m with 0.9, half the step and Newton's
tolerance 1e-10 (-0.07 % and -0.16 %); the pump's orbit at 18,000 rpm after 0.1 s in
80 us steps moved from 0.12 % to 0.47 % off the linear steady orbit (beam shaft and
turbo). The validation's kicked transients identify modal damping ratios, which
numerical damping would bias, so they keep 0.9, with steps of at most 1/40 of the period
of the highest identified mode and of a revolution. Where the spin sets that step
(1/40 revolution, 0.157 rad) it is beyond the pump's limit for 0.9: the committed reports
(beam bodies) settle and regenerate, but a validation with an FFRF turbo at such speeds
is not safe until that rule takes the limit too (it would change the committed reports).

The spin of a free rotor and the Euler parameters
-------------------------------------------------
A rotor whose drive lets go (a drop) keeps its spin only as far as the integrator lets
it. The beam nodes (by default, ``MultibodyOptions.beam_nodes``; and an FFRF body's
reference node) are ``NodeRigidBodyEP``: under a
spin Omega about z their Euler parameters move as cos(Omega t / 2) and
sin(Omega t / 2), an oscillation of the coordinates that generalised-alpha damps
like any other (its amplitude is held by the parameters' unit-norm constraint, so the
loss shows as a slower spin). That is all of it: a single rigid body on an EP node
spinning freely at 3770 rad/s for 10 ms loses 2.5409 rad/s at rho_inf = 0.5 and 1/40
revolution per step, the 8.3 kg drop test rotor (beam shaft, disk, sleeves, races; no
contact, magnetic bearings and drive off) 2.5407 rad/s, and the same rigid body on an
Rxyz node, whose spin angle grows linearly, nothing (0.0). The rotor's torsion modes,
the drive's release and the sleeves' joints take nothing measurable. (The pump,
``models/mstmp.toml``, on Euler-parameter beam nodes, loses more: its kinetic energy at
36,000 rpm without contact fell as a spin loss of 10.0 rad/s in 5 ms at 0.5 and 1/40
revolution, 8 times the EP rate, 0.0148 rad/s at 0.9 and 1/80 revolution, 3.8 times it,
and its kinetic and strain energy 0.0035 rad/s in 10 ms at 0.9 and 1/160, all in the
first 5 ms; its blade nodes circle the axis, so their Cartesian coordinates oscillate at
Omega itself, a likely share not measured apart. On the Lie-group nodes it has by
default now, 0.0018 rad/s in 10 ms at 0.9 and 1/160.) Relative spin lost
per second by the rigid EP body at 3770 rad/s (Exudyn 1.13.6):

======== ======== ======== ======== ======== ========
rho_inf  0.157    0.118    0.0785   0.0589   0.0393   (Omega h, rad)
======== ======== ======== ======== ======== ========
0.5      6.7e-2   3.3e-2   1.3e-2   6.6e-3   2.7e-3
0.8      5.1e-3   2.6e-3   1.1e-3   6.0e-4   2.6e-4
0.9      3.4e-2   5.2e-4   2.1e-4   1.2e-4   5.7e-5
0.95     diverges diverges 7.4e-3   2.6e-5   1.5e-5
======== ======== ======== ======== ======== ========

The loss falls with the rotation per step roughly as (Omega h)^2.3 and with 1 - rho_inf,
until the rotation per step nears the limit of the table above (0.9 breaks between 0.118
and 0.157 even on one rigid body, 0.95 below 0.118). A drop therefore integrates with
:data:`DROP_SPECTRAL_RADIUS` (0.9) and at most :data:`DROP_STEPS_PER_REVOLUTION` (160)
steps per revolution, Omega h = 0.039 rad, a third of 0.9's limit of 0.11: the test
rotor dropped horizontally from 36,000 rpm (0.02 s, friction 0.1, peak force 771 N)
spun down by 0.48575 rad/s against 0.48546 rad/s from its friction torque integral
(0.06 % numerical), where rho_inf = 0.5 at 1/40 revolution gave 4.28 rad/s (8 times the
friction's), 0.9 at 1/80 revolution 0.4983 (2.6 %) and 1/120 revolution 0.4910 (1.1 %).
The price: 0.9 damps the torsion modes a step does not resolve much less (the models
have no torsional damping), so after impacts the spin of a single node rings from step
to step (+-0.17 rad/s in a drop of the test rotor at 300 rad/s and 131 us steps, 0.0012
rad/s peak to peak with 0.5), while the rotor's angular momentum stays smooth.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import AnalysisError
from ..model import RotorModel

__all__ = ["DROP_SPECTRAL_RADIUS", "DROP_STEPS_PER_REVOLUTION", "IDENTIFICATION_SPECTRAL_RADIUS",
           "LIE_GROUP_RUNUP_SPECTRAL_RADIUS", "RUNUP_SPECTRAL_RADIUS", "IntegratorSettings",
           "check_rotation_per_step", "largest_rotation_per_step", "newton_defaults",
           "quiet_allocation_check", "runup_spectral_radius",
           "simulation_settings"]

#: Generalised-alpha spectral radius of run-ups (module docstring: the step limit it sets).
RUNUP_SPECTRAL_RADIUS = 0.5
#: Run-ups of rotors all of beams on Lie-group nodes (:func:`runup_spectral_radius`).
LIE_GROUP_RUNUP_SPECTRAL_RADIUS = 0.9
#: Spectral radius of the validation's identification transients (least numerical damping).
IDENTIFICATION_SPECTRAL_RADIUS = 0.9
#: Spectral radius of drops, whose free spin the Euler parameters must keep (module
#: docstring: "The spin of a free rotor and the Euler parameters").
DROP_SPECTRAL_RADIUS = 0.9
#: Fewest steps per revolution of a drop (Omega h = 0.039 rad with DROP_SPECTRAL_RADIUS).
DROP_STEPS_PER_REVOLUTION = 160


def largest_rotation_per_step(spectral_radius: float, lie_group_beams: bool = False) -> float:
    """Largest rotation per step Omega h (rad) measured stable with ``spectral_radius``
    on every formulation of the pump (module docstring): 0.30 for rho_inf <= 0.5, else
    0.11 (measured at 0.9; between 0.5 and 0.9 the smaller value is kept, as 0.7 already
    let an FFRF turbo grow at 0.23). Rotors all of beams on Lie-group nodes
    (``lie_group_beams``, :attr:`~rotormbs.mbs.options.MultibodyOptions.lie_group_beams`)
    with rho_inf > 0.5: 0.45 (``docs/notes/rotation_parametrisation.md``: with 0.9 the
    Friswell run-up completed at 0.157-0.598 rad per step, its peak 0.32 % off at 0.449,
    and the pump with its blade rows at every step up to 0.898 rad over 20 ms at 36,000 rpm,
    where Euler-parameter nodes diverged between 0.157 and 0.314 rad on the Friswell rotor)."""
    if spectral_radius <= 0.5:
        return 0.30
    return 0.45 if lie_group_beams else 0.11


def runup_spectral_radius(options) -> float:
    """Generalised-alpha spectral radius of a run-up with multibody ``options`` (resolved
    for the model, :meth:`~rotormbs.mbs.options.MultibodyOptions.for_model`):
    :data:`LIE_GROUP_RUNUP_SPECTRAL_RADIUS` (0.9) on rotors all of beams on Lie-group nodes,
    else :data:`RUNUP_SPECTRAL_RADIUS` (0.5), whose step limit Euler-parameter nodes and
    FFRF frames need (module docstring). Measured on the pump from 30,000 to 36,000 rpm at
    the README run-up's step (40 us) against a 1/160-revolution reference
    (``docs/notes/rotation_parametrisation.md``, "Newton on the pump"): Lie-group nodes
    with 0.9 peak orbit -1.6e-3 and blade tip -1.6e-2 off it, with 0.5 -5.3e-3 and -5.6e-2."""
    return LIE_GROUP_RUNUP_SPECTRAL_RADIUS if options.lie_group_beams else RUNUP_SPECTRAL_RADIUS


def check_rotation_per_step(top_speed: float, step: float, spectral_radius: float,
                            lie_group_beams: bool = False) -> None:
    """Refuse a step whose rotation at ``top_speed`` (rad/s) exceeds
    :func:`largest_rotation_per_step`, naming the step that would do."""
    limit = largest_rotation_per_step(spectral_radius, lie_group_beams)
    if top_speed * step > limit * (1.0 + 1e-9):
        raise AnalysisError(
            f"step {step:g} s turns the rotor by {top_speed * step:.3g} rad per step at "
            f"{top_speed * 30.0 / 3.141592653589793:.6g} rpm; generalised-alpha with spectral "
            f"radius {spectral_radius:g} is stable up to {limit:g} rad per step: use a step of "
            f"at most {limit / top_speed:.3g} s")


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
        Generalised-alpha spectral radius at infinite frequency (1: no numerical damping);
        None (the default): :func:`runup_spectral_radius` of the run's options.
    relative_tolerance, absolute_tolerance
        Newton's tolerances.
    modified_newton
        Keep the Jacobian while Newton converges (True) or update it every iteration.
    jacobian_every_step
        With modified Newton, a new Jacobian at the start of every step
        (:func:`simulation_settings`); None: :func:`newton_defaults` of the model.
    newton_contractivity, max_modified_newton_iterations, adapt_initial_residual, adaptive_step
        Modified Newton's convergence controls and the step reduction after a failed step
        (:func:`simulation_settings`); None and True keep Exudyn's defaults (0.5, 8, on, on).
    numerical_jacobian
        The whole ODE2 Jacobian by Exudyn's finite differences instead of the items'
        analytic Jacobians (:func:`simulation_settings`); off by default, a diagnostic.
    sparse_solver
        Sparse (Eigen) or dense linear solver.
    jacobian_shortcuts
        The sparse pattern analysed once and the connectors' Jacobians without the
        derivative of their marker Jacobians (:func:`simulation_settings`); the run-ups'
        default, which changes no result (below), while the validation's transients keep
        Exudyn's defaults.
    timers
        Switch on Exudyn's solver timers (:func:`simulation_settings`); the run-up then
        reports where its time went (``RunupResult.time_split``). Off by default.
    turned_blade_start
        Start each step's Newton iteration with the blade rows turned rigidly with the
        rotor (:mod:`rotormbs.mbs.predictor`; blade rows on Lie-group nodes only): the same
        solution in fewer iterations. On by default; off starts them where Exudyn's
        generalised-alpha does.

    Measured (Exudyn 1.13.6, CPU time, one process, run-ups' spectral radius 0.5): the
    pump from 30,000 to 36,000 rpm in 0.02 s (500 steps of 40 us, full Newton at 1e-8)
    took 27.0 s with the shortcuts and 28.9 s without, with the same peak orbit
    (9.39109e-6 m) and blade-tip deflection (1.84596e-6 m), and a reference at Newton's
    tolerance 1e-10 the same to 1e-5; the Friswell run-up (0 to 4000 rpm in 3 s, 8000
    steps, modified Newton at 1e-6) 8.2 s against 8.6-8.9 s, peak orbit equal to 1e-6.
    Modified Newton on the pump (``modifiedNewtonJacUpdatePerStep`` or plain): on
    Euler-parameter nodes its blade-tip peak came out 0.8-1.1 % off full Newton's at the
    same step whatever the tolerance, so it does not converge to the same solution there
    (inside the step's own error against a converged reference, but a different answer);
    on Lie-group nodes every variant gives full Newton's peaks to 1e-4, and modified Newton
    with a Jacobian every step at 1e-7, from the blades' turned start, is the bladed rotors'
    default there (:func:`newton_defaults`, ``docs/notes/rotation_parametrisation.md``,
    "Newton on the pump with the blades' turned start").
    """

    step: float
    spectral_radius: float | None = None
    relative_tolerance: float | None = None
    absolute_tolerance: float = 1e-4
    modified_newton: bool | None = None
    jacobian_every_step: bool | None = None
    newton_contractivity: float | None = None
    max_modified_newton_iterations: int | None = None
    adapt_initial_residual: bool = True
    adaptive_step: bool = True
    numerical_jacobian: bool = False
    sparse_solver: bool = True
    jacobian_shortcuts: bool = True
    timers: bool = False
    turned_blade_start: bool = True

    def __post_init__(self):
        if not self.step > 0:
            raise AnalysisError(f"step must be positive, got {self.step:g} s")

    def newton_for(self, model: RotorModel, beam_nodes: str) -> tuple[float, bool, bool]:
        """Newton's relative tolerance, modified Newton and a Jacobian every step for a run
        of ``model`` on ``beam_nodes``: each one given, else :func:`newton_defaults`'."""
        tolerance, modified, every_step = newton_defaults(model, beam_nodes)
        return (tolerance if self.relative_tolerance is None else self.relative_tolerance,
                modified if self.modified_newton is None else self.modified_newton,
                every_step if self.jacobian_every_step is None else self.jacobian_every_step)

    def spectral_radius_for(self, options) -> float:
        """The spectral radius of a run with multibody ``options`` (resolved for the
        model): the one given, else :func:`runup_spectral_radius`."""
        if self.spectral_radius is not None:
            return self.spectral_radius
        return runup_spectral_radius(options)


def quiet_allocation_check() -> None:
    """Turn off the note Exudyn's ``SolveDynamic`` prints on standard output when the
    solver allocated memory in every step ("detected large amount of memory
    allocations ... may be due to user functions"). The Python force and Jacobian user
    functions of the saturating AMB, the touchdown contact and the journal film return
    new arrays at each call by design (their cost is measured and stated where they are
    built), so the note says nothing new and would mix into the commands' output."""
    import exudyn.solver

    exudyn.solver.solverCheckMemoryAllocationsThreshold = float("inf")


def newton_defaults(model: RotorModel,
                    beam_nodes: str = "euler") -> tuple[float, bool, bool]:
    """Newton's relative tolerance, whether to use modified Newton and whether modified
    Newton takes a new Jacobian at the start of every step, for ``model`` on
    ``beam_nodes`` (:class:`~rotormbs.mbs.options.MultibodyOptions`).

    Rotors without blades: modified Newton, on Euler-parameter nodes at 1e-6 (fastest,
    measured; 1e-8 costs 15 % on the Friswell and Jeffcott run-ups for identical orbits),
    on Lie-group nodes at 1e-5 with a Jacobian at the start of every step: Newton there
    converges linearly, by about Omega h / 2 per iteration (Exudyn's sparse path leaves out
    the rotations' tangent operator), and a Jacobian kept over steps is turned by the spin
    since; one per step carries the Friswell run-up in 2.31 iterations (2.90 at 1e-6, 5.83
    with a Jacobian kept), with a peak orbit within 2.7e-7 of full Newton's at 1e-10 at the
    same step (Jeffcott 5.1e-8, AMB rotor 6.8e-9; the step's own error is 1e-3 to 4e-3:
    ``docs/notes/runup_time_split.md``, "Lie-group nodes for the beam rotors"); the drops of
    the touchdown tests at 1e-5 and 1e-6 give the same summary (peaks, penetration,
    energies, spin-down) to 1e-4 in 13-17 % fewer iterations. With blade rows on
    Lie-group nodes: modified Newton with a Jacobian at the start of every step, at 1e-7:
    the blades start each step at the rotor's rigid turn (:mod:`rotormbs.mbs.predictor`),
    where the residual is about a tenth of the solver's own start's, so 1e-7 stops Newton
    at the absolute residual 1e-8 stopped it at before; one Jacobian then carries the step
    in about 3 iterations (one kept over steps, turned by the spin since, takes twice as
    many; ``docs/notes/runup_time_split.md``). Every Newton variant there gives full
    Newton's peaks (pump from 30,000 to 36,000 rpm at 40 us: orbit to 1e-6, blade tip to
    1e-4, far inside the step's own error of 1.6e-3 and 1.6e-2 against a 1/160-revolution
    reference; ``docs/notes/rotation_parametrisation.md``, "Newton on the pump"), and the
    balanced pump stays centred (3e-13 m over 600 steps at 36,000 rpm; on the bladed test
    rotor at 2000 rad/s and 0.2 rad per step 3e-11 m, 1.6e-12 at 1e-8, flat over 1000
    steps, where plain modified Newton at 1e-8 from the solver's start grew from 2e-13 to
    1e-11 m in 10.0 iterations per step against 3.1). With blade rows
    on Euler-parameter nodes: 1e-8 and full Newton (there modified Newton lands
    elsewhere: orbit peak +1.2 % and tip -1.1 % off full Newton's at the same step). The
    blades' axial and lag modes (10-30 kHz) under centrifugal load collect the error a
    looser tolerance leaves (Euler-parameter nodes): on the pump model at 36,000 rpm the
    orbit of the balanced rotor jumped from 1e-9 m to 2e-6 m after about 80 steps with 1e-6 or 1e-7
    and stayed at 5e-11 m over 600 steps with 1e-8; modified Newton, even at 2000 rad/s,
    left a spurious 1.8e-6 m orbit where full Newton gave 5e-10 m.
    Journal bearings: 1e-9 and full Newton. Looser, Newton stops at a wrong state now and
    then, and the orbit jumps in one step: a kicked transient of the journal rotor at
    6000 rpm went from a 0.4 um to a 10 um disk orbit with modified Newton at 1e-6; at
    4345 rpm, where the whirl decays, the orbit jumped from 0.5 to 3 um with full Newton
    at 1e-6 and from 0.6 to 4 um with modified Newton at 1e-8, while full Newton at 1e-9
    (6 iterations per step) and modified Newton at 1e-9 decayed smoothly over 0.6 s and
    cost the same.
    """
    if model.blade_rows:
        if beam_nodes == "lie_group":
            return 1e-7, True, True
        return 1e-8, False, False
    if model.has_journal_bearings:
        return 1e-9, False, False
    if beam_nodes == "lie_group":
        return 1e-5, True, True
    return 1e-6, True, False


def simulation_settings(
    end_time: float,
    step: float,
    *,
    spectral_radius: float = RUNUP_SPECTRAL_RADIUS,
    relative_tolerance: float = 1e-6,
    absolute_tolerance: float = 1e-4,
    modified_newton: bool = True,
    jacobian_every_step: bool = False,
    numerical_jacobian: bool = False,
    newton_contractivity: float | None = None,
    max_modified_newton_iterations: int | None = None,
    adapt_initial_residual: bool = True,
    adaptive_step: bool = True,
    sparse_solver: bool = True,
    sensor_period: float | None = None,
    jacobian_shortcuts: bool = False,
    solution_file: str | None = None,
    solution_period: float | None = None,
    verbose: int = 0,
    timers: bool = False,
    initial_accelerations: bool = True,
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
    jacobian_every_step
        ``newton.modifiedNewtonJacUpdatePerStep``: modified Newton computes a new Jacobian
        at the start of every step, not only when it stops converging (no effect on full
        Newton).
    numerical_jacobian
        ``newton.numericalDifferentiation.forODE2``: the ODE2 part of the Jacobian by
        finite differences of the whole residual (slower per Jacobian; on the Friswell
        rotor full Newton then converges in 2.0 iterations per step at 10 rad/s and 3.0 at
        418 rad/s, against 3.0 and 5.0 with the analytic Jacobians:
        ``benchmarks/bench_jacobian_consistency.py``).
    newton_contractivity
        ``newton.modifiedNewtonContractivity``: modified Newton computes a new Jacobian
        when an iteration (from the third on) reduces the residual by less than this factor;
        None keeps Exudyn's 0.5.
    max_modified_newton_iterations
        ``newton.maxModifiedNewtonIterations``: iterations on one Jacobian after which modified
        Newton updates it; None keeps Exudyn's 8.
    adapt_initial_residual
        ``newton.adaptInitialResidual``: the relative tolerance refers to the first
        iteration's residual where that exceeds the start-of-step residual (Exudyn's
        default, True) or always to the start-of-step residual (False).
    adaptive_step
        ``timeIntegration.adaptiveStep``: halve a step whose Newton fails (Exudyn's
        default, True) or stop the run there (False).
    sparse_solver
        Exudyn's sparse (Eigen) linear solver; False keeps its dense default.
    sensor_period
        Sampling period (s) of sensors with internal storage; default: every step.
    jacobian_shortcuts
        ``linearSolver.reuseAnalyzedPattern`` (the sparse matrix's pattern analysed once)
        and no ``jacobianConnectorDerivative`` (the connectors' Jacobians without the
        derivative of their marker Jacobians times the force); Newton converges to the
        same solution (:class:`IntegratorSettings`).
    solution_file
        Path of a binary solution file (positions only: the replay needs no more, and the
        pump's 1.5 s run-up file was 117 MB with velocities and accelerations); None: none.
    solution_period
        Write period of the solution file (s); default: the step.
    verbose
        Exudyn's ``verboseMode``.
    timers
        Fill the solver's CPU timers (``mbs.sys['dynamicSolver'].timer``: factorisation,
        Jacobian, residual parts, Python, ...). Exudyn has one switch for them,
        ``show.computationTime``, which also prints the timer table at the end of the run,
        but only with ``verbose`` >= 1: at the default 0 the timers run and nothing is
        printed (Exudyn 1.13.6, checked).
    initial_accelerations
        Exudyn computes the accelerations at t = 0 from the equations of motion (True,
        ``computeInitialAccelerations``), or takes those the system's initial state holds
        (False): a start at speed on Lie-group nodes sets them
        (:func:`rotormbs.mbs.start.start_accelerations`).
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
    integration.newton.modifiedNewtonJacUpdatePerStep = bool(jacobian_every_step)
    integration.newton.numericalDifferentiation.forODE2 = bool(numerical_jacobian)
    if newton_contractivity is not None:
        integration.newton.modifiedNewtonContractivity = float(newton_contractivity)
    if max_modified_newton_iterations is not None:
        integration.newton.maxModifiedNewtonIterations = int(max_modified_newton_iterations)
    integration.newton.adaptInitialResidual = bool(adapt_initial_residual)
    integration.adaptiveStep = bool(adaptive_step)
    integration.newton.relativeTolerance = float(relative_tolerance)
    integration.newton.absoluteTolerance = float(absolute_tolerance)
    integration.generalizedAlpha.spectralRadius = float(spectral_radius)
    integration.generalizedAlpha.computeInitialAccelerations = bool(initial_accelerations)
    integration.generalizedAlpha.resetAccelerations = bool(initial_accelerations)
    # Lie-group nodes (MultibodyOptions.beam_nodes = "lie_group"): Bruls and Cardona's
    # kinematic relations, without the tangent operator, which the sparse solver cannot
    # take. Exudyn 1.13's default, the sigma-modified relations, let a spinning beam shaft
    # diverge with rho_inf = 0.9 at any step (docs/notes/rotation_parametrisation.md).
    # Nodes of other types ignore both flags (results identical to the last digit).
    integration.generalizedAlpha.lieGroupSimplifiedKinematicRelations = True
    integration.generalizedAlpha.lieGroupAddTangentOperator = False
    if sparse_solver:
        settings.linearSolver.solverType = exu.LinearSolverType.EigenSparse
    if jacobian_shortcuts:
        settings.linearSolver.reuseAnalyzedPattern = True
        integration.newton.numericalDifferentiation.jacobianConnectorDerivative = False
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
    settings.show.computationTime = bool(timers)
    return settings
