r"""Plain journal bearings in the multibody rotor: the nonlinear short-bearing film force on
the journal's displacement, velocity and spin, as one generic ODE2 force with its exact
Jacobian.

The journal's centre :math:`(x, y)`, its velocity and its spin
:math:`\omega = \dot\psi_z` are the coordinates of a *sleeve* node
(:mod:`rotormbs.mbs.sleeve`, the touchdown bearing's), so the law works on a beam body
and on an FFRF body alike. The bearing's centre is the undeflected shaft axis. The film
force is :func:`rotormbs.linear.journal.short_bearing_force` (Ocvirk, pi-film), the same
function the linear model's static equilibrium and coefficients come from; its exact
Jacobian in position and velocity is that function's, and the column of the spin
follows from homogeneity: the pressure is linear in :math:`(A, B) = (\omega x - 2\dot y,
-(\omega y + 2\dot x))` and the cavitated half depends only on their direction, so
:math:`F(\lambda\omega, \lambda\dot{\mathbf x}) = \lambda F(\omega, \dot{\mathbf x})` for
:math:`\lambda > 0` and, by Euler's theorem,

.. math::

    \frac{\partial F}{\partial\omega} = \frac{F - (\partial F/\partial\dot{\mathbf x})\,
    \dot{\mathbf x}}{\omega}\qquad(\omega \ne 0),

exact to round-off (checked against a central difference in
``tests/test_journal_multibody.py``). The film's torque on the journal (Petroff's viscous
drag) is not part of the short-bearing law, so the spin coordinate gets no force; the
speed is the drive's.

Bounds. Newton's trial states may leave the clearance (:math:`\varepsilon \ge 1`), where the
law has no value, or carry velocities of 1e200 m/s. The law is therefore evaluated on
bounded inputs: the journal centre scaled back radially to
:data:`ECCENTRICITY_BOUND` of the clearance (its Jacobian there taken as the bounded
point's), each velocity component within
:data:`~rotormbs.mbs.touchdown.SPEED_BOUND` and the surface speed :math:`\omega R` within
it too. Inside the bounds the law is the formula, unchanged. A *converged* state with a
journal at or beyond the bound has the journal on its bearing, which the film alone
cannot describe: :func:`bound_check` finds it before every step of a run and after the
last, and :func:`~rotormbs.mbs.runup.simulate_runup` then ends the run there, marked
incomplete with one line naming the bearing, the time, the journal's speed and its
eccentricity ratio (Newton's trial states within a step may still leave the bound).

Load. Under gravity the rotor's weight loads the film by itself. A journal bearing whose
model item gives ``load = [Wx, Wy]`` gets that load as a constant force on its journal;
if the model has gravity too, less the weight share the rotor already puts on that
journal (:func:`applied_loads`), so that the film carries the given load as in the
linear model.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from ..linear.journal import short_bearing_force
from ..units import rad_s_to_rpm
from .connectors import BearingSensors
from .sleeve import SLEEVE_MASSES, add_sleeve
from .touchdown import SPEED_BOUND

__all__ = ["ECCENTRICITY_BOUND", "JournalHandles", "add_journal_bearing", "applied_loads",
           "transfer_modal",
           "bound_check", "film_force", "film_jacobian", "start_at_equilibrium"]

#: Largest eccentricity ratio at which the film law is evaluated (module docstring, "Bounds").
ECCENTRICITY_BOUND = 0.995


def _bounded(film, q, q_t):
    """(x, y, vx, vy, omega) within the bounds of the module docstring."""
    with np.errstate(invalid="ignore", over="ignore"):
        x, y = float(q[0]), float(q[1])
        reach = ECCENTRICITY_BOUND * film.radial_clearance
        r = math.hypot(x, y) if math.isfinite(x) and math.isfinite(y) else math.inf
        if r > reach:
            if math.isfinite(r):
                x, y = x * reach / r, y * reach / r
            else:
                x, y = reach, 0.0
        vx, vy = (float(np.clip(np.nan_to_num(v), -SPEED_BOUND, SPEED_BOUND))
                  for v in (q_t[0], q_t[1]))
        spin = SPEED_BOUND / film.radius
        omega = float(np.clip(np.nan_to_num(q_t[5]), -spin, spin))
    return x, y, vx, vy, omega


@dataclass(frozen=True)
class JournalHandles:
    """The items of one journal bearing: its force sensors, the model item, the sleeve
    node, the generic ODE2 object, and the law's state (``static_speed``: during
    :func:`start_at_equilibrium`, the speed the film is evaluated at)."""

    sensors: BearingSensors
    item: object
    sleeve: int
    law: int
    state: dict


def _static_rates(speed: float) -> np.ndarray:
    rates = np.zeros(6)
    rates[5] = speed
    return rates


def film_force(film, q, q_t) -> np.ndarray:
    """Generalised force (6,) of the film on the sleeve's coordinates ``q``, ``q_t``
    (x, y, z, psi_x, psi_y, psi_z and their rates; SI): the film force in x, y."""
    x, y, vx, vy, omega = _bounded(film, q, q_t)
    force, _, _ = short_bearing_force(film, x, y, vx, vy, omega)
    out = np.zeros(6)
    out[0:2] = force
    return out


def film_derivatives(film, q, q_t) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """dF/d(x, y) (2, 2), dF/d(vx, vy) (2, 2) and dF/d omega (2,) of the film force at the
    bounded state (module docstring)."""
    x, y, vx, vy, omega = _bounded(film, q, q_t)
    if x == 0.0 and y == 0.0 and vx == 0.0 and vy == 0.0:
        # F = 0 there but its Jacobian is not: the law is linear about the centre, so take
        # it at a displacement far below round-off of any motion
        x = 1e-12 * film.radial_clearance
    force, d_position, d_velocity = short_bearing_force(film, x, y, vx, vy, omega)
    if omega == 0.0:
        d_speed = np.zeros(2)
    else:
        d_speed = (force - d_velocity @ np.array([vx, vy])) / omega
    return d_position, d_velocity, d_speed


def film_jacobian(film, q, q_t, f_q: float, f_v: float) -> np.ndarray:
    """Jacobian of the left-hand side, -(f_q dF/dq + f_v dF/dq_t), 6 x 6."""
    d_position, d_velocity, d_speed = film_derivatives(film, q, q_t)
    jac = np.zeros((6, 6))
    jac[0:2, 0:2] = -(f_q * d_position + f_v * d_velocity)
    jac[0:2, 5] = -f_v * d_speed
    return jac


def applied_loads(model) -> list[tuple[float, float] | None]:
    """Per bearing of ``model``: the constant force (N, x and y) on the journal of a journal
    bearing with a given ``load`` (that load, less the rotor's weight share on it when the
    model has gravity), ``None`` for the others and for journals loaded by gravity alone."""
    given = [b.journal is not None and b.journal.load is not None for b in model.bearings]
    out: list = [tuple(b.journal.load) if g else None for b, g in zip(model.bearings, given,
                                                                      strict=True)]
    if not any(given) or not any(model.gravity):
        return out
    from ..linear.assembly import assemble
    from ..linear.statics import journal_loads

    bearings = tuple(replace(b, journal=replace(b.journal, load=None)) if g else b
                     for b, g in zip(model.bearings, given, strict=True))
    shares = journal_loads(assemble(replace(model, bearings=bearings)))
    for k, g in enumerate(given):
        if g:
            out[k] = (out[k][0] - shares[k][0], out[k][1] - shares[k][1])
    return out


def add_journal_bearing(mbs, ground: int, body, bearing, label: str,
                        axial: tuple[float, float] = (0.0, 0.0), initial_speed: float = 0.0,
                        load: tuple[float, float] | None = None) -> BearingSensors:
    """Connect ``body`` to ``ground`` through the journal bearing ``bearing`` (a model item
    of ``type = "journal"``).

    Parameters
    ----------
    mbs, ground
        The system and its ground object.
    body
        The body carrying the journal (:class:`~rotormbs.mbs.bodies.RotorBody`).
    bearing
        The model's bearing.
    label
        Its name in outputs.
    axial
        Axial stiffness (N/m) and damping (N s/m) this bearing also carries (a spring to
        ground; the film holds nothing axially).
    initial_speed
        Spin of the rotor at t = 0 (rad/s).
    load
        Constant force (N, x and y) on the journal (:func:`applied_loads`), or ``None``.

    Returns
    -------
    JournalHandles
        Its items; ``sensors`` holds the film's force sensor (force on the ground, k x
        convention).
    """
    import exudyn as exu
    import exudyn.utilities as ut

    film = bearing.journal
    z = float(bearing.position)
    sleeve = add_sleeve(mbs, body, z, initial_speed)

    state = {"static_speed": None}

    def force(mbs_, t, number, q, q_t):
        if state["static_speed"] is not None:
            return film_force(film, q, _static_rates(state["static_speed"]))
        return film_force(film, q, q_t)

    def jacobian(mbs_, t, number, q, q_t, f_q, f_v):
        if state["static_speed"] is not None:
            return film_jacobian(film, q, _static_rates(state["static_speed"]), f_q, 0.0)
        return film_jacobian(film, q, q_t, f_q, f_v)

    law = mbs.AddObject(ut.ObjectGenericODE2(
        nodeNumbers=[sleeve], massMatrix=np.diag(SLEEVE_MASSES),
        stiffnessMatrix=np.zeros((6, 6)), dampingMatrix=np.zeros((6, 6)),
        forceUserFunction=force, jacobianUserFunction=jacobian))
    k_axial, c_axial = axial
    if k_axial > 0.0 or c_axial > 0.0:
        mbs.AddObject(ut.ObjectConnectorCartesianSpringDamper(
            markerNumbers=[mbs.AddMarker(ut.MarkerBodyPosition(bodyNumber=ground,
                                                               localPosition=[0.0, 0.0, z])),
                           body.position_marker(z)],
            stiffness=[0.0, 0.0, k_axial], damping=[0.0, 0.0, c_axial]))
    if load is not None:
        mbs.AddLoad(ut.LoadForceVector(
            markerNumber=mbs.AddMarker(ut.MarkerNodePosition(nodeNumber=sleeve)),
            loadVector=[float(load[0]), float(load[1]), 0.0]))
    sensor = mbs.AddSensor(ut.SensorBody(bodyNumber=law,
                                         outputVariableType=exu.OutputVariableType.Force,
                                         storeInternal=True))
    return JournalHandles(BearingSensors(label, (sensor,)), bearing, sleeve, law, state)


def bound_check(mbs, journals, speed_sensor: int):
    """A function ``check(after_last_step=False)`` for the journal bearings ``journals``
    (:class:`JournalHandles`) of the assembled system ``mbs``: ``(t, reason)``, the time
    (s) and a one-line reason to end the run, if the last converged state has a journal
    at or beyond :data:`ECCENTRICITY_BOUND` of its clearance (the module docstring,
    "Bounds"), else ``None``. Before a step the last converged state is the start of the
    step; after the last step (``after_last_step``) it is the current state. Per journal
    it reads the sleeve's two lateral coordinates once; the speed in the reason is the
    rotor's (``speed_sensor``, the run's recorded speed)."""
    import exudyn as exu

    coordinates = exu.OutputVariableType.Coordinates
    configurations = {False: exu.ConfigurationType.StartOfStep,
                      True: exu.ConfigurationType.Current}
    reaches = [(handles.sleeve, (ECCENTRICITY_BOUND * handles.item.journal.radial_clearance)**2)
               for handles in journals]

    def check(after_last_step: bool = False):
        configuration = configurations[after_last_step]
        for number, (sleeve, reach_squared) in enumerate(reaches):
            q = mbs.GetNodeOutput(sleeve, coordinates, configuration)
            if q[0] * q[0] + q[1] * q[1] >= reach_squared:
                t = float(mbs.systemData.GetTime(configuration))
                speed = float(mbs.GetSensorValues(speed_sensor)[2])
                film = journals[number].item.journal
                return t, (f'journal bearing "{journals[number].sensors.label}": eccentricity '
                           f"ratio {math.hypot(q[0], q[1]) / film.radial_clearance:.3f} at "
                           f"t = {t:.4g} s ({rad_s_to_rpm(speed):.0f} rpm): the journal "
                           "reaches its bearing, where the film law does not hold; the run "
                           "ended there")
        return None

    return check


def start_at_equilibrium(rotor, speed: float) -> None:
    """Make the static equilibrium of the rotor under its loads, with the film of every
    journal bearing at the spin ``speed`` (rad/s) and no squeeze, the initial state of the
    assembled :class:`~rotormbs.mbs.system.MultibodyRotor` ``rotor``: it then starts a run
    in its bearings instead of falling through the clearance from the centre (bearings with
    speed tables take their coefficients at ``speed`` too). The initial velocities (the
    spin) are kept. The equilibrium is solved on the same system built at
    rest (same coordinates), so that centrifugal and gyroscopic loads, which vanish for a
    balanced rotor in its equilibrium, and the unbalance's rotating force at its initial
    angle do not enter it as static loads. An FFRF body gets the modal velocities that
    hold its deflection still in space while its frame spins.
    """
    import exudyn as exu

    from ..errors import AnalysisError
    from .system import build_multibody

    if speed == 0.0:
        first = rotor.journals[0]
        raise AnalysisError(
            f"{rotor.model.source}: {first.sensors.label}: a journal bearing carries no load "
            "at rest; expected a run that starts at a speed (runup --from-rpm), got 0 rpm")
    still = build_multibody(rotor.model, tuple(rotor.station_sensors), rotor.options,
                            initial_speed=0.0, node_sensors=bool(rotor.node_sensors))
    still.mbs.Assemble()
    still.set_bearing_speed(float(speed))  # speed tables beside the journals
    settings = exu.SimulationSettings()
    # the multibody rotor's residual stalls near 1e-7 relative (also on spring bearings)
    settings.staticSolver.newton.relativeTolerance = 1e-6
    settings.staticSolver.newton.absoluteTolerance = 1e-4
    # On Lie-group beam nodes the static solver's Newton converges only linearly
    # (measured: the journal rotor's residual fell by about 0.3 every three iterations,
    # 46 iterations in all; with the default 25 it cut the load step without end).
    # Euler-parameter nodes converge well within 25, so the limit does not change them.
    settings.staticSolver.newton.maxIterations = 100
    settings.linearSolver.solverType = exu.LinearSolverType.EigenSparse
    settings.show.computationTime = False
    settings.solution.file.write = False
    settings.staticSolver.verboseMode = 0
    for handles in still.journals:
        handles.state["static_speed"] = float(speed)
    try:
        solved = still.mbs.SolveStatic(settings)
    except Exception as err:  # Exudyn raises plain exceptions when Newton fails
        solved, reason = False, str(err).splitlines()[0][:200]
    else:
        reason = "Newton did not converge"
    if not solved:
        raise AnalysisError(f"journal bearings: no static equilibrium at {speed:.6g} rad/s "
                            f"({reason}); expected a speed at which the films carry the rotor")
    coordinates = np.array(still.mbs.systemData.GetODE2Coordinates(
        exu.ConfigurationType.Current))
    velocities = np.array(rotor.mbs.systemData.GetODE2Coordinates_t(
        exu.ConfigurationType.Initial))
    flexible = [(body.flexible, still.bodies[name].flexible)
                for name, body in rotor.bodies.items() if body.formulation == "ffrf"]
    for body, still_body in flexible:
        _same_deflection(rotor.mbs, body, still_body, coordinates)
    for configuration in (exu.ConfigurationType.Initial, exu.ConfigurationType.Current):
        rotor.mbs.systemData.SetODE2Coordinates(coordinates, configuration)
    for body, _ in flexible:
        _hold_deflection_in_space(rotor.mbs, body, speed, coordinates, velocities)
    if flexible:
        for configuration in (exu.ConfigurationType.Initial, exu.ConfigurationType.Current):
            rotor.mbs.systemData.SetODE2Coordinates_t(velocities, configuration)


def _modal_slice(mbs, flexible) -> slice:
    start = mbs.GetNodeODE2Index(flexible.modal_node)
    return slice(start, start + np.asarray(flexible.reduced.fem.modeBasis["matrix"]).shape[1])


def transfer_modal(source, target, values) -> np.ndarray:
    """Modal ``values`` (coordinates, velocities or accelerations) of the FFRF body
    ``source`` as those of ``target``, a body of the same mesh reduced in another build:
    the two reductions span the same space, but an eigen-solver may return a degenerate
    pair of modes (x and y bending) turned differently, so the field is projected onto
    ``target``'s modes with the mass matrix (the values themselves where the bases are
    equal)."""
    source_basis = np.asarray(source.reduced.fem.modeBasis["matrix"])
    basis = np.asarray(target.reduced.fem.modeBasis["matrix"])
    values = np.asarray(values, dtype=float)
    if np.array_equal(source_basis, basis):
        return values.copy()
    mass = target.reduced.fem.GetMassMatrix()
    field = source_basis @ values
    return np.linalg.solve(basis.T @ (mass @ basis), basis.T @ (mass @ field))


def _same_deflection(mbs, body, still_body, coordinates) -> None:
    """Carry an FFRF body's modal coordinates (in ``coordinates``) from the body built at
    rest to the running one (:func:`transfer_modal`)."""
    part = _modal_slice(mbs, body)
    coordinates[part] = transfer_modal(still_body, body, coordinates[part])


def _hold_deflection_in_space(mbs, flexible, speed: float, coordinates, velocities) -> None:
    r"""The modal velocities of an FFRF body spinning at ``speed`` (rad/s) whose deflection
    :math:`u_b = \Phi q_f` (in its frame) stands still in space: from
    :math:`\frac{d}{dt}(R u_b) = 0`, :math:`\Phi\dot q_f = -\Omega\,e_z\times\Phi q_f`,
    projected on the modes with the mass matrix (written into ``velocities``). Without
    them the sag under gravity would start turning with the frame, a kick of
    :math:`\Omega` times the sag."""
    fem = flexible.reduced.fem
    basis = np.asarray(fem.modeBasis["matrix"])
    mass = fem.GetMassMatrix()
    part = _modal_slice(mbs, flexible)
    field = basis @ np.asarray(coordinates)[part]
    turned = np.zeros_like(field)
    turned[0::3], turned[1::3] = -field[1::3], field[0::3]
    velocities[part] = -speed * np.linalg.solve(basis.T @ (mass @ basis),
                                                basis.T @ (mass @ turned))
