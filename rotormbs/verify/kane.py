r"""Spin-up of a cantilever on a prescribed hub: the Kane, Ryan & Banerjee (1987) case.

Source: T. R. Kane, R. R. Ryan, A. K. Banerjee, "Dynamics of a cantilever beam attached to
a moving base", J. Guidance 10(2):139-151 (1987).  A uniform cantilever (length L = 10 m,
EA = 2.8e7 N, EI = 1.4e4 N m^2, rho*A = 1.2 kg/m) is clamped radially to a hub (radius 0)
that spins about an axis normal to the beam with the smooth spin-up law

.. math::

    \Omega(t) = \frac{\Omega_s}{T}\left[t - \frac{T}{2\pi}\sin\frac{2\pi t}{T}\right]
    \quad (t \le T), \qquad \Omega(t) = \Omega_s \quad (t > T),

T = 15 s.  The beam deflects in the plane of rotation.  Three models are built here:

(a) a geometrically nonlinear beam in Exudyn (:func:`simulate_exudyn_spinup`);
(b) the conventional linear floating-frame model: linear elasticity in the hub frame plus the
    inertial terms of the prescribed rotation, *without* geometric stiffness; it softens by
    -Omega^2 M and diverges once Omega exceeds the first bending frequency;
(c) the same plus the geometric stiffness Omega^2 K_g of the centrifugal preload.

(b) and (c) share :func:`simulate_floating_frame_spinup`; the beam data, the spin-up law,
the result type and the derivation of (b) and (c) are in
:mod:`rotormbs.verify.floating_frame`.
"""

from __future__ import annotations

import time

import numpy as np

from rotormbs.profiles import SpeedProfile

from .floating_frame import (
    KANE_SPINUP_TIME,
    FloatingFrameMatrices,
    KaneBeam,
    SpinupResult,
    assemble_floating_frame,
    first_bending_frequency,
    floating_frame_frequencies,
    kane_spinup,
    simulate_floating_frame_spinup,
)

__all__ = [
    "KaneBeam",
    "KANE_SPINUP_TIME",
    "kane_spinup",
    "SpinupResult",
    "FloatingFrameMatrices",
    "assemble_floating_frame",
    "add_spinning_cantilever",
    "compare_spinup_models",
    "exudyn_convergence_table",
    "first_bending_frequency",
    "floating_frame_frequencies",
    "simulate_floating_frame_spinup",
    "simulate_exudyn_spinup",
]


def add_spinning_cantilever(mbs, beam, n_elements: int, angle=None) -> list[int]:
    """A geometrically exact cantilever along x, clamped to a hub turning about z.

    The hub is a rigid body whose six coordinates are constrained to ground, the rotation
    about z following ``angle(t)`` (rad; ``None`` holds it at rest); the beam's first node
    is clamped to it by a GenericJoint. ``beam`` gives ``axial_stiffness``,
    ``shear_stiffness``, ``bending_stiffness``, ``mass_per_length`` and ``length``.
    Returns the beam's node numbers, root first.
    """
    import exudyn as exu
    from exudyn import itemInterface as items

    ground_node = mbs.AddNode(items.NodePointGround())
    ground_coordinate = mbs.AddMarker(items.MarkerNodeCoordinate(nodeNumber=ground_node,
                                                                 coordinate=0))
    hub_node = mbs.AddNode(items.NodeRigidBodyRxyz(referenceCoordinates=[0.0] * 6))
    hub = mbs.AddObject(items.ObjectRigidBody(mass=1.0, inertia=[1.0, 1.0, 1.0, 0, 0, 0],
                                              nodeNumber=hub_node))
    for coordinate in range(6):
        marker = mbs.AddMarker(items.MarkerNodeCoordinate(nodeNumber=hub_node,
                                                          coordinate=coordinate))
        if coordinate == 5 and angle is not None:
            mbs.AddObject(items.CoordinateConstraint(
                markerNumbers=[ground_coordinate, marker],
                offsetUserFunction=lambda mbs_, t, item, offset: angle(t)))
        else:
            mbs.AddObject(items.CoordinateConstraint(markerNumbers=[ground_coordinate, marker]))

    section = exu.BeamSection()
    # Exudyn order: [EA, GA_y, GA_z, GJ, EI_y, EI_z]. Torsion is not excited; GJ only needs
    # a realistic value (E/G = 2.6).
    ei = beam.bending_stiffness
    section.stiffnessMatrix = np.diag([beam.axial_stiffness, beam.shear_stiffness,
                                       beam.shear_stiffness, ei / 1.3, ei, ei])
    section.massPerLength = beam.mass_per_length
    # rotary inertia rho*I = rho*A * I/A = rho*A * EI/EA: negligible for slender beams
    rho_i = beam.mass_per_length * ei / beam.axial_stiffness
    section.inertia = np.diag([2.0 * rho_i, rho_i, rho_i])

    element_length = beam.length / n_elements
    identity_ep = [1.0, 0.0, 0.0, 0.0]
    nodes = [mbs.AddNode(items.NodeRigidBodyEP(
        referenceCoordinates=[i * element_length, 0.0, 0.0] + identity_ep))
        for i in range(n_elements + 1)]
    for i in range(n_elements):
        mbs.AddObject(items.ObjectBeamGeometricallyExact(
            nodeNumbers=[nodes[i], nodes[i + 1]], length=element_length,
            sectionData=section))
    hub_marker = mbs.AddMarker(items.MarkerBodyRigid(bodyNumber=hub, localPosition=[0, 0, 0]))
    root_marker = mbs.AddMarker(items.MarkerNodeRigid(nodeNumber=nodes[0]))
    mbs.AddObject(items.GenericJoint(markerNumbers=[hub_marker, root_marker],
                                     constrainedAxes=[1] * 6))
    return nodes


def simulate_exudyn_spinup(beam: KaneBeam, profile: SpeedProfile, n_elements: int = 10,
                           step_size: float = 5e-3, end_time: float = 20.0,
                           spectral_radius: float = 0.9, relative_tolerance: float = 1e-6,
                           absolute_tolerance: float = 1e-4, output_step: float = 0.01
                           ) -> SpinupResult:
    """Model (a): geometrically exact beam in Exudyn on a prescribed spinning hub.

    The beam is ``ObjectBeamGeometricallyExact`` (Simo-Reissner, shear deformable) on
    ``NodeRigidBodyEP`` nodes, the node type that converges from rest.  The hub is a rigid
    body on a ``NodeRigidBodyRxyz`` node whose six coordinates are fixed by coordinate
    constraints, the rotation about z following ``profile.angle(t)`` (an Rxyz node is safe
    here because its motion is fully prescribed); the root node is clamped to it by a
    ``GenericJoint`` with all six axes locked.  The tip deflection is the tip position
    projected on the hub's y axis.

    Parameters
    ----------
    beam : KaneBeam
        Beam data.
    profile : SpeedProfile
        Hub spin-up law.
    n_elements : int
        Number of beam elements.
    step_size : float
        Constant time step (s) of the generalised-alpha integrator.
    end_time : float
        Simulated time (s).
    spectral_radius : float
        Generalised-alpha spectral radius at infinity.
    relative_tolerance, absolute_tolerance : float
        Newton tolerances (field notes: 1e-6 and 1e-4 from rest).
    output_step : float
        Sensor sampling interval (s).

    Returns
    -------
    SpinupResult
        Tip deflection (m) in the hub frame.
    """
    import exudyn as exu
    from exudyn import itemInterface as items

    from rotormbs.mbs.settings import simulation_settings

    system_container = exu.SystemContainer()
    mbs = system_container.AddSystem()

    nodes = add_spinning_cantilever(mbs, beam, n_elements, profile.angle)
    tip_sensor = mbs.AddSensor(items.SensorNode(nodeNumber=nodes[-1], storeInternal=True,
                                                outputVariableType=exu.OutputVariableType.Position))
    mbs.Assemble()

    # full Newton: fewer iterations per step than modified Newton on a spinning beam
    settings = simulation_settings(end_time, step_size, spectral_radius=spectral_radius,
                                   relative_tolerance=relative_tolerance,
                                   absolute_tolerance=absolute_tolerance,
                                   modified_newton=False, sparse_solver=True,
                                   sensor_period=output_step)

    start = time.perf_counter()
    success = mbs.SolveDynamic(settings)
    wall = time.perf_counter() - start
    if not success:
        raise RuntimeError("simulate_exudyn_spinup: Exudyn time integration failed")
    data = mbs.GetSensorStoredData(tip_sensor)
    t = data[:, 0]
    theta = np.array([profile.angle(ti) for ti in t])
    # hub-frame y coordinate of the tip: e_y(hub) = (-sin theta, cos theta, 0)
    tip = -np.sin(theta) * data[:, 1] + np.cos(theta) * data[:, 2]
    solver = mbs.sys["dynamicSolver"]
    info = {"newton_iterations": int(solver.it.newtonStepsCount),
            "steps": int(settings.timeIntegration.numberOfSteps)}
    return SpinupResult(model="Exudyn geometrically exact beam", time=t, tip_deflection=tip,
                        profile=profile, n_elements=n_elements, step_size=step_size,
                        wall_time=wall, info=info)


def compare_spinup_models(final_speed: float = 6.0, n_elements_exudyn: int = 10,
                          step_size: float = 5e-3, n_elements_linear: int = 10,
                          n_modes: int | None = 16, end_time: float = 20.0,
                          beam: KaneBeam | None = None) -> dict:
    """Run models (a), (b) and (c) for one final speed and summarise the comparison.

    Parameters
    ----------
    final_speed : float
        Omega_s (rad/s).
    n_elements_exudyn, step_size : int, float
        Mesh and time step (s) of the Exudyn beam (a).
    n_elements_linear : int
        Mesh of the floating-frame models (b), (c).
    n_modes : int or None
        Modal coordinates of (b), (c), see :func:`simulate_floating_frame_spinup`.
    end_time : float
        Simulated time (s).
    beam : KaneBeam or None
        Beam data (default: Kane et al. 1987).

    Returns
    -------
    dict
        ``results`` (the three :class:`SpinupResult`) and the numbers of the comparison:
        peaks (m) of (a) and (c) and their relative difference, deflections at t = T (m),
        and the ratio |(b)| / max|(a)| at t = T.
    """
    beam = KaneBeam() if beam is None else beam
    profile = kane_spinup(final_speed)
    nonlinear = simulate_exudyn_spinup(beam, profile, n_elements_exudyn, step_size=step_size,
                                       end_time=end_time)
    corrected = simulate_floating_frame_spinup(beam, profile, n_elements_linear,
                                               geometric_stiffness=True, end_time=end_time,
                                               n_modes=n_modes)
    conventional = simulate_floating_frame_spinup(beam, profile, n_elements_linear,
                                                  geometric_stiffness=False, end_time=end_time,
                                                  n_modes=n_modes)
    peak_a, t_peak_a = nonlinear.peak()
    peak_c, t_peak_c = corrected.peak()
    big_t = profile.end_of_ramp
    max_a_to_t = abs(nonlinear.peak(big_t)[0])
    return {
        "results": {"a": nonlinear, "b": conventional, "c": corrected},
        "final_speed_rad_s": final_speed,
        "peak_a_m": peak_a, "peak_time_a_s": t_peak_a,
        "peak_c_m": peak_c, "peak_time_c_s": t_peak_c,
        "peak_relative_difference": (peak_c - peak_a) / abs(peak_a),
        "at_T_a_m": nonlinear.value_at(big_t), "at_T_c_m": corrected.value_at(big_t),
        "at_T_b_m": conventional.value_at(big_t),
        "ratio_b_at_T_to_max_a": abs(conventional.value_at(big_t)) / max_a_to_t,
    }


def exudyn_convergence_table(final_speed: float = 6.0,
                             element_counts: tuple[int, ...] = (5, 10, 20, 40),
                             step_sizes: tuple[float, ...] = (1e-2, 5e-3, 2.5e-3, 1.25e-3),
                             reference_elements: int = 10, reference_step: float = 5e-3,
                             end_time: float = 20.0, beam: KaneBeam | None = None) -> list[dict]:
    """Mesh and time-step convergence of the Exudyn beam (a).

    Runs ``element_counts`` at ``reference_step`` and ``step_sizes`` at
    ``reference_elements``; returns one :meth:`SpinupResult.to_dict` row per run.
    """
    beam = KaneBeam() if beam is None else beam
    profile = kane_spinup(final_speed)
    rows = []
    for n_elements in element_counts:
        rows.append(simulate_exudyn_spinup(beam, profile, n_elements, step_size=reference_step,
                                           end_time=end_time).to_dict())
    for step in step_sizes:
        if step == reference_step and reference_elements in element_counts:
            continue
        rows.append(simulate_exudyn_spinup(beam, profile, reference_elements, step_size=step,
                                           end_time=end_time).to_dict())
    return rows
