r"""The drive that spins the multibody rotor: a torsional spring-damper to ground.

A ``TorsionalSpringDamper`` between ground and the rotor body's spin marker (axis frame,
torsion about the shaft axis z), with a ``NodeGenericData`` that lets the measured
rotation go beyond :math:`\pm\pi`. Its ``offset`` and ``velocityOffset`` follow the speed
profile (:mod:`rotormbs.profiles`) and are set once per step, before it, by
:func:`follow_profile` (never inside Newton's loop). With the default drive frequency the
spin tracks the profile to about 1 rad/s peak (a brief torsional transient at the start
of a ramp) and 1e-2 rad/s on average; a feed-forward torque J dOmega/dt changed neither
measurably.
"""

from __future__ import annotations

import math

__all__ = ["add_drive", "drive_constants", "follow_profile"]


def drive_constants(polar_inertia: float, options) -> tuple[float, float]:
    """Stiffness (N m/rad) and damping (N m s/rad) of the torsional drive connector.

    A speed drive is a stiff spring-damper on the angle error; a torque drive has no
    spring, and its damping is the speed controller's gain, so the connector's torque is
    K (Omega_ref - Omega) with the set point updated every step.
    """
    if options.drive == "torque":
        return 0.0, polar_inertia * 2.0 * math.pi * options.speed_controller_bandwidth_hz
    stiffness = polar_inertia * (2.0 * math.pi * options.drive_frequency_hz) ** 2
    return stiffness, 2.0 * options.drive_damping_ratio * math.sqrt(stiffness * polar_inertia)


def add_drive(mbs, ground: int, spin_marker: int, stiffness: float, damping: float,
              initial_speed: float) -> int:
    """The drive connector between ground and ``spin_marker`` (its frame's z the shaft
    axis) with torsional ``stiffness`` (N m/rad) and ``damping`` (N m s/rad), set to
    ``initial_speed`` (rad/s); returns the connector."""
    import exudyn.utilities as ut

    turns = mbs.AddNode(ut.NodeGenericData(numberOfDataCoordinates=1, initialCoordinates=[0]))
    return mbs.AddObject(ut.ObjectConnectorTorsionalSpringDamper(
        markerNumbers=[mbs.AddMarker(ut.MarkerBodyRigid(bodyNumber=ground,
                                                        localPosition=[0.0, 0.0, 0.0])),
                       spin_marker],
        nodeNumber=turns, stiffness=float(stiffness), damping=float(damping), offset=0.0,
        velocityOffset=float(initial_speed)))


def follow_profile(mbs, drive: int, profile, t: float) -> None:
    """Set the drive's angle and speed set points to the profile's at time ``t`` (s).

    Exudyn passes a pre-step function the time at the end of the coming step, the
    instant at which the implicit integrator balances the forces.
    """
    mbs.SetObjectParameter(drive, "offset", profile.angle(t))
    mbs.SetObjectParameter(drive, "velocityOffset", profile.speed(t))
