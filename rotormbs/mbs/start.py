r"""Consistent initial accelerations of a rotor started at speed on Lie-group beam nodes.

Generalised-alpha starts from the accelerations at t = 0; Exudyn computes them from the
equations of motion in acceleration form (``computeInitialAccelerations``),

.. math:: \begin{bmatrix} M & C_q^T \\ C_q & 0 \end{bmatrix}
          \begin{bmatrix} \ddot q \\ \lambda \end{bmatrix} =
          \begin{bmatrix} f \\ -(C_q v)_q\, v \end{bmatrix},

the last term, the constraints' quadratic velocity term, by finite differences of
:math:`C_q v` with the coordinates moved *additively* along the velocity :math:`v`
(``CSystem::ComputeConstraintJacobianDerivative``, Exudyn 1.13). On Euler-parameter nodes
that is the time derivative. On ``NodeRigidBodyRotVecLG`` nodes it is not: their velocity
coordinates are the body-fixed angular velocity :math:`\omega`, while the rotation vector
:math:`\theta` moves as :math:`\dot\theta = T^{-1}(\theta)\,\omega`, and
:math:`T^{-1}(\theta) \ne I` away from :math:`\theta = 0` (a beam node along z has
:math:`|\theta| = \pi/2`, a blade node turned by pi has :math:`|\theta| = \pi`). So where a
constraint holds a spinning Lie-group node (the blade clamps on the turbo), the start
accelerations come out wrong, differently for each blade group (each group's
:math:`\theta` points elsewhere), and the groups' unequal start transients add up to a
lateral force on the turbo. From rest the term vanishes (:math:`v = 0`).

Measured (``tests/data/bladed_rotor.toml`` without unbalance, 2000 rad/s from t = 0, 200
steps of 100 us): the largest orbit was 1.1e-8 m (rho_inf 0.5) and 2.8e-10 m (0.9) on
Lie-group nodes against 2.2e-12 / 3.1e-11 m on Euler-parameter nodes; the pump at 36,000 rpm
2.8e-9 m against 6.5e-10 m (``docs/notes/rotation_parametrisation.md``). With the
accelerations of this module, 5.4e-16 / 4.0e-14 m on the test rotor; with unbalance the
orbit history stays that of the Euler-parameter model (1.5e-4 of its peak at 1/160
revolution per step, the old Lie-group start 1.5e-4 too: the wrong term's share is small
beside an unbalance orbit, but not beside a balanced rotor's or a blade's flap).

:func:`start_accelerations` takes them from Exudyn's own computation on a twin of the rotor
built on Euler-parameter nodes (same items, same initial state), where the term is right:
translations as they are, the Lie-group nodes' angular accelerations turned into their body
frame (:math:`\dot\omega_{local} = R^T \dot\omega_{global}`, as
:math:`\dot\omega_{global} = R\,\dot\omega_{local}` for any rotation R), everything else
copied (an FFRF body's modal accelerations projected onto the running body's modes:
the eigen-solver returns the degenerate bending pairs turned and the modes' signs
differently from one reduction to the next, so the twin's modal coordinates are not the
rotor's).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from .settings import simulation_settings

__all__ = ["set_start_accelerations", "start_accelerations"]


def set_start_accelerations(rotor, initial_speed: float) -> bool:
    """Give the assembled ``rotor`` (a :class:`~rotormbs.mbs.system.MultibodyRotor`)
    started at ``initial_speed`` (rad/s) the accelerations of :func:`start_accelerations`
    as its initial state where it needs them (Lie-group beam nodes and a spin at t = 0);
    returns whether it did: the run must then take them
    (``simulation_settings(initial_accelerations=False)``)."""
    import exudyn as exu

    if not rotor.has_lie_group_nodes or initial_speed == 0.0:
        return False
    accelerations = start_accelerations(rotor, initial_speed)
    for configuration in (exu.ConfigurationType.Initial, exu.ConfigurationType.Current):
        rotor.mbs.systemData.SetODE2Coordinates_tt(accelerations, configuration)
    return True


def start_accelerations(rotor, initial_speed: float) -> np.ndarray:
    """Accelerations of every ODE2 coordinate of the assembled ``rotor`` at t = 0 (module
    docstring), from its Euler-parameter twin at the same ``initial_speed`` (rad/s); journal
    bearings start the twin at its static equilibrium as the run does. The twin is the
    rotor as :func:`~rotormbs.mbs.system.build_multibody` makes it: what a run's ``setup``
    hook adds (a drop's touchdown contacts and failing bearings) is not in it, so loads
    those items apply at t = 0 are missing from the start accelerations (a drop starts
    with its contacts open; its AMB forces at the centred start are zero)."""
    import exudyn as exu

    from .journal import start_at_equilibrium, transfer_modal
    from .system import build_multibody

    twin = build_multibody(rotor.model, tuple(rotor.station_sensors),
                           dataclasses.replace(rotor.options, beam_nodes="euler"),
                           initial_speed=initial_speed, node_sensors=bool(rotor.node_sensors))
    twin.mbs.Assemble()
    if rotor.journals:
        start_at_equilibrium(twin, initial_speed)
    solver = exu.MainSolverImplicitSecondOrder()
    solver.InitializeSolver(twin.mbs, simulation_settings(1.0, 1.0))  # computes them
    given = np.array(twin.mbs.systemData.GetODE2Coordinates_tt(exu.ConfigurationType.Current))
    mbs = rotor.mbs
    accelerations = np.zeros(mbs.systemData.ODE2Size(exu.ConfigurationType.Initial))
    # keyed by the node's number: Exudyn's NodeIndex neither equals nor hashes as an int
    modal = {int(body.flexible.modal_node): (body.flexible, twin.bodies[name].flexible)
             for name, body in rotor.bodies.items() if body.formulation == "ffrf"}
    for node in range(mbs.systemData.NumberOfNodes()):
        kind = str(mbs.GetNode(node)["nodeType"])
        if kind in ("GenericData", "PointGround"):
            continue
        mine, theirs = mbs.GetNodeODE2Index(node), twin.mbs.GetNodeODE2Index(node)
        if kind == "RigidBodyRotVecLG":
            accelerations[mine:mine + 3] = given[theirs:theirs + 3]
            spin_rate = np.asarray(twin.mbs.GetNodeOutput(
                node, exu.OutputVariableType.AngularAcceleration))
            rotation = np.asarray(mbs.GetNodeOutput(
                node, exu.OutputVariableType.RotationMatrix)).reshape(3, 3)
            accelerations[mine + 3:mine + 6] = rotation.T @ spin_rate
            continue
        size = len(mbs.GetNodeOutput(node, exu.OutputVariableType.Coordinates))
        values = given[theirs:theirs + size]
        if node in modal:
            values = transfer_modal(*reversed(modal[node]), values)
        accelerations[mine:mine + size] = values
    return accelerations
