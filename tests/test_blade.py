"""Blade plane beam elements with centrifugal stiffening (seed 001, eq. 5–9)."""

import numpy as np
import pytest
import scipy.linalg

from rotormbs.errors import ModelError
from rotormbs.linear.blade import (
    assemble_blade,
    blade_root_transformation,
    bladed_row_matrices,
)
from rotormbs.linear.blade_elements import (
    blade_element_bending_stiffness,
    blade_element_centrifugal_stiffness,
    blade_element_mass,
)

# Wright et al. (1982) beam as tabulated by Bir (2009): sqrt(EI/(m L^4)) = 1 1/s.
WRIGHT_LENGTH = 31.623  # m
WRIGHT_MASS_PER_LENGTH = 100.0  # kg/m
WRIGHT_BENDING_STIFFNESS = 1e8  # N m^2

# Wright, Smith, Thresher & Wang (1982), J. Appl. Mech. 49:197, as tabulated in
# Bir (2009), AIAA-2009-1035, Table 3a: gamma (= Omega, rad/s) -> flap-1, flap-2 (rad/s).
WRIGHT_TABLE = {
    0: (3.516, 22.035),
    1: (3.682, 22.181),
    2: (4.137, 22.615),
    3: (4.797, 23.320),
    4: (5.585, 24.273),
    5: (6.450, 25.446),
}


def _blade(n_elements, root_radius=0.0, tip_mass=0.0, bending="flap", clamp_root=True,
           bending_stiffness=WRIGHT_BENDING_STIFFNESS, length=WRIGHT_LENGTH):
    # Split mu = rho*A and EI = E*I arbitrarily: only the products enter.
    return assemble_blade(
        n_elements, root_radius, length,
        area=WRIGHT_MASS_PER_LENGTH / 2700.0, second_moment=bending_stiffness / 7e10,
        youngs_modulus=7e10, density=2700.0, tip_mass=tip_mass, clamp_root=clamp_root,
        bending=bending)


def _frequencies(blade, speed, count):
    eigenvalues = scipy.linalg.eigh(blade.stiffness_at(speed), blade.mass, eigvals_only=True,
                                    subset_by_index=[0, count - 1])
    return np.sqrt(eigenvalues)


def _chebyshev_differentiation(n):
    """Chebyshev differentiation matrix on the n + 1 Gauss–Lobatto points (Trefethen 2000)."""
    x = np.cos(np.pi * np.arange(n + 1) / n)
    c = np.r_[2.0, np.ones(n - 1), 2.0] * (-1.0) ** np.arange(n + 1)
    difference = x[:, None] - x[None, :]
    d = np.outer(c, 1.0 / c) / (difference + np.eye(n + 1))
    return d - np.diag(d.sum(axis=1)), x


def _chebyshev_flap_frequencies(bending_stiffness, mass_per_length, length, root_radius,
                                speed, tip_mass=0.0, n_points=24, count=3):
    """Flap frequencies (rad/s) of the clamped rotating beam by Chebyshev collocation.

    Solves the strong form, independent of the finite elements:
    (EI w'')'' - (N w')' = mu omega^2 w on the blade, w = w' = 0 at the root,
    w'' = 0 and -EI w''' + N w' - m_t omega^2 w = 0 at the tip, with
    N(r) = Omega^2 [mu (R_t^2 - r^2)/2 + m_t R_t], in the variable x = (r - R_h)/L and
    the eigenvalue mu omega^2 L^4/EI; boundary rows replace the collocation rows there.
    """
    d, x = _chebyshev_differentiation(n_points)
    d1 = 2.0 * d  # x in [0, 1], index 0 at the tip
    d2, d3 = d1 @ d1, d1 @ d1 @ d1
    d4 = d2 @ d2
    speed_squared = speed**2 * mass_per_length * length**4 / bending_stiffness
    hub = root_radius / length
    mass_ratio = tip_mass / (mass_per_length * length)
    radius = hub + 0.5 * (x + 1.0)
    axial_force = speed_squared * (0.5 * ((hub + 1.0) ** 2 - radius**2) + mass_ratio * (hub + 1.0))
    axial_force_slope = -speed_squared * radius
    operator = d4 - axial_force_slope[:, None] * d1 - axial_force[:, None] * d2
    inertia = np.eye(n_points + 1)
    tip, root = 0, n_points
    operator[root], inertia[root] = np.eye(n_points + 1)[root], 0.0
    operator[root - 1], inertia[root - 1] = d1[root], 0.0
    operator[tip], inertia[tip] = d2[tip], 0.0
    operator[tip + 1] = -d3[tip] + axial_force[tip] * d1[tip]
    inertia[tip + 1] = mass_ratio * np.eye(n_points + 1)[tip]
    eigenvalues = scipy.linalg.eig(operator, inertia, right=False)
    eigenvalues = eigenvalues[np.isfinite(eigenvalues)]
    real = np.abs(eigenvalues.imag) < 1e-8 * np.abs(eigenvalues)
    eigenvalues = np.sort(eigenvalues.real[real & (eigenvalues.real > 0)])
    return np.sqrt(eigenvalues[:count] * bending_stiffness / (mass_per_length * length**4))


def _seed_printed_coefficients(length, a0, a1, a2):
    """The k_ij of seed eq. (6), as printed (with l read as L)."""
    L = length
    k11 = 6 * a0 / (5 * L) + 3 * a1 / 5 + 12 * L * a2 / 35
    k12 = a0 / 10 + L * a1 / 10 + L**2 * a2 / 14
    k14 = a0 / 10 - L**2 * a2 / 35
    k22 = L * (28 * a0 + 7 * L * a1 + 4 * L**2 * a2) / 210
    k24 = -L * (14 * a0 + 7 * L * a1 + 6 * L**2 * a2) / 420
    k44 = L * (28 * a0 + 21 * L * a1 + 18 * L**2 * a2) / 210
    return np.array([
        [k11, k12, -k11, k14],
        [k12, k22, -k12, k24],
        [-k11, -k12, k11, -k14],
        [k14, k24, -k14, k44],
    ])


def _seed_printed_alphas(length, element, n_elements, root_radius):
    """alpha_0, alpha_1, alpha_2 of seed eq. (7), as printed (element index from 1)."""
    L, i, N, R = length, element, n_elements, root_radius
    a0 = (-1.5 * L**2 + 3 * L**2 * i - 1.5 * L**2 * i**2 - N * L**2 + N * i * L**2
          + 0.5 * N**2 * L**2 + L * R - i * L * R + N * L * R)
    return a0, 2 * L - 2 * i * L - R, -0.5


# --- element matrices -------------------------------------------------------------------


def test_element_matrices_symmetric_and_rigid_modes():
    """M, K, K_c symmetric; K has the two rigid modes of a free element; K_c only one."""
    length, mu = 0.37, 2.1
    mass = blade_element_mass(length, mu)
    stiffness = blade_element_bending_stiffness(length, 5.0)
    centrifugal = blade_element_centrifugal_stiffness(length, 0.2, 1.5, mu, tip_mass=0.3)
    for matrix in (mass, stiffness, centrifugal):
        np.testing.assert_allclose(matrix, matrix.T, rtol=0, atol=1e-14 * np.abs(matrix).max())
    translation = np.array([1.0, 0.0, 1.0, 0.0])
    rotation = np.array([0.0, 1.0, length, 1.0])  # v = xi, theta = 1
    np.testing.assert_allclose(stiffness @ translation, 0.0, atol=1e-12)
    np.testing.assert_allclose(stiffness @ rotation, 0.0, atol=1e-12)
    np.testing.assert_allclose(centrifugal @ translation, 0.0, atol=1e-14)
    # A rigid rotation stretches no spring but tilts against the tension: 1/2 ∫N dr > 0.
    assert rotation @ centrifugal @ rotation > 0
    # The consistent mass carries the element's mass and first moment exactly.
    assert translation @ mass @ translation == pytest.approx(mu * length, rel=1e-14)
    assert translation @ mass @ rotation == pytest.approx(mu * length**2 / 2, rel=1e-14)
    assert np.all(np.linalg.eigvalsh(centrifugal) > -1e-14 * np.abs(centrifugal).max())


def test_centrifugal_stiffness_against_seed_closed_form():
    """Seed eq. (6) k_ij with the derived alpha equal the Gauss-integrated element to 1e-13.

    alpha_0 = (R_t^2 - r_e^2)/2 + m_t R_t/mu, alpha_1 = -r_e, alpha_2 = -1/2.
    """
    length, mu, tip_radius, tip_mass = 0.7, 2.0, 2.4, 0.25
    for start_radius in (0.3, 1.0, 1.7):
        alpha_0 = 0.5 * (tip_radius**2 - start_radius**2) + tip_mass * tip_radius / mu
        expected = mu * _seed_printed_coefficients(length, alpha_0, -start_radius, -0.5)
        computed = blade_element_centrifugal_stiffness(length, start_radius, tip_radius, mu,
                                                       tip_mass)
        np.testing.assert_allclose(computed, expected, rtol=0,
                                   atol=1e-13 * np.abs(expected).max())


def test_seed_printed_alphas_hold_for_the_root_element_only():
    """Finding on seed eq. (7): the printed alpha_0, alpha_1 are right only for i = 1.

    For element i the printed alpha_1 = -(R + 2(i-1)L) instead of -(R + (i-1)L), and the
    printed alpha_0 exceeds (R_t^2 - r_e^2)/2 by (i-1)(N-i+1)L^2: every radius shifted by
    (i-1)L. With the seed's 3 elements this raises the first flap frequency of the Wright
    blade at Omega = 5 rad/s by 13 %.
    """
    length, n_elements, root_radius = 0.7, 3, 0.3
    tip_radius = root_radius + n_elements * length
    for element in (1, 2, 3):
        start_radius = root_radius + (element - 1) * length
        a0, a1, a2 = _seed_printed_alphas(length, element, n_elements, root_radius)
        shift = (element - 1) * length
        assert a2 == -0.5
        assert a1 == pytest.approx(-(start_radius + shift), abs=1e-14)
        assert a0 - 0.5 * (tip_radius**2 - start_radius**2) == pytest.approx(
            (element - 1) * (n_elements - element + 1) * length**2, abs=1e-13)

    # The consequence on frequencies, seed's 3 elements, Wright blade, Omega = 5 rad/s.
    speed, n_elements = 5.0, 3
    element_length = WRIGHT_LENGTH / n_elements
    size = 2 * (n_elements + 1)
    mass, stiffness, centrifugal = (np.zeros((size, size)) for _ in range(3))
    for element in range(1, n_elements + 1):
        dofs = slice(2 * element - 2, 2 * element + 2)
        mass[dofs, dofs] += blade_element_mass(element_length, WRIGHT_MASS_PER_LENGTH)
        stiffness[dofs, dofs] += blade_element_bending_stiffness(element_length,
                                                                 WRIGHT_BENDING_STIFFNESS)
        centrifugal[dofs, dofs] += WRIGHT_MASS_PER_LENGTH * _seed_printed_coefficients(
            element_length, *_seed_printed_alphas(element_length, element, n_elements, 0.0))
    kept = slice(2, None)
    seed_first = np.sqrt(scipy.linalg.eigh((stiffness + speed**2 * centrifugal)[kept, kept],
                                           mass[kept, kept], eigvals_only=True)[0])
    derived_first = _frequencies(_blade(n_elements), speed, 1)[0]
    assert seed_first / derived_first - 1 == pytest.approx(0.133, abs=0.002)


# --- single blade on a rigid hub: literature and independent checks ---------------------


@pytest.mark.parametrize("speed", sorted(WRIGHT_TABLE))
def test_wright_1982_flap_frequencies(speed):
    """Wright et al. (1982) via Bir (2009), AIAA-2009-1035, Table 3a; tolerance 0.5 %.

    Uniform cantilever, hub radius 0, flap modes 1 and 2, 20 elements (converged to
    < 1e-5, see test_flap_frequencies_at_gamma_12_against_chebyshev). In practice the
    table is matched to one unit of its last digit, 1e-3 rad/s (the table rounds
    22.0345 up to 22.035; L = 31.623 m instead of sqrt(1000) m lowers all values by
    1.4e-5 relative).
    """
    expected = np.array(WRIGHT_TABLE[speed])
    computed = _frequencies(_blade(20), float(speed), 2)
    np.testing.assert_allclose(computed, expected, rtol=5e-3)
    np.testing.assert_allclose(computed, expected, rtol=0, atol=1e-3)


@pytest.mark.parametrize("speed", sorted(WRIGHT_TABLE))
def test_chebyshev_reference_reproduces_wright_table(speed):
    """The independent collocation solver itself matches Bir (2009) Table 3a to its last
    digit (1e-3 rad/s, as in test_wright_1982_flap_frequencies)."""
    computed = _chebyshev_flap_frequencies(WRIGHT_BENDING_STIFFNESS, WRIGHT_MASS_PER_LENGTH,
                                           WRIGHT_LENGTH, 0.0, float(speed), count=2)
    np.testing.assert_allclose(computed, WRIGHT_TABLE[speed], rtol=0, atol=1e-3)


def test_flap_frequencies_at_gamma_12_against_chebyshev():
    """gamma = Omega = 12 rad/s, beyond the tabulated rows: FE vs Chebyshev collocation.

    Independent method: spectral collocation of the strong form (24 points; 32 points agree
    to 1e-7, the conditioning limit). Tolerance 1e-5 for modes 1–3 with 40 elements.
    Values: 13.1701, 37.6029, 79.6138 rad/s.
    """
    reference = _chebyshev_flap_frequencies(WRIGHT_BENDING_STIFFNESS, WRIGHT_MASS_PER_LENGTH,
                                            WRIGHT_LENGTH, 0.0, 12.0)
    converged = _chebyshev_flap_frequencies(WRIGHT_BENDING_STIFFNESS, WRIGHT_MASS_PER_LENGTH,
                                            WRIGHT_LENGTH, 0.0, 12.0, n_points=32)
    np.testing.assert_allclose(reference, converged, rtol=1e-7)
    np.testing.assert_allclose(reference, [13.1701, 37.6029, 79.6138], rtol=1e-5)
    np.testing.assert_allclose(_frequencies(_blade(40), 12.0, 3), reference, rtol=1e-5)


@pytest.mark.parametrize(
    ("root_radius_ratio", "tip_mass_ratio", "speed"),
    [(0.0, 0.5, 5.0), (0.2, 0.3, 6.0), (0.5, 1.0, 12.0)],
)
def test_hub_radius_and_tip_mass_against_chebyshev(root_radius_ratio, tip_mass_ratio, speed):
    """Tip mass and hub offset: FE (40 elements) vs Chebyshev collocation, tolerance 1e-5.

    The tip mass enters the collocation only through its boundary condition and the axial
    force, so the check is independent of the FE tip-mass bookkeeping.
    """
    root_radius = root_radius_ratio * WRIGHT_LENGTH
    tip_mass = tip_mass_ratio * WRIGHT_MASS_PER_LENGTH * WRIGHT_LENGTH
    reference = _chebyshev_flap_frequencies(WRIGHT_BENDING_STIFFNESS, WRIGHT_MASS_PER_LENGTH,
                                            WRIGHT_LENGTH, root_radius, speed, tip_mass)
    computed = _frequencies(_blade(40, root_radius, tip_mass), speed, 3)
    np.testing.assert_allclose(computed, reference, rtol=1e-5)


def test_southwell_coefficient_of_first_flap_mode():
    """omega^2 = omega_0^2 + S Omega^2 with S ≈ 1.19 for mode 1 (uniform cantilever, hub 0).

    S is the Rayleigh quotient of K_c in the non-rotating mode (the exact low-speed limit)
    and, as a check, the finite difference at Omega = 0.1 rad/s. Tolerance 0.005 on 1.193.
    """
    blade = _blade(40)
    eigenvalues, modes = scipy.linalg.eigh(blade.stiffness, blade.mass)
    first = modes[:, 0]
    southwell = first @ blade.centrifugal_stiffness @ first / (first @ blade.mass @ first)
    assert southwell == pytest.approx(1.193, abs=0.005)
    speed = 0.1
    rotating = scipy.linalg.eigh(blade.stiffness_at(speed), blade.mass, eigvals_only=True)[0]
    assert (rotating - eigenvalues[0]) / speed**2 == pytest.approx(southwell, rel=1e-3)


def test_spinning_cable_limit():
    """EI -> 0: the clamped beam approaches omega_k = Omega sqrt(k(2k-1)), Bir (2009) eq. (8).

    Omega = 10 rad/s, modes 1–3, 80 elements to resolve the root boundary layer. The gap
    closes like sqrt(EI/(mu Omega^2 L^4)) (the width of that layer); at 1e-5 it is below
    0.5 % for modes 1–2 and 1 % for mode 3.
    """
    speed = 10.0
    cable = speed * np.sqrt([1.0, 6.0, 15.0])
    ratios = np.array([1e-3, 1e-4, 1e-5])
    gaps = []
    for ratio in ratios:
        bending_stiffness = ratio * WRIGHT_MASS_PER_LENGTH * speed**2 * WRIGHT_LENGTH**4
        blade = _blade(80, bending_stiffness=bending_stiffness)
        gaps.append(_frequencies(blade, speed, 3) / cable - 1.0)
    gaps = np.array(gaps)
    assert np.all(gaps > 0)
    assert np.all(np.diff(gaps, axis=0) < 0)
    rate = np.polyfit(np.log(ratios), np.log(gaps[:, 0]), 1)[0]
    assert rate == pytest.approx(0.5, abs=0.05)
    assert np.all(gaps[-1, :2] < 5e-3)
    assert gaps[-1, 2] < 1e-2


def test_mesh_convergence_rate_is_fourth_order():
    """Hermite cubic elements: frequency error ~ h^4 (Omega = 3 rad/s, modes 1–2).

    Reference: Chebyshev collocation. Rate fitted over 4, 8, 16 elements (errors 4e-5 to
    2e-7; beyond 32 elements round-off, ~1e-8, takes over); accepted in [3.8, 4.2].
    """
    speed = 3.0
    reference = _chebyshev_flap_frequencies(WRIGHT_BENDING_STIFFNESS, WRIGHT_MASS_PER_LENGTH,
                                            WRIGHT_LENGTH, 0.0, speed, count=2)
    counts = np.array([4, 8, 16])
    errors = np.array([_frequencies(_blade(n), speed, 2) / reference - 1.0 for n in counts])
    assert np.all(errors > 0)  # a conforming FE model is stiff
    for mode in range(2):
        rate = -np.polyfit(np.log(counts), np.log(errors[:, mode]), 1)[0]
        assert 3.8 < rate < 4.2


def test_lag_is_flap_shifted_by_spin_squared():
    """In the plane of rotation K_c gains -M, so omega_lag^2 = omega_flap^2 - Omega^2 exactly."""
    speed = 4.0
    for tip_mass in (0.0, 500.0):
        flap = _frequencies(_blade(12, 3.0, tip_mass), speed, 4)
        lag = _frequencies(_blade(12, 3.0, tip_mass, bending="lag"), speed, 4)
        np.testing.assert_allclose(lag**2, flap**2 - speed**2, rtol=1e-8)


def test_attached_blade_rigid_body_content():
    """Root kept: K has the rigid motions v = a + b r; M carries the blade's mass moments."""
    root_radius, tip_mass = 2.0, 40.0
    blade = _blade(6, root_radius, tip_mass, clamp_root=False)
    radii = blade.node_radii
    translation = np.zeros(blade.mass.shape[0])
    translation[0::2] = 1.0
    rotation = np.zeros_like(translation)
    rotation[0::2], rotation[1::2] = radii, 1.0
    np.testing.assert_allclose(blade.stiffness @ translation, 0.0, atol=1e-6)
    np.testing.assert_allclose(blade.stiffness @ rotation, 0.0, atol=1e-4)
    np.testing.assert_allclose(blade.centrifugal_stiffness @ translation, 0.0, atol=1e-8)
    mu = WRIGHT_MASS_PER_LENGTH
    tip = radii[-1]
    assert translation @ blade.mass @ translation == pytest.approx(
        mu * WRIGHT_LENGTH + tip_mass, rel=1e-12)
    assert rotation @ blade.mass @ rotation == pytest.approx(
        mu * (tip**3 - root_radius**3) / 3 + tip_mass * tip**2, rel=1e-12)
    assert blade.blade_mass == pytest.approx(mu * WRIGHT_LENGTH + tip_mass)


# --- blade root on a turbo node, rows and groups ----------------------------------------


def test_root_transformation_follows_turbo_kinematics():
    """Flap: root v = R_h s, theta = s, s = rx sin(phi) - ry cos(phi); lag: v = -x sin + y cos.

    Checked against the cross product (rx, ry, 0) × R_h e_r for random node motions.
    """
    rng = np.random.default_rng(7)
    root_radius, n_elements = 0.08, 3
    for angle in rng.uniform(0, 2 * np.pi, 5):
        radial = np.array([np.cos(angle), np.sin(angle), 0.0])
        tangential = np.array([-np.sin(angle), np.cos(angle), 0.0])
        node = rng.normal(size=4)
        internal = rng.normal(size=2 * n_elements)
        translation = np.array([node[0], node[1], 0.0])
        rotation = np.array([node[2], node[3], 0.0])
        root_motion = translation + np.cross(rotation, root_radius * radial)
        # Out-of-plane slope of the turned blade axis: the z component of rotation × e_r.
        root_slope = np.cross(rotation, radial)[2]
        flap = blade_root_transformation(n_elements, angle, root_radius, "flap")
        lag = blade_root_transformation(n_elements, angle, root_radius, "lag")
        q = np.r_[node, internal]
        assert flap.shape == (2 * (n_elements + 1), 4 + 2 * n_elements)
        np.testing.assert_allclose(flap @ q, np.r_[root_motion[2], root_slope, internal])
        np.testing.assert_allclose(lag @ q, np.r_[root_motion @ tangential, 0.0, internal])


def test_row_rigid_motion_of_turbo():
    """A row moving rigidly with the turbo node: no bending energy, the row's mass and
    diametral moment (I_d = I_p/2 for a ring of radial blades) seen by x, y, rx, ry."""
    root_radius, n_blades, tip_mass = 1.5, 12, 20.0
    for bending in ("flap", "lag"):
        blade = _blade(4, root_radius, tip_mass, bending=bending, clamp_root=False)
        row = bladed_row_matrices(blade, n_blades, first_angle=0.2)
        radii = blade.node_radii[1:]
        for dof in range(4):
            motion = np.zeros(row.mass.shape[0])
            motion[dof] = 1.0
            for index, angle in enumerate(row.angles):
                start = 4 + index * 2 * blade.n_elements
                c, s = np.cos(angle), np.sin(angle)
                if bending == "flap" and dof >= 2:
                    slope = s if dof == 2 else -c
                    motion[start:start + 8:2] = radii * slope
                    motion[start + 1:start + 8:2] = slope
                elif bending == "lag" and dof < 2:
                    motion[start:start + 8:2] = -s if dof == 0 else c
            assert motion @ row.stiffness @ motion == pytest.approx(0.0, abs=1e-6)
            inertia = motion @ row.mass @ motion
            expected = row.row_mass if dof < 2 else 0.5 * row.polar_moment_of_inertia
            if bending == "lag" and dof >= 2:
                expected = 0.0  # lag blades see no tilt
            assert inertia == pytest.approx(expected, rel=1e-12, abs=1e-9)
    tip = root_radius + WRIGHT_LENGTH
    assert row.polar_moment_of_inertia == pytest.approx(n_blades * (
        WRIGHT_MASS_PER_LENGTH * (tip**3 - root_radius**3) / 3 + tip_mass * tip**2))


def test_flap_row_couples_only_with_tilt():
    """Flap blades touch the node's x, y only through the rigid in-plane mass."""
    blade = _blade(3, 0.5, clamp_root=False)
    row = bladed_row_matrices(blade, 8, rigid_in_plane_mass=False)
    for matrix in (row.mass, row.stiffness, row.centrifugal_stiffness):
        np.testing.assert_array_equal(matrix[:2], 0.0)


def _node_with_row_frequencies(row, speed):
    """Turbo node as a rigid disk on lateral and tilt springs, carrying a blade row."""
    mass = row.mass.copy()
    stiffness = row.stiffness_at(speed)
    mass[:4, :4] += np.diag([800.0, 800.0, 90.0, 90.0])
    stiffness[:4, :4] += np.diag([4e7, 4e7, 3e6, 3e6])
    return np.sqrt(scipy.linalg.eigh(stiffness, mass, eigvals_only=True))


def _distinct(values, tolerance=1e-7):
    values = np.sort(values)
    keep = np.r_[True, np.diff(values) > tolerance * values[1:]]
    return values[keep]


@pytest.mark.parametrize("bending", ["flap", "lag"])
def test_groups_reproduce_the_full_row(bending):
    """24 blades vs 8 and 3 equivalent groups (n_b/n_g times one blade, at the mean angle).

    Same distinct natural frequencies of node + row, at rest and spinning; only the
    multiplicity of the clamped-blade patterns differs. Tolerance 1e-7 relative.
    """
    blade = _blade(4, 4.0, 30.0, bending=bending, clamp_root=False)
    full = bladed_row_matrices(blade, 24, first_angle=0.1)
    for n_groups in (8, 3):
        grouped = bladed_row_matrices(blade, 24, first_angle=0.1, n_groups=n_groups)
        assert grouped.blades_per_model_blade == 24 // n_groups
        assert grouped.mass.shape[0] == 4 + n_groups * 8
        for speed in (0.0, 3.0):
            np.testing.assert_allclose(_distinct(_node_with_row_frequencies(grouped, speed)),
                                       _distinct(_node_with_row_frequencies(full, speed)),
                                       rtol=1e-7)
    # The group's mean angle: blades 0..2 of 24 from 0.1 rad.
    assert bladed_row_matrices(blade, 24, 0.1, 8).angles[0] == pytest.approx(
        0.1 + 2 * np.pi / 24)


# --- input checks -------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"n_elements": 0}, "blade: n_elements must be an integer >= 1, got 0"),
        ({"root_radius": -0.1}, "blade: root_radius must be >= 0 m, got -0.1"),
        ({"length": 0.0}, "blade: length must be a positive finite number (m), got 0.0"),
        ({"density": -2.0},
         "blade: density must be a positive finite number (kg/m^3), got -2.0"),
        ({"tip_mass": -1.0}, "blade: tip_mass must be >= 0 kg, got -1.0"),
        ({"bending": "twist"}, "blade: bending must be one of flap, lag, got 'twist'"),
    ],
)
def test_blade_input_messages(changes, message):
    arguments = {"n_elements": 3, "root_radius": 0.05, "length": 0.1, "area": 1e-5,
                 "second_moment": 1e-12, "youngs_modulus": 7e10, "density": 2700.0}
    arguments.update(changes)
    with pytest.raises(ModelError) as error:
        assemble_blade(**arguments)
    assert str(error.value) == message


def test_row_input_messages():
    clamped = _blade(2)
    with pytest.raises(ModelError, match="clamp_root=False"):
        bladed_row_matrices(clamped, 8)
    attached = _blade(2, clamp_root=False)
    with pytest.raises(ModelError) as error:
        bladed_row_matrices(attached, 24, n_groups=5)
    assert str(error.value) == ("bladed row: n_groups must be an integer >= 3 that divides "
                                "n_blades 24, got 5")
