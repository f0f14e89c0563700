"""Tests of the reduced flexible body (rotormbs.mbs.bodies.reduction) against the full 3-D
mesh.

Every reference here is an independent path: scipy eigensolutions or linear solves of the
full mesh (assembled by rotormbs.solid), never Exudyn.
"""

import math
import subprocess
import sys

import numpy as np
import pytest
import scipy.sparse as sp
import scipy.sparse.linalg as sla

from rotormbs.solid import (
    SolidMaterial,
    assemble_solid,
    nodes_in_plane,
    revolved_hex_mesh,
    rigid_interface_transformation,
)

STEEL = SolidMaterial(youngs_modulus=2.1e11, poissons_ratio=0.3, density=7850.0)
LENGTH, RADIUS = 1.0, 0.025
BEARING_PLANES = (0.1, 0.9)
BEARING_STIFFNESS = 1.0e6  # N/m, all three directions
UNBALANCE_PLANE = 0.5


def test_import_rotormbs_does_not_import_exudyn():
    code = ("import sys, rotormbs, rotormbs.mbs, rotormbs.solid; "
            "sys.exit(1 if 'exudyn' in sys.modules else 0)")
    assert subprocess.run([sys.executable, "-c", code], check=False).returncode == 0


@pytest.fixture(scope="module")
def shaft():
    """Steel shaft L = 1 m, D = 0.05 m; coarse section (N = 8), dz = 0.025 m: 3,075 DOF."""
    mesh = revolved_hex_mesh([(0.0, LENGTH, 0.0, RADIUS)], STEEL, axial_element_size=0.025,
                             circumferential_divisions=8,
                             axial_planes=[*BEARING_PLANES, UNBALANCE_PLANE])
    return mesh, assemble_solid(mesh)


@pytest.fixture(scope="module")
def reduced(shaft):
    """HCB reduction: RBE2 interfaces on the innermost ring at the bearing planes."""
    from rotormbs.mbs.bodies.reduction import reduce_shaft

    mesh, matrices = shaft
    return reduce_shaft(mesh, matrices, BEARING_PLANES, 12,
                             interface_radius=float(mesh.ring_radii[0]))


def exudyn_frequencies_hz(mbs):
    frequencies, _ = mbs.ComputeODE2Eigenvalues(convert2Frequencies=True)
    return np.sort(np.asarray(frequencies))


def new_system():
    import exudyn as exu

    container = exu.SystemContainer()
    return container, container.AddSystem()


def spring_to_ground(mbs, body, z, stiffness, damping=0.0, node_count=4):
    """A CartesianSpringDamper from ground to the interface at ``z`` with the same
    stiffness (N/m) and damping (N s/m) in x, y and z (the full-mesh models' springs)."""
    import exudyn.utilities as ut

    from rotormbs.mbs.bodies.reduction import add_interface_marker

    ground = mbs.AddObject(ut.ObjectGround())
    return mbs.AddObject(ut.ObjectConnectorCartesianSpringDamper(
        markerNumbers=[mbs.AddMarker(ut.MarkerBodyPosition(bodyNumber=ground,
                                                           localPosition=[0.0, 0.0, z])),
                       add_interface_marker(mbs, body, z, node_count=node_count,
                                            rigid=False)],
        stiffness=[stiffness] * 3, damping=[damping] * 3))


def full_mesh_bearing_model(mesh, matrices, interface_nodes, stiffness):
    """Full mesh, interfaces made rigid as in the HCB basis, springs on their centres."""
    transformation, masters = rigid_interface_transformation(mesh.nodes, interface_nodes)
    stiffness_reduced = (transformation.T @ matrices.stiffness @ transformation).tolil()
    for columns in masters:
        for k in range(3):
            stiffness_reduced[columns[k], columns[k]] += stiffness
    mass_reduced = (transformation.T @ matrices.mass @ transformation).tocsr()
    return transformation, masters, stiffness_reduced.tocsr(), mass_reduced


@pytest.mark.exudyn
def test_free_free_reduced_frequencies_match_full_mesh(shaft, reduced):
    """Free floating body (no joints): Exudyn's linearised ObjectFFRFreducedOrder vs scipy
    eigsh on the full mesh. Measured +0.015 %, +0.010 %, +0.045 % for the first three
    bending pairs with 12 eigenmodes + 6 static modes; tolerance 0.1 % for pairs 1-2."""
    from rotormbs.mbs.bodies.reduction import add_flexible_body

    mesh, matrices = shaft
    full = sla.eigsh(matrices.stiffness, 12, matrices.mass, sigma=-10.0,
                     return_eigenvectors=False)
    full = np.sort(np.sqrt(np.abs(full))) / (2.0 * math.pi)
    _, mbs = new_system()
    add_flexible_body(mbs, reduced)
    mbs.Assemble()
    frequencies = exudyn_frequencies_hz(mbs)
    assert np.all(frequencies[:6] < 1e-3 * frequencies[6])  # six rigid-body modes
    np.testing.assert_allclose(frequencies[6:10], full[6:10], rtol=1e-3)
    assert np.all(frequencies[6:10] >= full[6:10] * (1.0 - 1e-9))  # a Ritz basis: from above


@pytest.mark.exudyn
def test_bearing_supported_standstill_frequencies(shaft, reduced):
    """Shaft on two CartesianSpringDamper bearings (1e6 N/m) to ground at standstill.

    Exudyn eigenvalues vs the full mesh with the same rigid interfaces and springs (scipy):
    bounce, tilt and the first two bending pairs within 1 % (measured <= 2e-4).
    Torsion about z is free in both (a zero mode).
    """
    from rotormbs.mbs.bodies.reduction import add_flexible_body

    mesh, matrices = shaft
    _, _, stiffness, mass = full_mesh_bearing_model(mesh, matrices, reduced.interface_nodes,
                                                    BEARING_STIFFNESS)
    full = sla.eigsh(stiffness, 12, mass, sigma=-10.0, return_eigenvectors=False)
    full = np.sort(np.sqrt(np.abs(full))) / (2.0 * math.pi)
    _, mbs = new_system()
    body = add_flexible_body(mbs, reduced)
    for z in BEARING_PLANES:
        spring_to_ground(mbs, body, z, BEARING_STIFFNESS)
    mbs.Assemble()
    frequencies = exudyn_frequencies_hz(mbs)
    # [torsion 0, bounce pair, axial, tilt pair, bending pair 1, bending pair 2]
    assert frequencies[0] < 1e-2 and full[0] < 1e-2
    np.testing.assert_allclose(frequencies[1:10], full[1:10], rtol=1e-2)
    np.testing.assert_allclose(frequencies[1:10], full[1:10], rtol=1e-3)  # what it achieves


@pytest.mark.exudyn
def test_four_node_marker_equals_whole_ring(shaft):
    """On an RBE2 interface any node subset spanning a rigid motion moves like the whole
    interface: bearings on 4 rim nodes and on all 8 give the same frequencies (measured
    2e-8, round-off of the dense eigensolver)."""
    from rotormbs.mbs.bodies.reduction import add_flexible_body, reduce_shaft

    mesh, matrices = shaft
    whole_planes = reduce_shaft(mesh, matrices, BEARING_PLANES, 6)
    results = []
    for node_count in (4, mesh.circumferential_divisions):
        _, mbs = new_system()
        body = add_flexible_body(mbs, whole_planes)
        for z in BEARING_PLANES:
            spring_to_ground(mbs, body, z, BEARING_STIFFNESS, node_count=node_count)
        mbs.Assemble()
        results.append(exudyn_frequencies_hz(mbs)[1:12])
    np.testing.assert_allclose(results[0], results[1], rtol=1e-6)


def peak_frequency_hz(times, signal, band_hz):
    """Frequency (Hz) of the largest spectral peak within ``band_hz`` (Hann window, 8x zero
    padding, parabolic interpolation of the log magnitude)."""
    step = times[1] - times[0]
    windowed = (signal - signal.mean()) * np.hanning(len(signal))
    n_fft = 8 * len(signal)
    magnitude = np.abs(np.fft.rfft(windowed, n_fft))
    frequencies = np.fft.rfftfreq(n_fft, step)
    in_band = np.flatnonzero((frequencies > band_hz[0]) & (frequencies < band_hz[1]))
    k = in_band[np.argmax(magnitude[in_band])]
    left, centre, right = np.log(magnitude[k - 1: k + 2])
    shift = 0.5 * (left - right) / (left - 2.0 * centre + right)
    return frequencies[k] + shift * (frequencies[1] - frequencies[0])


@pytest.mark.exudyn
def test_kicked_transient_frequencies(shaft, reduced):
    """Kicked standstill transient: FFT of the midspan displacement gives the bounce and
    first-bending frequencies of the full-mesh model within 1 %.

    The kick is a lateral initial velocity of the frame, which excites the symmetric modes:
    bounce (55 Hz) and first bending (239 Hz), identified as the largest peaks in the bands
    20-150 Hz and 150-500 Hz. Step 1e-4 s,
    no numerical damping (spectral radius 1): period error (omega h)^2 / 12 = 0.19 % at
    239 Hz.
    """
    import exudyn as exu
    import exudyn.itemInterface as items

    from rotormbs.mbs.bodies.reduction import add_flexible_body, add_interface_marker
    from rotormbs.mbs.settings import simulation_settings

    mesh, matrices = shaft
    _, _, stiffness, mass = full_mesh_bearing_model(mesh, matrices, reduced.interface_nodes,
                                                    BEARING_STIFFNESS)
    full = sla.eigsh(stiffness, 12, mass, sigma=-10.0, return_eigenvectors=False)
    full = np.sort(np.sqrt(np.abs(full))) / (2.0 * math.pi)
    _, mbs = new_system()
    body = add_flexible_body(mbs, reduced, velocity=(0.01, 0.0, 0.0))
    for z in BEARING_PLANES:
        spring_to_ground(mbs, body, z, BEARING_STIFFNESS)
    marker = add_interface_marker(mbs, body, UNBALANCE_PLANE, radius=RADIUS, rigid=False)
    sensor = mbs.AddSensor(items.SensorMarker(
        markerNumber=marker, outputVariableType=exu.OutputVariableType.Position,
        storeInternal=True))
    mbs.Assemble()
    settings = simulation_settings(0.5, 1e-4, spectral_radius=1.0)
    mbs.SolveDynamic(settings, solverType=exu.DynamicSolverType.GeneralizedAlpha)
    data = mbs.GetSensorStoredData(sensor)
    bounce = peak_frequency_hz(data[:, 0], data[:, 1], (20.0, 150.0))
    bending = peak_frequency_hz(data[:, 0], data[:, 1], (150.0, 500.0))
    assert bounce == pytest.approx(full[1], rel=1e-2)
    assert bending == pytest.approx(full[6], rel=1e-2)


def rim_mass(mbs, body, z, radius, mass, spin_speed):
    """Unbalance: a point mass (kg) joined by a SphericalJoint to the first rim node of
    radius ``radius`` (m) at plane ``z``, moving with the rim at ``spin_speed`` (rad/s) at
    t = 0 (an unbalance outside the reduction, unlike the builder's)."""
    import exudyn.itemInterface as items

    node = int(nodes_in_plane(body.reduced.mesh, z, radius)[0])
    position = body.reduced.mesh.nodes[node]
    point = mbs.AddNode(items.NodePoint(
        referenceCoordinates=list(position),
        initialVelocities=list(np.cross([0.0, 0.0, spin_speed], position))))
    mbs.AddObject(items.ObjectMassPoint(mass=float(mass), nodeNumber=point))
    mbs.AddObject(items.ObjectJointSpherical(markerNumbers=[
        mbs.AddMarker(items.MarkerSuperElementPosition(
            bodyNumber=body.body, meshNodeNumbers=[node], weightingFactors=[1.0])),
        mbs.AddMarker(items.MarkerNodePosition(nodeNumber=point))]))


def rotating_frame_unbalance_orbit(mesh, matrices, interface_nodes, speed, damping,
                                   unbalance_node, unbalance_mass):
    r"""Steady unbalance response of the full mesh, solved as a static problem in the frame
    spinning with the rotor about z (independent of Exudyn).

    In that frame the steady state is static: (K + K_b - Omega^2 M_xy + Omega C_b S) u = f,
    with M_xy the mass on the lateral DOF (the unbalance mass added at its node), the
    ground-fixed bearing damping seen as Omega C_b (z x u), and f = m_u Omega^2 (x, y, 0) at
    the unbalance node. The symmetric body's own centrifugal load only expands it radially
    and is left out. Returns the lateral displacement of each interface centre (m).
    """
    transformation, masters = rigid_interface_transformation(mesh.nodes, interface_nodes)
    n_dofs = mesh.number_of_dofs
    added = np.zeros(n_dofs)
    added[3 * unbalance_node: 3 * unbalance_node + 3] = unbalance_mass
    lateral = np.ones(n_dofs)
    lateral[2::3] = 0.0
    mass_lateral = sp.diags(lateral) @ (matrices.mass + sp.diags(added)) @ sp.diags(lateral)
    system = (transformation.T @ (matrices.stiffness - speed**2 * mass_lateral)
              @ transformation).tolil()
    for columns in masters:
        for k in range(3):
            system[columns[k], columns[k]] += BEARING_STIFFNESS
        system[columns[0], columns[1]] -= speed * damping
        system[columns[1], columns[0]] += speed * damping
    load = np.zeros(n_dofs)
    load[3 * unbalance_node: 3 * unbalance_node + 2] = (
        unbalance_mass * speed**2 * mesh.nodes[unbalance_node, :2])
    displacement = sla.spsolve(system.tocsc(), transformation.T @ load)
    return np.array([displacement[columns[:2]] for columns in masters])


@pytest.mark.exudyn
def test_constant_spin_unbalance_orbit(shaft, reduced):
    """Spin at 25 Hz held by the TorsionalSpringDamper drive, 2 g unbalance on the rim at
    midspan, damped bearings: the steady orbit radius at a bearing matches the full-mesh
    rotating-frame steady state within 1 % (measured 0.03 % at h = 2.5e-4 s), and the
    spin angle follows Omega t to 1e-4 rad."""
    import exudyn as exu
    import exudyn.itemInterface as items

    from rotormbs.mbs.bodies.reduction import add_flexible_body, add_interface_marker
    from rotormbs.mbs.drive import add_drive, follow_profile
    from rotormbs.mbs.settings import simulation_settings
    from rotormbs.profiles import SpeedProfile

    mesh, matrices = shaft
    speed, damping, unbalance = 2.0 * math.pi * 25.0, 300.0, 2e-3
    _, mbs = new_system()
    # Internal (rotating) damping: it leaves the rotating-frame steady state unchanged and
    # lets the bending transients die out; it is safe below the first critical speed.
    body = add_flexible_body(mbs, reduced, angular_velocity=(0.0, 0.0, speed),
                             stiffness_proportional_damping=2e-5)
    for z in BEARING_PLANES:
        spring_to_ground(mbs, body, z, BEARING_STIFFNESS, damping)
    drive = add_drive(mbs, mbs.AddObject(items.ObjectGround()),
                      mbs.AddMarker(items.MarkerNodeRigid(nodeNumber=body.reference_node)),
                      1e4, 10.0, speed)
    constant = SpeedProfile(kind="ramp", final_speed=speed, start_speed=speed, ramp_time=1e-9)
    mbs.SetPreStepUserFunction(lambda mbs, t: follow_profile(mbs, drive, constant, t) or True)
    rim_mass(mbs, body, UNBALANCE_PLANE, RADIUS, unbalance, speed)
    marker = add_interface_marker(mbs, body, BEARING_PLANES[1], rigid=False)
    position = mbs.AddSensor(items.SensorMarker(
        markerNumber=marker, outputVariableType=exu.OutputVariableType.Position,
        storeInternal=True))
    angle = mbs.AddSensor(items.SensorObject(
        objectNumber=drive, outputVariableType=exu.OutputVariableType.Rotation,
        storeInternal=True))
    mbs.Assemble()
    end_time = 0.6
    mbs.SolveDynamic(simulation_settings(end_time, 2.5e-4, spectral_radius=0.8),
                     solverType=exu.DynamicSolverType.GeneralizedAlpha)
    data = mbs.GetSensorStoredData(position)
    steady = data[:, 0] > 0.4
    orbit = np.hypot(data[steady, 1], data[steady, 2]).mean()
    unbalance_node = int(nodes_in_plane(mesh, UNBALANCE_PLANE, RADIUS)[0])
    reference = rotating_frame_unbalance_orbit(mesh, matrices, reduced.interface_nodes, speed,
                                               damping, unbalance_node, unbalance)
    assert orbit == pytest.approx(np.hypot(*reference[1]), rel=1e-2)
    rotation = mbs.GetSensorStoredData(angle)
    assert np.abs(rotation[:, 1] - speed * rotation[:, 0]).max() < 1e-4


@pytest.mark.exudyn
@pytest.mark.slow
def test_free_free_fine_mesh_within_tenth_of_percent():
    """Fine mesh (N = 16, dz = 0.02 m, 11,169 DOF), interfaces on the innermost ring at
    z = 0.1, 0.9 m, 12 eigenmodes: free-free bending pairs 1-3 vs scipy eigsh of the full
    mesh. Measured +0.016 %, +0.012 %, +0.043 %; tolerance 0.1 %."""
    from rotormbs.mbs.bodies.reduction import add_flexible_body, reduce_shaft

    mesh = revolved_hex_mesh([(0.0, LENGTH, 0.0, RADIUS)], STEEL, axial_element_size=0.02,
                             axial_planes=BEARING_PLANES)
    matrices = assemble_solid(mesh)
    full = sla.eigsh(matrices.stiffness, 12, matrices.mass, sigma=-10.0,
                     return_eigenvectors=False)
    full = np.sort(np.sqrt(np.abs(full))) / (2.0 * math.pi)
    reduced = reduce_shaft(mesh, matrices, BEARING_PLANES, 12,
                           interface_radius=float(mesh.ring_radii[0]))
    _, mbs = new_system()
    add_flexible_body(mbs, reduced)
    mbs.Assemble()
    frequencies = exudyn_frequencies_hz(mbs)
    np.testing.assert_allclose(frequencies[6:12], full[6:12], rtol=1e-3)
