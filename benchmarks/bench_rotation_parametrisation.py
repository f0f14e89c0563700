"""Rotation parametrisation of spinning nodes and generalised-alpha's limits (Exudyn 1.13.6).

    python benchmarks/bench_rotation_parametrisation.py rigid   [--duration 0.01]
    python benchmarks/bench_rotation_parametrisation.py shaft   [--duration 0.01]
    python benchmarks/bench_rotation_parametrisation.py runup   [--duration 3]
                                                               [--steps-per-revolution 40]
    python benchmarks/bench_rotation_parametrisation.py runup-limit [--nodes production Rxyz]
    python benchmarks/bench_rotation_parametrisation.py drop    [--steps-per-revolution 40]

Node types: ``EP`` (``NodeRigidBodyEP``, the package's), ``Rxyz`` (``NodeRigidBodyRxyz``;
Exudyn's Rxyz is A = A0(theta0) A1(theta1) A2(theta2), singular at theta1 = +-pi/2, so
the spin must be the FIRST angle, about global x: every body here lies along global x),
``RotVecLG`` (``NodeRigidBodyRotVecLG``, integrated on the Lie group by generalised-alpha
itself, Exudyn 1.13's default sigma-modified kinematic relations) and ``RotVecLG-BC``
(the same with the original relations of Bruls and Cardona, no tangent operator).

``rigid``: one ``ObjectRigidBody`` (a disk: polar inertia 0.02, diametral 0.01 kg m^2)
spinning freely at 3770 rad/s with a transverse angular velocity of 1e-3 of the spin: the
spin lost in ``duration`` against spectral radius and rotation per step Omega h.

``shaft``: a free uniform steel shaft (1 m, 50 mm, 8 ``ObjectBeamGeometricallyExact``
elements) at 3770 rad/s with a 1e-3 m/s lateral bump at mid-span: spin lost, peak lateral
deflection and divergence; the first free-free bending frequency at rest from a kicked
transient (matrix pencil) against the Timoshenko FE of ``rotormbs.linear``, on every node
type and against the GE elements per linear element; and the production's z-axis shaft on
Rxyz nodes (singular at once).

``runup``: ``models/friswell_runup.toml`` (0 -> 4000 rpm) rebuilt along global x on EP,
Rxyz and RotVecLG-BC nodes (:func:`runup_variant`) against the production build
(``simulate_runup``) and the production build on Lie-group beam nodes
(:func:`lie_group_beams`, "production-LG"): peak orbit at the unbalance. ``runup-limit``:
the same with spectral radius 0.9 against the rotation per step at the top speed.

``drop``: the drop test rotor (``tests/data/drop_rotor.toml``) spinning freely through
``simulate_drop`` on EP and on Lie-group beam nodes: spin and angular momentum lost.

Prints tables (docs/notes/rotation_parametrisation.md); nothing is asserted. CPU: ``rigid``
about 1 s, ``shaft`` 2 min (10 ms) to 8 min (50 ms), ``runup`` about 1 min, ``runup-limit``
about 1 min per node type, ``drop`` a few seconds.
"""

from __future__ import annotations

import argparse
import contextlib
import math
import time
from pathlib import Path

import numpy as np

SPIN = 3770.0
POLAR, DIAMETRAL = 0.02, 0.01
ROTATIONS_PER_STEP = (0.0393, 0.0785, 0.118, 0.157, 0.2, 0.3, 0.45, 0.6, 0.8, 1.2, 2.0)
SPECTRAL_RADII = (0.5, 0.8, 0.9, 1.0)
#: "RotVecLG-BC": RotVecLG nodes with the original kinematic relations of Bruls and Cardona
#: (2010) (``lieGroupSimplifiedKinematicRelations``; Exudyn 1.13's default is the
#: sigma-modified variant) and no tangent operator (which the sparse solver cannot take).
NODE_TYPES = ("EP", "Rxyz", "RotVecLG", "RotVecLG-BC")


def settings(end_time: float, step: float, spectral_radius: float, node_type: str,
             sparse: bool = True):
    from rotormbs.mbs.settings import simulation_settings

    # the run-ups' Newton tolerances for beam rotors (rotormbs.mbs.settings.newton_defaults):
    # with 1e-8 the spinning shaft's residual stalls at 2e-7 (round-off of the growing
    # Rxyz spin angle) and Newton fails; full Newton, so that failures are the integrator's
    sim = simulation_settings(end_time, step, spectral_radius=spectral_radius,
                              relative_tolerance=1e-6, absolute_tolerance=1e-4,
                              modified_newton=False, sparse_solver=sparse)
    sim.timeIntegration.newton.maxIterations = 25
    if node_type == "RotVecLG-BC":
        sim.timeIntegration.generalizedAlpha.lieGroupSimplifiedKinematicRelations = True
        sim.timeIntegration.generalizedAlpha.lieGroupAddTangentOperator = False
    sim.timeIntegration.adaptiveStep = False
    if spectral_radius >= 1.0:
        # Exudyn refuses rho = 1 with index-3 constraints (the EP norm) and index 2 only
        # with Newmark: rho = 1 is run as Newmark's trapezoidal rule (beta 1/4, gamma 1/2),
        # generalised-alpha's undamped limit, with index-2 constraints, on every node type
        sim.timeIntegration.generalizedAlpha.useNewmark = True
        sim.timeIntegration.generalizedAlpha.useIndex2Constraints = True
    return sim


def rigid_node(ut, node_type: str, position, omega_global, roll: float = 0.0):
    """A rigid-body node at ``position`` whose reference frame is the global frame turned
    by ``roll`` (rad) about x, with the angular velocity ``omega_global`` (rad/s; along x
    unless ``roll`` is 0)."""
    position = list(position)
    omega = [float(w) for w in omega_global]
    if roll and (omega[1] or omega[2]):
        raise ValueError("with a roll, the angular velocity must be along x")
    if node_type == "EP":
        ep0 = [math.cos(roll / 2), math.sin(roll / 2), 0.0, 0.0]
        return ut.NodeRigidBodyEP(referenceCoordinates=position + ep0,
                                  initialVelocities=[0.0] * 3 + list(
                                      ut.AngularVelocity2EulerParameters_t(omega, ep0)))
    if node_type == "Rxyz":
        # angles (roll, 0, 0): omega = e_x theta0' + Rx(roll) (e_y theta1' + e_z theta2'),
        # so an angular velocity along x is theta0' alone, and at roll 0 G = I
        return ut.NodeRigidBodyRxyz(referenceCoordinates=position + [roll, 0.0, 0.0],
                                    initialVelocities=[0.0] * 3 + omega)
    if node_type.startswith("RotVecLG"):
        # the rotation velocities are the body-fixed angular velocity, = global here
        return ut.NodeRigidBodyRotVecLG(referenceCoordinates=position + [roll, 0.0, 0.0],
                                        initialVelocities=[0.0] * 3 + omega)
    raise ValueError(node_type)


def solve(mbs, sim) -> bool:
    import exudyn as exu

    mbs.Assemble()
    try:
        return bool(mbs.SolveDynamic(sim, solverType=exu.DynamicSolverType.GeneralizedAlpha))
    except Exception:  # Exudyn raises on Newton failure without adaptive steps
        return False


def rigid_run(node_type: str, rotation_per_step: float, spectral_radius: float,
              duration: float) -> dict:
    import exudyn as exu
    import exudyn.utilities as ut

    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    # spin about global x: the first Rxyz angle (never the singular middle one)
    wobble = 1e-3 * SPIN
    node = mbs.AddNode(rigid_node(ut, node_type, [0.0, 0.0, 0.0], [SPIN, wobble, 0.0]))
    mbs.AddObject(ut.ObjectRigidBody(nodeNumber=node, mass=1.0,
                                     inertia=[POLAR, DIAMETRAL, DIAMETRAL, 0.0, 0.0, 0.0]))
    sensor = mbs.AddSensor(ut.SensorNode(nodeNumber=node, storeInternal=True,
                                         outputVariableType=exu.OutputVariableType.AngularVelocity))
    step = rotation_per_step / SPIN
    sim = settings(duration, step, spectral_radius, node_type, sparse=False)
    start = time.process_time()
    ok = solve(mbs, sim)
    cpu = time.process_time() - start
    data = mbs.GetSensorStoredData(sensor)
    if len(data) < 2:
        return {"spin_loss": math.nan, "wobble_change": math.nan, "diverged": True,
                "status": "DIV", "cpu": cpu}
    omega = data[:, 1:4]
    spin_loss = SPIN - omega[-1, 0]
    # free spin of an axisymmetric body: |omega_transverse| is conserved exactly
    transverse = np.hypot(omega[:, 1], omega[:, 2])
    diverged = (not ok or data[-1, 0] < duration * (1 - 1e-9) or not np.all(np.isfinite(omega))
                or np.max(np.abs(transverse - wobble)) > wobble)
    return {"spin_loss": spin_loss, "wobble_change": transverse[-1] - wobble,
            "diverged": bool(diverged or abs(spin_loss) > 0.01 * SPIN),
            "status": status(diverged, spin_loss), "cpu": cpu}


def status(diverged: bool, spin_loss: float) -> str:
    """'DIV': Newton failed or the motion grew; 'LOSS': the spin changed by more than 1 %
    (a damped, not a growing, error); else the spin lost (rad/s)."""
    if diverged:
        return "DIV"
    return "LOSS" if abs(spin_loss) > 0.01 * SPIN else f"{spin_loss:.3g}"


def rigid_table(duration: float) -> None:
    print(f"Lone rigid body, {SPIN:g} rad/s, {duration * 1e3:g} ms: spin lost (rad/s); "
          "DIV: diverged, LOSS: spin changed by more than 1 %")
    print(f"{'node':9s} {'rho':>4s} " + " ".join(f"{r:>9.4g}" for r in ROTATIONS_PER_STEP))
    for node_type in NODE_TYPES:
        for rho in SPECTRAL_RADII:
            cells = []
            for rotation in ROTATIONS_PER_STEP:
                run = rigid_run(node_type, rotation, rho, duration)
                cells.append(run["status"])
            print(f"{node_type:9s} {rho:4.2g} " + " ".join(f"{c:>9s}" for c in cells),
                  flush=True)


#: The free shaft: Friswell's steel, 1 m, 50 mm, 8 elements (``rotormbs.linear``'s mesh).
SHAFT = {"rotor": {"name": "free uniform shaft"},
         "materials": {"steel": {"E": 211e9, "G": 81.2e9, "rho": 7810}},
         "shaft": [{"length": 1.0, "outer_diameter": 0.05, "material": "steel",
                    "elements": 8}]}


#: Reference roll of the shaft's nodes about their axis (rad): RotVecLG nodes whose total
#: rotation vector starts at exactly 0 fail Newton's first step at rest when the shaft
#: bends (the kicked shaft: relative error stalls at 1.3e-3), with a roll they do not.
ROLL = 0.5


def beam_node_positions(mesh, divisions: int) -> np.ndarray:
    """Axial positions (m) of the beam nodes: the linear mesh's nodes and ``divisions - 1``
    evenly spaced between each two."""
    return np.concatenate([[0.0], *[mesh.nodes_z[e.node] + e.length * np.arange(
        1, divisions + 1) / divisions for e in mesh.elements]])


def add_beam_elements(mbs, mesh, nodes, divisions: int) -> None:
    """``divisions`` geometrically exact elements per linear element on ``nodes``."""
    import exudyn.utilities as ut

    from rotormbs.mbs.bodies.beam import beam_section

    for element in mesh.elements:
        for k in range(divisions):
            first = divisions * element.node + k
            mbs.AddObject(ut.ObjectBeamGeometricallyExact(
                nodeNumbers=[nodes[first], nodes[first + 1]],
                length=element.length / divisions, sectionData=beam_section(element.section)))


def shaft_model():
    from rotormbs.model import model_from_dict

    return model_from_dict(SHAFT, "free shaft")


def build_shaft(node_type: str, spin: float, lateral_velocity, roll: float = ROLL,
                divisions: int = 1):
    """The shaft along global x (beam axis = node x, reference frame = global turned by
    ``roll`` about x) on ``node_type`` nodes, spinning at ``spin`` (rad/s), node n starting
    with the lateral velocity ``lateral_velocity[n]`` (m/s, along y; linear mesh nodes, the
    nodes between them of ``divisions`` elements per linear element interpolated)."""
    import exudyn as exu
    import exudyn.utilities as ut

    from rotormbs.linear.assembly import model_mesh

    mesh = model_mesh(shaft_model()).bodies[0].mesh
    x_nodes = beam_node_positions(mesh, divisions)
    velocity = np.interp(x_nodes, mesh.nodes_z, lateral_velocity)
    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    nodes = []
    for x, v in zip(x_nodes, velocity, strict=True):
        item = rigid_node(ut, node_type, [float(x), 0.0, 0.0], [spin, 0.0, 0.0], roll)
        item.initialVelocities = [0.0, float(v), 0.0] + list(item.initialVelocities)[3:]
        nodes.append(mbs.AddNode(item))
    add_beam_elements(mbs, mesh, nodes, divisions)
    out = exu.OutputVariableType
    spins = [mbs.AddSensor(ut.SensorNode(nodeNumber=node, storeInternal=True,
                                         outputVariableType=out.AngularVelocity))
             for node in nodes]
    lateral = [mbs.AddSensor(ut.SensorNode(nodeNumber=node, storeInternal=True,
                                           outputVariableType=out.Displacement))
               for node in nodes]
    return mbs, nodes, spins, lateral, mesh


def shaft_spin_run(node_type: str, rotation_per_step: float, spectral_radius: float,
                   duration: float, sparse: bool = True) -> dict:
    """Free spin at SPIN with a 1e-3 m/s lateral bump at mid-span."""
    n_nodes = 9
    bump = np.zeros(n_nodes)
    bump[n_nodes // 2] = 1e-3
    mbs, nodes, spins, lateral, _ = build_shaft(node_type, SPIN, bump)
    sim = settings(duration, rotation_per_step / SPIN, spectral_radius, node_type, sparse)
    start = time.process_time()
    ok = solve(mbs, sim)
    cpu = time.process_time() - start
    spin_data = [mbs.GetSensorStoredData(s) for s in spins]
    disp = [mbs.GetSensorStoredData(s) for s in lateral]
    if min(len(d) for d in spin_data) < 2:
        return {"spin_loss": math.nan, "peak_lateral": math.nan, "diverged": True,
                "status": "DIV", "cpu": cpu, "steps": 0}
    omega_end = np.mean([d[-1, 1] for d in spin_data])
    peak = max(float(np.max(np.hypot(d[:, 2], d[:, 3]))) for d in disp)
    reached = spin_data[0][-1, 0] >= duration * (1 - 1e-9)
    # the bump's free orbit stays at about 1e-6 m (6e-6 m after 50 ms of whirl)
    diverged = not ok or not reached or not math.isfinite(omega_end) or peak > 1e-4
    spin_loss = SPIN - omega_end
    return {"spin_loss": spin_loss, "peak_lateral": peak,
            "diverged": bool(diverged or abs(spin_loss) > 0.01 * SPIN),
            "status": status(diverged, spin_loss), "cpu": cpu, "steps": len(spin_data[0]) - 1}


def first_bending_at_rest(node_type: str, spectral_radius: float = 0.9,
                          sparse: bool = True, roll: float = ROLL,
                          divisions: int = 1) -> tuple[float, float, bool]:
    """First free-free bending frequency (Hz) of the shaft at rest, from a transient kicked
    with the linear model's first mode shape (matrix pencil on every node's y), and the
    linear model's own (Hz)."""
    from rotormbs.identify import matrix_pencil
    from rotormbs.linear.modal import modal

    linear = modal(shaft_model(), 0.0, n_modes=2)
    f_linear = float(linear.eigenvalues[0].imag) / (2 * math.pi)
    shape = linear.mode_shapes[:, 0]
    x_part, y_part = np.real(shape[0::4]), np.real(shape[1::4])
    profile = x_part if np.linalg.norm(x_part) > np.linalg.norm(y_part) else y_part
    profile = profile / np.max(np.abs(profile)) * 1e-3
    mbs, nodes, spins, lateral, _ = build_shaft(node_type, 0.0, profile, roll, divisions)
    step = 1.0 / (f_linear * 80.0)
    duration = 10.0 / f_linear
    sim = settings(duration, step, spectral_radius, node_type, sparse)
    ok = solve(mbs, sim)
    y = np.array([mbs.GetSensorStoredData(s)[:, 2] for s in lateral]).T
    if not ok or len(y) < 50:
        return math.nan, f_linear, False
    poles = matrix_pencil(y - y.mean(axis=0), step, order=6)
    freq = np.abs(poles.frequency_rad_s) / (2 * math.pi)
    f_mbs = float(freq[np.argmin(np.abs(freq - f_linear))])
    return f_mbs, f_linear, ok


def rxyz_along_z() -> str:
    """Build the shaft along global z on Rxyz nodes at the package's beam frame and try a
    kicked step; returns what Exudyn says."""
    import exudyn as exu
    import exudyn.utilities as ut

    from rotormbs.linear.assembly import model_mesh
    from rotormbs.mbs.bodies.beam import beam_section

    mesh = model_mesh(shaft_model()).bodies[0].mesh
    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    nodes = [mbs.AddNode(ut.NodeRigidBodyRxyz(
        referenceCoordinates=[0.0, 0.0, float(z), 0.0, -math.pi / 2, 0.0],
        initialVelocities=[0.0, 1e-3 if n == 0 else 0.0, 0.0, 0.0, 0.0, 0.0]))
        for n, z in enumerate(mesh.nodes_z)]
    for element in mesh.elements:
        mbs.AddObject(ut.ObjectBeamGeometricallyExact(
            nodeNumbers=[nodes[element.node], nodes[element.node + 1]],
            length=element.length, sectionData=beam_section(element.section)))
    mbs.Assemble()
    try:
        ok = mbs.SolveDynamic(settings(0.002, 5e-5, 0.9, "Rxyz", False))
    except Exception as err:  # Exudyn raises on a singular Jacobian
        return "failed: " + " ".join(str(err).split())[:120]
    return f"SolveDynamic returned {ok}"


def shaft_table(duration: float) -> None:
    print("Free shaft at rest, first bending (Hz), 1/80 period steps, rho 0.9:")
    for node_type in NODE_TYPES:
        for sparse, roll in ((True, ROLL), (False, ROLL), (True, 0.0)):
            f_mbs, f_linear, ok = first_bending_at_rest(node_type, 0.9, sparse, roll)
            print(f"  {node_type:9s} {'sparse' if sparse else 'dense ':6s} roll {roll:3g} rad "
                  f"{f_mbs:10.4f} against linear {f_linear:10.4f} "
                  f"({f_mbs / f_linear - 1:+.2e})", flush=True)
    print("The shaft along z on Rxyz nodes (the package's beam frame R_y(-pi/2) is Rxyz "
          f"(0, -pi/2, 0)): {rxyz_along_z()}")
    print("EP shaft at rest against GE elements per linear element (rho 0.9, sparse):")
    for divisions in (1, 2, 4, 8):
        f_mbs, f_linear, _ = first_bending_at_rest("EP", 0.9, True, ROLL, divisions)
        print(f"  {divisions} {f_mbs:10.4f} ({f_mbs / f_linear - 1:+.2e})", flush=True)
    print(f"Free shaft spinning at {SPIN:g} rad/s, {duration * 1e3:g} ms: spin lost (rad/s) / "
          "peak lateral (m); DIV: diverged, LOSS: spin changed by more than 1 %")
    rotations = (0.0785, 0.157, 0.2, 0.3, 0.45, 0.6)
    print(f"{'node':9s} {'rho':>4s} " + " ".join(f"{r:>19.4g}" for r in rotations))
    for node_type in NODE_TYPES:
        for rho in (0.5, 0.9):
            cells = []
            for rotation in rotations:
                run = shaft_spin_run(node_type, rotation, rho, duration)
                cells.append(run["status"] + ("" if run["diverged"] else
                                              f"/{run['peak_lateral']:.2g}"))
            print(f"{node_type:9s} {rho:4.2g} " + " ".join(f"{c:>19s}" for c in cells),
                  flush=True)


#: Node frame -> model axes of the x-axis variant: model (x, y, z) = global (y, z, x), a
#: cyclic, right-handed relabelling, so the spin about model z is about global x.
_MODEL_TO_GLOBAL = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])


def runup_variant(model, node_type: str, profile, duration: float, step: float,
                  spectral_radius: float, roll: float = 0.0) -> dict:
    """The run-up of ``model`` (beam shaft, disks, unbalances, diagonal spring bearings)
    rebuilt along global x on ``node_type`` nodes, with the production builder's pieces
    (``rotormbs.mbs.system.build_multibody``): its mesh, 4 GE elements per linear element,
    Timoshenko sections, disks and unbalances as rigid masses on their nodes, the axial
    spring at the first bearing, the torsional speed drive following ``profile``, and the
    run-ups' Newton settings. Returns time, speed, the orbit radius at every disk and
    whether it ran to the end."""
    import exudyn as exu
    import exudyn.utilities as ut

    from rotormbs.linear.assembly import model_mesh
    from rotormbs.mbs.bodies import rigid_masses, rotor_mass, rotor_polar_inertia
    from rotormbs.mbs.drive import add_drive, drive_constants, follow_profile
    from rotormbs.mbs.options import MultibodyOptions
    from rotormbs.mbs.settings import newton_defaults, simulation_settings

    options = MultibodyOptions()
    divisions = options.beam_subdivisions
    mesh = model_mesh(model).bodies[0].mesh
    x_nodes = beam_node_positions(mesh, divisions)
    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    speed0 = profile.speed(0.0)
    nodes = [mbs.AddNode(rigid_node(ut, node_type, [float(x), 0.0, 0.0], [speed0, 0.0, 0.0],
                                    roll)) for x in x_nodes]
    add_beam_elements(mbs, mesh, nodes, divisions)

    def node_at(z):
        return nodes[divisions * mesh.node_at(z, "station")]

    # the reference frame is the global one turned by roll about x: a model-axes offset
    # (cx, cy) in the section is (0, cx, cy) turned back by the roll in the node frame
    unroll = ut.RotationMatrixX(-roll)
    radius_of = partial_outer_radius(model)
    disk_nodes = []
    for item in rigid_masses(model.disks, model.unbalances, radius_of, model.length):
        disk_nodes.append((item.position, node_at(item.position)))
        mbs.AddObject(ut.ObjectRigidBody(
            nodeNumber=disk_nodes[-1][1], mass=item.mass,
            inertia=[item.polar, item.diametral, item.diametral, 0.0, 0.0, 0.0],
            centerOfMass=list(unroll @ _MODEL_TO_GLOBAL @ [*item.centre, 0.0])))
    ground = mbs.AddObject(ut.ObjectGround())
    lateral = [max(b.stiffness_matrix[0][0], b.stiffness_matrix[1][1]) for b in model.bearings]
    axial = options.axial_stiffness or 10.0 * max(lateral + [1e6])
    for number, bearing in enumerate(model.bearings):
        if bearing.type != "spring" or bearing.amb is not None or bearing.table is not None:
            raise ValueError("the variant has diagonal spring bearings only")
        k, c = np.array(bearing.stiffness_matrix), np.array(bearing.damping_matrix)
        if abs(k[0, 1]) + abs(k[1, 0]) + abs(c[0, 1]) + abs(c[1, 0]) > 0:
            raise ValueError("the variant has diagonal spring bearings only")
        k_axial, c_axial = ((axial, 0.2 * math.sqrt(axial * rotor_mass(model)))
                            if number == 0 else (0.0, 0.0))
        z = float(bearing.position)
        mbs.AddObject(ut.ObjectConnectorCartesianSpringDamper(
            markerNumbers=[mbs.AddMarker(ut.MarkerBodyPosition(bodyNumber=ground,
                                                               localPosition=[z, 0.0, 0.0])),
                           mbs.AddMarker(ut.MarkerNodePosition(nodeNumber=node_at(z)))],
            stiffness=[k_axial, k[0, 0], k[1, 1]], damping=[c_axial, c[0, 0], c[1, 1]]))
    # the drive's frames: z along the shaft (global x) on both sides
    spin_marker = mbs.AddMarker(ut.MarkerNodeRigid(nodeNumber=nodes[0], localHT=exu.HT(
        rotation=unroll @ _MODEL_TO_GLOBAL, translation=[0.0, 0.0, 0.0])))
    drive = add_drive(mbs, ground, spin_marker,
                      *drive_constants(rotor_polar_inertia(model), options), speed0)
    ground_frame = mbs.AddMarker(ut.MarkerBodyRigid(bodyNumber=ground, localHT=exu.HT(
        rotation=_MODEL_TO_GLOBAL, translation=[0.0, 0.0, 0.0])))
    mbs.SetObjectParameter(drive, "markerNumbers", [ground_frame, spin_marker])
    out = exu.OutputVariableType
    sensors = [mbs.AddSensor(ut.SensorNode(nodeNumber=n, storeInternal=True,
                                           outputVariableType=out.Displacement))
               for _, n in disk_nodes]
    speed_sensor = mbs.AddSensor(ut.SensorNode(nodeNumber=nodes[-1], storeInternal=True,
                                               outputVariableType=out.AngularVelocity))

    def pre_step(system, t):
        follow_profile(system, drive, profile, t)
        return True

    mbs.SetPreStepUserFunction(pre_step)
    mbs.Assemble()
    tolerance, modified, _ = newton_defaults(model)
    sim = simulation_settings(duration, step, spectral_radius=spectral_radius,
                              relative_tolerance=tolerance, absolute_tolerance=1e-4,
                              modified_newton=modified, jacobian_shortcuts=True)
    if node_type == "RotVecLG-BC":
        sim.timeIntegration.generalizedAlpha.lieGroupSimplifiedKinematicRelations = True
        sim.timeIntegration.generalizedAlpha.lieGroupAddTangentOperator = False
    start = time.process_time()
    try:
        ok = bool(mbs.SolveDynamic(sim))
    except Exception:
        ok = False
    cpu = time.process_time() - start
    data = [mbs.GetSensorStoredData(s) for s in sensors]
    n = min(len(d) for d in data)
    speed = mbs.GetSensorStoredData(speed_sensor)
    return {"time": data[0][:n, 0], "speed": speed[:n, 1],
            "stations": [z for z, _ in disk_nodes],
            "orbit": np.column_stack([np.hypot(d[:n, 2], d[:n, 3]) for d in data]),
            "complete": ok and data[0][n - 1, 0] >= duration * (1 - 1e-9), "cpu": cpu}


def partial_outer_radius(model):
    from functools import partial

    from rotormbs.mbs.bodies import outer_radius_at

    return partial(outer_radius_at, model.shaft, 0.0)


def runup_case(top_rpm: float = 4000.0, ramp_time: float = 3.0):
    from rotormbs.model import load_model
    from rotormbs.profiles import SpeedProfile

    model = load_model(Path(__file__).resolve().parent.parent / "models" / "friswell_runup.toml")
    top = top_rpm * math.pi / 30.0
    profile = SpeedProfile(kind="ramp", final_speed=top, ramp_time=ramp_time)
    return model, profile, top


def production_runup(model, profile, duration, step, spectral_radius) -> dict:
    from rotormbs.mbs.runup import IntegratorSettings, simulate_runup

    start = time.process_time()
    result = simulate_runup(model, profile, duration,
                            IntegratorSettings(step=step, spectral_radius=spectral_radius),
                            progress=False)
    return {"time": result.time, "stations": list(result.stations),
            "orbit": result.orbit_radius, "complete": result.complete,
            "cpu": time.process_time() - start, "speed": result.speed}


@contextlib.contextmanager
def lie_group_beams():
    """Within the block, the production builder's beam nodes are ``NodeRigidBodyRotVecLG``
    with Bruls and Cardona's kinematic relations: the EP node the beam builder asks for is
    replaced by a Lie-group node with the same frame (rotation vector of R_y(-pi/2):
    (0, -pi/2, 0), not 0) and the same angular velocity (body-fixed), and every run's
    settings get the Lie-group flags."""
    import types

    import exudyn.utilities as ut

    import rotormbs.mbs.bodies.beam as beam
    import rotormbs.mbs.runup as runup

    def lie_group_node(referenceCoordinates, initialVelocities):
        ep, ep_t = np.asarray(referenceCoordinates[3:]), np.asarray(initialVelocities[3:])
        e0, e1, e2, e3 = ep
        g_local = 2.0 * np.array([[-e1, e0, e3, -e2], [-e2, -e3, e0, e1],
                                  [-e3, e2, -e1, e0]])
        frame = np.asarray(ut.EulerParameters2RotationMatrix(ep))
        return ut.NodeRigidBodyRotVecLG(
            referenceCoordinates=list(referenceCoordinates[:3])
            + list(ut.RotationMatrix2RotationVector(frame)),
            initialVelocities=list(initialVelocities[:3]) + list(g_local @ ep_t))

    proxy = types.SimpleNamespace(**{name: getattr(ut, name) for name in dir(ut)
                                     if not name.startswith("__")})
    proxy.NodeRigidBodyEP = lie_group_node
    original_utilities, original_settings = beam._utilities, runup.simulation_settings

    def lie_group_settings(*args, **kwargs):
        sim = original_settings(*args, **kwargs)
        sim.timeIntegration.generalizedAlpha.lieGroupSimplifiedKinematicRelations = True
        sim.timeIntegration.generalizedAlpha.lieGroupAddTangentOperator = False
        return sim

    beam._utilities = lambda: (original_utilities()[0], proxy)
    runup.simulation_settings = lie_group_settings
    try:
        yield
    finally:
        beam._utilities, runup.simulation_settings = original_utilities, original_settings


def production_lg_runup(model, profile, duration, step, spectral_radius) -> dict:
    """The production run-up (shaft along z) on Lie-group beam nodes (:func:`lie_group_beams`)."""
    with lie_group_beams():
        return production_runup(model, profile, duration, step, spectral_radius)


def free_drop_rotor(spectral_radius: float = 0.5, steps_per_revolution: float = 40.0,
                    duration: float = 0.01) -> None:
    """The drop test rotor (``tests/data/drop_rotor.toml``) spinning freely at 3770 rad/s
    (no gravity, contact, magnetic bearings or drive) on EP and on Lie-group beam nodes:
    the spin lost (mean of the nodes) and the angular momentum's relative change."""
    from dataclasses import replace

    from rotormbs.mbs.drop import AmbFailure, simulate_drop
    from rotormbs.model import load_model

    root = Path(__file__).resolve().parent.parent
    model = replace(load_model(root / "tests" / "data" / "drop_rotor.toml"),
                    gravity=(0.0, 0.0, 0.0))
    step = 2 * math.pi / SPIN / steps_per_revolution
    print(f"Drop test rotor, free at {SPIN:g} rad/s for {duration * 1e3:g} ms, rho "
          f"{spectral_radius:g}, {steps_per_revolution:g} steps per revolution:")
    for label, patch in (("EP (production)", contextlib.nullcontext),
                         ("RotVecLG-BC", lie_group_beams)):
        with patch():
            start = time.process_time()
            result = simulate_drop(model, SPIN, duration, AmbFailure(0.0), step=step,
                                   progress=False, spectral_radius=spectral_radius,
                                   angular_momentum=True)
        momentum = result.angular_momentum
        print(f"  {label:16s} spin lost: last node {result.speed[0] - result.speed[-1]:.4g} "
              f"rad/s, angular momentum / polar inertia "
              f"{result.mean_spin[0] - result.mean_spin[-1]:.4g} rad/s "
              f"({momentum[-1] / momentum[0] - 1.0:+.3e}), "
              f"{'complete' if result.runup.complete else 'INCOMPLETE'}, "
              f"CPU {time.process_time() - start:.1f} s", flush=True)


def variant_or_production(model, node_type, profile, duration, step, spectral_radius, roll):
    """None: the production run-up; "production-LG": it on Lie-group nodes; else the
    x-axis variant on ``node_type`` nodes."""
    if node_type is None:
        return production_runup(model, profile, duration, step, spectral_radius)
    if node_type == "production-LG":
        return production_lg_runup(model, profile, duration, step, spectral_radius)
    return runup_variant(model, node_type, profile, duration, step, spectral_radius, roll)


def runup_table(duration: float, steps_per_revolution: float) -> None:
    model, profile, top = runup_case(ramp_time=duration)
    step = 2 * math.pi / top / steps_per_revolution
    unbalance = model.unbalances[0].position
    print(f"Friswell run-up 0 -> 4000 rpm in {duration:g} s, step {step:.4g} s "
          f"({top * step:.4g} rad per step at the top): peak orbit (m) at the unbalance")
    runs = [("production (EP along z)", 0.5, None), ("variant EP along x", 0.5, "EP"),
            ("variant Rxyz along x", 0.5, "Rxyz"), ("variant RotVecLG-BC", 0.5, "RotVecLG-BC"),
            ("production (EP along z)", 0.9, None), ("variant Rxyz along x", 0.9, "Rxyz"),
            ("variant RotVecLG-BC", 0.9, "RotVecLG-BC"),
            ("production, RotVecLG-BC nodes", 0.5, "production-LG"),
            ("production, RotVecLG-BC nodes", 0.9, "production-LG")]
    for label, rho, node_type in runs:
        # a rotation vector of exactly 0 at rest fails Newton (ROLL): turn the sections
        roll = ROLL if node_type == "RotVecLG-BC" else 0.0
        run = variant_or_production(model, node_type, profile, duration, step, rho, roll)
        k = int(np.argmin(np.abs(np.asarray(run["stations"]) - unbalance)))
        peak = float(np.max(run["orbit"][:, k]))
        at = float(run["time"][int(np.argmax(run["orbit"][:, k]))])
        print(f"  {label:30s} rho {rho:3g}: {peak:.6e} m at t = {at:.4f} s, "
              f"{'complete' if run['complete'] else 'INCOMPLETE'}, CPU {run['cpu']:.1f} s",
              flush=True)


def runup_limit_table(duration: float, spectral_radius: float = 0.9,
                      node_types=(None, "Rxyz")) -> None:
    """Peak orbit at the unbalance of the production run-up and the Rxyz variant against
    the rotation per step at the top speed."""
    model, profile, top = runup_case(ramp_time=duration)
    unbalance = model.unbalances[0].position
    print(f"Friswell run-up 0 -> 4000 rpm in {duration:g} s, rho {spectral_radius:g}: peak "
          "orbit (m) at the unbalance against the rotation per step at the top")
    for steps_per_revolution in (40.0, 20.0, 14.0, 10.5, 7.0):
        step = 2 * math.pi / top / steps_per_revolution
        cells = []
        for node_type in node_types:
            roll = ROLL if node_type == "RotVecLG-BC" else 0.0
            run = variant_or_production(model, node_type, profile, duration, step,
                                        spectral_radius, roll)
            k = int(np.argmin(np.abs(np.asarray(run["stations"]) - unbalance)))
            peak = float(np.max(run["orbit"][:, k])) if len(run["orbit"]) else math.nan
            cells.append(f"{node_type or 'production'} {peak:.5e}"
                         f"{'' if run['complete'] else ' INCOMPLETE'} ({run['cpu']:.1f} s)")
        print(f"  {top * step:6.3f} rad: " + "   ".join(cells), flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("case", choices=["rigid", "shaft", "runup", "runup-limit", "drop"])
    parser.add_argument("--duration", type=float, default=None,
                        help="simulated time (s); default 0.01, the run-up's 3")
    parser.add_argument("--nodes", nargs="+", default=["production", "Rxyz"],
                        help="runup-limit only: production, production-LG, variant types")
    parser.add_argument("--steps-per-revolution", type=float, default=40.0,
                        help="run-up only: steps per revolution at the top speed")
    args = parser.parse_args()
    if args.case == "rigid":
        rigid_table(args.duration or 0.01)
    elif args.case == "shaft":
        shaft_table(args.duration or 0.01)
    elif args.case == "runup":
        runup_table(args.duration or 3.0, args.steps_per_revolution)
    elif args.case == "drop":
        for rho in (0.5, 0.9):
            free_drop_rotor(rho, args.steps_per_revolution, args.duration or 0.01)
    else:
        runup_limit_table(args.duration or 3.0, node_types=tuple(
            None if name == "production" else name for name in args.nodes))


if __name__ == "__main__":
    main()
