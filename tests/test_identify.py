"""Matrix-pencil identification on synthetic signals with known poles."""

import numpy as np
import pytest

from rotormbs.identify import matrix_pencil


def test_recovers_forward_and_backward_whirl_poles():
    """r = a1 e^{l1 t} + a2 e^{l2 t} with l1 forward (Im > 0), l2 backward (Im < 0):
    poles recovered to 1e-8 relative from 0.5 s of data, noise-free."""
    dt = 1e-3
    t = np.arange(500) * dt
    poles = np.array([-0.5 + 1j * 2 * np.pi * 14.2, -0.8 - 1j * 2 * np.pi * 13.1])
    signal = 1e-4 * np.exp(poles[0] * t) + 0.5e-4 * np.exp(poles[1] * t)
    fit = matrix_pencil(signal, dt, order=2)
    np.testing.assert_allclose(np.sort_complex(fit.poles), np.sort_complex(poles), rtol=1e-8)
    assert fit.frequency_rad_s[0] > 0 > fit.frequency_rad_s[1]


def test_noise_and_two_channels():
    """1 % noise on two stations sharing the same poles: frequencies within 0.1 %."""
    rng = np.random.default_rng(1)
    dt = 2e-3
    t = np.arange(1500) * dt
    poles = np.array([-1 + 1j * 90.0, -1 - 1j * 80.0, -3 + 1j * 300.0])
    shapes = np.array([[1.0, 0.6, 0.3], [0.5, -0.8, 1.0]])
    clean = np.exp(np.outer(t, poles)) @ shapes.T
    noisy = clean + 0.01 * rng.standard_normal(clean.shape) * np.abs(clean).max()
    fit = matrix_pencil(noisy, dt, order=3)
    found = np.sort(fit.frequency_rad_s)
    np.testing.assert_allclose(found, np.sort(poles.imag), rtol=1e-3)


def test_too_short():
    with pytest.raises(ValueError, match="too few"):
        matrix_pencil(np.ones(5), 1e-3, order=3)


def test_residual_separates_weak_real_poles_from_spurious_ones():
    """Two strong modes and one 1e-5 as strong, plus white noise of rms 1e-9 (of the strong
    amplitude), fitted with 6 spare poles: the fit's residual is the noise level, the weak
    mode stands 100x above it and the spare poles lie below it."""
    rng = np.random.default_rng(3)
    dt = 1e-4
    t = np.arange(3000) * dt
    poles = np.array([-2 + 1j * 400.0, -3 - 1j * 500.0, -1 - 1j * 5000.0])
    clean = np.exp(np.outer(t, poles)) @ np.array([1.0, 0.8, 1e-5])
    noise = 1e-9 * (rng.standard_normal(len(t)) + 1j * rng.standard_normal(len(t)))
    fit = matrix_pencil(clean + noise / np.sqrt(2), dt, order=9)
    assert fit.residual == pytest.approx(1e-9, rel=0.2)
    strength = np.linalg.norm(fit.amplitudes, axis=1)
    kept = fit.frequency_rad_s[strength > 10 * fit.residual]
    np.testing.assert_allclose(np.sort(kept), np.sort(poles.imag), rtol=1e-4)


def test_match_poles_closest_pairs_first():
    """A missing pole costs one mode, not every mode above it: frequency-order matching
    would hand the 100 rad/s mode the 110.1 pole and the 110 mode the 130.2 pole."""
    from rotormbs.validate.checks import _match_poles

    found = np.array([110.1, 130.2, -120.0])
    assert _match_poles([100.0, 110.0, 130.0, -120.5], found) == [None, 110.1, 130.2, -120.0]
