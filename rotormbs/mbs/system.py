r"""A rotor model file as an Exudyn multibody system, assembled from its parts.

:func:`build_multibody` turns a :class:`~rotormbs.model.RotorModel` into an Exudyn
``MainSystem``:

1. the bodies, each in the formulation its options ask for
   (:class:`~rotormbs.mbs.options.MultibodyOptions` ``shaft`` and ``turbo``): geometrically
   exact beams on the linear model's nodes (:mod:`rotormbs.mbs.bodies.beam`) or a reduced
   flexible body on a floating frame (:mod:`rotormbs.mbs.bodies.ffrf`), with their rigid
   masses (disks, unbalances);
2. the bolted joints between shaft and turbo and the blade rows on the turbo
   (:mod:`rotormbs.mbs.connectors`, :mod:`rotormbs.mbs.blades`);
3. the bearings, with the axial spring at the first flexible one (journal bearings:
   :mod:`rotormbs.mbs.journal`), and the touchdown bearings (:mod:`rotormbs.mbs.touchdown`);
4. the drive (:mod:`rotormbs.mbs.drive`), the sensors, and gravity (the model's vector
   as a mass-proportional load on every body, if it is not zero).

Steps 2-4 use only the body interface of :mod:`rotormbs.mbs.bodies`, so every connector
works on both formulations. Both formulations take their stations from the linear
model's mesher (:func:`rotormbs.linear.assembly.model_mesh`), never its matrices.
``docs/multibody.md`` says which formulation to use when, with measured accuracy and cost.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import partial

import numpy as np

from ..linear.assembly import model_mesh, model_stations
from ..model import RotorModel
from .blades import add_blade_row
from .bodies import outer_radius_at, rigid_masses, rotor_mass, rotor_polar_inertia
from .connectors import BearingSensors, SpeedTableBearing, add_bearing, add_bolted_joint
from .drive import add_drive, drive_constants
from .journal import JournalHandles, add_journal_bearing, applied_loads
from .options import MultibodyOptions, resolved_options
from .touchdown import TouchdownHandles, add_touchdown_bearing

__all__ = ["MultibodyRotor", "add_gravity", "build_multibody", "natural_frequencies_at_rest"]


@dataclass(eq=False)
class MultibodyRotor:
    """An assembled Exudyn system and the handles a run needs.

    Attributes
    ----------
    model, options
        What it was built from.
    system_container, mbs
        Exudyn's system container and main system.
    bodies
        The rotor bodies by name (``"shaft"``, the turbo's name).
    ground
        The ground object.
    drive
        The drive connector (:func:`rotormbs.mbs.drive.follow_profile` sets it).
    polar_inertia
        The whole rotor's polar moment of inertia (kg m^2).
    station_sensors, station_markers
        Per recorded shaft station (m): its displacement sensor and position marker.
    bearing_sensors
        Force sensors of every flexible bearing.
    speed_sensor
        The shaft's angular velocity (column 3: about z, rad/s).
    node_sensors, nodes_z
        Displacement sensors along the shaft and their stations (m), if asked for.
    turbo_node_sensors, turbo_nodes_z
        The same along the turbo (none without a turbo).
    node_rotation_sensors, turbo_node_rotation_sensors
        Rotation sensors at the same nodes of a beam shaft and a beam turbo
        (``rotation_sensors`` of :mod:`rotormbs.mbs.bodies`; none on an FFRF body).
    blade_sensors
        Per blade row: label, root node sensor and tip node sensor of its first group.
    blade_group_sensors
        With the node sensors, every group's: (row index, group index, root node sensor,
        tip node sensor), rows in model order, groups at their angles
        (:func:`~rotormbs.mbs.blades.add_blade_row`); the first group's are those of
        ``blade_sensors``.
    blade_rows_nodes
        Per blade row, the (root node, tip node) of every group's beam, nodes numbered
        consecutively from root to tip (:func:`~rotormbs.mbs.blades.add_blade_row`).
    touchdown
        The touchdown bearings' items (:class:`~rotormbs.mbs.touchdown.TouchdownHandles`).
    journals
        The journal bearings' items (:class:`~rotormbs.mbs.journal.JournalHandles`).
    speed_tables
        The connectors of the bearings with speed tables
        (:class:`~rotormbs.mbs.connectors.SpeedTableBearing`; :meth:`follow_spin`).
    """

    model: RotorModel
    options: MultibodyOptions
    system_container: object
    mbs: object
    bodies: dict
    ground: int
    drive: int = -1
    polar_inertia: float = 0.0
    station_sensors: dict[float, int] = field(default_factory=dict)
    station_markers: dict[float, int] = field(default_factory=dict)
    bearing_sensors: list[BearingSensors] = field(default_factory=list)
    speed_sensor: int = -1
    node_sensors: list[int] = field(default_factory=list)
    nodes_z: np.ndarray = field(default_factory=lambda: np.zeros(0))
    turbo_node_sensors: list[int] = field(default_factory=list)
    turbo_nodes_z: np.ndarray = field(default_factory=lambda: np.zeros(0))
    node_rotation_sensors: list[int] = field(default_factory=list)
    turbo_node_rotation_sensors: list[int] = field(default_factory=list)
    blade_sensors: list[tuple[str, int, int]] = field(default_factory=list)
    blade_group_sensors: list[tuple[int, int, int, int]] = field(default_factory=list)
    blade_rows_nodes: list[list[tuple[int, int]]] = field(default_factory=list)
    touchdown: list[TouchdownHandles] = field(default_factory=list)
    journals: list[JournalHandles] = field(default_factory=list)
    speed_tables: list[SpeedTableBearing] = field(default_factory=list)
    _spin_history: list[tuple[float, float]] = field(default_factory=list, repr=False)

    @property
    def shaft(self) -> str:
        """Formulation of the shaft body."""
        return self.bodies["shaft"].formulation

    @property
    def has_lie_group_nodes(self) -> bool:
        """Whether any node is a ``NodeRigidBodyRotVecLG`` (geometrically exact beams on
        ``beam_nodes="lie_group"``: a beam shaft, a beam turbo or blade rows); an FFRF
        rotor without beams has none whatever ``beam_nodes`` says."""
        if self.options.beam_nodes != "lie_group":
            return False
        return bool(self.blade_rows_nodes) or any(
            body.formulation == "beam" for body in self.bodies.values())

    def set_bearing_speed(self, speed: float) -> None:
        """Set the speed tables' coefficients at ``speed`` (rad/s)."""
        for table in self.speed_tables:
            table.set_speed(self.mbs, speed)

    def follow_spin(self, t: float) -> None:
        r"""Set the speed tables' coefficients at the shaft's spin at time ``t`` (s), the
        end of the coming step; called before every step of a run.

        The spin is the measured one, not the profile's: the table belongs to the
        journal's speed, and a torque drive lags a ramp, a rotor dropped with its drive off
        spins down while the profile stays (with the speed drive the two differ by the
        drive's tracking error only). Before a step only its start is known, so the spin
        is extrapolated linearly from the last two step starts,
        :math:`\omega(t) \approx \omega_n + (\omega_n - \omega_{n-1})(t - t_n)/(t_n -
        t_{n-1})`: the coefficients then lag the speed by :math:`O(\ddot\omega h^2)`
        instead of :math:`\dot\omega h` (``docs/journal_bearings.md`` gives the orbit
        errors against a force evaluated at the spin inside Newton's loop)."""
        if not self.speed_tables:
            return
        import exudyn as exu

        # before a step, the current state is its start; the current time is already t
        now = float(self.mbs.systemData.GetTime(exu.ConfigurationType.StartOfStep))
        spin = float(self.mbs.GetSensorValues(self.speed_sensor)[2])
        history = self._spin_history
        if not history or now > history[-1][0]:
            history = self._spin_history = [*history[-1:], (now, spin)]
        speed = spin
        if len(history) == 2 and history[1][0] == now:
            (before, spin_before), _ = history
            speed = spin + (spin - spin_before) * (t - now) / (now - before)
        self.set_bearing_speed(speed)

    def add_lateral_load(self, station: float) -> int:
        """A force load (N, global axes) at a recorded shaft station (m), zero until set
        with ``mbs.SetLoadParameter(load, "loadVector", ...)``."""
        import exudyn.utilities as ut

        return self.mbs.AddLoad(ut.LoadForceVector(markerNumber=self.station_markers[station],
                                                   loadVector=[0.0, 0.0, 0.0]))


def _body(mbs, name: str, sections, start: float, mesh, masses, interfaces, stations,
          options: MultibodyOptions, initial_speed: float):
    if options.formulation(name) == "ffrf":
        from .bodies.ffrf import FFRFBody

        return FFRFBody(mbs, name, sections, start, masses, interfaces, stations, options,
                        initial_speed)
    from .bodies.beam import BeamBody

    return BeamBody(mbs, name, mesh, masses, options.beam_subdivisions, initial_speed,
                    options.beam_nodes)


def build_multibody(
    model: RotorModel,
    stations: tuple[float, ...] = (),
    options: MultibodyOptions | None = None,
    initial_speed: float = 0.0,
    node_sensors: bool = False,
) -> MultibodyRotor:
    """Build the Exudyn system of ``model``.

    Parameters
    ----------
    model
        The rotor.
    stations
        Shaft positions (m) whose displacements are recorded (disks, bearings,
        unbalances and joints always are).
    options
        Formulation choices.
    initial_speed
        Spin (rad/s) of every body at t = 0.
    node_sensors
        Also record the displacement along the whole shaft and turbo, and the rotation
        at the nodes of beam bodies (for animations and the ParaView series).
    """
    import exudyn as exu
    import exudyn.utilities as ut

    options = resolved_options(options, model)
    touchdown_shaft = [t.position for t in model.touchdown_bearings if t.body == "shaft"]
    recorded = sorted(set(model_stations(model)) | {float(s) for s in stations}
                      | set(touchdown_shaft))
    meshes = model_mesh(model, recorded + [(t.body, t.position) for t in
                                           model.touchdown_bearings if t.body != "shaft"])
    system_container = exu.SystemContainer()
    mbs = system_container.AddSystem()

    shaft_masses = rigid_masses(model.disks, model.unbalances,
                                partial(outer_radius_at, model.shaft, 0.0), model.length)
    # An FFRF shaft carries the joint's contact plane itself (its points are interface
    # points there); a beam shaft carries it rigidly from the joint's shaft node.
    joint_plane = "turbo_position" if options.shaft == "ffrf" else "shaft_position"
    shaft_interfaces = ([(b.position, False) for b in model.bearings]
                        + [(z, False) for z in touchdown_shaft]
                        + [(getattr(j, joint_plane), True) for j in model.joints])
    shaft = _body(mbs, "shaft", model.shaft, 0.0, meshes.body("shaft").mesh, shaft_masses,
                  shaft_interfaces, recorded, options, initial_speed)
    ground = mbs.AddObject(ut.ObjectGround())
    rotor = MultibodyRotor(model=model, options=options, system_container=system_container,
                           mbs=mbs, bodies={"shaft": shaft}, ground=ground,
                           polar_inertia=rotor_polar_inertia(model))

    blade_ends = rotor.blade_rows_nodes  # per row, (root node, tip node) of every group
    if model.turbo is not None:
        turbo_model = model.turbo
        turbo_interfaces = ([(j.turbo_position, True) for j in model.joints]
                            + [(row.position, True) for row in model.blade_rows]
                            + [(t.position, False) for t in model.touchdown_bearings
                               if t.body == turbo_model.name])
        turbo = _body(mbs, turbo_model.name, turbo_model.sections, turbo_model.start,
                      meshes.body(turbo_model.name).mesh,
                      rigid_masses(turbo_model.disks, (), turbo_model.outer_radius_at,
                                   turbo_model.length),
                      turbo_interfaces, (), options, initial_speed)
        rotor.bodies[turbo_model.name] = turbo
        for joint in model.joints:
            add_bolted_joint(mbs, shaft, turbo, joint)
        for number, row in enumerate(model.blade_rows, start=1):
            blade_ends.append(add_blade_row(mbs, row, turbo, options.blade_subdivisions,
                                            initial_speed, options.beam_nodes))
            rotor.blade_sensors.append((row.name or f"blade row {number}", *(
                _displacement_sensor(mbs, n) for n in blade_ends[-1][0])))

    lateral = [max(b.stiffness_matrix[0][0], b.stiffness_matrix[1][1], *(
        b.table.column("kxx") + b.table.column("kyy") if b.table is not None else ()))
        for b in model.bearings]
    axial = options.axial_stiffness or 10.0 * max(lateral + [1e6])
    axial_pending = True
    journal = model.has_journal_bearings
    journal_loads = applied_loads(model) if journal else ()
    for number, bearing in enumerate(model.bearings, start=1):
        carries = axial_pending and bearing.type != "rigid"
        label = bearing.name or f"bearing {number}"
        spring = (axial, 0.2 * np.sqrt(axial * rotor_mass(model))) if carries else (0.0, 0.0)
        if bearing.journal is not None:
            rotor.journals.append(add_journal_bearing(mbs, ground, shaft, bearing, label,
                                                      spring, initial_speed,
                                                      journal_loads[number - 1]))
            sensors = rotor.journals[-1].sensors
        else:
            sensors = add_bearing(mbs, ground, shaft, bearing, label, axial=spring,
                                  speed=initial_speed)
            if sensors is not None and sensors.speed_table is not None:
                rotor.speed_tables.append(sensors.speed_table)
        axial_pending = axial_pending and not carries
        if sensors is not None:
            rotor.bearing_sensors.append(sensors)

    for number, item in enumerate(model.touchdown_bearings, start=1):
        rotor.touchdown.append(add_touchdown_bearing(
            mbs, rotor.bodies[item.body], item, item.name or f"touchdown bearing {number}",
            model.gravity, initial_speed))

    rotor.drive = add_drive(mbs, ground, shaft.spin_marker(),
                            *drive_constants(rotor.polar_inertia, options), initial_speed)
    for z in recorded:
        rotor.station_markers[z] = shaft.position_marker(z)
        rotor.station_sensors[z] = shaft.displacement_sensor(z)
    rotor.speed_sensor = shaft.speed_sensor()
    if node_sensors:
        rotor.node_sensors = shaft.node_sensors()
        rotor.nodes_z = np.asarray(shaft.node_positions)
        rotor.node_rotation_sensors = shaft.rotation_sensors()
        if model.turbo is not None:
            turbo = rotor.bodies[model.turbo.name]
            # an FFRF turbo at the planes of the linear model's nodes, not at every
            # plane of its mesh (121 planes took 8.5 % of the pump's step)
            stations = meshes.body(model.turbo.name).mesh.nodes_z
            rotor.turbo_node_sensors = turbo.node_sensors(stations)
            rotor.turbo_nodes_z = np.asarray(turbo.recorded_positions(stations))
            rotor.turbo_node_rotation_sensors = turbo.rotation_sensors()
        for row, ends in enumerate(blade_ends):
            rotor.blade_group_sensors.append((row, 0, *rotor.blade_sensors[row][1:]))
            rotor.blade_group_sensors += [
                (row, group, *(_displacement_sensor(mbs, n) for n in nodes))
                for group, nodes in enumerate(ends[1:], start=1)]
    if any(model.gravity):
        add_gravity(mbs, model.gravity)
    return rotor


def _displacement_sensor(mbs, node: int) -> int:
    import exudyn as exu
    import exudyn.utilities as ut

    return mbs.AddSensor(ut.SensorNode(
        nodeNumber=node, outputVariableType=exu.OutputVariableType.Displacement,
        storeInternal=True))


#: Exudyn body types that carry the rotor's mass (the connectors' auxiliary points,
#: of 1e-6 kg and less, and the touchdown races, whose law carries their weight, are not).
_MASSIVE_BODIES = ("RigidBody", "BeamGeometricallyExact3D", "FFRFreducedOrder",
                   "ANCFCable", "ANCFBeam", "MassPoint")


def add_gravity(mbs, gravity) -> int:
    """Gravity ``gravity`` (m/s^2, global axes) as a ``LoadMassProportional`` on every body
    that carries the rotor's mass; returns the number of bodies loaded."""
    import exudyn.utilities as ut

    loaded = 0
    for number in range(mbs.systemData.NumberOfObjects()):
        if mbs.GetObject(number)["objectType"] not in _MASSIVE_BODIES:
            continue
        marker = mbs.AddMarker(ut.MarkerBodyMass(bodyNumber=number))
        mbs.AddLoad(ut.LoadMassProportional(markerNumber=marker,
                                            loadVector=[float(g) for g in gravity]))
        loaded += 1
    return loaded


def natural_frequencies_at_rest(model: RotorModel,
                                options: MultibodyOptions | None = None) -> np.ndarray:
    """Undamped natural frequencies (rad/s, ascending) of the multibody system at rest.

    Exudyn linearises the assembled system (``ComputeODE2Eigenvalues``, mass and stiffness
    only; constraints eliminated); at rest the linearisation has no frame mixing, which
    makes it a sound check of the multibody model against the linear one.
    """
    rotor = build_multibody(model, options=options)
    rotor.mbs.Assemble()
    values, _ = rotor.mbs.ComputeODE2Eigenvalues(computeComplexEigenvalues=False,
                                                 useAbsoluteValues=True)
    return np.sort(np.sqrt(np.abs(values)))
