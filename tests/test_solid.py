"""Tests of the revolved Hex8 mesh and its mass and stiffness (rotormbs.solid)."""

import math

import numpy as np
import pytest
import scipy.sparse.linalg as sla
from scipy.optimize import brentq

from rotormbs.errors import ModelError
from rotormbs.solid import (
    SolidMaterial,
    assemble_solid,
    nodes_in_plane,
    polygon_area_scale,
    revolved_hex_mesh,
    rigid_interface_transformation,
    rim_node_subset,
    surface_triangles,
)

STEEL = SolidMaterial(youngs_modulus=2.1e11, poissons_ratio=0.3, density=7850.0)
ALUMINIUM = SolidMaterial(youngs_modulus=7.0e10, poissons_ratio=0.33, density=2700.0)

# A stepped body: solid journal, hollow aluminium middle, solid steel collar of larger radius.
STEPPED_SEGMENTS = [(0.0, 0.1, 0.0, 0.02), (0.1, 0.25, 0.01, 0.03), (0.25, 0.3, 0.0, 0.05)]
STEPPED_MATERIALS = [STEEL, ALUMINIUM, STEEL]


def translation_modes(n_dofs):
    """Unit rigid translations in x, y, z as columns (n_dofs, 3)."""
    modes = np.zeros((n_dofs, 3))
    for k in range(3):
        modes[k::3, k] = 1.0
    return modes


@pytest.fixture(scope="module")
def stepped():
    mesh = revolved_hex_mesh(STEPPED_SEGMENTS, STEPPED_MATERIALS, axial_element_size=0.02,
                             axial_planes=[0.05, 0.17])
    return mesh, assemble_solid(mesh)


@pytest.fixture(scope="module")
def slender_cylinder():
    """L = 1 m, D = 0.05 m steel cylinder, dz = 0.02 m, N = 16 (3,723 nodes)."""
    mesh = revolved_hex_mesh([(0.0, 1.0, 0.0, 0.025)], STEEL, axial_element_size=0.02)
    return mesh, assemble_solid(mesh)


def lowest_frequencies_hz(matrices, count, near_hz=None):
    """The ``count`` frequencies (Hz) lowest, or nearest ``near_hz`` (shift-invert)."""
    # A small negative shift keeps the factorisation regular despite the rigid-body modes.
    shift = -10.0 if near_hz is None else (2.0 * math.pi * near_hz) ** 2
    eigenvalues = sla.eigsh(matrices.stiffness, count, matrices.mass, sigma=shift,
                            return_eigenvectors=False)
    return np.sort(np.sqrt(np.abs(eigenvalues))) / (2.0 * math.pi)


def test_matrices_symmetric_and_sized(stepped):
    mesh, matrices = stepped
    for matrix in (matrices.mass, matrices.stiffness):
        assert matrix.shape == (mesh.number_of_dofs, mesh.number_of_dofs)
        assert abs(matrix - matrix.T).max() <= 1e-12 * abs(matrix).max()


def test_mass_exact_and_centre_of_mass_on_axis(stepped):
    """Ring polygons are scaled to the circle's area, so the mass is exact (round-off);
    the mirror-symmetric mesh puts the centre of mass on the axis to round-off."""
    mesh, matrices = stepped
    translations = translation_modes(mesh.number_of_dofs)
    mass_matrix = translations.T @ (matrices.mass @ translations)
    expected = sum(m.density * math.pi * (ro**2 - ri**2) * (z1 - z0)
                   for (z0, z1, ri, ro), m in zip(STEPPED_SEGMENTS, STEPPED_MATERIALS,
                                                  strict=True))
    np.testing.assert_allclose(np.diag(mass_matrix), expected, rtol=1e-12)
    first_moment = translations.T @ (matrices.mass @ mesh.nodes.ravel())
    centre = first_moment / expected
    assert np.all(np.abs(centre[:2]) <= 1e-12 * 0.3)


def test_inertia_polygon_exact_and_close_to_circle(slender_cylinder):
    """Polar and diametral inertia of the L = 1 m, D = 0.05 m cylinder.

    The consistent mass integrates x^2 + y^2 exactly on these prismatic cells, so the polar
    inertia equals that of the 16-gon of true area, J = m (s R)^2 (2 + cos(2 pi/N)) / 6
    (regular polygon of circumradius s R); it exceeds the circle's m R^2 / 2 by
    s^2 (2 + cos(2 pi / N)) / 3 - 1 = 1.3e-4, which bounds the discretisation error.
    The diametral inertia about the centre is J / 2 + m L^2 / 12 (exact in z for Hex8).
    """
    mesh, matrices = slender_cylinder
    n = mesh.circumferential_divisions
    length, radius = 1.0, 0.025
    mass = STEEL.density * math.pi * radius**2 * length
    s = polygon_area_scale(n)
    polar_polygon = mass * (s * radius) ** 2 * (2.0 + math.cos(2.0 * math.pi / n)) / 6.0
    polar_circle = 0.5 * mass * radius**2
    x, y, z = mesh.nodes.T
    z_centred = z - 0.5 * length

    def second_moment(values_per_direction):
        field = np.column_stack(values_per_direction).ravel()
        return field @ (matrices.mass @ field)

    # For rotation about z the nodal velocity field is (-y, x, 0): kinetic energy gives J.
    polar = second_moment([-y, x, np.zeros_like(x)])
    diametral = second_moment([np.zeros_like(x), -z_centred, y])
    np.testing.assert_allclose(polar, polar_polygon, rtol=1e-12)
    bound = s**2 * (2.0 + math.cos(2.0 * math.pi / n)) / 3.0 - 1.0
    assert 0.0 < polar / polar_circle - 1.0 <= bound * (1.0 + 1e-9)
    np.testing.assert_allclose(diametral, 0.5 * polar_polygon + mass * length**2 / 12.0,
                               rtol=1e-12)


def test_six_rigid_body_modes_free_free(stepped):
    """A conforming mesh of the stepped, two-material body has exactly six zero modes."""
    _, matrices = stepped
    frequencies = lowest_frequencies_hz(matrices, 8)
    assert np.all(frequencies[:6] < 1e-4 * frequencies[6])
    assert frequencies[6] > 100.0


def test_patch_test_linear_field():
    """Taylor's centre-Jacobian incompatible modes pass the patch test on distorted cells:
    a linear displacement field leaves no force on interior nodes. One material, so that
    the stress is uniform across the steps of radius."""
    mesh = revolved_hex_mesh(STEPPED_SEGMENTS, STEEL, axial_element_size=0.02)
    matrices = assemble_solid(mesh)
    gradient = np.array([[1.0, 0.3, -0.2], [0.1, -0.5, 0.4], [0.25, 0.15, 0.7]]) * 1e-3
    displacement = mesh.nodes @ gradient.T
    force = (matrices.stiffness @ displacement.ravel()).reshape(-1, 3)
    on_surface = np.zeros(len(mesh.nodes), dtype=bool)
    on_surface[surface_triangles(mesh).ravel()] = True
    reference = np.abs(force[on_surface]).max()
    assert np.abs(force[~on_surface]).max() <= 1e-9 * reference


@pytest.fixture(scope="module")
def timoshenko_first_bending_hz():
    """First free-free bending of the L = 1 m, D = 0.05 m steel cylinder (Hz)."""
    return timoshenko_free_free_frequencies_hz(STEEL, 0.05, 1.0, 1)[0]


def timoshenko_free_free_frequencies_hz(material, diameter, length, count):
    """Free-free frequencies of a solid circular Timoshenko beam (Hz).

    Solution w = sum C_j exp(s_j x), psi from kappa G A (w'' - psi') + rho A w^2 w = 0;
    s^2 are the roots of E I kappa G A s^4 + (kappa G A rho I w^2 + rho A w^2 E I) s^2
    + rho A w^2 (rho I w^2 - kappa G A) = 0 (s = +-alpha, +-i beta below the cut-off);
    free ends: E I psi' = 0 and kappa G A (w' - psi) = 0 at x = 0, L; the frequencies are
    the roots of the 4x4 determinant (S. M. Han, H. Benaroya, T. Wei, J. Sound Vib. 225
    (1999) 935-988, sec. 6). Shear coefficient of a solid circle kappa = 6(1+nu)/(7+6nu)
    (G. R. Cowper, J. Appl. Mech. 33 (1966) 335-340, table 1).
    """
    e, nu, rho = material.youngs_modulus, material.poissons_ratio, material.density
    kga = 6.0 * (1.0 + nu) / (7.0 + 6.0 * nu) * e / (2.0 * (1.0 + nu)) * math.pi * diameter**2 / 4
    area_density = rho * math.pi * diameter**2 / 4.0
    second_moment = math.pi * diameter**4 / 64.0

    def determinant(omega):
        translational = area_density * omega**2
        rotary = rho * second_moment * omega**2
        a4 = e * second_moment * kga
        a2 = kga * rotary + translational * e * second_moment
        a0 = translational * (rotary - kga)
        root = math.sqrt(a2 * a2 - 4.0 * a4 * a0)
        alpha = math.sqrt((-a2 + root) / (2.0 * a4))
        beta = math.sqrt((a2 + root) / (2.0 * a4))
        p = alpha + translational / (kga * alpha)  # psi / w amplitude ratio of the cosh part
        q = beta - translational / (kga * beta)

        def rows(x):
            ch, sh = math.cosh(alpha * x), math.sinh(alpha * x)
            c, s = math.cos(beta * x), math.sin(beta * x)
            return [[p * alpha * ch, p * alpha * sh, -q * beta * c, -q * beta * s],
                    [(alpha - p) * sh, (alpha - p) * ch, (q - beta) * s, (beta - q) * c]]

        matrix = np.array(rows(0.0) + rows(length))
        return np.linalg.det(matrix / np.abs(matrix).max(axis=1, keepdims=True))

    grid = np.linspace(10.0, 20000.0, 8000)
    values = np.array([determinant(w) for w in grid])
    roots = [brentq(determinant, grid[i], grid[i + 1])
             for i in np.flatnonzero(values[:-1] * values[1:] < 0.0)[:count]]
    return np.array(roots) / (2.0 * math.pi)


def test_timoshenko_reference_tends_to_euler_bernoulli():
    """Sanity of the reference: a very slender beam gives 4.7300^2 sqrt(EI / rho A L^4)."""
    diameter, length = 0.005, 1.0
    reference = timoshenko_free_free_frequencies_hz(STEEL, diameter, length, 1)[0]
    euler_bernoulli = (4.730040745**2 / (2.0 * math.pi) * diameter / 4.0
                       * math.sqrt(STEEL.youngs_modulus / STEEL.density) / length**2)
    assert reference == pytest.approx(euler_bernoulli, rel=1e-4)


def test_first_bending_free_free_within_half_percent_of_timoshenko(
    slender_cylinder, timoshenko_first_bending_hz
):
    """Free-free first bending of L = 1 m, D = 0.05 m steel: 3-D solid vs Timoshenko beam.

    Reference 228.70 Hz (Timoshenko; Euler-Bernoulli 230.22 Hz); measured 229.04 Hz (+0.15 %).
    Tolerance 0.5 %.
    """
    _, matrices = slender_cylinder
    frequencies = lowest_frequencies_hz(matrices, 2, near_hz=200.0)
    assert frequencies[0] == pytest.approx(frequencies[1], rel=1e-6)  # a pair: axisymmetric
    assert frequencies[0] == pytest.approx(timoshenko_first_bending_hz, rel=5e-3)


def test_plain_hex8_locks(timoshenko_first_bending_hz):
    """Without incompatible modes the same mesh is too stiff in bending (parasitic shear).

    Coarse section (N = 8) to keep the test fast: measured 240.14 Hz plain Hex8 (+5.0 %)
    against 230.05 Hz with incompatible modes (+0.6 %; +0.15 % at N = 16).
    """
    mesh = revolved_hex_mesh([(0.0, 1.0, 0.0, 0.025)], STEEL, axial_element_size=0.02,
                             circumferential_divisions=8)
    reference = timoshenko_first_bending_hz
    plain = lowest_frequencies_hz(assemble_solid(mesh, incompatible_modes=False), 1,
                                  near_hz=200.0)[0]
    incompatible = lowest_frequencies_hz(assemble_solid(mesh), 1, near_hz=200.0)[0]
    assert abs(incompatible / reference - 1.0) < 0.01
    assert (plain - incompatible) / reference > 0.03


def test_required_planes_and_node_sets(stepped):
    mesh, _ = stepped
    for z in (0.0, 0.05, 0.1, 0.17, 0.25, 0.3):
        assert np.any(np.isclose(mesh.axial_positions, z, rtol=0.0, atol=1e-12))
    rim = nodes_in_plane(mesh, 0.17, radius=0.03)
    assert len(rim) == mesh.circumferential_divisions
    np.testing.assert_allclose(np.hypot(*mesh.nodes[rim, :2].T),
                               0.03 * polygon_area_scale(mesh.circumferential_divisions))
    bore = nodes_in_plane(mesh, 0.17, radius=0.01)
    assert len(bore) == mesh.circumferential_divisions
    subset = rim_node_subset(mesh, 0.17, 0.03, count=4)
    assert np.abs(mesh.nodes[subset, :2].mean(axis=0)).max() < 1e-15
    whole_plane = nodes_in_plane(mesh, 0.05)
    assert np.allclose(mesh.nodes[whole_plane, 2], 0.05)
    with pytest.raises(ModelError, match="not a node plane"):
        nodes_in_plane(mesh, 0.051)
    with pytest.raises(ModelError, match="not a ring"):
        nodes_in_plane(mesh, 0.05, radius=0.0333)


def test_nodes_are_unique_and_shared_at_steps(stepped):
    mesh, _ = stepped
    assert len(np.unique(np.round(mesh.nodes, 12), axis=0)) == len(mesh.nodes)


def test_rigid_interface_transformation_keeps_rigid_motion(stepped):
    mesh, matrices = stepped
    sets = [nodes_in_plane(mesh, 0.05), nodes_in_plane(mesh, 0.25)]
    transformation, masters = rigid_interface_transformation(mesh.nodes, sets)
    # A rigid rotation about x through the first interface centre, written in reduced DOF.
    angle = 1e-3
    reference_point = mesh.nodes[sets[0]].mean(axis=0)
    arm = mesh.nodes - reference_point
    rigid = np.cross(np.array([angle, 0.0, 0.0]), arm).ravel()
    reduced = np.zeros(transformation.shape[1])
    free = np.setdiff1d(np.arange(len(mesh.nodes)), np.concatenate(sets))
    reduced[: 3 * len(free)] = rigid.reshape(-1, 3)[free].ravel()
    for index, node_set in enumerate(sets):
        centre = mesh.nodes[node_set].mean(axis=0)
        reduced[masters[index, :3]] = np.cross([angle, 0.0, 0.0], centre - reference_point)
        reduced[masters[index, 3]] = angle
    np.testing.assert_allclose(transformation @ reduced, rigid, atol=1e-15)
    force = matrices.stiffness @ (transformation @ reduced)
    assert np.abs(force).max() < 1e-6 * abs(matrices.stiffness).max() * angle


def test_bad_input_messages():
    with pytest.raises(ModelError, match="contiguous"):
        revolved_hex_mesh([(0, 1, 0, 0.1), (1.1, 2, 0, 0.1)], STEEL, axial_element_size=0.1)
    with pytest.raises(ModelError, match="segment 0: .*inner_radius"):
        revolved_hex_mesh([(0, 1, 0.2, 0.1)], STEEL, axial_element_size=0.1)
    with pytest.raises(ModelError, match="multiple of 4"):
        revolved_hex_mesh([(0, 1, 0, 0.1)], STEEL, axial_element_size=0.1,
                          circumferential_divisions=10)
    with pytest.raises(ModelError, match="outside the body"):
        revolved_hex_mesh([(0, 1, 0, 0.1)], STEEL, axial_element_size=0.1, axial_planes=[1.5])
