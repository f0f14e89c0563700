"""Speed profiles: the angle is the integral of the speed (independent quadrature)."""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from rotormbs.errors import AnalysisError
from rotormbs.profiles import SpeedProfile


@pytest.mark.parametrize("profile", [
    SpeedProfile(kind="ramp", final_speed=400.0, ramp_time=3.0, start_speed=10.0),
    SpeedProfile(kind="smooth", final_speed=6.0, ramp_time=15.0),
    SpeedProfile(kind="table", times=(0.0, 1.0, 2.5), speeds=(0.0, 100.0, 50.0)),
])
def test_angle_is_integral_of_speed(profile):
    for t in (0.3, 1.7, 2.9, 4.0, 20.0):
        expected, _ = quad(profile.speed, 0.0, t, limit=200, points=[1.0, 2.5, 3.0, 15.0])
        assert profile.angle(t) == pytest.approx(expected, rel=1e-9, abs=1e-9)


def test_smooth_law_is_kanes():
    """Kane, Ryan & Banerjee (1987): Omega = (Os/T)(t - T/(2 pi) sin(2 pi t/T)), t <= T."""
    p = SpeedProfile(kind="smooth", final_speed=6.0, ramp_time=15.0)
    t = 4.0
    assert p.speed(t) == pytest.approx(6.0 / 15.0 * (t - 15.0 / (2 * math.pi)
                                                      * math.sin(2 * math.pi * t / 15.0)))
    assert p.speed(15.0) == pytest.approx(6.0)
    assert p.speed(30.0) == 6.0
    eps = 1e-6  # zero acceleration at both ends of the ramp
    assert (p.speed(eps) - p.speed(0)) / eps == pytest.approx(0.0, abs=1e-5)
    assert np.isclose(p.top_speed, 6.0)


def test_bad_profiles():
    with pytest.raises(AnalysisError, match="kind must be one of ramp, smooth, table"):
        SpeedProfile(kind="linear")
    with pytest.raises(AnalysisError, match="ramp_time must be positive, got 0 s"):
        SpeedProfile(kind="ramp", final_speed=1.0, ramp_time=0.0)
    with pytest.raises(AnalysisError, match="table times must start at 0 s and increase"):
        SpeedProfile(kind="table", times=(0.0, 2.0, 1.0), speeds=(0, 1, 2))


@pytest.mark.parametrize("profile", [
    SpeedProfile(kind="ramp", final_speed=400.0, ramp_time=3.0, start_speed=10.0),
    SpeedProfile(kind="smooth", final_speed=6.0, ramp_time=15.0),
    SpeedProfile(kind="smooth", final_speed=300.0, ramp_time=2.0, start_speed=50.0),
    SpeedProfile(kind="table", times=(0.0, 1.0, 2.5), speeds=(0.0, 100.0, 50.0)),
])
def test_acceleration_is_derivative_of_speed(profile):
    """Central differences of the speed (h = 1e-6 s) away from the kinks of ramp and table:
    within 1e-6 of the largest acceleration; zero after the ramp."""
    h = 1e-6
    scale = max(abs(profile.acceleration(t)) for t in np.linspace(0.0, profile.end_of_ramp,
                                                                    101))
    for t in (0.3, 1.7, 2.2, 2.9, 7.5, 14.9):
        if t >= profile.end_of_ramp:
            continue
        slope = (profile.speed(t + h) - profile.speed(t - h)) / (2 * h)
        assert profile.acceleration(t) == pytest.approx(slope, abs=1e-6 * scale)
    assert profile.acceleration(profile.end_of_ramp + 1.0) == 0.0


def test_acceleration_at_the_ends_of_the_smooth_law():
    """Kane, Ryan & Banerjee (1987): Omega' = (Os/T)(1 - cos(2 pi t/T)), zero at t = 0 and
    t = T, largest 2 Os/T at t = T/2."""
    p = SpeedProfile(kind="smooth", final_speed=6.0, ramp_time=15.0)
    assert p.acceleration(0.0) == 0.0
    assert p.acceleration(15.0) == 0.0
    assert p.acceleration(7.5) == pytest.approx(2 * 6.0 / 15.0, rel=1e-15)
