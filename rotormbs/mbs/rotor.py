r"""A rotor model file as an Exudyn multibody system (the only package importing Exudyn).

:func:`build_multibody` turns a :class:`~rotormbs.model.RotorModel` into an Exudyn
``MainSystem`` with one of two shaft formulations (``MultibodyOptions.shaft``):

``"beam"`` (default): geometrically exact beam elements (``ObjectBeamGeometricallyExact``
on ``NodeRigidBodyEP`` nodes) on the linear model's axial mesh, so that both see the same
nodes; the beam's local x axis is the shaft axis z.

- rigid disks: ``ObjectRigidBody`` items sharing the beam node (no constraint needed);
- unbalances: the disk's centre of mass moved off the axis by ``m e / m_disk`` (so the
  unbalance is a consequence of the spin, not an applied rotating force); where no disk is
  at the position, a small rigid body of mass ``m e / r`` at the shaft's outer radius r;
- the beam's nonlinear strain measure gives geometric stiffening by itself; the linear
  model's gyroscopic, shear and rotary-inertia effects come from the beam's 3-D kinematics;
- a turbo body: a second chain of beams coaxial with the shaft, on its own nodes, with its
  own rigid disks; each bolted joint is an ``ObjectConnectorRigidBodySpringDamper``
  between the shaft node (carried rigidly to the contact plane by a massless rigid body
  when the two positions differ) and the turbo node, with the linear model's lateral and
  tilt stiffness k_p, k_c plus the axial and torsional stiffness of the same contact bed
  (:func:`joint_connector_stiffness`), so that the turbo is spun through the joint;
- blade rows: one geometrically exact beam per circumferential group (the group's blades'
  section stiffness and mass summed; every blade its own group if the row has none),
  radial at the group's angle, flap bending along the shaft axis, lag and torsion with the
  blade's own rectangle (:func:`blade_section`); its root node is clamped to the turbo node
  at the root radius by a ``GenericJoint`` on all six axes. The centrifugal stiffening
  comes from the beam's nonlinear strain: no matrix is added. Any three or more groups
  give the linear model's one-nodal-diameter coupling with the shaft (the only blade
  motion it keeps); the multibody model also has the other nodal-diameter patterns, which
  at rest are the clamped blade frequencies;
- AMBs: the PD law's stiffness k_s + k_i K_p and damping k_i K_d; with a derivative
  filter, a spring k_i K_d / tau to a small point mass and a damper k_i K_d from it to
  ground instead of the damping (a Maxwell element: exactly the filtered derivative,
  :func:`_amb_filter`); with a saturation current, the clipped law as a generic ODE2 force
  with its exact Jacobian (:func:`_saturated_amb`);
- bearings with cross-coupled terms: an ``ObjectConnectorRigidBodySpringDamper`` to ground
  with the full 2x2 stiffness and damping (displacements in the ground frame), otherwise
  an ``ObjectConnectorCartesianSpringDamper``.

``"ffrf"``: one ``ObjectFFRFreducedOrder`` (:mod:`rotormbs.mbs.ffrf`) of a structured
revolved Hex8 mesh of the shaft sections (:mod:`rotormbs.mbs.solid`; node planes at every
bearing, disk, unbalance and recorded station), reduced by Hurty--Craig--Bampton modes with
rigid (RBE2) interfaces at the bearing, disk and unbalance planes, on a Euler-parameter
floating frame that spins with the rotor.

- rigid disks: eight point masses per disk with its mass, Ip and Id, carried rigidly by
  the disk plane's interface (in the mass matrix before the reduction, so that the modes
  see them): no extra coordinate, no constraint, every inertia term of the floating frame
  formulation (gyroscopic coupling included) the same as for the mesh's own mass. Disk
  planes are whole-plane interfaces (a disk passes moments; a small rigid ring there is a
  local compliance that grows under refinement);
- the floating frame carries the interface of the disk with the largest polar inertia:
  the elastic field is linear, and a disk tilted elastically relative to the frame misses
  the centrifugal term Ip Omega^2 / 2 of its tilt (with the frame at a bearing instead,
  the Jeffcott orbit came out +6 % at 150 rad/s); other disks keep that error, which grows
  with speed and disk tilt;
- unbalances: as for the beam, the disk's point masses moved by ``m e / m_disk``, or a
  point mass ``m e / r`` on the shaft surface;
- no geometric (centrifugal) stiffening: the linear floating frame does not give it.

Common to both: bearings are ``ObjectConnectorCartesianSpringDamper`` to ground with the
model's diagonal stiffness and damping (an AMB without derivative filter contributes its
exact PD equivalent k_s + k_i K_p, k_i K_d; the FFRF shaft has no turbo, no
cross-coupled bearings and no filtered or saturating AMBs, and says so); rigid bearings
are constraints (coordinate constraints on the beam node; a ``GenericJoint`` on x, y of
the interface for FFRF); one axial spring at the first bearing holds the rotor axially.
Drive: a torsional spring-damper to ground (at the first beam node, or at the FFRF
floating frame) whose offset and velocity offset follow the prescribed speed profile
(updated once per step; nothing runs in Python inside Newton's loop except a saturating
AMB's law). With the default drive frequency the spin
tracks the profile to about 1 rad/s peak (a brief torsional transient at the start of a
ramp) and 1e-2 rad/s on average; a feed-forward torque J dOmega/dt changed neither
measurably.

Which shaft to use (measured, ``docs/notes/ffrf.md``; Friswell 5.9.1 and Jeffcott, default
meshes, 2-core machine shared with other jobs, so speeds are within about 2x):

=========================================  ==================  ==================
quantity                                   beam                ffrf
=========================================  ==================  ==================
Friswell at rest, pairs 1-3 vs linear      0.06 to 0.15 %      +0.23/+0.19/+0.14 %
Friswell unbalance at 200 rad/s, orbits    -0.2 to +0.5 %      -0.7 to -0.2 %
Friswell run, steps/s (h = 0.5 ms)         548                 392
Jeffcott unbalance at 150 rad/s, orbit     +0.34/+0.25 %       -1.3/-1.4 %
Jeffcott run, steps/s (h = 0.3 ms)         329                 920
build time (Friswell / Jeffcott)           < 1 s               16 s / 8 s
=========================================  ==================  ==================

The beam is the default: on slender shafts (both models have L/D = 30) it is closer to
the linear model, stiffens centrifugally, carries turbo bodies and builds at once; its
speed is comparable (faster on Friswell, 2.8x slower on the Jeffcott rotor, whose thin
shaft under 48 beam elements costs Newton iterations). Use ``"ffrf"`` where beam theory
is in doubt -- short, thick or strongly stepped shafts, where plane sections and a shear
coefficient no longer describe the body -- for long run-ups of rotors whose beam model
is slow, and when the 3-D field of the shaft is wanted. Do not use it where geometric
stiffening matters (high speed relative to a bending frequency, flexible disks or
blades), nor for several heavy disks tilting strongly at high speed (see above).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..errors import AnalysisError, ModelError
from ..linear.assembly import assemble, model_stations
from ..linear.elements import shear_coefficient
from ..model import RotorModel
from ..profiles import SpeedProfile

#: Drives: prescribed speed, or motor torque from a speed controller.
DRIVES = ("speed", "torque")

#: Shaft formulations of :func:`build_multibody`.
SHAFT_FORMULATIONS = ("ffrf", "beam")


@dataclass(frozen=True)
class MultibodyOptions:
    """Choices of the multibody model.

    Parameters
    ----------
    axial_stiffness
        Axial spring (N/m) at the first bearing; default: 10x the largest lateral bearing
        stiffness (the linear model has no axial DOF).
    drive_frequency_hz
        Natural frequency of the rotor's polar inertia on the torsional drive spring (Hz);
        high enough to sit above the lateral modes of interest.
    drive_damping_ratio
        Damping ratio of that drive mode.
    drive
        ``"speed"``: the speed is prescribed (stiff torsional drive whose angle and speed
        set points follow the profile); ``"torque"``: a motor whose torque follows a
        proportional speed controller, T = K (Omega_ref - Omega) with
        K = J_p 2 pi f_c, so the spin lags a ramp of acceleration a by a / (2 pi f_c).
    speed_controller_bandwidth_hz
        f_c of the ``"torque"`` drive (Hz).
    beam_subdivisions
        Geometrically exact elements per element of the linear model's mesh. Exudyn's
        two-node beam interpolates linearly, so it needs finer elements than the linear
        model's cubic Timoshenko element for the same accuracy.
    shaft
        Shaft formulation: ``"ffrf"`` (flexible body of a revolved Hex8 mesh, reduced by
        Hurty--Craig--Bampton modes, on a floating frame) or ``"beam"`` (geometrically
        exact beam elements). See the module docstring for when to use which.
    ffrf_circumferential_divisions
        Cells around the circumference of the FFRF mesh (a multiple of 4, >= 8).
    ffrf_axial_element_size
        Largest axial element length of the FFRF mesh (m); default: shaft length / 120.
    ffrf_eigenmodes
        Fixed-interface eigenmodes of the HCB basis (more are kept to finish a degenerate
        pair); six static modes per interface come on top, except the reference one.
    ffrf_stiffness_damping
        Stiffness-proportional damping (s) on the FFRF modal coordinates (rotating,
        internal damping; 0 like the linear model).
    blade_subdivisions
        Geometrically exact elements per element of a blade row (``elements`` in the
        model file), for the same reason as ``beam_subdivisions``. Measured on the pump
        model at rest, coupled blade-row modes vs the linear model: +0.9 % with 1,
        +0.15 % with 2 (the default), -0.06 % with 4.
    """

    axial_stiffness: float | None = None
    drive_frequency_hz: float = 400.0
    drive_damping_ratio: float = 0.7
    drive: str = "speed"
    speed_controller_bandwidth_hz: float = 5.0
    beam_subdivisions: int = 4
    shaft: str = "beam"
    ffrf_circumferential_divisions: int = 16
    ffrf_axial_element_size: float | None = None
    ffrf_eigenmodes: int = 12
    ffrf_stiffness_damping: float = 0.0
    blade_subdivisions: int = 2

    def __post_init__(self):
        if self.drive not in DRIVES:
            raise AnalysisError(f"multibody options: drive must be one of "
                                f"{', '.join(DRIVES)}, got {self.drive!r}")
        if not self.speed_controller_bandwidth_hz > 0:
            raise AnalysisError("multibody options: speed_controller_bandwidth_hz must be "
                                f"positive, got {self.speed_controller_bandwidth_hz:g} Hz")
        if self.shaft not in SHAFT_FORMULATIONS:
            raise AnalysisError(f"multibody options: shaft must be one of "
                                f"{', '.join(SHAFT_FORMULATIONS)}, got {self.shaft!r}")


@dataclass(eq=False)
class MultibodyRotor:
    """An assembled Exudyn system and the handles a run needs."""

    model: RotorModel
    system_container: object
    mbs: object
    nodes: list[int]
    nodes_z: np.ndarray
    drive: int
    polar_inertia: float
    station_sensors: dict[float, int] = field(default_factory=dict)
    bearing_sensors: list[tuple[str, int]] = field(default_factory=list)
    speed_sensor: int = -1
    node_sensors: list[int] = field(default_factory=list)
    station_nodes: dict[float, int] = field(default_factory=dict)
    station_markers: dict[float, int] = field(default_factory=dict)
    shaft: str = "beam"
    flexible_body: object = None
    turbo_nodes: list[int] = field(default_factory=list)
    turbo_nodes_z: np.ndarray = field(default_factory=lambda: np.zeros(0))
    blade_sensors: list[tuple[str, int, int]] = field(default_factory=list)


def _exudyn():
    import exudyn
    import exudyn.utilities as utilities

    return exudyn, utilities


def _beam_section(section, exu):
    material = section.material
    area, inertia = section.area, section.second_moment
    kappa = shear_coefficient(section)
    data = exu.BeamSection()
    # Strains (axial, shear y, shear z, torsion, bending y, bending z) of the local frame.
    data.stiffnessMatrix = np.diag([
        material.E * area, kappa * material.G * area, kappa * material.G * area,
        material.G * 2.0 * inertia, material.E * inertia, material.E * inertia,
    ])
    data.massPerLength = material.rho * area
    data.inertia = material.rho * np.diag([2.0 * inertia, inertia, inertia])
    return data


def _check_supported(model: RotorModel, shaft: str) -> None:
    for number, bearing in enumerate(model.bearings, start=1):
        where = f"multibody model: bearing {number}"
        law = bearing.amb
        if shaft == "ffrf" and _cross_coupled(bearing):
            raise ModelError(f"{where}: cross-coupled terms (kxy, kyx, cxy, cyx) are not "
                             "supported with shaft = 'ffrf'; use shaft = 'beam'")
        if shaft == "ffrf" and law is not None and law.derivative_filter_time_constant > 0.0:
            raise ModelError(f"{where}: an AMB derivative filter is not supported with "
                             "shaft = 'ffrf'; use shaft = 'beam'")
        if shaft == "ffrf" and law is not None and law.saturation_current is not None:
            raise ModelError(f"{where}: AMB current saturation is not supported with "
                             "shaft = 'ffrf'; use shaft = 'beam'")


def drive_constants(polar_inertia: float, options: MultibodyOptions) -> tuple[float, float]:
    """Stiffness (N m/rad) and damping (N m s/rad) of the torsional drive connector.

    A speed drive is a stiff spring-damper on the angle error; a torque drive has no
    spring, and its damping is the speed controller's gain, so the connector's torque is
    K (Omega_ref - Omega) with the set point updated every step.
    """
    if options.drive == "torque":
        return 0.0, polar_inertia * 2.0 * math.pi * options.speed_controller_bandwidth_hz
    stiffness = polar_inertia * (2.0 * math.pi * options.drive_frequency_hz) ** 2
    return stiffness, 2.0 * options.drive_damping_ratio * math.sqrt(stiffness * polar_inertia)


def _rotor_parts(model: RotorModel) -> tuple[list, list]:
    """Beam sections and rigid disks of the shaft and the turbo."""
    turbo = model.turbo
    return (list(model.shaft) + (list(turbo.sections) if turbo else []),
            list(model.disks) + (list(turbo.disks) if turbo else []))


def rotor_polar_inertia(model: RotorModel) -> float:
    """Polar moment of inertia of the whole rotor about the axis (kg m^2): shaft, disks,
    turbo with its disks, blade rows (each blade mu (R_t^3 - R_h^3) / 3)."""
    sections, disks = _rotor_parts(model)
    total = sum(s.material.rho * 2.0 * s.second_moment * s.length for s in sections)
    total += sum(d.Ip for d in disks)
    return total + sum(row.blades * row.material.rho * row.area
                       * (row.tip_radius**3 - row.root_radius**3) / 3.0
                       for row in model.blade_rows)


def build_multibody(
    model: RotorModel,
    profile: SpeedProfile,
    stations: tuple[float, ...] = (),
    options: MultibodyOptions | None = None,
    initial_speed: float = 0.0,
    node_sensors: bool = False,
) -> MultibodyRotor:
    """Build the Exudyn system of ``model`` driven by ``profile``.

    Parameters
    ----------
    model
        The rotor.
    profile
        Prescribed speed over time.
    stations
        Axial positions (m) whose displacements are recorded (disks and bearings always).
    options
        Formulation choices.
    initial_speed
        Spin (rad/s) of every body at t = 0 (use ``profile.speed(0)``).
    node_sensors
        Also record every node's displacement (for animations).
    """
    options = options or MultibodyOptions()
    _check_supported(model, options.shaft)
    if options.shaft == "ffrf":
        return _build_ffrf(model, stations, options, initial_speed, node_sensors)
    return _build_beam(model, stations, options, initial_speed, node_sensors)


#: Beam-node orientation: local x (the beam axis) along global z.
def _axis_rotation(ut):
    return ut.RotationMatrixY(-math.pi / 2)


def _local_offset(radius: float, phase_deg: float) -> list[float]:
    """Global (r cos p, r sin p, 0) in a beam node's local frame (local x = global z)."""
    phase = math.radians(phase_deg)
    return [0.0, radius * math.sin(phase), -radius * math.cos(phase)]


def _add_beam_chain(mbs, exu, ut, mesh, divisions: int, initial_speed: float):
    """Geometrically exact beams on ``mesh`` (``divisions`` per element), spinning about z.

    Returns the beam nodes, their axial coordinates and the nodes at the mesh's nodes.
    """
    beam_z = [float(mesh.nodes_z[0])]
    for element in mesh.elements:
        z0 = float(mesh.nodes_z[element.node])
        beam_z += [z0 + element.length * k / divisions for k in range(1, divisions + 1)]
    euler0 = list(ut.RotationMatrix2EulerParameters(_axis_rotation(ut)))
    euler_rate = list(ut.AngularVelocity2EulerParameters_t([0.0, 0.0, initial_speed], euler0))
    nodes = [
        mbs.AddNode(ut.NodeRigidBodyEP(referenceCoordinates=[0.0, 0.0, float(z)] + euler0,
                                       initialVelocities=[0.0, 0.0, 0.0] + euler_rate))
        for z in beam_z
    ]
    for element in mesh.elements:
        section = _beam_section(element.section, exu)
        for k in range(divisions):
            first = divisions * element.node + k
            mbs.AddObject(ut.ObjectBeamGeometricallyExact(
                nodeNumbers=[nodes[first], nodes[first + 1]],
                length=element.length / divisions, sectionData=section))
    return nodes, np.array(beam_z), nodes[::divisions]


def _add_disks(mbs, ut, disks, body_mesh, mesh_nodes, label, unbalance_at=None):
    """Rigid disks sharing their beam node; unbalances at a disk move its centre of mass."""
    unbalance_at = {} if unbalance_at is None else unbalance_at
    for number, disk in enumerate(disks, start=1):
        node = body_mesh.node_at(disk.position, f"{label} {number}")
        offset = np.zeros(3)
        for u in unbalance_at.pop(node, []):
            offset += np.array(_local_offset(u.mass_eccentricity / disk.mass, u.phase_deg))
        mbs.AddObject(ut.ObjectRigidBody(
            nodeNumber=mesh_nodes[node], mass=disk.mass,
            inertia=[disk.Ip, disk.Id, disk.Id, 0.0, 0.0, 0.0], centerOfMass=list(offset)))


def _rigid_link(mbs, ut, node: int, offset: float):
    """A rigid marker ``offset`` (m) along the axis from a beam node (a massless rigid
    body on the node carries it: the node's cross-section moved rigidly)."""
    if offset == 0.0:
        return mbs.AddMarker(ut.MarkerNodeRigid(nodeNumber=node))
    body = mbs.AddObject(ut.ObjectRigidBody(nodeNumber=node, mass=0.0, inertia=[0.0] * 6))
    return mbs.AddMarker(ut.MarkerBodyRigid(bodyNumber=body, localPosition=[offset, 0.0, 0.0]))


def joint_connector_stiffness(joint) -> np.ndarray:
    r"""6x6 stiffness of a bolted joint for a RigidBodySpringDamper, in the beam node frame
    (local x = shaft axis): axial, lateral, lateral, torsion, tilt, tilt.

    Lateral :math:`k_p` and tilt :math:`k_c` are the linear model's
    (:func:`rotormbs.linear.joint.contact_annulus_stiffnesses`). The beam nodes of the
    multibody model also move axially and in torsion, so the same bed of contact springs
    gives two more terms: a uniform axial separation :math:`\Delta z` stretches every
    normal spring, :math:`U = \tfrac12 k_f A\,\Delta z^2`; a relative twist
    :math:`\varphi` moves a point at radius :math:`\rho` by :math:`\rho\varphi`
    tangentially, :math:`U = \tfrac12 k_q \iint \rho^2 dS\,\varphi^2
    = \tfrac12 k_q \tfrac{\pi}{2}(R_o^4 - R_i^4)\varphi^2`.
    """
    from ..linear.joint import contact_annulus_stiffnesses

    lateral, tilt = contact_annulus_stiffnesses(joint.k_f, joint.k_q, joint.inner_radius,
                                                joint.outer_radius)
    area = math.pi * (joint.outer_radius**2 - joint.inner_radius**2)
    polar = 0.5 * math.pi * (joint.outer_radius**4 - joint.inner_radius**4)
    return np.diag([joint.k_f * area, lateral, lateral, joint.k_q * polar, tilt, tilt])


def blade_section(row, exu, scale: float = 1.0):
    """Exudyn section of one flap blade (times ``scale`` blades), local x radial,
    y along the chord, z along the shaft axis (the flap direction).

    The model gives A = w t and the flap second moment I = w t^3 / 12; then
    t = sqrt(12 I / A), w = A / t, the lag moment is A w^2 / 12, and Saint-Venant's
    torsion constant of a thin rectangle w t^3 / 3 (1 - 0.63 t / w); shear coefficient 5/6.
    """
    material = row.material
    area, flap = row.area, row.second_moment
    thickness = math.sqrt(12.0 * flap / area)
    width = area / thickness
    lag = area * width**2 / 12.0
    torsion = width * thickness**3 / 3.0 * max(1.0 - 0.63 * thickness / width, 0.1)
    shear = 5.0 / 6.0 * material.G * area
    data = exu.BeamSection()
    # Strains (axial, shear y, shear z, torsion, bending about y, bending about z).
    data.stiffnessMatrix = scale * np.diag([material.E * area, shear, shear,
                                            material.G * torsion, material.E * flap,
                                            material.E * lag])
    data.massPerLength = scale * material.rho * area
    data.inertia = scale * material.rho * np.diag([flap + lag, flap, lag])
    return data


def centrifugal_stretch(row, radius: float, speed: float) -> float:
    r"""Radial displacement (m) at ``radius`` of a blade spinning steadily at ``speed``.

    A uniform bar clamped at :math:`R_h` carries :math:`N(r) = \rho A\Omega^2
    (R_t^2 - r^2)/2`, so :math:`u' = N/(EA)` and

    .. math:: u(r) = \frac{\rho\Omega^2}{2E}\Big(R_t^2 (r - R_h) - \frac{r^3 - R_h^3}{3}\Big).

    Blades started at speed begin in this state: an unstretched blade released at
    36,000 rpm rings radially so hard that Newton fails (measured on the pump model).
    """
    material = row.material
    return (material.rho * speed**2 / (2.0 * material.E)
            * (row.tip_radius**2 * (radius - row.root_radius)
               - (radius**3 - row.root_radius**3) / 3.0))


def blade_groups(row) -> int:
    """Number of beams a row is modelled with: its groups (every blade if none)."""
    return row.groups or row.blades


def _add_blade_row(mbs, exu, ut, row, turbo_node: int, options, initial_speed: float):
    """One beam per circumferential group (its blades' section summed), clamped to the
    turbo node at the root radius; returns (root node, tip node) of each group beam."""
    groups = blade_groups(row)
    scale = row.blades / groups
    section = blade_section(row, exu, scale)
    n_elements = row.elements * int(options.blade_subdivisions)
    h = row.length / n_elements
    hub = mbs.AddObject(ut.ObjectRigidBody(nodeNumber=turbo_node, mass=0.0, inertia=[0.0] * 6))
    turbo_frame = np.asarray(_axis_rotation(ut))
    ends = []
    for g in range(groups):
        phi = row.first_angle_deg + 360.0 * g / groups
        frame = np.asarray(ut.RotationMatrixZ(math.radians(phi)))  # x radial, z axial
        euler0 = list(ut.RotationMatrix2EulerParameters(frame))
        euler_rate = list(ut.AngularVelocity2EulerParameters_t([0.0, 0.0, initial_speed],
                                                               euler0))
        radial = frame[:, 0]
        nodes = []
        for k in range(n_elements + 1):
            r = row.root_radius + k * h
            stretch = centrifugal_stretch(row, r, initial_speed)
            velocity = initial_speed * (r + stretch) * frame[:, 1]
            nodes.append(mbs.AddNode(ut.NodeRigidBodyEP(
                referenceCoordinates=list(r * radial + [0.0, 0.0, row.position]) + euler0,
                initialCoordinates=list(stretch * radial) + [0.0] * 4,
                initialVelocities=list(velocity) + euler_rate)))
        for k in range(n_elements):
            mbs.AddObject(ut.ObjectBeamGeometricallyExact(
                nodeNumbers=[nodes[k], nodes[k + 1]], length=h, sectionData=section))
        # the joint frame at the root: the blade's reference frame seen from the turbo node
        root = mbs.AddMarker(ut.MarkerBodyRigid(bodyNumber=hub, localHT=exu.HT(
            rotation=turbo_frame.T @ frame,
            translation=_local_offset(row.root_radius, phi))))
        mbs.AddObject(ut.GenericJoint(
            markerNumbers=[root, mbs.AddMarker(ut.MarkerNodeRigid(nodeNumber=nodes[0]))],
            constrainedAxes=[1] * 6))
        ends.append((nodes[0], nodes[-1]))
    return ends


def _amb_filter(mbs, ut, law, node_marker, ground, z: float) -> int:
    r"""Derivative roll-off of an AMB as a Maxwell element (exact for the linear law).

    The filtered derivative force :math:`k_i K_d\, s x/(1 + s\tau)` is that of a spring
    :math:`k_m = k_i K_d/\tau` in series with a damper :math:`c = k_i K_d`: the point u
    between them obeys :math:`c\dot u = k_m (x - u)`, i.e. :math:`\tau\dot u = x - u`, the
    linear model's filter state. The point carries a small mass
    :math:`m = 10^{-4}\tau c` (it must have one): its own pole :math:`-c/m` lies 1e4
    times beyond the filter's, and it moves the filter pole by a relative 1e-4.
    Returns the spring connector (its force is the branch's force on the rotor).
    """
    c = law.current_gain * law.kd
    tau = law.derivative_filter_time_constant
    point = mbs.AddNode(ut.NodePoint2D(referenceCoordinates=[0.0, 0.0]))
    mbs.AddObject(ut.ObjectMassPoint2D(nodeNumber=point, mass=1e-4 * tau * c))
    point_marker = mbs.AddMarker(ut.MarkerNodePosition(nodeNumber=point))
    branch = mbs.AddObject(ut.ObjectConnectorCartesianSpringDamper(
        markerNumbers=[point_marker, node_marker], stiffness=[c / tau, c / tau, 0.0],
        damping=[0.0, 0.0, 0.0], offset=[0.0, 0.0, z]))
    ground_marker = mbs.AddMarker(ut.MarkerBodyPosition(bodyNumber=ground,
                                                        localPosition=[0.0, 0.0, 0.0]))
    mbs.AddObject(ut.ObjectConnectorCartesianSpringDamper(
        markerNumbers=[ground_marker, point_marker], stiffness=[0.0, 0.0, 0.0],
        damping=[c, c, 0.0]))
    return branch


def _saturated_amb(mbs, exu, ut, law, rotor_node: int, z: float) -> int:
    r"""An AMB whose control current saturates at ``law.saturation_current``.

    The force on the rotor, per axis, is :math:`f = -k_s x - k_i\,\mathrm{sat}(K_p x +
    K_d w)`, with :math:`w = \dot x` or, with a derivative filter, :math:`w = (x - u)/	au`,
    :math:`	au\dot u = x - u` (the filter acts on the sensor signal, before the
    amplifier saturates). An ``ObjectGenericODE2`` over a point P joined to the rotor node
    (a ``SphericalJoint``) and the filter point u carries the law as a force user function
    with its exact (piecewise constant) Jacobian, so Newton converges as for a linear law;
    the filter point obeys :math:`c\dot u = k_m (x - u)` as in :func:`_amb_filter`.
    Returns the object; its ``Force`` output on P is the bearing force (k x convention).
    """
    k_s, k_i = law.position_stiffness, law.current_gain
    kp, kd, limit = law.kp, law.kd, law.saturation_current
    tau = law.derivative_filter_time_constant
    filtered = tau > 0.0
    c = k_i * kd
    k_m = c / tau if filtered else 0.0
    point = mbs.AddNode(ut.NodePoint(referenceCoordinates=[0.0, 0.0, z]))
    nodes = [point]
    masses = [1e-6] * 3
    if filtered:
        nodes.append(mbs.AddNode(ut.NodePoint2D(referenceCoordinates=[0.0, 0.0])))
        masses += [1e-4 * tau * c] * 2
    n = len(masses)

    def current(q, q_t, axis):
        x = q[axis]
        w = (x - q[3 + axis]) / tau if filtered else q_t[axis]
        return kp * x + kd * w

    def force(mbs_, t, item, q, q_t):
        f = np.zeros(n)
        for axis in (0, 1):
            f[axis] = -k_s * q[axis] - k_i * min(max(current(q, q_t, axis), -limit), limit)
            if filtered:
                f[3 + axis] = k_m * (q[axis] - q[3 + axis]) - c * q_t[3 + axis]
        return f

    def jacobian(mbs_, t, item, q, q_t, f_q, f_v):
        # -d(force)/dq times f_q, -d(force)/dq_t times f_v
        j = np.zeros((n, n))
        for axis in (0, 1):
            active = float(abs(current(q, q_t, axis)) < limit)
            if filtered:
                u = 3 + axis
                j[axis, axis] = f_q * (k_s + k_i * active * (kp + kd / tau))
                j[axis, u] = -f_q * k_i * active * kd / tau
                j[u, axis] = -f_q * k_m
                j[u, u] = f_q * k_m + f_v * c
            else:
                j[axis, axis] = f_q * (k_s + k_i * active * kp) + f_v * k_i * active * kd
        return j

    law_object = mbs.AddObject(ut.ObjectGenericODE2(
        nodeNumbers=nodes, massMatrix=np.diag(masses), stiffnessMatrix=np.zeros((n, n)),
        dampingMatrix=np.zeros((n, n)), forceUserFunction=force,
        jacobianUserFunction=jacobian))
    mbs.AddObject(ut.SphericalJoint(markerNumbers=[
        mbs.AddMarker(ut.MarkerNodePosition(nodeNumber=rotor_node)),
        mbs.AddMarker(ut.MarkerNodePosition(nodeNumber=point))]))
    return law_object


def _cross_coupled(bearing) -> bool:
    return any(getattr(bearing, k) != 0.0 for k in ("kxy", "kyx", "cxy", "cyx"))


def _build_beam(model: RotorModel, stations, options: MultibodyOptions, initial_speed: float,
                node_sensors: bool) -> MultibodyRotor:
    """The geometrically exact beam variant of :func:`build_multibody`."""
    exu, ut = _exudyn()
    bodies = assemble(model, stations=stations).bodies
    mesh = bodies.bodies[0].mesh
    divisions = int(options.beam_subdivisions)
    system_container = exu.SystemContainer()
    mbs = system_container.AddSystem()
    nodes, beam_z, mesh_nodes = _add_beam_chain(mbs, exu, ut, mesh, divisions, initial_speed)

    unbalance_at: dict[int, list] = {}
    for number, unbalance in enumerate(model.unbalances, start=1):
        node = mesh.node_at(unbalance.position, f"unbalance {number}")
        unbalance_at.setdefault(node, []).append(unbalance)
    _add_disks(mbs, ut, model.disks, mesh, mesh_nodes, "disk", unbalance_at)
    for node, unbalances in unbalance_at.items():
        # no disk here: a point mass m e / r on the shaft surface
        section = next(e.section for e in mesh.elements if e.node in (node, node - 1))
        radius = section.outer_diameter / 2.0
        for u in unbalances:
            mbs.AddObject(ut.ObjectRigidBody(
                nodeNumber=mesh_nodes[node], mass=u.mass_eccentricity / radius,
                inertia=[0.0] * 6, centerOfMass=_local_offset(radius, u.phase_deg)))

    ground = mbs.AddObject(ut.ObjectGround())
    rotor = MultibodyRotor(model=model, system_container=system_container, mbs=mbs,
                           nodes=nodes, nodes_z=beam_z, drive=-1,
                           polar_inertia=rotor_polar_inertia(model))

    if model.turbo is not None:
        turbo_mesh = bodies.body(model.turbo.name).mesh
        _, turbo_z, turbo_nodes = _add_beam_chain(mbs, exu, ut, turbo_mesh, divisions,
                                                  initial_speed)
        rotor.turbo_nodes = turbo_nodes
        rotor.turbo_nodes_z = np.asarray(turbo_mesh.nodes_z)
        _add_disks(mbs, ut, model.turbo.disks, turbo_mesh, turbo_nodes, "turbo disk")
        for number, joint in enumerate(model.joints, start=1):
            shaft_node = mesh_nodes[mesh.node_at(joint.shaft_position, f"joint {number}")]
            turbo_node = turbo_nodes[turbo_mesh.node_at(joint.turbo_position,
                                                        f"joint {number}")]
            # The shaft's cross-section carried rigidly to the contact plane, as in the
            # linear model (assembly._joint_transformation).
            shaft_marker = _rigid_link(mbs, ut, shaft_node,
                                       joint.turbo_position - joint.shaft_position)
            mbs.AddObject(ut.RigidBodySpringDamper(
                markerNumbers=[shaft_marker, mbs.AddMarker(ut.MarkerNodeRigid(
                    nodeNumber=turbo_node))],
                stiffness=joint_connector_stiffness(joint), damping=np.zeros((6, 6))))
        for number, row in enumerate(model.blade_rows, start=1):
            node = turbo_nodes[turbo_mesh.node_at(row.position, f"blade row {number}")]
            ends = _add_blade_row(mbs, exu, ut, row, node, options, initial_speed)
            root, tip = ends[0]
            label = row.name or f"blade row {number}"
            rotor.blade_sensors.append((label, *(mbs.AddSensor(ut.SensorNode(
                nodeNumber=n, outputVariableType=exu.OutputVariableType.Displacement,
                storeInternal=True)) for n in (root, tip))))

    lateral = [max(b.stiffness_matrix[0][0], b.stiffness_matrix[1][1]) for b in model.bearings]
    axial = options.axial_stiffness or 10.0 * max(lateral + [1e6])
    axial_done = False
    for number, bearing in enumerate(model.bearings, start=1):
        node = mesh.node_at(bearing.position, f"bearing {number}")
        label = bearing.name or f"bearing {number}"
        if bearing.type == "rigid":
            for coordinate in (0, 1):
                ground_marker = mbs.AddMarker(ut.MarkerNodeCoordinate(
                    nodeNumber=mbs.AddNode(ut.NodePointGround(referenceCoordinates=[0, 0, 0])),
                    coordinate=coordinate))
                node_marker = mbs.AddMarker(ut.MarkerNodeCoordinate(nodeNumber=mesh_nodes[node],
                                                                    coordinate=coordinate))
                mbs.AddObject(ut.ObjectConnectorCoordinate(markerNumbers=[ground_marker,
                                                                          node_marker]))
            continue
        k, c = bearing.stiffness_matrix, bearing.damping_matrix
        k_axial = 0.0 if axial_done else axial
        c_axial = 0.0 if axial_done else 2.0 * 0.1 * math.sqrt(axial * _rotor_mass(model))
        axial_done = True
        z = float(mesh.nodes_z[node])
        saturated = bearing.amb is not None and bearing.amb.saturation_current is not None
        if saturated:
            # the law (and its spring terms kxx, kyy, cxx, cyy, if any, below) by itself
            law = bearing.amb
            k = ((k[0][0] - law.equivalent_stiffness, 0.0),
                 (0.0, k[1][1] - law.equivalent_stiffness))
            if law.derivative_filter_time_constant == 0.0:
                c = ((c[0][0] - law.equivalent_damping, 0.0),
                     (0.0, c[1][1] - law.equivalent_damping))
        if _cross_coupled(bearing):
            # Full 2x2 matrices: a RigidBodySpringDamper measures the displacement in the
            # ground frame (rotations unsprung), f = -K d on the rotor.
            stiffness, damping = np.zeros((6, 6)), np.zeros((6, 6))
            stiffness[:2, :2], damping[:2, :2] = k, c
            stiffness[2, 2], damping[2, 2] = k_axial, c_axial
            connector = mbs.AddObject(ut.RigidBodySpringDamper(
                markerNumbers=[mbs.AddMarker(ut.MarkerBodyRigid(
                    bodyNumber=ground, localPosition=[0.0, 0.0, z])),
                    mbs.AddMarker(ut.MarkerNodeRigid(nodeNumber=mesh_nodes[node]))],
                stiffness=stiffness, damping=damping))
        else:
            ground_marker = mbs.AddMarker(ut.MarkerBodyPosition(
                bodyNumber=ground, localPosition=[0.0, 0.0, z]))
            node_marker = mbs.AddMarker(ut.MarkerNodePosition(nodeNumber=mesh_nodes[node]))
            connector = mbs.AddObject(ut.ObjectConnectorCartesianSpringDamper(
                markerNumbers=[ground_marker, node_marker],
                stiffness=[k[0][0], k[1][1], k_axial], damping=[c[0][0], c[1][1], c_axial]))
        force = (exu.OutputVariableType.ForceLocal if _cross_coupled(bearing)
                 else exu.OutputVariableType.Force)
        sensors = [mbs.AddSensor(ut.SensorObject(objectNumber=connector,
                                                 outputVariableType=force,
                                                 storeInternal=True))]
        if saturated:
            sensors.append(mbs.AddSensor(ut.SensorBody(
                bodyNumber=_saturated_amb(mbs, exu, ut, bearing.amb, mesh_nodes[node], z),
                outputVariableType=exu.OutputVariableType.Force, storeInternal=True)))
        elif bearing.amb is not None and bearing.amb.derivative_filter_time_constant > 0.0:
            branch = _amb_filter(mbs, ut, bearing.amb, mbs.AddMarker(ut.MarkerNodePosition(
                nodeNumber=mesh_nodes[node])), ground, z)
            sensors.append(mbs.AddSensor(ut.SensorObject(
                objectNumber=branch, outputVariableType=exu.OutputVariableType.Force,
                storeInternal=True)))
        rotor.bearing_sensors.append((label, *sensors))

    # Drive: joint frame z = global z at the ground and = the node's local x (shaft axis).
    stiffness, damping = drive_constants(rotor.polar_inertia, options)
    ground_rigid = mbs.AddMarker(ut.MarkerBodyRigid(bodyNumber=ground, localPosition=[0, 0, 0]))
    node_rigid = mbs.AddMarker(ut.MarkerNodeRigid(nodeNumber=nodes[0]))
    turns = mbs.AddNode(ut.NodeGenericData(numberOfDataCoordinates=1, initialCoordinates=[0]))
    import warnings

    with warnings.catch_warnings():
        # rotationMarker1 is deprecated in favour of a marker localHT, which MarkerNodeRigid
        # does not offer in 1.13; the parameter still works there.
        warnings.simplefilter("ignore", DeprecationWarning)
        rotor.drive = mbs.AddObject(ut.ObjectConnectorTorsionalSpringDamper(
            markerNumbers=[ground_rigid, node_rigid], nodeNumber=turns, stiffness=stiffness,
            damping=damping, rotationMarker1=ut.RotationMatrixY(math.pi / 2),
            offset=0.0, velocityOffset=initial_speed))

    recorded = sorted(set(model_stations(model)) | {float(s) for s in stations})
    for z in recorded:
        node = mesh.node_at(z)
        rotor.station_nodes[z] = mesh_nodes[node]
        rotor.station_markers[z] = mbs.AddMarker(ut.MarkerNodePosition(
            nodeNumber=mesh_nodes[node]))
        rotor.station_sensors[z] = mbs.AddSensor(ut.SensorNode(
            nodeNumber=mesh_nodes[node], outputVariableType=exu.OutputVariableType.Displacement,
            storeInternal=True))
    rotor.speed_sensor = mbs.AddSensor(ut.SensorNode(
        nodeNumber=nodes[-1], outputVariableType=exu.OutputVariableType.AngularVelocity,
        storeInternal=True))
    if node_sensors:
        rotor.node_sensors = [mbs.AddSensor(ut.SensorNode(
            nodeNumber=n, outputVariableType=exu.OutputVariableType.Displacement,
            storeInternal=True)) for n in nodes]
    return rotor


def _rotor_mass(model: RotorModel) -> float:
    """Mass of the whole rotor (kg): shaft, disks, turbo with its disks, blade rows."""
    sections, disks = _rotor_parts(model)
    return (sum(s.material.rho * s.area * s.length for s in sections)
            + sum(d.mass for d in disks) + sum(row.mass for row in model.blade_rows))


# ------------------------------------------------------------------ FFRF shaft
def _disk_points(disk, offset_xy) -> tuple[np.ndarray, np.ndarray]:
    """Eight point masses with the disk's mass, Ip and Id about its centre (mesh frame).

    Two squares of radius rho = sqrt(Ip / m) in the planes z0 +- h, h = sqrt((Id - Ip/2)/m):
    any regular polygon has an isotropic second moment, so each square gives
    sum m_k (x_k^2 + y_k^2) = m rho^2 = Ip and sum m_k (y_k^2 + z_k^2) = m rho^2 / 2 + m h^2
    = Id, with no product of inertia. ``offset_xy`` (m) moves all of them (unbalance).
    """
    rho = math.sqrt(disk.Ip / disk.mass)
    h = math.sqrt(max(disk.Id / disk.mass - 0.5 * rho**2, 0.0))
    angles = 0.5 * math.pi * np.arange(4)
    ring = np.column_stack([rho * np.cos(angles), rho * np.sin(angles), np.zeros(4)])
    points = np.concatenate([ring + [offset_xy[0], offset_xy[1], disk.position + h],
                             ring + [offset_xy[0], offset_xy[1], disk.position - h]])
    return points, np.full(8, disk.mass / 8.0)


def _innermost_ring(mesh, z: float) -> float:
    """Nominal radius (m) of the smallest ring with nodes in the plane at ``z``."""
    from ..solid import nodes_in_plane

    rings = mesh.node_ring[nodes_in_plane(mesh, z)]
    return float(mesh.ring_radii[rings[rings >= 0].min()])


def _section_at(model: RotorModel, z: float):
    """The shaft section containing ``z`` (the thicker one at a section boundary)."""
    found = []
    start = 0.0
    tolerance = 1e-9 * max(model.length, 1.0)
    for section in model.shaft:
        if start - tolerance <= z <= start + section.length + tolerance:
            found.append(section)
        start += section.length
    return max(found, key=lambda s: s.outer_diameter)


def _build_ffrf(model: RotorModel, stations, options: MultibodyOptions, initial_speed: float,
                node_sensors: bool) -> MultibodyRotor:
    """The FFRF shaft variant of :func:`build_multibody` (see the module docstring)."""
    exu, ut = _exudyn()
    from ..solid import SolidMaterial, assemble_solid, revolved_hex_mesh, rim_node_subset
    from . import ffrf

    if model.turbo is not None:
        raise ModelError("multibody model: turbo: a turbo body is not supported yet with "
                         "shaft = 'ffrf'; use shaft = 'beam'")
    for number, disk in enumerate(model.disks, start=1):
        if 2.0 * disk.Id < disk.Ip * (1.0 - 1e-9):
            raise ModelError(f"multibody model: disk {number}: Id {disk.Id:g} kg m^2 below "
                             f"Ip / 2 = {disk.Ip / 2:g} kg m^2 is not a rigid body's inertia")
    segments, materials = [], []
    z = 0.0
    for section in model.shaft:
        segments.append((z, z + section.length, section.inner_diameter / 2.0,
                         section.outer_diameter / 2.0))
        materials.append(SolidMaterial(section.material.E, section.material.poisson_ratio,
                                       section.material.rho))
        z += section.length
    # Interfaces (rigid RBE2 rings, each with six static modes): where forces and masses
    # act. The reference interface, which the floating frame carries and whose rotation is
    # therefore exact, is the plane of the disk with the largest polar inertia (else the
    # first bearing): the elastic field is linear, and a disk tilted elastically relative
    # to the frame misses the centrifugal term Ip Omega^2 / 2 of its tilt (measured on the
    # Jeffcott rotor with the frame at a bearing: the orbit +6 % at 150 rad/s).
    heaviest = sorted(model.disks, key=lambda d: -d.Ip)[:1]
    planes = []
    for position in [d.position for d in heaviest] + [b.position for b in model.bearings] + [
            d.position for d in model.disks] + [u.position for u in model.unbalances]:
        if not any(abs(position - p) <= 1e-9 * max(model.length, 1.0) for p in planes):
            planes.append(float(position))
    if not planes:
        planes = [0.0]
    recorded = sorted(set(model_stations(model)) | {float(s) for s in stations})
    element_size = options.ffrf_axial_element_size or model.length / 120.0
    mesh = revolved_hex_mesh(segments, materials, axial_element_size=element_size,
                             circumferential_divisions=options.ffrf_circumferential_divisions,
                             axial_planes=sorted(set(planes) | set(recorded)))
    matrices = assemble_solid(mesh)

    def plane_index(position):
        return int(np.argmin(np.abs(np.array(planes) - position)))

    # A disk passes moments to the shaft: its interface is the whole node plane (plane
    # sections stay plane, as at the beam model's node). A small rigid ring there makes a
    # local compliance that grows under mesh refinement (Friswell pair 3: -0.6 % with
    # N = 8, -1.2 % with N = 16). Bearings and unbalances pass forces only: the innermost
    # ring, which stiffens the body least.
    disk_planes = {plane_index(d.position) for d in model.disks}
    radii = [None if i in disk_planes else _innermost_ring(mesh, p)
             for i, p in enumerate(planes)]

    unbalance_at: dict[int, list] = {}
    for unbalance in model.unbalances:
        unbalance_at.setdefault(plane_index(unbalance.position), []).append(unbalance)
    attached = []
    for disk in model.disks:
        index = plane_index(disk.position)
        offset = np.zeros(2)
        for u in unbalance_at.pop(index, []):
            phase = math.radians(u.phase_deg)
            offset += u.mass_eccentricity / disk.mass * np.array([math.cos(phase),
                                                                  math.sin(phase)])
        points, masses = _disk_points(disk, offset)
        attached.append((index, points, masses))
    for index, unbalances in unbalance_at.items():
        # As in the beam model: a point mass m e / r at the shaft's outer radius r.
        radius = _section_at(model, planes[index]).outer_diameter / 2.0
        for u in unbalances:
            phase = math.radians(u.phase_deg)
            attached.append((index, [[radius * math.cos(phase), radius * math.sin(phase),
                                      planes[index]]], [u.mass_eccentricity / radius]))
    reduced = ffrf.reduce_shaft(mesh, matrices, planes, options.ffrf_eigenmodes,
                                interface_radius=radii, attached_masses=attached)

    system_container = exu.SystemContainer()
    mbs = system_container.AddSystem()
    body = ffrf.add_flexible_body(mbs, reduced, angular_velocity=(0.0, 0.0, initial_speed),
                                  stiffness_proportional_damping=options.ffrf_stiffness_damping)
    rotor = MultibodyRotor(model=model, system_container=system_container, mbs=mbs,
                           nodes=[body.reference_node], nodes_z=np.asarray(mesh.axial_positions),
                           drive=-1, polar_inertia=rotor_polar_inertia(model), shaft="ffrf",
                           flexible_body=body)
    ground = ffrf._ground(mbs)

    def ring_marker(position, rigid=False):
        subset = [int(n) for n in rim_node_subset(mesh, position, _innermost_ring(mesh,
                                                                                  position), 4)]
        kind = ut.MarkerSuperElementRigid if rigid else ut.MarkerSuperElementPosition
        extra = {"offset": [0.0, 0.0, 0.0]} if rigid else {}
        return mbs.AddMarker(kind(bodyNumber=body.body, meshNodeNumbers=subset,
                                  weightingFactors=[0.25] * 4, **extra))

    lateral = [max(b.stiffness_matrix[0][0], b.stiffness_matrix[1][1]) for b in model.bearings]
    axial = options.axial_stiffness or 10.0 * max(lateral + [1e6])
    axial_done = False
    for number, bearing in enumerate(model.bearings, start=1):
        label = bearing.name or f"bearing {number}"
        ground_marker = mbs.AddMarker(ut.MarkerBodyRigid(
            bodyNumber=ground, localPosition=[0.0, 0.0, float(bearing.position)]))
        if bearing.type == "rigid":
            mbs.AddObject(ut.ObjectJointGeneric(
                markerNumbers=[ground_marker, ring_marker(bearing.position, rigid=True)],
                constrainedAxes=[1, 1, 0, 0, 0, 0]))
            continue
        k, c = bearing.stiffness_matrix, bearing.damping_matrix
        k_axial = 0.0 if axial_done else axial
        c_axial = 0.0 if axial_done else 2.0 * 0.1 * math.sqrt(axial * _rotor_mass(model))
        axial_done = True
        connector = mbs.AddObject(ut.ObjectConnectorCartesianSpringDamper(
            markerNumbers=[ground_marker, ring_marker(bearing.position)],
            stiffness=[k[0][0], k[1][1], k_axial], damping=[c[0][0], c[1][1], c_axial]))
        rotor.bearing_sensors.append((label, mbs.AddSensor(ut.SensorObject(
            objectNumber=connector, outputVariableType=exu.OutputVariableType.Force,
            storeInternal=True))))

    # Drive on the floating frame (the reference interface); its z is the shaft axis.
    stiffness, damping = drive_constants(rotor.polar_inertia, options)
    turns = mbs.AddNode(ut.NodeGenericData(numberOfDataCoordinates=1, initialCoordinates=[0]))
    rotor.drive = mbs.AddObject(ut.ObjectConnectorTorsionalSpringDamper(
        markerNumbers=[mbs.AddMarker(ut.MarkerBodyRigid(bodyNumber=ground,
                                                        localPosition=[0, 0, 0])),
                       mbs.AddMarker(ut.MarkerNodeRigid(nodeNumber=body.reference_node))],
        nodeNumber=turns, stiffness=stiffness, damping=damping, offset=0.0,
        velocityOffset=initial_speed))

    # The mean of four nodes of a ring is the section centre (the mesh is mirror-symmetric),
    # so the marker's position is (x, y) displacement of the shaft centre.
    for z in recorded:
        rotor.station_markers[z] = ring_marker(z)
        rotor.station_sensors[z] = mbs.AddSensor(ut.SensorMarker(
            markerNumber=rotor.station_markers[z],
            outputVariableType=exu.OutputVariableType.Position, storeInternal=True))
    rotor.speed_sensor = mbs.AddSensor(ut.SensorNode(
        nodeNumber=body.reference_node, outputVariableType=exu.OutputVariableType.AngularVelocity,
        storeInternal=True))
    if node_sensors:
        rotor.node_sensors = [mbs.AddSensor(ut.SensorMarker(
            markerNumber=ring_marker(z), outputVariableType=exu.OutputVariableType.Position,
            storeInternal=True)) for z in mesh.axial_positions]
    return rotor
