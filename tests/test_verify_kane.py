"""Kane, Ryan & Banerjee (1987) spin-up beam: geometric stiffness verification.

Source: T. R. Kane, R. R. Ryan, A. K. Banerjee, J. Guidance 10(2):139 (1987); beam data and
spin-up law as in docs REFERENCES (L = 10 m, EA = 2.8e7 N, EI = 1.4e4 N m^2,
rho*A = 1.2 kg/m, T = 15 s).  The nonlinear beam (a) is Exudyn's geometrically exact beam;
(b) and (c) are the linear floating-frame models without and with Omega^2 K_g.
"""

import numpy as np
import pytest

from rotormbs.verify.kane import (
    KaneBeam,
    assemble_floating_frame,
    compare_spinup_models,
    first_bending_frequency,
    floating_frame_frequencies,
    kane_spinup,
    simulate_exudyn_spinup,
    simulate_floating_frame_spinup,
)

BEAM = KaneBeam()


def test_first_bending_frequency_matches_derived_value():
    """REFERENCES.md [derived]: non-rotating first bending 3.798 rad/s (tolerance 0.01 %).

    Checked twice: the Euler-Bernoulli closed form and the 10-element Hermite FE model
    (which converges from above at h^4; 10 elements are within 1e-5).
    """
    assert first_bending_frequency(BEAM) == pytest.approx(3.798, rel=1e-4)
    omega_fe = np.sqrt(floating_frame_frequencies(BEAM, 10, 0.0, geometric_stiffness=False)[0])
    assert omega_fe == pytest.approx(first_bending_frequency(BEAM), rel=1e-5)


def test_floating_frame_matrices_have_the_expected_symmetry():
    """Physics property: M, K, K_g symmetric and positive (semi)definite, A skew (1e-12)."""
    mats = assemble_floating_frame(BEAM, 6)
    for matrix in (mats.mass, mats.stiffness, mats.geometric_stiffness):
        assert np.allclose(matrix, matrix.T, rtol=0, atol=1e-12 * np.abs(matrix).max())
    assert np.linalg.eigvalsh(mats.mass).min() > 0
    assert np.linalg.eigvalsh(mats.stiffness).min() > 0
    assert np.allclose(mats.coriolis, -mats.coriolis.T, rtol=0, atol=1e-12)
    # f_c sums to int rho A x dx = rho A L^2 / 2 less the clamped node's share rho A h^2 / 6
    axial = np.arange(0, mats.centrifugal_load.size, 3)
    h = 10.0 / 6
    assert mats.centrifugal_load[axial].sum() == pytest.approx(
        0.5 * 1.2 * 10.0**2 - 1.2 * h**2 / 6, rel=1e-12)


def test_conventional_model_loses_stiffness_at_the_first_bending_frequency():
    """Without K_g the in-plane stiffness is K - Omega^2 M, so omega^2 = omega_0^2 - Omega^2
    exactly (tolerance 1e-9): unstable for Omega above 3.798 rad/s.  With K_g it stays stable
    at 6 rad/s.  Source: module derivation; REFERENCES.md (k - Omega^2 m < 0)."""
    omega0_sq = floating_frame_frequencies(BEAM, 10, 0.0, geometric_stiffness=False)[0]
    for speed in (3.0, 3.79, 3.81, 6.0):
        value = floating_frame_frequencies(BEAM, 10, speed, geometric_stiffness=False)[0]
        assert value == pytest.approx(omega0_sq - speed**2, rel=1e-9, abs=1e-9)
    assert floating_frame_frequencies(BEAM, 10, 6.0, geometric_stiffness=False)[0] < 0
    assert floating_frame_frequencies(BEAM, 10, 6.0, geometric_stiffness=True)[0] > 0


def test_geometric_stiffness_gives_the_southwell_coefficient():
    """Bir (2009) via REFERENCES.md: Southwell coefficient of mode 1 ~ 1.19 at low speed.

    In-plane motion: omega^2 = omega_0^2 + (S - 1) Omega^2.  Tolerance 0.5 % on S
    (the printed value has three digits).
    """
    speed = 0.5
    omega0_sq = floating_frame_frequencies(BEAM, 20, 0.0, geometric_stiffness=True)[0]
    value = floating_frame_frequencies(BEAM, 20, speed, geometric_stiffness=True)[0]
    southwell = (value - omega0_sq) / speed**2 + 1.0
    assert southwell == pytest.approx(1.19, rel=5e-3)


def test_spinup_profile_is_consistent():
    """Spin-up law of Kane et al. (1987) (REFERENCES.md): theta' = Omega and
    Omega' = alpha (central differences, 1e-7), Omega(T) = Omega_s, theta(T) = Omega_s T/2."""
    profile = kane_spinup(6.0, 15.0)
    h = 1e-5
    for t in (0.3, 4.0, 7.5, 14.9, 16.0):
        assert (profile.angle(t + h) - profile.angle(t - h)) / (2 * h) == pytest.approx(
            profile.speed(t), abs=1e-7)
        assert (profile.speed(t + h) - profile.speed(t - h)) / (2 * h) == pytest.approx(
            profile.acceleration(t), abs=1e-6)
    assert profile.speed(15.0) == pytest.approx(6.0)
    assert profile.angle(15.0) == pytest.approx(45.0)


@pytest.mark.exudyn
def test_spinup_nonlinear_beam_against_linear_models_short():
    """Omega_s = 6 rad/s.  Targets of the verification case: peak tip deflection of the
    Exudyn beam (a) and the linear model with K_g (c) within 5 %; the conventional model
    (b) at least 10x larger than (a) by t = T; (a) returns near zero (|v(T)| < 1 cm), as
    Kane et al. (1987) report for Omega_s = 6 rad/s.  Short run: 10 GE elements,
    h = 0.01 s, 16 s simulated (the converged runs are in the slow test)."""
    comparison = compare_spinup_models(6.0, n_elements_exudyn=10, step_size=1e-2,
                                       n_elements_linear=8, n_modes=8, end_time=16.0)
    assert abs(comparison["peak_relative_difference"]) < 0.05
    assert comparison["peak_a_m"] < -0.5  # bends backwards during spin-up, ~ -0.57 m
    assert comparison["ratio_b_at_T_to_max_a"] > 10.0
    assert abs(comparison["at_T_a_m"]) < 0.01
    assert abs(comparison["at_T_c_m"]) < 0.01


@pytest.mark.exudyn
@pytest.mark.slow
@pytest.mark.parametrize("final_speed", [6.0, 4.0])
def test_spinup_converged(final_speed):
    """Converged comparison (Omega_s = 6 and 4 rad/s), docs/notes/geometric_stiffness.md.

    (a) with 20 and 40 elements at h = 5e-3 s: second-order mesh convergence; its
    Richardson-extrapolated peak agrees with the converged (c) (40 elements) within 0.5 %;
    halving h changes the peak by < 0.05 %.  (b) exceeds max|(a)| 10-fold by t = T.
    """
    profile = kane_spinup(final_speed)
    peaks = {}
    for n_elements in (20, 40):
        peaks[n_elements] = simulate_exudyn_spinup(BEAM, profile, n_elements, step_size=5e-3,
                                                   end_time=20.0).peak()[0]
    extrapolated = peaks[40] + (peaks[40] - peaks[20]) / 3.0
    corrected = simulate_floating_frame_spinup(BEAM, profile, 40, geometric_stiffness=True,
                                               n_modes=24)
    assert abs(extrapolated / corrected.peak()[0] - 1.0) < 5e-3
    half_step = simulate_exudyn_spinup(BEAM, profile, 20, step_size=2.5e-3, end_time=20.0)
    assert abs(half_step.peak()[0] / peaks[20] - 1.0) < 5e-4
    conventional = simulate_floating_frame_spinup(BEAM, profile, 40, geometric_stiffness=False,
                                                  n_modes=24)
    assert abs(conventional.value_at(15.0)) > 10.0 * abs(half_step.peak(15.0)[0])
